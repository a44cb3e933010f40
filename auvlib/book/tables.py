"""Tables as the book shows them: pandas Stylers with no index and a stable HTML id.

Every chapter table is a :class:`pandas.DataFrame` built by an ``auvlib`` function, with
headers as the paper writes them (math in ``$...$`` where needed) and units in the
headers; :func:`styled` only presents it.
"""

from __future__ import annotations

import hashlib
import re

from ..base.verdicts import BADGE_COLOURS

_INLINE_MATH = re.compile(r"\$([^$]+)\$")


def math_html(text):
    """Turn ``$...$`` in a table cell or header into an inline-math span MathJax renders.

    Sphinx's MathJax set-up only typesets elements of class ``math``, so raw ``$``
    in a table's HTML would stay visible as TeX.
    """
    if not isinstance(text, str):
        return text
    return _INLINE_MATH.sub(lambda m: f'<span class="math notranslate nohighlight">\\({m.group(1)}\\)</span>', text)


def styled(table, formats: dict | None = None, wrap: tuple | None = None):
    """Present ``table`` for the book: no index, deterministic HTML id, no truncation.

    Parameters
    ----------
    table : pandas.DataFrame
        The table, with display-ready headers.
    formats : dict, optional
        Column → format string or callable, as for :meth:`pandas.io.formats.style.Styler.format`.
    wrap : tuple of str, optional
        Columns whose long text may wrap; all others stay on one line. By default
        every column may wrap, so that the table fits the page.

    Returns
    -------
    pandas.io.formats.style.Styler

    Examples
    --------
    >>> import pandas as pd
    >>> html = styled(pd.DataFrame({"$\\\\gamma$": [0.885]})).to_html()
    >>> "<th" in html and "row0" in html
    True
    """
    # The id comes from the headers and shape, not the values, so that re-executing a notebook
    # prints the same HTML on every machine (nbval compares it).
    key = "|".join(map(str, table.columns)) + f"|{table.shape}"
    uuid = hashlib.sha1(key.encode()).hexdigest()[:8]
    renamed = {c: math_html(c) for c in table.columns}
    table = table.map(math_html).rename(columns=renamed)
    formats = {renamed[c]: f for c, f in (formats or {}).items()}
    wrap = None if wrap is None else tuple(renamed.get(c, c) for c in wrap)
    style = table.style.hide(axis="index").set_uuid(uuid)
    if formats:
        style = style.format(formats, na_rep="—")
    nowrap = [] if wrap is None else [c for c in table.columns if c not in wrap]
    if nowrap:
        style = style.set_properties(subset=nowrap, **{"white-space": "nowrap"})
    return style.set_table_attributes('class="study-table"')


def styled_report(table):
    """Style :func:`report_table` for HTML: no index, status badges, links to the sections."""
    from ..book.tables import styled

    links = [f'<a href="{page}.html#{label}">{page.replace("_", " ")}</a>' for page, label in table["Computed in"]]
    shown_table = table.assign(**{"Computed in": links})
    if "Where" in shown_table:  # the paper's place under the claim, to keep the table narrow
        shown_table["Claim"] = [
            f'{c}<br><span style="font-size: 85%; color: #555">{w}</span>'
            for c, w in zip(shown_table["Claim"], shown_table.pop("Where"), strict=True)
        ]
    return styled(shown_table).map(lambda s: f"background-color: {BADGE_COLOURS[s[0]]}", subset=["Status"])
