"""auvlib.base.digits: the one helper through which chapters print machine-dependent numbers."""

import math

import pytest

from auvlib.base.digits import ACCURACY, bound, shown, sig


@pytest.mark.parametrize("kind", sorted(ACCURACY))
def test_shown_keeps_the_documented_significant_digits(kind):
    n = sig(kind)
    for x in (0.885455, 875.43, 18.3049, 0.46913, 4366.2, 2.7320):
        text = shown(x, kind)
        assert "e" not in text and text.count(".") <= 1
        # the printed value is x rounded to n significant digits
        assert float(text) == pytest.approx(float(f"{x:.{n}g}"), rel=1e-12)
        assert len(text.replace(".", "").replace("-", "").lstrip("0")) == max(n, len(str(int(abs(x)))))


def test_shown_examples():
    assert shown(0.885455) == "0.8855"
    assert shown(0.885460) == "0.8855"  # the two kernels' values of ||CL||_inf print alike
    assert shown(875.4, "fast") == shown(875.8, "fast") == "880"
    assert shown(-9.33e-5, "fast") == shown(-9.34e-5, "fast") == "-9.3e-05"
    assert shown(0.4691, "controller") == shown(0.4688, "controller") == "0.469"
    assert shown(1.0) == "1.000" and shown(1.009, "fast") == "1.0"
    assert shown(-0.0) == "0"
    assert shown(math.inf) == "∞" and shown(-math.inf) == "−∞" and shown(math.nan) == "nan"
    assert shown(8.297e5, "fast") == "8.3e+05" and shown(-8.96e-5, "fast") == "-9.0e-05"
    assert shown(0.9955, "fast") == "1.0" and shown(9.9996) == "10.00"


def test_bound():
    assert bound(3e-6, floor=1e-5) == bound(6e-7, floor=1e-5) == "< 1e-05"
    assert bound(7.0e8) == bound(6.9e8) == "~1e+09"
    assert bound(3.5e-4) == bound(4.0e-4) == "~1e-03"
    assert bound(0.0) == "0"
    assert bound(2e-5, floor=1e-5) == "~1e-05"


def test_unknown_kind_is_named():
    with pytest.raises(ValueError, match="kind: one of"):
        shown(1.0, "precise")
