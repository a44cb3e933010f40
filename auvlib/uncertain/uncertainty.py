r"""Parametric uncertainty of the depth-plane model (paper Sections 3 and 6).

Section 6 of the paper makes three hydrodynamic parameters uncertain: the
fin lift moment M_δs (±20 %), the added mass M_q̇ (±25 %) and the
hydrostatic moment M_θ (±25 %).  The ranges are read from
``data/model.json`` (``"uncertainty"``), never typed here.

A *perturbation* is a dict of multiplicative factors
``{"Mdelta": f1, "Mqdot": f2, "Mtheta": f3}`` applied to the Table-1 values
(missing keys mean 1).  The *normalised* coordinates are
:math:`\delta_i = (f_i - 1)/r_i`, so that the paper's box is
:math:`|\delta_i| \le 1`.

Notes
-----
**How a perturbation enters the model.**
Table 1 (with the M_δs erratum corrected) and the printed coefficients of
eq. 7/eq. 9 differ by rounding (Table 1 gives −0.825, −0.693, −4.154 where
eq. 9 prints −0.82, −0.69, −4.16).  The controller is designed on the
*printed* plant (:func:`auvlib.base.model.depth_plant`), so the uncertain model
must reduce to exactly that plant when every factor is 1.  We therefore scale
the printed coefficients by the ratio of the Table-1 expressions, perturbed
over nominal.  With :math:`m(f_2) = I_{yy} - M_{\dot q} f_2` and
:math:`\rho = m(1)/m(f_2)`,

* pitch numerator  b  = b_printed · f1 · ρ   (M_δs/(I_yy − M_q̇), eq. 8)
* damping          a1 = a1_printed · ρ        (−M_q/(I_yy − M_q̇))
* stiffness        a0 = a0_printed · f3 · ρ   (−M_θ/(I_yy − M_q̇))

so that

.. math::

    \frac{\theta}{\delta_s} = \frac{b}{s^2 + a_1 s + a_0}, \qquad
    \frac{z}{\delta_s} = \frac{-U b}{s\,(s^2 + a_1 s + a_0)}.

Only I_yy and M_q̇ of Table 1 are used (through ρ); M_δs cancels in its
ratio, so the factor-10 erratum of M_δs does not affect the uncertain model.
At the nominal point ρ = 1 exactly and the plant *is* ``depth_plant()``.

Examples
--------
>>> from auvlib.uncertain import plant_coefficients, uncertainty_box
>>> box = uncertainty_box()
>>> box.names
('Mdelta', 'Mqdot', 'Mtheta')
>>> b, a1, a0 = plant_coefficients(box.vertices())
>>> b.shape
(8,)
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
    r"""One uncertain Table-1 parameter (Section 6).

    Parameters
    ----------
    name : str
        Table-1 symbol (``"Mdelta"``, ``"Mqdot"`` or ``"Mtheta"``).
    nominal : float
        Nominal Table-1 value (corrected, see ``data/table1.csv``), in the unit of
        Table 1.
    relative_range : float
        :math:`r` in :math:`\text{value} = \text{nominal}\,(1 + r\delta)`,
        :math:`|\delta| \le 1` (e.g. 0.2 for ±20 %).
    description : str
        Free text from ``data/model.json``.

    Attributes
    ----------
    factor_range, value_range : tuple of float
        See the properties below.

    Examples
    --------
    >>> from auvlib.uncertain import uncertain_parameters
    >>> fin = uncertain_parameters()[0]
    >>> fin.name, fin.factor_range
    ('Mdelta', (0.8, 1.2))
    >>> float(fin.delta(1.1))
    0.5
    """

    name: str
    nominal: float
    relative_range: float
    description: str = ""

    @property
    def factor_range(self) -> tuple[float, float]:
        """Smallest and largest multiplicative factor, ``(1 − r, 1 + r)`` (tuple of float)."""
        return 1.0 - self.relative_range, 1.0 + self.relative_range

    @property
    def value_range(self) -> tuple[float, float]:
        """Smallest and largest parameter value, sorted (tuple of float, unit of Table 1)."""
        lo, hi = (self.nominal * f for f in self.factor_range)
        return (min(lo, hi), max(lo, hi))

    def factor(self, delta):
        """Factor ``1 + r δ`` for a normalised ``δ``.

        Parameters
        ----------
        delta : float or array_like
            Normalised coordinate(s), ``|δ| ≤ 1`` inside the box.

        Returns
        -------
        numpy.ndarray
            The factor(s), same shape as ``delta``.
        """
        return 1.0 + self.relative_range * np.asarray(delta, float)

    def delta(self, factor):
        """Normalised coordinate ``(f − 1)/r`` of a factor.

        Parameters
        ----------
        factor : float or array_like
            Multiplicative factor(s).

        Returns
        -------
        numpy.ndarray
            Same shape as ``factor``; inside the box where its modulus is at most 1.
        """
        return (np.asarray(factor, float) - 1.0) / self.relative_range

    def value(self, factor):
        """Parameter value ``nominal · factor`` (numpy.ndarray, unit of Table 1)."""
        return self.nominal * np.asarray(factor, float)

    def sample(self, n: int, seed=None) -> np.ndarray:
        """``n`` factors uniform in ``[1 − r, 1 + r]`` (numpy Generator, fixed seed).

        Parameters
        ----------
        n : int
            Number of samples.
        seed : int, optional
            Seed of a fresh ``numpy.random.default_rng``; ``None`` uses the study seed of
            ``data/model.json``.

        Returns
        -------
        numpy.ndarray
            Shape (n,).

        Raises
        ------
        ParameterError
            If ``seed`` is not a whole number >= 0.
        """
        rng = np.random.default_rng(_seed(seed))
        return self.factor(rng.uniform(-1.0, 1.0, size=int(n)))


@dataclass(frozen=True)
class UncertaintyBox:
    r"""The box of Section 6: independent factors, one per uncertain parameter.

    Arrays of factors have shape ``(N, 3)``, columns in :data:`PARAMETER_NAMES`
    order; the box is :math:`|\delta_i| \le 1` in the normalised coordinates
    :math:`\delta_i = (f_i - 1)/r_i`.  Built by :func:`uncertainty_box`.

    Parameters
    ----------
    parameters : tuple of UncertainParameter
        One per uncertain parameter, in :data:`PARAMETER_NAMES` order.

    Attributes
    ----------
    names : tuple of str
        The parameter names.
    ranges, lower, upper : numpy.ndarray
        Relative ranges r and the factors ``1 − r``, ``1 + r`` (shape (3,)).

    Examples
    --------
    >>> from auvlib.uncertain import uncertainty_box
    >>> box = uncertainty_box()
    >>> box.lower.tolist(), box.upper.tolist()
    ([0.8, 0.75, 0.75], [1.2, 1.25, 1.25])
    >>> box.contains([[1.0, 1.0, 1.0], [1.3, 1.0, 1.0]]).tolist()
    [True, False]
    >>> box.as_dicts([1.1, 0.9, 1.0])
    [{'Mdelta': 1.1, 'Mqdot': 0.9, 'Mtheta': 1.0}]
    """

    parameters: tuple[UncertainParameter, ...]

    @property
    def names(self) -> tuple[str, ...]:
        """Parameter names, in :data:`PARAMETER_NAMES` order (tuple of str)."""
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
        """Factors ``1 + r δ`` from normalised coordinates.

        Parameters
        ----------
        delta : array_like
            Shape (..., 3).

        Returns
        -------
        numpy.ndarray
            Factors, same shape.
        """
        return 1.0 + self.ranges * np.asarray(delta, float)

    def to_delta(self, factors) -> np.ndarray:
        """Normalised coordinates ``(f − 1)/r`` of factors.

        Parameters
        ----------
        factors : dict, sequence of dicts or array_like
            Perturbation(s), see :func:`as_factor_array`.

        Returns
        -------
        numpy.ndarray
            Shape (3,) or (N, 3).

        Raises
        ------
        ParameterError
            As :func:`as_factor_array`.
        """
        return (as_factor_array(factors) - 1.0) / self.ranges

    def sample(self, n: int, seed=None, scale: float = 1.0) -> np.ndarray:
        """``n`` factor vectors uniform in the box.

        Parameters
        ----------
        n : int
            Number of samples.
        seed : int or None
            Seed of a fresh ``numpy.random.default_rng``; ``None`` uses the
            study seed (``model_data()["seed"]``), so results are reproducible.
        scale : float
            Sample the box scaled about the nominal point, ``|δi| ≤ scale``.

        Returns
        -------
        numpy.ndarray
            Factors, shape (n, 3).

        Raises
        ------
        ParameterError
            If ``seed`` is not a whole number >= 0.
        """
        rng = np.random.default_rng(_seed(seed))
        d = rng.uniform(-1.0, 1.0, size=(int(n), len(self.parameters)))
        return self.to_factors(float(scale) * d)

    def vertices(self, scale: float = 1.0) -> np.ndarray:
        """The 2³ = 8 corners of the (scaled) box as factors.

        Parameters
        ----------
        scale : float
            Scaling of the box about the nominal point (1: the paper's box).

        Returns
        -------
        numpy.ndarray
            Shape (8, 3); row k has δi = −1 or +1 according to bit i of k (first
            parameter fastest).
        """
        m = len(self.parameters)
        signs = np.array([[1.0 if (k >> i) & 1 else -1.0 for i in range(m)] for k in range(2**m)])
        return self.to_factors(float(scale) * signs)

    def contains(self, factors, tol: float = 1e-12) -> np.ndarray:
        """Whether each factor vector lies in the box.

        Parameters
        ----------
        factors : dict, sequence of dicts or array_like
            Perturbation(s), see :func:`as_factor_array`.
        tol : float
            Slack on ``|δi| ≤ 1``.

        Returns
        -------
        numpy.ndarray of bool
            Shape (N,) (N = 1 for one perturbation).
        """
        d = np.atleast_2d(self.to_delta(factors))
        return np.all(np.abs(d) <= 1.0 + tol, axis=-1)

    def as_dicts(self, factors) -> list[dict]:
        """Rows of a factor array as perturbation dicts.

        Parameters
        ----------
        factors : dict, sequence of dicts or array_like
            Perturbation(s), see :func:`as_factor_array`.

        Returns
        -------
        list of dict
            One ``{name: factor}`` per row.
        """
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
    """The Section-6 uncertainty box, built from ``data/model.json`` and Table 1 (cached).

    Returns
    -------
    UncertaintyBox
        M_δs ±20 %, M_q̇ ±25 %, M_θ ±25 % about the corrected Table-1 values.

    Examples
    --------
    >>> from auvlib.uncertain import uncertainty_box
    >>> box = uncertainty_box()
    >>> box.names
    ('Mdelta', 'Mqdot', 'Mtheta')
    >>> box.ranges.tolist()
    [0.2, 0.25, 0.25]
    >>> box.vertices().shape
    (8, 3)
    """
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
    """The three uncertain parameters of Section 6 (M_δs, M_q̇, M_θ).

    Returns
    -------
    tuple of UncertainParameter
        In :data:`PARAMETER_NAMES` order.

    Examples
    --------
    >>> from auvlib.uncertain import uncertain_parameters
    >>> [(p.name, p.factor_range) for p in uncertain_parameters()]
    [('Mdelta', (0.8, 1.2)), ('Mqdot', (0.75, 1.25)), ('Mtheta', (0.75, 1.25))]
    """
    return uncertainty_box().parameters


def sample_factors(n: int, seed=None) -> np.ndarray:
    """``n`` random perturbations, uniform in the Section-6 box.

    Parameters
    ----------
    n : int
        Number of samples.
    seed : int, optional
        Seed of a fresh ``numpy.random.default_rng``; ``None`` (default) uses the study
        seed of ``data/model.json``, so the samples are the same on every run.

    Returns
    -------
    numpy.ndarray
        Factors, shape (n, 3), columns in :data:`PARAMETER_NAMES` order (see
        :meth:`UncertaintyBox.sample`).

    Raises
    ------
    ParameterError
        If ``seed`` is not a whole number >= 0.

    Examples
    --------
    >>> from auvlib.uncertain import sample_factors, uncertainty_box
    >>> f = sample_factors(1000)
    >>> f.shape
    (1000, 3)
    >>> bool(uncertainty_box().contains(f).all())
    True
    >>> bool((sample_factors(5) == sample_factors(5)).all())  # the study seed: reproducible
    True
    """
    return uncertainty_box().sample(n, seed)


def vertex_factors() -> np.ndarray:
    """The 8 corners of the Section-6 box.

    Returns
    -------
    numpy.ndarray
        Factors, shape (8, 3); row k has factor ``1 − r`` or ``1 + r`` for parameter i
        according to bit i of k (see :meth:`UncertaintyBox.vertices`).

    Examples
    --------
    >>> from auvlib.uncertain import vertex_factors
    >>> vertex_factors()[:2].tolist()
    [[0.8, 0.75, 0.75], [1.2, 0.75, 0.75]]
    """
    return uncertainty_box().vertices()


def as_factor_array(factors) -> np.ndarray:
    """Perturbation(s) as a float array of shape (3,) or (N, 3).

    Factors outside the box (even ≤ 0, e.g. a reversed fin for the
    destabilising perturbations of :mod:`auvlib.uncertain.robust`) are accepted; only
    a non-positive pitch inertia is rejected, by :func:`inertia_ratio`.

    Parameters
    ----------
    factors : dict, sequence of dicts, array_like or None
        A dict (missing keys mean 1), a sequence of dicts, or an array whose last axis
        has length 3 in :data:`PARAMETER_NAMES` order; ``None`` is the nominal point.

    Returns
    -------
    numpy.ndarray
        Shape (3,) for one perturbation, (N, 3) for several.

    Raises
    ------
    ParameterError
        On unknown keys, wrong shapes or non-finite factors.

    Examples
    --------
    >>> from auvlib.uncertain.uncertainty import as_factor_array
    >>> as_factor_array({"Mqdot": 1.25}).tolist()
    [1.0, 1.25, 1.0]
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
    """ρ = (I_yy − M_q̇)/(I_yy − M_q̇ f2) from Table 1 (1 at the nominal point).

    Parameters
    ----------
    f_qdot : float or array_like
        Factor(s) f2 on M_q̇.

    Returns
    -------
    numpy.ndarray
        ρ, same shape as ``f_qdot``.

    Raises
    ------
    ParameterError
        If a factor makes the pitch inertia I_yy − M_q̇ f2 zero or negative.
    """
    tp = table1_params()
    m0 = tp.Iyy - tp.Mqdot
    m = tp.Iyy - tp.Mqdot * np.asarray(f_qdot, float)
    if np.any(m <= 0):
        raise ParameterError("factors: M_qdot factor makes the pitch inertia I_yy − M_qdot non-positive")
    return m0 / m


def plant_coefficients(factors=None):
    """Coefficients (b, a1, a0) of θ/δs = b/(s² + a1 s + a0) (eq. 9) for N perturbations.

    Vectorised form of :func:`perturbed_plant` for the batched code of
    :mod:`auvlib.uncertain.montecarlo`.

    Parameters
    ----------
    factors : dict, sequence of dicts or array (3,) / (N, 3)
        Multiplicative factors (see the module notes); ``None`` is nominal.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``b`` (rad/s² per rad), ``a1`` (1/s), ``a0`` (1/s²), each of shape (N,) (or ()
        for one perturbation).  ``b`` is the pitch numerator (negative: eq. 9); the
        depth plant is z/δs = −U b/(s (s² + a1 s + a0)).

    Raises
    ------
    ParameterError
        As :func:`as_factor_array`, or for a non-positive pitch inertia.

    Examples
    --------
    >>> from auvlib.uncertain import plant_coefficients, vertex_factors
    >>> b, a1, a0 = plant_coefficients()  # the printed eq. 9
    >>> float(b), float(a1), float(a0)
    (-4.16, 0.82, 0.69)
    >>> plant_coefficients(vertex_factors())[0].shape
    (8,)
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
    """Perturbed pitch transfer function θ/δs (eq. 8–9).

    Parameters
    ----------
    factors : dict or array (3,), optional
        One perturbation; ``None`` gives :func:`auvlib.base.model.pitch_tf`.

    Returns
    -------
    control.TransferFunction
        b/(s² + a1 s + a0), see :func:`plant_coefficients`.

    Raises
    ------
    ParameterError
        For more than one perturbation, or as :func:`as_factor_array`.
    """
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
        −U b / (s³ + a1 s² + a0 s) (m per rad), see the module notes for b, a1, a0.

    Raises
    ------
    ParameterError
        For a bad speed, more than one perturbation, unknown keys or non-finite
        factors, or a non-positive pitch inertia.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.base import depth_plant
    >>> from auvlib.uncertain import perturbed_plant
    >>> G0, G = perturbed_plant(), perturbed_plant({"Mdelta": 1.2})  # +20 % fin moment
    >>> bool(np.array_equal(G0.den[0][0], depth_plant().den[0][0]))
    True
    >>> float(G.num[0][0][-1] / G0.num[0][0][-1])
    1.2
    >>> perturbed_plant({"Mq": 1.1})
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: factors: unknown parameter(s) ['Mq']; ...
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _scalar_coefficients(factors)
    return ct.tf([-U * b], [1.0, a1, a0, 0.0])


def perturbed_state_space(factors=None, speed=None) -> ct.StateSpace:
    """Perturbed depth-plane state-space model (eq. 6–7) with outputs ``[z, θ]``.

    Used for the pitch response (Fig. 11) of perturbed plants.

    Parameters
    ----------
    factors : dict or array (3,), optional
        One perturbation; ``None`` is nominal, equal to
        :func:`auvlib.base.model.depth_plane_ss` (printed eq. 7 with A(2,3) = −U).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    control.StateSpace
        States ``[q, z, theta]`` (rad/s, m, rad), input ``delta_s`` (rad), outputs
        ``[z, theta]``.

    Raises
    ------
    ParameterError
        As :func:`perturbed_plant`.

    Examples
    --------
    >>> from auvlib.uncertain import perturbed_state_space
    >>> sys = perturbed_state_space({"Mqdot": 1.25})
    >>> sys.state_labels, sys.output_labels
    (['q', 'z', 'theta'], ['z', 'theta'])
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
    factors ``fi = 1 + ri δi``.  Built by :func:`plant_lft`.

    Derivation (states ``[q, z, θ]``, printed coefficients b, a1, a0, ρ as in
    the module notes, c = −M_q̇ r2/(I_yy − M_q̇))::

        I_yy − M_q̇ f2 = (I_yy − M_q̇)(1 + c δ2),  so  ρ = 1/(1 + c δ2)
        v  = −a1 q − a0 θ + b δs + w1 + w3          (w1 = δ1 z1, w3 = δ3 z3)
        q̇  = ρ v = v + w2,  w2 = δ2 z2,  z2 = −c (v + w2)
        z1 = r1 b δs,   z3 = −r3 a0 θ,   ż = −U θ,   θ̇ = q

    Each parameter enters once, so every block is a 1×1 real scalar
    (k1 = k2 = k3 = 1); the inertia enters through the feedback ``z2 = −c(v + w2)``,
    an exact LFT of 1/(1 + c δ2), well posed for ``|δ2| < 1/c``.

    Parameters
    ----------
    P : control.StateSpace
        The generalised plant above (states ``[q, z, theta]``).
    block_sizes : tuple of int
        Sizes of the repeated real scalar blocks (all 1 here).
    c : float
        Inertia coefficient c above (dimensionless).

    Attributes
    ----------
    n_delta : int
        Size of Δ, the sum of ``block_sizes``.
    """

    P: ct.StateSpace
    block_sizes: tuple[int, ...]
    c: float

    @property
    def n_delta(self) -> int:
        """Size of Δ (int), the sum of ``block_sizes``."""
        return int(sum(self.block_sizes))


def plant_lft(speed=None) -> PlantLFT:
    """The uncertain plant as an LFT in the normalised real parameters (Section 3, Fig. 1).

    Parameters
    ----------
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    PlantLFT
        ``P`` from ``[w1, w2, w3, δs]`` to ``[z1, z2, z3, z, θ]`` with Δ = diag(δ1, δ2, δ3),
        see :class:`PlantLFT` for the derivation.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    Closing Δ at a point of the box gives the perturbed plant of that point:

    >>> import numpy as np
    >>> from auvlib.uncertain import perturbed_state_space, plant_lft, uncertainty_box
    >>> from auvlib.uncertain.uncertainty import close_delta
    >>> lft = plant_lft()
    >>> lft.P.ninputs, lft.P.noutputs, lft.block_sizes
    (4, 5, (1, 1, 1))
    >>> delta = [0.5, -0.3, 1.0]
    >>> s = 1j * np.array([0.1, 1.0, 10.0])
    >>> G1 = close_delta(lft, delta)(s)
    >>> G2 = perturbed_state_space(uncertainty_box().to_factors(delta))(s)
    >>> bool(np.max(np.abs(G1 - G2)) < 1e-9 * np.max(np.abs(G2)))
    True
    """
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

    Parameters
    ----------
    lft : PlantLFT
        From :func:`plant_lft`.
    delta : array_like
        Normalised parameters δ, one per block.

    Returns
    -------
    control.StateSpace
        From δs to ``[z, θ]``.

    Raises
    ------
    ParameterError
        If ``delta`` does not have one value per block.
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
