"""The table of the page Reproduce this study: the study's parameters and where each is set.

The defaults are read from ``data/weights.json`` (:func:`auvlib.base.params.study_defaults`);
the ways of setting a parameter are those of ``make rerun``, of the command line's ``design``
subcommand and of papermill (the cell tagged ``parameters`` of every design chapter);
``tests/test_reproduce_page.py`` checks each against the Makefile, the parser and the chapters.
"""

from __future__ import annotations

import pandas as pd

__all__ = ["PARAMETER_ROUTES", "parameter_table"]

#: Parameter → (what it is, ``make rerun`` variable, ``design`` option or None).
PARAMETER_ROUTES = {
    "W1": ("weight on the sensitivity S (eq. 17)", "W1", "--W1"),
    "W2": ("weight on the control sensitivity KS, the fin command", "W2", "--W2"),
    "W3": ("weight on the complementary sensitivity T", "W3", "--W3"),
    "speed": ("forward speed U of the design plant (m/s)", "SPEED", "--speed"),
    "backoff": ("level γ of the H∞ design as a multiple of γ_opt", "BACKOFF", "--backoff"),
    "fin_limit_deg": ("stern-plane travel in the plots and the fin-limited runs (deg)", "FIN_LIMIT", None),
}


def parameter_table() -> pd.DataFrame:
    """The study's parameters: meaning, default, and the name to set each by.

    Returns
    -------
    pandas.DataFrame
        One row per parameter of :data:`PARAMETER_ROUTES`, columns ``Parameter`` (the
        papermill name), ``Meaning``, ``Default`` (from ``data/weights.json``), ``make rerun``
        and ``Command line`` (the option of ``python -m auvlib design``, "—" where there is none).

    Examples
    --------
    >>> from auvlib.book import parameter_table
    >>> t = parameter_table()
    >>> t.shape
    (6, 5)
    >>> t.loc[t["Parameter"] == "speed", ["make rerun", "Command line"]].values.tolist()
    [['SPEED=…', '--speed …']]
    """
    from ..base.params import study_defaults

    defaults = study_defaults()
    rows = []
    for name, (meaning, make_var, option) in PARAMETER_ROUTES.items():
        value = defaults[name]
        rows.append(
            {
                "Parameter": name,
                "Meaning": meaning,
                "Default": value if isinstance(value, str) else f"{value:g}",
                "make rerun": f"{make_var}=…",
                "Command line": f"{option} …" if option else "—",
            }
        )
    return pd.DataFrame(rows)
