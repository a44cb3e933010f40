"""Evidence for the paper's errata, computed from ``data/`` (modelling and reproduction chapters)."""

from __future__ import annotations

from ..base.params import design_speed, model_data, table1_params, table1_rows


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


def errata_table():
    """All errata of the paper in one form: where, what is printed, what it should read, evidence.

    The numeric evidence is computed from ``data/`` by the functions above; the
    wording slips (velocity vector, eq. 13, names) are stated with their reason.

    Returns
    -------
    pandas.DataFrame
        Columns ``No.``, ``Where``, ``Printed``, ``Should read``, ``Evidence``.
    """
    import pandas as pd

    from ..base.digits import shown

    fin, speed, dup, rnd = erratum_fin_moment(), erratum_speed(), erratum_duplicate_labels(), erratum_eq7_vs_table1()
    rows = [
        (
            "Table 1",
            f"$M_{{\\delta_s}} = {fin['Mdelta_printed']:g}$",
            f"$M_{{\\delta_s}} = {shown(fin['Mdelta_implied_by_eq7'])}$",
            "Table 1 gives $B_1 = M_{\\delta_s}/(I_{yy} - M_{\\dot q}) = "
            f"{shown(fin['B_from_table1'])}$; eq. 7 prints "
            f"$B_1 = {fin['B_eq7']:g}$, which needs ×{shown(fin['ratio'])}. The study uses eq. 7's value "
            "(see the chapter Beyond the paper for what a REMUS 100 gives).",
        ),
        (
            "Eq. 7",
            f"$A_{{23}} = {speed['A23_eq7']:g}$",
            f"$A_{{23}} = -U = {-speed['U_eq11']:g}$",
            f"$A_{{23}} = -U$, so eq. 7 is at $U = {speed['U_implied_by_eq7']:g}$ m/s; eq. 11 and the "
            f"design use $U = {speed['U_eq11']:g}$ m/s.",
        ),
        (
            "Table 1",
            f"two rows labelled “{dup['duplicated_labels'][0]}”",
            "$M_{\\dot q}$ (added inertia) and $M_q$ (damping)",
            "; ".join(f"{r[3]}: {r[1]} {r[2].replace('^2', '²')}" for r in dup["rows"]) + ".",
        ),
        (
            "Eq. 7, first row",
            f"$A_{{11}} = {rnd['A11_eq7']:g}$, $A_{{13}} = {rnd['A13_eq7']:g}$",
            f"${shown(rnd['A11_table1'])}$, ${shown(rnd['A13_table1'])}$",
            "Rounding of Table 1's ratios; harmless.",
        ),
        (
            "Section 2",
            "velocity vector $[u\\,v\\,w\\,\\dot p\\,\\dot q\\,\\dot r]$",
            "$[u\\,v\\,w\\,p\\,q\\,r]$",
            "Body rates, not their derivatives, make up the velocity vector.",
        ),
        (
            "Eq. 13",
            "$e^T e$ inside the integral",
            "$\\mathrm{tr}\\, g(t)^T g(t)$ of the impulse response",
            "Eq. 13 defines the H2 norm of a system, not of a signal.",
        ),
        (
            "Section 4",
            "“full information” problem",
            "output-feedback problem",
            "The controller sees only the measured error, not the plant state and disturbance.",
        ),
        (
            "Section 4",
            "“transverse sensitivity”",
            "complementary sensitivity $T$",
            "$T = GK/(1 + GK)$, with $S + T = 1$.",
        ),
        (
            "Section 6",
            "“the optimal value of γ”",
            "the γ at which the iteration stopped",
            "It lies above the optimum $\\gamma_{\\mathrm{opt}}$ (first row of the report).",
        ),
    ]
    return pd.DataFrame(
        [(i + 1, *r) for i, r in enumerate(rows)],
        columns=["No.", "Where", "Printed", "Should read", "Evidence"],
    )
