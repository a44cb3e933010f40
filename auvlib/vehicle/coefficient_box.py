"""The REMUS 100 coefficient-uncertainty box: how wrong Prestero's coefficients may be.

``data/remus_box.json`` lists nine parameters, each with a range and its reason: the fin's
lift and moment (0.5–1.2 × Prestero's), the share of the Munk moment in M_uw (0–100 %),
the metacentric height z_G (1–3 cm), heave and pitch damping and added mass (±30 %), the
servo lag (0.05–0.2 s) and the forward speed (±10 % of the speed the autopilot is
scheduled for).  A *sample* is a dict ``{name: value}`` of the nine; ``RemusBox.vehicle``
turns it into the :class:`~auvlib.vehicle.remus.Remus100` it describes.  The box is far wider than the
paper's Section 6 box (M_δs ±20 %, M_q̇ and M_θ ±25 %): published REMUS 100 models
disagree by that much.

Examples
--------
>>> from auvlib.vehicle.coefficient_box import remus_box
>>> box = remus_box()
>>> [p.name for p in box.parameters][:3]
['fin', 'munk', 'zG']
>>> veh = box.vehicle(box.nominal(), speed=1.0)
>>> veh.params.Muw, veh.servo_tau
(24.0, 0.1)
>>> len(box.vertices())
512
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, replace
from functools import cache

import numpy as np

from ..base.errors import ParameterError
from ..base.params import DATA_DIR
from ..base.validate import _finite_float, _show, check_count

__all__ = ["BoxParameter", "RemusBox", "remus_box"]

_KINDS = ("factor", "munk_fraction", "value", "servo_tau", "speed_factor")

#: Relative slack when checking that a sample lies in the box (values typed on a command line).
_INSIDE_RTOL = 1e-9


@dataclass(frozen=True)
class BoxParameter:
    """One uncertain parameter of the box (an entry of ``data/remus_box.json``).

    Parameters
    ----------
    name, label : str
        Key of the parameter in a sample, and a description for tables and messages.
    kind : str
        ``"factor"`` multiplies the listed coefficients; ``"munk_fraction"`` sets
        M_uw = (M_uw − M_uwa) + f·M_uwa; ``"value"`` sets the coefficient; ``"servo_tau"``
        is the servo lag in s; ``"speed_factor"`` multiplies the scheduled speed.
    coefficients : tuple of str
        The :class:`~auvlib.vehicle.remus.RemusParams` fields it changes.
    low, high, nominal : float
        Range and Prestero's value (unit of the kind: a factor, a fraction, m or s).
    reason : str
        Why the range is what it is (from the data file).

    Examples
    --------
    >>> from auvlib.vehicle.coefficient_box import remus_box
    >>> fin = remus_box().parameter("fin")
    >>> fin.kind, fin.coefficients, (fin.low, fin.high)
    ('factor', ('Zuuds', 'Muuds'), (0.5, 1.2))
    """

    name: str
    label: str
    kind: str
    coefficients: tuple
    low: float
    high: float
    nominal: float
    reason: str


@dataclass(frozen=True)
class RemusBox:
    """The box: its parameters and the seed of its Monte Carlo samples (made by :func:`remus_box`).

    Parameters
    ----------
    parameters : tuple of BoxParameter
        The nine parameters, in the order of ``data/remus_box.json``.
    seed : int
        Default seed of :meth:`samples`.

    Attributes
    ----------
    names : tuple of str
        The parameter names.

    Examples
    --------
    >>> from auvlib.vehicle.coefficient_box import remus_box
    >>> box = remus_box()
    >>> s = box.samples(2)
    >>> len(s), sorted(s[0]) == sorted(box.names)
    (2, True)
    >>> box.as_array(s).shape
    (2, 9)
    >>> box.params({**box.nominal(), "fin": 0.5}).Muuds  # half Prestero's fin moment
    -3.075
    """

    parameters: tuple
    seed: int

    @property
    def names(self) -> tuple:
        """Parameter names, in the box's order (tuple of str)."""
        return tuple(p.name for p in self.parameters)

    def parameter(self, name: str) -> BoxParameter:
        """The parameter called ``name`` (``BoxParameter``); ParameterError if there is none."""
        for p in self.parameters:
            if p.name == name:
                return p
        raise ParameterError(f"sample: unknown box parameter {name!r}; the box has {', '.join(self.names)}")

    def nominal(self) -> dict:
        """Prestero's vehicle at the scheduled speed, as a sample (dict of the nominal values)."""
        return {p.name: p.nominal for p in self.parameters}

    def vertices(self) -> list[dict]:
        """Every corner of the box (2⁹ = 512 samples, list of dict), in a fixed order (last parameter fastest)."""
        lows_highs = [(p.low, p.high) for p in self.parameters]
        return [dict(zip(self.names, v, strict=True)) for v in itertools.product(*lows_highs)]

    def samples(self, n: int, seed=None) -> list[dict]:
        """``n`` samples drawn uniformly and independently in every parameter.

        Parameters
        ----------
        n : int
            Number of samples (>= 1).
        seed : int, optional
            A whole number; default the box's seed in ``data/remus_box.json``.  It fixes
            the draw: the same seed gives the same samples on every machine.

        Returns
        -------
        list of dict
            One sample per entry.

        Raises
        ------
        ParameterError
            For a bad ``n`` or ``seed``.
        """
        n = check_count(n, "samples")
        seed = self.seed if seed is None else seed
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ParameterError(f"seed: expected a whole number >= 0, got {_show(seed)}")
        u = np.random.default_rng(int(seed)).random((n, len(self.parameters)))
        lo = np.array([p.low for p in self.parameters])
        hi = np.array([p.high for p in self.parameters])
        x = lo + u * (hi - lo)
        return [dict(zip(self.names, map(float, row), strict=True)) for row in x]

    def check_sample(self, sample) -> dict:
        """The sample as floats, every parameter present and inside its range.

        Parameters
        ----------
        sample : dict
            ``{name: value}`` of every box parameter.

        Returns
        -------
        dict
            The same keys, float values.

        Raises
        ------
        ParameterError
            For a non-dict, an unknown or missing parameter, or a value outside its range
            (beyond a relative slack of 1e-9).

        Examples
        --------
        >>> from auvlib.vehicle.coefficient_box import remus_box
        >>> box = remus_box()
        >>> box.check_sample({**box.nominal(), "fin": 2.0})
        Traceback (most recent call last):
            ...
        auvlib.base.errors.ParameterError: sample['fin']: must be in [0.5, 1.2] (...), got
        2.0
        """
        if not isinstance(sample, dict):
            raise ParameterError(f"sample: expected a dict of the box parameters, got {_show(sample)}")
        unknown = [k for k in sample if k not in self.names]
        if unknown:
            raise ParameterError(
                f"sample: unknown box parameter(s) {_show(unknown)}; the box has {', '.join(self.names)}"
            )
        out = {}
        for p in self.parameters:
            if p.name not in sample:
                raise ParameterError(f"sample: missing {p.name!r} ({p.label})")
            x = _finite_float(sample[p.name], f"sample[{p.name!r}]", "a number")
            slack = _INSIDE_RTOL * max(abs(p.low), abs(p.high))
            if not p.low - slack <= x <= p.high + slack:
                raise ParameterError(
                    f"sample[{p.name!r}]: must be in [{p.low:g}, {p.high:g}] ({p.label}), got {_show(x)}"
                )
            out[p.name] = x
        return out

    def params(self, sample):
        """The :class:`~auvlib.vehicle.remus.RemusParams` of a sample (the coefficients it changes).

        Parameters
        ----------
        sample : dict
            A sample of the box (checked by :meth:`check_sample`).

        Returns
        -------
        RemusParams
            Prestero's coefficients with those of the sample replaced.
        """
        from .remus import remus_params

        s = self.check_sample(sample)
        base = remus_params()
        new = {}
        for p in self.parameters:
            x = s[p.name]
            if p.kind == "factor":
                for c in p.coefficients:
                    new[c] = getattr(base, c) * x
            elif p.kind == "munk_fraction":
                new["Muw"] = (base.Muw - base.Muwa) + x * base.Muwa
            elif p.kind == "value":
                for c in p.coefficients:
                    new[c] = x
        return replace(base, **new)

    def vehicle(self, sample, speed: float, fin_limit_deg: float = 15.0, fin_rate_deg_s=None):
        """The :class:`~auvlib.vehicle.remus.Remus100` of ``sample`` when the autopilot is scheduled at ``speed``.

        Parameters
        ----------
        sample : dict
            A sample of the box (checked by :meth:`check_sample`).
        speed : float
            The scheduled speed (m/s); the vehicle flies at ``speed_factor`` times it.
        fin_limit_deg : float
            Fin angle limit (deg).
        fin_rate_deg_s : float, optional
            Fin rate limit (deg/s); default that of ``data/remus100.json``.

        Returns
        -------
        Remus100

        Raises
        ------
        ParameterError
            For a bad sample, speed or fin argument.

        Examples
        --------
        >>> from auvlib.vehicle.coefficient_box import remus_box
        >>> box = remus_box()
        >>> box.vehicle({**box.nominal(), "speed_factor": 1.1}, speed=1.0).speed
        1.1
        """
        from ..base.validate import check_speed
        from .remus import Remus100

        speed = check_speed(speed)
        s = self.check_sample(sample)
        by_kind = {p.kind: s[p.name] for p in self.parameters if p.kind in ("servo_tau", "speed_factor")}
        return Remus100(
            speed=speed * by_kind.get("speed_factor", 1.0),
            fin_limit_deg=fin_limit_deg,
            fin_rate_deg_s=fin_rate_deg_s,
            servo_tau=by_kind.get("servo_tau"),
            params=self.params(s),
        )

    def as_array(self, samples) -> np.ndarray:
        """Samples as an (n, 9) array (numpy.ndarray), columns in :attr:`names` order; each checked."""
        return np.array([[self.check_sample(s)[k] for k in self.names] for s in samples], dtype=float)


def _load(path) -> RemusBox:
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    params = []
    for e in data["parameters"]:
        if e["kind"] not in _KINDS:
            raise ParameterError(f"{path.name}: parameter {e['name']!r} has unknown kind {e['kind']!r}")
        lo, hi, nom = float(e["low"]), float(e["high"]), float(e["nominal"])
        if not lo < hi or not lo <= nom <= hi:
            raise ParameterError(f"{path.name}: parameter {e['name']!r} needs low < high and nominal inside")
        params.append(
            BoxParameter(e["name"], e["label"], e["kind"], tuple(e["coefficients"]), lo, hi, nom, e["reason"])
        )
    return RemusBox(tuple(params), int(data["seed"]))


@cache
def remus_box() -> RemusBox:
    """The REMUS 100 coefficient box of ``data/remus_box.json`` (cached).

    Returns
    -------
    RemusBox
        Nine parameters with their ranges, and the seed of its samples.

    Raises
    ------
    ParameterError
        If the data file has an unknown kind or a range without its nominal value.

    Examples
    --------
    >>> from auvlib.vehicle.coefficient_box import remus_box
    >>> box = remus_box()
    >>> len(box.parameters), len(box.vertices())
    (9, 512)
    """
    return _load(DATA_DIR / "remus_box.json")
