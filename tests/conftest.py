"""Shared fixtures: a real offscreen OpenGL context for every GL test.

The context comes from SDL's offscreen video driver (EGL, Mesa llvmpipe on a
machine with no GPU). When it cannot be made the GL tests fail, loudly: a
skipped GL test would let a broken renderer pass CI.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")


@pytest.fixture(scope="session")
def _gl_window() -> Iterator[object]:
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("guikit tests", (256, 256), headless=True, vsync=False)
    try:
        yield window
    finally:
        window.close()


@pytest.fixture
def gl_context(_gl_window):
    """A current GL 3.3+ core context (an offscreen SDL window, shared by the session).

    Each test gets it made current again, since a test may open and close an
    Application of its own, which leaves no context current.
    """
    _gl_window.make_current()
    return _gl_window
