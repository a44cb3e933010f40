"""Closed-loop transfer functions of the one-degree-of-freedom loop (eq. 15, Fig. 2).

Sign convention used everywhere in the study: ``e = r − z`` (reference minus
measured depth), ``u = K e`` (fin angle), ``z = G u``.  With input disturbance
``d`` added to ``u`` the four loop transfer functions are

* S  = 1/(1+GK)   : r → e
* T  = GK/(1+GK)  : r → z
* KS = K/(1+GK)   : r → u   (the paper's R = SC)
* GS = G/(1+GK)   : d → z
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np


@dataclass(frozen=True)
class LoopFunctions:
    """S, T, KS and GS sharing one closed-loop state matrix.

    Built by :func:`~auvlib.control.loops.loop_functions`; the four share ``A``, so
    their poles are the closed-loop poles.

    Parameters
    ----------
    S, T, KS, GS : control.StateSpace
        As the attributes.
    A : numpy.ndarray
        As the attribute.

    Attributes
    ----------
    S, T, KS, GS : control.StateSpace
        Sensitivity r → e, complementary sensitivity r → z, control sensitivity
        r → u (the paper's R, eq. 15) and disturbance sensitivity d → z.
    A : numpy.ndarray
        Closed-loop state matrix (plant states first, then controller states).

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import loop_functions
    >>> L = loop_functions(depth_plant(), ct.tf([0.1], [1.0]))  # a proportional controller
    >>> L.stable, L.A.shape
    (True, (3, 3))
    """

    S: ct.StateSpace
    T: ct.StateSpace
    KS: ct.StateSpace
    GS: ct.StateSpace
    A: np.ndarray

    @property
    def poles(self) -> np.ndarray:
        """Closed-loop poles (eigenvalues of A).

        Returns
        -------
        numpy.ndarray
            Complex poles in rad/s, in LAPACK's order.
        """
        return np.linalg.eigvals(self.A)

    @property
    def stable(self) -> bool:
        """Internal stability: all closed-loop poles strictly in the left half plane.

        No rounding margin: :func:`~auvlib.control.verify.stability_decision` decides with
        one.

        Returns
        -------
        bool
            True when every pole has a negative real part.
        """
        return bool(self.A.size == 0 or np.max(self.poles.real) < 0)


def loop_functions(G, K) -> LoopFunctions:
    """Build S, T, KS, GS from minimal realisations of plant ``G`` and controller ``K``.

    Internal stability of the loop is equivalent to stability of the shared
    state matrix when both realisations are minimal (stabilisable and
    detectable), so one eigenvalue test covers all four transfer functions.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        SISO plant (a transfer function is realised minimally).
    K : control.TransferFunction or control.StateSpace
        SISO controller, u = K e with e = r − z.

    Returns
    -------
    LoopFunctions
        S, T, KS and GS of eq. 15 and the shared state matrix.

    Examples
    --------
    The depth plant's integrator makes S vanish at ω = 0, and S + T = 1:

    >>> import control as ct
    >>> import numpy as np
    >>> from auvlib.base import depth_plant
    >>> from auvlib.control import freqresp_matrix, loop_functions
    >>> L = loop_functions(depth_plant(), ct.tf([0.1], [1.0]))
    >>> w = np.array([0.0, 0.1, 1.0, 10.0])
    >>> S, T = (freqresp_matrix(F, w)[:, 0, 0] for F in (L.S, L.T))
    >>> bool(abs(S[0]) < 1e-12), bool(np.allclose(S + T, 1.0))
    (True, True)
    """
    Gs = G if isinstance(G, ct.StateSpace) else ct.ss(G)  # tf2ss (td04ad) is minimal
    Ks = K if isinstance(K, ct.StateSpace) else ct.ss(K)
    AG, BG, CG, DG = (np.atleast_2d(np.asarray(M, float)) for M in (Gs.A, Gs.B, Gs.C, Gs.D))
    AK, BK, CK, DK = (np.atleast_2d(np.asarray(M, float)) for M in (Ks.A, Ks.B, Ks.C, Ks.D))
    nG, nK = AG.shape[0], AK.shape[0]
    F = 1.0 / (1.0 + float(DK[0, 0] * DG[0, 0]))
    # u = Cu x + Du [r, d];  y = Cy x + Dy [r, d];  e = r - y
    Cu = F * np.hstack([-DK @ CG, CK]) if nK else F * (-DK @ CG)
    Du = F * np.array([[DK[0, 0], 1.0]])
    Cy = np.hstack([CG, np.zeros((1, nK))]) + DG @ Cu
    Dy = DG @ Du
    Ce, De = -Cy, np.array([[1.0, 0.0]]) - Dy
    Bu = np.vstack([BG, np.zeros((nK, 1))])
    Be = np.vstack([np.zeros((nG, 1)), BK]) if nK else np.zeros((nG, 1))
    A = np.zeros((nG + nK, nG + nK))
    A[:nG, :nG] = AG
    if nK:
        A[nG:, nG:] = AK
    A = A + Bu @ Cu + Be @ Ce
    B = Bu @ Du + Be @ De
    r, d = slice(0, 1), slice(1, 2)
    S = ct.ss(A, B[:, r], Ce, De[:, r])
    T = ct.ss(A, B[:, r], Cy, Dy[:, r])
    KS = ct.ss(A, B[:, r], Cu, Du[:, r])
    GS = ct.ss(A, B[:, d], Cy, Dy[:, d])
    return LoopFunctions(S=S, T=T, KS=KS, GS=GS, A=A)
