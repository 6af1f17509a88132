"""`python -m guikit`: the version, the backends found, the GL renderer, for bug reports."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from importlib import metadata

import guikit

BLOCK_NUMBA = textwrap.dedent("""\
    import sys

    class _NoNumba:
        def find_spec(self, name, path=None, target=None):
            if name == "numba" or name.startswith("numba."):
                raise ModuleNotFoundError(f"No module named {name!r}", name=name)
            return None

    sys.meta_path.insert(0, _NoNumba())
    """)


def _run(*args: str, code: str | None = None, **env: str) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, "-m", "guikit", *args] if code is None else [
        sys.executable, "-c", code, *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=60,
                          env={**os.environ, "SDL_VIDEODRIVER": "offscreen",
                               "PYOPENGL_PLATFORM": "egl", **env})


def test_it_prints_the_version_each_backend_and_the_gl_renderer():
    result = _run()
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0] == f"guikit {guikit.__version__}"
    assert lines[1].startswith("Python 3.")
    for distribution in ("pysdl2", "pysdl2-dll", "pygame-ce", "PyOpenGL", "numba"):
        (line,) = [line for line in lines if line.split()[:1] == [distribution]]
        assert line.split()[1] == metadata.version(distribution)
    fields = dict(line.split(None, 1) for line in lines[lines.index("OpenGL:") + 1:]
                  if not line.strip().startswith("("))
    assert set(fields) == {"renderer", "version", "vendor", "GLSL"}
    assert "llvmpipe" in fields["renderer"] or "Mesa" not in fields["vendor"]
    major, minor = fields["version"].split()[0].split(".")[:2]
    assert (int(major), int(minor)) >= (3, 3)


def test_a_missing_backend_is_reported_as_not_installed():
    code = BLOCK_NUMBA + "import runpy\nrunpy.run_module('guikit', run_name='__main__')\n"
    result = _run("--no-gl", code=code)
    assert result.returncode == 0, result.stderr
    (line,) = [line for line in result.stdout.splitlines() if line.split()[:1] == ["numba"]]
    assert line.split()[1:3] == ["not", "installed"]
    assert "OpenGL:" not in result.stdout


def test_no_gl_driver_is_one_line_of_the_report_and_not_a_crash():
    result = _run(SDL_VIDEODRIVER="no-such-driver")
    assert result.returncode == 0, result.stderr
    tail = result.stdout.splitlines()[-2:]
    assert tail[0] == "OpenGL:"
    assert tail[1].startswith("  unavailable: SDL could not start its video system")


def test_the_report_without_gl_loads_no_backend():
    code = ("import sys\nfrom guikit.__main__ import report\nreport(probe_gl=False)\n"
            "print(sorted(m for m in ('sdl2', 'pygame', 'OpenGL', 'numba') if m in sys.modules))")
    result = _run(code=code)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_version_option():
    result = _run("--version")
    assert result.stdout.strip() == f"guikit {guikit.__version__}"
