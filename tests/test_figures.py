"""The figures a reader sees (auvlib.book.figures): axes, limit lines, legends, zoom panels, size and sharpness.

Small inputs: a lead controller on the exact plant (fin peak 57°, within ten times the
25° limit: linear fin axis) and the paper's H∞ design (tens of thousands of degrees:
symmetric-log fin axis).  Every check is in display coordinates after a draw.
"""

from __future__ import annotations

import base64
import struct

import control as ct
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from auvlib.base.model import depth_plane_ss  # noqa: E402
from auvlib.book import (
    figures,  # noqa: E402
    mixed_figures,
    mu_figures,
    theory_figures,
    uncertain_figures,
    vehicle_figures,
)
from auvlib.control import analysis  # noqa: E402
from auvlib.control.simulate import simulate_loop  # noqa: E402
from auvlib.uncertain import (
    mu,  # noqa: E402
)
from auvlib.uncertain.uncertainty import sample_factors, vertex_factors  # noqa: E402
from auvlib.vehicle import depth_run

#: Width (CSS px) of a cell output in the book's content column at a 1280-px viewport.
CONTENT_PX = 688
LIMIT_DEG = 25.0


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def lead():
    return ct.ss(ct.tf([0.2, 0.06], [0.2, 1.0]))


@pytest.fixture(scope="module")
def lead_step(lead):
    return analysis.closed_loop_step(lead, depth_plane_ss(), n=601)


@pytest.fixture(scope="module")
def paper_step(hinf):
    return analysis.closed_loop_step(hinf.K, depth_plane_ss(), n=601)


@pytest.fixture(scope="module")
def limited_step(hinf):
    return simulate_loop(hinf.K, fin_limit=np.radians(LIMIT_DEG), dt=2e-3)


# ----------------------------------------------------------------------------- helpers


def _all_legends(fig):
    legends = list(fig.legends)
    for sf in fig.subfigs:
        legends += _all_legends(sf)
    for ax in fig.axes:
        if ax.get_legend() is not None:
            legends.append(ax.get_legend())
    return legends


def _line_points(line: Line2D, ax, per_segment: int = 20) -> np.ndarray:
    """Display coordinates of the drawn line, densified along each segment, clipped to the axes."""
    xy = np.asarray(line.get_transform().transform(np.asarray(line.get_xydata(), float)), float)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) == 0:
        return xy
    if line.get_linestyle() not in ("None", "", " ") and len(xy) > 1:
        f = np.linspace(0.0, 1.0, per_segment, endpoint=False)
        seg = xy[:-1, None, :] + f[None, :, None] * (xy[1:, None, :] - xy[:-1, None, :])
        xy = np.vstack([seg.reshape(-1, 2), xy[-1:]])
    box = ax.get_window_extent()
    inside = (xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1) & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1)
    return xy[inside]


def legend_overlaps(fig) -> list[str]:
    """Labels of the lines that have a drawn point inside some legend's box (display coordinates)."""
    if not hasattr(fig.canvas, "get_renderer"):  # a closed figure: attach an Agg canvas again
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [leg.get_window_extent(renderer) for leg in _all_legends(fig)]
    hits = []
    for ax in fig.axes:
        for line in ax.get_lines():
            if not line.get_visible():
                continue
            pts = _line_points(line, ax)
            for b in boxes:
                x, y = pts[:, 0], pts[:, 1]
                if len(pts) and np.any((x > b.x0) & (x < b.x1) & (y > b.y0) & (y < b.y1)):
                    hits.append(str(line.get_label()))
    return hits


def _limit_lines(ax, limit=LIMIT_DEG):
    """Horizontal lines of ``ax`` at ±limit (axhline: two points at the same y)."""
    ys = []
    for line in ax.get_lines():
        y = np.asarray(line.get_ydata(), float)
        if y.size == 2 and y[0] == y[1]:
            ys.append(float(y[0]))
    return sorted(y for y in ys if np.isclose(abs(y), limit))


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def _fin_axes(fig):
    return [ax for ax in fig.axes if ax.get_ylabel().startswith("fin angle") or _limit_lines(ax)]


# ----------------------------------------------------------------------------- figure factories


@pytest.fixture(scope="module")
def factors():
    return sample_factors(3, seed=1), vertex_factors()[:2]


def _figures(lead, lead_step, paper_step, limited_step, factors, hinf):
    samples, vertices = factors
    return {
        "closed_loop_step_figure (symlog fin)": figures.closed_loop_step_figure(
            {"paper's H∞": paper_step, "lead": lead_step}, "Fig. 4 — nominal plant, H∞ controller"
        ),
        "closed_loop_step_figure (fin limited)": figures.closed_loop_step_figure(
            {"H∞, fin limited": limited_step}, "limited", fin_limit=np.radians(LIMIT_DEG)
        ),
        "mixed_step_figure": mixed_figures.mixed_step_figure(
            {"lead": lead_step, "H∞": paper_step}, claimed=1.5, title="Fig. 10", suptitle="mixed"
        ),
        "uncertain_closed_loop_steps": uncertain_figures.uncertain_closed_loop_steps(lead, samples, vertices),
        "sensitivity_magnitudes": uncertain_figures.sensitivity_magnitudes(
            lead, samples, vertices, worst=list(vertices[0]), mark=100.0, title="Fig. 7"
        ),
        "singular_value_plot": theory_figures.singular_value_plot(_loops(lead)),
        "disturbance_figure": vehicle_figures.disturbance_figure({"lead": lead_step}),
    }


def _loops(K):
    from auvlib.base.model import depth_plant
    from auvlib.control.loops import loop_functions

    L = loop_functions(depth_plant(), K)
    return {"σ(S)": L.S, "σ(T)": L.T}


@pytest.fixture(scope="module")
def all_figures(lead, lead_step, paper_step, limited_step, factors, hinf):
    figs = _figures(lead, lead_step, paper_step, limited_step, factors, hinf)
    yield figs
    for fig in figs.values():
        plt.close(fig)


@pytest.fixture(scope="module")
def mu_paper(hinf):
    grid = np.concatenate([[0.0], np.logspace(-8.0, 5.0, 261)])
    return {"H∞": mu.mu_analysis(hinf.K, omega=grid)}


# ----------------------------------------------------------------------------- fin axes


def test_fin_axis_linear_within_ten_times_the_limit(lead_step):
    assert np.degrees(np.max(np.abs(lead_step["u"]))) < figures.SYMLOG_ABOVE * LIMIT_DEG
    assert np.degrees(np.max(np.abs(lead_step["u"]))) > LIMIT_DEG  # the limit line is crossed by data
    fig = figures.closed_loop_step_figure({"lead": lead_step}, "step")
    fins = _fin_axes(fig)
    assert len(fins) == 2
    for ax in fins:
        assert ax.get_yscale() == "linear"
        assert _limit_lines(ax) == [-LIMIT_DEG, LIMIT_DEG]
        lo, hi = ax.get_ylim()
        assert lo < -LIMIT_DEG and hi > LIMIT_DEG


def test_fin_axis_symlog_only_for_huge_commands(paper_step):
    peak = np.degrees(np.max(np.abs(paper_step["u"])))
    assert peak > figures.SYMLOG_ABOVE * LIMIT_DEG
    fig = figures.closed_loop_step_figure({"H∞": paper_step}, "Fig. 4")
    for ax in _fin_axes(fig):
        assert ax.get_yscale() == "symlog"
        assert ax.yaxis.get_transform().linthresh == pytest.approx(LIMIT_DEG)
        ticks = [t for t in ax.get_yticks() if ax.get_ylim()[0] <= t <= ax.get_ylim()[1]]
        assert LIMIT_DEG in ticks and -LIMIT_DEG in ticks and 0.0 in ticks
        assert len(ticks) <= 9  # readable: few decades labelled
        assert _limit_lines(ax) == [-LIMIT_DEG, LIMIT_DEG]
        lo, hi = ax.get_ylim()
        assert hi >= np.degrees(np.max(paper_step["u"]))  # the peak is in view


def test_applied_fin_limit_is_labelled(limited_step):
    fig = figures.closed_loop_step_figure({"sat": limited_step}, "sat", fin_limit=np.radians(LIMIT_DEG))
    labels = [t.get_text() for leg in _all_legends(fig) for t in leg.get_texts()]
    assert any("±25°" in s and "applied" in s and "not" not in s for s in labels)
    for ax in _fin_axes(fig):
        assert ax.get_yscale() == "linear"


def test_mixed_step_fin_axis_and_old_keyword(lead_step, paper_step):
    fig = mixed_figures.mixed_step_figure({"lead": lead_step}, claimed=1.5)
    assert all(ax.get_yscale() == "linear" for ax in _fin_axes(fig))
    fig = mixed_figures.mixed_step_figure({"lead": lead_step, "H∞": paper_step}, fin_t_max=3.0)
    assert all(ax.get_yscale() == "symlog" for ax in _fin_axes(fig))
    assert fig.axes[0].get_xlim() == pytest.approx((0.0, 3.0))


# ----------------------------------------------------------------------------- zoom panels


@pytest.mark.parametrize(
    "name", ["closed_loop_step_figure (symlog fin)", "mixed_step_figure", "uncertain_closed_loop_steps"]
)
def test_zoom_panel_is_first_five_seconds(all_figures, name):
    fig = all_figures[name]
    xlims = [tuple(np.round(ax.get_xlim(), 9)) for ax in fig.axes]
    assert (0.0, 5.0) in xlims
    assert any(hi >= 29.9 for _, hi in xlims)  # the long view beside it
    zoomed = [ax for ax in fig.axes if tuple(np.round(ax.get_xlim(), 9)) == (0.0, 5.0)]
    assert all(ax.get_xlabel() == "time (s)" or ax in fig.axes[:1] for ax in zoomed[-1:])


def test_zoom_can_be_switched_off(lead_step):
    fig = figures.closed_loop_step_figure({"lead": lead_step}, "step", zoom=None)
    assert len(fig.axes) == 2
    assert all(ax.get_xlim()[1] == pytest.approx(30.0) for ax in fig.axes)


# ----------------------------------------------------------------------------- legends


def test_overlap_check_can_fail():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="diagonal")
    ax.axhline(0.9, label="limit")
    ax.legend(loc="upper left")
    assert legend_overlaps(fig)


@pytest.fixture(scope="module")
def drawn(all_figures, mu_paper, hinf):
    """Per figure (drawn once): the lines under a legend, and the displayed width of its PNG (CSS px)."""
    figs = dict(all_figures)
    figs["mu_figure"] = mu_figures.mu_figure(mu_paper, controllers={"H∞": hinf.K})
    out = {}
    for name, fig in figs.items():
        hits = legend_overlaps(fig)  # draws the figure
        tight = fig.get_tightbbox(fig.canvas.get_renderer())
        # the inline backend's PNG: tight bounding box plus savefig.pad_inches on each side
        width_px = (tight.width + 2 * plt.rcParams["savefig.pad_inches"]) * fig.dpi
        out[name] = {"legends": len(_all_legends(fig)), "overlaps": hits, "width_px": width_px, "dpi": fig.dpi}
    return out


def test_legends_cover_no_data(drawn):
    for name, d in drawn.items():
        assert d["legends"], name
        assert d["overlaps"] == [], name


# ----------------------------------------------------------------------------- size and sharpness


def test_displayed_width_fits_the_content_column(drawn, all_figures):
    for name, d in drawn.items():
        assert d["dpi"] == figures.DISPLAY_DPI, name
        assert d["width_px"] <= CONTENT_PX, (name, d["width_px"])
    for name, fig in all_figures.items():
        assert fig.get_size_inches()[0] <= figures.FIG_WIDTH + 1e-9, name


def test_ipython_display_is_retina_with_width_metadata(all_figures):
    from IPython.core.interactiveshell import InteractiveShell

    shell = InteractiveShell.instance()
    assert figures.use_retina(shell)
    fig = all_figures["closed_loop_step_figure (symlog fin)"]
    data, md = shell.display_formatter.format(fig)
    w, h = _png_size(base64.b64decode(data["image/png"]))
    assert md["image/png"]["width"] <= CONTENT_PX
    assert abs(w - 2 * md["image/png"]["width"]) <= 1 and abs(h - 2 * md["image/png"]["height"]) <= 1
    assert plt.rcParams["savefig.dpi"] == figures.RENDER_SCALE * figures.DISPLAY_DPI


# ----------------------------------------------------------------------------- magnitudes (Figs 6-8)


@pytest.mark.parametrize("name", ["sensitivity_magnitudes", "singular_value_plot"])
def test_log_magnitude_not_db(all_figures, name):
    fig = all_figures[name]
    (ax,) = fig.axes
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert "dB" not in ax.get_ylabel()
    assert ("|S(jω)|" in ax.get_ylabel()) if name == "sensitivity_magnitudes" else ("σ(S(jω))" in ax.get_ylabel())
    curves = [ln for ln in ax.get_lines() if np.asarray(ln.get_xdata()).size > 10]
    for ln in curves:
        assert np.all(np.asarray(ln.get_ydata(), float) > 0)
    # |S(j∞)| = 1 as an absolute gain (it would be 0 in dB)
    s = next(ln for ln in curves if ln.get_label() in ("nominal", "σ(S(jω))"))
    assert np.asarray(s.get_ydata(), float)[-1] == pytest.approx(1.0, rel=0.05)
    horizontal = [float(np.asarray(ln.get_ydata())[0]) for ln in ax.get_lines() if np.asarray(ln.get_xdata()).size == 2]
    assert 1.0 in horizontal  # the unit gain is drawn


# ----------------------------------------------------------------------------- μ


def test_mu_figure_band_and_features(mu_paper, hinf):
    fig = mu_figures.mu_figure(mu_paper)
    (ax,) = fig.axes
    assert ax.get_xlim() == pytest.approx(figures.MU_BAND)
    for ln in ax.get_lines():
        x = np.asarray(ln.get_xdata(), float)
        if x.size > 2:
            assert x.min() >= figures.MU_BAND[0] and x.max() <= figures.MU_BAND[1]
    fig = mu_figures.mu_figure(mu_paper, controllers={"H∞": hinf.K}, band=(1e-1, 1e2))
    assert fig.axes[0].get_xlim() == pytest.approx((1e-1, 1e2))
    f = fig.mu_features["H∞"]
    # notches: μ = 0 where Re K(jω) = 0
    assert f["notches"]
    for wn in f["notches"]:
        Kj = complex(np.squeeze(ct.frequency_response(hinf.K, [wn]).complex))
        assert abs(Kj.real) < 1e-6 * abs(Kj)
    mu = f["mu_exact"]
    assert mu.min() < 0.05 * mu.max()
    # the exact real μ peak is a cusp (switch of the parameters at their bound) and matches the μ bound peak
    k = int(np.argmax(mu))
    assert any(abs(np.log(c["frequency"] / f["omega"][k])) < 0.02 for c in f["cusps"])
    assert mu.max() == pytest.approx(f["mu_peak"], rel=0.02)
    # the complex/real switches of the bound array are reported
    assert f["bound_switches"]


def test_vehicle_runs_figure_draws_the_limits():
    import math

    from auvlib.vehicle import remus

    class Hold:
        def reset(self, depth, pitch):
            pass

        def step(self, depth_ref, depth, pitch, pitch_rate):
            return math.radians(30.0)  # beyond the limit: clipped by the servo

    run = depth_run.simulate_depth_change(Hold(), vehicle=remus.Remus100(1.0), step=1.0, duration=3.0)
    fig = vehicle_figures.vehicle_runs_figure({"hold": run})
    axes = fig.axes
    assert len(axes) == 4
    fin_lines = [ln.get_ydata()[0] for ln in axes[2].get_lines()[1:]]
    assert sorted(fin_lines) == pytest.approx([-15.0, 15.0])
    assert axes[0].yaxis_inverted()  # depth positive down
    assert max(axes[2].get_lines()[0].get_ydata()) <= 15.0 + 1e-9
