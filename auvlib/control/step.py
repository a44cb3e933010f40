"""Step-response metrics: overshoot, settling and rise times, steady error (Figs 3–5, 9, 10).

The one implementation of these definitions, vectorised: a response ``y`` of shape
``(..., T)`` holds one response (T,) or a batch of them (N, T) on a common time grid ``t`` (T,),
and every metric has the leading shape ``y.shape[:-1]`` (a 0-d array for one response).
It serves one linear loop (:func:`auvlib.control.analysis.step_metrics`), the batched
sampled loops of :mod:`auvlib.uncertain.montecarlo` and :mod:`auvlib.study.sweep`, and a
nonlinear REMUS run (:func:`auvlib.vehicle.depth_run.step_metrics`; the numba fleet kernel
accumulates the same definitions sample by sample and is tested against that function).

Definitions, for a step to the reference r of size s (s = ``|r|`` for a step from rest at 0):

* overshoot: ``max(0, max_k d·(y_k − r) / s)``, the largest excursion beyond r in the
  direction d = ±1 of the step, as a fraction of s;
* settling time: the time of the first sample after the last one outside ``r ± band·s``:
  0 if the response is never outside the band, ∞ if its last sample is (not settled within
  the horizon);
* rise time: from the first sample at or above 10 % of r to the first at or above 90 % (NaN
  if either level is never reached);
* steady error: the mean of r − y over the last 10 % of the samples.

Non-finite samples (``nonfinite``): a batch of sampled loops can hold an unstable one whose
response overflows; with ``"nan"`` such a response has NaN settling times (it has no settling
time, and an ∞ would read as "slow but stable") and the overshoot of its peak (NaN if the
peak is NaN).  ``"compare"`` has no special case: samples are compared as they are, so a NaN
sample is never outside the band and a NaN peak is no overshoot.  The one-response and REMUS
functions use ``"compare"``, which keeps their results as they were; a REMUS run records
finite states only (a diverging run stops first, and its settling time is ∞).
"""

from __future__ import annotations

import numpy as np

from ..base.errors import ParameterError

#: Values of the ``nonfinite`` argument (see the module notes).
NONFINITE = ("nan", "compare")

#: Default settling band: ±2 % of the step (Figs 3–5; also the band of the REMUS runs).
SETTLING_BAND = 0.02


def _check_nonfinite(nonfinite):
    if nonfinite not in NONFINITE:
        raise ParameterError(f"nonfinite: must be one of {NONFINITE}, got {nonfinite!r}")


def _per_sample(v, y):
    """``v`` given per response (scalar or ``y.shape[:-1]``) or per sample (``y.shape``), against ``y``."""
    v = np.asarray(v, float)
    return v if v.ndim == y.ndim else v[..., None]


def _last_true(mask):
    """Index of the last True along the last axis (−1 if none)."""
    T = mask.shape[-1]
    rev = mask[..., ::-1]
    k = np.argmax(rev, axis=-1)
    hit = np.take_along_axis(rev, k[..., None], axis=-1)[..., 0]
    return np.where(hit, T - 1 - k, -1)


def _finite(top, bottom):
    """All samples finite, from the maximum and minimum of each response (a NaN sample makes the maximum NaN)."""
    return np.isfinite(top) & np.isfinite(bottom)


def finite_responses(y) -> np.ndarray:
    """True for each response whose samples are all finite.

    Parameters
    ----------
    y : array_like (..., T)
        Responses, time along the last axis.

    Returns
    -------
    numpy.ndarray of bool
        The leading shape of ``y``.

    Examples
    --------
    >>> finite_responses([[0.0, 1.0], [0.0, float("inf")]]).tolist()
    [True, False]
    """
    y = np.asarray(y, float)
    with np.errstate(invalid="ignore"):
        return _finite(np.max(y, axis=-1), np.min(y, axis=-1))


def _overshoot(peak, reference, scale, direction, nonfinite):
    """Overshoot from the extreme sample ``peak`` (the largest of d·(y − r) when r is per sample: d = 1, r = 0).

    A NaN peak gives NaN with ``"nan"``, else no overshoot.
    """
    v = direction * (peak - reference) / scale
    return np.maximum(0.0, v) if nonfinite == "nan" else np.fmax(0.0, v)


def _settling(t, y, target, tolerance, finite=None, work=None):
    """:func:`settling_time` with the NaN mask ``finite`` (or None) and a work array of ``y``'s shape."""
    T = y.shape[-1]
    with np.errstate(invalid="ignore", over="ignore"):
        dev = np.subtract(y, _per_sample(target, y), out=work)
        np.abs(dev, out=dev)
        last = _last_true(dev > _per_sample(tolerance, y))
    ts = np.where(last < 0, 0.0, t[np.clip(last + 1, 0, T - 1)])
    ts = np.where(last == T - 1, np.inf, ts)
    return ts if finite is None else np.where(finite, ts, np.nan)


def overshoot(y, reference, scale=None, direction=1.0, nonfinite: str = "nan") -> np.ndarray:
    """Largest excursion beyond the reference in the direction of the step, as a fraction of ``scale``.

    Parameters
    ----------
    y : array_like (..., T)
        Responses.
    reference : float or array_like
        r, per response (scalar or ``y.shape[:-1]``) or per sample (``y.shape``).
    scale : float or array_like, optional
        Step size s > 0 per response; default ``|r|`` (a step from rest at 0).
    direction : float or array_like
        +1 for a step up (excursions above r count), −1 for a step down, per response.
    nonfinite : {"nan", "compare"}
        A NaN peak gives NaN (``"nan"``) or 0 (``"compare"``); see the module notes.

    Returns
    -------
    numpy.ndarray
        ``max(0, max_k d·(y_k − r) / s)``, shape ``y.shape[:-1]``.

    Examples
    --------
    >>> float(overshoot([0.0, 1.25, 1.0], 1.0))
    0.25
    >>> float(overshoot([20.0, 31.0, 30.0], 30.0, scale=10.0))
    0.1
    """
    _check_nonfinite(nonfinite)
    y = np.asarray(y, float)
    r = _per_sample(reference, y)
    if scale is None and np.ndim(reference) == y.ndim:
        raise ParameterError("scale: needed with a reference given per sample")
    s = np.abs(np.asarray(reference, float)) if scale is None else np.asarray(scale, float)
    d = np.asarray(direction, float)
    with np.errstate(invalid="ignore", over="ignore"):
        if r.ndim == y.ndim:  # a reference per sample
            e = d[..., None] * (y - r) if np.any(d != 1.0) else y - r
            return _overshoot(np.max(e, axis=-1), 0.0, s, 1.0, nonfinite)
        # max_k d·(y_k − r) = d·(extreme − r) exactly: rounding is monotone and odd, so the
        # sample that maximises y (or −y) also maximises the rounded differences
        ext = np.where(d > 0, np.max(y, axis=-1), np.min(y, axis=-1)) if np.any(d < 0) else np.max(y, axis=-1)
        return _overshoot(ext, r[..., 0], s, d, nonfinite)


def settling_time(t, y, target, tolerance, nonfinite: str = "nan") -> np.ndarray:
    """Time after which the response stays within ``target ± tolerance`` (s).

    Parameters
    ----------
    t : array_like (T,)
        Time grid (s).
    y : array_like (..., T)
        Responses.
    target : float or array_like
        Per response or per sample (as ``reference`` in :func:`overshoot`).
    tolerance : float or array_like
        Half-width of the band per response, e.g. ``band·|r|``; a sample is outside when
        ``|y − target| > tolerance``.
    nonfinite : {"nan", "compare"}
        NaN for a response with a non-finite sample (``"nan"``), or no special case.

    Returns
    -------
    numpy.ndarray
        ``t`` of the sample after the last one outside the band; 0 if none is outside,
        ``inf`` if the last sample is (not settled within the horizon).  Shape ``y.shape[:-1]``.

    Examples
    --------
    >>> t = [0.0, 1.0, 2.0, 3.0]
    >>> float(settling_time(t, [0.0, 0.9, 1.01, 1.0], 1.0, 0.02))
    2.0
    >>> float(settling_time(t, [0.0, 0.9, 1.01, 0.9], 1.0, 0.02))
    inf
    """
    _check_nonfinite(nonfinite)
    y = np.asarray(y, float)
    finite = finite_responses(y) if nonfinite == "nan" else None
    return _settling(np.asarray(t, float), y, target, tolerance, finite)


def rise_time(t, y, low, high) -> np.ndarray:
    """Time from the first sample at or above ``low`` to the first at or above ``high`` (s).

    ``low`` and ``high`` are levels per response (e.g. 10 % and 90 % of the reference);
    NaN where either is never reached.

    Parameters
    ----------
    t : array_like (T,)
        Sample times (s).
    y : array_like (..., T)
        Responses.
    low, high : float or array_like
        The two levels, per response.

    Returns
    -------
    numpy.ndarray
        Rise times (s), the leading shape of ``y``.

    Examples
    --------
    >>> float(rise_time([0.0, 1.0, 2.0, 3.0], [0.0, 0.2, 0.95, 1.0], 0.1, 0.9))
    1.0
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    with np.errstate(invalid="ignore"):
        a_lo = y >= _per_sample(low, y)
        a_hi = y >= _per_sample(high, y)
    i_lo = np.argmax(a_lo, axis=-1)
    i_hi = np.argmax(a_hi, axis=-1)
    ok = np.take_along_axis(a_lo, i_lo[..., None], -1)[..., 0] & np.take_along_axis(a_hi, i_hi[..., None], -1)[..., 0]
    return np.where(ok, t[i_hi] - t[i_lo], np.nan)


def peak_magnitude(x) -> np.ndarray:
    """max_k ``|x_k|`` along the last axis (NaN if a sample is NaN), without forming ``|x|``.

    Parameters
    ----------
    x : array_like (..., T)
        Signals, time along the last axis (e.g. fin angles).

    Returns
    -------
    numpy.ndarray
        The leading shape of ``x``.

    Examples
    --------
    >>> float(peak_magnitude([0.1, -0.3, 0.2]))
    0.3
    """
    x = np.asarray(x, float)
    return np.maximum(np.max(x, axis=-1), -np.min(x, axis=-1))


def steady_error(y, reference, tail: float = 0.1) -> np.ndarray:
    """Mean of ``reference − y`` over the last ``tail`` fraction of the samples (at least one).

    Parameters
    ----------
    y : array_like (..., T)
        Responses, time along the last axis.
    reference : float or array_like
        Final reference, per response.
    tail : float
        Fraction of the samples, counted from the end.

    Returns
    -------
    numpy.ndarray
        The leading shape of ``y``.

    Examples
    --------
    >>> float(steady_error([0.0] * 9 + [0.5], 1.0))
    0.5
    """
    y = np.asarray(y, float)
    n = y.shape[-1]
    e = _per_sample(reference, y) - y
    return e[..., -max(1, int(n * tail)) :].mean(axis=-1)


def step_response_metrics(
    t, y, reference=1.0, band: float = SETTLING_BAND, nonfinite: str = "nan", final: bool = False
) -> dict:
    """Metrics of step responses from rest at 0 to ``reference``.

    Parameters
    ----------
    t : array_like (T,)
        Time grid (s).
    y : array_like (..., T)
        Responses, starting from 0.
    reference : float or array_like
        Final reference r per response.
    band : float
        Settling band, a fraction of ``|r|``.
    nonfinite : {"nan", "compare"}
        See the module notes.
    final : bool
        Also the settling time to ±band of the value at the end of the horizon (a response that
        settles, slowly, to another value than r: the visible transient of Figs 3–5).

    Returns
    -------
    dict
        Arrays of shape ``y.shape[:-1]``: ``overshoot`` (percent of ``|r|`` above r),
        ``settling_time`` (s, ±band·``|r|`` of r), ``rise_time`` (s, 10–90 % of r), ``final_value``
        (the last sample), ``peak`` (the largest sample); with ``final``, ``settling_time_final``
        (s, ±band·``|y_end|`` of y_end).

    Examples
    --------
    >>> t = np.linspace(0.0, 10.0, 1001)
    >>> m = step_response_metrics(
    ...     t, np.stack([1 - np.exp(-t), 2 * (1 - np.exp(-t))]), [1.0, 2.0]
    ... )
    >>> m["settling_time"].tolist(), m["rise_time"].round(2).tolist()
    ([3.92, 3.92], [2.2, 2.2])
    """
    _check_nonfinite(nonfinite)
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    r = np.asarray(reference, float)
    with np.errstate(invalid="ignore", over="ignore"):
        # the extremes and one work array serve every metric (a batch of Monte Carlo steps is large)
        top, bottom = np.max(y, axis=-1), np.min(y, axis=-1)
        finite = _finite(top, bottom) if nonfinite == "nan" else None
        out = {"overshoot": _overshoot(top, r, np.abs(r), 1.0, nonfinite) * 100.0, "peak": top}
        work = np.empty(y.shape)
        out["settling_time"] = _settling(t, y, r, band * np.abs(r), finite, work)
        out["final_value"] = y[..., -1].copy()
        if final:
            end = out["final_value"]
            out["settling_time_final"] = _settling(t, y, end, band * np.abs(end), finite, work)
    out["rise_time"] = rise_time(t, y, 0.1 * r, 0.9 * r)
    return out


__all__ = [
    "NONFINITE",
    "SETTLING_BAND",
    "finite_responses",
    "overshoot",
    "peak_magnitude",
    "rise_time",
    "settling_time",
    "steady_error",
    "step_response_metrics",
]
