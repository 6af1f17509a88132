"""Format fields of messages: which `{name}`s a text uses, and whether a translation agrees.

Every message goes through `str.format` with the caller's keyword fields, so a
translation must use exactly the fields its message uses: a missing `{score}`
would hide the score, an extra `{points}` would raise at run time. Plural
messages are looser in one way only: a plural form may leave out the count
`{n}` (Arabic says "two orbs" as one word, German "eine Kugel"), but every other
field must be there.
"""

from __future__ import annotations

import string
from functools import lru_cache

_FORMATTER = string.Formatter()


class FieldError(ValueError):
    """A text's format fields are malformed (an unpaired brace) or positional."""


@lru_cache(maxsize=4096)
def field_names(text: str) -> frozenset[str]:
    """The names of the format fields in `text` (``"{a.b} {c[0]}"`` gives a and c).

    Raises:
        FieldError: for a malformed format string ("{score") or a positional field
            ("{}", "{0}"), which keyword-only formatting can never fill.
    """
    names: set[str] = set()
    try:
        parsed = list(_FORMATTER.parse(text))
    except ValueError as exc:
        raise FieldError(f"malformed format string ({exc}); write a literal brace as "
                         "{{ or }}") from None
    for _literal, name, spec, _conversion in parsed:
        if name is None:
            continue
        root = name.split(".", 1)[0].split("[", 1)[0]
        if not root or root.isdigit():
            raise FieldError(f"positional field {{{name}}}: messages take named fields "
                             "only, such as {score}")
        names.add(root)
        if spec and "{" in spec:
            names |= field_names(spec)
    return frozenset(names)


def mismatch(message: str, translation: str, *, plural: str | None = None,
             count_field: str = "n") -> str | None:
    """Why `translation` cannot stand for `message`, or None when its fields agree.

    Args:
        message: the msgid (the source text).
        translation: the catalog's text for it.
        plural: the msgid_plural, for one form of a plural message: the form may then
            use the fields of either source text, and may leave out `count_field`.
        count_field: the field that carries the count of a plural message.
    """
    try:
        wanted = field_names(message) | (field_names(plural) if plural is not None
                                         else frozenset())
    except FieldError as exc:
        return f"cannot be checked: the message itself has a {exc}"
    try:
        used = field_names(translation)
    except FieldError as exc:
        return f"has a {exc}"
    missing = wanted - used
    if plural is not None:
        missing -= {count_field}
    extra = used - wanted
    if plural is not None:
        extra -= {count_field}
    parts = []
    if missing:
        parts.append("misses " + ", ".join(f"{{{name}}}" for name in sorted(missing)))
    if extra:
        parts.append("adds " + ", ".join(f"{{{name}}}" for name in sorted(extra)))
    return " and ".join(parts) or None


__all__ = ["FieldError", "field_names", "mismatch"]
