"""The GL calls a per-frame hot path makes, with or without PyOpenGL's error check.

PyOpenGL checks for errors after every call, its raw entry points
(`OpenGL.raw.GL`) included: each call is followed by a ``glGetError`` through
Python, which costs several microseconds, and a UI frame makes dozens of
calls. `gl_calls(debug)` hands out the same names either way:

* ``debug=True``: PyOpenGL's raw entry points, each call checked (``GLError`` is
  raised at the call that failed), and an argument the unchecked call could not
  pass (a numpy integer, a float for an integer) raises TypeError;
* ``debug=False``: the same driver functions as plain ctypes function
  pointers, with no check after them. Arguments are the raw ones either way
  (plain ints and floats, ``ctypes`` pointers and buffers); unchecked, a function
  whose arguments are all 32-bit integers or buffers is called without ctypes
  argument types (half the cost of a call), so it takes Python ints, not numpy's.

`debug_default()` reads ``GUIKIT_GL_DEBUG`` (the test suite sets it), so the
tests run every frame with the checks while a game runs without them. Making
the namespace needs a current context (entry points resolve through it).
"""

from __future__ import annotations

import ctypes
import os
from functools import cache
from types import SimpleNamespace
from typing import Any

from OpenGL.raw.GL.VERSION import (
    GL_1_0,
    GL_1_1,
    GL_1_3,
    GL_1_4,
    GL_1_5,
    GL_2_0,
    GL_3_0,
    GL_3_1,
    GL_3_3,
    GL_4_2,
)

# (raw module, names) of every call made per frame.
_ENTRY_POINTS = (
    (GL_1_0, ("glClear", "glClearColor", "glEnable", "glDisable", "glIsEnabled", "glScissor",
              "glViewport", "glColorMask", "glBlendFunc", "glDepthFunc", "glDepthMask",
              "glPixelStorei", "glGetIntegerv", "glGetBooleanv", "glGetFloatv",
              "glPolygonMode")),
    (GL_1_1, ("glDrawArrays", "glBindTexture")),
    (GL_1_3, ("glActiveTexture",)),
    (GL_1_4, ("glBlendEquation", "glBlendFuncSeparate")),
    (GL_1_5, ("glBindBuffer", "glBufferData", "glBufferSubData")),
    (GL_2_0, ("glUseProgram", "glUniform2f", "glUniform4fv", "glEnableVertexAttribArray",
              "glVertexAttribPointer", "glBlendEquationSeparate")),
    (GL_3_0, ("glBindFramebuffer", "glBlitFramebuffer", "glBindVertexArray")),
    (GL_3_1, ("glDrawArraysInstanced",)),
    (GL_3_3, ("glVertexAttribDivisor", "glBindSampler")),
    (GL_4_2, ("glDrawArraysInstancedBaseInstance",)),
)


def default_calls() -> SimpleNamespace:
    """`gl_calls` as the environment asks (`debug_default`, read on the first call)."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = gl_calls(debug_default())
    return _DEFAULT


_DEFAULT: SimpleNamespace | None = None


def debug_default() -> bool:
    """True when the environment asks for checked GL calls (``GUIKIT_GL_DEBUG=1``)."""
    return os.environ.get("GUIKIT_GL_DEBUG", "").strip().lower() in ("1", "true", "yes", "on")


@cache
def gl_calls(debug: bool) -> SimpleNamespace:
    """The hot-path entry points, checked or not.

    Args:
        debug: True for PyOpenGL's checked raw entry points.

    Returns:
        A namespace with one attribute per GL function name (``glClear``, ...), plus
        ``debug``.
    """
    calls = SimpleNamespace(debug=debug)
    for module, names in _ENTRY_POINTS:
        for name in names:
            function = getattr(module, name)
            if not debug:
                function = _unchecked(function)
            elif name not in _TYPED:
                function = _strict(function, name)
            setattr(calls, name, function)
    return calls


def _strict(function: Any, name: str) -> Any:
    """`function`, first refusing an argument that its unchecked twin could not pass.

    Unchecked, a function outside `_TYPED` has no argument types, and ctypes then
    raises ArgumentError at a numpy integer and passes a float as a C double (a
    wrong value, silently). PyOpenGL's checked entry point converts both, so a
    suite run with the checks on would never see such a call site: this check
    makes it fail there, naming the call and the argument.
    """

    def checked(*arguments: Any) -> Any:
        for index, argument in enumerate(arguments):
            if not _passes_untyped(argument):
                raise TypeError(
                    f"{name} argument {index}: {type(argument).__name__} {argument!r} "
                    "cannot be passed without argument types (give a Python int or a "
                    "ctypes object): the unchecked call would fail or misread it")
        return function(*arguments)

    checked.__name__ = name
    return checked


def _passes_untyped(argument: Any) -> bool:
    """Whether ctypes passes `argument` right to a C int or pointer with no argtypes."""
    return (isinstance(argument, int) or argument is None
            or isinstance(argument, (bytes, ctypes._SimpleCData, ctypes.Array,
                                     ctypes._Pointer))
            or hasattr(argument, "_as_parameter_"))


def _unchecked(function: Any) -> Any:
    """The driver function behind a PyOpenGL raw entry point, without the error check.

    A function the driver lacks (glDrawArraysInstancedBaseInstance before GL 4.2)
    stays PyOpenGL's, which raises NullFunctionError if it is ever called.
    """
    load = getattr(function, "load", None)
    loaded = load() if load is not None else function
    if loaded is None:
        return function
    address = ctypes.cast(loaded, ctypes.c_void_p).value
    if not address:
        return function
    name = getattr(function, "__name__", "")
    if name in _QUERIES:
        # A state query returns at once: it keeps the GIL (releasing and taking it back
        # is a fifth of such a call's cost), as a CFUNCTYPE call would not.
        return ctypes.PYFUNCTYPE(ctypes.c_ubyte if name == "glIsEnabled" else None)(address)
    if name not in _TYPED:
        return ctypes.CFUNCTYPE(None)(address)
    # A new pointer of the same prototype (argument and result types) has no errcheck.
    return type(loaded)(address)


# Functions with a float, or a pointer-sized integer, among their arguments keep their
# argument types. Every other one is called with no argument types: ctypes passes a
# Python int as a C int and a ctypes array as its address, at half the cost of
# converting through argtypes (0.6 against 1.2-1.6 us a call here; a flush makes 30 to
# 60). Their arguments must be Python ints (a numpy integer raises ArgumentError).
_TYPED = frozenset({"glClearColor", "glUniform2f", "glBufferData", "glBufferSubData",
                    "glVertexAttribPointer"})
_QUERIES = frozenset({"glGetIntegerv", "glGetBooleanv", "glGetFloatv", "glIsEnabled"})

