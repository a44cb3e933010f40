"""Tests of auvlib.uncertain.uncertainty: the Section-6 box, perturbed plants and the LFT."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from auvlib.base.errors import ParameterError
from auvlib.base.model import depth_plane_ss, depth_plant, pitch_tf
from auvlib.base.params import model_data, table1_params
from auvlib.uncertain.lft import close_delta, plant_lft
from auvlib.uncertain.perturbed import (
    inertia_ratio,
    perturbed_pitch_tf,
    perturbed_plant,
    perturbed_state_space,
    plant_coefficients,
)
from auvlib.uncertain.uncertainty import (
    PARAMETER_NAMES,
    as_factor_array,
    sample_factors,
    uncertainty_box,
    vertex_factors,
)


def _tf_equal(a, b):
    return np.array_equal(a.num[0][0], b.num[0][0]) and np.array_equal(a.den[0][0], b.den[0][0])


def test_box_ranges_come_from_model_json():
    unc = model_data()["uncertainty"]
    box = uncertainty_box()
    assert box.names == PARAMETER_NAMES
    for p in box.parameters:
        assert p.relative_range == unc[p.name]["relative_range"]
        assert p.nominal == getattr(table1_params(), p.name)
        lo, hi = p.factor_range
        assert lo == 1 - p.relative_range and hi == 1 + p.relative_range


@pytest.mark.parametrize("speed", [None, 1.0, 2.5])
def test_nominal_perturbed_plant_is_the_design_plant(speed):
    assert _tf_equal(perturbed_plant(None, speed), depth_plant(speed))
    assert _tf_equal(perturbed_plant({"Mdelta": 1.0, "Mqdot": 1.0, "Mtheta": 1.0}, speed), depth_plant(speed))
    assert _tf_equal(perturbed_pitch_tf(), pitch_tf())
    a, b = perturbed_state_space(None, speed), depth_plane_ss(None, speed)
    for m in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(a, m), getattr(b, m))


def test_coefficients_scale_by_table1_ratios():
    tp = table1_params()
    f = np.array([1.13, 0.81, 1.22])
    b, a1, a0 = plant_coefficients(f)
    b0, a10, a00 = plant_coefficients(None)
    m0, m = tp.Iyy - tp.Mqdot, tp.Iyy - tp.Mqdot * f[1]
    assert b / b0 == pytest.approx((tp.Mdelta * f[0] / m) / (tp.Mdelta / m0), rel=1e-14)
    assert a1 / a10 == pytest.approx((tp.Mq / m) / (tp.Mq / m0), rel=1e-14)
    assert a0 / a00 == pytest.approx((tp.Mtheta * f[2] / m) / (tp.Mtheta / m0), rel=1e-14)
    assert inertia_ratio(1.0) == 1.0


def test_vectorised_coefficients_match_scalar_plants():
    f = sample_factors(7, seed=5)
    b, a1, a0 = plant_coefficients(f)
    for i in range(7):
        G = perturbed_plant(f[i])
        assert G.den[0][0][1] == a1[i] and G.den[0][0][2] == a0[i]
        assert G.num[0][0][0] == -b[i]
    # dict and list-of-dicts forms
    d = uncertainty_box().as_dicts(f)
    assert np.array_equal(as_factor_array(d), f)


def test_vertices_are_the_eight_corners():
    v = vertex_factors()
    box = uncertainty_box()
    assert v.shape == (8, 3)
    assert len({tuple(r) for r in v}) == 8
    assert np.allclose(np.abs(box.to_delta(v)), 1.0, rtol=0, atol=1e-14)
    for j, p in enumerate(box.parameters):
        assert set(np.round(v[:, j], 12)) == set(np.round(p.factor_range, 12))


def test_samples_reproducible_and_in_box():
    a, b = sample_factors(500, seed=11), sample_factors(500, seed=11)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, sample_factors(500, seed=12))
    assert np.array_equal(sample_factors(50), sample_factors(50, seed=model_data()["seed"]))
    assert uncertainty_box().contains(a).all()
    # the samples fill the box (uniform): every coordinate reaches near both ends
    d = uncertainty_box().to_delta(a)
    assert np.all(d.min(axis=0) < -0.9) and np.all(d.max(axis=0) > 0.9)
    p = uncertainty_box().parameters[0]
    assert np.array_equal(p.sample(10, seed=3), p.sample(10, seed=3))


@settings(max_examples=25, deadline=None)
@given(n=st.integers(1, 50), seed=st.integers(0, 2**31 - 1))
def test_samples_always_inside_box(n, seed):
    f = sample_factors(n, seed)
    assert f.shape == (n, 3)
    assert uncertainty_box().contains(f).all()


def test_bad_factors_rejected():
    with pytest.raises(ParameterError):
        as_factor_array({"Mq": 1.1})
    with pytest.raises(ParameterError):
        as_factor_array([1.0, np.nan, 1.0])
    with pytest.raises(ParameterError):
        as_factor_array(np.ones((2, 4)))
    with pytest.raises(ParameterError):
        perturbed_plant({"Mqdot": -5.0})  # non-positive pitch inertia
    with pytest.raises(ParameterError):
        sample_factors(3, seed=-1)


@settings(max_examples=30, deadline=None)
@given(d=st.lists(st.floats(-1.5, 1.5), min_size=3, max_size=3))
def test_lft_equals_direct_perturbed_plant(d):
    lft = plant_lft()
    f = uncertainty_box().to_factors(np.array(d))
    P1, P2 = close_delta(lft, d), perturbed_state_space(f)
    w = np.logspace(-3, 3, 13)
    r1, r2 = P1(1j * w), P2(1j * w)
    assert np.allclose(r1, r2, rtol=1e-12, atol=0)
    assert np.allclose(
        np.sort_complex(np.linalg.eigvals(P1.A)), np.sort_complex(np.linalg.eigvals(P2.A)), rtol=1e-10, atol=1e-12
    )


def test_lft_blocks_are_scalar_and_inertia_coefficient():
    lft = plant_lft()
    tp = table1_params()
    assert lft.block_sizes == (1, 1, 1)
    r2 = uncertainty_box().ranges[1]
    assert lft.c == pytest.approx(-tp.Mqdot * r2 / (tp.Iyy - tp.Mqdot), rel=1e-15)
