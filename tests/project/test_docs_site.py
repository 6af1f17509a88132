"""The documentation site: every public name has a reference entry with a docstring, every
page is in the nav, and the pages' own code runs.

`mkdocs build --strict` (in .ci/run) renders the site and fails on a broken reference or a
dead link; these tests check, in a second or two and without rendering, what the reference
hook (docs/hooks/reference.py) decides: which names are public, that each has a page, and
that its missing-docstring check finds what it must.
"""

from __future__ import annotations

import importlib.util
import re
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

import guikit

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"


def _hook():
    spec = importlib.util.spec_from_file_location("docs_reference_hook",
                                                  DOCS / "hooks" / "reference.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


hook = _hook()


@pytest.fixture(scope="module")
def site():
    package = hook.load()
    return package, hook.reference_pages(package)


def _nav_files(items) -> list[str]:
    found = []
    for item in items:
        value = next(iter(item.values())) if isinstance(item, dict) else item
        found += _nav_files(value) if isinstance(value, list) else [value]
    return found


class _Loader(yaml.SafeLoader):
    """mkdocs.yml's tags (none today) would need mkdocs; the nav needs none."""


def _config() -> dict:
    return yaml.load((ROOT / "mkdocs.yml").read_text("utf-8"), Loader=_Loader)


# ---------------------------------------------------------------- the reference
def test_every_name_guikit_exports_has_an_entry_on_the_guikit_page(site):
    _, pages = site
    top = pages[0]
    assert top.path == "guikit"
    shown = {path.rsplit(".", 1)[1] for paths in top.groups.values() for path in paths}
    # Tables (CATALOG, EXPORTS) are documented with their module, not as entries.
    assert shown == {name for name in guikit.__all__ if not name.startswith("__")
                     and hasattr(getattr(guikit, name), "__qualname__")}
    assert {"CATALOG", "EXPORTS"} <= set(guikit.__all__)
    assert "::: guikit.gui.button.Button" in hook.page_text(top)


def test_every_public_module_has_a_page_and_the_internal_ones_say_why(site):
    package, pages = site
    paths = {page.path for page in pages}
    children = {name for name, child in package.members.items()
                if not name.startswith("_") and isinstance(child, hook.griffe.Module)}
    for name in children:
        assert f"guikit.{name}" in paths or hook.INTERNAL.get(name), name
    assert {"guikit.theme", "guikit.text", "guikit.backends.sdl", "guikit.backends.pygame",
            "guikit.render.gl", "guikit.testing", "guikit.states"} <= paths


def test_a_name_exported_twice_gets_one_entry_and_a_link(site):
    _, pages = site
    (states,) = [page for page in pages if page.path == "guikit.states"]
    assert states.elsewhere["StateStack"] == "guikit.md#guikit.states.StateStack"
    assert "guikit.states.StateStack" not in {
        path for paths in states.groups.values() for path in paths}
    assert "[`StateStack`](guikit.md#guikit.states.StateStack)" in hook.page_text(states)


def test_no_public_name_lacks_a_docstring(site):
    package, pages = site
    assert hook.missing_docstrings(pages, package) == []


def test_the_docstring_check_finds_each_kind_of_gap(tmp_path):
    source = tmp_path / "toykit"
    (source / "widgets").mkdir(parents=True)
    (source / "__init__.py").write_text(textwrap.dedent('''\
        """A toy package."""
        __all__ = ["Knob", "__version__"]
        __version__ = "1"
        from toykit.widgets.knob import Knob
        '''))
    (source / "widgets" / "__init__.py").write_text('"""Widgets."""\n')
    (source / "widgets" / "knob.py").write_text(textwrap.dedent('''\
        """The knob."""
        class Knob:
            """A knob."""
            def turn(self):
                pass
            def _private(self):
                pass
            @property
            def angle(self):
                return 0
        '''))
    (source / "tools.py").write_text(textwrap.dedent('''\
        """Tools, with no __all__: its own classes and functions are public."""
        from toykit.widgets.knob import Knob as Imported
        def spin():
            pass
        def documented():
            """Has one."""
        def _hidden():
            pass
        '''))
    (source / "bare.py").write_text("def nothing():\n    '''Documented.'''\n")
    package = hook.load(tmp_path, "toykit")
    pages = hook.reference_pages(package, tmp_path, internal={"widgets": "toy"}, nested={})
    assert [page.path for page in pages] == ["toykit", "toykit.bare", "toykit.tools"]
    assert hook.missing_docstrings(pages, package) == [
        "toykit.Knob.turn", "toykit.Knob.angle", "toykit.bare (the module)", "toykit.tools.spin"]


# ---------------------------------------------------------------------- the pages
def test_every_page_is_in_the_nav_and_every_nav_entry_exists():
    config = _config()
    nav = _nav_files(config["nav"])
    generated = {"reference/index.md", "changelog.md"}
    assert set(nav) - generated <= {p.relative_to(DOCS).as_posix() for p in DOCS.glob("*.md")}
    assert {p.name for p in DOCS.glob("*.md")} <= set(nav)
    assert "hooks/reference.py" in config["hooks"][0] and config["strict"] is True
    for guide in ("getting-started.md", "architecture.md", "widgets.md", "layout.md",
                  "focus-and-input.md", "rendering.md", "themes.md", "text.md", "states.md",
                  "embedding.md",
                  "testing.md", "ssao.md", "bake.md", "robustness.md", "writing-a-widget.md",
                  "gallery.md"):
        assert guide in nav, guide


def _python_blocks(page: str) -> list[str]:
    text = (DOCS / page).read_text("utf-8")
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


@pytest.mark.parametrize("page", ["getting-started.md", "writing-a-widget.md"])
def test_the_pages_code_runs_as_written(page, monkeypatch, tmp_path):
    # Each page's blocks run in order in one namespace, as a reader pastes them.
    monkeypatch.chdir(tmp_path)
    blocks = _python_blocks(page)
    assert blocks
    namespace: dict = {"__name__": page}
    for block in blocks:
        exec(compile(block, str(DOCS / page), "exec", dont_inherit=True), namespace)
