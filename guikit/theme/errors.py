"""The one error a theme file can raise: it names the file, the key and the value."""

from __future__ import annotations

_MAX_VALUE_TEXT = 80


def toml_text(value: object, depth: int = 0) -> str:
    """A value written as in a TOML file (true, not True), nested at most 20 levels."""
    if depth > 20:
        return "..."
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value)  # a TOML literal string when it holds no quote; clear either way
    if isinstance(value, list | tuple):
        return "[" + ", ".join(toml_text(item, depth + 1) for item in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{key} = {toml_text(item, depth + 1)}"
                               for key, item in value.items()) + "}"
    if isinstance(value, int) and value.bit_length() > 256:
        return f"{str(value)[:20]}... ({len(str(value))} digits)"
    return str(value)


def _short_text(value: object) -> str:
    # A value can be a huge integer or a long array: quote only its start.
    text = toml_text(value)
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
            super().__init__(f"{file}: {key} = {_short_text(value)}: {problem}")
        self.file = file
        self.key = key
        self.value = value
