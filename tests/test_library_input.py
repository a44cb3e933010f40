"""Bad input to library functions: a ParameterError naming the argument, before any solver runs."""

import pytest

from auvlib.base.errors import ParameterError
from auvlib.book import factor_table, gamma_level_table
from auvlib.study import (
    grid,
    hinf_design_for,
    paper_parameters,
    parse_axis,
    run_box_montecarlo,
    run_sweep,
    sample_time_table,
)


@pytest.fixture(scope="module")
def design():
    return hinf_design_for(paper_parameters())


CASES = [
    ("ratios", lambda d: gamma_level_table(d, (0.0,))),
    ("ratios", lambda d: gamma_level_table(d, ())),
    ("ratios", lambda d: gamma_level_table(d, (float("nan"),))),
    ("factors", lambda d: factor_table([[1.0, 1.0]])),
    ("factors", lambda d: factor_table([])),
    ("dt", lambda d: sample_time_table(dt=-1.0)),
    ("speeds", lambda d: sample_time_table(speeds=())),
    ("base", lambda d: run_sweep(grid(parse_axis("1:2:2", "W1-scale"), 0.001), base={}, workers=1)),
    ("kinds", lambda d: run_box_montecarlo(samples=2, kinds=())),
    ("kinds", lambda d: run_box_montecarlo(samples=2, kinds=("sub",))),
    ("speeds", lambda d: run_box_montecarlo(samples=2, speeds=())),
    ("steps", lambda d: run_box_montecarlo(samples=2, steps=(0.0,))),
]


@pytest.mark.parametrize(("name", "call"), CASES, ids=[f"{n}-{i}" for i, (n, _) in enumerate(CASES)])
def test_bad_input_names_the_argument(design, name, call):
    with pytest.raises(ParameterError, match=rf"^{name}: ") as info:
        call(design)
    assert "\n" not in str(info.value)
