"""The generalised plant of eq. 16–17: the right transfer functions, the plant's poles once."""

import control as ct
import numpy as np
import pytest

from auvlib.base.model import depth_plant
from auvlib.control.plant import mixed_sensitivity_plant
from auvlib.control.weights import make_weights

W = np.logspace(-3, 3, 37)


def _response(sys, w):
    return np.asarray(sys(1j * w), complex).reshape(-1)


@pytest.mark.parametrize(
    "W3",
    [
        "(s^2+5*s+8)/200",  # eq. 18: improper by two, the plant's relative degree is three
        "(s+2)/(s/50+1)/10",  # proper, with a strictly proper rest of its own
        "(s^3+2*s+1)/(s+4)/300",  # improper by two, with a strictly proper rest
    ],
)
def test_transfer_functions_and_one_integrator(W3):
    G = depth_plant()
    weights = make_weights(W1="40/(s^2+4*s+3)", W2="0.001", W3=W3, plant_relative_degree=3)
    P = mixed_sensitivity_plant(G, weights, minimal=False)
    # the exact plant's integrator appears once: no second copy that only rounding could cancel
    assert np.sum(np.abs(np.linalg.eigvals(P.A)) < 1e-9) == 1
    g = _response(G, W)
    w1, w3 = _response(weights.W1, W), _response(weights.W3, W)
    for k, w in enumerate(W):
        H = np.asarray(P(1j * w), complex)  # outputs z1, z2, z3, e; inputs w, u
        expected = np.array(
            [[w1[k], -w1[k] * g[k]], [0.0, float(weights.W2.num[0][0][-1])], [0.0, w3[k] * g[k]], [1.0, -g[k]]]
        )
        assert np.allclose(H, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())


def test_paper_plant_is_minimal_without_reduction():
    weights = make_weights(W1="40/(s^2+4*s+3)", W2="0.001", W3="(s^2+5*s+8)/200", plant_relative_degree=3)
    P = mixed_sensitivity_plant(depth_plant(), weights, minimal=False)
    assert P.nstates == 5  # 3 plant states and 2 of W1: nothing left for minreal to remove
    assert mixed_sensitivity_plant(depth_plant(), weights).nstates == 5
    # and the realisation is controllable and observable (a minimal one)
    assert np.linalg.matrix_rank(ct.ctrb(P.A, P.B)) == 5 and np.linalg.matrix_rank(ct.obsv(P.A, P.C)) == 5
