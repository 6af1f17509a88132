"""Messages: `tr` and `ntr` translate now; `Msg` and `PluralMsg` translate whenever they are shown.

A widget given a `Msg` shows it in the current language and shows it again in the
next one after `set_language`; a widget given `tr(...)`'s string keeps that string.
Give widgets `Msg`s, and use `tr` for text that is built and thrown away each
time (a log line, a window title set on every change).
"""

from __future__ import annotations

from typing import Any

from guikit.i18n import localizer


def tr(message: str, /, **fields: Any) -> str:
    """`message` in the current language, with its `{fields}` filled in.

    Args:
        message: the source text (the msgid), a format string: ``"Score {score}"``.
        **fields: the values of its fields (a `Msg` value is translated too).

    Raises:
        TypeError: when a field the message uses is not given.
        guikit.i18n.FieldError: when the message is not a valid format string.

    A translation whose fields differ from the message's is reported once (a
    `TranslationWarning` naming the message and the language) and the message is shown
    in the source language instead.
    """
    return localizer.default.tr(message, fields)


def ntr(singular: str, plural: str, n: int, /, **fields: Any) -> str:
    """The form of a plural message that the current language's plural rule picks for `n`.

    German has two forms (1, and every other number), Japanese one, Arabic six (0, 1,
    2, 3-10, 11-99, 100-102...); each catalog's `Plural-Forms` header gives its rule.
    `{n}` is filled with `n` unless a field `n` is given.

    Args:
        singular: the English singular ("{n} orb"), also the msgid.
        plural: the English plural ("{n} orbs").
        n: the count (a whole number).
        **fields: the values of the other fields.

    Raises:
        TypeError: when n is not a whole number, or a field is not given.
    """
    return localizer.default.ntr(singular, plural, n, fields)


def N_(message: str, /) -> str:  # noqa: N802 (gettext's name for it)
    """`message` itself: marks a string for extraction where it cannot be translated yet
    (a table of captions read before any language is set). Translate it where it is shown,
    with `Msg(text)` or `tr(text)`."""
    return message


class Msg:
    """A message that is translated each time it is shown: in the language of that moment.

    Any widget text takes one (Label, Button, Checkbox, Selector options, Tabs titles,
    Dialog title, text and buttons, tooltips); `set_language` shows it again in the new
    language and lays out what changed. ``str(msg)`` is its text now.

    Args:
        message: the source text (the msgid), a format string.
        **fields: the values of its fields; a field may be a `Msg` itself (a key name).

    Two messages are equal when their text and fields are.
    """

    __slots__ = ("fields", "message")

    def __init__(self, message: str, /, **fields: Any) -> None:
        if not isinstance(message, str):
            raise TypeError(f"Msg takes the message's source text, a string, got "
                            f"{type(message).__name__}")
        self.message = message
        self.fields = fields

    def with_fields(self, **fields: Any) -> Msg:
        """The same message with these fields added or replaced."""
        return type(self)(self.message, **{**self.fields, **fields})

    def text(self) -> str:
        """The message in the current language."""
        return localizer.default.tr(self.message, self.fields)

    def __str__(self) -> str:
        return self.text()

    def __format__(self, spec: str) -> str:
        return format(self.text(), spec)

    def _key(self) -> tuple[Any, ...]:
        return (self.message,)

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return self._key() == other._key() and self.fields == other.fields

    def __hash__(self) -> int:
        return hash((type(self), self._key(), tuple(sorted(self.fields))))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._key_repr()}{_fields_repr(self.fields)})"

    def _key_repr(self) -> str:
        return repr(self.message)


class PluralMsg(Msg):
    """A plural message (`ntr`) translated each time it is shown.

    Args:
        singular: the English singular ("{n} orb"), also the msgid.
        plural: the English plural ("{n} orbs").
        n: the count; `{n}` is filled with it.
        **fields: the values of the other fields.
    """

    __slots__ = ("n", "plural")

    def __init__(self, singular: str, plural: str, n: int, /, **fields: Any) -> None:
        super().__init__(singular, **fields)
        if not isinstance(plural, str):
            raise TypeError(f"PluralMsg takes the plural's source text, a string, got "
                            f"{type(plural).__name__}")
        self.plural = plural
        self.n = n

    def with_fields(self, **fields: Any) -> PluralMsg:
        """The same message with these fields added or replaced (`n=` changes the count)."""
        merged = {**self.fields, **fields}
        n = merged.pop("n", self.n)
        return type(self)(self.message, self.plural, n, **merged)

    def text(self) -> str:
        """The form the current language's plural rule picks for `n`."""
        return localizer.default.ntr(self.message, self.plural, self.n, self.fields)

    def _key(self) -> tuple[Any, ...]:
        return (self.message, self.plural, self.n)

    def _key_repr(self) -> str:
        return f"{self.message!r}, {self.plural!r}, {self.n!r}"


def _fields_repr(fields: dict[str, Any]) -> str:
    return "".join(f", {name}={value!r}" for name, value in fields.items())


__all__ = ["N_", "Msg", "PluralMsg", "ntr", "tr"]
