"""Exceptions shared across guikit's modules, importable without GL or SDL."""

from __future__ import annotations


class GLContextError(RuntimeError):
    """Raised when a GL object is made or used with no current OpenGL context."""


class GLUnavailableError(RuntimeError):
    """Raised when no OpenGL driver can be loaded or no context can be created."""


class ImageTooLargeError(ValueError):
    """Raised when an image file is larger than `guikit.imageio.limits` allow.

    Raised before decoding when the file's header declares the size, so a small
    file that declares a huge picture costs no memory.
    """


def shown(value: object, limit: int = 40) -> str:
    """`value` as an error message names it: its repr, cut to about `limit` characters.

    An integer of hundreds of digits (JSON and Python allow them) is given by its
    length alone: its repr would fill the message, or, past Python's 4,300-digit
    limit, raise instead of naming it.
    """
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        digits = int(value.bit_length() * 0.30103) + 1
        return f"{'-' if value < 0 else ''}(an integer of about {digits} digits)"
    try:
        text = repr(value)
    except Exception:  # a value that cannot describe itself must not hide the real error
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[:limit - 3] + "..."
