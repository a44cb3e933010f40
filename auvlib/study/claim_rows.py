"""The qualitative rows of the reproduction report: the claims of Section 6 and their readings.

Each claim of ``data/claims.json`` (:func:`~auvlib.study.reproduce.claims`) is judged on
the measurements ``core`` and ``claims`` of :func:`~auvlib.study.reproduce.measurements`;
a reading within the claim's round-off margin is undecided.
"""

from __future__ import annotations

import math

from ..base.digits import shown
from ..base.params import paper_values
from ..base.verdicts import below, both, status_of
from .reproduce import (
    _margin,
    _stable,
    claims,
    decade,
)


# --------------------------------------------------------------------------- qualitative rows
def _claim_row(key, measured, holds, text, explanation):
    c = claims()[key]
    reading = c["reading"].format(**{k: v for k, v in c.items() if not isinstance(v, str)})
    return {
        "key": key,
        "quantity": f"“{c['quote']}”",
        "where": c["where"],
        "paper": float("nan"),
        "measured": measured,
        "rel_difference": float("nan"),
        "status": status_of(holds),
        "explanation": explanation,
        "unit": "",
        "reading": reading,
        "measured_text": text,
    }


def _agreeing(counts_a, counts_b, relation) -> bool | None:
    """``relation`` of two reversal counts, decided only when it holds alike at swing ± margin."""
    answers = {relation(a, b) for a, b in zip(counts_a, counts_b, strict=True)}
    return answers.pop() if len(answers) == 1 else None


def _slow_mode(core, horizon_s):
    """A sentence on the slowest closed-loop pole when it is slower than ``horizon_s``, else ''."""
    p = core["slowest_pole"]
    if not p < 0 or -1 / p <= horizon_s:
        return ""
    return (
        f" The slowest closed-loop pole is at {shown(p, 'fast')} rad/s (the synthesis shifts the integrator to "
        f"−ε = −{core['shift']:g}), a time constant of {shown(-1 / p, 'fast')} s, far beyond the {horizon_s:g}-s "
        "horizon: what remains of the error decays at that rate."
    )


def _set_point_tracking(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """Overshoot and final value of the H∞ step against the reading of the tracking claim."""
    over = q["overshoot"]
    final = q["final_value"]
    track = c["set_point_tracking"]
    mg = _margin("set_point_tracking")
    ok_over = below(over["hinf"], track["max_overshoot_pct"], mg)
    error_pct = abs(1 - final["hinf"]) * 100
    ok_band = below(error_pct, track["band_pct"], mg)
    side = "short of" if final["hinf"] < 1 else "past"
    words = {True: "within", False: "outside", None: "within round-off of"}
    expl = (
        (f"The depth overshoots by {shown(over['hinf'])} %" if over["hinf"] > 0 else "The depth does not overshoot")
        + f" ({words[ok_over]} the reading's {track['max_overshoot_pct']:g} %); at the end of the paper's "
        f"{track['horizon_s']:g}-s plot it is {shown(error_pct)} % {side} the set point ({words[ok_band]} the "
        f"{track['band_pct']:g} % band)." + (_slow_mode(core, track["horizon_s"]) if ok_band is False else "")
    )
    return _claim_row(
        "set_point_tracking",
        final["hinf"],
        both(ok_over, ok_band),
        f"overshoot {shown(over['hinf'])} %, z({track['horizon_s']:g} s) = {shown(final['hinf'])} m",
        expl,
    )


def _disturbance_rejection(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """‖W1 S‖∞ below the bound of eq. 18 with all four loop transfer functions stable."""
    dist = c["disturbance_rejection"]
    stable = _stable(core["closed_loop_stable"], core["slowest_pole"])
    holds = both(below(q["w1s_norm"], dist["bound"], _margin("disturbance_rejection") * dist["bound"]), stable)
    expl = {
        True: f"The design requirement holds: |W1 S| stays below {dist['bound']:g} at every frequency (its peak, "
        f"{shown(q['w1s_norm'])}, is near {decade(q['w1s_frequency'])} rad/s) and all four loop transfer "
        "functions are stable.",
        False: f"The design requirement does not hold: ‖W1 S‖∞ = {shown(q['w1s_norm'])}"
        + (" with an unstable loop." if stable is False else f", not below {dist['bound']:g}."),
        None: f"‖W1 S‖∞ = {shown(q['w1s_norm'])} or the loop's stability lies within round-off of its threshold: "
        "undecided.",
    }[holds] + " It is the only disturbance requirement the paper states."
    return _claim_row(
        "disturbance_rejection",
        q["w1s_norm"],
        holds,
        f"‖W1 S‖∞ = {shown(q['w1s_norm'])}, loop {'stable' if stable else 'not stable'}",
        expl,
    )


def _input_disturbance(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """Depth error left by a constant fin bias after the reading's horizon."""
    bias = c["input_disturbance"]
    holds = below(q["bias_error"], bias["tolerance_m"], _margin("input_disturbance"))
    expl = {
        True: f"A constant {bias['bias_deg']:g}° fin bias is rejected: {shown(q['bias_error'])} m of depth error "
        f"remain after {bias['horizon_s']:g} s, as the paper says.",
        False: f"A disturbance entering with the fin is not rejected within the reading's horizon: a constant "
        f"{bias['bias_deg']:g}° fin bias leaves {shown(q['bias_error'])} m after {bias['horizon_s']:g} s."
        + _slow_mode(core, bias["horizon_s"]),
        None: f"The depth error left by the bias, {shown(q['bias_error'])} m, is within round-off of the "
        f"{bias['tolerance_m']:g} m of the reading: undecided.",
    }[holds] + (
        " The row “met the requirements of disturbance rejection” reads another claim: the design's "
        "requirement |W1 S| < 1, which bounds disturbances acting at the plant's output. A disturbance "
        "entering with the fin passes through the plant first, and that requirement says nothing about it."
    )
    return _claim_row(
        "input_disturbance",
        q["bias_error"],
        holds,
        f"{shown(q['bias_error'])} m after {bias['horizon_s']:g} s",
        expl,
    )


def _h2_overshoot(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """The H2 (LQG) step overshoots more than the H∞ step."""
    over = q["overshoot"]
    holds = below(over["hinf"], over["h2"], _margin("h2_overshoot"))
    expl = (
        f"The H2 (LQG) loop overshoots by {shown(over['h2'])} %, the H∞ loop by {shown(over['hinf'])} %: "
        + {
            True: "the H2 loop overshoots more, as the paper says.",
            False: "the H2 loop does not overshoot more, against what the paper says.",
            None: "alike within round-off, undecided.",
        }[holds]
    )
    return _claim_row("h2_overshoot", over["h2"], holds, f"H2 {shown(over['h2'])} %, H∞ {shown(over['hinf'])} %", expl)


def _h2_oscillation(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """The H2 step reverses direction more often than the H∞ step."""
    counts = q["reversal_counts"]
    n_h2, n_hinf = counts["h2"][1], counts["hinf"][1]
    holds = _agreeing(counts["h2"], counts["hinf"], lambda a, b: a > b)
    expl = (
        f"The H2 step reverses direction {n_h2} times, the H∞ step {n_hinf} times: "
        + {
            True: "the H2 step swings back and forth before settling, as the paper says.",
            False: "the H2 step does not oscillate more than the H∞ step, against what the paper says.",
            None: "a swing within round-off of the reading's threshold changes the count: undecided.",
        }[holds]
    )
    return _claim_row("h2_oscillation", float(n_h2), holds, f"H2 {n_h2} reversals, H∞ {n_hinf}", expl)


def _fig8_hump(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """A local maximum of σ(S) inside the frequency band of the Fig. 8 hump."""
    hump = c["fig8_hump"]
    mg = _margin("fig8_hump")
    lo, hi = hump["low_rad_s"], hump["high_rad_s"]
    maxima = q["sigma_maxima"]
    inside = [w for w in maxima if lo * (1 + mg) <= w <= hi * (1 - mg)]
    edge = [w for w in maxima if lo * (1 - mg) <= w <= hi * (1 + mg) and w not in inside]
    holds = True if inside else (None if edge else False)
    g0, g1 = q["sigma_grid"]
    at_paper = decade(paper_values()["sensitivity_peak_frequency"]["value"])
    listed = ", ".join(f"{shown(w, 'controller')} rad/s" for w in maxima)
    expl = (
        f"Between {g0:g} and {g1:g} rad/s σ(S) has "
        + (
            f"local maxima at {listed}"
            if len(maxima) > 1
            else f"one local maximum, at {listed}"
            if maxima
            else "no local maximum"
        )
        + f" (the |S| peak of Figs 6–7 is at {shown(core['sensitivity_peak_frequency'])} rad/s). "
        + {
            True: f"So it has a hump between {lo:g} and {hi:g} rad/s, as the paper says.",
            False: f"Between {lo:g} and {hi:g} rad/s it has none: there is no hump at the paper's frequency "
            f"(|S| = {shown(core['S_at_paper_frequency'])} at {at_paper} rad/s).",
            None: f"A maximum lies within round-off of an edge of [{lo:g}, {hi:g}] rad/s: undecided.",
        }[holds]
    )
    n_in = len(inside) + len(edge)
    return _claim_row(
        "fig8_hump",
        float(n_in),
        holds,
        f"{n_in} local maxima of σ(S) in [{lo:g}, {hi:g}] rad/s",
        expl,
    )


def _fig11_pitch(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """The pitch of Fig. 11 returns to level and stays within the small-angle range."""
    pitch = c["fig11_pitch"]
    mg = _margin("fig11_pitch")
    levels = below(q["final_pitch_deg"], pitch["final_deg"], mg)
    small = below(q["max_pitch_deg"], pitch["max_deg"], mg)
    expl = {
        True: f"The pitch returns to level (|θ({pitch['horizon_s']:g} s)| = {shown(q['final_pitch_deg'], 'fast')}°).",
        False: f"The pitch does not return to level: |θ({pitch['horizon_s']:g} s)| = {shown(q['final_pitch_deg'])}°.",
        None: "Whether the pitch is level at the end lies within round-off of the reading: undecided.",
    }[levels] + {
        True: f" It stays within the small-angle range of the linear model (max |θ| = {shown(q['max_pitch_deg'])}°).",
        False: f" Its excursion on the way, max |θ| = {shown(q['max_pitch_deg'])}°, is outside the small-angle range "
        f"of the linear model (|θ| ≤ {pitch['max_deg']:g}°): the reading fails, and the linear model's pitch is not "
        f"a vehicle's. It is driven by a fin command of up to {shown(math.degrees(q['peak_control']))}°. What a real "
        "vehicle with a limited stern plane does is the subject of the chapter Beyond the paper.",
        None: f" Its largest excursion, {shown(q['max_pitch_deg'])}°, lies within round-off of the small-angle "
        "range: undecided.",
    }[small]
    level_word = {True: "<", False: "≥", None: "≈"}[levels]
    return _claim_row(
        "fig11_pitch",
        q["max_pitch_deg"],
        both(levels, small),
        f"max |θ| = {shown(q['max_pitch_deg'])}°, |θ({pitch['horizon_s']:g} s)| {level_word} {pitch['final_deg']:g}°",
        expl,
    )


def _mixed_no_oscillation(core: dict, q: dict, c: dict, mixed_reproduced: bool | None) -> dict:
    """The closest searched mixed design never reverses direction."""
    over = q["overshoot"]
    counts = q["reversal_counts"]
    n_mixed = counts["mixed"][1]
    holds = _agreeing(counts["mixed"], counts["mixed"], lambda a, _: a == 0)
    closest = "The closest searched mixed design"
    expl = {
        True: f"{closest} never reverses direction: no oscillation, as the paper says.",
        False: f"{closest} reverses direction {n_mixed} time(s) (overshoot {shown(over['mixed'])} %)"
        + (
            ", like the H∞ design." if n_mixed == counts["hinf"][1] else f", the H∞ design {counts['hinf'][1]} time(s)."
        ),
        None: f"{closest}: a swing within round-off of the reading's threshold changes the count: undecided.",
    }[holds]
    expl += {
        True: " The paper's mixed design is reproduced (rows above): this reading is of it.",
        None: " Whether the paper's mixed design is reproduced is undecided (rows above).",
    }.get(
        mixed_reproduced,
        " The paper's mixed design is not reproduced (rows above), so this reading is of the closest design found.",
    )
    return _claim_row(
        "mixed_no_oscillation",
        float(n_mixed),
        holds,
        f"{n_mixed} reversal(s), overshoot {shown(over['mixed'])} %",
        expl,
    )


#: The rule of each claim of ``data/claims.json``, in the report's order: ``(key, rule)``,
#: ``rule(core, claims_measured, claims_data, mixed_reproduced) -> row``.
CLAIM_RULES = (
    ("set_point_tracking", _set_point_tracking),
    ("disturbance_rejection", _disturbance_rejection),
    ("input_disturbance", _input_disturbance),
    ("h2_overshoot", _h2_overshoot),
    ("h2_oscillation", _h2_oscillation),
    ("fig8_hump", _fig8_hump),
    ("fig11_pitch", _fig11_pitch),
    ("mixed_no_oscillation", _mixed_no_oscillation),
)


def claim_rows(m: dict, mixed_reproduced: bool | None = None) -> dict:
    """One row per qualitative claim of Section 6, from measurements ``m`` (``core`` and ``claims``).

    ``mixed_reproduced`` says whether the paper's mixed design is reproduced (the
    mixed rows), which decides how the last row's sentence speaks of the design it reads.
    Each claim is judged by its rule in ``CLAIM_RULES``; the mixed design's claim only
    when ``m`` was measured with the mixed search (``claim_measurements(with_mixed=True)``).
    """
    core, q, c = m["core"], m["claims"], claims()
    measured_mixed = "mixed" in q["reversal_counts"]
    return {
        key: rule(core, q, c, mixed_reproduced)
        for key, rule in CLAIM_RULES
        if measured_mixed or key != "mixed_no_oscillation"
    }
