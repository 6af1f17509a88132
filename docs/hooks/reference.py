"""MkDocs hook: the API reference pages, made from the code, and the docstring check.

Every public name of guikit gets a reference entry without anyone writing a page
for it: this hook finds the public modules and their names, writes one page per
module (``reference/guikit.theme.md``...) with a mkdocstrings ``:::`` entry per
name, and puts the pages into the nav in place of the ``API reference`` entry.

Which names are public:

- ``guikit`` itself: its ``__all__`` (the lazily imported widgets and the rest),
  each documented where it is defined;
- every module and package directly under ``guikit`` whose name has no leading
  underscore, except those in ``INTERNAL`` (each with the reason), plus the
  nested modules in ``NESTED``: their ``__all__``, or, without one, the classes
  and functions defined in them.

mkdocstrings does not complain about a public name with no docstring; this hook
does. ``missing_docstrings`` lists every public name, and every public method or
property of a public class, that has none, and the hook logs each as a warning,
so ``mkdocs build --strict`` fails on it. Modules are read with griffe, from the
source, so building the docs imports neither pysdl2, pygame nor OpenGL; only
``guikit``'s ``__all__`` is read by importing ``guikit``, which loads no backend.
"""

from __future__ import annotations

import importlib
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import griffe
from mkdocs.plugins import get_plugin_logger
from mkdocs.structure.files import File

log = get_plugin_logger("guikit-reference")

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = "guikit"
NAV_TITLE = "API reference"
PAGE_DIR = "reference"

INTERNAL = {
    "gui": "its public names are guikit's own, documented on the guikit page",
    "shaders": "GLSL files, not Python",
    "data": "fonts, themes, meshes and sounds",
    "events": "moved to guikit.input.events (the old path stays for one release)",
    "actions": "moved to guikit.input.actions (the old path stays for one release)",
    "repeat": "moved to guikit.input.repeat (the old path stays for one release)",
    "event_guard": "moved to guikit.input.event_guard (the old path stays for one release)",
}
"""Children of guikit that get no reference page, and why."""

NESTED = {
    "backends": ["sdl", "pygame", "virtual_controller"],
    "render": ["gl", "software"],
}
"""Modules below a child of guikit that get a page of their own."""


@dataclass
class ModulePage:
    """One reference page: a module and the public names it documents."""

    path: str
    names: list[griffe.Object | griffe.Alias] = field(default_factory=list)
    groups: dict[str, list[str]] = field(default_factory=dict)
    elsewhere: dict[str, str] = field(default_factory=dict)
    """Names this module exports whose entry is on another page: name -> that page's file."""

    @property
    def file(self) -> str:
        return f"{PAGE_DIR}/{self.path}.md"


def load(search_path: Path = ROOT, package: str = PACKAGE) -> griffe.Module:
    """The package as griffe reads it from the source, Google docstrings parsed."""
    loader = griffe.GriffeLoader(search_paths=[str(search_path)],
                                 docstring_parser=griffe.Parser.google)
    module = loader.load(package)
    loader.resolve_aliases(implicit=False, external=False)
    assert isinstance(module, griffe.Module)
    return module


def _defined_public(module: griffe.Module) -> list[griffe.Object | griffe.Alias]:
    """A module's ``__all__`` names, or without one its own public classes and functions."""
    if module.exports is not None:
        return [module[str(name)] for name in module.exports]
    return [member for name, member in module.members.items()
            if not name.startswith("_") and not member.is_alias
            and (member.is_class or member.is_function)]


def _top_level_page(package: griffe.Module, search_path: Path) -> ModulePage:
    """guikit's ``__all__``, each name found where Python says it is defined."""
    sys.path.insert(0, str(search_path))
    try:
        top = importlib.import_module(package.name)
    finally:
        sys.path.remove(str(search_path))
    page = ModulePage(package.name)
    for name in top.__all__:
        value = getattr(top, name)
        module = getattr(value, "__module__", None)
        # Tables such as CATALOG and EXPORTS are documented with their module.
        if name.startswith("__") or module is None or not hasattr(value, "__qualname__"):
            continue
        target = package.modules_collection[f"{module}.{value.__qualname__}"]
        page.names.append(target)
        page.groups.setdefault(module, []).append(target.path)
    return page


def reference_pages(package: griffe.Module, search_path: Path = ROOT,
                    internal: dict[str, str] = INTERNAL,
                    nested: dict[str, list[str]] = NESTED) -> list[ModulePage]:
    """Every reference page, the package's own first."""
    top = _top_level_page(package, search_path)
    on_top = {str(item.path) for item in top.names}
    pages = [top]
    for name, child in sorted(package.members.items()):
        if name.startswith("_") or name in internal or not isinstance(child, griffe.Module):
            continue
        for module in (child, *(child[sub] for sub in nested.get(name, []))):
            page = ModulePage(module.path, _defined_public(module))
            for item in page.names:
                target = str((item.final_target if item.is_alias else item).path)
                if target in on_top:
                    page.elsewhere[item.name] = f"{top.path}.md#{target}"
                else:
                    page.groups.setdefault(module.path, []).append(str(item.path))
            pages.append(page)
    return pages


def _has_docstring(item: griffe.Object | griffe.Alias) -> bool:
    return bool(item.docstring and item.docstring.value.strip())


def missing_docstrings(pages: list[ModulePage], package: griffe.Module) -> list[str]:
    """Every documented module, public name, and public method or property, with no docstring."""
    missing: list[str] = []
    seen: set[str] = set()
    for page in pages:
        module = package.modules_collection[page.path]
        if not _has_docstring(module):
            missing.append(f"{page.path} (the module)")
        for item in page.names:
            target = item.final_target if item.is_alias else item
            shown = f"{page.path}.{item.name}"
            if target.path in seen:
                continue
            seen.add(target.path)
            if not _has_docstring(target):
                missing.append(shown)
            if target.is_class:
                missing += [f"{shown}.{name}" for name, member in target.members.items()
                            if not name.startswith("_") and not member.is_alias
                            and (member.is_function or "property" in member.labels)
                            and not _has_docstring(member)]
    return missing


def page_text(page: ModulePage) -> str:
    """The Markdown of one reference page: the module's docstring, then each name's entry."""
    lines = [f"# `{page.path}`", "", f"::: {page.path}", "    options:",
             "      members: false", "      show_root_heading: false", ""]
    if page.elsewhere:
        shown = ", ".join(f"[`{name}`]({link})" for name, link in page.elsewhere.items())
        lines += [f"Also here, documented with `guikit`'s own names: {shown}.", ""]
    several = len(page.groups) > 1
    for module, paths in page.groups.items():
        if several:
            lines += [f"## `{module}`", ""]
        for path in paths:
            lines += [f"::: {path}", "    options:",
                      f"      heading_level: {3 if several else 2}", ""]
    return "\n".join(lines)


def index_text(pages: list[ModulePage], package: griffe.Module) -> str:
    """The reference's first page: each module and the first line of its docstring."""
    lines = ["# API reference", "",
             "Made from the code's docstrings, one page per public module. "
             "The names on the `guikit` page import from `guikit` itself "
             "(`from guikit import Button`); the others import from their module.", "",
             "| module | what it is |", "|---|---|"]
    for page in pages:
        module = package.modules_collection[page.path]
        summary = module.docstring.value.strip().splitlines()[0] if module.docstring else ""
        lines.append(f"| [`{page.path}`]({page.path}.md) | {summary.replace('|', '/')} |")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ the hooks
_state: dict[str, Any] = {}


def _pages() -> tuple[griffe.Module, list[ModulePage]]:
    if "pages" not in _state:
        package = load()
        _state["package"], _state["pages"] = package, reference_pages(package)
    return _state["package"], _state["pages"]


def on_config(config: Any) -> Any:
    """Put the generated pages into the nav where the ``API reference`` entry stands."""
    _state.clear()
    _, pages = _pages()
    entries = [f"{PAGE_DIR}/index.md", *(
        {f"{page.path}": page.file} for page in pages)]
    for number, item in enumerate(config.nav or []):
        if isinstance(item, dict) and NAV_TITLE in item:
            config.nav[number] = {NAV_TITLE: entries}
    return config


def on_files(files: Any, config: Any) -> Any:
    """Add the reference pages and the changelog; warn of every missing docstring."""
    package, pages = _pages()
    files.append(File.generated(config, f"{PAGE_DIR}/index.md",
                                content=index_text(pages, package)))
    for page in pages:
        files.append(File.generated(config, page.file, content=page_text(page)))
    changelog = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    files.append(File.generated(config, "changelog.md", content=changelog))
    for name in missing_docstrings(pages, package):
        log.warning("public name without a docstring: %s", name)
    return files
