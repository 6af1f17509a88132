"""The one error a theme file can raise: it names the file, the key and the value."""

from __future__ import annotations

_MAX_VALUE_TEXT = 80


def _short_repr(value: object) -> str:
    # A value can be a huge integer or a deeply nested array: quote only its start.
    try:
        text = repr(value)
    except (RecursionError, ValueError):
        text = f"<{type(value).__name__}>"
    if len(text) > _MAX_VALUE_TEXT:
        text = text[:_MAX_VALUE_TEXT - 3] + "..."
    return text


class ThemeError(ValueError):
    """A theme file is wrong; the message names the file, the key and the value.

    Attributes:
        file: the file (or "<string>") the theme came from.
        key: the dotted key that is wrong, or None for a whole-file problem
            (not UTF-8, not TOML, nested too deeply).
        value: the offending value (None for a whole-file problem).
    """

    def __init__(self, file: str, key: str | None, value: object, problem: str) -> None:
        if key == "<syntax>":
            super().__init__(f"{file}: not valid TOML: {problem}")
            key = None
        elif key is None:
            super().__init__(f"{file}: {problem}")
        else:
            super().__init__(f"{file}: {key} = {_short_repr(value)}: {problem}")
        self.file = file
        self.key = key
        self.value = value
