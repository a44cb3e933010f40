import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvlib.base.errors import ExpressionError
from auvlib.control.expr import format_tf, parse_rational, parse_tf


@pytest.mark.parametrize(
    "text, num, den",
    [
        ("40/(s^2+4*s+3)", [40], [1, 4, 3]),
        ("(s^2+5*s+8)/200", [0.005, 0.025, 0.04], [1]),
        ("0.001", [0.001], [1]),
        ("1e-3", [0.001], [1]),
        ("2*(s+1)^2/(s**2+2*s+1)/2", [1, 2, 1], [1, 2, 1]),
        ("-s + 1", [-1, 1], [1]),
        ("1/(1/s + 1)", [1, 0], [1, 1]),
    ],
)
def test_parses_rational_expressions(text, num, den):
    n, d = parse_rational(text, "W")
    np.testing.assert_allclose(n, num)
    np.testing.assert_allclose(d, den)


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("40/(s^2+", "ends too early"),
        ("sin(s)", "function sin()"),
        ("__import__('os').system('true')", "W1"),
        ("os.system", "W1"),
        ("s^0.5", "non-negative integers"),
        ("s^-1", "non-negative integers"),
        ("1/0", "division by zero"),
        ("1/(s-s)", "division by zero"),
        ("x+1", "unknown name 'x'"),
        ("", "empty"),
        ("nan", "finite"),
        ("1e999", "not finite"),
        ("(s+1", "missing ')'"),
        ("s+1)", "unexpected ')'"),
        ("lambda: 0", "W1"),
    ],
)
def test_rejects_bad_expressions(text, fragment):
    with pytest.raises(ExpressionError) as e:
        parse_rational(text, "W1")
    msg = str(e.value)
    assert msg.startswith("W1:") and fragment in msg and "\n" not in msg


coef = st.floats(min_value=-50, max_value=50, allow_nan=False).filter(lambda x: abs(x) > 1e-3)


@given(st.lists(coef, min_size=1, max_size=4), st.lists(coef, min_size=1, max_size=4))
def test_format_parse_round_trip(num, den):
    G = parse_tf(
        f"({'+'.join(f'({c!r})*s^{i}' for i, c in enumerate(num))})/"
        f"({'+'.join(f'({c!r})*s^{i}' for i, c in enumerate(den))})"
    )
    H = parse_tf(format_tf(G, digits=17))
    np.testing.assert_allclose(H.num[0][0], G.num[0][0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(H.den[0][0], G.den[0][0], rtol=1e-12, atol=1e-12)
    # and against a direct polynomial evaluation at a test point
    s0 = 0.3 + 0.7j
    direct = np.polyval(num[::-1], s0) / np.polyval(den[::-1], s0)
    np.testing.assert_allclose(np.polyval(G.num[0][0], s0) / np.polyval(G.den[0][0], s0), direct, rtol=1e-9)


def test_polymul_is_numpys_value_for_value():
    """The parser's polynomial product is np.polymul's, leading zeros and all-zero factors included."""
    import numpy as np

    from auvlib.control.expr import _lead_trim, _polymul

    rng = np.random.default_rng(0)
    for _ in range(500):
        a, b = rng.standard_normal(rng.integers(1, 7)), rng.standard_normal(rng.integers(1, 7))
        a[: rng.integers(0, a.size + 1)] = 0.0
        assert np.array_equal(_polymul(a, b), np.polymul(a, b))
        assert np.array_equal(_lead_trim(a), np.trim_zeros(a, "f"))
