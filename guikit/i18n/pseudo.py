"""Pseudolocalization: English made to look foreign and longer, to find what a translation breaks.

`set_language("pseudo")` shows every message through `pseudolocalize`:

    "Quit the game?"  ->  "[Ǫüüííţ ţĥéé ĝààḿéé?~]"

- every Latin letter gets an accent (text that stays plain was never translated:
  it is a string built in code, not a message);
- vowels are doubled, then "~" added, until the text is about 40% longer (German
  and Finnish run 30-40% longer than English), so a label that fits only in
  English shows cut off;
- brackets mark both ends, so a cut end is seen at once;
- format fields (`{score}`) and line breaks are kept as they are.

The accented letters are taller than plain ones (Ĉ, Ŕ, Ý), which finds line boxes
that clip the top of a row.
"""

from __future__ import annotations

import math

from guikit.i18n.fields import FieldError

EXPANSION = 0.4
"""How much longer a pseudolocalized message is than its source (0.4: 40%)."""

_ACCENTED = str.maketrans(
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz",
    "ÀƁĈĎÉƑĜĤÎĴĶĹḾÑÖṔǪŔŠŢÛṼŴẊÝŽàƀĉďéƒĝĥíĵķļḿñöṕǫŕšţüṽŵẋýž",
)
_VOWELS = frozenset("aeiouyAEIOUY")


def _pieces(text: str) -> list[tuple[bool, str]]:
    """`text` cut into (is_field, piece): literal text and `{...}` fields in order."""
    pieces: list[tuple[bool, str]] = []
    literal: list[str] = []
    index = 0
    while index < len(text):
        char = text[index]
        if char in "{}" and text[index:index + 2] in ("{{", "}}"):
            literal.append(text[index:index + 2])
            index += 2
        elif char == "{":
            end = _field_end(text, index)
            if literal:
                pieces.append((False, "".join(literal)))
                literal = []
            pieces.append((True, text[index:end]))
            index = end
        else:
            literal.append(char)
            index += 1
    if literal:
        pieces.append((False, "".join(literal)))
    return pieces


def _field_end(text: str, start: int) -> int:
    depth = 0
    for index in range(start, len(text)):
        if text[index] == "{":
            depth += 1
        elif text[index] == "}":
            depth -= 1
            if depth == 0:
                return index + 1
    raise FieldError(f"malformed format string: unclosed field at {start} in {text!r}")


def pseudolocalize(text: str) -> str:
    """`text` accented, about 40% longer and in brackets, its format fields kept.

    Args:
        text: a message (a format string: `{score}` stays, `{{` is a literal brace).

    Raises:
        FieldError: when `text` has an unclosed `{` field.
    """
    pieces = _pieces(text)
    letters = sum(len(piece) for is_field, piece in pieces if not is_field)
    extra = math.ceil(letters * EXPANSION)
    out: list[str] = []
    for is_field, piece in pieces:
        if is_field:
            out.append(piece)
            continue
        chars = []
        for char in piece:
            mark = char.translate(_ACCENTED)
            chars.append(mark)
            if extra and char in _VOWELS:
                chars.append(mark)
                extra -= 1
        out.append("".join(chars))
    if extra:
        out.append("~" if extra == 1 else " " + "~" * (extra - 1))
    return "[" + "".join(out) + "]"


__all__ = ["EXPANSION", "pseudolocalize"]
