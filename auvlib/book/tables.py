"""Tables as the book shows them: pandas Stylers with no index and a stable HTML id.

Every chapter table is a :class:`pandas.DataFrame` built by an ``auvlib`` function, with
headers as the paper writes them (math in ``$...$`` where needed) and units in the
headers; :func:`styled` only presents it.

Examples
--------
>>> import pandas as pd
>>> from auvlib.book import styled
>>> html = styled(pd.DataFrame({"U (m/s)": ["1"]})).to_html()
>>> 'class="study-table"' in html
True
"""

from __future__ import annotations

import hashlib
import re

from ..base.verdicts import BADGE_COLOURS

_INLINE_MATH = re.compile(r"\$([^$]+)\$")
# a one-letter symbol with a one-letter subscript typed as in code ("M_d", "z_G")
_RAW_SYMBOL = re.compile(r"(?<![\w\\./-])([A-Za-z])_([A-Za-z0-9])(?![\w/-])")


def _symbols(text: str) -> str:
    # outside $...$ only: the odd pieces of the split are already math
    pieces = re.split(r"(\$[^$]+\$)", text)
    return "".join(p if k % 2 else _RAW_SYMBOL.sub(r"$\1_\2$", p) for k, p in enumerate(pieces))


def math_html(text):
    r"""Turn ``$...$`` in a table cell or header into an inline-math span MathJax renders.

    Sphinx's MathJax set-up only typesets elements of class ``math``, so raw ``$``
    in a table's HTML would stay visible as TeX.

    Parameters
    ----------
    text : str or object
        A cell or a header. Anything that is not a string (a number, ``None``) is
        returned unchanged.

    Returns
    -------
    str or object
        ``text`` with every ``$x$`` replaced by
        ``<span class="math notranslate nohighlight">\(x\)</span>``; a one-letter symbol
        with a one-letter subscript typed as in code (``M_d``, ``z_G``) is made math first.

    Examples
    --------
    >>> from auvlib.book import math_html
    >>> math_html(r"$\gamma$ used")
    '<span class="math notranslate nohighlight">\\(\\gamma\\)</span> used'
    >>> math_html("steady error under M_d")
    'steady error under <span class="math notranslate nohighlight">\\(M_d\\)</span>'
    >>> math_html(0.885)
    0.885
    """
    if not isinstance(text, str):
        return text
    text = _symbols(text)
    return _INLINE_MATH.sub(lambda m: f'<span class="math notranslate nohighlight">\\({m.group(1)}\\)</span>', text)


def styled(table, formats: dict | None = None, wrap: tuple | None = None):
    r"""Present ``table`` for the book: no index, deterministic HTML id, no truncation.

    The HTML id comes from the headers and the shape, not from the values, so that a
    re-executed notebook prints the same HTML on every machine; ``$...$`` in headers and
    cells becomes inline math (:func:`math_html`).

    Parameters
    ----------
    table : pandas.DataFrame
        The table, with display-ready headers.
    formats : dict, optional
        Column → format string or callable, as for :meth:`pandas.io.formats.style.Styler.format`;
        missing values are shown as "—".
    wrap : tuple of str, optional
        Columns whose long text may wrap; all others stay on one line. By default
        every column may wrap, so that the table fits the page.

    Returns
    -------
    pandas.io.formats.style.Styler
        The table without its index, with the CSS class ``study-table``.

    Raises
    ------
    KeyError
        If ``formats`` names a column that ``table`` does not have.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import styled
    >>> table = pd.DataFrame({"$\\gamma$": [0.885]})
    >>> html = styled(table, formats={"$\\gamma$": "{:.2f}"}).to_html()
    >>> "<th" in html and "row0" in html and "0.89" in html
    True
    >>> styled(table).uuid == styled(
    ...     table.assign(**{"$\\gamma$": [0.9]})
    ... ).uuid  # the id ignores the values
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
    """Style a reproduction-report table for HTML: no index, status badges, links to the sections.

    The table is :func:`~auvlib.book.report_tables.report_table` or
    :func:`~auvlib.book.report_tables.headline_table`. The ``Computed in`` column
    (``(page, label)`` pairs) becomes links to the sections that compute each row, the
    paper's place (``Where``, if present) goes under the claim in small type, and the
    ``Status`` cells are coloured by their badge (``auvlib.base.verdicts.BADGE_COLOURS``).

    Parameters
    ----------
    table : pandas.DataFrame
        With the columns ``Computed in`` and ``Status`` (a badge such as "✔ reproduced"),
        optionally ``Claim`` and ``Where``.

    Returns
    -------
    pandas.io.formats.style.Styler
        As :func:`styled`, with the links and badge colours.

    Raises
    ------
    KeyError
        If ``table`` has no ``Computed in`` or ``Status`` column, or a status does not
        start with one of the three badges.

    Examples
    --------
    >>> import pandas as pd
    >>> from auvlib.book import styled_report
    >>> table = pd.DataFrame(
    ...     {
    ...         "Claim": ["γ"],
    ...         "Status": ["✔ reproduced"],
    ...         "Computed in": [("mixed_sensitivity", "sec-gamma")],
    ...     }
    ... )
    >>> html = styled_report(table).to_html()
    >>> 'href="mixed_sensitivity.html#sec-gamma"' in html and "#d4edda" in html
    True
    """
    from ..book.tables import styled

    links = [f'<a href="{page}.html#{label}">{page.replace("_", " ")}</a>' for page, label in table["Computed in"]]
    shown_table = table.assign(**{"Computed in": links})
    if "Where" in shown_table:  # the paper's place under the claim, to keep the table narrow
        shown_table["Claim"] = [
            f'{c}<br><span style="font-size: 85%; color: #555">{w}</span>'
            for c, w in zip(shown_table["Claim"], shown_table.pop("Where"), strict=True)
        ]
    return styled(shown_table).map(lambda s: f"background-color: {BADGE_COLOURS[s[0]]}", subset=["Status"])
