"""One solve of the LMIs of :func:`auvlib.control.lmi.lmi_synthesis`, and its controller.

The disturbance-feedforward (DF) pass solves the full-information LMIs as a cvxpy
problem parametrised by the plant data (compiled once per problem structure); the full
pass solves SGC97's output-feedback LMIs.  Each has its controller reconstruction; see
:mod:`auvlib.control.mixed` for the method.  Nothing here is public.
"""

from __future__ import annotations

import functools
import warnings

import control as ct
import cvxpy as cp
import numpy as np


@functools.lru_cache(maxsize=64)
def _df_problem(n, nu, nw, nzi, nzh, mode, nth, kind, use_a, has_gb, has_rho):
    """Parametrised (DPP) cvxpy problem of the DF/FI LMIs, compiled once per structure.

    Plant data enter as cvxpy Parameters, so repeated solves (re-centring
    passes, Pareto fronts, searches) skip cvxpy's canonicalisation.
    """
    par = {}

    def P(name, shape, **kw):
        par[name] = cp.Parameter(shape, name=name, **kw)
        return par[name]

    Y = cp.Variable((n, n), symmetric=True)
    M = cp.Variable((nu, n))
    A, Bu = P("A", (n, n)), P("Bu", (n, nu))
    if mode == "free":
        Fw = cp.Variable((nu, nw))
        BB = P("Bw", (n, nw)) + Bu @ Fw
    elif mode == "affine":
        Fw = cp.Variable((nth, nw))  # θ; F_w = F0 + Z θ
        BB = P("BB0", (n, nw)) + P("BuZ", (n, nth)) @ Fw
    else:
        Fw = None
        BB = P("BB0", (n, nw))
    AY = A @ Y + Bu @ M
    He = AY + AY.T
    cons = [Y >> 0]
    if has_rho:
        AYr = P("Ar", (n, n)) @ Y + P("Bur", (n, nu)) @ M
        cons.append(cp.bmat([[-Y, AYr], [AYr.T, -Y]]) << 0)
    g = q = None
    if nzi:
        g = cp.Variable(nonneg=True)
        Diu = P("Diu", (nzi, nu))
        CC = P("Ci", (nzi, n)) @ Y + Diu @ M
        if mode == "free":
            DD = P("Diw", (nzi, nw)) + Diu @ Fw
        elif mode == "affine":
            DD = P("DD0", (nzi, nw)) + P("DiuZ", (nzi, nth)) @ Fw
        else:
            DD = P("DD0", (nzi, nw))
        cons.append(cp.bmat([[He, BB, CC.T], [BB.T, -np.eye(nw), DD.T], [CC, DD, -g * np.eye(nzi)]]) << 0)
        if has_gb:
            cons.append(g <= P("gb2", (), nonneg=True))
    if nzh:
        Q = cp.Variable((nzh, nzh), symmetric=True)
        CC = P("Ch", (nzh, n)) @ Y + P("Dhu", (nzh, nu)) @ M
        cons += [cp.bmat([[He, BB], [BB.T, -np.eye(nw)]]) << 0, cp.bmat([[Y, CC.T], [CC, Q]]) >> 0]
        q = cp.trace(Q)
    if kind == "min_h2":
        obj = q
    else:
        terms = []
        if g is not None and use_a:
            terms.append(P("alpha", (), nonneg=True) * g)
        if q is not None:
            terms.append(P("beta", (), nonneg=True) * q)
        obj = terms[0] if len(terms) == 1 else terms[0] + terms[1]
    prob = cp.Problem(cp.Minimize(obj), cons)
    return prob, par, {"Y": Y, "M": M, "Fw": Fw, "g": g, "q": q}


def _df_pass(e, spec, hinf, h2, ft, rho):
    """One solve of the full-information LMIs (DF reduction of SGC97)."""
    A, Bw, Bu = e["A"], e["Bw"], e["Bu"]
    n, nu, nw = A.shape[0], Bu.shape[1], Bw.shape[1]
    kind, a, b, gb = spec
    mode, F0, Z = ft
    nth = Z.shape[1] if mode == "affine" else 0
    nzi = e["Ci"].shape[0] if hinf else 0
    nzh = e["Ch"].shape[0] if h2 else 0
    use_a = bool(hinf and a > 0)
    prob, par, var = _df_problem(n, nu, nw, nzi, nzh, mode, nth, kind, use_a, gb is not None and hinf, rho is not None)
    vals = {"A": A, "Bu": Bu, "Bw": Bw}
    if mode != "free":
        vals["BB0"] = Bw + Bu @ F0
        vals["DD0"] = e["Diw"] + e["Diu"] @ F0
        if mode == "affine":
            vals["BuZ"], vals["DiuZ"] = Bu @ Z, e["Diu"] @ Z
    if rho is not None:
        vals["Ar"], vals["Bur"] = A / rho, Bu / rho
    vals.update(
        {
            "Ci": e["Ci"],
            "Diu": e["Diu"],
            "Diw": e["Diw"],
            "Ch": e["Ch"],
            "Dhu": e["Dhu"],
            "alpha": a,
            "beta": b,
            "gb2": None if gb is None else gb * gb,
        }
    )
    for k, p in par.items():
        p.value = vals[k]
    status = _solve(prob)
    Y = var["Y"]
    if status not in _OK or Y.value is None:
        return status, None
    if mode == "free":
        Fw = np.asarray(var["Fw"].value, float).reshape(nu, nw)
    elif mode == "affine":
        Fw = F0 + Z @ np.asarray(var["Fw"].value, float).reshape(nth, nw)
    else:
        Fw = np.asarray(F0, float)
    g, q = var["g"], var["q"]
    return status, {
        "obj": float(prob.value),
        "g": None if g is None else float(g.value),
        "q": None if q is None else float(q.value),
        "Y": np.asarray(Y.value),
        "M": np.asarray(var["M"].value),
        "Fw": Fw,
    }


def _df_controller(e, sol, su, T):
    """DF observer-based controller (the X → ∞ limit of SGC97's reconstruction)."""
    Y, M, Fw = sol["Y"], sol["M"], sol["Fw"]
    F = np.linalg.solve(0.5 * (Y + Y.T), M.T).T  # F = M̂ Y⁻¹
    Dinv = np.linalg.inv(e["Dyw"])
    A, Bw, Bu, Cy = e["A"], e["Bw"], e["Bu"], e["Cy"]
    Lw = Dinv @ Cy
    AK = A - Bw @ Lw + Bu @ (F - Fw @ Lw)
    BK = (Bw + Bu @ Fw) @ Dinv
    CK = (F - Fw @ Lw) * su
    DK = Fw @ Dinv * su
    Ti = np.linalg.inv(T)  # observer state back in P's coordinates
    return ct.ss(T @ AK @ Ti, T @ BK, CK @ Ti, DK)


def _full_pass(e, spec, hinf, h2, ft, rho):
    """One solve of SGC97's output-feedback LMIs (Thm. / eq. (29)–(30), γ²/ν² forms)."""
    A, Bw, Bu, Cy, Dyw = e["A"], e["Bw"], e["Bu"], e["Cy"], e["Dyw"]
    n, nu, nw, ny = A.shape[0], Bu.shape[1], Bw.shape[1], Cy.shape[0]
    X = cp.Variable((n, n), symmetric=True)
    Y = cp.Variable((n, n), symmetric=True)
    Kh = cp.Variable((n, n))
    Lh = cp.Variable((n, ny))
    Mh = cp.Variable((nu, n))
    cons = []
    mode = ft[0]
    if h2 and mode != "free":
        full_rank = np.linalg.matrix_rank(e["Dhu"]) == nu and np.linalg.matrix_rank(Dyw) == ny
        if mode == "fixed" and full_rank and not np.any(ft[1]):
            N = np.zeros((nu, ny))  # D_K = 0 exactly
        else:
            N = cp.Variable((nu, ny))
            cons.append(e["Dhw"] + e["Dhu"] @ N @ Dyw == 0)
    else:
        N = cp.Variable((nu, ny))
    eye = np.eye(n)
    AA = cp.bmat([[A @ Y + Bu @ Mh, A + Bu @ N @ Cy], [Kh, X @ A + Lh @ Cy]])
    He = AA + AA.T
    BB = cp.vstack([Bw + Bu @ N @ Dyw, X @ Bw + Lh @ Dyw])
    XX = cp.bmat([[Y, eye], [eye, X]])
    cons.append(XX >> 0)
    if rho is not None:
        cons.append(cp.bmat([[-XX, AA / rho], [AA.T / rho, -XX]]) << 0)
    g = q = None
    if hinf:
        g = cp.Variable(nonneg=True)
        CC = cp.hstack([e["Ci"] @ Y + e["Diu"] @ Mh, e["Ci"] + e["Diu"] @ N @ Cy])
        DD = e["Diw"] + e["Diu"] @ N @ Dyw
        nz = e["Ci"].shape[0]
        cons.append(cp.bmat([[He, BB, CC.T], [BB.T, -np.eye(nw), DD.T], [CC, DD, -g * np.eye(nz)]]) << 0)
        if spec[3] is not None:
            cons.append(g <= spec[3] ** 2)
    if h2:
        nz = e["Ch"].shape[0]
        Q = cp.Variable((nz, nz), symmetric=True)
        CC = cp.hstack([e["Ch"] @ Y + e["Dhu"] @ Mh, e["Ch"] + e["Dhu"] @ N @ Cy])
        cons += [cp.bmat([[He, BB], [BB.T, -np.eye(nw)]]) << 0, cp.bmat([[XX, CC.T], [CC, Q]]) >> 0]
        q = cp.trace(Q)
    prob = cp.Problem(cp.Minimize(_objective(spec, g, q)), cons)
    status = _solve(prob)
    if status not in _OK or X.value is None:
        return status, None
    return status, {
        "obj": float(prob.value),
        "g": None if g is None else float(g.value),
        "q": None if q is None else float(q.value),
        "X": np.asarray(X.value),
        "Y": np.asarray(Y.value),
        "K": np.asarray(Kh.value),
        "L": np.asarray(Lh.value),
        "M": np.asarray(Mh.value),
        "N": _value(N, (nu, ny)),
    }


def _full_controller(e, sol, su, T):
    """SGC97's controller reconstruction with U Vᵀ = I − X Y from a balanced SVD."""
    X, Y, Kh, Lh, Mh, DK = (sol[k] for k in ("X", "Y", "K", "L", "M", "N"))
    A, Bu, Cy = e["A"], e["Bu"], e["Cy"]
    W, s, Vt = np.linalg.svd(np.eye(X.shape[0]) - X @ Y)
    sq = np.sqrt(s)
    U, V = W * sq, Vt.T * sq  # U Vᵀ = I − X Y
    CK = np.linalg.solve(V, (Mh - DK @ Cy @ Y).T).T  # (M̂ − D_K C_y Y) V⁻ᵀ
    BK = np.linalg.solve(U, Lh - X @ Bu @ DK)  # U⁻¹ (L̂ − X B_u D_K)
    R = Kh - U @ BK @ Cy @ Y - X @ Bu @ CK @ V.T - X @ (A + Bu @ DK @ Cy) @ Y
    AK = np.linalg.solve(U, np.linalg.solve(V, R.T).T)  # U⁻¹ R V⁻ᵀ
    return ct.ss(AK, BK, CK * su, DK * su)


def _recentre_full(sol):
    """Transform x = T x̃ after which X and Y⁻¹ are equal and diagonal (balanced)."""
    R = _psd_sqrt(sol["Y"])  # Y = R Rᵀ
    Xs = R.T @ sol["X"] @ R
    ev, U = np.linalg.eigh(0.5 * (Xs + Xs.T))
    ev = np.maximum(ev, max(ev.max(), 1e-300) * 1e-14)
    return R @ U @ np.diag(ev**-0.25)


_OK = ("optimal", "optimal_inaccurate")


def _objective(spec, g, q):
    kind, a, b, _ = spec
    if kind == "min_h2":
        return q
    terms = []
    if g is not None and a > 0:
        terms.append(a * g)
    if q is not None:
        terms.append(b * q)
    return sum(terms[1:], terms[0]) if terms else 0


def _psd_sqrt(Y):
    """R with R Rᵀ = Y (eigenvalues floored at 1e-14·max for a usable transform)."""
    Y = 0.5 * (Y + Y.T)
    ev, V = np.linalg.eigh(Y)
    ev = np.maximum(ev, max(ev.max(), 1e-300) * 1e-14)
    return V * np.sqrt(ev)


def _solve(prob) -> str:
    """Solve with Clarabel; ``warm_start=False`` keeps cached problems stateless.

    With cvxpy's default ``warm_start=True`` a re-solved (cached) problem
    reuses the previous Clarabel solver through ``update()``, and results
    then depended on which designs had been run before (observed: solver
    errors for (z2 | z1) after other designs of the same structure).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            prob.solve(solver=cp.CLARABEL, warm_start=False)
        except cp.error.SolverError:
            return "solver_error"
    return str(prob.status)


def _value(x, shape):
    v = x.value if isinstance(x, cp.Expression) else x
    return np.asarray(v, float).reshape(shape)
