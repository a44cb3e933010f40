"""Estimated time and memory of the long computations (robustness report, box Monte Carlo), and
the refusal above the machine unless forced.
"""

from __future__ import annotations

from .errors import ParameterError

#: Measured cost of :func:`auvlib.uncertain.robust.robust_report` per Monte Carlo sample on the 2-core study
#: machine: 0.16 ms (200 000 samples in 32.1 s, idle machine) to 0.17 ms (10⁶ samples in 173 s, shared
#: with a notebook run).  The whole analysis (step responses, fine fin-command grid, ‖S‖∞/‖T‖∞ sweep and
#: refinement) runs at ~6 000 samples/s; the steps alone run at ~10 000 samples/s.
ROBUST_SECONDS_PER_SAMPLE = 1.7e-4


#: Fixed part of a robustness run (s): synthesis, vertices, optimised worst case and μ margin (measured 2–6 s).
ROBUST_FIXED_SECONDS = 6.0


#: Memory kept per sample (bytes): 17 float columns (factors and metrics) held up to ~4 times at once
#: (result arrays, the DataFrame, the stable-rows copy in the summary and the concatenated starts of
#: the worst-case optimisation); the resident size grew by 410 bytes per sample from 2·10⁴ to 10⁶ samples.
ROBUST_BYTES_PER_SAMPLE = 600


#: Fixed memory of a robustness run (bytes): interpreter, libraries and one 500-sample chunk (measured 250 MB).
ROBUST_FIXED_BYTES = 300e6


#: Longest run (s) started without ``force``.
ROBUST_MAX_SECONDS = 600.0


#: Largest share of the physical memory a run may need without ``force``.
ROBUST_MAX_MEMORY_FRACTION = 0.5


def physical_memory() -> float | None:
    """Physical memory of the machine in bytes (``os.sysconf``), or None where it cannot be read.

    Returns
    -------
    float or None
        Page size times the number of physical pages.
    """
    import os

    try:
        return float(os.sysconf("SC_PAGE_SIZE")) * float(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def estimate_robust_cost(samples: int) -> tuple[float, float]:
    """Estimated wall time (s) and peak memory (bytes) of ``robust_report(samples=samples)``.

    From the per-sample costs measured on the study machine
    (``ROBUST_SECONDS_PER_SAMPLE``, ``ROBUST_BYTES_PER_SAMPLE``)
    plus the fixed costs; linear in ``samples`` (the Monte Carlo works in
    chunks of 500 samples, so only the per-sample results grow with N).

    Parameters
    ----------
    samples : int
        Number of Monte Carlo samples.

    Returns
    -------
    (float, float)
        Seconds and bytes.
    """
    n = float(min(int(samples), 10**300))  # a count beyond the float range is "too many" all the same
    return ROBUST_FIXED_SECONDS + n * ROBUST_SECONDS_PER_SAMPLE, ROBUST_FIXED_BYTES + n * ROBUST_BYTES_PER_SAMPLE


def _count(n: int) -> str:
    """A whole number for a message: as it is up to 15 digits, else in the form 2.36e+309."""
    s = str(n)
    return s if len(s) <= 15 else f"{s[0]}.{s[1:3]}e+{len(s) - 1}"


def _duration(seconds: float) -> str:
    for unit, size in (("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if seconds >= size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.3g} s"


def check_robust_budget(samples: int, force: bool = False, memory: float | None = None) -> tuple[float, float]:
    """Refuse a robustness run that would take too long or need too much memory.

    The run is :func:`~auvlib.uncertain.robust.robust_report`; the estimate is
    ``estimate_robust_cost``, from costs measured on the study machine.

    Parameters
    ----------
    samples : int
        Number of Monte Carlo samples (already checked by :func:`~auvlib.base.validate.check_count`).
    force : bool, optional
        Run anyway when the estimate exceeds ``ROBUST_MAX_SECONDS`` or
        ``ROBUST_MAX_MEMORY_FRACTION`` of the memory; a run that needs
        more than all of the memory is refused even then (it cannot finish).
    memory : float, optional
        Physical memory in bytes; default ``physical_memory``.

    Returns
    -------
    (float, float)
        The estimate of ``estimate_robust_cost``: seconds and bytes.

    Raises
    ------
    ParameterError
        ``samples: ...`` with the estimate, the limit and what to do.

    Examples
    --------
    >>> from auvlib.base import check_robust_budget
    >>> check_robust_budget(2000, memory=16e9)
    (6.34, 301200000.0)
    >>> check_robust_budget(10**7, memory=16e9)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: samples: 10000000 samples would take about 28.4 min
    and 6.3 GB of memory,
    more than 10 min; use fewer samples or pass --force
    """
    seconds, need = estimate_robust_cost(samples)
    ram = physical_memory() if memory is None else float(memory)
    est = f"{_count(samples)} samples would take about {_duration(seconds)} and {need / 1e9:.3g} GB of memory"
    if ram is not None and need > ram:
        raise ParameterError(f"samples: {est}, more than the machine's {ram / 1e9:.3g} GB, even with --force")
    if force:
        return seconds, need
    if seconds > ROBUST_MAX_SECONDS:
        raise ParameterError(
            f"samples: {est}, more than {_duration(ROBUST_MAX_SECONDS)}; use fewer samples or pass --force"
        )
    if ram is not None and need > ROBUST_MAX_MEMORY_FRACTION * ram:
        raise ParameterError(
            f"samples: {est}, more than half the machine's {ram / 1e9:.3g} GB; use fewer samples or pass --force"
        )
    return seconds, need


#: Measured cost of one nonlinear run of :func:`auvlib.vehicle.fleet.simulate_fleet` per simulated second
#: (s/s) on the 2-core study machine, one process, averaged over the study and PID autopilots and
#: the box's vehicles (a 300-s run of the study autopilot at 200 Hz, hard-over bound included).
BOX_SECONDS_PER_SIMULATED_SECOND = 4.0e-5


#: Fixed part of a box Monte Carlo (s): the study designs at each speed (the multi-model choice
#: over the box's corners, about 3 s a speed) and the first compilation of the compiled loop.
BOX_FIXED_SECONDS = 40.0


#: Longest box Monte Carlo started without ``force`` (s).
BOX_MAX_SECONDS = 600.0


def estimate_box_cost(runs_seconds: float, workers: int = 1) -> float:
    """Estimated wall time (s) of a box Monte Carlo that simulates ``runs_seconds`` seconds in all.

    Parameters
    ----------
    runs_seconds : float
        Simulated time summed over all runs (s).
    workers : int, optional
        Worker processes sharing the runs.

    Returns
    -------
    float
        ``BOX_FIXED_SECONDS`` plus the runs at ``BOX_SECONDS_PER_SIMULATED_SECOND``.
    """
    return BOX_FIXED_SECONDS + float(runs_seconds) * BOX_SECONDS_PER_SIMULATED_SECOND / max(1, int(workers))


def check_box_budget(samples: int, runs_seconds: float, workers: int = 1, force: bool = False) -> float:
    """Refuse a box Monte Carlo whose estimate exceeds ``BOX_MAX_SECONDS`` (unless ``force``).

    The runs are those of :func:`~auvlib.vehicle.fleet.simulate_fleet`; the estimate is
    ``estimate_box_cost``.

    Parameters
    ----------
    samples : int
        Number of vehicles sampled from the box (for the message).
    runs_seconds : float
        Simulated time summed over all runs (s).
    workers : int, optional
        Worker processes.
    force : bool, optional
        Run whatever the estimate.

    Returns
    -------
    float
        The estimated wall time (s).

    Raises
    ------
    ParameterError
        ``samples: ...`` with the estimate, the limit and what to do.

    Examples
    --------
    >>> from auvlib.base import check_box_budget
    >>> check_box_budget(20, runs_seconds=20 * 300.0)
    40.24
    >>> check_box_budget(1000, runs_seconds=1e9)
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ParameterError: samples: 1000 samples would take about 11.1 h on 1
    worker(s), more than 10 min;
    use fewer samples, more --workers, or pass --force
    """
    seconds = estimate_box_cost(runs_seconds, workers)
    if not force and seconds > BOX_MAX_SECONDS:
        raise ParameterError(
            f"samples: {_count(samples)} samples would take about {_duration(seconds)} on {workers} worker(s), "
            f"more than {_duration(BOX_MAX_SECONDS)}; use fewer samples, more --workers, or pass --force"
        )
    return seconds
