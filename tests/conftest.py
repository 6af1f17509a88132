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
# The UI renderer checks every GL call under test (it calls raw entry points otherwise).
os.environ.setdefault("GUIKIT_GL_DEBUG", "1")
# The demo starts in the system's language when it has it: the suite reads English
# captions, whatever the language of the machine it runs on.
os.environ["LANGUAGE"] = "en"

# PyOpenGL logs, with the exception as an argument, that OpenGL_accelerate is not
# installed, when guikit's GL modules first import it. pytest keeps each test's log
# records for the session, and that exception's frames would keep the first GL test's
# locals (a whole Application) alive: so the import happens here, outside any test.
import OpenGL.acceleratesupport  # noqa: F401


@pytest.fixture(autouse=True)
def _english_after_each_test() -> Iterator[None]:
    """The language is the process's: a test that switched it hands English on."""
    yield
    from guikit import i18n

    if i18n.current_language() != i18n.SOURCE_LANGUAGE:
        i18n.set_language(i18n.SOURCE_LANGUAGE)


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
    _reset_gl_state()
    return _gl_window


def _reset_gl_state() -> None:
    """Put back GL's default state, so one test's leftovers cannot decide another's pixels."""
    from OpenGL import GL

    for capability in (GL.GL_BLEND, GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE,
                       GL.GL_STENCIL_TEST):
        GL.glDisable(capability)
    GL.glColorMask(True, True, True, True)
    GL.glDepthMask(True)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glBlendFunc(GL.GL_ONE, GL.GL_ZERO)
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glActiveTexture(GL.GL_TEXTURE0)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--fuzz-long", action="store_true", default=False,
                     help="run the fuzz tests about a hundred times longer (see fuzz_support)")


def pytest_configure(config: pytest.Config) -> None:
    if config.getoption("--fuzz-long"):
        # The fuzz tests read it when they run (tests/fuzz_support.py).
        os.environ["GUIKIT_FUZZ_LONG"] = "1"


# The suite runs in a process per core (pytest-xdist, `-n auto --dist loadgroup` in
# pyproject). Each test file stays in one process, so its module fixtures are made once.
# The tests that run the baker's numba kernels form one group: on a fresh clone the
# kernels take minutes to compile, and two processes compiling them at once would spend
# both cores on it (and time out each other's bakes).
_BAKE_KERNEL_TESTS = ("bake/", "scene/test_ssao_render.py", "demo/test_game_play.py")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    root = config.rootpath / "tests"
    for item in items:
        path = item.path.relative_to(root).as_posix() if item.path.is_relative_to(root) \
            else str(item.path)
        group = "bake kernels" if path.startswith(_BAKE_KERNEL_TESTS) else path
        item.add_marker(pytest.mark.xdist_group(group))
