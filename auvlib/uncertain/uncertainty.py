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

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

import numpy as np

from ..base.errors import ParameterError
from ..base.params import model_data, table1_params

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
            Perturbation(s), see ``as_factor_array``.

        Returns
        -------
        numpy.ndarray
            Shape (3,) or (N, 3).

        Raises
        ------
        ParameterError
            As ``as_factor_array``.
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
            Perturbation(s), see ``as_factor_array``.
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
            Perturbation(s), see ``as_factor_array``.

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
        ``UncertaintyBox.sample``).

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
        according to bit i of k (see ``UncertaintyBox.vertices``).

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


__all__ = [
    "PARAMETER_NAMES",
    "UncertainParameter",
    "UncertaintyBox",
    "uncertainty_box",
    "uncertain_parameters",
    "sample_factors",
    "vertex_factors",
    "as_factor_array",
]
