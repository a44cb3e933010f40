"""Lazy public names of a package: ``from auvlib.control import hinf_design`` loads one module.

Every package of auvlib names its public API in a dict ``_API`` (name → the module of the
package that defines it) and hands it to :func:`exports`. A name is imported on first use,
so that ``import auvlib.control`` costs nothing and the command line can reject bad input
before any numerical library is loaded.
"""

import sys
from importlib import import_module


def exports(package: str, api: dict):
    """``(__getattr__, __dir__, __all__)`` of a package whose public names are ``api``.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    api : dict
        Public name → name of the submodule (of ``package``) that defines it.

    Returns
    -------
    tuple
        The module-level ``__getattr__`` (PEP 562) that imports a public name's module on first
        use and keeps the value in the package, ``__dir__``, and the sorted ``__all__``.

    Examples
    --------
    >>> from auvlib._lazy import exports
    >>> getattr_, dir_, names = exports("auvlib.control", {"hinf_norm": "norms"})
    >>> names
    ['hinf_norm']
    >>> getattr_("hinf_norm").__module__
    'auvlib.control.norms'
    """
    names = sorted(api)

    def __getattr__(name):
        if name not in api:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(f"{package}.{api[name]}"), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__():
        return sorted(set(vars(sys.modules[package])) | set(names))

    return __getattr__, __dir__, names
