"""The windowed γ search against the plain bisection it shortens (issue: a design in 15 ms).

The window changes which bisection points are tested, never the path: the returned γ_opt
must equal the plain bisection's bit for bit, on the paper's problem, the textbook problem,
a plant with sensor noise and points of the design-space sweep.
"""

import pytest
from conftest import sensor_noise_plant

from auvlib.base.model import depth_plant
from auvlib.base.params import default_weight_expressions
from auvlib.control import _gamma_search as search
from auvlib.control.mixed import textbook_problem
from auvlib.control.synthesis import GAMMA_OPT_ACCURACY, hinf_gamma_opt, prepare
from auvlib.control.weights import make_weights
from auvlib.study.sweep import grid, parse_axis


def _plants():
    tb = textbook_problem()
    plants = {
        "paper": prepare()[2],
        "textbook": prepare(tb["G"], tb["weights_hinf"])[2],
        "sensor noise": sensor_noise_plant(),
        "speed 2 m/s": prepare(depth_plant(speed=2.0))[2],
    }
    base = dict(default_weight_expressions())
    points = grid(parse_axis("0.25:4:4:log", "W1-scale"), parse_axis("0.0003:0.03:3:log", "W2"))
    for p in points:
        W = make_weights(**p.expressions(base), plant_relative_degree=3)
        plants[f"sweep W1×{p.W1_scale:.3g}, W2 {p.W2:.3g}"] = prepare(depth_plant(speed=p.speed), W)[2]
    return plants


PLANTS = _plants()


@pytest.fixture
def counted(monkeypatch):
    """Counts the full feasibility tests (SLICOT + closed-loop check) of each search."""
    calls = []
    test = search.GammaTest.__call__

    def call(self, g):
        calls.append(g)
        return test(self, g)

    monkeypatch.setattr(search.GammaTest, "__call__", call)
    return calls


@pytest.mark.parametrize("name", list(PLANTS))
def test_window_takes_the_bisection_path(name, counted):
    P = PLANTS[name]
    plain = hinf_gamma_opt(P, window=False)
    n_plain = len(counted)
    counted.clear()
    assert hinf_gamma_opt(P) == plain
    assert len(counted) < n_plain


@pytest.mark.parametrize("name", ["paper", "textbook", "sensor noise"])
def test_estimate_lies_within_the_window_of_gamma_opt(name):
    P = PLANTS[name]
    g = hinf_gamma_opt(P, window=False)
    est = search.estimate_gamma_star(search.GammaTest(P), g / 4.0, 1.0 if g < 1.0 else 4.0 * g)
    assert est is not None
    assert abs(est / g - 1.0) < GAMMA_OPT_ACCURACY / 10.0


@pytest.mark.parametrize("factor", [0.5, 1.01, 2.0])
def test_a_wrong_estimate_falls_back_to_the_plain_bisection(monkeypatch, factor):
    P = PLANTS["paper"]
    plain = hinf_gamma_opt(P, window=False)
    monkeypatch.setattr(search, "estimate_gamma_star", lambda test, lo, hi: plain * factor)
    assert hinf_gamma_opt(P) == plain


def test_inverse_pole_changes_sign_at_gamma_opt():
    P = PLANTS["paper"]
    g = hinf_gamma_opt(P, window=False)
    test = search.GammaTest(P)
    above, below = test.inverse_pole(g * 1.001), test.inverse_pole(g * 0.999)
    assert above < 0.0 < below


@pytest.mark.parametrize("factor", [0.3, 0.98, 1.0, 1.2, 5.0])
def test_a_hint_changes_the_tests_not_gamma_opt(factor, counted):
    """The sweep's continuation: a neighbour's γ_opt, near or far, leaves γ_opt as it is."""
    P = PLANTS["textbook"]
    plain = hinf_gamma_opt(P, window=False)
    assert hinf_gamma_opt(P, gamma_hint=plain * factor) == plain


@pytest.mark.parametrize("hint", [0.0, -1.0, float("nan"), float("inf"), "x"])
def test_a_bad_hint_is_refused_by_name_before_any_sb10fd(monkeypatch, hint):
    from auvlib.base.errors import ParameterError

    P = PLANTS["paper"]

    def reached(*args, **kwargs):
        raise AssertionError("a bad gamma_hint reached SLICOT")

    monkeypatch.setattr(search.slycot, "sb10fd", reached)
    with pytest.raises(ParameterError, match="^gamma_hint: "):
        hinf_gamma_opt(P, gamma_hint=hint)


def test_the_sweep_continuation_gives_the_designs_without_it(monkeypatch):
    """The same rows, with each design's γ search started from its neighbour's γ_opt or from 1."""
    from auvlib.study import sweep

    points = grid(parse_axis("0.5:2:3:log", "W1-scale"), parse_axis("0.001:0.01:2:log", "W2"))
    base = dict(default_weight_expressions())
    with_hint = sweep.analyse_chunk(points, base)
    design = sweep._design
    monkeypatch.setattr(sweep, "_design", lambda point, base, gamma_hint=None: design(point, base, None))
    without = sweep.analyse_chunk(points, base)
    assert with_hint == without
