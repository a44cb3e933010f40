"""loop_batch."""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed
from ..control.frequency import frequency_response, hessenberg_realisation
from .uncertainty import (
    as_factor_array,
    plant_coefficients,
)

__all__ = [
    "ClosedLoopBatch",
    "ControllerModel",
    "batch_poles",
    "closed_loop_batch",
    "prepare_controller",
]


def _as_ss(K) -> ct.StateSpace:
    if isinstance(K, ct.StateSpace):
        Ks = K
    elif isinstance(K, ct.TransferFunction):
        Ks = ct.ss(K)
    elif hasattr(K, "K") and isinstance(K.K, (ct.StateSpace, ct.TransferFunction)):
        return _as_ss(K.K)
    else:
        raise ParameterError(
            f"K: expected a python-control StateSpace/TransferFunction or a Design, got {type(K).__name__}"
        )
    if not Ks.isctime() or Ks.ninputs != 1 or Ks.noutputs != 1:
        raise ParameterError("K: must be a continuous-time SISO controller")
    return Ks


@dataclass(frozen=True)
class ControllerModel:
    """A SISO controller prepared for batched use.

    The realisation is kept as given (no balancing: for the H∞ controller,
    whose entries reach ~1e6, diagonal balancing made the low-frequency
    response *less* accurate).  Its orthogonal Hessenberg form
    ``H = Qᵀ A Q`` (:func:`auvlib.control.frequency.hessenberg_realisation`)
    is kept, so that the many evaluations of K(jω) of a Monte Carlo skip the
    reduction; they use the ``"structured"`` solver of
    :func:`auvlib.control.frequency.frequency_response`, the fastest for one system
    at many frequencies.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        Realisation (n_K, n_K), (n_K,), (n_K,), scalar D as float.
    H, Bh, Ch : numpy.ndarray
        Hessenberg form and transformed B, C.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: float
    H: np.ndarray
    Bh: np.ndarray
    Ch: np.ndarray

    @property
    def nstates(self) -> int:
        return self.A.shape[0]

    def freqresp(self, omega) -> np.ndarray:
        """K(jω) for an array of frequencies of any shape (complex array, same shape)."""
        G = frequency_response(
            self.H, self.Bh[:, None], self.Ch[None], [[self.D]], omega, method="structured", hessenberg=True
        )
        return G[..., 0, 0]


def prepare_controller(K) -> ControllerModel:
    """Prepare a SISO controller (realisation and Hessenberg form) for batched use.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction or Design
        Controller (u = K e); a :class:`~auvlib.control.synthesis.Design` is accepted,
        and a :class:`ControllerModel` is returned as it is.
    """
    if isinstance(K, ControllerModel):
        return K
    Ks = _as_ss(K)
    A, B, C, D = (np.atleast_2d(np.asarray(M, float)) for M in (Ks.A, Ks.B, Ks.C, Ks.D))
    n = Ks.nstates
    if n:
        H, Bh, Ch = hessenberg_realisation(A, B, C)
        Bh, Ch = Bh[:, 0], Ch[0]
    else:
        A, B, C = np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0))
        H, Bh, Ch = np.zeros((0, 0)), np.zeros(0), np.zeros(0)
    return ControllerModel(A.copy(), B[:, 0].copy(), C[0].copy(), float(D[0, 0]), H, Bh, Ch)


@dataclass(frozen=True)
class ClosedLoopBatch:
    """Closed-loop matrices of N perturbed loops with one controller.

    Attributes
    ----------
    A : numpy.ndarray
        (N, n, n) state matrices, n = 3 + n_K; plant states ``[q, z, θ]`` first.
    B : numpy.ndarray
        (N, n) input vectors (reference r).
    C : numpy.ndarray
        (3, n) output rows for ``z``, ``θ``, ``u`` (the same for every sample).
    D : numpy.ndarray
        (3,) feedthrough of ``z``, ``θ``, ``u``.
    b, a1, a0 : numpy.ndarray
        (N,) plant coefficients (see :func:`auvlib.uncertain.uncertainty.plant_coefficients`).
    speed : float
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    b: np.ndarray
    a1: np.ndarray
    a0: np.ndarray
    speed: float

    @property
    def n(self) -> int:
        """Closed-loop state dimension 3 + n_K."""
        return self.A.shape[1]

    @property
    def size(self) -> int:
        """Number of samples N."""
        return self.A.shape[0]

    def __getitem__(self, idx) -> ClosedLoopBatch:
        return ClosedLoopBatch(
            self.A[idx], self.B[idx], self.C, self.D, self.b[idx], self.a1[idx], self.a0[idx], self.speed
        )


def closed_loop_batch(K, factors=None, speed=None, coefficients=None) -> ClosedLoopBatch:
    """Build the N closed-loop state matrices of ``e = r − z``, ``u = K e`` at once.

    Parameters
    ----------
    K : control.StateSpace, ControllerModel or Design
    factors : array (N, 3) or list of dicts, optional
        Perturbations; ``None`` is the nominal plant.
    speed : float, optional
        Forward speed U (m/s), default the design speed.
    coefficients : tuple of arrays, optional
        ``(b, a1, a0)`` instead of ``factors``.

    Returns
    -------
    ClosedLoopBatch
    """
    Km = K if isinstance(K, ControllerModel) else prepare_controller(K)
    U = check_speed(design_speed() if speed is None else speed)
    if coefficients is None:
        f = np.atleast_2d(as_factor_array(factors))
        b, a1, a0 = plant_coefficients(f)
    else:
        b, a1, a0 = (np.atleast_1d(np.asarray(c, float)) for c in coefficients)
    N, nk = b.shape[0], Km.nstates
    n = 3 + nk
    A = np.zeros((N, n, n))
    A[:, 0, 0] = -a1
    A[:, 0, 1] = -b * Km.D  # u = C_K x_K + D_K (r − z)
    A[:, 0, 2] = -a0
    A[:, 0, 3:] = b[:, None] * Km.C[None, :]
    A[:, 1, 2] = -U
    A[:, 2, 0] = 1.0
    A[:, 3:, 1] = -Km.B[None, :]
    A[:, 3:, 3:] = Km.A[None]
    B = np.zeros((N, n))
    B[:, 0] = b * Km.D
    B[:, 3:] = Km.B[None, :]
    C = np.zeros((3, n))
    C[0, 1] = 1.0
    C[1, 2] = 1.0
    C[2, 1] = -Km.D
    C[2, 3:] = Km.C
    D = np.array([0.0, 0.0, Km.D])
    return ClosedLoopBatch(A, B, C, D, b, a1, a0, U)


def batch_poles(A) -> np.ndarray:
    """Eigenvalues of a stack of state matrices, shape (N, n)."""
    return np.linalg.eigvals(np.asarray(A, float))


def _controller(design_or_K) -> ControllerModel:
    if isinstance(design_or_K, ControllerModel):
        return design_or_K
    return prepare_controller(design_or_K)
