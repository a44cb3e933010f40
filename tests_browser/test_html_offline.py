"""Open every page of the built book in headless Debian Chromium and check it works offline.

Run after `make book` (``make browser`` / ``make test`` do both)::

    .venv/bin/pytest tests_browser

The book in ``_build/html`` (or ``$BOOK_HTML_DIR``; ``$BOOK_PAGES`` limits the check to a
comma-separated list of pages) is served by ``python -m http.server``
on 127.0.0.1 and a random free port. Every request a page makes is recorded; requests to
any other host are blocked (never sent) and reported. For every ``.html`` page:

* no request goes to a host other than 127.0.0.1;
* no request fails and no response has status >= 400;
* no uncaught JavaScript error;
* every ``<img>`` has loaded (``naturalWidth > 0``);
* on pages with math, MathJax has rendered every ``.math`` element into an
  ``mjx-container`` without ``mjx-merror``, and no raw TeX (``$$``, ``\\begin{``,
  ``\\(``, ``\\[`` or ``$...\\cmd...$``) is visible in ``document.body.innerText``
  (code blocks excluded);
* at a 1280 px wide viewport (the desktop sphinx-book-theme layout), the checks of
  ``checks.py`` on the same page load: no code cell, cell output or display equation
  scrolls horizontally; every image of the article is a numbered, captioned figure
  ("Fig. N" in its ``<figcaption>``); no "Traceback", "Warning:", ``...Warning`` or
  ``noqa`` is visible (code included); every internal link and ``#fragment`` resolves.

Chromium is the Debian package (/usr/bin/chromium or $CHROMIUM); ``playwright install``
is never used.
"""

from __future__ import annotations

import os
import re
import time
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import pytest
from checks import CHROMIUM, chromium, content_problems, format_problems, new_context, serve

ROOT = Path(__file__).resolve().parents[1]
HTML_DIR = Path(os.environ.get("BOOK_HTML_DIR", ROOT / "_build" / "html")).resolve()
LOCAL_HOSTS = {"127.0.0.1"}
NETWORK_SCHEMES = {"http", "https", "ws", "wss", "ftp"}
TIMEOUT_MS = 60_000

META_REFRESH = re.compile(
    r"""<meta[^>]+http-equiv=["']?refresh["']?[^>]*content=["']?\s*\d+\s*;\s*url=([^"'>]+)""",
    re.IGNORECASE,
)
RAW_TEX = [
    ("$$", re.compile(r"\$\$")),
    ("\\begin{", re.compile(r"\\begin\{")),
    ("\\( or \\[", re.compile(r"\\[(\[]")),
    ("$...\\cmd...$", re.compile(r"\$[^$\n]{0,200}\\[A-Za-z]+[^$\n]{0,200}\$")),
    # the book's prose has no currency: any visible dollar is a math delimiter MathJax did not consume
    # (e.g. display math inside a list item)
    ("a stray $", re.compile(r"\$")),
]

JS_VISIBLE_TEXT = """() => {
  const hidden = [...document.querySelectorAll('pre, code, .highlight, script, style')];
  const saved = hidden.map(e => e.style.display);
  hidden.forEach(e => { e.style.display = 'none'; });
  const text = document.body ? document.body.innerText : '';
  hidden.forEach((e, i) => { e.style.display = saved[i]; });
  return text;
}"""

JS_IMAGES = """async () => {
  const imgs = [...document.images];
  imgs.forEach(i => { i.loading = 'eager'; });
  await Promise.all(imgs.map(i => i.complete ? null : new Promise(done => {
    i.addEventListener('load', done, {once: true});
    i.addEventListener('error', done, {once: true});
    setTimeout(done, 15000);
  })));
  return imgs.map(i => ({src: i.getAttribute('src'), url: i.currentSrc || i.src,
                         complete: i.complete, width: i.naturalWidth}));
}"""

JS_MATH = """() => {
  const math = [...document.querySelectorAll('.math')];
  return {
    math: math.length,
    unrendered: math.filter(e => !e.querySelector('mjx-container'))
                    .map(e => e.textContent.trim().slice(0, 80)),
    containers: document.querySelectorAll('mjx-container').length,
    errors: [...document.querySelectorAll('mjx-merror')]
                .map(e => (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 120)),
    mathjaxScript: !!document.querySelector('script[src*="mathjax"]'),
  };
}"""


def _pages() -> list[str]:
    if not HTML_DIR.is_dir():
        return []
    pages = []
    for path in HTML_DIR.rglob("*.html"):
        rel = path.relative_to(HTML_DIR)
        if rel.parts[0] in ("_static", "_sources", "_images"):
            continue
        pages.append(rel.as_posix())
    return sorted(pages)


PAGES = _pages()
if os.environ.get("BOOK_PAGES"):  # a comma-separated subset, e.g. the pages a re-run changed
    PAGES = [p for p in PAGES if p in os.environ["BOOK_PAGES"].split(",")]


def test_book_was_built():
    assert (HTML_DIR / "index.html").is_file(), f"{HTML_DIR}/index.html missing: run `make book`"
    assert PAGES, f"no .html pages under {HTML_DIR}"


@pytest.fixture(scope="session")
def base_url(tmp_path_factory):
    with serve(HTML_DIR, tmp_path_factory.mktemp("http") / "server.log") as url:
        yield url


@pytest.fixture(scope="session")
def browser():
    with chromium(CHROMIUM) as chromium_browser:
        yield chromium_browser


class PageRecorder:
    """Blocks and records off-host requests; records failures of the others."""

    def __init__(self, context, page):
        self.requests: list[str] = []
        self.external: list[str] = []
        self.failed: list[str] = []
        self.bad_status: list[str] = []
        self.js_errors: list[str] = []
        self.pending: dict = {}  # request -> url, from "request" to "requestfinished"/"requestfailed"
        self.last_activity = time.monotonic()
        context.route("**/*", self._route)
        page.on("request", self._started)
        page.on("requestfinished", self._done)
        page.on("requestfailed", self._failed)
        page.on("response", self._response)
        page.on("pageerror", lambda e: self.js_errors.append(str(e)))
        page.on("websocket", lambda ws: self._check_url(ws.url))

    def _check_url(self, url: str) -> bool:
        parts = urlsplit(url)
        if parts.scheme in NETWORK_SCHEMES and parts.hostname not in LOCAL_HOSTS:
            self.external.append(url)
            return False
        return True

    def _route(self, route, request):
        if self._check_url(request.url):
            route.continue_()
        else:
            route.abort("blockedbyclient")

    def _started(self, request):
        self.requests.append(request.url)
        self.pending[request] = request.url
        self.last_activity = time.monotonic()

    def _done(self, request):
        self.pending.pop(request, None)
        self.last_activity = time.monotonic()

    def wait_settled(self, page, quiet_s: float = 0.5, timeout_s: float = TIMEOUT_MS / 1000) -> list[str]:
        """Wait until no request of the page has been open for ``quiet_s``; return what is still open.

        Playwright's ``networkidle`` does the same inside the browser, but when it never comes
        (once, under load, on one page) it says only "Timeout"; this names the requests.
        """
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            if not self.pending and time.monotonic() - self.last_activity >= quiet_s:
                return []
            page.wait_for_timeout(100)  # lets Playwright deliver the request events
        return sorted(set(self.pending.values()))

    def _failed(self, request):
        self._done(request)
        if request.url not in self.external:
            self.failed.append(f"{request.url} ({request.failure})")

    def _response(self, response):
        if response.status >= 400:
            self.bad_status.append(f"{response.status} {response.url}")


@pytest.mark.parametrize("page_path", PAGES)
def test_page_offline(browser, base_url, page_path):
    html = (HTML_DIR / page_path).read_text(encoding="utf-8", errors="replace")
    url = urljoin(base_url, page_path)
    context = new_context(browser)
    try:
        page = context.new_page()
        page.set_default_timeout(TIMEOUT_MS)
        rec = PageRecorder(context, page)

        page.goto(url, wait_until="load")
        refresh = META_REFRESH.search(html)
        if refresh:  # e.g. Jupyter Book's index.html -> root page
            target = urljoin(url, refresh.group(1).strip())
            page.wait_for_url(target, wait_until="load")
        problems: list[str] = []
        open_requests = rec.wait_settled(page)
        if open_requests:
            problems.append(f"requests still open after {TIMEOUT_MS // 1000} s: {open_requests[:5]}")
        info = page.evaluate(JS_MATH)
        if info["math"] or info["mathjaxScript"]:
            try:
                page.wait_for_function(
                    "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                    timeout=20_000,
                )
                page.evaluate("() => MathJax.startup.promise")
            except Exception as exc:  # reported below as a problem
                problems.append(f"MathJax did not start: {exc.__class__.__name__}")
            open_requests = rec.wait_settled(page)  # the fonts and components MathJax loaded
            if open_requests:
                problems.append(f"requests still open after MathJax: {open_requests[:5]}")
            info = page.evaluate(JS_MATH)
            if info["math"] and not info["containers"]:
                problems.append(f"{info['math']} math elements but no mjx-container")
            if info["unrendered"]:
                problems.append(f"math not rendered by MathJax: {info['unrendered'][:5]}")
            if info["errors"]:
                problems.append(f"MathJax errors: {info['errors'][:5]}")

        text = page.evaluate(JS_VISIBLE_TEXT)
        for label, pattern in RAW_TEX:
            hit = pattern.search(text)
            if hit:
                ctx = text[max(0, hit.start() - 40) : hit.end() + 40].replace("\n", " ")
                problems.append(f"raw TeX {label} visible: ...{ctx}...")

        for img in page.evaluate(JS_IMAGES):
            if not img["complete"] or img["width"] <= 0:
                problems.append(f"image not loaded: {img['src']} ({img['url']})")

        problems += content_problems(page)  # after the image and MathJax waits: final layout

        problems += [f"request to another host: {u}" for u in dict.fromkeys(rec.external)]
        problems += [f"failed request: {u}" for u in rec.failed]
        problems += [f"HTTP error: {u}" for u in rec.bad_status]
        problems += [f"JavaScript error: {e}" for e in rec.js_errors]
        assert rec.requests, "page made no request at all"
        assert not problems, format_problems(page_path, problems)
    finally:
        context.close()
