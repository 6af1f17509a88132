"""Packaging promises: what `import guikit` loads, the demo's command line, package data."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from importlib import resources
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_python(*args: str, env: dict | None = None, timeout: int = 120):
    full_env = {**os.environ, **(env or {})}
    return subprocess.run([sys.executable, *args], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT, env=full_env)


def test_import_guikit_loads_no_sdl_pygame_or_opengl():
    code = (
        "import sys, guikit, guikit.events\n"
        "for name in ('Component', 'Container', 'Label', 'Button', 'State', 'StateStack',"
        " 'KeyBindings'):\n"
        "    getattr(guikit, name)\n"
        "print(sorted(m for m in ('sdl2', 'pygame', 'OpenGL') if m in sys.modules))\n"
    )
    result = run_python("-c", code)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_shaders_and_font_are_package_data():
    package = resources.files("guikit")
    assert (package / "shaders" / "fullscreen.vert.glsl").is_file()
    assert (package / "data" / "fonts" / "DejaVuSans.ttf").is_file()
    assert (package / "data" / "fonts" / "LICENSE-DejaVu.txt").is_file()
    assert (package / "py.typed").is_file()


def test_demo_headless_writes_a_1280x720_screenshot(tmp_path):
    out = tmp_path / "out.png"
    result = run_python("-m", "demo", "--headless", "--frames", "60", "--screenshot", str(out),
                        "--config-dir", str(tmp_path / "config"))
    assert result.returncode == 0, result.stderr
    from guikit.imageio import load_image

    image = load_image(out)
    assert image.shape == (720, 1280, 4)
    assert image[:, :, :3].std() > 1.0  # a drawn screen, not a blank buffer


def test_malformed_size_is_an_argparse_error():
    result = run_python("-m", "demo", "--headless", "--size", "big")
    assert result.returncode == 2
    assert "size must look like 1280x720" in result.stderr


def test_no_gl_driver_gives_one_clear_line():
    result = run_python("-m", "demo", "--frames", "1", env={"SDL_VIDEODRIVER": "dummy"})
    assert result.returncode == 1
    lines = [line for line in result.stderr.splitlines() if line.startswith("guikit demo:")]
    assert len(lines) == 1, result.stderr
    assert "libegl1" in lines[0] and "Traceback" not in result.stderr


@pytest.mark.parametrize("module", ["guikit.bake", "guikit.gui", "guikit.states", "guikit.input"])
def test_library_modules_need_no_gl(module):
    result = run_python("-c", f"import sys, {module}; "
                        "print([m for m in ('sdl2','pygame','OpenGL') if m in sys.modules])")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


# -- the public API as type checkers see it -------------------------------------------------


def _type_checking_imports(path: Path) -> dict[str, str]:
    """name -> module of every `from m import name` under `if TYPE_CHECKING:`."""
    tree = ast.parse(path.read_text())
    found: dict[str, str] = {}
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) \
                and node.test.id == "TYPE_CHECKING":
            for item in node.body:
                if isinstance(item, ast.ImportFrom):
                    for alias in item.names:
                        found[alias.asname or alias.name] = item.module or ""
    return found


def _literal_all(path: Path) -> list[str]:
    tree = ast.parse(path.read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            return list(ast.literal_eval(node.value))
    raise AssertionError(f"{path} has no literal __all__")


def test_the_lazy_widget_exports_are_declared_for_type_checkers():
    from guikit.gui import EXPORTS

    init = ROOT / "guikit" / "gui" / "__init__.py"
    declared = _type_checking_imports(init)
    assert {name: module for name, module in declared.items() if name != "CATALOG"} == EXPORTS
    names = _literal_all(init)
    assert sorted(names) == sorted([*EXPORTS, "CATALOG", "EXPORTS"])
    assert len(set(names)) == len(names)


def test_guikit_declares_its_own_exports_and_every_widget_for_type_checkers():
    import guikit
    from guikit import gui

    init = ROOT / "guikit" / "__init__.py"
    declared = _type_checking_imports(init)
    own = {name: module for name, module in guikit._OWN_EXPORTS.items()}
    assert {name: module for name, module in declared.items() if name != "*"} == own
    assert declared.get("*") == "guikit.gui", "the widgets come from guikit.gui's __all__"
    assert guikit.__all__ == [*_literal_all(init), *gui.__all__]
    assert sorted(_literal_all(init)) == sorted([*own, "__version__"])
    for name in guikit.__all__:
        assert getattr(guikit, name) is not None


def test_the_renamed_clashing_names_keep_their_old_names_with_a_warning():
    from guikit import events, resources

    with pytest.warns(DeprecationWarning, match="guikit.events.TextTyped"):
        assert events.TextInput is events.TextTyped
    with pytest.warns(DeprecationWarning, match="guikit.resources.Picture"):
        assert resources.Image is resources.Picture
    with pytest.raises(AttributeError, match="TextInputs"):
        events.TextInputs  # noqa: B018
