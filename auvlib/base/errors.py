"""Input errors raised by :mod:`auvlib` before any solver is called.

Every error is a :class:`ValueError` whose message names the offending argument
and says what is wrong, in one line, so the command-line interface can print it
as it is.
"""


class AuvlibInputError(ValueError):
    """Base class: bad user input, detected before any numerical routine runs."""


class ExpressionError(AuvlibInputError):
    """A transfer-function expression could not be parsed or is not rational."""


class WeightError(AuvlibInputError):
    """A weighting function violates the mixed-sensitivity assumptions."""


class ParameterError(AuvlibInputError):
    """A scalar design parameter (speed, back-off, shift, ...) is out of range."""


class PlantError(AuvlibInputError):
    """A plant is not of the kind a routine accepts (discrete, wrong size, ...)."""


class WeightsFileError(AuvlibInputError):
    """A weights file is missing or malformed."""
