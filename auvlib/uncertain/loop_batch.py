"""Closed loops of one controller with N perturbed plants, as stacked arrays.

The controller u = K e, e = r − z, is prepared once (:func:`prepare_controller`: its
realisation and a Hessenberg form for K(jω) on arrays of frequencies), then closed with N
perturbed plants of :mod:`auvlib.uncertain.uncertainty` at once
(:func:`closed_loop_batch`: an ``(N, n, n)`` stack of state matrices, plant states
``[q, z, θ]`` first).  :mod:`auvlib.uncertain.montecarlo`, :mod:`auvlib.uncertain.peaks`
and :mod:`auvlib.uncertain.margins` work on these stacks.

Examples
--------
>>> from auvlib.study import hinf_design_for, paper_parameters
>>> from auvlib.uncertain import batch_poles, closed_loop_batch, vertex_factors
>>> batch = closed_loop_batch(hinf_design_for(paper_parameters()), vertex_factors())
>>> batch.size, batch.n
(8, 8)
>>> bool(batch_poles(batch.A).real.max() < 0)  # every vertex of the box is stable
True
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed
from ..control.frequency import frequency_response, hessenberg_realisation
from .perturbed import plant_coefficients
from .uncertainty import as_factor_array

__all__ = [
    "ClosedLoopBatch",
    "ControllerModel",
    "ControllerStack",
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
    """A SISO controller prepared for batched use (made by :func:`prepare_controller`).

    The realisation is kept as given (no balancing: for the H∞ controller,
    whose entries reach ~1e6, diagonal balancing made the low-frequency
    response *less* accurate).  Its orthogonal Hessenberg form
    ``H = Qᵀ A Q`` (:func:`auvlib.control.frequency.hessenberg_realisation`)
    is kept, so that the many evaluations of K(jω) of a Monte Carlo skip the
    reduction; they use the ``"structured"`` solver of
    :func:`auvlib.control.frequency.frequency_response`, the fastest for one system
    at many frequencies.

    Parameters
    ----------
    A, B, C : numpy.ndarray
        Realisation, shapes (n_K, n_K), (n_K,), (n_K,).
    D : float
        Feedthrough.
    H, Bh, Ch : numpy.ndarray
        Hessenberg form and transformed B, C.

    Attributes
    ----------
    nstates : int
        Controller order n_K.

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import prepare_controller
    >>> design = hinf_design_for(paper_parameters())
    >>> Km = prepare_controller(design)
    >>> Km.nstates
    5
    >>> w = np.array([0.1, 1.0, 10.0])
    >>> bool(np.allclose(Km.freqresp(w), design.K(1j * w), rtol=1e-6))
    True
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
        """Controller order n_K (int)."""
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
    K : control.StateSpace, control.TransferFunction, Design or ControllerModel
        Controller (u = K e); a :class:`~auvlib.control.synthesis.Design` is accepted
        (its ``K`` is used), and a :class:`ControllerModel` is returned as it is.

    Returns
    -------
    ControllerModel

    Raises
    ------
    ParameterError
        If ``K`` is none of these, or not a continuous-time SISO system.

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.uncertain import prepare_controller
    >>> Km = prepare_controller(ct.tf([2.0, 1.0], [1.0, 10.0]))  # a lead network
    >>> Km.nstates, Km.D
    (1, 2.0)
    >>> prepare_controller(ct.tf([1.0], [1.0, 1.0], dt=0.1))
    Traceback (most recent call last):
        ...
    auvlib.base.errors.ParameterError: K: must be a continuous-time SISO controller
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
class ControllerStack:
    """N SISO controllers of one order, their realisations stacked, for batched frequency responses.

    Unlike :class:`ControllerModel` (one controller, many frequencies), each controller may be
    evaluated at its own frequency (:meth:`at`), as a refinement per controller needs.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        (N, n, n), (N, n, 1), (N, 1, n), (N, 1, 1).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.uncertain import ControllerStack
    >>> K = ControllerStack(
    ...     -np.ones((2, 1, 1)), np.ones((2, 1, 1)), np.ones((2, 1, 1)), np.zeros((2, 1, 1))
    ... )
    >>> np.round(np.abs(K.freqresp([0.0, 1.0])), 3).tolist()  # 1/(s + 1) twice
    [[1.0, 0.707], [1.0, 0.707]]
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray

    @classmethod
    def of(cls, controllers) -> ControllerStack:
        """Stack controllers (StateSpace, TransferFunction or Design) of one order.

        Raises
        ------
        ParameterError
            For controllers of different orders, or none.
        """
        Ks = [_as_ss(K) for K in controllers]
        if not Ks or len({K.nstates for K in Ks}) != 1:
            raise ParameterError("controllers: need one or more controllers, all of one order")
        return cls(*(np.stack([np.asarray(getattr(K, m), float) for K in Ks]) for m in "ABCD"))

    @property
    def size(self) -> int:
        """Number of controllers N."""
        return self.A.shape[0]

    def freqresp(self, omega) -> np.ndarray:
        """K_i(jω) of every controller i at the common frequencies ``omega`` (F,): (N, F) complex."""
        return frequency_response(self.A, self.B, self.C, self.D, omega)[..., 0, 0]

    def at(self, rows, omega) -> np.ndarray:
        """K_i(jω_i) for the controllers ``rows`` (M,), one frequency each (M,): (M,) complex."""
        rows = np.asarray(rows)
        A, B, C, D = self.A[rows], self.B[rows], self.C[rows], self.D[rows]
        return frequency_response(A, B, C, D, omega, paired=True)[:, 0, 0]


@dataclass(frozen=True)
class ClosedLoopBatch:
    """Closed-loop matrices of N perturbed loops with one controller (made by :func:`closed_loop_batch`).

    Indexing (``batch[idx]``) selects samples and returns a :class:`ClosedLoopBatch`.

    Parameters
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
        (N,) plant coefficients (see :func:`~auvlib.uncertain.perturbed.plant_coefficients`).
    speed : float
        Forward speed U (m/s).

    Attributes
    ----------
    n : int
        Closed-loop state dimension 3 + n_K.
    size : int
        Number of samples N.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import closed_loop_batch, vertex_factors
    >>> batch = closed_loop_batch(hinf_design_for(paper_parameters()), vertex_factors())
    >>> batch.A.shape, batch.C.shape
    ((8, 8, 8), (3, 8))
    >>> batch[:2].size
    2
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
        """The samples ``idx`` (an index, slice or mask of the sample axis) as a batch."""
        return ClosedLoopBatch(
            self.A[idx], self.B[idx], self.C, self.D, self.b[idx], self.a1[idx], self.a0[idx], self.speed
        )


def closed_loop_batch(K, factors=None, speed=None, coefficients=None) -> ClosedLoopBatch:
    """Build the N closed-loop state matrices of ``e = r − z``, ``u = K e`` at once.

    The plant of sample i is z/δs = −U b_i/(s (s² + a1_i s + a0_i)) (eq. 9 × eq. 10, see
    :mod:`auvlib.uncertain.uncertainty`), in the states ``[q, z, θ]`` of eq. 7.

    Parameters
    ----------
    K : control.StateSpace, control.TransferFunction, ControllerModel or Design
        Controller, u = K (r − z).
    factors : array (N, 3) or list of dicts, optional
        Perturbations; ``None`` is the nominal plant.
    speed : float, optional
        Forward speed U (m/s), default the design speed.
    coefficients : tuple of arrays, optional
        ``(b, a1, a0)`` instead of ``factors``.

    Returns
    -------
    ClosedLoopBatch
        Input r (m); outputs z (m), θ (rad) and u (rad).

    Raises
    ------
    ParameterError
        For a bad controller (see :func:`prepare_controller`), speed or factors.

    Examples
    --------
    >>> from auvlib.study import hinf_design_for, paper_parameters
    >>> from auvlib.uncertain import batch_poles, closed_loop_batch, vertex_factors
    >>> batch = closed_loop_batch(hinf_design_for(paper_parameters()), vertex_factors())
    >>> batch.A.shape  # 8 vertices, 3 plant + 5 controller states
    (8, 8, 8)
    >>> bool(batch_poles(batch.A).real.max() < 0)
    True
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
    """Eigenvalues of a stack of state matrices.

    Parameters
    ----------
    A : array_like
        Shape (N, n, n), e.g. ``ClosedLoopBatch.A``.

    Returns
    -------
    numpy.ndarray
        Complex, shape (N, n) (unsorted, as ``numpy.linalg.eigvals``).

    Examples
    --------
    >>> import numpy as np
    >>> from auvlib.uncertain import batch_poles
    >>> np.sort(batch_poles([[[-1.0, 0.0], [0.0, -2.0]]]).real).tolist()
    [[-2.0, -1.0]]
    """
    return np.linalg.eigvals(np.asarray(A, float))


def _controller(design_or_K) -> ControllerModel:
    if isinstance(design_or_K, ControllerModel):
        return design_or_K
    return prepare_controller(design_or_K)
