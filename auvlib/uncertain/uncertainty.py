"""Parametric uncertainty of the depth-plane model (paper Sections 3 and 6).

Section 6 of the paper makes three hydrodynamic parameters uncertain: the
fin lift moment M_δs (±20 %), the added mass M_q̇ (±25 %) and the
hydrostatic moment M_θ (±25 %).  The ranges are read from
``data/model.json`` (``"uncertainty"``), never typed here.

A *perturbation* is a dict of multiplicative factors
``{"Mdelta": f1, "Mqdot": f2, "Mtheta": f3}`` applied to the Table-1 values
(missing keys mean 1).  The *normalised* coordinates are
``δi = (fi − 1)/ri`` so that the paper's box is ``|δi| ≤ 1``.

How a perturbation enters the model
-----------------------------------
Table 1 (with the M_δs erratum corrected) and the printed coefficients of
eq. 7/eq. 9 differ by rounding (Table 1 gives −0.825, −0.693, −4.154 where
eq. 9 prints −0.82, −0.69, −4.16).  The controller is designed on the
*printed* plant (:func:`auvlib.base.model.depth_plant`), so the uncertain model
must reduce to exactly that plant when every factor is 1.  We therefore scale
the printed coefficients by the ratio of the Table-1 expressions, perturbed
over nominal.  With m(f2) = I_yy − M_q̇ f2 and ρ = m(1)/m(f2),

* pitch numerator  b  = b_printed  · f1 · ρ   (M_δs/(I_yy − M_q̇), eq. 8)
* damping          a1 = a1_printed · ρ        (−M_q/(I_yy − M_q̇))
* stiffness        a0 = a0_printed · f3 · ρ   (−M_θ/(I_yy − M_q̇))

so that θ/δs = b/(s² + a1 s + a0) and z/δs = −U b/(s (s² + a1 s + a0)).
Only I_yy and M_q̇ of Table 1 are used (through ρ); M_δs cancels in its
ratio, so the factor-10 erratum of M_δs does not affect the uncertain model.
At the nominal point ρ = 1 exactly and the plant *is* ``depth_plant()``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

import control as ct
import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed, model_data, table1_params

#: Uncertain parameters, in the order used by every array of factors.
PARAMETER_NAMES = ("Mdelta", "Mqdot", "Mtheta")


@dataclass(frozen=True)
class UncertainParameter:
    """One uncertain Table-1 parameter (Section 6).

    Attributes
    ----------
    name : str
        Table-1 symbol (``"Mdelta"``, ``"Mqdot"`` or ``"Mtheta"``).
    nominal : float
        Nominal Table-1 value (corrected, see ``data/table1.csv``).
    relative_range : float
        r in ``value = nominal·(1 + r δ)``, ``|δ| ≤ 1``.
    description : str
    """

    name: str
    nominal: float
    relative_range: float
    description: str = ""

    @property
    def factor_range(self) -> tuple[float, float]:
        """Smallest and largest multiplicative factor, ``(1 − r, 1 + r)``."""
        return 1.0 - self.relative_range, 1.0 + self.relative_range

    @property
    def value_range(self) -> tuple[float, float]:
        """Smallest and largest parameter value (sorted)."""
        lo, hi = (self.nominal * f for f in self.factor_range)
        return (min(lo, hi), max(lo, hi))

    def factor(self, delta):
        """Factor ``1 + r δ`` for normalised ``δ`` (scalar or array)."""
        return 1.0 + self.relative_range * np.asarray(delta, float)

    def delta(self, factor):
        """Normalised coordinate ``(f − 1)/r`` of a factor (scalar or array)."""
        return (np.asarray(factor, float) - 1.0) / self.relative_range

    def value(self, factor):
        """Parameter value ``nominal · factor``."""
        return self.nominal * np.asarray(factor, float)

    def sample(self, n: int, seed=None) -> np.ndarray:
        """``n`` factors uniform in ``[1 − r, 1 + r]`` (numpy Generator, fixed seed).

        ``seed=None`` uses the study seed of ``data/model.json``.
        """
        rng = np.random.default_rng(_seed(seed))
        return self.factor(rng.uniform(-1.0, 1.0, size=int(n)))


@dataclass(frozen=True)
class UncertaintyBox:
    """The box of Section 6: independent factors, one per uncertain parameter.

    Arrays of factors have shape ``(N, 3)``, columns in :data:`PARAMETER_NAMES`
    order.
    """

    parameters: tuple[UncertainParameter, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def ranges(self) -> np.ndarray:
        """Relative ranges r, shape (3,)."""
        return np.array([p.relative_range for p in self.parameters])

    @property
    def lower(self) -> np.ndarray:
        """Smallest factors ``1 − r``."""
        return 1.0 - self.ranges

    @property
    def upper(self) -> np.ndarray:
        """Largest factors ``1 + r``."""
        return 1.0 + self.ranges

    def to_factors(self, delta) -> np.ndarray:
        """Factors ``1 + r δ`` from normalised coordinates (..., 3)."""
        return 1.0 + self.ranges * np.asarray(delta, float)

    def to_delta(self, factors) -> np.ndarray:
        """Normalised coordinates ``(f − 1)/r`` (..., 3)."""
        return (as_factor_array(factors) - 1.0) / self.ranges

    def sample(self, n: int, seed=None, scale: float = 1.0) -> np.ndarray:
        """``n`` factor vectors uniform in the box, shape (n, 3).

        Parameters
        ----------
        n : int
            Number of samples.
        seed : int or None
            Seed of a fresh ``numpy.random.default_rng``; ``None`` uses the
            study seed (``model_data()["seed"]``), so results are reproducible.
        scale : float
            Sample the box scaled about the nominal point, ``|δi| ≤ scale``.
        """
        rng = np.random.default_rng(_seed(seed))
        d = rng.uniform(-1.0, 1.0, size=(int(n), len(self.parameters)))
        return self.to_factors(float(scale) * d)

    def vertices(self, scale: float = 1.0) -> np.ndarray:
        """The 2³ = 8 corners of the (scaled) box as factors, shape (8, 3).

        Row k has δi = −1 or +1 according to bit i of k (first parameter
        fastest).
        """
        m = len(self.parameters)
        signs = np.array([[1.0 if (k >> i) & 1 else -1.0 for i in range(m)] for k in range(2**m)])
        return self.to_factors(float(scale) * signs)

    def contains(self, factors, tol: float = 1e-12) -> np.ndarray:
        """Whether each factor vector lies in the box (boolean array)."""
        d = np.atleast_2d(self.to_delta(factors))
        return np.all(np.abs(d) <= 1.0 + tol, axis=-1)

    def as_dicts(self, factors) -> list[dict]:
        """Rows of a factor array as perturbation dicts."""
        f = np.atleast_2d(as_factor_array(factors))
        return [dict(zip(self.names, map(float, row), strict=True)) for row in f]


def _seed(seed):
    if seed is None:
        return int(model_data()["seed"])
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed: expected a whole number >= 0, got {seed!r}")
    return int(seed)


@cache
def uncertainty_box() -> UncertaintyBox:
    """The Section-6 uncertainty box, built from ``data/model.json`` and Table 1."""
    unc = model_data()["uncertainty"]
    tp = table1_params()
    params = []
    for name in PARAMETER_NAMES:
        d = unc[name]
        params.append(
            UncertainParameter(name, float(getattr(tp, name)), float(d["relative_range"]), d.get("description", ""))
        )
    return UncertaintyBox(tuple(params))


def uncertain_parameters() -> tuple[UncertainParameter, ...]:
    """The three uncertain parameters of Section 6 (M_δs, M_q̇, M_θ)."""
    return uncertainty_box().parameters


def sample_factors(n: int, seed=None) -> np.ndarray:
    """``n`` random perturbations in the box, shape (n, 3); see :meth:`UncertaintyBox.sample`."""
    return uncertainty_box().sample(n, seed)


def vertex_factors() -> np.ndarray:
    """The 8 corners of the box, shape (8, 3)."""
    return uncertainty_box().vertices()


def as_factor_array(factors) -> np.ndarray:
    """Perturbation(s) as a float array of shape (3,) or (N, 3).

    Accepts a dict (missing keys mean 1), a sequence of dicts, or an array
    whose last axis has length 3 in :data:`PARAMETER_NAMES` order.

    Factors outside the box (even ≤ 0, e.g. a reversed fin for the
    destabilising perturbations of :mod:`auvlib.uncertain.robust`) are accepted; only
    a non-positive pitch inertia is rejected, by :func:`inertia_ratio`.

    Raises
    ------
    ParameterError
        On unknown keys, wrong shapes or non-finite factors.
    """
    if factors is None:
        return np.ones(len(PARAMETER_NAMES))
    if isinstance(factors, Mapping):
        unknown = set(factors) - set(PARAMETER_NAMES)
        if unknown:
            raise ParameterError(
                f"factors: unknown parameter(s) {sorted(unknown)}; expected keys from {PARAMETER_NAMES}"
            )
        f = np.array([float(factors.get(k, 1.0)) for k in PARAMETER_NAMES])
    elif isinstance(factors, (list, tuple)) and factors and isinstance(factors[0], Mapping):
        f = np.array([as_factor_array(d) for d in factors])
    else:
        try:
            f = np.asarray(factors, float)
        except (TypeError, ValueError):
            raise ParameterError(f"factors: expected a dict or an (N, 3) array, got {factors!r}") from None
        if f.ndim not in (1, 2) or f.shape[-1] != len(PARAMETER_NAMES):
            raise ParameterError(f"factors: expected shape (3,) or (N, 3), got {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ParameterError("factors: must be finite")
    return f


def _printed():
    d = model_data()["eq9_printed"]
    num, den = d["num"], d["den"]
    if len(num) != 1 or len(den) != 3 or den[0] != 1.0:
        raise ValueError("data/model.json: eq9_printed must be num=[b], den=[1, a1, a0]")
    return float(num[0]), float(den[1]), float(den[2])


def inertia_ratio(f_qdot):
    """ρ = (I_yy − M_q̇)/(I_yy − M_q̇ f2) from Table 1 (1 at the nominal point)."""
    tp = table1_params()
    m0 = tp.Iyy - tp.Mqdot
    m = tp.Iyy - tp.Mqdot * np.asarray(f_qdot, float)
    if np.any(m <= 0):
        raise ParameterError("factors: M_qdot factor makes the pitch inertia I_yy − M_qdot non-positive")
    return m0 / m


def plant_coefficients(factors=None):
    """Coefficients (b, a1, a0) of θ/δs = b/(s² + a1 s + a0) for N perturbations.

    Vectorised form of :func:`perturbed_plant` for the batched code of
    :mod:`auvlib.uncertain.montecarlo`.

    Parameters
    ----------
    factors : dict, sequence of dicts or array (3,) / (N, 3)
        Multiplicative factors (see module docstring); ``None`` is nominal.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``b``, ``a1``, ``a0``, each of shape (N,) (or () for one perturbation).
        ``b`` is the pitch numerator (negative: eq. 9); the depth plant is
        z/δs = −U b/(s (s² + a1 s + a0)).
    """
    f = as_factor_array(factors)
    b_p, a1_p, a0_p = _printed()
    rho = inertia_ratio(f[..., 1])
    return b_p * f[..., 0] * rho, a1_p * rho, a0_p * f[..., 2] * rho


def _scalar_coefficients(factors):
    f = as_factor_array(factors)
    if f.ndim != 1:
        raise ParameterError("factors: expected one perturbation (a dict or shape (3,))")
    return tuple(float(c) for c in plant_coefficients(f))


def perturbed_pitch_tf(factors=None) -> ct.TransferFunction:
    """Perturbed pitch transfer function θ/δs (eq. 8–9); nominal = ``pitch_tf()``."""
    b, a1, a0 = _scalar_coefficients(factors)
    return ct.tf([b], [1.0, a1, a0])


def perturbed_plant(factors=None, speed=None) -> ct.TransferFunction:
    """Perturbed fin-to-depth plant z/δs (eq. 9 × eq. 10) for one perturbation.

    Parameters
    ----------
    factors : dict or array (3,), optional
        ``{"Mdelta": f1, "Mqdot": f2, "Mtheta": f3}``; ``None`` or all ones
        gives exactly :func:`auvlib.base.model.depth_plant` (the design plant).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    control.TransferFunction
        −U b / (s³ + a1 s² + a0 s), see the module docstring for b, a1, a0.
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _scalar_coefficients(factors)
    return ct.tf([-U * b], [1.0, a1, a0, 0.0])


def perturbed_state_space(factors=None, speed=None) -> ct.StateSpace:
    """Perturbed depth-plane state-space model (eq. 6–7) with outputs ``[z, θ]``.

    States ``[q, z, θ]``, input δs.  The nominal equals
    :func:`auvlib.base.model.depth_plane_ss` (printed eq. 7 with A(2,3) = −U).
    Used for the pitch response (Fig. 11) of perturbed plants.
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _scalar_coefficients(factors)
    A = np.array([[-a1, 0.0, -a0], [0.0, 0.0, -U], [1.0, 0.0, 0.0]])
    B = np.array([[b], [0.0], [0.0]])
    C = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    return ct.ss(A, B, C, np.zeros((2, 1)), states=["q", "z", "theta"], inputs=["delta_s"], outputs=["z", "theta"])


@dataclass(frozen=True)
class PlantLFT:
    """Linear fractional model of the uncertain depth plane (Section 3, Fig. 1).

    ``P`` has inputs ``[w1, w2, w3, δs]`` and outputs ``[z1, z2, z3, z, θ]``;
    closing ``w = Δ z_Δ`` with ``Δ = diag(δ1, δ2, δ3)`` (normalised, the
    paper's box is ``|δi| ≤ 1``) gives :func:`perturbed_state_space` at
    factors ``fi = 1 + ri δi``.

    Derivation (states ``[q, z, θ]``, printed coefficients b, a1, a0, ρ as in
    the module docstring, c = −M_q̇ r2/(I_yy − M_q̇))::

        I_yy − M_q̇ f2 = (I_yy − M_q̇)(1 + c δ2),  so  ρ = 1/(1 + c δ2)
        v  = −a1 q − a0 θ + b δs + w1 + w3          (w1 = δ1 z1, w3 = δ3 z3)
        q̇  = ρ v = v + w2,  w2 = δ2 z2,  z2 = −c (v + w2)
        z1 = r1 b δs,   z3 = −r3 a0 θ,   ż = −U θ,   θ̇ = q

    Each parameter enters once, so every block is a 1×1 real scalar
    (k1 = k2 = k3 = 1); the inertia enters through the feedback ``z2 = −c(v + w2)``,
    an exact LFT of 1/(1 + c δ2), well posed for ``|δ2| < 1/c``.

    Attributes
    ----------
    P : control.StateSpace
    block_sizes : tuple of int
        Sizes of the repeated real scalar blocks (all 1 here).
    c : float
        Inertia coefficient c above.
    """

    P: ct.StateSpace
    block_sizes: tuple[int, ...]
    c: float

    @property
    def n_delta(self) -> int:
        return int(sum(self.block_sizes))


def plant_lft(speed=None) -> PlantLFT:
    """The uncertain plant as an LFT in normalised real parameters (see :class:`PlantLFT`)."""
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _printed()
    r1, r2, r3 = uncertainty_box().ranges
    tp = table1_params()
    c = -tp.Mqdot * r2 / (tp.Iyy - tp.Mqdot)
    # inputs [w1, w2, w3, u]; v = -a1 q - a0 th + b u + w1 + w3
    v_x = np.array([-a1, 0.0, -a0])
    v_w = np.array([1.0, 0.0, 1.0])
    v_u = b
    A = np.array([v_x, [0.0, 0.0, -U], [1.0, 0.0, 0.0]])
    B = np.zeros((3, 4))
    B[0, :3] = v_w + np.array([0.0, 1.0, 0.0])  # qdot = v + w2
    B[0, 3] = v_u
    C = np.zeros((5, 3))
    D = np.zeros((5, 4))
    # z1 = r1 b u
    D[0, 3] = r1 * b
    # z2 = -c (v + w2)
    C[1] = -c * v_x
    D[1, :3] = -c * (v_w + np.array([0.0, 1.0, 0.0]))
    D[1, 3] = -c * v_u
    # z3 = -r3 a0 theta
    C[2, 2] = -r3 * a0
    # measured outputs z, theta
    C[3, 1] = 1.0
    C[4, 2] = 1.0
    P = ct.ss(
        A,
        B,
        C,
        D,
        states=["q", "z", "theta"],
        inputs=["w1", "w2", "w3", "delta_s"],
        outputs=["z1", "z2", "z3", "z", "theta"],
    )
    if not math.isfinite(c) or c <= 0:
        raise ValueError("plant_lft: Table 1 must give a positive inertia coefficient")
    return PlantLFT(P, (1, 1, 1), float(c))


def close_delta(lft: PlantLFT, delta) -> ct.StateSpace:
    """Close the upper loop ``w = diag(δ) z_Δ`` of an LFT (direct evaluation check).

    Returns the state-space model from δs to ``[z, θ]``.
    """
    d = np.asarray(delta, float).reshape(-1)
    nd = lft.n_delta
    if d.size != len(lft.block_sizes):
        raise ParameterError(f"delta: expected {len(lft.block_sizes)} values, got {d.size}")
    Dl = np.diag(np.repeat(d, lft.block_sizes))
    A, B, C, D = (np.asarray(M, float) for M in (lft.P.A, lft.P.B, lft.P.C, lft.P.D))
    B1, B2 = B[:, :nd], B[:, nd:]
    C1, C2 = C[:nd], C[nd:]
    D11, D12, D21, D22 = D[:nd, :nd], D[:nd, nd:], D[nd:, :nd], D[nd:, nd:]
    E = np.linalg.inv(np.eye(nd) - Dl @ D11)  # w = E Δ (C1 x + D12 u)
    Acl = A + B1 @ E @ Dl @ C1
    Bcl = B2 + B1 @ E @ Dl @ D12
    Ccl = C2 + D21 @ E @ Dl @ C1
    Dcl = D22 + D21 @ E @ Dl @ D12
    return ct.ss(Acl, Bcl, Ccl, Dcl)


__all__ = [
    "PARAMETER_NAMES",
    "UncertainParameter",
    "UncertaintyBox",
    "uncertainty_box",
    "uncertain_parameters",
    "sample_factors",
    "vertex_factors",
    "as_factor_array",
    "inertia_ratio",
    "plant_coefficients",
    "perturbed_pitch_tf",
    "perturbed_plant",
    "perturbed_state_space",
    "PlantLFT",
    "plant_lft",
    "close_delta",
]
