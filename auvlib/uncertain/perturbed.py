"""The paper's plant (eq. 9–11) with the Section 6 coefficient factors applied.

Its coefficients, the perturbed pitch transfer function, plant and state-space model.
"""

from __future__ import annotations

import control as ct
import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed, model_data, table1_params
from .uncertainty import (
    as_factor_array,
)

__all__ = [
    "inertia_ratio",
    "perturbed_pitch_tf",
    "perturbed_plant",
    "perturbed_state_space",
    "plant_coefficients",
]


def _printed():
    d = model_data()["eq9_printed"]
    num, den = d["num"], d["den"]
    if len(num) != 1 or len(den) != 3 or den[0] != 1.0:
        raise ValueError("data/model.json: eq9_printed must be num=[b], den=[1, a1, a0]")
    return float(num[0]), float(den[1]), float(den[2])


def inertia_ratio(f_qdot):
    """ρ = (I_yy − M_q̇)/(I_yy − M_q̇ f2) from Table 1 (1 at the nominal point).

    Parameters
    ----------
    f_qdot : float or array_like
        Factor(s) f2 on M_q̇.

    Returns
    -------
    numpy.ndarray
        ρ, same shape as ``f_qdot``.

    Raises
    ------
    ParameterError
        If a factor makes the pitch inertia I_yy − M_q̇ f2 zero or negative.
    """
    tp = table1_params()
    m0 = tp.Iyy - tp.Mqdot
    m = tp.Iyy - tp.Mqdot * np.asarray(f_qdot, float)
    if np.any(m <= 0):
        raise ParameterError("factors: M_qdot factor makes the pitch inertia I_yy − M_qdot non-positive")
    return m0 / m


def plant_coefficients(factors=None):
    """Coefficients (b, a1, a0) of θ/δs = b/(s² + a1 s + a0) (eq. 9) for N perturbations.

    Vectorised form of :func:`perturbed_plant` for the batched code of
    :mod:`auvlib.uncertain.montecarlo`.

    Parameters
    ----------
    factors : dict, sequence of dicts or array (3,) / (N, 3)
        Multiplicative factors (see the module notes); ``None`` is nominal.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``b`` (rad/s² per rad), ``a1`` (1/s), ``a0`` (1/s²), each of shape (N,) (or ()
        for one perturbation).  ``b`` is the pitch numerator (negative: eq. 9); the
        depth plant is z/δs = −U b/(s (s² + a1 s + a0)).

    Raises
    ------
    ParameterError
        As ``as_factor_array``, or for a non-positive pitch inertia.

    Examples
    --------
    >>> from auvlib.uncertain import plant_coefficients, vertex_factors
    >>> b, a1, a0 = plant_coefficients()  # the printed eq. 9
    >>> float(b), float(a1), float(a0)
    (-4.16, 0.82, 0.69)
    >>> plant_coefficients(vertex_factors())[0].shape
    (8,)
    """
    f = as_factor_array(factors)
    b_p, a1_p, a0_p = _printed()
    rho = inertia_ratio(f[..., 1])
    return b_p * f[..., 0] * rho, a1_p * rho, a0_p * f[..., 2] * rho


def _scalar_coefficients(factors):
    f = as_factor_array(factors)
    if f.ndim != 1:
        raise ParameterError("factors: expected one perturbation (a dict or shape (3,))")
    return tuple(float(c) for c in plant_coefficients(f))


def perturbed_pitch_tf(factors=None) -> ct.TransferFunction:
    """Perturbed pitch transfer function θ/δs (eq. 8–9).

    Parameters
    ----------
    factors : dict or array (3,), optional
        One perturbation; ``None`` gives :func:`auvlib.base.model.pitch_tf`.

    Returns
    -------
    control.TransferFunction
        b/(s² + a1 s + a0), see :func:`plant_coefficients`.

    Raises
    ------
    ParameterError
        For more than one perturbation, or as ``as_factor_array``.
    """
    b, a1, a0 = _scalar_coefficients(factors)
    return ct.tf([b], [1.0, a1, a0])


def perturbed_plant(factors=None, speed=None) -> ct.TransferFunction:
    """Perturbed fin-to-depth plant z/δs (eq. 9 × eq. 10) for one perturbation.

    Parameters
    ----------
    factors : dict or array (3,), optional
        ``{"Mdelta": f1, "Mqdot": f2, "Mtheta": f3}``; ``None`` or all ones
        gives exactly :func:`auvlib.base.model.depth_plant` (the design plant).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    control.TransferFunction
        −U b / (s³ + a1 s² + a0 s) (m per rad), see the module notes for b, a1, a0.

    Raises
    ------
    ParameterError
        For a bad speed, more than one perturbation, unknown keys or non-finite
        factors, or a non-positive pitch inertia.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.base import depth_plant
    >>> from auvlib.uncertain import perturbed_plant
    >>> G0, G = perturbed_plant(), perturbed_plant({"Mdelta": 1.2})  # +20 % fin moment
    >>> bool(np.array_equal(G0.den[0][0], depth_plant().den[0][0]))
    True
    >>> float(G.num[0][0][-1] / G0.num[0][0][-1])
    1.2
    >>> perturbed_plant({"Mq": 1.1})
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: factors: unknown parameter(s) ['Mq']; ...
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _scalar_coefficients(factors)
    return ct.tf([-U * b], [1.0, a1, a0, 0.0])


def perturbed_state_space(factors=None, speed=None) -> ct.StateSpace:
    """Perturbed depth-plane state-space model (eq. 6–7) with outputs ``[z, θ]``.

    Used for the pitch response (Fig. 11) of perturbed plants.

    Parameters
    ----------
    factors : dict or array (3,), optional
        One perturbation; ``None`` is nominal, equal to
        :func:`auvlib.base.model.depth_plane_ss` (printed eq. 7 with A(2,3) = −U).
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    control.StateSpace
        States ``[q, z, theta]`` (rad/s, m, rad), input ``delta_s`` (rad), outputs
        ``[z, theta]``.

    Raises
    ------
    ParameterError
        As :func:`perturbed_plant`.

    Examples
    --------
    >>> from auvlib.uncertain import perturbed_state_space
    >>> sys = perturbed_state_space({"Mqdot": 1.25})
    >>> sys.state_labels, sys.output_labels
    (['q', 'z', 'theta'], ['z', 'theta'])
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _scalar_coefficients(factors)
    A = np.array([[-a1, 0.0, -a0], [0.0, 0.0, -U], [1.0, 0.0, 0.0]])
    B = np.array([[b], [0.0], [0.0]])
    C = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    return ct.ss(A, B, C, np.zeros((2, 1)), states=["q", "z", "theta"], inputs=["delta_s"], outputs=["z", "theta"])
