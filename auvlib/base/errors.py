"""Input errors raised by ``auvlib`` before any solver is called.

Every error is a ``ValueError`` whose message names the offending argument
and says what is wrong, in one line, so the command-line interface can print it
as it is.

Examples
--------
>>> from auvlib.base import AuvlibInputError, check_speed
>>> try:
...     check_speed(-1)
... except AuvlibInputError as e:
...     print(type(e).__name__, "|", e)
ParameterError | speed: must be a positive forward speed in m/s, got -1
"""


class AuvlibInputError(ValueError):
    """Base class: bad user input, detected before any numerical routine runs.

    Catch this class to handle every input error of ``auvlib`` at once (the
    command-line interface prints its message and exits with status 2).  Being a
    ``ValueError``, it is also caught by code that knows nothing of auvlib.

    Parameters
    ----------
    message : str
        One line: the argument's name, a colon, what is wrong and the value given.

    Examples
    --------
    >>> from auvlib.base import AuvlibInputError, ParameterError
    >>> (
    ...     issubclass(ParameterError, AuvlibInputError),
    ...     issubclass(AuvlibInputError, ValueError),
    ... )
    (True, True)
    """


class ExpressionError(AuvlibInputError):
    """A transfer-function expression could not be parsed or is not rational.

    Raised by :func:`~auvlib.control.expr.parse_rational` (and so by every routine
    that takes a weight as text) for text that is not a rational function of ``s``,
    has non-finite coefficients or exceeds the parser's size limits.

    Parameters
    ----------
    message : str
        ``"NAME: cannot parse 'TEXT': why"``.

    Examples
    --------
    >>> from auvlib.base import ExpressionError
    >>> from auvlib.control import parse_rational
    >>> try:
    ...     parse_rational("exp(s)", "W1")
    ... except ExpressionError as e:
    ...     print(e)
    W1: cannot parse 'exp(s)': function exp() is not a rational operation
    """


class WeightError(AuvlibInputError):
    """A weighting function violates the mixed-sensitivity assumptions.

    Raised by :func:`~auvlib.control.weights.validate_weights` and the routines that
    call it (see :func:`~auvlib.base.design_checks.check_weight_polynomials` for the list
    of conditions: proper W1 and W2, biproper W2, stable weights, proper W3·G).

    Parameters
    ----------
    message : str
        ``"W1: ..."``, ``"W2: ..."`` or ``"W3: ..."``.

    Examples
    --------
    >>> from auvlib.base import WeightError
    >>> from auvlib.control import make_weights
    >>> try:
    ...     make_weights(W2="1/(s+1)")
    ... except WeightError as e:
    ...     print(e)
    W2: must have a nonzero high-frequency gain (a strictly proper W2 leaves D12 rank
    deficient, assumption A2)
    """


class ParameterError(AuvlibInputError):
    """A scalar design parameter (speed, back-off, shift, ...) is out of range.

    Raised by the checks of :mod:`auvlib.base.validate` (and by the routines that
    call them) for a value that is no number, is not finite or lies outside its
    stated range.

    Parameters
    ----------
    message : str
        ``"NAME: must be ..., got VALUE"``.

    Examples
    --------
    >>> from auvlib.base import ParameterError, check_backoff
    >>> try:
    ...     check_backoff(0.5)
    ... except ParameterError as e:
    ...     print(e)
    backoff: must be >= 1 (γ = backoff·γ_opt), got 0.5
    """


class PlantError(AuvlibInputError):
    """A plant is not of the kind a routine accepts (discrete, wrong size, ...).

    The synthesis routines accept SISO, continuous-time, proper (for synthesis:
    strictly proper) plants with finite coefficients.

    Parameters
    ----------
    message : str
        ``"plant: ..."``.

    Examples
    --------
    >>> import control as ct
    >>> from auvlib.base import PlantError
    >>> from auvlib.control import hinf_design
    >>> try:
    ...     hinf_design(ct.tf([1.0], [1.0, 1.0], dt=0.1))
    ... except PlantError as e:
    ...     print(e)
    plant: must be continuous-time (got a discrete system, dt = 0.1)
    """


class WeightsFileError(AuvlibInputError):
    """A weights file is missing or malformed.

    Raised by :func:`~auvlib.control.weights.load_weights_file`.

    Parameters
    ----------
    message : str
        ``"weights: file 'PATH' ..."``.

    Examples
    --------
    >>> from auvlib.base import WeightsFileError
    >>> from auvlib.control import load_weights_file
    >>> try:
    ...     load_weights_file("no-such-weights.json")
    ... except WeightsFileError as e:
    ...     print(e)
    weights: file 'no-such-weights.json' does not exist
    """
