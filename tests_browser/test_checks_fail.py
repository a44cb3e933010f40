"""The checks of ``checks.py`` catch what they are meant to catch (no built book needed).

Each test opens a deliberately broken page of ``fixtures/`` (served by http.server on
127.0.0.1, opened in headless Chromium at the 1280 px layout, exactly as the book's pages
in ``test_html_offline.py``), runs one check and asserts that it reports the expected
element; that the other checks pass on that page (a fixture breaks one thing only); and
that the same check passes on the control page ``fixtures/good.html``, which holds the
same constructs done right (short code lines, a narrow table, a small equation, a
numbered captioned figure, a "Warning" admonition, an API docstring naming a warning
class and showing a doctest's traceback, working links and fragments, a collapsed cell, a
logo in the navigation).
"""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urljoin

import pytest
from checks import CHECKS, CHROMIUM, chromium, content_problems, format_problems, new_context, prepare, serve

FIXTURES = Path(__file__).resolve().parent / "fixtures"
TIMEOUT_MS = 30_000


@pytest.fixture(scope="module")
def fixtures_url(tmp_path_factory):
    with serve(FIXTURES, tmp_path_factory.mktemp("http") / "server.log") as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    with chromium(CHROMIUM) as chromium_browser:
        yield chromium_browser


@pytest.fixture
def load(browser, fixtures_url):
    """load(name) -> the fixture page, loaded and prepared like a page of the book."""
    contexts = []

    def _load(name: str):
        context = new_context(browser)
        contexts.append(context)
        page = context.new_page()
        page.set_default_timeout(TIMEOUT_MS)
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        response = page.goto(urljoin(fixtures_url, name), wait_until="load")
        assert response is not None and response.status == 200, f"fixture {name} not served"
        prepare(page)
        assert not errors, f"JavaScript error in the fixture {name}: {errors}"
        return page

    yield _load
    for context in contexts:
        context.close()


def assert_fails(load, name: str, check: str, expected: list[str]) -> list[str]:
    """The check reports exactly one problem per pattern of ``expected`` on fixtures/<name>."""
    page = load(name)
    problems = CHECKS[check](page)
    report = format_problems(name, problems)
    assert problems, f"{name}: the {check} check passed a broken page"
    for pattern in expected:
        assert any(re.search(pattern, p) for p in problems), f"no problem matches {pattern!r} in\n{report}"
    assert len(problems) == len(expected), f"expected {len(expected)} problems:\n{report}"
    assert name in report and all(p in report for p in problems)  # the message names the page
    others = [p for other, run in CHECKS.items() if other != check for p in run(page)]
    assert not others, f"{name} should break the {check} check only:\n" + format_problems(name, others)
    good = CHECKS[check](load("good.html"))
    assert not good, "the control page fails:\n" + format_problems("good.html", good)
    return problems


@pytest.mark.parametrize("name", ["good.html", "target.html"])
def test_control_pages_pass(load, name):
    problems = content_problems(load(name))
    assert not problems, format_problems(name, problems)


def test_code_cell_scrolls(load):
    assert_fails(
        load,
        "scroll_code.html",
        "horizontal scroll",
        [
            r"^code cell scrolls horizontally: pre \(input of cell 1/1 starting "
            r"\"from auvlib import analysis, figures\", section #long-code-line\) "
            r"scrollWidth \d+ > clientWidth \d+ \(overflow-x: auto\)"
        ],
    )


def test_cell_output_scrolls(load):
    assert_fails(
        load,
        "scroll_output.html",
        "horizontal scroll",
        [
            r"^cell output \w+ horizontally: div \(output of cell 1/1 starting \"table\", section #wide-table\) "
            r"scrollWidth \d+ > clientWidth \d+.*worst-case-sensitivity-sample-1"
        ],
    )


def test_table_scrolls(load):
    assert_fails(
        load,
        "scroll_table.html",
        "horizontal scroll",
        [
            r"^table scrolls horizontally: div\.pst-scrollable-table-container \(section #public-names\) "
            r"scrollWidth \d+ > clientWidth \d+ \(overflow-x: auto\)"
        ],
    )


def test_display_math_scrolls(load):
    assert_fails(
        load,
        "scroll_math.html",
        "horizontal scroll",
        [
            r"^display math scrolls horizontally: mjx-container\.MathJax\.CtxtMenu_Attached_0 "
            r"\(section #wide-equation\) scrollWidth \d+ > clientWidth \d+ \(overflow-x: auto\)"
        ],
    )


def test_figure_without_caption(load):
    assert_fails(
        load,
        "figure_uncaptioned.html",
        "figures",
        [
            r'^figure without caption: <img src="_images/plot.svg"> \(output of cell 1/1 starting '
            r'"figures.closed_loop_step_figure\(step\)", section #uncaptioned-figures\) is not in a <figure>',
            r'^figure without caption: <img src="_images/plot.svg"> \(section #uncaptioned-figures\) '
            r"in figure#id1.align-default has an empty <figcaption>",
        ],
    )


def test_figure_without_number(load):
    assert_fails(
        load,
        "figure_unnumbered.html",
        "figures",
        [
            r'^figure caption without number: <img src="_images/plot.svg"> \(output of cell 1/1 .*\) in '
            r'figure#fig-step.align-default: no span.caption-number "Fig. N" in <figcaption> "Nominal closed-loop'
        ],
    )


def test_traceback_visible(load):
    assert_fails(
        load,
        "traceback.html",
        "text",
        [
            r"^Traceback visible in pre \(output of cell 1/1 starting \"robust.mu_analysis\(K\)\", section #traceback\)"
            r": \.\.\..*LinAlgError Traceback \(most recent call last\)"
        ],
    )


def test_warning_visible(load):
    assert_fails(
        load,
        "warning.html",
        "text",
        [
            r"^Warning: visible in pre \(output of cell 1/1 starting \"print\(report\)\", section #printed-warning\)"
            r": \.\.\.Warning: the Riccati solution"
        ],
    )


def test_python_warning_visible(load):
    # in a collapsed (hide-output) cell: one click shows it, so it counts
    assert_fails(
        load,
        "python_warning.html",
        "text",
        [
            r"^a Python warning visible in pre \(output of cell 1/1 starting \"analysis.sensitivity_peak\(L\)\", "
            r"section #python-warning\): .*analysis.py:88: RuntimeWarning: divide by zero"
        ],
    )


def test_noqa_visible(load):
    assert_fails(
        load,
        "noqa.html",
        "text",
        [
            r"^noqa visible in pre \(input of cell 1/1 starting \"from auvlib import analysis, figures  # noqa: F401\""
            r", section #lint-comment\): .*# noqa: F401"
        ],
    )


def test_link_to_missing_page(load):
    assert_fails(
        load,
        "link_missing.html",
        "links",
        [
            r"^broken link 'modelling.html' \"the model chapter\" in a.reference.internal \(section #broken-link\)"
            r": HTTP 404$"
        ],
    )


def test_link_to_missing_fragment(load):
    assert_fails(
        load,
        "link_fragment.html",
        "links",
        [
            r"^broken link 'target.html#no-such-section' \"a section\" in a.reference.internal "
            r"\(section #broken-fragment\): no element with id 'no-such-section' on /target.html$",
            r"^broken link '#the-loop' \"loop\" in a.reference.internal \(section #broken-fragment\): "
            r"no element with id 'the-loop' on /link_fragment.html$",
        ],
    )


def test_code_names_in_prose(load):
    # the same names in the code cell, typeset math, the hyphenated words and the file name pass
    assert_fails(
        load,
        "prose_code.html",
        "prose",
        [
            r"^a code identifier in prose 'fin_limit_deg' in p \(section #code-in-prose\): "
            r"\.\.\.The limit is set by fin_limit_deg in the design",
            r"^a name of auvlib in prose 'auvlib\.c' in p \(section #code-in-prose\): "
            r"\.\.\.The design comes from auvlib\.control\.hinf_design",
            r"^a path in tests/ in prose 'tests/' in p \(section #code-in-prose\): "
            r"\.\.\.Its runs are checked in tests/test_autopilot\.py",
            r"^a raw subscript in prose 'M_d' in p \(section #code-in-prose\): \.\.\.The trim moment M_d acts",
        ],
    )


def test_citation_missing_from_the_bibliography(load):
    # Prestero 2001, Fossen (2011) and Scherer, Gahinet & Chilali (1997) are in the page's
    # bibliography; "In 2013" is not a citation
    assert_fails(
        load,
        "citation_missing.html",
        "citations",
        [r"^citation 'Smith & Jones 1999' not in the bibliography in p \(section #citations\): .*of Smith"],
    )
