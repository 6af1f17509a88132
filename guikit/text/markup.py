"""Rich-text markup in Godot's BBCode dialect: parsed once into styled runs, never raising.

`parse_markup(text)` turns markup into a `Markup`: the plain text, runs of one
`Format` each (or an inline image), the links, each paragraph's alignment, and
the problems found (`errors`, each with its offset in the markup). Nothing here
knows fonts, colours or widgets: `guikit.RichText` turns formats into text
styles with its theme and lays the runs out with `guikit.text.layout`.

Tags
----
==========================================  =============================================
``[b]`` ``[i]`` ``[u]`` ``[s]``             bold, italic, underline, strikethrough
``[color=#rrggbb]`` / ``[color=name]``      a colour: ``#rgb``, ``#rrggbb``, ``#rrggbbaa``,
                                            a palette role (``accent``, ``@accent``) or a
                                            basic colour name (``red``, ``gold``...)
``[size=N]`` (``[font_size=N]``)            text size in pixels, 1..1024
``[font=name]``                             a font by name (the theme's or a packaged one)
``[img=name]``, ``[img=name width=W]``      an inline image (``height=H`` too); also
                                            Godot's ``[img width=W]name[/img]``
``[url=target]text[/url]``, ``[url]t[/url]`` a link (the text is the target when none given)
``[center]`` ``[right]`` ``[left]``         the alignment of the paragraphs inside
``[wave amp=50 freq=5]``                    letters bob up and down (amp/10 pixels)
``[shake rate=20 level=5]``                 letters jitter ``rate`` times a second (level/10 px)
``[fade start=4 length=14]``                letters fade out over ``length`` characters,
                                            from ``start`` characters into the tag
``[lb]`` ``[rb]``                           a literal ``[`` and ``]``
``[br]``                                    a line break (as a newline in the markup)
==========================================  =============================================

Newlines are line breaks (paragraphs). An alignment tag opening or closing in the
middle of a paragraph starts a new one there (Godot's block tags), so
``Intro [center]Title[/center] more`` is three paragraphs.

Errors
------
Malformed markup never raises unless asked to: an unknown tag, a tag with a bad
value, a closing tag with no opening one, a tag never closed and a ``[`` that ends
no tag are shown as the text they are, and each is listed in `Markup.errors`
with its offset. ``parse_markup(text, strict=True)`` raises a `MarkupSyntaxError`
(a ValueError) naming the first such tag and its offset instead. A closing tag
that skips inner open tags (``[b][i]x[/b]``) closes the outer one; the inner ones
are reported as never closed. `escape(text)` makes any text show as it is.

Indices: ``plain_text`` holds one U+FFFC for each inline image (as the layout
engine's text does), so link ranges and ``visible_characters`` count it as one
character.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace

OBJECT_REPLACEMENT = "\ufffc"
ALIGNMENTS = ("left", "center", "right")
"""The paragraph alignments a tag can ask for ("start" is the default: no tag)."""

BASIC_COLORS: dict[str, str] = {
    "aqua": "#00ffff", "black": "#000000", "blue": "#0000ff", "cyan": "#00ffff",
    "fuchsia": "#ff00ff", "gold": "#ffd700", "gray": "#808080", "green": "#008000",
    "grey": "#808080", "lime": "#00ff00", "magenta": "#ff00ff", "maroon": "#800000",
    "navy": "#000080", "orange": "#ffa500", "pink": "#ffc0cb", "purple": "#800080",
    "red": "#ff0000", "silver": "#c0c0c0", "teal": "#008080", "transparent": "#00000000",
    "white": "#ffffff", "yellow": "#ffff00",
}
"""Colour names every theme knows (CSS's basic names and a few more)."""

MAX_TEXT_SIZE = 1024

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*\Z")
_HEX = re.compile(r"#(?:[0-9a-fA-F]{3}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})\Z")
_PARAM = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(\"[^\"]*\"|'[^']*'|[^\s\"']+)")
_VALUE = re.compile(r"\s*=\s*(\"[^\"]*\"|'[^']*'|[^\s\"']+)")


@dataclass(frozen=True, slots=True)
class MarkupError:
    """One problem in a markup text.

    Attributes:
        offset: where the tag (or the stray bracket) starts in the markup.
        tag: the tag as written, e.g. ``[colr=red]``.
        message: what is wrong.
    """

    offset: int
    tag: str
    message: str

    def __str__(self) -> str:
        return f"{self.tag} at offset {self.offset}: {self.message}"


class MarkupSyntaxError(ValueError):
    """Raised by strict parsing: names the first bad tag and its offset.

    Attributes:
        error: the MarkupError.
    """

    def __init__(self, error: MarkupError) -> None:
        super().__init__(f"markup error: {error}")
        self.error = error


@dataclass(frozen=True, slots=True)
class Format:
    """How a run of text looks, as the markup says (names resolved later, by the widget).

    Attributes:
        bold, italic, underline, strike: the styles.
        color: as written (``#rrggbb``, a palette role or a colour name), or None.
        size: text size in pixels, or None for the widget's.
        font: a font name, or None for the widget's.
        link: the index of the run's link in `Markup.links`, or None.
        wave: (amp, freq) of a [wave], or None.
        shake: (rate, level) of a [shake], or None.
        fade: (first, length): the plain-text index where the fade starts and how many
            characters it takes, or None.
    """

    bold: bool = False
    italic: bool = False
    underline: bool = False
    strike: bool = False
    color: str | None = None
    size: int | None = None
    font: str | None = None
    link: int | None = None
    wave: tuple[float, float] | None = None
    shake: tuple[float, float] | None = None
    fade: tuple[int, int] | None = None

    @property
    def animated(self) -> bool:
        """Whether the run moves with time (a wave or a shake)."""
        return self.wave is not None or self.shake is not None


PLAIN = Format()


@dataclass(frozen=True, slots=True)
class ImageRef:
    """An inline image the markup asks for.

    Attributes:
        name: a registered image name or a path.
        width: pixels, or None (from the height, or sized to the line).
        height: pixels, or None (from the width, or the line's height).
        offset: where its tag starts in the markup.
    """

    name: str
    width: int | None = None
    height: int | None = None
    offset: int = 0


@dataclass(frozen=True, slots=True)
class LinkRange:
    """A link: its target and the plain-text characters it covers.

    Attributes:
        target: what `on_link` is called with.
        start: first character in `Markup.plain_text`.
        end: one past the last.
        offset: where its tag starts in the markup.
    """

    target: str
    start: int
    end: int
    offset: int = 0


Run = tuple["str | ImageRef", Format]


@dataclass(frozen=True, slots=True, eq=False)
class Markup:
    """A parsed markup text.

    Attributes:
        source: the markup as given.
        plain_text: the text without tags (an inline image is one U+FFFC).
        runs: (text or ImageRef, Format) in order; together they make `plain_text`.
        aligns: per paragraph of `plain_text` (split at "\\n"), "start" or one of
            ALIGNMENTS.
        links: the links, in order.
        errors: every problem found, in markup order.
        animated: whether any run has a wave or a shake.
    """

    source: str
    plain_text: str
    runs: tuple[Run, ...]
    aligns: tuple[str, ...]
    links: tuple[LinkRange, ...]
    errors: tuple[MarkupError, ...]
    animated: bool = False


# -- tokens ---------------------------------------------------------------------------------


@dataclass(slots=True, eq=False)
class _Tag:
    offset: int
    source: str
    name: str
    closing: bool
    value: str | None
    params: dict[str, str]
    partner: _Tag | None = None
    error: str | None = None


_TAKES_VALUE = {"color", "size", "font_size", "font", "img", "url"}
_NEEDS_VALUE = {"color", "size", "font_size", "font"}
_PARAMS: dict[str, frozenset[str]] = {
    "img": frozenset({"width", "height"}),
    "wave": frozenset({"amp", "freq", "connected"}),
    "shake": frozenset({"rate", "level", "connected"}),
    "fade": frozenset({"start", "length"}),
}
_SINGLE = {"lb", "rb", "br"}  # never closed
_INLINE = {"b", "i", "u", "s", "color", "size", "font_size", "font", "url", "wave", "shake",
           "fade"}
_BLOCK = set(ALIGNMENTS)
_KNOWN = _INLINE | _BLOCK | _SINGLE | {"img"}


def _unquote(value: str) -> str:
    if len(value) >= 2 and value[0] == value[-1] and value[0] in "\"'":
        return value[1:-1]
    return value


def _read_tag(body: str, offset: int, source: str) -> _Tag:
    """A tag from the text between its brackets (an unknown or malformed one carries its
    error and is later shown as text)."""
    closing = body.startswith("/")
    rest = body[1:] if closing else body
    match = re.match(r"[A-Za-z_][A-Za-z0-9_]*", rest)
    if match is None:
        return _Tag(offset, source, "", closing, None, {}, error="not a tag name")
    name = match.group(0).lower()
    rest = rest[match.end():]
    tag = _Tag(offset, source, name, closing, None, {})
    if name not in _KNOWN:
        tag.error = f"unknown tag [{name}]"
        return tag
    if closing:
        if rest.strip():
            tag.error = "a closing tag takes no value"
        elif name in _SINGLE:
            tag.error = f"[{name}] has no closing tag"
        return tag
    value = _VALUE.match(rest)
    if value is not None:
        if name not in _TAKES_VALUE:
            tag.error = f"[{name}] takes no value"
            return tag
        tag.value = _unquote(value.group(1))
        rest = rest[value.end():]
    allowed = _PARAMS.get(name, frozenset())
    while rest.strip():
        param = _PARAM.match(rest)
        if param is None:
            tag.error = f"cannot read {rest.strip()!r} (parameters are key=value)"
            return tag
        key = param.group(1).lower()
        if key not in allowed:
            known = ", ".join(sorted(allowed)) or "none"
            tag.error = f"[{name}] has no parameter {key!r} (known: {known})"
            return tag
        tag.params[key] = _unquote(param.group(2))
        rest = rest[param.end():]
    if name in _NEEDS_VALUE and not tag.value:
        tag.error = f"[{name}] needs a value: [{name}=...]"
    elif name == "color":
        tag.error = _color_problem(tag.value or "")
    elif name in ("size", "font_size"):
        tag.error = _size_problem(tag.value or "")
    elif name == "font" and not _NAME.match(tag.value or ""):
        tag.error = f"not a font name: {tag.value!r}"
    elif name in _PARAMS:
        tag.error = _param_problem(tag)
    return tag


def _color_problem(value: str) -> str | None:
    if value.startswith("#"):
        return None if _HEX.match(value) else \
            f"not a colour: {value!r} (#rgb, #rrggbb, #rrggbbaa or a name)"
    name = value[1:] if value.startswith("@") else value
    if not _NAME.match(name):
        return f"not a colour: {value!r} (#rgb, #rrggbb, #rrggbbaa or a name)"
    if name.lower() not in known_color_names():
        return f"unknown colour {value!r} (known: {', '.join(sorted(known_color_names()))})"
    return None


def known_color_names() -> frozenset[str]:
    """The colour names markup may use: the palette's roles and BASIC_COLORS."""
    return _PALETTE_ROLES | frozenset(BASIC_COLORS)


_PALETTE_ROLES = frozenset({"text", "text_bright", "text_disabled", "accent", "accent_text",
                            "link"})


def _size_problem(value: str) -> str | None:
    try:
        size = int(value)
    except ValueError:
        return f"not a text size: {value!r} (whole pixels)"
    if not 1 <= size <= MAX_TEXT_SIZE:
        return f"text size {size} is out of range 1..{MAX_TEXT_SIZE}"
    return None


def _number(value: str) -> float | None:
    try:
        number = float(value)
    except ValueError:
        return None
    return number if math.isfinite(number) else None


def _param_problem(tag: _Tag) -> str | None:
    for key, value in tag.params.items():
        number = _number(value)
        if number is None:
            return f"{key}={value!r} is not a number"
        if tag.name in ("img", "fade") and (number != int(number) or number < 0):
            return f"{key}={value!r} must be a whole number >= 0"
        if tag.name == "img" and not 1 <= number <= 16384:
            return f"{key}={value!r} must be from 1 to 16384 pixels"
    return None


def _tokens(text: str) -> list[str | _Tag]:
    """The markup split into plain strings and tags (malformed tags included)."""
    tokens: list[str | _Tag] = []
    position = 0
    length = len(text)
    while position < length:
        bracket = text.find("[", position)
        if bracket < 0:
            tokens.append(text[position:])
            break
        if bracket > position:
            tokens.append(text[position:bracket])
        end = bracket + 1
        while end < length and text[end] not in "[]\n":
            end += 1
        if end < length and text[end] == "]":
            source = text[bracket:end + 1]
            tokens.append(_read_tag(text[bracket + 1:end], bracket, source))
            position = end + 1
        else:
            tokens.append(_Tag(bracket, "[", "", False, None, {},
                               error="a '[' that starts no tag (write [lb] for a bracket)"))
            position = bracket + 1
    return tokens


def _pair(tokens: list[str | _Tag]) -> None:
    """Match opening and closing tags; what stays unmatched gets an error."""
    stack: list[_Tag] = []
    for token in tokens:
        if isinstance(token, str) or token.error is not None or token.name in _SINGLE:
            continue
        if token.name == "img" and token.value is not None:
            continue  # [img=name] stands alone
        if not token.closing:
            stack.append(token)
            continue
        found = next((i for i in range(len(stack) - 1, -1, -1)
                      if _same(stack[i].name, token.name)), None)
        if found is None:
            token.error = f"[/{token.name}] closes nothing"
            continue
        for inner in stack[found + 1:]:
            inner.error = f"[{inner.name}] is never closed (the [/{token.name}] at offset " \
                          f"{token.offset} closes the [{stack[found].name}] around it)"
        opening = stack[found]
        opening.partner, token.partner = token, opening
        del stack[found:]
    for opening in stack:
        opening.error = f"[{opening.name}] is never closed"


def _same(a: str, b: str) -> bool:
    aliases = {"font_size": "size"}
    return aliases.get(a, a) == aliases.get(b, b)


# -- building runs --------------------------------------------------------------------------


@dataclass(slots=True)
class _Builder:
    runs: list[Run] = field(default_factory=list)
    parts: list[str] = field(default_factory=list)
    length: int = 0
    aligns: list[str] = field(default_factory=lambda: ["start"])
    paragraph_empty: bool = True
    pending_break: bool = False
    align_stack: list[str] = field(default_factory=list)

    def emit(self, text: str, form: Format) -> None:
        if not text:
            return
        if self.pending_break:
            self.pending_break = False
            if not text.startswith("\n"):
                self._add("\n", form)
        self._add(text, form)

    def _add(self, text: str, form: Format) -> None:
        if self.paragraph_empty:
            self.aligns[-1] = self.current_align()
        self.runs.append((text, form))
        self.parts.append(text)
        self.length += len(text)
        lines = text.count("\n")
        if lines:
            # Each new paragraph takes the alignment in force when its text starts.
            self.aligns.extend([self.current_align()] * lines)
            self.paragraph_empty = text.endswith("\n")
        else:
            self.paragraph_empty = False

    def image(self, ref: ImageRef, form: Format) -> None:
        if self.pending_break:
            self.pending_break = False
            self._add("\n", form)
        if self.paragraph_empty:
            self.aligns[-1] = self.current_align()
        self.runs.append((ref, form))
        self.parts.append(OBJECT_REPLACEMENT)
        self.length += 1
        self.paragraph_empty = False

    def current_align(self) -> str:
        return self.align_stack[-1] if self.align_stack else "start"

    def block(self, name: str, opening: bool, form: Format) -> None:
        """An alignment tag: a paragraph of its own from here."""
        if opening:
            if not self.paragraph_empty or self.pending_break:
                self.pending_break = False
                self._add("\n", form)
            self.align_stack.append(name)
            self.aligns[-1] = self.current_align()
        else:
            if self.align_stack:
                self.align_stack.pop()
            if not self.paragraph_empty:
                self.pending_break = True


def _apply(form: Format, tag: _Tag, start: int, link: int | None) -> Format:
    name = tag.name
    if name == "b":
        return replace(form, bold=True)
    if name == "i":
        return replace(form, italic=True)
    if name == "u":
        return replace(form, underline=True)
    if name == "s":
        return replace(form, strike=True)
    if name == "color":
        return replace(form, color=tag.value)
    if name in ("size", "font_size"):
        return replace(form, size=int(tag.value or 0))
    if name == "font":
        return replace(form, font=tag.value)
    if name == "url":
        return replace(form, link=link)
    number = {key: float(value) for key, value in tag.params.items()}
    if name == "wave":
        return replace(form, wave=(number.get("amp", 50.0), number.get("freq", 5.0)))
    if name == "shake":
        return replace(form, shake=(number.get("rate", 20.0), number.get("level", 5.0)))
    if name == "fade":
        first = start + int(number.get("start", 0.0))
        return replace(form, fade=(first, max(1, int(number.get("length", 10.0)))))
    return form


def parse_markup(text: str, *, strict: bool = False) -> Markup:
    """Parse markup (see the module's docstring for the tags).

    Args:
        text: the markup.
        strict: raise on the first problem instead of showing it as text.

    Raises:
        TypeError: when `text` is not a str.
        MarkupSyntaxError: in strict mode, naming the first bad tag and its offset.
    """
    if not isinstance(text, str):
        raise TypeError(f"markup must be a str, got {type(text).__name__} {text!r}")
    tokens = _tokens(text)
    _pair(tokens)
    errors = [MarkupError(token.offset, token.source, token.error)
              for token in tokens if isinstance(token, _Tag) and token.error is not None]
    errors.sort(key=lambda error: error.offset)
    if strict and errors:
        raise MarkupSyntaxError(errors[0])
    builder = _Builder()
    stack: list[tuple[_Tag, Format, int]] = []  # open tag, the format before it, its start
    form = PLAIN
    links: list[LinkRange] = []
    link_tags: dict[int, int] = {}
    skip_until: _Tag | None = None  # inside [img]name[/img]: the name is no text
    image_name: list[str] = []
    for token in tokens:
        if skip_until is not None:
            if token is skip_until:
                opening = skip_until.partner
                assert opening is not None
                builder.image(_image(opening, "".join(image_name).strip()), form)
                skip_until = None
            else:
                image_name.append(token if isinstance(token, str) else token.source)
            continue
        if isinstance(token, str):
            builder.emit(token, form)
            continue
        if token.error is not None:
            builder.emit(token.source, form)
            continue
        name = token.name
        if name == "lb" or name == "rb":
            builder.emit("[" if name == "lb" else "]", form)
        elif name == "br":
            builder.emit("\n", form)
        elif name == "img" and token.value is not None:
            builder.image(_image(token, token.value), form)
        elif name == "img":
            skip_until, image_name = token.partner, []
        elif name in _BLOCK:
            builder.block(name, not token.closing, form)
        elif not token.closing:
            link = None
            if name == "url":
                link = len(links)
                links.append(LinkRange(token.value or "", builder.length, builder.length,
                                       token.offset))
                link_tags[id(token)] = link
            stack.append((token, form, builder.length))
            form = _apply(form, token, builder.length, link)
        else:
            opening = token.partner
            while stack:
                open_tag, before, start = stack.pop()
                if open_tag is opening:
                    form = before
                    if open_tag.name == "url":
                        index = link_tags[id(open_tag)]
                        target = links[index].target or "".join(builder.parts)[start:].strip()
                        links[index] = LinkRange(target, start, builder.length, open_tag.offset)
                    break
    plain = "".join(builder.parts)
    aligns = tuple(builder.aligns[:plain.count("\n") + 1])
    runs = _merged(builder.runs)
    animated = any(form.animated for _content, form in runs)
    return Markup(text, plain, tuple(runs), aligns, tuple(links), tuple(errors), animated)


def _image(tag: _Tag, name: str) -> ImageRef:
    width = tag.params.get("width")
    height = tag.params.get("height")
    return ImageRef(name, None if width is None else int(float(width)),
                    None if height is None else int(float(height)), tag.offset)


def _merged(runs: list[Run]) -> list[Run]:
    merged: list[Run] = []
    for content, form in runs:
        if merged and isinstance(content, str) and isinstance(merged[-1][0], str) \
                and merged[-1][1] == form:
            merged[-1] = (merged[-1][0] + content, form)
        else:
            merged.append((content, form))
    return merged


def escape(text: str) -> str:
    """`text` as markup that shows it as it is: brackets become [lb] and [rb]."""
    return "".join("[lb]" if char == "[" else "[rb]" if char == "]" else char for char in text)


def strip_markup(text: str) -> str:
    """The plain text of a markup text (tags removed, escapes resolved)."""
    return parse_markup(text).plain_text


__all__ = ["ALIGNMENTS", "BASIC_COLORS", "PLAIN", "Format", "ImageRef", "LinkRange", "Markup",
           "MarkupError", "MarkupSyntaxError", "escape", "known_color_names",
           "parse_markup", "strip_markup"]
