"""auvlib.study.study: one parameter set for every chapter, checked like the command line."""

import json

import pytest

from auvlib.base.errors import AuvlibInputError
from auvlib.base.params import study_defaults
from auvlib.study.comparison import comparison_table
from auvlib.study.study import PAPER, PARAMETER_NAMES, StudyParameters, load_parameters_file, paper_parameters


def test_defaults_come_from_weights_json():
    d = study_defaults()
    assert set(d) == set(PARAMETER_NAMES)
    p = paper_parameters()
    assert p.W1 == d["W1"] and p.speed == d["speed"] and p.backoff == d["backoff"]
    assert PAPER.fin_limit_deg == d["fin_limit_deg"] and p.is_paper and p.differences() == {}


def test_differences_name_what_changed():
    p = StudyParameters.from_values(W2=0.01, speed=2)
    assert p.differences() == {"W2": ("0.001", "0.01"), "speed": ("1", "2")}
    assert "W2 = 0.01 (paper: 0.001)" in p.describe_differences()
    assert "not the paper's design" in p.variant_note()
    # the same value written differently is no difference
    assert StudyParameters.from_values(W1="40 / (s^2 + 4*s + 3)", W2="0.001").is_paper


@pytest.mark.parametrize(
    "given, name",
    [
        ({"W2": 0}, "W2"),
        ({"W1": "s^3/(s+1)"}, "W1"),
        ({"W3": "((s"}, "W3"),
        ({"speed": -1}, "speed"),
        ({"backoff": 0.5}, "backoff"),
        ({"fin_limit_deg": 0}, "fin_limit_deg"),
        ({"fin_limit_deg": "wide"}, "fin_limit_deg"),
        ({"gain": 3}, "gain"),
    ],
)
def test_bad_parameters_are_named(given, name):
    with pytest.raises(AuvlibInputError) as e:
        StudyParameters.from_values(**given)
    assert str(e.value).startswith(f"{name}:")


def test_parameters_file(tmp_path):
    f = tmp_path / "p.json"
    f.write_text(json.dumps({"_comment": "mine", "W2": 0.01, "speed": 1.5}))
    assert load_parameters_file(f) == {"W2": 0.01, "speed": 1.5}
    f.write_text(json.dumps({"W4": 1}))
    with pytest.raises(AuvlibInputError, match="^PARAMS: 'W4' is not a parameter"):
        load_parameters_file(f)
    f.write_text("[1, 2]")
    with pytest.raises(AuvlibInputError, match="^PARAMS: expected a JSON object"):
        load_parameters_file(f)
    with pytest.raises(AuvlibInputError, match="^PARAMS: cannot read"):
        load_parameters_file(tmp_path / "missing.json")


def test_comparison_table_paper_against_itself():
    t = comparison_table({"paper": paper_parameters(), "again": StudyParameters.from_values()})
    assert list(t.columns) == ["quantity", "unit", "paper", "again"]
    assert (t["paper"] == t["again"]).all()
    row = dict(zip(t["quantity"], t["paper"], strict=True))
    assert float(row["γ_opt"]) < float(row["γ (back-off · γ_opt)"]) < 1
