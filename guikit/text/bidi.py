"""The Unicode bidirectional algorithm for a paragraph: embedding levels and visual order.

`paragraph_levels(text, direction)` gives every character's embedding level
(even: left to right, odd: right to left) and the paragraph's base level; the
levels come from python-bidi (the Rust crate unicode-bidi, which implements
UAX #9 with isolates). `visual_order(levels)` applies rule L2 to a line's runs.

Text with no right-to-left character and no bidi control in a left-to-right (or
"auto") paragraph is all level 0: it skips the algorithm, so Latin, CJK and
Devanagari pay nothing for it. A right-to-left paragraph of right-to-left letters,
their marks and spaces is all level 1, also without it. Other levels are cached:
by the text's UTF-8 with its digits read as 1 (a changing readout is one entry),
then by its stand-ins (a character of the same bidi class each: texts of the same
classes share one entry).
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence

from guikit.text.lru import LRUCache

DIRECTIONS = ("auto", "ltr", "rtl")
"""The paragraph directions text widgets take: from the first strong character, or given."""

# Characters whose presence means the algorithm must run: right-to-left scripts
# (Hebrew, Arabic, Syriac, Thaana, NKo, Samaritan, Mandaic, their presentation
# forms, and the RTL blocks of the supplementary planes), Arabic digits, and
# the explicit marks, embeddings, overrides and isolates.
_NEEDS_BIDI = re.compile(
    "[\u0590-\u08ff\ufb1d-\ufdff\ufe70-\ufefe\u200f\u202a-\u202e\u2066-\u2069\u061c"
    "\U00010800-\U00010fff\U0001e800-\U0001efff]")
_LEVEL = re.compile(r"Level\(\s*(\d+),?\s*\)")
# The first strong character: what "auto" takes its direction from (rule P2, with
# isolates not skipped: good enough to pick a field's alignment cheaply).
_STRONG_RTL = "\u0590-\u08ff\ufb1d-\ufdff\ufe70-\ufefe\U00010800-\U00010fff\U0001e800-\U0001efff"
_FIRST_STRONG = re.compile(f"[A-Za-z\u00c0-\u024f\u0370-\u03ff\u0400-\u04ff"
                           f"\u0900-\u0dff\u3040-\u30ff\u4e00-\u9fff{_STRONG_RTL}]")
_RTL = re.compile(f"[{_STRONG_RTL}]")


def check_direction(value: str) -> str:
    """`value` if it is "auto", "ltr" or "rtl".

    Raises:
        ValueError: naming the value and the choices.
    """
    if value not in DIRECTIONS:
        raise ValueError(f"direction must be one of {', '.join(DIRECTIONS)}, got {value!r}")
    return value


def needs_bidi(text: str) -> bool:
    """Whether `text` holds anything that makes its levels other than all 0."""
    return _NEEDS_BIDI.search(text) is not None


def strong_direction(text: str) -> str | None:
    """"ltr" or "rtl" from `text`'s first strong letter, or None when it has none (empty,
    digits, punctuation): a field then takes its layout's direction."""
    match = _FIRST_STRONG.search(text)
    if match is None:
        return None
    return "rtl" if _RTL.match(match.group()) is not None else "ltr"


def base_is_rtl(text: str, direction: str = "auto") -> bool:
    """Whether a paragraph runs right to left: given, or from its first strong letter."""
    if direction != "auto":
        return direction == "rtl"
    match = _FIRST_STRONG.search(text)
    return match is not None and _RTL.match(match.group()) is not None


def paragraph_levels(text: str, direction: str = "auto") -> tuple[int, Sequence[int] | None]:
    """The base level and every character's level for one paragraph (no line breaks).

    Returns:
        (base level, levels): levels is None when every character is at the base level
        0 (the common left-to-right case, decided without running the algorithm).
    """
    if direction != "rtl" and _NEEDS_BIDI.search(text) is None:
        return 0, None
    # A readout whose digits change has the levels it had: its digits all read "1" here.
    key = (digits_as_one(text), direction)
    found = _TEXT_LEVELS.get(key)
    if found is None:
        found = _stood_in_levels(text, direction)
        _TEXT_LEVELS.put(key, found)
    return found


def digits_as_one(text: str) -> bytes:
    """`text` in UTF-8 with every ASCII digit read as "1": a key for what does not depend
    on which digits a text has (its bidi levels: the digits are all of class EN). One
    bytes.translate: nothing per character, where standing each in costs a lookup."""
    return text.encode("utf-8", "surrogatepass").translate(_DIGITS_AS_ONE)


def _stood_in_levels(text: str, direction: str) -> tuple[int, tuple[int, ...]]:
    """The levels of one paragraph, cached by its stand-ins."""
    # Levels depend on the characters' bidi classes (and on which brackets pair), not on
    # which letters or digits they are: texts of the same classes are one cache entry.
    # The table is a plain dict (str.translate reads it in C): a character not in it yet
    # stands in as itself (the same class, so the same levels), and is learnt when the
    # text's stand-ins are not in the cache.
    stand_ins = text.translate(_STAND_IN_TABLE)
    found = _known_levels(stand_ins, direction)
    if found is None and _learn_stand_ins(text):
        stand_ins = text.translate(_STAND_IN_TABLE)
        found = _known_levels(stand_ins, direction)
    if found is None:
        found = _levels(stand_ins, direction)
        _LEVELS.put((stand_ins, direction), found)
    return found


def _known_levels(stand_ins: str, direction: str) -> tuple[int, tuple[int, ...]] | None:
    """The levels of a text from its stand-ins without the algorithm, or None: a right-to-
    left paragraph of right-to-left letters, marks and spaces is all level 1 (rules W1, N1,
    L1), and the cache holds the rest that were seen."""
    if direction != "ltr" and _PURE_RTL.fullmatch(stand_ins) is not None:
        return 1, (1,) * len(stand_ins)
    return _LEVELS.get((stand_ins, direction))


def _learn_stand_ins(text: str) -> bool:
    """Put the stand-ins of `text`'s characters not in the table yet into it; whether any."""
    table = _STAND_IN_TABLE
    unseen = [char for char in set(text) if ord(char) not in table]
    learnt = unseen[:max(0, _STAND_IN_LIMIT - len(table))]
    for char in learnt:
        table[ord(char)] = _stand_in(char)
    return bool(learnt)


_STAND_INS = {"L": "a", "R": "\u05d0", "AL": "\u0627", "EN": "1", "AN": "\u0660", "ES": "+",
              "ET": "$", "CS": ",", "NSM": "\u0300", "BN": "\u200b", "B": "\u2029", "S": "\t",
              "WS": " "}
# A paragraph of right-to-left letters (stood in as Hebrew or Arabic), non-spacing marks
# and spaces, with at least one letter: all at level 1 when its base is not forced to ltr.
# (Marks and spaces, one letter, then any of them: no backtracking on a mixed text.)
_PURE_RTL = re.compile("[\u0300 ]*[\u05d0\u0627][\u05d0\u0627\u0300 ]*")
_STAND_IN_LIMIT = 65536
"""The most characters whose stand-ins are kept; past it a character stands in as itself
(the same class, just no shared entry)."""
_STAND_IN_TABLE: dict[int, str] = {}
_LEVELS: LRUCache[tuple[str, str], tuple[int, tuple[int, ...]]] = LRUCache(512)
_DIGITS_AS_ONE = bytes.maketrans(b"0123456789", b"1111111111")
_TEXT_LEVELS: LRUCache[tuple[bytes, str], tuple[int, tuple[int, ...]]] = LRUCache(512)


def _stand_in(char: str) -> str:
    """A character of the same bidi class as `char` (itself for neutrals such as brackets,
    and for the explicit controls), so that texts differing only in their letters and
    digits share one set of levels. Lone surrogates stand in as U+FFFD (a neutral)."""
    if 0xD800 <= ord(char) <= 0xDFFF:
        return "\ufffd"
    return _STAND_INS.get(unicodedata.bidirectional(char), char)


def _levels(text: str, direction: str) -> tuple[int, tuple[int, ...]]:
    from bidi.bidi import get_display_inner

    base_dir = {"ltr": "L", "rtl": "R"}.get(direction)
    # The wrapper's debug form is the only way python-bidi 0.6 hands out levels:
    # one per UTF-8 byte of the text, in order.
    info = get_display_inner(text, base_dir, True)
    section = info[info.index("levels:"):]
    section = section[:section.index("paragraphs:")]
    byte_levels = [int(level) for level in _LEVEL.findall(section)]
    levels = []
    position = 0
    for char in text:
        if position >= len(byte_levels):
            raise RuntimeError("python-bidi gave fewer levels than the text has bytes")
        levels.append(byte_levels[position])
        position += _utf8_length(char)
    if direction == "auto":
        base = 1 if base_is_rtl(text) else 0
        paragraph = re.search(r"paragraphs:.*?level:\s*Level\(\s*(\d+)", info, re.S)
        if paragraph is not None:
            base = int(paragraph.group(1))
    else:
        base = 1 if direction == "rtl" else 0
    return base, tuple(levels)


def _utf8_length(char: str) -> int:
    code = ord(char)
    if code < 0x80:
        return 1
    if code < 0x800:
        return 2
    return 3 if code < 0x10000 else 4


_MARKS = {"ltr": "\u200e", "rtl": "\u200f"}
_LINE_BREAK = re.compile("(\r\n|[\n\r\u2028\u2029])")


def directed(text: str, direction: str) -> str:
    """`text` with a left-to-right or right-to-left mark starting each paragraph, so that
    "auto" finds the given base direction (how renderers are handed a direction: the marks
    are invisible and take no room)."""
    mark = _MARKS.get(check_direction(direction))
    if mark is None:
        return text
    return mark + _LINE_BREAK.sub(lambda found: found.group() + mark, text)


def visual_order(levels: Sequence[int]) -> list[int]:
    """Rule L2: the order in which runs at `levels` (in logical order) appear, left to right.

    From the highest level down to the lowest odd one, every maximal sequence of runs at
    that level or above is reversed.
    """
    order = list(range(len(levels)))
    if not levels:
        return order
    highest = max(levels)
    lowest_odd = min(level for level in levels) | 1
    for level in range(highest, lowest_odd - 1, -1):
        index = 0
        while index < len(order):
            if levels[order[index]] >= level:
                end = index
                while end < len(order) and levels[order[end]] >= level:
                    end += 1
                order[index:end] = order[index:end][::-1]
                index = end
            else:
                index += 1
    return order


__all__ = ["DIRECTIONS", "base_is_rtl", "check_direction", "digits_as_one", "directed",
           "needs_bidi", "paragraph_levels", "strong_direction", "visual_order"]
