"""Mixed-sensitivity weights (paper eq. 18) and their validation.

Weights are given as expression strings (parsed by :func:`auvlib.control.expr.parse_tf`,
never evaluated), numbers, or ``control.TransferFunction`` objects.  All checks
run before any solver is called and raise :class:`~auvlib.base.errors.WeightError`
with a one-line message naming the weight.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..base.design_checks import check_weight_polynomials
from ..base.errors import ExpressionError, WeightError, WeightsFileError
from ..base.params import default_weight_expressions
from .expr import format_tf, parse_rational

_NAMES = ("W1", "W2", "W3")


@dataclass(frozen=True)
class Weights:
    """The three weights of eq. 17: W1 on S, W2 on KS (= R), W3 on T.

    Build it with :func:`~auvlib.control.weights.make_weights` (eq. 18 defaults) or
    :func:`~auvlib.control.weights.validate_weights`, which check the weights first;
    the constructor itself checks nothing.

    Parameters
    ----------
    W1, W2, W3 : control.TransferFunction
        As the attributes.
    source : tuple of (str, str), optional
        ``(name, expression)`` pairs of the weights given as text or numbers.

    Attributes
    ----------
    W1, W2, W3 : control.TransferFunction
        SISO continuous-time weights; W3 may be improper (see
        :func:`~auvlib.control.weights.validate_weights`).
    source : tuple of (str, str)
        The expressions as the user gave them, for
        :meth:`~auvlib.control.weights.Weights.expressions`.

    Examples
    --------
    >>> from auvlib.control import make_weights
    >>> w = make_weights()
    >>> w.W1.den[0][0], w.W2.num[0][0]
    (array([1., 4., 3.]), array([0.001]))
    """

    W1: object
    W2: object
    W3: object
    source: tuple = ()

    def expressions(self) -> dict:
        """The weights as expression strings: as the user gave them, else formatted.

        Returns
        -------
        dict of str
            ``{"W1": ..., "W2": ..., "W3": ...}``; a weight given as a transfer function
            is written by :func:`~auvlib.control.expr.format_tf`.

        Examples
        --------
        >>> import control as ct
        >>> from auvlib.control import make_weights
        >>> make_weights(W1=ct.tf([80.0], [1.0, 4.0, 3.0])).expressions()
        {'W1': '(80)/(s^2+4*s+3)', 'W2': '0.001', 'W3': '(s^2+5*s+8)/200'}
        """
        src = dict(self.source)
        return {n: src.get(n) or format_tf(getattr(self, n)) for n in _NAMES}


def _as_polys(value, name):
    if hasattr(value, "num") and hasattr(value, "den"):  # a control.TransferFunction
        import control as ct

        if value.ninputs != 1 or value.noutputs != 1:
            raise WeightError(f"{name}: must be SISO, got {value.noutputs}x{value.ninputs}")
        if not ct.isctime(value):
            raise WeightError(f"{name}: must be a continuous-time transfer function (dt = 0)")
        num = np.atleast_1d(np.asarray(value.num[0][0], float))
        den = np.atleast_1d(np.asarray(value.den[0][0], float))
        return num, den
    return parse_rational(value, name)


def check_weights(W1, W2, W3, plant_relative_degree: int | None = None) -> dict:
    """Parse and check the weights without building any python-control object.

    The command line calls it to refuse bad weights before python-control is imported.

    Parameters
    ----------
    W1, W2, W3 : str, float or control.TransferFunction
        The weights of eq. 17.
    plant_relative_degree : int, optional
        Relative degree of the plant; W3 may be improper by at most this much.

    Returns
    -------
    dict
        ``{"W1": (num, den), "W2": ..., "W3": ...}``, coefficient arrays highest power
        first, denominators monic.

    Raises
    ------
    WeightError, ExpressionError
        As :func:`~auvlib.control.weights.validate_weights`.

    Examples
    --------
    >>> from auvlib.control import check_weights
    >>> p = check_weights(
    ...     "40/(s^2+4*s+3)", 0.001, "(s^2+5*s+8)/200", plant_relative_degree=3
    ... )
    >>> p["W3"]
    (array([0.005, 0.025, 0.04 ]), array([1.]))
    """
    polys = {n: _as_polys(v, n) for n, v in zip(_NAMES, (W1, W2, W3), strict=True)}
    check_weight_polynomials(polys, plant_relative_degree)
    return polys


def validate_weights(W1, W2, W3, plant_relative_degree: int | None = None) -> Weights:
    """Check and convert the three weights.

    Parameters
    ----------
    W1, W2, W3 : str, float or control.TransferFunction
        The weights of eq. 17: expressions in ``s`` (parsed by
        :func:`~auvlib.control.expr.parse_rational`, never evaluated), numbers or SISO
        continuous-time transfer functions.
    plant_relative_degree : int, optional
        Relative degree of the plant G; if given, W3 may be improper by at
        most this much (W3·G must be proper).

    Returns
    -------
    Weights
        The weights as transfer functions, with the expressions given.

    Raises
    ------
    WeightError, ExpressionError
        W1 or W2 improper; W1 = 0; W2 = 0 or strictly proper (D12 would lose
        rank, assumption A2); any weight with a pole on the jω-axis or in the
        right half plane; W3·G improper; a transfer function that is not SISO or
        not continuous-time; an expression that does not parse.

    Examples
    --------
    >>> from auvlib.control import validate_weights
    >>> w = validate_weights("40/(s^2+4*s+3)", 0.001, "(s^2+5*s+8)/200")
    >>> w.W2.num[0][0]
    array([0.001])
    """
    import control as ct

    polys = check_weights(W1, W2, W3, plant_relative_degree)
    given = (W1, W2, W3)
    source = tuple(
        (n, g if isinstance(g, str) else repr(float(g)))
        for n, g in zip(_NAMES, given, strict=True)
        if isinstance(g, (str, int, float))
    )
    return Weights(**{n: ct.tf(*polys[n]) for n in _NAMES}, source=source)


def paper_weights() -> Weights:
    """The eq. 18 weights from ``data/weights.json``.

    Returns
    -------
    Weights
        W1 = 40/(s² + 4s + 3), W2 = 0.001, W3 = (s² + 5s + 8)/200.
    """
    return validate_weights(**default_weight_expressions())


def make_weights(W1=None, W2=None, W3=None, plant_relative_degree: int | None = None) -> Weights:
    """Weights with eq. 18 defaults for any that are ``None``.

    Parameters
    ----------
    W1, W2, W3 : str, float, control.TransferFunction or None, optional
        The weights of eq. 17; None (default) takes that weight from eq. 18
        (``data/weights.json``).
    plant_relative_degree : int, optional
        Relative degree of the plant G (W3·G must be proper).

    Returns
    -------
    Weights
        The checked weights.

    Raises
    ------
    WeightError, ExpressionError
        As :func:`~auvlib.control.weights.validate_weights`.

    Examples
    --------
    >>> from auvlib.control import make_weights
    >>> make_weights(W2="0.01").expressions()
    {'W1': '40/(s^2+4*s+3)', 'W2': '0.01', 'W3': '(s^2+5*s+8)/200'}
    """
    return validate_weights(*_with_defaults(W1, W2, W3), plant_relative_degree)


def _with_defaults(W1, W2, W3):
    d = default_weight_expressions()
    return (
        d["W1"] if W1 is None else W1,
        d["W2"] if W2 is None else W2,
        d["W3"] if W3 is None else W3,
    )


def load_weights_file(path) -> dict:
    """Read a JSON weights file ``{"W1": "...", "W2": "...", "W3": "..."}``.

    Missing keys fall back to eq. 18 when passed on to
    :func:`~auvlib.control.weights.make_weights`.  The expressions are not parsed here.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    dict
        The file's object: some of ``W1``, ``W2``, ``W3``, each an expression string
        or a number.

    Raises
    ------
    WeightsFileError
        If the file is missing, is not JSON, is not an object, has keys
        other than W1, W2, W3, or a value that is neither a string nor a number.

    Examples
    --------
    >>> import json, pathlib, tempfile
    >>> from auvlib.control import load_weights_file, make_weights
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = pathlib.Path(tmp) / "weights.json"
    ...     _ = path.write_text(json.dumps({"W2": "0.01"}))
    ...     given = load_weights_file(path)
    >>> given
    {'W2': '0.01'}
    >>> make_weights(**given).expressions()["W2"]
    '0.01'
    """
    p = Path(path)
    if not p.is_file():
        raise WeightsFileError(f"weights: file {str(path)!r} does not exist")
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise WeightsFileError(
            f"weights: file {str(path)!r} is not valid JSON ({e.msg if hasattr(e, 'msg') else e})"
        ) from None
    if not isinstance(data, dict):
        raise WeightsFileError(f"weights: file {str(path)!r} must hold a JSON object with keys W1, W2, W3")
    extra = sorted(set(data) - set(_NAMES))
    if extra:
        raise WeightsFileError(f"weights: file {str(path)!r} has unknown keys {extra} (allowed: W1, W2, W3)")
    for k, v in data.items():
        if not isinstance(v, (str, int, float)) or isinstance(v, bool):
            raise WeightsFileError(f"weights: file {str(path)!r}: {k} must be an expression string or a number")
    return data


__all__ = ["Weights", "validate_weights", "paper_weights", "make_weights", "load_weights_file", "ExpressionError"]
