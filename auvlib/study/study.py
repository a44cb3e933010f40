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
    """Fin travel in degrees: 0 < limit ≤ 90 (the limit drawn in the plots).

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``fin_limit_deg: ...`` for anything else.
    """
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

    Build it with :meth:`from_values`, which checks and normalises every value the way
    ``python -m auvlib design`` does; the constructor itself checks nothing. The
    instance is frozen and hashable, so :func:`hinf_design_for`, :func:`h2_design_for`,
    :func:`mixed_design_for` and :func:`design_figures_of_merit` compute each design
    once per parameter set and process.

    Parameters
    ----------
    W1, W2, W3 : str
        Mixed-sensitivity weights of eq. 17 (the paper's values are eq. 18) as
        expressions in ``s``, written as the command line prints them.
    speed : float
        Forward speed U in m/s (eq. 6 and 10; the paper's design is at U = 1 m/s, eq. 11).
    backoff : float
        The H∞ design's level γ = ``backoff`` · γ_opt (≥ 1, Section 5).
    fin_limit_deg : float
        Stern-plane travel in degrees, drawn in the plots and used by the fin-limited
        simulations (not from the paper).

    Attributes
    ----------
    W1, W2, W3 : str
        The weights, as given.
    speed : float
        Forward speed U (m/s).
    backoff : float
        γ / γ_opt of the H∞ design.
    fin_limit_deg : float
        Stern-plane travel (deg).
    is_paper : bool
        Whether every parameter is the paper's (:data:`PAPER`).

    See Also
    --------
    paper_parameters : The paper's set.
    load_parameters_file : Values from a JSON file, for :meth:`from_values`.

    Examples
    --------
    >>> from auvlib.study import StudyParameters, paper_parameters
    >>> p = StudyParameters.from_values(speed=2)
    >>> p.speed, p.W2, p.is_paper
    (2.0, '0.001', False)
    >>> p.differences()
    {'speed': ('1', '2')}
    >>> paper_parameters().is_paper
    True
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

        The weights are checked for the mixed-sensitivity problem of eq. 17 on the
        third-order depth plant (proper, stable, W1 S and W3 T realisable), the speed, the
        back-off and the fin limit with the command line's checks and messages: an error
        is one line that starts with the parameter's name, raised before anything is
        solved. Numbers given for a weight become expressions (``%g``), so ``W2=0.01`` and
        ``W2="0.01"`` are the same set.

        Parameters
        ----------
        **given
            Any of :data:`PARAMETER_NAMES`: ``W1``, ``W2``, ``W3`` (expressions in ``s``
            or numbers), ``speed`` (m/s), ``backoff`` (γ/γ_opt), ``fin_limit_deg`` (deg).
            A name not given, or given as ``None``, takes the paper's value (:data:`PAPER`).

        Returns
        -------
        StudyParameters
            The checked, normalised set.

        Raises
        ------
        auvlib.base.errors.ParameterError
            A name that is not a parameter, a weight that is neither an expression nor a
            number, a speed that is not positive or beyond the model's range, a back-off
            below 1 (or absurdly large), a fin limit outside (0, 90] degrees.
        auvlib.base.errors.WeightError
            A weight that is improper or violates the mixed-sensitivity assumptions.
        auvlib.base.errors.ExpressionError
            A weight expression that cannot be parsed.

        Examples
        --------
        >>> from auvlib.study import StudyParameters
        >>> StudyParameters.from_values(W2=0.01).differences()
        {'W2': ('0.001', '0.01')}
        >>> StudyParameters.from_values(W1="40 / (s^2 + 4*s + 3)", speed=None).is_paper
        True
        >>> StudyParameters.from_values(speed=-1)
        Traceback (most recent call last):
        ...
        auvlib.base.errors.ParameterError: speed: must be a positive forward speed in m/s,
        got -1
        >>> StudyParameters.from_values(W1="s")
        Traceback (most recent call last):
        ...
        auvlib.base.errors.WeightError: W1: must be proper (numerator degree 1 > denominator
        degree 0)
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
        """The parameters as a plain dict (the keys of ``data/weights.json``).

        Returns
        -------
        dict
            ``{name: value}`` for every name of :data:`PARAMETER_NAMES`, in that order; a
            JSON file of it is read back by :func:`load_parameters_file`.

        Examples
        --------
        >>> from auvlib.study import paper_parameters
        >>> d = paper_parameters().as_dict()
        >>> list(d)
        ['W1', 'W2', 'W3', 'speed', 'backoff', 'fin_limit_deg']
        >>> d["W1"], d["speed"]
        ('40/(s^2+4*s+3)', 1.0)
        """
        return asdict(self)

    def differences(self) -> dict:
        """``{name: (paper's value, this value)}`` for every parameter that differs from :data:`PAPER`.

        Weights are compared as expressions with the spaces removed, numbers to 1e-12
        relative, so the same value written differently is no difference.

        Returns
        -------
        dict
            ``{name: (paper's value, this value)}``, both as strings (numbers in ``%g``),
            in the order of :data:`PARAMETER_NAMES`; empty for the paper's set.

        Examples
        --------
        >>> from auvlib.study import StudyParameters
        >>> StudyParameters.from_values(W2=0.01, speed=2).differences()
        {'W2': ('0.001', '0.01'), 'speed': ('1', '2')}
        >>> StudyParameters.from_values(W3="(s^2 + 5*s + 8)/200").differences()
        {}
        """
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
        """True when every parameter is the paper's (the main book).

        Examples
        --------
        >>> from auvlib.study import StudyParameters
        >>> (
        ...     StudyParameters.from_values().is_paper,
        ...     StudyParameters.from_values(backoff=1.1).is_paper,
        ... )
        (True, False)
        """
        return not self.differences()

    def describe_differences(self) -> str:
        """One line for a banner: ``W2 = 0.01 (paper: 0.001); speed U (m/s) = 2 (paper: 1)``.

        Returns
        -------
        str
            The differences of :meth:`differences`, labelled with units and joined by
            ``"; "``; empty for the paper's set.

        Examples
        --------
        >>> from auvlib.study import StudyParameters
        >>> StudyParameters.from_values(W2=0.01, speed=2).describe_differences()
        'W2 = 0.01 (paper: 0.001); speed U (m/s) = 2 (paper: 1)'
        """
        return "; ".join(f"{_LABELS[k]} = {b} (paper: {a})" for k, (a, b) in self.differences().items())

    def variant_note(self) -> str:
        """Markdown that says whether this is the paper's design, and if not, what differs.

        Returns
        -------
        str
            One paragraph of Markdown for the top of a chapter: the paper's parameters, or
            a bold warning with :meth:`describe_differences` and a reminder that the
            paper's values stay those of the paper's own design.

        Examples
        --------
        >>> from auvlib.study import StudyParameters
        >>> print(StudyParameters.from_values().variant_note())
        These are the paper's parameters (`data/weights.json`): the eq. 18 weights at U = 1
        m/s.
        >>> StudyParameters.from_values(speed=2).variant_note().startswith(
        ...     "**This is not the paper's design.**"
        ... )
        True
        """
        if self.is_paper:
            return "These are the paper's parameters (`data/weights.json`): the eq. 18 weights at U = 1 m/s."
        return (
            f"**This is not the paper's design.** Parameters that differ: {self.describe_differences()}. "
            "The paper's values below are still those of the paper's own design, so a row that is "
            "reproduced with the paper's parameters need not be reproduced here."
        )

    def weights(self):
        """The weights as :class:`~auvlib.control.weights.Weights` (eq. 17; eq. 18 for the paper's set).

        Returns
        -------
        auvlib.control.weights.Weights
            W1, W2 and W3 as transfer functions, checked for the third-order depth plant.

        Examples
        --------
        >>> from auvlib.study import paper_parameters
        >>> w = paper_parameters().weights()
        >>> w.W1.num[0][0].tolist(), w.W1.den[0][0].tolist()
        ([40.0], [1.0, 4.0, 3.0])
        """
        from ..control.weights import make_weights

        return make_weights(self.W1, self.W2, self.W3, plant_relative_degree=3)

    def plant(self):
        """The depth plant G(s) = z/δs at this speed (eq. 9–10; eq. 11 at U = 1 m/s).

        Returns
        -------
        control.TransferFunction
            :func:`~auvlib.base.model.depth_plant` at ``speed``: the pitch dynamics of
            eq. 9 in series with −U/s.

        Examples
        --------
        >>> from auvlib.study import paper_parameters
        >>> G = paper_parameters().plant()
        >>> G.num[0][0].tolist(), G.den[0][0].tolist()
        ([4.16], [1.0, 0.82, 0.69, 0.0])
        """
        from ..base.model import depth_plant

        return depth_plant(speed=self.speed)

    def plant_ss(self):
        """The depth-plane state-space model at this speed, outputs ``[z, θ]`` (eq. 6–7).

        Returns
        -------
        control.StateSpace
            :func:`~auvlib.base.model.depth_plane_ss` at ``speed``: states
            ``[q, z, θ]``, input δs, outputs ``[z, θ]``.

        Examples
        --------
        >>> from auvlib.study import paper_parameters
        >>> P = paper_parameters().plant_ss()
        >>> P.A.shape, P.ninputs, P.noutputs
        ((3, 3), 1, 2)
        """
        from ..base.model import depth_plane_ss

        return depth_plane_ss(speed=self.speed)


def load_parameters_file(path) -> dict:
    """Parameters from a JSON file with (some of) the keys of ``data/weights.json``.

    The file of ``make rerun PARAMS=file.json`` and of the command line's ``--params``.
    Keys that start with ``_`` (comments) are dropped; the values are not checked here but
    by :meth:`StudyParameters.from_values`, which the result is meant for.

    Parameters
    ----------
    path : str or os.PathLike
        The JSON file.

    Returns
    -------
    dict
        ``{name: value}`` for the parameters the file sets.

    Raises
    ------
    auvlib.base.errors.ParameterError
        ``PARAMS: ...`` when the file cannot be read, is not a JSON object, or has a key
        that is not a parameter.

    Examples
    --------
    >>> import json, os, tempfile
    >>> from auvlib.study import StudyParameters, load_parameters_file
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = os.path.join(tmp, "faster.json")
    ...     with open(path, "w", encoding="utf-8") as f:
    ...         json.dump({"_comment": "twice the speed", "speed": 2.0}, f)
    ...     given = load_parameters_file(path)
    >>> given
    {'speed': 2.0}
    >>> StudyParameters.from_values(**given).differences()
    {'speed': ('1', '2')}
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = os.path.join(tmp, "typo.json")
    ...     with open(path, "w", encoding="utf-8") as f:
    ...         json.dump({"W4": 1}, f)
    ...     load_parameters_file(path)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: PARAMS: 'W4' is not a parameter (one of W1, W2, ...)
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
    """The paper's parameter set (the defaults of ``data/weights.json``).

    The weights of eq. 18, the speed of eq. 11 (U = 1 m/s), and the study's back-off
    factor and fin travel. Built once per process.

    Returns
    -------
    StudyParameters
        The set whose :attr:`~StudyParameters.is_paper` is true.

    Examples
    --------
    >>> from auvlib.study import paper_parameters
    >>> p = paper_parameters()
    >>> p.W1, p.W2, p.W3
    ('40/(s^2+4*s+3)', '0.001', '(s^2+5*s+8)/200')
    >>> p.speed, p.backoff, p.fin_limit_deg
    (1.0, 1.005, 25.0)
    >>> p is paper_parameters()
    True
    """
    return _paper()


@cache
def hinf_design_for(p: StudyParameters):
    """The mixed-sensitivity H∞ design of Section 5 for parameters ``p``.

    :func:`~auvlib.control.synthesis.hinf_design` on the plant and weights of ``p``
    (eq. 16–17) at γ = ``p.backoff`` · γ_opt; computed once per parameter set and process.

    Parameters
    ----------
    p : StudyParameters
        The parameters (the paper's: :func:`paper_parameters`).

    Returns
    -------
    auvlib.control.synthesis.Design
        The design: controller ``K``, ``gamma_opt``, ``gamma``, the generalised plant.

    Examples
    --------
    >>> from auvlib.control import verify_design
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> d = hinf_design_for(paper_parameters())
    >>> round(d.gamma_opt, 3), round(d.gamma / d.gamma_opt, 6), d.controller_order
    (0.881, 1.005, 5)
    >>> verify_design(d).ok
    True
    >>> d is hinf_design_for(paper_parameters())
    True
    """
    from ..control.synthesis import hinf_design

    return hinf_design(p.plant(), p.weights(), backoff=p.backoff)


@cache
def h2_design_for(p: StudyParameters):
    """The H2 (LQG) design of Section 6 on the same generalised plant.

    :func:`~auvlib.control.synthesis.h2_design` with the plant and weights of ``p``;
    computed once per parameter set and process. The paper reports its closed-loop two
    norm (``h2_norm`` of ``data/paper_values.json``).

    Parameters
    ----------
    p : StudyParameters
        The parameters (the paper's: :func:`paper_parameters`).

    Returns
    -------
    auvlib.control.synthesis.Design
        The H2-optimal design.

    Examples
    --------
    >>> from auvlib.control import verify_design
    >>> from auvlib.study import h2_design_for, paper_parameters
    >>> v = verify_design(h2_design_for(paper_parameters()))
    >>> v.closed_loop_stable, round(v.h2_norm, 2)
    (True, 2.73)
    """
    from ..control.synthesis import h2_design

    return h2_design(p.plant(), p.weights())


@cache
def mixed_design_for(p: StudyParameters):
    """The mixed H2/H∞ design with all channels in both objectives, α = β = 1 (robustness chapter).

    :func:`~auvlib.control.mixed.mixed_design` (LMI synthesis, Section 6) with the plant and
    weights of ``p``; computed once per parameter set and process.

    Parameters
    ----------
    p : StudyParameters
        The parameters (the paper's: :func:`paper_parameters`).

    Returns
    -------
    auvlib.control.synthesis.Design
        The design; ``info`` holds the LMI bounds and the recomputed norms.

    Examples
    --------
    >>> from auvlib.study import mixed_design_for, paper_parameters
    >>> d = mixed_design_for(paper_parameters())
    >>> d.info["hinf_channels"], d.info["objective"], d.info["exact_stable"]
    (('z1', 'z2', 'z3'), 'weighted', True)
    >>> d.info["hinf_norm"] <= d.info["gamma_bound"] * (1 + 1e-6)
    True
    """
    from ..control.mixed import mixed_design

    return mixed_design(p.plant(), p.weights())


class _Defaults:
    """Attribute access to the defaults for the ``parameters`` cells (``PAPER.W1`` …)."""

    def __getattr__(self, name):
        if name not in PARAMETER_NAMES:
            raise AttributeError(name)
        return getattr(_paper(), name)


#: The paper's parameters, for the ``parameters`` cell of each chapter: ``PAPER.W1``, ``PAPER.speed``, ...
#: (the names of :data:`PARAMETER_NAMES`, read from ``data/weights.json`` on first use).
PAPER = _Defaults()


#: Rows of :func:`comparison_table`: key of :func:`design_figures_of_merit`, label, unit, kind of
#: digits (:mod:`auvlib.base.digits`; ``None``: an integer).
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
    ("robust_margin", "µ margin $k_m$ (box scaling)", "—", "controller"),
)
