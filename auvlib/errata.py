"""Evidence for the paper's errata, computed from ``data/`` (modelling and reproduction chapters)."""

from __future__ import annotations

from .params import design_speed, model_data, table1_params, table1_rows


def erratum_fin_moment() -> dict:
    """Table 1's M_δs = −3.46 versus eq. 7's B = −4.16.

    Returns the B entry implied by the printed value, the M_δs that eq. 7
    implies, and their ratio (a factor of ten).
    """
    printed = table1_params(corrected=False)
    b_printed = float(model_data()["eq7_printed"]["B"][0][0])
    b_from_table = printed.Mdelta / printed.inertia
    implied = b_printed * printed.inertia
    return {
        "Mdelta_printed": printed.Mdelta,
        "B_from_table1": b_from_table,
        "B_eq7": b_printed,
        "Mdelta_implied_by_eq7": implied,
        "ratio": implied / printed.Mdelta,
        "Mdelta_used": table1_params().Mdelta,
    }


def erratum_speed() -> dict:
    """Eq. 7 prints A(2,3) = −1.54, i.e. U = 1.54 m/s, while eq. 11 uses U = 1 m/s."""
    a23 = float(model_data()["eq7_printed"]["A"][1][2])
    return {"A23_eq7": a23, "U_implied_by_eq7": -a23, "U_eq11": design_speed()}


def erratum_duplicate_labels() -> dict:
    """Table 1 labels two different rows "M_q"; the first is the added inertia M_q̇."""
    labels = [r["paper_label"] for r in table1_rows()]
    dups = sorted({x for x in labels if labels.count(x) > 1})
    rows = [r for r in table1_rows() if r["paper_label"] in dups]
    return {"duplicated_labels": dups, "rows": [(r["symbol"], r["value"], r["units"], r["description"]) for r in rows]}


def erratum_eq7_vs_table1() -> dict:
    """Eq. 7's first row against Table 1 (rounding only)."""
    p = table1_params()
    A = model_data()["eq7_printed"]["A"]
    return {
        "A11_eq7": A[0][0],
        "A11_table1": p.Mq / p.inertia,
        "A13_eq7": A[0][2],
        "A13_table1": p.Mtheta / p.inertia,
    }
