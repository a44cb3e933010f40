"""Sentences of the mixed H2/H∞ chapter.

The objective of a design and an optimum, as the book writes them.
"""

from __future__ import annotations

from ..base.digits import shown


def optimum_text(x: float) -> str:
    """A single-objective optimum as the chapter prints it.

    ``"≈ 0"`` where K → 0 is optimal (below 1e-3), ``"< 0.1"`` where only the pole disk and the
    solver's tolerance set it (the digits would differ between machines), four digits otherwise.

    Parameters
    ----------
    x : float
        A pure-H∞ or pure-H2 optimum.

    Returns
    -------
    str
        "≈ 0", "< 0.1" or the optimum at four digits.

    Examples
    --------
    >>> from auvlib.book import optimum_text
    >>> optimum_text(2e-6), optimum_text(0.04), optimum_text(2.7316)
    ('≈ 0', '< 0.1', '2.732')
    """
    x = float(x)
    return "≈ 0" if x < 1e-3 else "< 0.1" if x < 0.1 else shown(x)


def objective_text(row) -> str:
    """The objective of one search row as the chapter writes it.

    The bound γ ≤ … is an input of the search (the paper's γ_p or a grid value), not a result,
    so it is printed as given.

    Parameters
    ----------
    row : mapping
        A row of :func:`auvlib.study.mixed_search.paper_mixed_search` with ``objective``
        (``"weighted"`` or ``"min_h2"``), ``alpha`` and ``beta`` (weighted) or ``gamma_limit``
        and ``kind`` (``"min_h2@paper"`` marks the paper's γ_p).

    Returns
    -------
    str
        "min α·γ² + β·ν²" or "min ν, γ ≤ …".

    Examples
    --------
    >>> from auvlib.book import objective_text
    >>> objective_text({"objective": "weighted", "alpha": 1.0, "beta": 0.1})
    'min 1·γ² + 0.1·ν²'
    >>> objective_text({"objective": "min_h2", "gamma_limit": 1.5, "kind": "min_h2@paper"})
    'min ν, γ ≤ 1.5 (γ_p)'
    """
    if row["objective"] == "weighted":
        return f"min {row['alpha']:g}·γ² + {row['beta']:g}·ν²"
    paper = " (γ_p)" if row.get("kind") == "min_h2@paper" else ""
    # the bound is an input of the search (the paper's γ_p or a grid value), not a result
    return f"min ν, γ ≤ {row['gamma_limit']:g}{paper}"
