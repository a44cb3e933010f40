"""Checks shared by ``test_html_offline.py`` (the built book) and ``test_checks_fail.py`` (fixtures).

Every ``check_*`` function takes a loaded Playwright page (opened with :func:`new_context`,
i.e. a 1280 px wide viewport, the desktop sphinx-book-theme layout) and returns a list of
problems, each a string naming the element (tag, id/classes, cell number, section and a
text snippet). :func:`content_problems` runs them all on the same page load.

* :func:`check_horizontal_scroll` -- a code cell (``div.cell_input``, ``.highlight``, their
  ``pre``), a cell output (``div.cell_output`` and every element in it), a display
  equation (``div.math``, ``mjx-container[display="true"]``) or a table outside cells
  (``table``, the theme's ``div.pst-scrollable-table-container``, e.g. an autosummary
  listing of the API reference) scrolls, overflows or is clipped horizontally:
  ``scrollWidth > clientWidth + 1`` on the element or on one of its wrappers (up to the
  ``div.cell``; outside cells, the wrappers holding nothing else).
  Only the innermost overflowing element is reported. In this theme that is the ``pre`` of
  a code cell or stream output (``overflow: auto``); the ``div`` around a wide table of an
  output (``overflow: visible``, it spills over the article); the ``mjx-container`` of a
  display equation (``overflow: auto`` inside the ``div.math`` flex box), or the
  ``div.math`` itself (``overflow: hidden``) when MathJax gives a numbered equation a
  ``min-width`` wider than the article.
* :func:`check_figures` -- every ``<img>`` of the article (not logos, icons or ``_static``
  images) is inside a ``<figure>`` with a non-empty ``<figcaption>`` that starts with a
  ``span.caption-number`` "Fig. N" (what Sphinx renders with ``numfig: true``).
* :func:`check_text` -- the article (code and outputs included, ``<details>`` opened) shows
  no "Traceback", "Warning:", ``...Warning`` (``UserWarning``, ``RuntimeWarning``, ...) or
  ``noqa``. The first three are what a cell prints when it fails or warns; in the API
  reference, the documentation of a Python object (``dl.py``, autodoc's markup, and the
  ``table.autosummary`` listing such objects) may name a warning class (numpydoc's "Warns")
  or show a doctest's traceback (an example of "Raises"), so there only ``noqa`` counts.
* :func:`check_links` -- every same-origin ``<a href>`` resolves (HTTP 200, not a
  directory listing) and its ``#fragment``, if any, is an ``id`` (or ``<a name>``) of the
  target page. Links to other hosts are not followed.
* :func:`check_prose` -- the prose (paragraphs, lists, table cells, headings, captions and
  Markdown outputs; not code cells' input, code blocks, math, the API reference's pages or
  the index pages)
  names no ``auvlib.`` object, no ``tests/`` path and no code identifier with an underscore
  (``fin_limit_deg``), except those :data:`ALLOWED_IDENTIFIERS` allows on a page: a reader meets the quantities,
  not the code that computes them.
* :func:`check_citations` -- every citation written in words ("Prestero 2001", "Hall &
  Anstee 2011", "Doyle et al. (1989)") names an entry of the bibliography
  (``book/references.html``, or a bibliography on the page itself), by surname and year.
"""

from __future__ import annotations

import html
import os
import re
import subprocess
import sys
import urllib.error
import urllib.request
from contextlib import contextmanager
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urldefrag, urljoin, urlsplit

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]
VIEWPORT = {"width": 1280, "height": 900}
OVERFLOW_TOLERANCE_PX = 1  # scrollWidth > clientWidth + 1 (sub-pixel rounding)

# --------------------------------------------------------------------------- infrastructure


@contextmanager
def serve(directory: Path, log_path: Path):
    """``python -m http.server`` on 127.0.0.1 and a free port; yields the base URL."""
    with log_path.open("w") as log:
        proc = subprocess.Popen(
            [sys.executable, "-u", "-m", "http.server", "0", "--bind", "127.0.0.1"],
            cwd=directory,
            stdout=subprocess.PIPE,
            stderr=log,
            text=True,
        )
        base = None
        try:
            # "Serving HTTP on 127.0.0.1 port 41234 (http://127.0.0.1:41234/) ..."
            line = proc.stdout.readline()
            match = re.search(r"port (\d+)", line)
            assert match, f"http.server did not start: {line!r}"
            base = f"http://127.0.0.1:{match.group(1)}/"
            yield base
        finally:
            proc.terminate()
            proc.wait(timeout=10)
            if base:  # a later server may get the same port: forget what this one served
                for url in [u for u in _TARGETS if u.startswith(base)]:
                    del _TARGETS[url]


@contextmanager
def chromium(executable: str):
    from playwright.sync_api import sync_playwright

    assert Path(executable).exists(), f"{executable} missing: apt-get install -y chromium"
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        try:
            yield browser
        finally:
            browser.close()


def new_context(browser):
    """A fresh context with the 1280 px desktop layout of sphinx-book-theme."""
    return browser.new_context(service_workers="block", viewport=VIEWPORT, device_scale_factor=1)


# --------------------------------------------------------------------------- JavaScript

# Helpers shared by the snippets below: a short description of an element for messages.
JS_DESCRIBE = r"""
const describe = (el) => {
  let s = el.tagName.toLowerCase();
  if (el.id) s += '#' + el.id;
  const cls = [...el.classList].filter(c => !['docutils', 'container', 'notranslate'].includes(c));
  if (cls.length) s += '.' + cls.slice(0, 3).join('.');
  return s;
};
const where = (el) => {
  const parts = [];
  const cell = el.closest('div.cell');
  if (cell) {
    const cells = [...document.querySelectorAll('div.cell')];
    const part = el.closest('div.cell_output') ? 'output of ' : el.closest('div.cell_input') ? 'input of ' : '';
    let c = `${part}cell ${cells.indexOf(cell) + 1}/${cells.length}`;
    const code = cell.querySelector('div.cell_input pre');
    if (code) c += ` starting "${[...code.textContent.trim().split('\n')[0]].slice(0, 50).join('')}"`;
    parts.push(c);
  }
  const sec = el.closest('section[id]');
  if (sec) parts.push(`section #${sec.id}`);
  return parts.length ? ' (' + parts.join(', ') + ')' : '';
};
// cut strings by code points: a lone UTF-16 surrogate (half of a math letter) breaks pytest-xdist
const cut = (s, a, b) => [...s.slice(Math.max(0, a - 1), b + 1)].join('')
  .replace(/^[\udc00-\udfff]|[\ud800-\udbff]$/g, '');
const snippet = (el, n = 60) => [...(el.innerText || el.textContent || '').replace(/\s+/g, ' ').trim()]
  .slice(0, n).join('');
const articleRoot = () => document.querySelector('article.bd-article')
  || document.querySelector('[role="main"]') || document.body;
"""

JS_OPEN_DETAILS = """() => {
  // collapsed cells (hide-input/-output: <details>) count: their content is one click away
  document.querySelectorAll('details:not([open])').forEach(d => { d.open = true; });
  return document.fonts ? document.fonts.ready.then(() => true) : true;
}"""

JS_OVERFLOW = (
    "(tol) => {"
    + JS_DESCRIBE
    + r"""
  const root = articleRoot();
  const selector = 'div.cell_input, div.cell_input pre, .highlight, .highlight pre, '
    + 'div.cell_output, div.cell_output *, div.math, mjx-container[display="true"], '
    + 'table, div.pst-scrollable-table-container';
  const boxes = new Set();
  for (const el of root.querySelectorAll(selector)) {
    // MathJax internals (e.g. the clipped assistive MathML) are not boxes of the page
    if (el.closest('mjx-container') && el.tagName !== 'MJX-CONTAINER') continue;
    // inline math: MathJax's glyph box overhangs its span by a few pixels, which is not a scroll
    if (el.matches('span.math') || (el.tagName === 'MJX-CONTAINER' && el.getAttribute('display') !== 'true')) continue;
    boxes.add(el);
    // its wrappers: up to the cell, or (outside cells) while they wrap nothing else
    const cell = el.closest('div.cell');
    for (let e = el.parentElement; e && e !== root; e = e.parentElement) {
      if (!cell && e.childElementCount !== 1) break;
      boxes.add(e);
      if (e === cell) break;
    }
  }
  const kind = (e) => e.closest('div.cell_output') ? 'cell output'
    : e.matches('table, div.pst-scrollable-table-container') || e.closest('table') ? 'table'
    : e.closest('div.math, mjx-container') || e.querySelector('div.math, mjx-container') ? 'display math'
    : 'code cell';
  // an element with overflow-x: visible only matters when its content spills out of the
  // output area (a wide table); the italic overhang of an inline formula in a table cell does not
  const spills = (e) => {
    if (getComputedStyle(e).overflowX !== 'visible') return true;
    const area = (e.closest('div.cell_output') || e.closest('div.cell') || root).getBoundingClientRect();
    return e.getBoundingClientRect().left + e.scrollWidth > area.right + tol;
  };
  const over = [...boxes].filter(e => e.scrollWidth > e.clientWidth + tol && spills(e));
  // report the innermost overflowing element: the one that actually scrolls / is too wide
  const inner = over.filter(e => !over.some(o => o !== e && e.contains(o)));
  return inner.map(e => {
    const cs = getComputedStyle(e);
    const how = ['auto', 'scroll'].includes(cs.overflowX) ? 'scrolls horizontally'
      : cs.overflowX === 'visible' ? 'overflows horizontally' : 'is clipped horizontally';
    return `${kind(e)} ${how}: ${describe(e)}${where(e)} `
      + `scrollWidth ${e.scrollWidth} > clientWidth ${e.clientWidth} (overflow-x: ${cs.overflowX}): `
      + `"${snippet(e)}"`;
  });
}"""
)

JS_FIGURES = (
    "() => {"
    + JS_DESCRIBE
    + r"""
  const root = articleRoot();
  const problems = [];
  for (const img of root.querySelectorAll('img')) {
    const src = img.getAttribute('src') || '';
    if (img.closest('nav, header, footer, .bd-header, .bd-sidebar-primary, .bd-sidebar-secondary, '
                    + '.navbar-brand, .bd-footer, .bd-footer-article, .prev-next-area')) continue;
    if (/(^|\/)_static\//.test(src) || img.matches('.logo, .logo__image, .icon')) continue;
    const name = `<img src="${src.slice(0, 80)}">${where(img)}`;
    const fig = img.closest('figure');
    if (!fig) { problems.push(`figure without caption: ${name} is not in a <figure>`); continue; }
    const cap = fig.querySelector('figcaption');
    const text = cap ? (() => {
      const c = cap.cloneNode(true);
      c.querySelectorAll('.caption-number, .headerlink').forEach(x => x.remove());
      return c.textContent.replace(/\s+/g, ' ').trim();
    })() : '';
    if (!cap || !text) {
      problems.push(`figure without caption: ${name} in ${describe(fig)} has ${cap ? 'an empty' : 'no'} <figcaption>`);
      continue;
    }
    const num = cap.querySelector('span.caption-number');
    if (!num || !/^Fig\.\s*\d+(\.\d+)*/.test(num.textContent.trim())) {
      problems.push(`figure caption without number: ${name} in ${describe(fig)}: `
        + `no span.caption-number "Fig. N" in <figcaption> "${text.slice(0, 60)}"`);
    }
  }
  return problems;
}"""
)

# The article's text grouped by the nearest block element (p, li, pre, ...), code included;
# returns the blocks matching one of the patterns [label, source, flags].
JS_TEXT = (
    "(patterns) => {"
    + JS_DESCRIBE
    + r"""
  const root = articleRoot();
  const skip = 'script, style, noscript, template, mjx-assistive-mml, .headerlink, button.copybtn';
  const block = 'pre, p, li, dt, dd, td, th, h1, h2, h3, h4, h5, h6, figcaption, caption, summary, div';
  const blocks = new Map();
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) {
    const t = walker.currentNode;
    const p = t.parentElement;
    if (!p || p.closest(skip)) continue;
    const b = p.closest(block) || root;
    blocks.set(b, (blocks.get(b) || '') + t.data);
  }
  const regexps = patterns.map(([label, source, flags, inDocs]) => [label, new RegExp(source, flags), inDocs]);
  const docs = 'dl.py, table.autosummary';
  const problems = [];
  for (const [b, text] of blocks) {
    const inDocs = !!b.closest(docs);
    for (const [label, re, docsToo] of regexps) {
      if (inDocs && !docsToo) continue;
      const m = re.exec(text);
      if (!m) continue;
      const ctx = cut(text, m.index - 40, m.index + m[0].length + 40).replace(/\s+/g, ' ').trim();
      problems.push(`${label} visible in ${describe(b)}${where(b)}: ...${ctx}...`);
    }
  }
  return problems;
}"""
)

# The article's prose (paragraphs, list items, table cells, captions, headings, Markdown
# outputs) grouped by block, without code: code cells' input, code blocks, math, and the
# documentation of Python objects. Also the bibliography's labels on this page.
JS_PROSE = (
    "() => {"
    + JS_DESCRIBE
    + r"""
  const root = articleRoot();
  const skip = 'script, style, noscript, template, mjx-container, span.math, div.math, .headerlink, button.copybtn, '
    + 'div.cell_input, div.highlight, pre, dl.py, table.autosummary, div.citation, span.label, '
    + 'footer, nav, header';
  const block = 'p, li, dt, dd, td, th, h1, h2, h3, h4, h5, h6, figcaption, caption, summary, div';
  const blocks = new Map();
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) {
    const t = walker.currentNode;
    const p = t.parentElement;
    if (!p || p.closest(skip)) continue;
    const b = p.closest(block) || root;
    blocks.set(b, (blocks.get(b) || '') + t.data);
  }
  const labels = [...document.querySelectorAll('div.citation span.label, div[role="doc-biblioentry"] span.label')]
    .map(l => l.textContent.replace(/[\[\]]/g, '').trim());
  const rootUrl = new URL(document.documentElement.dataset.content_root || './', location.href).href;
  return {
    blocks: [...blocks].map(([b, text]) => ({text: text.replace(/\s+/g, ' '), where: describe(b) + where(b)})),
    labels, rootUrl,
  };
}"""
)

JS_LINKS = (
    "() => {"
    + JS_DESCRIBE
    + r"""
  return [...document.querySelectorAll('a[href]')].map(a => ({
    href: a.getAttribute('href'), url: a.href, text: snippet(a, 40), element: describe(a) + where(a),
  }));
}"""
)

# --------------------------------------------------------------------------- checks

# (label, pattern, applies inside the documentation of a Python object too)
TEXT_PATTERNS = [
    ("Traceback", re.compile(r"Traceback"), False),
    ("Warning:", re.compile(r"\bWarning:"), False),
    ("a Python warning", re.compile(r"\b[A-Z][A-Za-z]*Warning\b"), False),  # UserWarning, RuntimeWarning, ...
    ("noqa", re.compile(r"\bnoqa\b", re.IGNORECASE), True),
]


def _clean(problems: list[str]) -> list[str]:
    """No lone surrogates (pytest-xdist cannot send them between processes)."""
    return [p.encode("utf-8", "replace").decode("utf-8") for p in problems]


def check_horizontal_scroll(page) -> list[str]:
    return _clean(page.evaluate(JS_OVERFLOW, OVERFLOW_TOLERANCE_PX))


def check_figures(page) -> list[str]:
    return _clean(page.evaluate(JS_FIGURES))


def check_text(page) -> list[str]:
    patterns = [[label, p.pattern, "i" if p.flags & re.IGNORECASE else "", docs] for label, p, docs in TEXT_PATTERNS]
    return _clean(page.evaluate(JS_TEXT, patterns))


class _Anchors(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if value and (key == "id" or (key == "name" and tag == "a")):
                self.ids.add(value)


_TARGETS: dict[str, tuple[str | None, set[str] | None]] = {}  # url -> (error, ids or None if not HTML)


def _fetch(url: str) -> tuple[str | None, set[str] | None]:
    if url not in _TARGETS:
        error, ids = None, None
        try:
            with urllib.request.urlopen(url, timeout=30) as resp:
                body = resp.read()
                if resp.status != 200:
                    error = f"HTTP {resp.status}"
                elif "html" in resp.headers.get("Content-Type", ""):
                    text = body.decode("utf-8", errors="replace")
                    if urlsplit(url).path.endswith("/") and "<title>Directory listing for" in text:
                        error = "a directory without index.html"
                    else:
                        parser = _Anchors()
                        parser.feed(text)
                        ids = parser.ids
        except urllib.error.HTTPError as exc:
            error = f"HTTP {exc.code}"
        except (urllib.error.URLError, OSError) as exc:
            error = f"not fetched ({exc})"
        _TARGETS[url] = (error, ids)
    return _TARGETS[url]


def check_links(page) -> list[str]:
    origin = urlsplit(page.url)
    problems: dict[str, int] = {}
    for link in page.evaluate(JS_LINKS):
        parts = urlsplit(link["url"])
        if (parts.scheme, parts.netloc) != (origin.scheme, origin.netloc):
            continue  # another host (not followed: the book is offline), mailto:, javascript:, ...
        target, fragment = urldefrag(link["url"])
        error, ids = _fetch(target)
        if error is None and fragment and ids is not None:
            name = unquote(fragment)
            if name not in ids and name.lower() != "top":
                error = f"no element with id {name!r} on {urlsplit(target).path}"
        if error:
            msg = f'broken link {link["href"]!r} "{link["text"]}" in {link["element"]}: {error}'
            problems[msg] = problems.get(msg, 0) + 1
    return _clean([m if n == 1 else f"{m} [{n} links]" for m, n in problems.items()])


# Names of the code in the prose: the reader of a chapter should meet the quantities, not the
# functions, files and tests that compute them.
CODE_IN_PROSE = [
    ("a name of auvlib", re.compile(r"\bauvlib\.[A-Za-z_]")),
    ("a path in tests/", re.compile(r"\btests/")),
    ("a code identifier", re.compile(r"(?<![\w./-])[a-z][a-z0-9]*(?:_[a-z0-9]+)+(?![\w/-])")),
    # "M_q", "z_G", "M_{\delta_s}": a symbol whose subscript was typed, not typeset
    ("a raw subscript", re.compile(r"(?<![\w\\./-])[A-Za-z]{1,2}_(?:\{|[A-Za-z0-9])")),
]
#: Identifiers with an underscore that the prose of a page may show: the page Reproduce this
#: study names the chapters' parameters as papermill takes them.
ALLOWED_IDENTIFIERS: dict[str, frozenset[str]] = {"book/reproduce.html": frozenset({"fin_limit_deg"})}
# "Surname 2011", "Surname & Other 2011", "A, B & C (1997)", "Surname et al. (2011)": a citation
# in words, keyed by its first surname and its year
CITATION = re.compile(
    r"\b([A-Z][a-z]+)(?:,\s+[A-Z][a-z]+)*(?:,?\s+(?:&|and)\s+[A-Z][a-z]+|\s+et\s+al\.)?,?\s+\(?"
    r"((?:19|20)\d\d)[a-z]?\b"
)
# capitalised words before a year that are not authors ("In 2013", "Table 2011")
NOT_AUTHORS = frozenset({"In", "Since", "By", "From", "Until", "Before", "After", "Table", "Section", "Copyright"})
# Pages that are not prose: the API reference (about the code's names, the appendix) and the
# index pages Sphinx generates from it
NOT_PROSE = re.compile(r"/api/|/(genindex|py-modindex|search)\.html$")
LABEL = re.compile(r"^([A-Z][a-z]+)\b.*?((?:19|20)\d\d)[a-z]?$")
_BIBLIOGRAPHY = "book/references.html"
_LABELS: dict[str, set[tuple[str, str]]] = {}  # references page URL -> (surname, year) labels


def _context(text: str, m) -> str:
    return text[max(0, m.start() - 40) : m.end() + 40].strip()


def _prose(page) -> dict:
    return page.evaluate(JS_PROSE)


def check_prose(page) -> list[str]:
    if NOT_PROSE.search(urlsplit(page.url).path):
        return []
    path = urlsplit(page.url).path
    allowed = set().union(*(names for suffix, names in ALLOWED_IDENTIFIERS.items() if path.endswith(suffix)))
    problems = []
    for b in _prose(page)["blocks"]:
        for label, pattern in CODE_IN_PROSE:
            for m in pattern.finditer(b["text"]):
                if m.group(0) in allowed:
                    continue
                problems.append(f"{label} in prose {m.group(0)!r} in {b['where']}: ...{_context(b['text'], m)}...")
    return _clean(problems)


def _bibliography_labels(url: str) -> set[tuple[str, str]]:
    if url not in _LABELS:
        labels: set[tuple[str, str]] = set()
        try:
            with urllib.request.urlopen(url, timeout=30) as resp:
                text = resp.read().decode("utf-8", errors="replace")
        except (urllib.error.URLError, OSError):
            text = ""
        for raw in re.findall(r'<span class="label"><span class="fn-bracket">\[</span>(.*?)<span', text):
            m = LABEL.match(html.unescape(re.sub(r"<[^>]+>", "", raw)).strip())
            if m:
                labels.add(m.groups())
        _LABELS[url] = labels
    return _LABELS[url]


def check_citations(page) -> list[str]:
    if NOT_PROSE.search(urlsplit(page.url).path):
        return []
    prose = _prose(page)
    labels = {m.groups() for m in map(LABEL.match, prose["labels"]) if m}
    labels |= _bibliography_labels(urljoin(prose["rootUrl"], _BIBLIOGRAPHY))
    problems = []
    for b in prose["blocks"]:
        for m in CITATION.finditer(b["text"]):
            if m.group(1) not in NOT_AUTHORS and m.groups() not in labels:
                problems.append(
                    f"citation {m.group(0)!r} not in the bibliography in {b['where']}: ...{_context(b['text'], m)}..."
                )
    return _clean(problems)


CHECKS = {
    "horizontal scroll": check_horizontal_scroll,
    "figures": check_figures,
    "text": check_text,
    "links": check_links,
    "prose": check_prose,
    "citations": check_citations,
}


def prepare(page) -> None:
    """Open collapsed cells (``<details>``) and wait for the web fonts: the layout to check."""
    page.evaluate(JS_OPEN_DETAILS)


def content_problems(page) -> list[str]:
    """All the checks above, on the page as loaded (call after MathJax has typeset)."""
    prepare(page)
    problems = []
    for check in CHECKS.values():
        problems += check(page)
    return problems


def format_problems(page_path: str, problems: list[str]) -> str:
    return f"{page_path}:\n  " + "\n  ".join(_clean(problems))
