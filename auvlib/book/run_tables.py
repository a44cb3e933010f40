"""Tables of nonlinear vehicle runs (chapter Beyond the paper).

The robust runs, the noise and disturbance runs, and run summaries, with portable digits.
"""

from __future__ import annotations

import pandas as pd

from ..base.digits import shown
from .vehicle_tables import (
    _RUN,
    _seconds,
    _small,
    run_table,
)


def robust_display(df):
    """:func:`auvlib.study.autopilot_study.robust_stability_table` with portable digits.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.robust_stability_table`: ``speed U (m/s)``,
        ``inner γ``, ``outer γ``, ``syntheses verified``, ``worst spectral abscissa over vertices
        (1/s)``, ``all 9 models stable``, ``min fin-loop phase margin (deg)`` and ``max
        input-sensitivity peak``.

    Returns
    -------
    pandas.DataFrame
        The same per speed, as display strings (two digits, yes/no).

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import robust_display
    >>> df = pd.DataFrame(
    ...     {
    ...         "speed U (m/s)": [1.0],
    ...         "inner γ": [0.912],
    ...         "outer γ": [0.874],
    ...         "syntheses verified": [True],
    ...         "worst spectral abscissa over vertices (1/s)": [-0.0213],
    ...         "all 9 models stable": [True],
    ...         "min fin-loop phase margin (deg)": [48.2],
    ...         "max input-sensitivity peak": [1.43],
    ...     }
    ... )
    >>> robust_display(df).iloc[0].tolist()
    ['1', '0.91', '0.87', 'yes', '-0.021', 'yes', '48', '1.4']
    """
    return pd.DataFrame(
        {
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Inner γ": [shown(x, _RUN) for x in df["inner γ"]],
            "Outer γ": [shown(x, _RUN) for x in df["outer γ"]],
            "Verified": ["yes" if v else "no" for v in df["syntheses verified"]],
            "Worst real part, 9 models (1/s)": [
                shown(x, _RUN) for x in df["worst spectral abscissa over vertices (1/s)"]
            ],
            "All stable": ["yes" if v else "no" for v in df["all 9 models stable"]],
            "Min phase margin (°)": [shown(x, _RUN) for x in df["min fin-loop phase margin (deg)"]],
            "Max input sensitivity": [shown(x, _RUN) for x in df["max input-sensitivity peak"]],
        }
    )


def noise_display(df):
    """:func:`auvlib.study.autopilot_study.noise_table` with portable digits.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.noise_table`: ``autopilot``, ``speed U (m/s)``,
        ``fin RMS (deg)``, ``fin command RMS (deg)``, ``fin rate RMS (deg/s)`` and
        ``depth RMS (cm)``.

    Returns
    -------
    pandas.DataFrame
        The same per run, at two digits.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import noise_display
    >>> df = pd.DataFrame(
    ...     {
    ...         "autopilot": ["pid"],
    ...         "speed U (m/s)": [1.0],
    ...         "fin RMS (deg)": [0.213],
    ...         "fin command RMS (deg)": [0.482],
    ...         "fin rate RMS (deg/s)": [7.61],
    ...         "depth RMS (cm)": [0.134],
    ...     }
    ... )
    >>> noise_display(df).iloc[0].tolist()
    ['pid', '1', '0.21', '0.48', '7.6', '0.13']
    """
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Fin RMS (°)": [shown(x, _RUN) for x in df["fin RMS (deg)"]],
            "Fin command RMS (°)": [shown(x, _RUN) for x in df["fin command RMS (deg)"]],
            "Fin rate RMS (°/s)": [shown(x, _RUN) for x in df["fin rate RMS (deg/s)"]],
            "Depth RMS (cm)": [shown(x, _RUN) for x in df["depth RMS (cm)"]],
        }
    )


def disturbance_display(df):
    """:func:`auvlib.study.autopilot_study.disturbance_table` with portable digits.

    Steady-state errors below 0.01 cm are printed as a bound (round-off), above 100 cm too (a
    failed run, whose size is set by chattering at the fin limits).

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.disturbance_table`: ``autopilot``,
        ``speed U (m/s)``, ``moment M_d (N m)``, ``steady-state error (cm)``,
        ``settling 2 % (s)``, ``max |θ| (deg)`` and ``final fin (deg)``.

    Returns
    -------
    pandas.DataFrame
        The same per run as display strings.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import disturbance_display
    >>> df = pd.DataFrame(
    ...     {
    ...         "autopilot": ["study", "paper"],
    ...         "speed U (m/s)": [1.0, 1.0],
    ...         "moment M_d (N m)": [1.0, 1.0],
    ...         "steady-state error (cm)": [3e-5, 512.0],
    ...         "settling 2 % (s)": [61.2, float("nan")],
    ...         "max |θ| (deg)": [27.3, 88.0],
    ...         "final fin (deg)": [4.93, 15.0],
    ...     }
    ... )
    >>> disturbance_display(df)[
    ...     ["Steady-state error (cm)", "Settling 2 % (s)"]
    ... ].to_numpy().tolist()
    [['< 0.01', '61'], ['> 100', 'never']]
    """
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "$M_d$ (N m)": [f"{x:g}" for x in df["moment M_d (N m)"]],
            "Steady-state error (cm)": [_small(x, 0.01, ceiling=100.0) for x in df["steady-state error (cm)"]],
            "Settling 2 % (s)": [_seconds(x) for x in df["settling 2 % (s)"]],
            "max |θ| (°)": [shown(x, _RUN) for x in df["max |θ| (deg)"]],
            "Final fin (°)": [shown(x, _RUN) for x in df["final fin (deg)"]],
        }
    )


def runs_table(runs: dict):
    """Metrics of runs on the REMUS 100, as :func:`run_table`.

    The metrics of each run are :func:`auvlib.vehicle.depth_run.step_metrics` (nonlinear-run
    digits: the chapter does not compare them between machines).

    Parameters
    ----------
    runs : dict
        Label → :class:`auvlib.vehicle.depth_run.DepthRun`.

    Returns
    -------
    pandas.DataFrame
        The columns of :func:`run_table`, one row per run, the label as ``Autopilot``.

    Examples
    --------
    >>> from auvlib.book import runs_table
    >>> from auvlib.vehicle import run_autopilot
    >>> run, _ = run_autopilot("pid", speed=1.0, step=1.0, duration=20.0)
    >>> runs_table({"PID": run}).iloc[0, :3].tolist()
    ['PID', '1', '1']
    """
    from ..vehicle.depth_run import step_metrics

    rows = []
    for label, r in runs.items():
        m = step_metrics(r)
        rows.append(
            {
                "autopilot": label,
                "speed U (m/s)": r.speed,
                "step (m)": r.step,
                "overshoot (%)": 100.0 * m["overshoot"],
                "settling 2 % (s)": m["settling_time"],
                "hard-over bound (s)": m["settling_lower_bound"],
                "max |θ| (deg)": m["max_pitch_deg"],
                "max |δs| (deg)": m["max_fin_deg"],
                "time at fin limit (s)": m["time_at_fin_limit_s"],
                "depth error at end (m)": m["depth_error_at_end"],
            }
        )
    return run_table(pd.DataFrame(rows))


def robust_nonlinear_display(df):
    """:func:`~auvlib.study.autopilot_study.robust_nonlinear_table` (worst of nominal and 8 vertices), portable digits.

    Parameters
    ----------
    df : pandas.DataFrame
        :func:`auvlib.study.autopilot_study.robust_nonlinear_table`: ``autopilot``,
        ``speed U (m/s)``, ``step (m)``, ``worst overshoot (%)``, ``worst settling 2 % (s)``,
        ``worst max |θ| (deg)``, ``nominal hard-over bound (s)`` and ``any diverged``.

    Returns
    -------
    pandas.DataFrame
        The same per case as display strings.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import robust_nonlinear_display
    >>> df = pd.DataFrame(
    ...     {
    ...         "autopilot": ["study"],
    ...         "speed U (m/s)": [2.5],
    ...         "step (m)": [10.0],
    ...         "worst overshoot (%)": [1.23],
    ...         "worst settling 2 % (s)": [21.7],
    ...         "worst max |θ| (deg)": [24.6],
    ...         "nominal hard-over bound (s)": [12.9],
    ...         "any diverged": [False],
    ...     }
    ... )
    >>> robust_nonlinear_display(df).iloc[0].tolist()
    ['study', '2.5', '10', '1.2', '22', '25', '13', 'no']
    """
    return pd.DataFrame(
        {
            "Autopilot": df["autopilot"],
            "U (m/s)": [f"{u:g}" for u in df["speed U (m/s)"]],
            "Step (m)": [f"{s:g}" for s in df["step (m)"]],
            "Worst overshoot (%)": [_small(x, 0.01) for x in df["worst overshoot (%)"]],
            "Worst settling 2 % (s)": [_seconds(x) for x in df["worst settling 2 % (s)"]],
            "Worst max |θ| (°)": [shown(x, _RUN) for x in df["worst max |θ| (deg)"]],
            "Hard-over bound (s)": [shown(x, _RUN) for x in df["nominal hard-over bound (s)"]],
            "Any diverged": ["yes" if v else "no" for v in df["any diverged"]],
        }
    )
