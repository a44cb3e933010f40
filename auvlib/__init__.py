"""auvlib — helper library of the AUV depth-control reproducible study.

Layers, following the data flow:

``params`` / ``model``  →  ``expr`` / ``weights``  →  ``plant``  →  ``synthesis``
(and ``mixed``)  →  ``norms`` / ``loops`` / ``verify`` / ``analysis``  →
``uncertainty`` / ``montecarlo`` / ``robust``  →  ``figures``.
"""

from .base.errors import (
    AuvlibInputError,
    ExpressionError,
    ParameterError,
    PlantError,
    WeightError,
    WeightsFileError,
)

__all__ = [
    "AuvlibInputError",
    "ExpressionError",
    "ParameterError",
    "PlantError",
    "WeightError",
    "WeightsFileError",
]
