"""The study's H∞ depth autopilot for the REMUS 100: two mixed-sensitivity loops in cascade.

:func:`study_design` synthesises, at one speed, a pitch loop and a depth loop with
:func:`auvlib.control.synthesis.hinf_design` (the mixed-sensitivity problem of the paper's
Section 5 with the weights of ``data/autopilot.json``, scaled with the speed) on the
linearisations of :mod:`auvlib.vehicle.cascade`, and checks each synthesis
(:func:`verify_loop`) and the whole cascade; the result is a :class:`StudyDesign`, from
which :func:`auvlib.vehicle.autopilot.make_autopilot` builds the run-time
:class:`~auvlib.vehicle.controllers.CascadeAutopilot`.

Examples
--------
>>> from auvlib.vehicle import study_design
>>> d = study_design(1.0)
>>> d.verified, d.cascade["stable"]
(True, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from .cascade import (
    cascade_check,
    descent_gain,
    inner_step_overshoot,
    outer_plant,
    pitch_plant,
    rate_damping_gain,
)
from .controllers import CascadeAutopilot, ReferenceTrajectory
from .discrete import DiscreteController
from .specification import (
    autopilot_data,
    specified_speed_range,
)


def _weights(w: dict, plant_relative_degree: int, speed: float):
    """Mixed-sensitivity weights from one loop's entry of ``data/autopilot.json``.

    With ``ws = U`` (``speed_scaled``) or 1: W1 = (s/M + wb·ws)/(s + wb·ws·A),
    W2 = w2 (s/(wu·ws) + 1)/(s/(wu·ws·r) + 1), W3 = (s/(wt·ws) + 1/Mt)².
    """
    import control as ct

    from ..control.weights import validate_weights

    ws = float(speed) if w.get("speed_scaled", False) else 1.0
    M, wb, A = float(w["M"]), float(w["wb"]) * ws, float(w["A"])
    W1 = ct.tf([1.0 / M, wb], [1.0, wb * A])
    w2, wu, r = float(w["W2"]), float(w["wu"]) * ws, float(w["r"])
    W2 = ct.tf([w2 / wu, w2], [1.0 / (wu * r), 1.0])
    wt, Mt = float(w["wt"]) * ws, float(w["Mt"])
    W3 = ct.tf(np.polymul([1.0 / wt, 1.0 / Mt], [1.0 / wt, 1.0 / Mt]), [1.0])
    return validate_weights(W1, W2, W3, plant_relative_degree)


def _minimal(K, tol: float = 1e-7):
    """Controller with near pole–zero cancellations removed (the central controller copies the
    regularised plant's shifted poles, cancelled by zeros, into itself)."""
    import control as ct

    Km = ct.minreal(ct.ss(K), tol=tol, verbose=False)
    return ct.ss(Km.A, Km.B, Km.C, Km.D)


@dataclass
class StudyDesign:
    """The study autopilot's verified H∞ designs at one speed (see :func:`study_design`).

    Attributes
    ----------
    speed, kq : float
        Design speed (m/s) and the rate damper's gain (rad per rad/s).
    inner, outer : auvlib.control.synthesis.Design
        Pitch loop (θ_ref − θ → u) and depth loop (r − z → θ_ref); ``K`` minimal.
    inner_verification, outer_verification : auvlib.control.verify.Verification
        :func:`verify_loop` (:func:`auvlib.control.verify.verify_design`) on each loop's exact design plant.
    cascade : dict
        :func:`~auvlib.vehicle.cascade.cascade_check` of the whole loop on the full REMUS
        linearisation.
    pitch_limit : float
        Clip of θ_ref (rad): ``study.pitch_limit_deg``, lowered to
        ``study.pitch_peak_deg / (1 + inner_overshoot)`` where the pitch loop overshoots more.
    inner_overshoot : float
        Overshoot of the closed pitch loop's linear step response θ_ref → θ (fraction), see
        ``inner_step_overshoot``.
    descent_gain : float
        ż/θ_ref of the closed inner loop at DC (m/s per rad, negative: nose down dives), from
        the unreduced linearisation; the pitch feedforward is θ_ff = v_f / descent_gain.
    trajectory_tau, trajectory_offset : float
        :class:`~auvlib.vehicle.controllers.ReferenceTrajectory` time constant (s) and
        offset (m) at this speed.
    servo_tau : float
        Servo lag (s) of the design plants.
    box_abscissae, box_input_peaks : numpy.ndarray
        Box design only (else empty): spectral abscissa (1/s) of the linear cascade and
        peak of its input sensitivity at each controllable corner of the coefficient box.
    rate_gain_tried : tuple of dict
        Box design only: the candidates (rate gain, pitch-reference rate) and their scores.
    box_margin : float
        Stability margin (1/s) the box design asks of every corner.
    box_designed : bool
        Whether this is the box design (``study_design(..., box=True)``).
    pitch_ref_rate : float or None
        Rate limit of θ_ref (rad/s), None for none: ``study.pitch_ref_rate_deg_s``, or the box
        design's choice.
    box_robust, linear_checks_passed, within_specified_speed_range, verified : bool
        See the properties below.

    Examples
    --------
    >>> import math
    >>> from auvlib.vehicle import study_design
    >>> d = study_design(1.0)
    >>> d.linear_checks_passed, d.within_specified_speed_range, d.box_designed
    (True, True, False)
    >>> d.kq  # the rate damper's kq0/U
    3.0
    >>> bool(math.degrees(d.pitch_limit) < 30.0)
    True
    """

    speed: float
    kq: float
    inner: object
    outer: object
    inner_verification: object
    outer_verification: object
    cascade: dict
    pitch_limit: float
    inner_overshoot: float
    descent_gain: float
    trajectory_tau: float
    trajectory_offset: float
    servo_tau: float
    box_abscissae: np.ndarray = field(default_factory=lambda: np.zeros(0))
    box_input_peaks: np.ndarray = field(default_factory=lambda: np.zeros(0))
    rate_gain_tried: tuple = ()
    box_margin: float = 0.0
    box_designed: bool = False
    pitch_ref_rate: float | None = None

    @property
    def box_robust(self) -> bool:
        """The linear cascade is stable, with ``box_margin`` (1/s) to spare, at every controllable box corner
        (computed for the box design, ``box=True``, only; false otherwise)."""
        return bool(self.box_abscissae.size and self.box_abscissae.max() < -self.box_margin)

    @property
    def linear_checks_passed(self) -> bool:
        """Both syntheses verified (stable, norm within γ) and the full cascade stable on the linearisation;
        for the box design also at every controllable corner of the coefficient box (:attr:`box_robust`)."""
        ok = self.inner_verification.ok and self.outer_verification.ok and self.cascade["stable"]
        return bool(ok and (self.box_robust or not self.box_designed))

    @property
    def within_specified_speed_range(self) -> bool:
        """Whether the design speed lies in :func:`~auvlib.vehicle.specification.specified_speed_range`.

        There the nonlinear runs meet the specification.
        """
        lo, hi = specified_speed_range()
        return bool(lo <= self.speed <= hi)

    @property
    def verified(self) -> bool:
        """The linear checks passed *and* the speed is one at which the nonlinear runs meet the specification.

        Outside :func:`~auvlib.vehicle.specification.specified_speed_range` the linear checks
        can all pass while the nonlinear runs overshoot and pitch beyond the limits (4 m/s),
        so such a design is not called verified.
        """
        return self.linear_checks_passed and self.within_specified_speed_range


def verify_loop(design):
    """:func:`auvlib.control.verify.verify_design`, with the norm taken on a minimal closed loop when needed.

    The exact generalised plant of a depth loop keeps, next to the plant's integrator, the
    integrator of its W3·G block; closed around the controller, one copy can be left
    uncontrollable from the reference at s = 0 to rounding, and the Hamiltonian norm test
    (which first checks stability of the whole realisation) then returns ∞ although S, T, KS,
    GS are all stable.  In that case (only) the norm is recomputed on ``control.minreal``
    of the closed loop, and if that still holds the marginal mode, by a dense frequency sweep
    from 1e-4 to 1e3 rad/s (a lower bound, so the check is then slightly optimistic); the
    stability verdict is always that of :func:`auvlib.control.loops.loop_functions`. (The generalised
    plant now keeps one copy of the integrator, :func:`auvlib.control.plant.mixed_sensitivity_plant`,
    so this fallback is kept only for plants given in another realisation.)

    Parameters
    ----------
    design : auvlib.control.synthesis.Design
        An H∞ design (with its exact generalised plant ``P_exact``).

    Returns
    -------
    auvlib.control.verify.Verification
        Stability of the closed loop and its norm against the design's γ.

    Examples
    --------
    >>> from auvlib.vehicle import study_design, verify_loop
    >>> v = verify_loop(study_design(1.0).inner)
    >>> v.ok, v.closed_loop_stable
    (True, True)
    """
    import control as ct

    from ..control.norms import hinf_norm, hinf_norm_sweep
    from ..control.verify import verify_design, with_norm

    v = verify_design(design)
    if v.closed_loop_stable and not math.isfinite(v.hinf_norm):
        cl = ct.minreal(design.P_exact.lft(design.K, 1, 1), verbose=False)
        n, w = hinf_norm(cl)
        if not math.isfinite(n):  # a marginal copy of the integrator survives: a dense sweep off s = 0
            n, w = hinf_norm_sweep(cl, np.logspace(-4, 3, 6000))
        v = with_norm(v, n, w)
    return v


def _design_loops(speed: float, servo_tau: float, kq: float, outer_A: float | None = None):
    """The two H∞ loops at ``speed`` for rate-damper gain ``kq`` (nominal plant, ``data/autopilot.json`` weights).

    ``outer_A``: the depth loop's W1 low-frequency ratio A instead of ``study.outer.A`` (the
    depth controller's near-integrator sits at −ω_b U A, its DC gain grows as 1/A)."""

    from ..control.plant import relative_degree
    from ..control.synthesis import hinf_design

    st = autopilot_data()["study"]
    backoff = float(st["backoff"])
    Gi = pitch_plant(speed, servo_tau, kq)
    Wi = _weights(st["inner"], relative_degree(Gi), speed)
    inner = hinf_design(Gi, Wi, backoff=backoff, rtol=1e-5, input_disturbance=float(st["inner"]["input_disturbance"]))
    inner = replace(inner, K=_minimal(inner.K))
    Go = outer_plant(speed, inner.K, servo_tau, kq=kq, reduce_to=st["outer_plant_order"])
    Wo = _weights(st["outer"] if outer_A is None else {**st["outer"], "A": float(outer_A)}, relative_degree(Go), speed)
    outer = hinf_design(Go, Wo, backoff=backoff, rtol=1e-5, input_disturbance=float(st["outer"]["input_disturbance"]))
    outer = replace(outer, K=_minimal(outer.K))
    return inner, outer


def _assemble_design(speed: float, servo_tau: float, kq: float, inner, outer, box_info=None) -> StudyDesign:
    """The StudyDesign of two H∞ loops at ``speed``: pitch limit, reference filter, verifications.

    ``box_info``: ``(abscissae, peaks, tried)`` of the box design, or None (the nominal design)."""
    cfg = autopilot_data()
    st = cfg["study"]
    lim = math.radians(float(st.get("pitch_limit_deg", cfg["pitch_limit_deg"])))
    overshoot = inner_step_overshoot(speed, inner.K, kq, servo_tau)
    if st.get("pitch_peak_deg") is not None:
        # the pitch loop overshoots a held pitch reference by its own step overshoot: limit the
        # reference so that the peak stays at pitch_peak_deg (lower at speed, where the loop is less damped)
        lim = min(lim, math.radians(float(st["pitch_peak_deg"])) / (1.0 + overshoot))
    g = descent_gain(speed, inner.K, kq, servo_tau)
    tr = st["trajectory"]
    tau = float(tr["tau_s"]) / (speed if tr.get("tau_speed_scaled", False) else 1.0)
    box_abscissae, box_peaks, kq_tried = box_info if box_info is not None else (np.zeros(0), np.zeros(0), ())
    return StudyDesign(
        speed=speed,
        kq=kq,
        inner=inner,
        outer=outer,
        inner_verification=verify_loop(inner),
        outer_verification=verify_loop(outer),
        cascade=cascade_check(speed, inner.K, outer.K, kq, servo_tau),
        pitch_limit=lim,
        inner_overshoot=overshoot,
        descent_gain=g,
        trajectory_tau=tau,
        trajectory_offset=float(tr["offset_m"]) * (speed if tr.get("offset_speed_scaled", False) else 1.0),
        servo_tau=servo_tau,
        box_abscissae=box_abscissae,
        box_input_peaks=box_peaks,
        rate_gain_tried=kq_tried,
        box_margin=float(st["box_design"]["stability_margin_per_s"]),
        box_designed=box_info is not None,
        pitch_ref_rate=None if st.get("pitch_ref_rate_deg_s") is None else math.radians(st["pitch_ref_rate_deg_s"]),
    )


@lru_cache(maxsize=64)
def _study_design_cached(speed: float, servo_tau: float, box: bool = False) -> StudyDesign:
    if box:
        from .box_design import _box_design  # the box design builds on this module

        return _box_design(speed, servo_tau)
    kq = rate_damping_gain(speed)
    inner, outer = _design_loops(speed, servo_tau, kq)
    return _assemble_design(speed, servo_tau, kq, inner, outer)


def study_design(speed: float = 1.0, servo_tau: float = 0.1, box: bool = False) -> StudyDesign:
    """The study's H∞ autopilot designed at ``speed`` (cached; gain scheduling by design point).

    Structure (successive loop closure; each H∞ loop is a mixed-sensitivity problem of
    :func:`auvlib.control.synthesis.hinf_design` with a plant-input disturbance channel, so that no
    controller cancels the plant's slow poles, checked by :func:`auvlib.control.verify.verify_design`):

    1. rate damper δ_cmd = u + kq q (pitch rate is measured; the Munk moment makes the nominal
       hull statically unstable): kq = ``study.rate_gain_kq0``/U, tuned on Prestero's vehicle;
       with ``box=True`` (the ``"robust"`` autopilot) kq = c/U with c chosen over the
       coefficient box (:mod:`auvlib.vehicle.coefficient_box`, the box design of
       :mod:`auvlib.vehicle.box_design`): a multi-model choice, the box's controllable
       corners as design models;
    2. inner H∞ pitch loop u = Ki(s)(θ_ref − θ) on servo lag × damped vehicle, weights
       ``study.inner`` scaled with U (bandwidth ∝ U like the instability); its integral
       action rejects a pitch-moment disturbance at the pitch level;
    3. outer H∞ depth loop θ_ref = sat(Ko(s)(r_f − z)) on the closed inner loop × depth
       kinematics (balanced truncation to ``outer_plant_order`` states), weights
       ``study.outer``; θ_ref is clipped at the pitch limit, so ``|θ|`` stays within 30°;
       its integral action removes the depth offset of the disturbance's heave force.

    The whole loop is then checked on the full linearisation
    (:func:`~auvlib.vehicle.cascade.cascade_check`).

    Parameters
    ----------
    speed : float
        Design speed (m/s), rounded to 1e-6 for the cache.
    servo_tau : float
        Servo lag (s) in the design plants.
    box : bool
        The box design (the ``"robust"`` autopilot): minutes of nonlinear runs on its
        design set the first time.

    Returns
    -------
    StudyDesign

    Raises
    ------
    ParameterError
        For a speed outside the autopilots' range, before any synthesis.

    Examples
    --------
    >>> from auvlib.vehicle import study_design
    >>> d = study_design(1.0)
    >>> d.verified, study_design(1.0) is d  # cached
    (True, True)
    >>> study_design(0.1)
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: speed: must be in [0.5, 4], got 0.1
    """
    from ..base.validate import check_autopilot_speed

    speed = check_autopilot_speed(speed)  # before any synthesis: the weights scale with U
    return _study_design_cached(round(float(speed), 6), float(servo_tau), bool(box))


def _cascade_autopilot(d: StudyDesign, dt, method, anti_windup, fin, rate, pitch_limit_deg, trajectory_tau):
    """The run-time :class:`CascadeAutopilot` of a StudyDesign (see :func:`make_autopilot`)."""
    speed = d.speed
    st = autopilot_data()["study"]
    aw_in = float(st.get("aw_speed_inner", 0.5))
    aw_out = float(st.get("aw_speed_outer", 0.1))
    aw = "conditional" if anti_windup is None else (anti_windup or None)
    inner = DiscreteController(d.inner.K.A, d.inner.K.B, d.inner.K.C, d.inner.K.D, dt, method, aw, aw_in)
    zs = st.get("integral_zone_speed")
    zs = None if zs is None else float(zs)
    outer = DiscreteController(d.outer.K.A, d.outer.K.B, d.outer.K.C, d.outer.K.D, dt, method, aw, aw_out, zs)
    lim = d.pitch_limit if pitch_limit_deg is None else math.radians(pitch_limit_deg)
    tau = d.trajectory_tau if trajectory_tau is None else float(trajectory_tau)
    traj = ReferenceTrajectory(tau, d.trajectory_offset, dt)
    lo, hi = specified_speed_range()
    info = {
        "inner_gamma": d.inner.gamma,
        "outer_gamma": d.outer.gamma,
        "verified": d.verified,
        "linear_checks_passed": d.linear_checks_passed,
        "within_specified_speed_range": d.within_specified_speed_range,
        "specified_speed_min_m_s": lo,
        "specified_speed_max_m_s": hi,
        "box_designed": d.box_designed,
    }
    ff = d.descent_gain if st["trajectory"].get("feedforward", False) else None
    prl = d.pitch_ref_rate
    iz = st.get("integral_zone_m")
    iz = None if iz is None else float(iz) * speed
    zc = float(st.get("integral_zone_closing", 0.0)) * speed
    bd = st["box_design"]
    cascade = CascadeAutopilot(
        outer,
        inner,
        lim,
        fin,
        rate,
        traj,
        ff,
        dt,
        d.kq,
        info,
        prl,
        iz,
        speed,
        zc,
        zone_rate_window=float(bd["zone_rate_window_s"]) if d.box_designed else None,
        zone_rate_fraction=float(bd["zone_rate_fraction"]),
    )
    cascade.kind = "robust" if d.box_designed else "study"
    return cascade
