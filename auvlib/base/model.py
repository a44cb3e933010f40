"""Depth-plane models of the AUV (paper Section 2, eq. 5–11).

State order throughout: ``x = [q, z, θ]`` (pitch rate, depth, pitch angle),
input the stern-plane (fin) angle δs, as in eq. 6–7.  Depth ``z`` is positive
downwards, so a positive fin angle pitches the nose down (θ < 0) and the
vehicle dives (ż = −Uθ > 0).
"""

from __future__ import annotations

import control as ct
import numpy as np

from .params import HydroParams, design_speed, model_data
from .validate import check_speed


def depth_plane_ss(params: HydroParams | None = None, speed=None) -> ct.StateSpace:
    """Depth-plane state-space model of eq. 6–7 for any forward speed.

    The speed enters only through the kinematic entry A(2,3) = −U (ż = −Uθ); the
    hydrodynamic coefficients stay those of Table 1 (or of eq. 7).

    Parameters
    ----------
    params : HydroParams, optional
        ``None`` (default) uses the coefficients printed in eq. 7 (−0.82,
        −0.69, −4.16) with A(2,3) = −U, the model the paper designs on.  With a
        :class:`~auvlib.base.params.HydroParams` (e.g. :func:`~auvlib.base.params.table1_params`) the entries are
        computed from eq. 6.
    speed : float, optional
        Forward speed U in m/s (> 0, at most
        ``auvlib.base.validate.MAX_SPEED``); default the design speed
        :func:`~auvlib.base.params.design_speed` (1 m/s).

    Returns
    -------
    control.StateSpace
        States ``[q, z, θ]`` (rad/s, m, rad), input δs (rad), outputs ``[z, θ]``.

    Raises
    ------
    ParameterError
        If ``speed`` is not a number, not finite, not positive or above
        ``auvlib.base.validate.MAX_SPEED``.

    Examples
    --------
    >>> from auvlib.base import depth_plane_ss, table1_params
    >>> sys = depth_plane_ss(table1_params(), speed=1.0)
    >>> round(float(sys.A[0, 0]), 3)
    -0.825
    >>> float(depth_plane_ss(speed=2.0).A[1, 2]), depth_plane_ss().output_labels
    (-2.0, ['z', 'theta'])
    """
    U = check_speed(design_speed() if speed is None else speed)
    if params is None:
        d = model_data()["eq7_printed"]
        A, B = np.array(d["A"], float), np.array(d["B"], float)
    else:
        m = params.inertia
        A = np.array([[params.Mq / m, 0.0, params.Mtheta / m], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
        B = np.array([[params.Mdelta / m], [0.0], [0.0]])
    A[1, 2] = -U
    C = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    return ct.ss(A, B, C, np.zeros((2, 1)), states=["q", "z", "theta"], inputs=["delta_s"], outputs=["z", "theta"])


def eq7_printed_ss() -> ct.StateSpace:
    """The nominal matrices exactly as printed in eq. 7 (A(2,3) = −1.54, i.e. U = 1.54 m/s).

    The paper prints A(2,3) = −1.54 although its design uses U = 1 m/s (eq. 11);
    :func:`~auvlib.base.model.depth_plane_ss` keeps the other printed entries and sets A(2,3) = −U.

    Returns
    -------
    control.StateSpace
        States ``[q, z, θ]``, input δs, all three states as outputs (C = I).

    Examples
    --------
    >>> from auvlib.base import eq7_printed_ss
    >>> sys = eq7_printed_ss()
    >>> float(sys.A[1, 2]), float(sys.B[0, 0]), sys.noutputs
    (-1.54, -4.16, 3)
    """
    d = model_data()["eq7_printed"]
    return ct.ss(
        np.array(d["A"]),
        np.array(d["B"]),
        np.eye(3),
        np.zeros((3, 1)),
        states=["q", "z", "theta"],
        inputs=["delta_s"],
        outputs=["q", "z", "theta"],
    )


def pitch_tf(params: HydroParams | None = None) -> ct.TransferFunction:
    """Pitch transfer function θ/δs of eq. 8.

    With ``params=None`` this is eq. 9 as printed, −4.16/(s² + 0.82 s + 0.69),
    the transfer function the paper designs on.  With a :class:`~auvlib.base.params.HydroParams`
    it is eq. 8 evaluated from those parameters,
    (M_δs/m) / (s² − (M_q/m) s − M_θ/m) with m = I_yy − M_q̇.

    Parameters
    ----------
    params : HydroParams, optional
        Parameters to evaluate eq. 8 with (e.g. :func:`~auvlib.base.params.table1_params`);
        default eq. 9 as printed.

    Returns
    -------
    control.TransferFunction
        Second-order, independent of the speed.

    Examples
    --------
    >>> from auvlib.base import pitch_tf, table1_params
    >>> pitch_tf().den[0][0]
    array([1.  , 0.82, 0.69])
    >>> pitch_tf(table1_params()).den[0][0]
    array([1.    , 0.8247, 0.6927])
    """
    if params is None:
        d = model_data()["eq9_printed"]
        return ct.tf(d["num"], d["den"])
    m = params.inertia
    return ct.tf([params.Mdelta / m], [1.0, -params.Mq / m, -params.Mtheta / m])


def depth_from_pitch_tf(speed=None) -> ct.TransferFunction:
    """Depth kinematics z/θ = −U/s of eq. 10 (eq. 11 at U = 1 m/s).

    Parameters
    ----------
    speed : float, optional
        Forward speed U in m/s; default the design speed 1 m/s.

    Returns
    -------
    control.TransferFunction
        An integrator with gain −U.

    Raises
    ------
    ParameterError
        If ``speed`` is out of range (see :func:`~auvlib.base.validate.check_speed`).
    """
    U = check_speed(design_speed() if speed is None else speed)
    return ct.tf([-U], [1.0, 0.0])


def depth_plant(speed=None, params: HydroParams | None = None) -> ct.TransferFunction:
    """Fin-to-depth plant G(s) = z/δs = (−U/s)·θ/δs (eq. 9 × eq. 10).

    Parameters
    ----------
    speed : float, optional
        Forward speed U in m/s; default the design speed 1 m/s.
    params : HydroParams, optional
        ``None`` (default) uses eq. 9 as printed — the paper's design plant
        4.16 U / (s (s² + 0.82 s + 0.69)).  Pass :func:`~auvlib.base.params.table1_params`
        or a perturbed copy to build it from Table 1 instead.

    Returns
    -------
    control.TransferFunction
        Third-order plant with one pole at the origin (the integrator of eq. 10),
        input δs (rad), output z (m).

    Raises
    ------
    ParameterError
        If ``speed`` is out of range (see :func:`~auvlib.base.validate.check_speed`).

    Examples
    --------
    >>> from auvlib.base import depth_plant
    >>> G = depth_plant()
    >>> G.num[0][0], G.den[0][0]
    (array([4.16]), array([1.  , 0.82, 0.69, 0.  ]))
    >>> depth_plant(speed=2.0).num[0][0]
    array([8.32])
    """
    G = depth_from_pitch_tf(speed) * pitch_tf(params)
    return ct.tf(G.num[0][0], G.den[0][0])
