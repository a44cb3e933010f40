"""Results kept on disk for the length of one test run, keyed by everything they depend on.

``make test`` computes some results in several processes: the mixed H2/H∞ search (about a
hundred LMI designs) is needed by the mixed chapter, the reproduction report, the unit tests
and the ``reproduce --json`` command the CLI tests run. When the environment variable
:data:`CACHE_ENV` names a directory, :func:`cached_result` computes such a result once and the other
processes read it; when it is unset (a reader's run, ``make book``), every call computes.

The key is a SHA-256 of the result's name, its inputs (arrays by their bytes), the source
of every ``auvlib`` module and every data file, the versions of the numerical packages, and
the OpenBLAS variables of the environment. So a changed input, a changed line of code or
another BLAS kernel computes afresh; ``make test`` also starts from an empty directory.
"""

from __future__ import annotations

import dataclasses
import fcntl
import hashlib
import importlib.metadata
import os
import pickle
import sys
from functools import cache
from pathlib import Path

import numpy as np

__all__ = ["CACHE_ENV", "cached_result", "fingerprint"]

#: The environment variable naming the cache directory; unset or empty means no cache.
CACHE_ENV = "AUVLIB_RESULT_CACHE"

# The packages whose numbers a cached result depends on.
_PACKAGES = ("numpy", "scipy", "control", "slycot", "cvxpy", "clarabel", "scs", "pandas")
_BLAS_VARIABLES = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "OPENBLAS_NUM_THREADS")


def _feed(h, obj) -> None:
    """Add ``obj`` to the hash ``h``; types it cannot key exactly raise ``TypeError``."""
    if obj is None or isinstance(obj, (bool, int, float, complex, str)):
        # repr of a float is its shortest round-trip form, so equal floats give equal keys
        h.update(f"{type(obj).__name__}:{obj!r};".encode())
    elif isinstance(obj, np.ndarray):
        a = np.ascontiguousarray(obj)
        h.update(f"ndarray:{a.dtype.str}:{a.shape};".encode())
        h.update(a.tobytes())
    elif isinstance(obj, (list, tuple)):
        h.update(f"{type(obj).__name__}:{len(obj)}[".encode())
        for item in obj:
            _feed(h, item)
        h.update(b"]")
    elif isinstance(obj, dict):
        h.update(f"dict:{len(obj)}{{".encode())
        for k in sorted(obj, key=repr):
            _feed(h, k)
            _feed(h, obj[k])
        h.update(b"}")
    elif hasattr(obj, "num") and hasattr(obj, "den"):  # control.TransferFunction
        h.update(b"tf:")
        _feed(h, [[np.asarray(c, float) for c in row] for row in obj.num])
        _feed(h, [[np.asarray(c, float) for c in row] for row in obj.den])
        _feed(h, obj.dt)
    elif all(hasattr(obj, m) for m in "ABCD"):  # control.StateSpace
        h.update(b"ss:")
        _feed(h, [np.asarray(getattr(obj, m), float) for m in "ABCD"])
        _feed(h, obj.dt)
    elif dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        h.update(f"{type(obj).__qualname__}:".encode())
        _feed(h, {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)})
    else:
        raise TypeError(f"cannot key a cached result on a {type(obj).__name__}")


def fingerprint(*inputs) -> str:
    """The hexadecimal SHA-256 of ``inputs``: the key of a cached result.

    Parameters
    ----------
    *inputs : object
        Numbers, text, ``None``, arrays (by dtype, shape and bytes), lists, tuples, dicts,
        transfer functions, state-space systems and dataclasses of these.

    Returns
    -------
    str
        64 hexadecimal digits; equal inputs give equal keys, and a float that differs in
        its last bit gives another key.

    Raises
    ------
    TypeError
        For an object of another type, which it cannot key exactly.

    Examples
    --------
    >>> import numpy as np
    >>> fingerprint(np.array([1.0, 2.0]), "W1") == fingerprint(np.array([1.0, 2.0]), "W1")
    True
    >>> fingerprint(0.1 + 0.2) == fingerprint(0.3)
    False
    """
    h = hashlib.sha256()
    _feed(h, inputs)
    return h.hexdigest()


@cache
def _code_and_environment() -> str:
    """The hash of the auvlib sources, the data files, the package versions and Python."""
    root = Path(__file__).resolve().parents[2]
    h = hashlib.sha256()
    files = sorted((root / "auvlib").rglob("*.py")) + sorted((root / "data").glob("*"))
    for p in files:
        if p.is_file():
            h.update(str(p.relative_to(root)).encode() + b"\0")
            h.update(p.read_bytes())
    for name in _PACKAGES:
        try:
            version = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            version = "-"
        h.update(f"{name}={version};".encode())
    h.update(sys.version.encode())
    return h.hexdigest()


def _key(name: str, inputs) -> str:
    blas = {v: os.environ.get(v, "") for v in _BLAS_VARIABLES}
    return fingerprint(name, inputs, blas, _code_and_environment())


def cached_result(name: str, inputs, compute, directory=None):
    """``compute()``, computed once per key when :data:`CACHE_ENV` names a directory.

    Parameters
    ----------
    name : str
        The result's name (part of the key and of the file name).
    inputs : object
        Everything ``compute`` depends on besides the code (see :func:`fingerprint`).
    compute : callable
        Called without arguments; its result must pickle.
    directory : str or pathlib.Path, optional
        The cache directory; default the value of :data:`CACHE_ENV`.

    Returns
    -------
    object
        The result, computed now or read from the directory. Concurrent processes asking
        for the same key wait for the first one (an exclusive lock per key), so the
        result is computed once.

    Examples
    --------
    The second call with the same inputs reads the first one's result; other inputs compute:

    >>> import tempfile
    >>> calls = []
    >>> def compute():
    ...     calls.append(1)
    ...     return len(calls)
    >>> with tempfile.TemporaryDirectory() as d:
    ...     [cached_result("demo", x, compute, d) for x in ((1, 2), (1, 2), (1, 3))]
    [1, 1, 2]
    """
    if directory is None:
        directory = os.environ.get(CACHE_ENV, "")
    if not directory:
        return compute()
    try:
        key = _key(name, inputs)
    except TypeError:
        # inputs it cannot key exactly (a generator, an unknown object): no cache, and the
        # computation's own argument checks speak
        return compute()
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}-{key[:24]}.pickle"
    with open(path.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if path.exists():
            with open(path, "rb") as f:
                return pickle.load(f)
        value = compute()
        tmp = path.with_suffix(".tmp")
        with open(tmp, "wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
        return value
