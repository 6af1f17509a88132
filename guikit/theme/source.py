"""Theme files to plain tables: UTF-8 (a BOM allowed), TOML, nesting bounded.

Every problem is a `ThemeError` naming the file: bytes that are not UTF-8, text
that is not TOML, numbers too long to read, and arrays or tables nested deeper than
any theme needs (tomllib itself recurses, and a hostile file would otherwise end in
RecursionError).
"""

from __future__ import annotations

import sys
import tomllib
from typing import Any

from guikit.theme.errors import ThemeError

MAX_DEPTH = 16
"""The deepest nesting of tables and arrays a theme file may have."""

_BOM = "\ufeff"


def decode(data: bytes, file: str) -> str:
    """Theme bytes to text: UTF-8, with a leading byte-order mark dropped."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ThemeError(file, None, None, f"not UTF-8 text (byte 0x{data[error.start]:02x} "
                         f"at offset {error.start}); save the theme as UTF-8") from None
    return text.removeprefix(_BOM)


def parse(text: str, file: str) -> dict[str, Any]:
    """TOML text to tables, every failure a ThemeError naming `file`."""
    text = text.removeprefix(_BOM)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ThemeError(file, "<syntax>", None, str(error)) from None
    except RecursionError:
        problem = f"arrays or tables nested too deeply (at most {MAX_DEPTH} levels)"
        raise ThemeError(file, None, None, problem) from None
    except ValueError:
        # int() refuses literals of more than sys.get_int_max_str_digits() digits.
        limit = sys.get_int_max_str_digits()
        raise ThemeError(file, None, None,
                         f"a number too long to read (more than {limit} digits)") from None
    _check_depth(data, file)
    return data


def _check_depth(data: dict[str, Any], file: str) -> None:
    # Iterative on purpose: the point is to never recurse over a hostile structure.
    pending: list[tuple[str, Any, int]] = [(key, value, 1) for key, value in data.items()]
    while pending:
        key, value, depth = pending.pop()
        if depth > MAX_DEPTH:
            raise ThemeError(file, key, value,
                             f"nested deeper than {MAX_DEPTH} levels of arrays and tables")
        if isinstance(value, dict):
            pending.extend((f"{key}.{name}", item, depth + 1) for name, item in value.items())
        elif isinstance(value, list):
            pending.extend((f"{key}[{index}]", item, depth + 1)
                           for index, item in enumerate(value))
