"""Checks for a current OpenGL context, so a missing one is a clear error, not a crash.

With no current context, libglvnd routes GL calls to no-op stubs and PyOpenGL
may dereference null pointers; either way the failure shows up far from its
cause. Every wrapper constructor calls `require_context()` first.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys
from collections.abc import Callable
from functools import cache

from guikit.errors import GLContextError, GLUnavailableError

__all__ = ["GLContextError", "GLUnavailableError", "gl_info", "has_current_context",
           "require_context"]


def _current_context_getter(libname: str, symbol: str) -> Callable[[], int] | None:
    path = ctypes.util.find_library(libname)
    if path is None:
        return None
    try:
        lib = ctypes.CDLL(path)
        func = getattr(lib, symbol)
    except (OSError, AttributeError):
        return None
    func.restype = ctypes.c_void_p
    func.argtypes = []
    return func


@cache
def _getters() -> tuple[Callable[[], int], ...]:
    if sys.platform == "win32":
        candidates = [("opengl32", "wglGetCurrentContext")]
    elif sys.platform == "darwin":
        candidates = [("OpenGL", "CGLGetCurrentContext")]
    else:
        candidates = [("EGL", "eglGetCurrentContext"), ("GLX", "glXGetCurrentContext"),
                      ("GL", "glXGetCurrentContext")]
    found = (_current_context_getter(lib, sym) for lib, sym in candidates)
    return tuple(getter for getter in found if getter is not None)


def has_current_context() -> bool:
    """True when this thread has a current OpenGL context (EGL, GLX, WGL or CGL).

    Where none of the platform's context libraries can be found the check cannot
    be made, and it answers True so that exotic platforms are not locked out.
    """
    getters = _getters()
    if not getters:
        return True
    return any(getter() for getter in getters)


def require_context(what: str = "this GL call") -> None:
    """Raise `GLContextError` unless an OpenGL context is current.

    Args:
        what: what needed the context, for the error message.

    Raises:
        GLContextError: when no context is current on this thread.
    """
    if not has_current_context():
        raise GLContextError(
            f"{what} needs a current OpenGL context, and there is none: open a window first "
            "(guikit.app.Application or guikit.backends.sdl.SDLWindow) or make your own "
            "context current"
        )


def gl_info() -> dict[str, str]:
    """Version, renderer, vendor and GLSL version strings of the current context."""
    from OpenGL import GL

    require_context("gl_info()")

    def text(name: int) -> str:
        value = GL.glGetString(name)
        return value.decode("utf-8", "replace") if value else "?"

    return {
        "version": text(GL.GL_VERSION),
        "renderer": text(GL.GL_RENDERER),
        "vendor": text(GL.GL_VENDOR),
        "glsl": text(GL.GL_SHADING_LANGUAGE_VERSION),
    }
