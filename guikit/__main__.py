"""`python -m guikit`: what a bug report needs to say about this install.

It prints guikit's version, Python and the platform, each backend library
guikit can use with its version (or that it is not installed), and the OpenGL
context a guikit window gets: renderer, version, vendor and GLSL version.

Each backend is looked for without importing it (its module's spec, its
distribution's version from the installed metadata): pygame-ce and pysdl2-dll
each bundle an SDL2, and two in one process break. Only the GL probe loads
pysdl2 and PyOpenGL, to open a hidden window (SDL's offscreen driver when there
is no display); `--no-gl` skips it.
"""

from __future__ import annotations

import argparse
import importlib.util
import platform
import sys
from importlib import metadata

import guikit

BACKENDS = (
    ("pysdl2", "sdl2", "the SDL2 backend: windows, events, controllers"),
    ("pysdl2-dll", "sdl2dll", "the SDL2 library pysdl2 loads"),
    ("pygame-ce", "pygame", 'the pygame backend (pip install "guikit[pygame]")'),
    ("PyOpenGL", "OpenGL", "the GL renderer and the SSAO scene"),
    ("numba", "numba", 'the AO baker (pip install "guikit[bake]")'),
)
"""The libraries reported: distribution, the module it installs, what guikit uses it for."""


def installed_version(distribution: str, module: str) -> str | None:
    """The version of a distribution whose module can be imported, else None (not found)."""
    try:
        if importlib.util.find_spec(module) is None:
            return None
        return metadata.version(distribution)
    except (ImportError, ValueError, metadata.PackageNotFoundError):
        return None


def backend_lines() -> list[str]:
    """One line per backend library: its name, its version or "not installed", its use."""
    width = max(len(name) for name, _, _ in BACKENDS)
    return [f"  {name:<{width}}  {installed_version(name, module) or 'not installed':<14} {use}"
            for name, module, use in BACKENDS]


def gl_lines() -> list[str]:
    """The GL context of a hidden guikit window, or one line saying why there is none."""
    try:
        from guikit.backends.sdl import SDLWindow
        from guikit.gl.context import gl_info

        window = SDLWindow("guikit info", (64, 64), vsync=False, visible=False)
    except Exception as error:  # any failure is the answer: the report says what it was
        return [f"  unavailable: {error}"]
    try:
        info = gl_info()
        driver = window.driver or "the desktop's"
    finally:
        window.close()
    return [f"  renderer  {info['renderer']}", f"  version   {info['version']}",
            f"  vendor    {info['vendor']}", f"  GLSL      {info['glsl']}",
            f"  (SDL video driver: {driver})"]


def report(probe_gl: bool = True) -> str:
    """The whole report, as printed."""
    lines = [f"guikit {guikit.__version__}",
             f"Python {platform.python_version()} ({platform.python_implementation()}) "
             f"on {platform.platform()}", "backends:", *backend_lines()]
    if probe_gl:
        lines += ["OpenGL:", *gl_lines()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Print the report; exit status 0 even when GL is unavailable (the report says so)."""
    parser = argparse.ArgumentParser(prog="python -m guikit", description=__doc__.splitlines()[0])
    parser.add_argument("--no-gl", action="store_true", help="do not open a window to probe GL")
    parser.add_argument("--version", action="version", version=f"guikit {guikit.__version__}")
    args = parser.parse_args(argv)
    print(report(probe_gl=not args.no_gl))
    return 0


if __name__ == "__main__":
    sys.exit(main())
