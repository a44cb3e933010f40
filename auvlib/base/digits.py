"""Printed digits that every machine computes.

nbval compares the text a chapter prints with the stored text, character for character.
A number printed to more digits than its conditioning supports changes with the OpenBLAS
kernel that the reader's CPU selects (``make nbval-portable`` runs the book under three),
and a reader on another laptop would see the check fail. So every computed number a
chapter prints goes through :func:`~auvlib.base.digits.shown`, with the kind of quantity it is; the digits of
each kind, and why, are in ``ACCURACY``.

The spread quoted for each kind is what the book's own quantities showed across the
SkylakeX, Haswell and Prescott kernels; the digits leave a margin of about ten above it.
Ill-posed quantities (condition estimates, stalled solver results, optima that only the
solver's tolerance sets) are never printed as digits: :func:`~auvlib.base.digits.bound` prints the decade
bound that holds on every machine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Accuracy:
    """Significant digits printed for one kind of quantity, and why.

    One entry of ``ACCURACY``.

    Parameters
    ----------
    digits : int
        Significant digits :func:`~auvlib.base.digits.shown` prints for this kind.
    spread : str
        The relative spread of such quantities measured across OpenBLAS kernels, with
        the example that set it: the reason for ``digits``.

    Attributes
    ----------
    digits : int
        As given.
    spread : str
        As given.

    Examples
    --------
    >>> from auvlib.base import Accuracy
    >>> a = Accuracy(3, "up to 6e-4 relative")
    >>> a.digits
    3
    """

    digits: int
    spread: str


#: kind -> digits printed and the relative spread seen across OpenBLAS kernels.
ACCURACY: dict[str, Accuracy] = {
    # γ_opt (bisection to 1e-7 relative), norms of verified loops, step metrics, model
    # quantities: well conditioned.
    "robust": Accuracy(4, "below 2e-5 relative (‖CL‖∞ 0.885455 vs 0.885460)"),
    # Quantities that depend on the near-optimal controller's fast dynamics: Hankel
    # singular values, controller zeros, the KS channel's two norm, finite-horizon
    # worst-case gains, destabilising perturbation factors.
    "controller": Accuracy(3, "up to 6e-4 relative (Hankel value 0.4691 vs 0.4688)"),
    # The fastest pole of a controller at 1.005 γ_opt, the near-cancelled integrator
    # mode of the closed loop (−1e-4 rad/s) and zeros far outside the bandwidth: each is
    # an eigenvalue of an ill-conditioned matrix. Also what is simulated through that
    # pole (finite-horizon worst-case gains of the closed loop).
    "fast": Accuracy(2, "up to 2e-3 relative (controller pole 875.4 vs 875.8 rad/s)"),
}


def sig(kind: str) -> int:
    """Significant digits printed for ``kind`` (a key of ``ACCURACY``).

    Parameters
    ----------
    kind : str
        ``"robust"`` (well-conditioned quantities), ``"controller"`` (those that depend
        on the near-optimal controller's fast dynamics) or ``"fast"`` (eigenvalues of
        ill-conditioned matrices); see ``ACCURACY``.

    Returns
    -------
    int
        The number of significant digits.

    Raises
    ------
    ValueError
        If ``kind`` is not a key of ``ACCURACY`` (a programming error, not user
        input, so not an :class:`~auvlib.base.errors.AuvlibInputError`).

    Examples
    --------
    >>> from auvlib.base import sig
    >>> sig("robust"), sig("controller"), sig("fast")
    (4, 3, 2)
    """
    try:
        return ACCURACY[kind].digits
    except KeyError:
        raise ValueError(f"kind: one of {', '.join(ACCURACY)}, not {kind!r}") from None


def shown(x: float, kind: str = "robust") -> str:
    """``x`` with the significant digits its kind supports, in ``g`` format.

    Like ``f"{x:.{n}g}"`` with ``n = sig(kind)``, except that a magnitude from 1e-4 up to
    ``10**max(n, 4)`` keeps the plain form (875.4 at two digits is ``"880"``, not
    ``"8.8e+02"``) and trailing zeros stay (``"1.0"`` says two digits are known, ``"1"``
    would not); smaller and larger magnitudes use the exponent form.

    Parameters
    ----------
    x : float
        The number; ``inf``, ``-inf`` and ``nan`` print as ``"∞"``, ``"−∞"`` and ``"nan"``.
    kind : str, optional
        Kind of quantity, a key of ``ACCURACY`` (default ``"robust"``, four digits).

    Returns
    -------
    str
        The number as a chapter prints it.

    Raises
    ------
    ValueError
        If ``kind`` is unknown (see :func:`~auvlib.base.digits.sig`).

    Examples
    --------
    >>> from auvlib.base import shown
    >>> shown(0.885455)
    '0.8855'
    >>> shown(875.4, "fast")
    '880'
    >>> shown(-9.34e-5, "fast")
    '-9.3e-05'
    """
    x = float(x)
    if not math.isfinite(x):
        return "∞" if x > 0 else ("−∞" if x < 0 else "nan")
    n = sig(kind)
    if x == 0.0:
        return "0"
    e = math.floor(math.log10(abs(x)))
    if e < -4 or e >= max(n, 4):
        return f"{x:.{n - 1}e}"
    # like ``g`` but without an exponent for, e.g., 875.4 at two digits ("880", not "8.8e+02"),
    # and keeping trailing zeros: "1.0" says two digits are known, "1" would not
    r = round(x, n - 1 - e)
    e = math.floor(math.log10(abs(r)))  # 0.9955 at two digits is 1.0, one decade up
    return f"{r:.{max(n - 1 - e, 0)}f}"


def bound(x: float, floor: float | None = None) -> str:
    """An ill-posed positive quantity as the decade bound every machine agrees on.

    For condition estimates, stalled solver results and tiny residuals: their digits
    change between machines, their decade does not.

    Parameters
    ----------
    x : float
        The quantity; its sign is ignored.
    floor : float, optional
        A tolerance below which smaller values are meaningless (e.g. a solver's).

    Returns
    -------
    str
        ``"< 1e-05"`` when ``x`` lies below ``floor``, otherwise ``"~1e+08"``, the power of
        ten nearest to ``x`` on a log scale; ``"0"`` for zero and ``"∞"`` for an infinite
        ``x``.

    Examples
    --------
    >>> from auvlib.base import bound
    >>> bound(3e-6, floor=1e-5)
    '< 1e-05'
    >>> bound(7.0e8)
    '~1e+09'
    """
    x = abs(float(x))
    if floor is not None and x < floor:
        return f"< {floor:.0e}"
    if x == 0.0:
        return "0"
    if not math.isfinite(x):
        return "∞"
    return f"~1e{round(math.log10(x)):+03d}"
