"""The parameters a reader may change, in one place for every chapter.

Every chapter whose content depends on the design starts with the same cell, tagged
``parameters`` (papermill overrides any of its names)::

    W1, W2, W3 = PAPER.W1, PAPER.W2, PAPER.W3
    speed, backoff, fin_limit_deg = PAPER.speed, PAPER.backoff, PAPER.fin_limit_deg

and then builds ``study = StudyParameters.from_values(W1=W1, ...)``, which checks the
values with the same checks and messages as ``python -m auvlib design`` (numpy only, no
solver). The designs are computed once per parameter set and process
(:func:`hinf_design_for`, :func:`h2_design_for`, :func:`mixed_design_for`).

The defaults, :data:`PAPER`, come from ``data/weights.json``: the weights of eq. 18, the
speed of eq. 11, the study's back-off factor and the fin travel used in the plots.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from functools import cache

from ..base.errors import ParameterError
from ..base.params import study_defaults

#: Names of the parameters, in the order of the ``parameters`` cell and of ``data/weights.json``.
PARAMETER_NAMES = ("W1", "W2", "W3", "speed", "backoff", "fin_limit_deg")

_LABELS = {
    "W1": "W1",
    "W2": "W2",
    "W3": "W3",
    "speed": "speed U (m/s)",
    "backoff": "back-off γ/γ_opt",
    "fin_limit_deg": "fin limit (deg)",
}


def _expression(x) -> str:
    """A weight as the expression string the CLI would print (numbers as ``%g``)."""
    if isinstance(x, bool):
        raise ParameterError(f"weight: expected an expression in s or a number, not {x!r}")
    if isinstance(x, (int, float)):
        return f"{x:g}"
    return " ".join(str(x).split())


def check_fin_limit(value) -> float:
    """Fin travel in degrees: 0 < limit ≤ 90 (the limit drawn in the plots)."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"fin_limit_deg: expected a number of degrees, not {value!r}") from None
    if not math.isfinite(x) or not 0.0 < x <= 90.0:
        raise ParameterError(f"fin_limit_deg: must satisfy 0 < limit <= 90 degrees, got {value!r}")
    return x


@dataclass(frozen=True)
class StudyParameters:
    """One set of the study's parameters (hashable: designs are cached per set).

    Attributes
    ----------
    W1, W2, W3 : str
        Mixed-sensitivity weights (eq. 18) as expressions in ``s``.
    speed : float
        Forward speed U in m/s (eq. 10–11).
    backoff : float
        γ = backoff · γ_opt for the H∞ design (≥ 1).
    fin_limit_deg : float
        Stern-plane travel drawn in the plots and used by the fin-limited simulations.
    """

    W1: str
    W2: str
    W3: str
    speed: float
    backoff: float
    fin_limit_deg: float

    @classmethod
    def from_values(cls, **given) -> StudyParameters:
        """Check and normalise parameters; a name not given (or ``None``) takes its default.

        Raises
        ------
        auvlib.base.errors.ParameterError, auvlib.base.errors.WeightError
            One line naming the parameter, before anything is solved.

        Examples
        --------
        >>> StudyParameters.from_values(W2=0.01).differences()
        {'W2': ('0.001', '0.01')}
        """
        from ..base.validate import check_backoff, check_speed
        from ..control.weights import check_weights

        unknown = sorted(set(given) - set(PARAMETER_NAMES))
        if unknown:
            raise ParameterError(f"{unknown[0]}: not a parameter of the study (one of {', '.join(PARAMETER_NAMES)})")
        base = study_defaults()
        v = {k: base[k] if given.get(k) is None else given[k] for k in PARAMETER_NAMES}
        W = {k: _expression(v[k]) for k in ("W1", "W2", "W3")}
        check_weights(W["W1"], W["W2"], W["W3"], plant_relative_degree=3)
        return cls(
            **W,
            speed=check_speed(v["speed"]),
            backoff=check_backoff(v["backoff"]),
            fin_limit_deg=check_fin_limit(v["fin_limit_deg"]),
        )

    def as_dict(self) -> dict:
        """The parameters as a plain dict (the keys of ``data/weights.json``)."""
        return asdict(self)

    def differences(self) -> dict:
        """``{name: (paper's value, this value)}`` for every parameter that differs from :data:`PAPER`."""
        paper = _paper()
        out = {}
        for f in fields(self):
            a, b = getattr(paper, f.name), getattr(self, f.name)
            same = a.replace(" ", "") == b.replace(" ", "") if isinstance(a, str) else math.isclose(a, b, rel_tol=1e-12)
            if not same:
                out[f.name] = (f"{a:g}" if isinstance(a, float) else a, f"{b:g}" if isinstance(b, float) else b)
        return out

    @property
    def is_paper(self) -> bool:
        """True when every parameter is the paper's (the main book)."""
        return not self.differences()

    def describe_differences(self) -> str:
        """One line for a banner: ``W2 = 0.01 (paper: 0.001); speed U (m/s) = 2 (paper: 1)``."""
        return "; ".join(f"{_LABELS[k]} = {b} (paper: {a})" for k, (a, b) in self.differences().items())

    def variant_note(self) -> str:
        """Markdown that says whether this is the paper's design, and if not, what differs."""
        if self.is_paper:
            return "These are the paper's parameters (`data/weights.json`): the eq. 18 weights at U = 1 m/s."
        return (
            f"**This is not the paper's design.** Parameters that differ: {self.describe_differences()}. "
            "The paper's values below are still those of the paper's own design, so a row that is "
            "reproduced with the paper's parameters need not be reproduced here."
        )

    def weights(self):
        """The weights as :class:`auvlib.control.weights.Weights`."""
        from ..control.weights import make_weights

        return make_weights(self.W1, self.W2, self.W3, plant_relative_degree=3)

    def plant(self):
        """The depth plant G(s) at this speed (eq. 9–11)."""
        from ..base.model import depth_plant

        return depth_plant(speed=self.speed)

    def plant_ss(self):
        """The depth-plane state-space model at this speed, outputs ``[z, θ]`` (eq. 6–7)."""
        from ..base.model import depth_plane_ss

        return depth_plane_ss(speed=self.speed)


def load_parameters_file(path) -> dict:
    """Parameters from a JSON file with (some of) the keys of ``data/weights.json``.

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``PARAMS: ...`` when the file cannot be read, is not a JSON object, or has a key
        that is not a parameter; the values are checked by :meth:`StudyParameters.from_values`.
    """
    import json

    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError, RecursionError) as e:
        why = " ".join(str(e).split())[:120] or type(e).__name__
        raise ParameterError(f"PARAMS: cannot read {str(path)!r}: {why}") from None
    if not isinstance(data, dict):
        raise ParameterError(f"PARAMS: expected a JSON object with keys {', '.join(PARAMETER_NAMES)}")
    data = {k: v for k, v in data.items() if not str(k).startswith("_")}
    unknown = sorted(set(data) - set(PARAMETER_NAMES))
    if unknown:
        raise ParameterError(f"PARAMS: {unknown[0]!r} is not a parameter (one of {', '.join(PARAMETER_NAMES)})")
    return data


@cache
def _paper() -> StudyParameters:
    return StudyParameters.from_values()


def paper_parameters() -> StudyParameters:
    """The paper's parameter set (the defaults of ``data/weights.json``)."""
    return _paper()


@cache
def hinf_design_for(p: StudyParameters):
    """The mixed-sensitivity H∞ design of Section 5 for parameters ``p``."""
    from ..control.synthesis import hinf_design

    return hinf_design(p.plant(), p.weights(), backoff=p.backoff)


@cache
def h2_design_for(p: StudyParameters):
    """The H2 (LQG) design of Section 6 on the same generalised plant."""
    from ..control.synthesis import h2_design

    return h2_design(p.plant(), p.weights())


@cache
def mixed_design_for(p: StudyParameters):
    """The mixed H2/H∞ design with all channels in both objectives, α = β = 1 (robustness chapter)."""
    from ..control.mixed import mixed_design

    return mixed_design(p.plant(), p.weights())


class _Defaults:
    """Attribute access to the defaults for the ``parameters`` cells (``PAPER.W1`` …)."""

    def __getattr__(self, name):
        if name not in PARAMETER_NAMES:
            raise AttributeError(name)
        return getattr(_paper(), name)


#: The paper's parameters, for the ``parameters`` cell of each chapter.
PAPER = _Defaults()


@cache
def design_figures_of_merit(p: StudyParameters) -> dict:
    """The numbers a reader compares between two designs (the comparison page of a re-run).

    γ_opt and γ of the H∞ design, its controller order, the nominal unit-step metrics on the
    exact plant (overshoot, 10–90 % rise, 2 % settling, z(30 s), peak fin angle), ‖S‖∞ and its
    frequency, the sampled (2000 samples) and optimised worst-case ‖S‖∞ over the uncertainty
    box, and the µ robust-stability margin k_m.
    """
    import numpy as np

    from ..base.model import depth_plane_ss
    from ..base.params import model_data
    from ..control.analysis import closed_loop_step, sensitivity_peak, step_metrics
    from ..uncertain.robust import robust_report

    d = hinf_design_for(p)
    step = closed_loop_step(d.K, depth_plane_ss(speed=p.speed))
    m = step_metrics(step["t"], step["z"], step["u"])
    ms, wms = sensitivity_peak(d.plant, d.K)
    rob = robust_report(d.K, samples=2000, seed=model_data()["seed"], speed=p.speed)
    return {
        "gamma_opt": d.gamma_opt,
        "gamma": d.gamma,
        "controller_order": d.controller_order,
        "overshoot": m.overshoot,
        "rise_time": m.rise_time,
        "settling_time": m.settling_time,
        "final_value": m.final_value,
        "peak_fin_deg": float(np.degrees(m.peak_control)),
        "sensitivity_peak": ms,
        "sensitivity_peak_frequency": wms,
        "sampled_worst_sensitivity_peak": rob["worst_sensitivity_peak"],
        "optimised_worst_sensitivity_peak": rob["optimised_worst_sensitivity_peak"],
        "robust_margin": rob["robust_stability_margin"],
        "step": step,
    }


#: Rows of :func:`comparison_table`: key, label, unit, kind of digits (:mod:`auvlib.base.digits`).
COMPARISON_ROWS = (
    ("gamma_opt", "γ_opt", "—", "robust"),
    ("gamma", "γ (back-off · γ_opt)", "—", "robust"),
    ("controller_order", "controller order", "states", None),
    ("overshoot", "overshoot, 1 m step", "%", "controller"),
    ("rise_time", "rise time 10–90 %", "s", "controller"),
    ("settling_time", "settling time (2 %)", "s", "fast"),
    ("final_value", "z(30 s), 1 m step", "m", "robust"),
    ("peak_fin_deg", "peak fin angle, 1 m step", "deg", "controller"),
    ("sensitivity_peak", "‖S‖∞", "—", "robust"),
    ("sensitivity_peak_frequency", "frequency of ‖S‖∞", "rad/s", "controller"),
    ("sampled_worst_sensitivity_peak", "worst ‖S‖∞, 2000 samples", "—", "robust"),
    ("optimised_worst_sensitivity_peak", "worst ‖S‖∞, optimised over the box", "—", "robust"),
    ("robust_margin", "µ margin k_m (box scaling)", "—", "controller"),
)


def comparison_table(designs: dict):
    """This design against the paper's, side by side.

    Parameters
    ----------
    designs : dict
        ``{column label: StudyParameters}``, e.g. ``{"paper": paper_parameters(), "this design": p}``.

    Returns
    -------
    pandas.DataFrame
        One row per quantity of :data:`COMPARISON_ROWS` (columns ``quantity``, ``unit`` and
        one per design), values formatted with :func:`auvlib.base.digits.shown`.
    """
    import pandas as pd

    from ..base.digits import shown

    merit = {label: design_figures_of_merit(p) for label, p in designs.items()}
    rows = []
    for key, label, unit, kind in COMPARISON_ROWS:
        row = {"quantity": label, "unit": unit}
        for col, m in merit.items():
            x = m[key]
            row[col] = str(int(x)) if kind is None else shown(x, kind)
        rows.append(row)
    return pd.DataFrame(rows)
