"""Pseudolocalization: English made to look foreign and longer, to find what a translation breaks.

`set_language("pseudo")` shows every message through `pseudolocalize`:

    "Quit the game?"  ->  "[Ǫüüííţ ţĥéé ĝààḿéé?~]"

- every Latin letter gets an accent (text that stays plain was never translated:
  it is a string built in code, not a message);
- vowels are doubled, then "~" added, until the text is about 40% longer (German
  and Finnish run 30-40% longer than English), so a label that fits only in
  English shows cut off;
- brackets mark both ends, so a cut end is seen at once;
- format fields (`{score}`) and line breaks are kept as they are, and so are
  RichText's markup tags in a message written in markup (`[b]`, `[url=settings]`;
  its brackets are then `[lb]` and `[rb]`).

The accented letters are taller than plain ones (Ĉ, Ŕ, Ý), which finds line boxes
that clip the top of a row.
"""

from __future__ import annotations

import math
import re

from guikit.i18n.fields import FieldError

EXPANSION = 0.4
"""How much longer a pseudolocalized message is than its source (0.4: 40%)."""

_ACCENTED = str.maketrans(
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz",
    "ÀƁĈĎÉƑĜĤÎĴĶĹḾÑÖṔǪŔŠŢÛṼŴẊÝŽàƀĉďéƒĝĥíĵķļḿñöṕǫŕšţüṽŵẋýž",
)
_VOWELS = frozenset("aeiouyAEIOUY")


# RichText's BBCode tags ([b], [/b], [color=#fff], [wave amp=40], [url=settings]): a
# message written in markup keeps them as they are, like its format fields.
MARKUP_TAG = re.compile(r"\[/?(?:b|i|u|s|color|size|font_size|font|url|wave|shake|fade|img|lb"
                        r"|rb|br|start|end|left|center|right)(?:[= ][^\[\]]*)?\]")
"""A RichText markup tag (guikit.text.markup's tag names, with or without a value)."""


def _pieces(text: str, markup: bool = False) -> list[tuple[bool, str]]:
    """`text` cut into (is_field, piece): literal text and `{...}` fields in order (and,
    in `markup`, its tags as fields)."""
    pieces: list[tuple[bool, str]] = []
    literal: list[str] = []
    index = 0
    while index < len(text):
        char = text[index]
        tag = MARKUP_TAG.match(text, index) if markup and char == "[" else None
        if tag is not None:
            if literal:
                pieces.append((False, "".join(literal)))
                literal = []
            pieces.append((True, tag.group()))
            index = tag.end()
        elif char in "{}" and text[index:index + 2] in ("{{", "}}"):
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


def pseudolocalize(text: str, *, markup: bool | None = None) -> str:
    """`text` accented, about 40% longer and in brackets, its format fields kept.

    Args:
        text: a message (a format string: `{score}` stays, `{{` is a literal brace).
        markup: whether `text` is RichText markup, its tags kept whole and its brackets
            ``[lb]`` and ``[rb]`` (a bare "[" would start a tag); None: when it holds a
            tag. A message with no tag of its own can still be markup (its fields bring
            the tags, "{key} pauses"): whoever shows it as markup says so (see
            `guikit.i18n.markup_messages`).

    Raises:
        FieldError: when `text` has an unclosed `{` field.
    """
    if markup is None:
        markup = MARKUP_TAG.search(text) is not None
    pieces = _pieces(text, markup)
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
    tail = "~" if extra == 1 else " " + "~" * (extra - 1) if extra else ""
    if not markup:
        return "[" + "".join(out) + tail + "]"
    # In markup a bare bracket would start a tag: [lb] and [rb], inside the opening and
    # closing tags (outside a [center], the brackets would be paragraphs of their own).
    texts = [index for index, (is_field, piece) in enumerate(pieces)
             if not is_field or not MARKUP_TAG.fullmatch(piece)]
    if not texts:
        return "[lb]" + "".join(out) + tail + "[rb]"
    first, last = texts[0], texts[-1]
    return ("".join(out[:first]) + "[lb]" + "".join(out[first:last + 1]) + tail + "[rb]"
            + "".join(out[last + 1:]))


__all__ = ["EXPANSION", "MARKUP_TAG", "pseudolocalize"]
