"""The Section 6 box as a linear fractional transformation.

The plant P(s) with the normalised real parameters pulled out, and closing Δ on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np

from ..base.errors import ParameterError
from ..base.model import check_speed
from ..base.params import design_speed, table1_params
from .perturbed import (
    _printed,
)
from .uncertainty import (
    uncertainty_box,
)

__all__ = [
    "PlantLFT",
    "close_delta",
    "plant_lft",
]


@dataclass(frozen=True)
class PlantLFT:
    """Linear fractional model of the uncertain depth plane (Section 3, Fig. 1).

    ``P`` has inputs ``[w1, w2, w3, δs]`` and outputs ``[z1, z2, z3, z, θ]``;
    closing ``w = Δ z_Δ`` with ``Δ = diag(δ1, δ2, δ3)`` (normalised, the
    paper's box is ``|δi| ≤ 1``) gives :func:`perturbed_state_space` at
    factors ``fi = 1 + ri δi``.  Built by :func:`plant_lft`.

    Derivation (states ``[q, z, θ]``, printed coefficients b, a1, a0, ρ as in
    the module notes, c = −M_q̇ r2/(I_yy − M_q̇))::

        I_yy − M_q̇ f2 = (I_yy − M_q̇)(1 + c δ2),  so  ρ = 1/(1 + c δ2)
        v  = −a1 q − a0 θ + b δs + w1 + w3          (w1 = δ1 z1, w3 = δ3 z3)
        q̇  = ρ v = v + w2,  w2 = δ2 z2,  z2 = −c (v + w2)
        z1 = r1 b δs,   z3 = −r3 a0 θ,   ż = −U θ,   θ̇ = q

    Each parameter enters once, so every block is a 1×1 real scalar
    (k1 = k2 = k3 = 1); the inertia enters through the feedback ``z2 = −c(v + w2)``,
    an exact LFT of 1/(1 + c δ2), well posed for ``|δ2| < 1/c``.

    Parameters
    ----------
    P : control.StateSpace
        The generalised plant above (states ``[q, z, theta]``).
    block_sizes : tuple of int
        Sizes of the repeated real scalar blocks (all 1 here).
    c : float
        Inertia coefficient c above (dimensionless).

    Attributes
    ----------
    n_delta : int
        Size of Δ, the sum of ``block_sizes``.

    Examples
    --------
    >>> from auvlib.uncertain import plant_lft
    >>> lft = plant_lft(1.0)
    >>> lft.block_sizes, lft.n_delta
    ((1, 1, 1), 3)
    """

    P: ct.StateSpace
    block_sizes: tuple[int, ...]
    c: float

    @property
    def n_delta(self) -> int:
        """Size of Δ (int), the sum of ``block_sizes``."""
        return int(sum(self.block_sizes))


def plant_lft(speed=None) -> PlantLFT:
    """The uncertain plant as an LFT in the normalised real parameters (Section 3, Fig. 1).

    Parameters
    ----------
    speed : float, optional
        Forward speed U (m/s); default the design speed.

    Returns
    -------
    PlantLFT
        ``P`` from ``[w1, w2, w3, δs]`` to ``[z1, z2, z3, z, θ]`` with Δ = diag(δ1, δ2, δ3),
        see ``PlantLFT`` for the derivation.

    Raises
    ------
    ParameterError
        For a bad speed.

    Examples
    --------
    Closing Δ at a point of the box gives the perturbed plant of that point:

    >>> import numpy as np
    >>> from auvlib.uncertain import perturbed_state_space, plant_lft, uncertainty_box
    >>> from auvlib.uncertain.lft import close_delta
    >>> lft = plant_lft()
    >>> lft.P.ninputs, lft.P.noutputs, lft.block_sizes
    (4, 5, (1, 1, 1))
    >>> delta = [0.5, -0.3, 1.0]
    >>> s = 1j * np.array([0.1, 1.0, 10.0])
    >>> G1 = close_delta(lft, delta)(s)
    >>> G2 = perturbed_state_space(uncertainty_box().to_factors(delta))(s)
    >>> bool(np.max(np.abs(G1 - G2)) < 1e-9 * np.max(np.abs(G2)))
    True
    """
    U = check_speed(design_speed() if speed is None else speed)
    b, a1, a0 = _printed()
    r1, r2, r3 = uncertainty_box().ranges
    tp = table1_params()
    c = -tp.Mqdot * r2 / (tp.Iyy - tp.Mqdot)
    # inputs [w1, w2, w3, u]; v = -a1 q - a0 th + b u + w1 + w3
    v_x = np.array([-a1, 0.0, -a0])
    v_w = np.array([1.0, 0.0, 1.0])
    v_u = b
    A = np.array([v_x, [0.0, 0.0, -U], [1.0, 0.0, 0.0]])
    B = np.zeros((3, 4))
    B[0, :3] = v_w + np.array([0.0, 1.0, 0.0])  # qdot = v + w2
    B[0, 3] = v_u
    C = np.zeros((5, 3))
    D = np.zeros((5, 4))
    # z1 = r1 b u
    D[0, 3] = r1 * b
    # z2 = -c (v + w2)
    C[1] = -c * v_x
    D[1, :3] = -c * (v_w + np.array([0.0, 1.0, 0.0]))
    D[1, 3] = -c * v_u
    # z3 = -r3 a0 theta
    C[2, 2] = -r3 * a0
    # measured outputs z, theta
    C[3, 1] = 1.0
    C[4, 2] = 1.0
    P = ct.ss(
        A,
        B,
        C,
        D,
        states=["q", "z", "theta"],
        inputs=["w1", "w2", "w3", "delta_s"],
        outputs=["z1", "z2", "z3", "z", "theta"],
    )
    if not math.isfinite(c) or c <= 0:
        raise ValueError("plant_lft: Table 1 must give a positive inertia coefficient")
    return PlantLFT(P, (1, 1, 1), float(c))


def close_delta(lft: PlantLFT, delta) -> ct.StateSpace:
    """Close the upper loop ``w = diag(δ) z_Δ`` of an LFT (direct evaluation check).

    Parameters
    ----------
    lft : PlantLFT
        From :func:`plant_lft`.
    delta : array_like
        Normalised parameters δ, one per block.

    Returns
    -------
    control.StateSpace
        From δs to ``[z, θ]``.

    Raises
    ------
    ParameterError
        If ``delta`` does not have one value per block.
    """
    d = np.asarray(delta, float).reshape(-1)
    nd = lft.n_delta
    if d.size != len(lft.block_sizes):
        raise ParameterError(f"delta: expected {len(lft.block_sizes)} values, got {d.size}")
    Dl = np.diag(np.repeat(d, lft.block_sizes))
    A, B, C, D = (np.asarray(M, float) for M in (lft.P.A, lft.P.B, lft.P.C, lft.P.D))
    B1, B2 = B[:, :nd], B[:, nd:]
    C1, C2 = C[:nd], C[nd:]
    D11, D12, D21, D22 = D[:nd, :nd], D[:nd, nd:], D[nd:, :nd], D[nd:, nd:]
    E = np.linalg.inv(np.eye(nd) - Dl @ D11)  # w = E Δ (C1 x + D12 u)
    Acl = A + B1 @ E @ Dl @ C1
    Bcl = B2 + B1 @ E @ Dl @ D12
    Ccl = C2 + D21 @ E @ Dl @ C1
    Dcl = D22 + D21 @ E @ Dl @ D12
    return ct.ss(Acl, Bcl, Ccl, Dcl)
