"""The reproduction report's vocabulary and the rules that decide a verdict from numbers.

A status is never typed: :mod:`auvlib.study.reproduce` decides it from the measured value, the
paper's value and a tolerance kept in ``data/`` (each with its reason), with the functions
here. Every yes/no is decided with a margin: a measured value within the margin of its
threshold is *undecided* (``None``), because a round-off difference between machines could
flip it, and the report says so instead of guessing.
"""

from __future__ import annotations

import math
from enum import StrEnum


class Status(StrEnum):
    """Status of a row of the reproduction report.

    The badges are three: ✔ the number or the reading of the claim holds; ≈ it differs
    within an explained, stated band (or, for ``UNDECIDED``, the measured value is
    within round-off of the threshold); ✘ it does not hold.

    An ``enum.StrEnum``: each member equals its value, the word the report prints.

    Attributes
    ----------
    REPRODUCED, EXPLAINED, NOT_REPRODUCED, UNDECIDED : Status
        The four statuses, ``"reproduced"``, ``"explained"``, ``"not reproduced"``
        and ``"undecided"``.

    Examples
    --------
    >>> from auvlib.base import Status
    >>> Status.REPRODUCED.badge, Status("undecided").symbol
    ('✔ reproduced', '≈')
    >>> Status.NOT_REPRODUCED == "not reproduced"
    True
    """

    REPRODUCED = "reproduced"
    EXPLAINED = "explained"
    NOT_REPRODUCED = "not reproduced"
    UNDECIDED = "undecided"

    @property
    def symbol(self) -> str:
        """The badge: ✔, ≈ or ✘ (an undecided row shares the middle badge).

        Returns
        -------
        str
            One character, a key of ``BADGE_COLOURS``.
        """
        return _SYMBOL[self]

    @property
    def badge(self) -> str:
        """Symbol and word, as the report's Status column shows them.

        Returns
        -------
        str
            E.g. ``"≈ explained"``.
        """
        return f"{self.symbol} {self.value}"


_SYMBOL = {
    Status.REPRODUCED: "✔",
    Status.EXPLAINED: "≈",
    Status.NOT_REPRODUCED: "✘",
    Status.UNDECIDED: "≈",
}

#: The badge symbols and their background colours in the HTML report.
BADGE_COLOURS = {"✔": "#d4edda", "≈": "#fff3cd", "✘": "#f8d7da"}


def below(value: float, threshold: float, margin: float) -> bool | None:
    """Whether ``value`` lies below ``threshold``, decided with ``margin``.

    The study's one margin rule: every yes/no it prints goes through here (directly or
    through ``verdict`` and :func:`~auvlib.control.verify.below_decision`).

    Parameters
    ----------
    value : float
        The measured value.
    threshold : float
        The limit it is compared with.
    margin : float
        Absolute half-width of the undecided band (its sign is ignored): at least the
        round-off with which ``value`` is known.

    Returns
    -------
    bool or None
        True when ``value < threshold - margin``, False when ``value > threshold +
        margin``, None (undecided) within the margin or when ``value`` is NaN.

    Examples
    --------
    >>> from auvlib.base import below
    >>> below(0.885, 1.0, 1e-4), below(1.2, 1.0, 1e-4), below(1.00001, 1.0, 1e-4)
    (True, False, None)
    """
    value, threshold, margin = float(value), float(threshold), abs(float(margin))
    if math.isnan(value):
        return None
    if value < threshold - margin:
        return True
    if value > threshold + margin:
        return False
    return None


def both(*answers: bool | None) -> bool | None:
    """Conjunction of decided answers: False if any is False, None if any is undecided.

    A False answer decides the conjunction even when another is undecided.

    Parameters
    ----------
    *answers : bool or None
        Answers of :func:`~auvlib.base.verdicts.below` (None: undecided).

    Returns
    -------
    bool or None
        True only if every answer is True.

    Examples
    --------
    >>> from auvlib.base import both
    >>> both(True, True), both(True, None), both(None, False)
    (True, None, False)
    """
    if any(a is False for a in answers):
        return False
    if any(a is None for a in answers):
        return None
    return True


def status_of(holds: bool | None, explained: bool | None = False) -> Status:
    """Status of a row of the reproduction report from the answers of its rules.

    ``holds`` True gives ✔; otherwise an explained band that holds gives ≈ explained; an
    undecided ``holds`` (or band) gives ≈ undecided; anything else ✘.

    Parameters
    ----------
    holds : bool or None
        Whether the row's rule holds (None: undecided).
    explained : bool or None, optional
        Whether the row's explained band holds (default False: the row has none).

    Returns
    -------
    Status
        The row's status.

    Examples
    --------
    >>> from auvlib.base import status_of
    >>> (
    ...     status_of(True).badge,
    ...     status_of(False, explained=True).badge,
    ...     status_of(False).badge,
    ... )
    ('✔ reproduced', '≈ explained', '✘ not reproduced')
    """
    if holds is True:
        return Status.REPRODUCED
    if holds is None:
        return Status.UNDECIDED
    if explained is True:
        return Status.EXPLAINED
    if explained is None:
        return Status.UNDECIDED
    return Status.NOT_REPRODUCED


def relative_difference(paper: float, measured: float) -> float:
    """``|measured − paper| / |paper|`` (NaN when the paper gives no value or zero).

    Parameters
    ----------
    paper : float or None
        The paper's value (None where it reports none).
    measured : float
        The study's value.

    Returns
    -------
    float
        The relative difference, NaN without a nonzero paper value.

    Examples
    --------
    >>> from auvlib.base import relative_difference
    >>> relative_difference(2.0, 2.001)  # paper value, measured value
    0.0005
    >>> relative_difference(None, 1.0)
    nan
    """
    if paper is None or not paper or math.isnan(float(paper)):
        return float("nan")
    return abs(float(measured) - float(paper)) / abs(float(paper))


def frequency_factor(paper: float, measured: float) -> float:
    """The factor ≥ 1 by which a measured frequency differs from the paper's (NaN without one).

    Frequencies are compared on a log scale (the paper reads them off Bode plots), so
    10 rad/s against 100 rad/s and 1000 rad/s against 100 rad/s both give 10.

    Parameters
    ----------
    paper : float or None
        The paper's frequency (rad/s), None where it reports none.
    measured : float
        The measured frequency (rad/s).

    Returns
    -------
    float
        ``max(r, 1/r)`` with ``r = measured/paper``; NaN when either is missing, zero,
        infinite or they differ in sign.

    Examples
    --------
    >>> from auvlib.base import frequency_factor
    >>> frequency_factor(100.0, 10.0), frequency_factor(100.0, 1000.0)
    (10.0, 10.0)
    """
    if paper is None or not paper or not measured or not math.isfinite(float(measured)):
        return float("nan")
    r = float(measured) / float(paper)
    return max(r, 1 / r) if r > 0 else float("nan")


def verdict(value: float, limit: float, band: float) -> str:
    """✔, ✘ or "undecided": ``value`` against the upper ``limit``, with a relative ``band``.

    ✔ when ``value`` clears the limit by more than ``band·|limit|``, ✘ when it exceeds it by
    more than that (an infinite value, a run that never settles, is ✘), "undecided" in
    between: there a round-off difference between machines could flip the answer.

    Parameters
    ----------
    value : float or None
        The measured value (None: not measured, undecided).
    limit : float
        Upper limit; ``inf`` accepts every finite value.
    band : float
        Relative half-width of the undecided band around ``limit``.

    Returns
    -------
    str
        ``"✔"``, ``"✘"`` or ``"undecided"``.

    Examples
    --------
    >>> from auvlib.base.verdicts import verdict
    >>> verdict(38.0, 40.0, 0.01), verdict(40.2, 40.0, 0.01), verdict(41.0, 40.0, 0.01)
    ('✔', 'undecided', '✘')
    """
    if value is None:
        return "undecided"
    if math.isinf(limit) and limit > 0:
        return "✔" if not math.isinf(value) else "undecided"
    return {True: "✔", False: "✘", None: "undecided"}[below(value, limit, band * abs(limit))]
