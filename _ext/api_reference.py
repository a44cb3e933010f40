"""Sphinx extension behind the book's "API reference" appendix (``book/api/``).

Each package page (``book/api/<package>.rst``) shows the package docstring and two
autosummary tables, of its public names (the package's ``__all__``) and of the modules
that define them. Each module has a page that autosummary generates at build time from
``_ext/templates/autosummary/module.rst`` into ``book/api/generated/`` (git-ignored): the
module's docstring, then the documentation of every public name the module defines,
under the name the package exports (``auvlib.control.hinf_design``). The names table
links there. One page per module, not per name, keeps the appendix to some seventy
pages that a reader scrolls through as a module and the browser check loads in a minute.
This extension fits that to the rest of the book:

1. Jupyter Book builds only the files named in ``_toc.yml`` (``only_build_toc_files``)
   and sphinx-external-toc rejects any other toctree. The generated pages are therefore
   not part of the table of contents (they are ``:orphan:`` pages, reached from the tables,
   which keeps the sidebar to the pages of the appendix): the toctree that
   autosummary's ``:toctree:`` option adds (invisible in HTML) is dropped before
   sphinx-external-toc looks for toctrees, and the generated files are taken out of the
   exclusions that ``only_build_toc_files`` made of them.
2. Generated pages of modules that no longer define a public name (and pages of single
   names, from an older layout) are deleted before autosummary writes the current ones,
   so that a stale page never fails the build (``-W``).
3. A public name lives in a module and is exported by its package: ``hinf_design`` is
   documented once, as ``auvlib.control.hinf_design``. A docstring that refers to it
   through a module (``:func:`auvlib.control.synthesis.hinf_design```, or ``hinf_design``
   in a docstring of a module that imports it) is resolved to that entry. Only the public
   objects are resolved so: a reference to any other auvlib name (private, removed,
   misspelt) stays unresolved, which ``-n -W`` makes an error.
4. A constant's documentation is its ``#:`` comment in the module that defines it (autodoc
   looks only in the package ``__init__`` it is documented from, and would otherwise show
   the docstring of the value's type). Its value is shown when it is a number, a string or
   a flat tuple of them; not a path (which names the machine the book was built on), a
   dict or an object.
5. The summary of a name in the tables is the first sentence of its docstring, which
   autosummary cuts at the first ". ": the docstrings cite "eq. 18", so "eq." and a few
   other abbreviations do not end a sentence.
6. An enumeration is shown without the signature of ``EnumType.__call__`` and with its
   members, which have no docstrings of their own (their ``__doc__`` is the class's).
"""

from __future__ import annotations

import enum
import functools
import importlib
import inspect
from pathlib import Path

from sphinx.ext import autosummary
from sphinx.ext.autodoc import DataDocumenter, ModuleDocumenter
from sphinx.ext.autosummary import autosummary_toc
from sphinx.pycode import ModuleAnalyzer, PycodeError
from sphinx.transforms import SphinxTransform
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: The packages the appendix documents, in the order of the layers (lowest first).
PACKAGES = ("base", "control", "uncertain", "vehicle", "study", "book")
#: Where autosummary writes the pages of the public names (relative to the book's root).
GENERATED = "book/api/generated"


@functools.cache
def public_api() -> dict[str, dict[str, str]]:
    """``{"auvlib.control": {"hinf_design": "synthesis", ...}, ...}``: the packages' ``_API``."""
    return {f"auvlib.{p}": dict(importlib.import_module(f"auvlib.{p}")._API) for p in PACKAGES}


def expected_pages(api: dict[str, dict[str, str]]) -> set[str]:
    """The docnames (without directory) of the pages the package pages generate: one per module."""
    return {f"{package}.{module}" for package, names in api.items() for module in names.values()}


def directive_kind(obj) -> str:
    """The autodoc directive that documents ``obj``: ``exception``, ``class``, ``function`` or ``data``."""
    if inspect.isclass(obj):
        return "exception" if issubclass(obj, BaseException) else "class"
    if callable(obj):
        return "function"
    return "data"


# --------------------------------------------------------------------- 1. toc and exclusions


def _include_generated(app, config) -> None:
    # runs after sphinx-external-toc's parse_toc_to_env (config-inited, priority 900)
    prefix = GENERATED + "/"
    config.exclude_patterns = [p for p in config.exclude_patterns if not str(p).startswith(prefix)]
    api = public_api()
    modules: dict[str, list[str]] = {}
    kinds: dict[str, str] = {}
    for package, names in api.items():
        for name, module in sorted(names.items()):
            modules.setdefault(f"{package}.{module}", []).append(f"{package}.{name}")
            kinds[f"{package}.{name}"] = directive_kind(getattr(importlib.import_module(f"{package}.{module}"), name))
    # the module template documents the public names each module defines
    config.autosummary_context = {**config.autosummary_context, "api_names": modules, "api_kinds": kinds}


class DropAutosummaryToctree(SphinxTransform):
    """Remove the (invisible) toctree of ``autosummary :toctree:`` before sphinx-external-toc checks."""

    default_priority = 50  # sphinx-external-toc's InsertToctrees is 100

    def apply(self, **kwargs) -> None:
        for node in list(self.document.findall(autosummary_toc)):
            node.parent.remove(node)


# --------------------------------------------------------------------- 2. stale pages


def _prune_generated(app) -> None:
    # runs before autosummary's process_generate_options (builder-inited, priority 500)
    directory = Path(app.srcdir) / GENERATED
    if not directory.is_dir():
        return
    keep = expected_pages(public_api())
    for path in directory.glob("*.rst"):
        if path.stem not in keep:
            logger.info("api_reference: removing %s (not the page of a module that defines a public name)", path.name)
            path.unlink()


# --------------------------------------------------------------------- 3. module paths


@functools.cache
def _public_objects() -> dict[tuple[str, int], str]:
    """``(name, id(object))`` → the documented name, for every public name (lowest layer first)."""
    index: dict[tuple[str, int], str] = {}
    for package, names in public_api().items():
        for name, module in names.items():
            obj = getattr(importlib.import_module(f"{package}.{module}"), name)
            index.setdefault((name, id(obj)), f"{package}.{name}")
    return index


def _public_path(target: str) -> str | None:
    """``auvlib.control.synthesis.Design.K`` → ``auvlib.control.Design.K``; None if not a public name.

    The object the path names must be the public object itself, under the same name: a
    module that imported ``hinf_design`` resolves, one that defines a function of the same
    name does not.
    """
    parts = target.split(".")
    for i in range(len(parts) - 1, 0, -1):  # the longest prefix that is a module
        try:
            module = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        name = parts[i]
        public = _public_objects().get((name, id(getattr(module, name, None))))
        return ".".join([public, *parts[i + 1 :]]) if public else None
    return None


def _documented_module(docname: str) -> str | None:
    """The module whose generated page ``docname`` is (None for other pages)."""
    head, _, stem = docname.rpartition("/")
    if head != GENERATED:
        return None
    return stem if stem in expected_pages(public_api()) else None


def _resolve_module_path(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip(".~")
    if target.startswith("auvlib."):
        candidates = [target]
    else:  # relative to the page's current module, or to the module that defines the documented object
        modules = [node.get("py:module"), _documented_module(node.get("refdoc", ""))]
        candidates = [f"{m}.{target}" for m in modules if m and m.startswith("auvlib")]
    for candidate in candidates:
        new = _public_path(candidate)
        if new is None:
            continue
        newnode = node.deepcopy()
        newnode["reftarget"] = new
        newnode["refspecific"] = False
        domain = env.get_domain("py")
        found = domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], new, newnode, contnode)
        if found is not None:
            return found
    return None


# --------------------------------------------------------------------- 4. constants


class ConstantDocumenter(DataDocumenter):
    """Module-level data documented from its package: the ``#:`` comment of its defining module."""

    @classmethod
    def can_document_member(cls, member, membername, isattr, parent) -> bool:
        # autosummary's tables ask with isattr=False (the name has no #: comment in the
        # package __init__), and would fall back to Sphinx's DataDocumenter
        if isinstance(parent, ModuleDocumenter) and not isattr:
            return not (callable(member) or inspect.ismodule(member))
        return super().can_document_member(member, membername, isattr, parent)

    def get_real_modname(self) -> str:
        # where the #: comment is (autosummary's tables read it through this module's analyzer)
        return self._defining_module() or super().get_real_modname()

    def _defining_module(self) -> str | None:
        api = public_api()
        return f"{self.modname}.{api[self.modname][self.objpath[-1]]}" if self.modname in api else None

    def get_module_comment(self, attrname: str) -> list[str] | None:
        comment = super().get_module_comment(attrname)
        module = self._defining_module() if not comment else None
        if module:
            try:
                analyzer = ModuleAnalyzer.for_module(module)
                analyzer.analyze()
                comment = list(analyzer.attr_docs.get(("", attrname), [])) or None
            except PycodeError:
                comment = None
        return comment

    def get_doc(self) -> list[list[str]] | None:
        comment = self.get_module_comment(self.objpath[-1])
        if comment:
            return [comment]
        own = getattr(self.object, "__doc__", None)
        if own is None or own == getattr(type(self.object), "__doc__", None):
            return []  # not the docstring of float, tuple or dict
        return super().get_doc()

    def should_suppress_value_header(self) -> bool:
        return not _plain_value(self.object) or super().should_suppress_value_header()


def _plain_value(value) -> bool:
    """A number, a string or a flat tuple of them: a value whose repr reads as its documentation.

    Not a path (it names the machine the book was built on), a dict of TeX strings or an
    object (whose repr is its memory address).
    """
    scalar = (bool, int, float, str)
    return isinstance(value, scalar) or (isinstance(value, tuple) and all(isinstance(v, scalar) for v in value))


# --------------------------------------------------------------------- 6. enumerations


def _enum_signature(app, what, name, obj, options, signature, return_annotation):
    # an Enum is not called with EnumType.__call__'s (value, names, module, ...): no signature
    if what == "class" and isinstance(obj, enum.EnumMeta):
        return "", None
    return None


def _keep_enum_members(app, what, name, obj, skip, options):
    # the members of an Enum are its API (and docstrings refer to them, :attr:`UNDECIDED`),
    # though they have no docstring of their own
    if what == "class" and isinstance(obj, enum.Enum):
        return False
    return None


def _enum_member_doc(app, what, name, obj, options, lines):
    # an Enum member's __doc__ is its class's docstring: not the member's documentation
    if what == "attribute" and isinstance(obj, enum.Enum) and lines:
        if "\n".join(lines).strip() == inspect.cleandoc(type(obj).__doc__ or ""):
            lines.clear()


#: Abbreviations after which a summary line goes on: "H∞ design (eq. 16–18)." is one sentence.
ABBREVIATIONS = ("eq.", "eqs.", "Eq.", "Eqs.", "Fig.", "Sec.", "cf.", "vs.")


def setup(app):
    # autosummary's first-sentence rule cuts a summary at ". " except after these
    autosummary.WELL_KNOWN_ABBREVIATIONS = tuple(dict.fromkeys((*autosummary.WELL_KNOWN_ABBREVIATIONS, *ABBREVIATIONS)))
    app.setup_extension("sphinx.ext.autosummary")
    app.connect("config-inited", _include_generated, priority=950)
    app.connect("builder-inited", _prune_generated, priority=400)
    app.connect("missing-reference", _resolve_module_path)
    app.add_transform(DropAutosummaryToctree)
    app.connect("autodoc-process-signature", _enum_signature)
    app.connect("autodoc-skip-member", _keep_enum_members)
    app.connect("autodoc-process-docstring", _enum_member_doc, priority=400)  # before numpydoc's
    app.add_autodocumenter(ConstantDocumenter, override=True)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
