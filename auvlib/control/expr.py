"""Parse transfer-function expressions such as ``40/(s^2+4*s+3)``.

The grammar is a small recursive-descent parser over rational functions of
``s``; user text is never evaluated as Python.  Supported: numbers
(``1``, ``0.5``, ``1e-3``), the variable ``s``, ``+ - * /``, ``^`` or ``**``
with a non-negative integer exponent, and parentheses.  Anything else
(function calls, names other than ``s``, non-integer powers) is rejected
with :class:`~auvlib.base.errors.ExpressionError`.

Limits, so that no input can exhaust the interpreter's stack or run for long
(the parser recurses once per parenthesis level and every operation
multiplies polynomials): at most ``MAX_LENGTH`` characters, parentheses
nested at most ``MAX_NESTING`` deep, and polynomial degrees (of every
intermediate result, and so of the result) at most ``MAX_DEGREE``.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..base.errors import ExpressionError

_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_]\w*)"
    r"|(?P<op>\*\*|[-+*/^()]))"
)
#: Largest exponent and largest numerator/denominator degree (also of intermediate results).
MAX_DEGREE = 20

#: Longest expression accepted (characters); room for :func:`~auvlib.control.expr.format_tf` of two degree-20
#: polynomials at 17 significant digits (~1300 characters).
MAX_LENGTH = 2000

#: Deepest parenthesis nesting accepted.  Each level costs five Python frames, so 100 levels stay
#: far below the default recursion limit of 1000 even when called from a deep stack (pytest, Jupyter).
MAX_NESTING = 100


def _lead_trim(p):
    """``np.trim_zeros(p, "f")`` of a 1-D array, without its per-call overhead."""
    nz = np.flatnonzero(p)
    return p[nz[0] :] if nz.size else p[:0]


def _polymul(a, b):
    """``np.polymul(a, b)`` of two coefficient arrays, value for value.

    numpy's goes through ``poly1d`` (leading zeros trimmed, [0.] for none) and was a quarter
    of the time of parsing the study's weights; the convolution itself is the same.
    """
    a, b = _lead_trim(a), _lead_trim(b)
    return np.convolve(a if a.size else np.zeros(1, a.dtype), b if b.size else np.zeros(1, b.dtype))


class _Rational:
    """Numerator/denominator polynomial pair, highest power first."""

    def __init__(self, num, den=(1.0,)):
        self.num = _lead_trim(np.atleast_1d(np.asarray(num, float))) if np.any(num) else np.zeros(1)
        self.den = _lead_trim(np.atleast_1d(np.asarray(den, float)))

    def __add__(self, o):
        return _Rational(np.polyadd(_polymul(self.num, o.den), _polymul(o.num, self.den)), _polymul(self.den, o.den))

    def __neg__(self):
        return _Rational(-self.num, self.den)

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, o):
        return _Rational(_polymul(self.num, o.num), _polymul(self.den, o.den))

    def __truediv__(self, o):
        return _Rational(_polymul(self.num, o.den), _polymul(self.den, o.num))

    def power(self, k):
        r = _Rational([1.0])
        for _ in range(k):
            r = r * self
        return r


class _Parser:
    def __init__(self, text: str, name: str):
        self.text, self.name = text, name
        self.tokens = self._tokenize(text)
        self.pos = 0
        self.depth = 0

    def fail(self, why: str):
        # long texts are shortened so that the message stays one readable line
        shown = self.text if len(self.text) <= 80 else self.text[:60] + "…"
        raise ExpressionError(f"{self.name}: cannot parse {shown!r}: {why}")

    def _tokenize(self, text):
        tokens, i = [], 0
        text = text.rstrip()
        while i < len(text):
            m = _TOKEN.match(text, i)
            if not m or m.end() == i:
                ch = text[i:].lstrip()[:1]
                self.fail(f"unexpected character {ch!r}")
            kind = m.lastgroup
            tokens.append((kind, m.group(kind)))
            i = m.end()
        return tokens

    def checked(self, r: _Rational) -> _Rational:
        """``r`` if its degrees are within ``MAX_DEGREE`` (bounds the work of later products)."""
        deg = max(r.num.size, r.den.size) - 1
        if deg > MAX_DEGREE:
            self.fail(f"polynomial degree {deg} is larger than {MAX_DEGREE}")
        return r

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else (None, None)

    def take(self):
        tok = self.peek()
        self.pos += 1
        return tok

    def parse(self) -> _Rational:
        if not self.tokens:
            self.fail("the expression is empty")
        r = self.expr()
        if self.pos != len(self.tokens):
            self.fail(f"unexpected {self.peek()[1]!r}")
        return r

    def expr(self):
        r = self.term()
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            rhs = self.term()
            r = self.checked(r + rhs if op == "+" else r - rhs)
        return r

    def term(self):
        r = self.unary()
        while self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            rhs = self.unary()
            if op == "/":
                if not np.any(rhs.num):
                    self.fail("division by zero")
                r = self.checked(r / rhs)
            else:
                r = self.checked(r * rhs)
        return r

    def unary(self):
        # a loop, not recursion: "-----…s" must not grow the stack
        negative = False
        while self.peek()[1] in ("+", "-"):
            negative ^= self.take()[1] == "-"
        r = self.power()
        return -r if negative else r

    def power(self):
        base = self.atom()
        if self.peek()[1] in ("^", "**"):
            self.take()
            kind, val = self.take()
            if kind != "num" or not re.fullmatch(r"\d+", val):
                self.fail("exponents must be non-negative integers")
            k = int(val)
            if k > MAX_DEGREE:
                self.fail(f"exponent {k} is larger than {MAX_DEGREE}")
            deg = max(base.num.size, base.den.size) - 1
            if k * deg > MAX_DEGREE:  # checked before multiplying: ((s^20)^20)^20 must not run
                self.fail(f"polynomial degree {k * deg} is larger than {MAX_DEGREE}")
            return base.power(k)
        return base

    def atom(self):
        kind, val = self.take()
        if kind is None:
            self.fail("the expression ends too early")
        if kind == "num":
            x = float(val)
            if not math.isfinite(x):
                self.fail(f"the number {val} is not finite")
            return _Rational([x])
        if kind == "name":
            if val == "s":
                return _Rational([1.0, 0.0])
            if self.peek()[1] == "(":
                self.fail(f"function {val}() is not a rational operation")
            self.fail(f"unknown name {val!r} (only the variable s is allowed)")
        if val == "(":
            self.depth += 1
            if self.depth > MAX_NESTING:
                self.fail(f"parentheses nested more than {MAX_NESTING} deep")
            r = self.expr()
            if self.take()[1] != ")":
                self.fail("missing ')'")
            self.depth -= 1
            return r
        self.fail(f"unexpected {val!r}")


def parse_rational(text, name: str = "expression"):
    """Parse a rational expression in ``s`` into numerator and denominator coefficients.

    Uses numpy only (no python-control import), so command-line input can be
    checked quickly before any heavy module is loaded.  The text is parsed by a
    small recursive-descent parser (:mod:`auvlib.control.expr`), never evaluated as Python.

    Parameters
    ----------
    text : str or float
        Expression such as ``"40/(s^2+4*s+3)"`` (W1 of eq. 18) or ``"0.001"``; a
        plain number is accepted too.
    name : str, optional
        Name of the argument, used in error messages (e.g. ``"W1"``).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Numerator and denominator, highest power first, denominator monic.

    Raises
    ------
    ExpressionError
        If the text is not a rational function of ``s``, has non-finite
        coefficients, or exceeds ``MAX_LENGTH`` characters, ``MAX_NESTING``
        levels of parentheses or degree ``MAX_DEGREE``.

    Examples
    --------
    >>> from auvlib.control import parse_rational
    >>> parse_rational("40/(s^2+4*s+3)", "W1")
    (array([40.]), array([1., 4., 3.]))
    >>> parse_rational("2*(s+1)^2/(2*s+4)")
    (array([1., 2., 1.]), array([1., 2.]))
    >>> parse_rational("s^0.5", "W3")
    Traceback (most recent call last):
    ...
    auvlib.base.errors.ExpressionError: W3: cannot parse 's^0.5': exponents must be
    non-negative integers
    """
    if isinstance(text, (int, float, np.floating, np.integer)) and not isinstance(text, bool):
        try:
            text = repr(float(text))
        except OverflowError:  # an int beyond the float range
            raise ExpressionError(f"{name}: the number is too large to be finite as a float") from None
    if not isinstance(text, str):
        raise ExpressionError(f"{name}: expected an expression string or a number, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        # the text itself is not echoed: it is long
        raise ExpressionError(f"{name}: expression is {len(text)} characters long, more than {MAX_LENGTH}")
    if text.strip().lower() in ("nan", "inf", "-inf", "+inf", "infinity"):
        raise ExpressionError(f"{name}: cannot parse {text!r}: coefficients must be finite")
    # overflow to inf/nan in intermediate products is reported below as non-finite coefficients
    with np.errstate(all="ignore"):
        r = _Parser(text, name).parse()
    if not np.all(np.isfinite(r.num)) or not np.all(np.isfinite(r.den)):
        raise ExpressionError(f"{name}: cannot parse {text!r}: coefficients must be finite")
    lead = r.den[0]
    return r.num / lead, r.den / lead


def parse_tf(text, name: str = "expression"):
    """Parse an expression (see :func:`~auvlib.control.expr.parse_rational`) into a ``control.TransferFunction``.

    Parameters
    ----------
    text : str or float
        Expression in ``s``, or a number.
    name : str, optional
        Name of the argument, used in error messages.

    Returns
    -------
    control.TransferFunction
        SISO, continuous time, denominator monic.

    Raises
    ------
    ExpressionError
        As :func:`~auvlib.control.expr.parse_rational`.

    Examples
    --------
    >>> from auvlib.control import parse_tf
    >>> G = parse_tf("40/(s^2+4*s+3)", "W1")
    >>> G.den[0][0]
    array([1., 4., 3.])
    """
    import control as ct

    num, den = parse_rational(text, name)
    return ct.tf(num, den)


def format_tf(G, digits: int = 6) -> str:
    """Write a SISO transfer function as an expression :func:`~auvlib.control.expr.parse_tf` reads back.

    Used to show a weight given as a ``control.TransferFunction`` in the words a user
    would type (:meth:`~auvlib.control.weights.Weights.expressions`).

    Parameters
    ----------
    G : control.TransferFunction
        SISO transfer function.
    digits : int, optional
        Significant digits of each coefficient (``g`` format); 17 reads back exactly.

    Returns
    -------
    str
        ``"(numerator)/(denominator)"``, powers of ``s`` written as ``s^k``.

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.control import format_tf, parse_tf
    >>> format_tf(ct.tf([40.0], [1.0, 4.0, 3.0]))
    '(40)/(s^2+4*s+3)'
    >>> format_tf(parse_tf("(s^2+5*s+8)/200"))
    '(0.005*s^2+0.025*s+0.04)/(1)'
    """

    def poly(c):
        terms = []
        deg = len(c) - 1
        for i, a in enumerate(c):
            if a == 0:
                continue
            p = deg - i
            coef = f"{a:.{digits}g}"
            if p and coef in ("1", "-1"):
                terms.append(f"{coef[:-1]}s" if p == 1 else f"{coef[:-1]}s^{p}")
                continue
            if p == 0:
                terms.append(coef)
            elif p == 1:
                terms.append(f"{coef}*s")
            else:
                terms.append(f"{coef}*s^{p}")
        return "+".join(terms).replace("+-", "-") or "0"

    num, den = np.atleast_1d(G.num[0][0]), np.atleast_1d(G.den[0][0])
    return f"({poly(num)})/({poly(den)})"
