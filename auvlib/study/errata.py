"""Evidence for the paper's errata, computed from ``data/`` (modelling and reproduction chapters).

Two errata are numeric and their evidence is computed here from the values the paper
prints (``data/model.json``, ``data/table1.csv``): Table 1's fin moment M_δs against
eq. 7's B (:func:`erratum_fin_moment`) and eq. 7's A(2,3) against eq. 11's speed
(:func:`erratum_speed`). :func:`errata_table` lists every erratum in one form.
"""

from __future__ import annotations

from ..base.params import design_speed, model_data, symbols_as_math, table1_params, table1_rows


def erratum_fin_moment() -> dict:
    r"""Table 1's M_δs = −3.46 versus eq. 7's B = −4.16.

    Eq. 6 gives the fin entry of B as :math:`B_1 = M_{\delta s}/(I_{yy} - M_{\dot q})`.
    With Table 1 as printed that is −0.415, while eq. 7 prints −4.16: the two differ by
    a factor of ten, a decimal slip in one of them. The study uses eq. 7's value (as do
    eq. 9 and the paper's designs).

    Returns
    -------
    dict
        ``Mdelta_printed`` (Table 1's M_δs), ``B_from_table1`` (B_1 from Table 1, 1/s²),
        ``B_eq7`` (eq. 7's B_1), ``Mdelta_implied_by_eq7`` (the M_δs that eq. 7 implies,
        N m/rad), ``ratio`` (implied / printed, about ten) and ``Mdelta_used`` (the
        corrected value the study uses).

    Examples
    --------
    >>> from auvlib.study import erratum_fin_moment
    >>> e = erratum_fin_moment()
    >>> e["Mdelta_printed"], e["B_eq7"]
    (-3.46, -4.16)
    >>> (
    ...     round(e["B_from_table1"], 3),
    ...     round(e["Mdelta_implied_by_eq7"], 1),
    ...     round(e["ratio"], 1),
    ... )
    (-0.415, -34.7, 10.0)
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
    """Eq. 7 prints A(2,3) = −1.54, i.e. U = 1.54 m/s, while eq. 11 uses U = 1 m/s.

    In eq. 6 the entry A(2,3) is −U, so the numeric A of eq. 7 belongs to another speed
    than the transfer function of eq. 11 that the paper designs with.

    Returns
    -------
    dict
        ``A23_eq7`` (eq. 7's entry), ``U_implied_by_eq7`` (m/s) and ``U_eq11`` (the design
        speed, m/s).

    Examples
    --------
    >>> from auvlib.study import erratum_speed
    >>> erratum_speed()
    {'A23_eq7': -1.54, 'U_implied_by_eq7': 1.54, 'U_eq11': 1.0}
    """
    a23 = float(model_data()["eq7_printed"]["A"][1][2])
    return {"A23_eq7": a23, "U_implied_by_eq7": -a23, "U_eq11": design_speed()}


def erratum_duplicate_labels() -> dict:
    """Table 1 labels two different rows "M_q"; the first is the added inertia M_q̇.

    Returns
    -------
    dict
        ``duplicated_labels`` (the labels printed more than once) and ``rows`` (symbol,
        value, units, description of each row carrying one of them).

    Examples
    --------
    >>> from auvlib.study import erratum_duplicate_labels
    >>> dup = erratum_duplicate_labels()
    >>> dup["duplicated_labels"], [r[0] for r in dup["rows"]]
    (['M_q'], ['Mqdot', 'Mq'])
    """
    labels = [r["paper_label"] for r in table1_rows()]
    dups = sorted({x for x in labels if labels.count(x) > 1})
    rows = [r for r in table1_rows() if r["paper_label"] in dups]
    return {"duplicated_labels": dups, "rows": [(r["symbol"], r["value"], r["units"], r["description"]) for r in rows]}


def erratum_eq7_vs_table1() -> dict:
    """Eq. 7's first row against Table 1 (rounding only).

    Returns
    -------
    dict
        ``A11_eq7``, ``A13_eq7`` (as printed) and ``A11_table1`` = M_q/(I_yy − M_q̇),
        ``A13_table1`` = M_θ/(I_yy − M_q̇) (from Table 1, eq. 6).
    """
    p = table1_params()
    A = model_data()["eq7_printed"]["A"]
    return {
        "A11_eq7": A[0][0],
        "A11_table1": p.Mq / p.inertia,
        "A13_eq7": A[0][2],
        "A13_table1": p.Mtheta / p.inertia,
    }


def errata_table():
    r"""All errata of the paper in one form: where, what is printed, what it should read, evidence.

    The numeric evidence is computed from ``data/`` by :func:`erratum_fin_moment`,
    :func:`erratum_speed` and the checks of Table 1's labels and of eq. 7's first row; the
    wording slips (velocity vector, eq. 13, names) are stated with their reason.

    Returns
    -------
    pandas.DataFrame
        Columns ``No.``, ``Where``, ``Printed``, ``Should read``, ``Evidence``; one row per
        erratum, in the paper's order of discovery (Table 1 and eq. 7 first). The cells
        hold Markdown with ``$...$`` math.

    Examples
    --------
    >>> from auvlib.study import errata_table
    >>> t = errata_table()
    >>> t.shape
    (10, 5)
    >>> t["Where"].tolist()[:4]
    ['Table 1', 'Eq. 7', 'Table 1', 'Eq. 7, first row']
    >>> t.loc[0, "Should read"]
    '$M_{\\delta_s} = -34.65$'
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
            f"two rows labelled “{symbols_as_math(dup['duplicated_labels'][0])}”",
            "$M_{\\dot q}$ (added inertia) and $M_q$ (damping)",
            "; ".join(
                f"{symbols_as_math(r[3])}: {r[1].replace('-', '−')} {r[2].replace('^2', '²')}" for r in dup["rows"]
            )
            + ".",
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
            "$e^T e$ inside the integral, over the whole real line",
            "$z^T z$, over $t \\ge 0$",
            "Eq. 13 defines the 2-norm of the output signal $z$ of eq. 12; $e$ is not that signal, "
            "and the output of a causal system starting at rest is zero before $t = 0$.",
        ),
        (
            "Section 2",
            "“In equation (4) $I_{yy}$ is …”",
            "equation (5)",
            "$M_\\theta$, $M_q$ and $M_{\\dot q}$, which the sentence explains, appear in eq. 5; eq. 4 is "
            "the six-degree-of-freedom model, which has none of them.",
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
