"""Packaging: the sdist and wheel carry every asset and nothing generic; the installed demo
runs from a fresh virtual environment outside the checkout; optional extras say what to install.

The wheel test builds the sdist from a copy of the checkout, the wheel from that sdist,
installs it with --no-deps into a new venv in a temporary folder, and gives that venv this
interpreter's installed dependencies (numpy, pysdl2, PyOpenGL...) through a .pth file, so
it needs no network and runs in seconds. A .pth line only adds a folder to sys.path: the
checkout's own editable install (a finder hooked in by a .pth inside that folder) is not
carried over, so guikit is imported from the wheel.
"""

from __future__ import annotations

import ast
import email
import email.message
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import textwrap
import tomllib
import zipfile
from pathlib import Path

import pytest
from packaging.specifiers import SpecifierSet

ROOT = Path(__file__).resolve().parents[2]
DEMO_FOLDERS = ("demo", "states")

BLOCK_NUMBA = textwrap.dedent("""\
    import sys

    class _NoNumba:
        def find_spec(self, name, path=None, target=None):
            if name == "numba" or name.startswith("numba."):
                raise ModuleNotFoundError(f"No module named {name!r}", name=name)
            return None

    sys.meta_path.insert(0, _NoNumba())
    """)
"""Prepended to a subprocess's code: numba cannot be imported, as if not installed."""


def _env() -> dict[str, str]:
    return {**os.environ, "SDL_VIDEODRIVER": "offscreen", "PYOPENGL_PLATFORM": "egl"}


def _python(code: str, *args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          timeout=120, cwd=cwd, env=_env())


# ------------------------------------------------------------------ import layout
def _absolute_demo_imports(path: Path) -> list[str]:
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        names = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        found += [f"{path.relative_to(ROOT)}:{node.lineno} imports {name}" for name in names
                  if name.split(".")[0] in DEMO_FOLDERS]
    return found


def test_demo_and_states_reach_each_other_without_their_checkout_names():
    # Installed, demo/ is guikit_demo and states/ is guikit_demo.states: an absolute
    # "from states.x import" works in the checkout but breaks the wheel, or worse, imports
    # a user's own states.py. Relative imports work under both names.
    offenders = [line for folder in DEMO_FOLDERS for path in sorted((ROOT / folder).rglob("*.py"))
                 for line in _absolute_demo_imports(path)]
    assert offenders == []


def test_guikit_never_imports_the_demo():
    offenders = []
    for path in sorted((ROOT / "guikit").rglob("*.py")):
        offenders += _absolute_demo_imports(path)
        offenders += [f"{path}: guikit_demo" for line in path.read_text("utf-8").splitlines()
                      if line.lstrip().startswith(("import guikit_demo", "from guikit_demo"))]
    assert offenders == []


# --------------------------------------------------------------------- extras
def test_python_m_guikit_bake_without_numba_names_the_extra_in_one_line():
    code = BLOCK_NUMBA + "import runpy\nrunpy.run_module('guikit.bake', run_name='__main__')\n"
    helped = _python(code, "--help")
    assert helped.returncode == 0 and 'pip install "guikit[bake]"' in helped.stdout
    result = _python(code, "mesh.obj")
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        'guikit.bake (the AO baker) needs numba, which is not installed: '
        'pip install "guikit[bake]"']


def test_guikit_bake_imports_without_numba_and_its_names_say_what_to_install():
    code = BLOCK_NUMBA + textwrap.dedent("""\
        import guikit.bake
        from guikit.extras import MissingExtraError
        try:
            guikit.bake.Octree
        except MissingExtraError as error:
            print(error)
        """)
    result = _python(code)
    assert result.returncode == 0, result.stderr
    assert 'pip install "guikit[bake]"' in result.stdout


def test_the_baked_ao_mode_is_skipped_without_numba_with_one_log_line():
    code = BLOCK_NUMBA + textwrap.dedent("""\
        import logging
        logging.basicConfig(level=logging.WARNING, format="%(message)s")
        from demo.game.actions import Action
        from demo.game.game_scene import GameScene
        scene = GameScene()
        seen = []
        for _ in range(10):
            scene.handle_action(Action.NEXT_AO_MODE)
            seen.append(scene.mode)
        scene.set_mode("baked")
        seen.append(scene.mode)
        print(" ".join(seen))
        """)
    result = _python(code)
    assert result.returncode == 0, result.stderr
    modes = result.stdout.split()
    assert "baked" not in modes
    assert {"ssao", "crytek", "gtao", "off"} <= set(modes)
    assert result.stderr.strip().splitlines() == [
        'AO mode "baked" needs numba, which is not installed: pip install "guikit[bake]"; '
        'skipping that mode']


def test_the_capture_of_the_baked_mode_without_numba_is_one_line(tmp_path):
    code = BLOCK_NUMBA + ("import runpy, sys\n"
                          f"sys.argv = ['capture', '--out', {str(tmp_path / 'out')!r}, "
                          "'--mode', 'baked']\n"
                          "runpy.run_module('demo.capture', run_name='__main__')\n")
    result = _python(code)
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [
        'AO mode "baked" needs numba, which is not installed: pip install "guikit[bake]"']
    assert not (tmp_path / "out").exists()


def test_with_numba_the_baked_mode_is_in_the_cycle():
    from guikit.scene.baked import available_modes

    assert "baked" in available_modes()


# --------------------------------------------------------------- sdist and wheel
def _copy_checkout(target: Path) -> Path:
    ignore = shutil.ignore_patterns(".git", ".ci-venv", ".venv", "venv", "build", "dist",
                                    "*.egg-info", "__pycache__", ".pytest_cache", ".ruff_cache",
                                    "out", "screenshots", ".cache")
    shutil.copytree(ROOT, target, ignore=ignore)
    return target


def _build(source: Path, out: Path) -> tuple[Path, Path]:
    """`python -m build` of a checkout: its sdist, then the wheel built from that sdist.

    Without build isolation: the test extra installs the build backend, so nothing is
    downloaded and the build takes seconds.
    """
    result = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir",
                             str(out), str(source)], capture_output=True, text=True,
                            timeout=600, env=_env())
    assert result.returncode == 0, (result.stdout + result.stderr)[-3000:]
    (sdist,), (wheel,) = sorted(out.glob("*.tar.gz")), sorted(out.glob("*.whl"))
    return sdist, wheel


def _assets() -> set[str]:
    """Every file the installed package needs besides Python modules, relative to guikit/."""
    package = ROOT / "guikit"
    return {path.relative_to(package).as_posix()
            for folder in ("data", "shaders") for path in (package / folder).rglob("*")
            if path.is_file() and "__pycache__" not in path.parts} | {"py.typed"}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """One build for the whole session: the folder, the sdist, the wheel."""
    tmp = tmp_path_factory.mktemp("packaging")
    sdist, wheel = _build(_copy_checkout(tmp / "checkout"), tmp / "dist")
    return tmp, sdist, wheel


def test_the_sdist_ships_the_package_and_what_its_tests_need(built):
    _, sdist, _ = built
    with tarfile.open(sdist) as archive:
        names = {name.split("/", 1)[1] for name in archive.getnames() if "/" in name}
    assert not any(name.startswith((".ci/", "build/")) or "__pycache__" in name for name in names)
    assert {"setup.py", "pyproject.toml", "README.md", "CHANGELOG.md", "mkdocs.yml",
            "demo/__main__.py", "states/__init__.py", "tests/conftest.py",
            "docs/themes.md", "docs/hooks/reference.py"} <= names
    assert {f"guikit/{asset}" for asset in _assets()} <= names
    examples = {f"examples/{path.name}" for path in (ROOT / "examples").glob("*.py")}
    assert examples and examples <= names


def test_twine_check_passes_on_the_sdist_and_the_wheel(built):
    _, sdist, wheel = built
    result = subprocess.run([sys.executable, "-m", "twine", "check", "--strict", str(sdist),
                             str(wheel)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.count("PASSED") == 2


def _wheel_metadata(wheel: Path) -> email.message.Message:
    with zipfile.ZipFile(wheel) as archive:
        name = next(n for n in archive.namelist() if n.endswith(".dist-info/METADATA"))
        return email.message_from_bytes(archive.read(name))


def test_the_version_is_written_once_and_the_build_reads_it(built):
    import guikit

    _, sdist, wheel = built
    project = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert _wheel_metadata(wheel)["Version"] == guikit.__version__
    assert sdist.name == f"guikit-{guikit.__version__}.tar.gz"
    written = [path for path in ("README.md", "setup.py", "docs/index.md")
               if guikit.__version__ in (ROOT / path).read_text("utf-8")]
    assert written == []


def test_the_python_classifiers_are_the_pythons_requires_python_allows(built):
    _, _, wheel = built
    metadata = _wheel_metadata(wheel)
    allowed = SpecifierSet(metadata["Requires-Python"])
    listed = sorted(int(c.rsplit(".", 1)[1]) for c in metadata.get_all("Classifier")
                    if re.fullmatch(r"Programming Language :: Python :: 3\.\d+", c))
    assert listed and all(f"3.{minor}" in allowed for minor in listed)
    assert f"3.{listed[0] - 1}" not in allowed  # the oldest allowed Python is listed
    assert listed == list(range(listed[0], listed[-1] + 1))  # and none between is skipped
    assert "Programming Language :: Python :: 3 :: Only" in metadata.get_all("Classifier")
    urls = dict(url.split(", ", 1) for url in metadata.get_all("Project-URL"))
    assert {"Homepage", "Documentation", "Source", "Issues", "Changelog"} <= set(urls)
    assert all(url.startswith("https://") for url in urls.values())
    assert {"gui", "game", "sdl2", "opengl"} <= set(metadata["Keywords"].split(","))


def test_the_sdist_runs_its_own_tests(built):
    # Unpacked, the sdist is a checkout of its own: some of its tests, run there, import
    # guikit from there and find the docs and examples they read.
    tmp, sdist, _ = built
    unpacked = tmp / "unpacked"
    with tarfile.open(sdist) as archive:
        archive.extractall(unpacked, filter="data")
    (source,) = unpacked.iterdir()
    env = {key: value for key, value in _env().items() if key != "PYTHONPATH"}
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
         "tests/theme/test_theme_docs.py", "tests/project/test_docs_site.py",
         "tests/project/test_python_m_guikit.py"],
        capture_output=True, text=True, timeout=300, cwd=source, env=env)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert re.search(r"\b\d+ passed\b", result.stdout) and "failed" not in result.stdout
    where = subprocess.run([sys.executable, "-c", "import guikit; print(guikit.__file__)"],
                           capture_output=True, text=True, cwd=source, env=env, check=True)
    assert Path(where.stdout.strip()).is_relative_to(source)


def test_the_wheel_has_only_guikit_names_and_every_asset(built):
    _, _, wheel = built
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        entry_points = archive.read(next(n for n in names if n.endswith("entry_points.txt")))
    top_level = {name.split("/")[0] for name in names}
    assert all(name.startswith("guikit") for name in top_level), top_level
    assert {"guikit", "guikit_demo"} <= top_level
    assert {f"guikit/{asset}" for asset in _assets()} <= names
    assert "guikit/data/meshes/knot.obj" in names
    for module in sorted((ROOT / "states").rglob("*.py")):
        assert f"guikit_demo/states/{module.relative_to(ROOT / 'states').as_posix()}" in names
    for module in sorted((ROOT / "demo").rglob("*.py")):
        assert f"guikit_demo/{module.relative_to(ROOT / 'demo').as_posix()}" in names
    assert b"guikit-demo = guikit_demo.__main__:main" in entry_points


@pytest.fixture(scope="module")
def installed(built):
    """A fresh venv outside the checkout with the wheel installed, and a hostile working folder."""
    tmp, _, wheel = built
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=120)
    python = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
                    "--no-deps", "--no-index", str(wheel)], check=True, timeout=300)
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True, check=True).stdout
    paths = dict.fromkeys([sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]])
    (Path(site.strip()) / "guikit-test-dependencies.pth").write_text("\n".join(paths) + "\n")
    play = tmp / "play"
    play.mkdir()
    for name in ("states.py", "demo.py"):  # a user's own modules of the generic names
        (play / name).write_text("raise ImportError('the user\\'s own module was imported')\n")
    return venv, play


def _run_installed(installed, *command: str) -> subprocess.CompletedProcess[str]:
    venv, play = installed
    env = {key: value for key, value in _env().items() if key != "PYTHONPATH"}
    program = str(venv / "bin" / command[0]) if command[0] != "python" else str(venv / "bin" /
                                                                                "python")
    return subprocess.run([program, *command[1:]], capture_output=True, text=True,
                          timeout=180, cwd=play, env=env)


def test_the_installed_demo_names_itself(installed):
    result = _run_installed(installed, "guikit-demo", "--help")
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage: guikit-demo ")
    result = _run_installed(installed, "python", "-m", "guikit_demo", "--help")
    assert result.stdout.startswith("usage: python -m guikit_demo ")


def test_the_installed_demo_runs_beside_a_users_states_py(installed):
    _, play = installed
    for command in (("guikit-demo",), ("python", "-m", "guikit_demo")):
        shot = play / f"{command[0]}.png"
        result = _run_installed(installed, *command, "--headless", "--frames", "3",
                                "--screenshot", str(shot), "--config-dir", str(play / "config"))
        assert result.returncode == 0, result.stderr
        assert "the user's own module" not in result.stderr
        assert shot.stat().st_size > 0
    where = _run_installed(installed, "python", "-c",
                           "import guikit, guikit_demo.states as s; print(guikit.__file__); "
                           "print(s.__file__)")
    assert where.returncode == 0, where.stderr
    for line in where.stdout.split():
        assert "site-packages" in line and str(ROOT) not in line


def test_the_installed_scene_loads_its_knot_mesh(installed):
    _, play = installed
    result = _run_installed(installed, "python", "-m", "guikit_demo.capture", "--size", "96x54",
                            "--out", str(play / "capture"))
    assert result.returncode == 0, result.stderr
    assert "cannot load the centre mesh" not in result.stderr
    check = _run_installed(installed, "python", "-c",
                           "from guikit.scene.scene import demo_scene; "
                           "knot = next(o for o in demo_scene().objects if o.name == 'knot'); "
                           "print(knot.mesh.indices.size // 3)")
    assert check.returncode == 0, check.stderr
    assert "cannot load the centre mesh" not in check.stderr
    assert int(check.stdout) == 20480  # the knot's triangles, not the stand-in sphere's


def test_an_example_runs_from_the_installed_wheel_outside_the_checkout(installed):
    _, play = installed
    example = play / "custom_widget.py"
    shutil.copy(ROOT / "examples" / "custom_widget.py", example)
    shot = play / "custom_widget.png"
    result = _run_installed(installed, "python", str(example), "--headless", "--frames", "3",
                            "--screenshot", str(shot))
    assert result.returncode == 0, result.stderr[-3000:]
    assert shot.stat().st_size > 0


def test_python_m_guikit_in_the_installed_wheel_reports_version_backends_and_gl(installed):
    import guikit

    result = _run_installed(installed, "python", "-m", "guikit")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == f"guikit {guikit.__version__}"
    for name in ("pysdl2", "pygame-ce", "PyOpenGL", "numba"):
        assert any(line.split()[:1] == [name] for line in lines), name
    renderer = next(line for line in lines if line.strip().startswith("renderer"))
    assert len(renderer.split()) > 1  # llvmpipe here; the GPU's name on a desktop
