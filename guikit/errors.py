"""Exceptions shared across guikit's modules, importable without GL or SDL."""

from __future__ import annotations


class GLContextError(RuntimeError):
    """Raised when a GL object is made or used with no current OpenGL context."""


class GLUnavailableError(RuntimeError):
    """Raised when no OpenGL driver can be loaded or no context can be created."""
