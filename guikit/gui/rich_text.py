"""RichText: styled text from markup, with links, inline images, effects and a reveal.

The markup is Godot's BBCode dialect (`guikit.text.markup` lists the tags):
``[b]``, ``[i]``, ``[u]``, ``[s]``, ``[color=...]``, ``[size=N]``, ``[font=name]``,
``[img=name]``, ``[url=target]``, ``[center]``, ``[right]``, ``[wave]``,
``[shake]``, ``[fade]``, ``[lb]``/``[rb]``. It is parsed once when set (the
`markup` setter is the one place a string arrives) and laid out by the shared
text engine with the theme's fonts: bold and italic are DejaVu Sans Bold,
Oblique and Bold Oblique, real faces rather than slanted or smeared glyphs.

How it behaves:

* **Links** are focusable widgets of their own: Tab, the arrows and the D-pad
  reach them by geometry like any button, Return / A (or a click) calls
  ``on_link(target)``; hover and focus show in the [rich_text] style.
* **Reveal**: `visible_characters` (-1: all) and `reveal_speed` (characters per
  second, on the tree's time) type the text out; `reveal_all()` finishes, as do a
  click, Return or A on it while it reveals (the dialogue-box "skip"), and while it
  reveals the text itself can take the focus so those reach it.
* **Errors**: markup never raises when drawn. What is wrong shows as the text it is
  and is listed in `parse_errors` with its offset; ``strict=True`` raises a
  ValueError naming the tag and offset instead.
* **Long texts**: inside a ScrollView only the lines near the view are drawn, and
  scrolling redraws nothing until the view nears the edge of what was drawn.
"""

from __future__ import annotations

import bisect
import logging
import math
import weakref
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.container import ComponentT, Container
from guikit.gui.kit import checked_text_size, draw_box
from guikit.gui.properties import Observable
from guikit.gui.rich_text_draw import TypedLine, draw_lines, shown_lines, typed_line
from guikit.gui.rich_text_layout import Faces, Palette, RichLayout
from guikit.gui.weak import CallbackSlot
from guikit.i18n import localizer
from guikit.i18n.live import localize
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
)
from guikit.text.bidi import check_direction
from guikit.text.markup import Markup, MarkupError, parse_markup
from guikit.theme import Color, Style, fields
from guikit.theme.style import reader_field

if TYPE_CHECKING:
    from guikit.gui.root import Ticker
    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Rect, Renderer
    from guikit.resources import Picture
    from guikit.text.font import Font
    from guikit.theme import Theme
    from guikit.theme.section import Section

log = logging.getLogger(__name__)

BAND_MARGIN = 1.0
"""How many view heights above and below the visible part of a long text are drawn, so
that scrolling a little redraws nothing."""

_REGISTERED_IMAGES: dict[str, Picture] = {}


def register_image(name: str, image: Picture) -> None:
    """Make `image` available to every RichText's ``[img=name]``.

    Raises:
        TypeError: when `name` is not a str.
    """
    if not isinstance(name, str):
        raise TypeError(f"an image name is a str, got {name!r}")
    _REGISTERED_IMAGES[name] = image


def _font_table(section: Section, key: str) -> dict[str, Font]:
    found = section.lookup(key)
    if found is None:
        return {}
    _where, value = found
    if not isinstance(value, dict):
        raise section.fail(key, value, "must be a table of name = font")
    fonts = section.table(key)
    return {name: fonts.font(name) for name in value}


@dataclass(frozen=True, eq=False)
class RichTextStyle(Style):
    """How rich text looks: its faces, size, colours and links.

    ``[color=name]`` resolves a theme colour name through `text`, `text_bright`,
    `text_disabled`, `accent`, `accent_text` and `link`; ``[font=name]`` looks in the
    `fonts` sub-table (``[rich_text.fonts]``: name = a font) before guikit's packaged
    fonts.
    """

    section = "rich_text"

    font: Font = fields.font()
    bold_font: Font = fields.font("default-bold")
    italic_font: Font = fields.font("default-italic")
    bold_italic_font: Font = fields.font("default-bold-italic")
    text_size: int = fields.text_size()
    color: Color = fields.color("@text")
    text_bright: Color = fields.color("@text_bright")
    text_disabled: Color = fields.color("@text_disabled")
    accent: Color = fields.color("@accent")
    accent_text: Color = fields.color("@accent_text")
    link: Color = fields.color("@accent")
    link_hover: Color = fields.color("@text_bright")
    link_focus_fill: Color | None = fields.color("@accent")
    link_focus_text: Color = fields.color("@accent_text")
    link_underline: bool = fields.boolean(True)
    link_radius: int = fields.pixels(3, 0, 32)
    fonts: dict[str, Font] = reader_field(_font_table)


def _markup_text(value: Any) -> str:
    if isinstance(value, list | tuple) and all(isinstance(piece, str) for piece in value):
        return "".join(value)  # pieces, some of them messages now in the current language
    if not isinstance(value, str):
        raise TypeError(f"markup must be a str, a Msg or a list of them, got "
                        f"{type(value).__name__} {value!r}")
    return value


def _wrap_width(value: Any) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value) or value <= 0:
        raise ValueError(f"width must be a positive number of pixels or None, got {value!r}")
    return float(value)


def _speed(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value) or value < 0:
        raise ValueError(f"reveal_speed must be a finite number >= 0 (characters a second), "
                         f"got {value!r}")
    return float(value)


_ACCEPT_INPUTS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)


class _Link(Component):
    """One link of a RichText: a focus stop over its text (one rectangle per line)."""

    def __init__(self, index: int) -> None:
        super().__init__()
        self.index = index
        self.rects: list[Rect] = []
        self._armed = False

    @property
    def rich(self) -> RichText | None:
        parent = self.parent
        return parent if isinstance(parent, RichText) else None

    @property
    def is_selectable(self) -> bool:
        """Once its first character is shown (a link still to be revealed is not there)."""
        rich = self.rich
        return rich is not None and rich._link_shown(self.index)

    @property
    def target(self) -> str:
        """What `on_link` is called with."""
        rich = self.rich
        return "" if rich is None else rich._parsed.links[self.index].target

    @property
    def fragments(self) -> tuple[Rect, ...]:
        """The link's text on each line it covers, in the link's own coordinates (its
        rectangle is their union: a wrapped link's spans the words between them)."""
        x, y = self._position
        return tuple((rx - x, ry - y, rw, rh) for rx, ry, rw, rh in self.rects)

    def contains_point(self, x: float, y: float) -> bool:
        """Whether window pixel (x, y) is on the link's text (any of its lines)."""
        rich = self.rich
        if rich is None:
            return False
        ox, oy = rich.absolute_position
        return any(rx <= x - ox < rx + rw and ry <= y - oy < ry + rh
                   for rx, ry, rw, rh in self.rects)

    def activate(self) -> None:
        """Follow the link: `on_link(target)`; a link never stays active."""
        super().activate()
        if not self._is_active:
            return
        self.deactivate()
        rich = self.rich
        if rich is not None:
            rich._follow(self.index)

    def handle_event(self, event: Event) -> bool:
        """A left press on the link arms it; the release over it follows it."""
        if not isinstance(event, MouseButtonPressed | MouseButtonReleased) \
                or event.button != MouseButton.LEFT:
            return False
        rich = self.rich
        if rich is not None and rich.revealing:
            return False  # the press skips the reveal (the RichText takes it)
        inside = self.contains_point(event.x, event.y)
        if isinstance(event, MouseButtonPressed):
            self._armed = inside
            return inside
        armed, self._armed = self._armed, False
        if armed and inside and self.can_be_selected:
            self.activate()
        return armed

    def draw(self, renderer: Renderer) -> None:
        """The link's text in its state's colour, on the focus box when focused."""
        rich = self.rich
        if rich is not None:
            rich._draw_link(renderer, self)


class _RevealFocus(Component):
    """What takes the focus while the text reveals, so Return and A can skip it."""

    @property
    def is_selectable(self) -> bool:
        """While the parent RichText is revealing."""
        rich = self.parent
        return isinstance(rich, RichText) and rich.revealing

    def activate(self) -> None:
        """Return / A: show the whole text."""
        rich = self.parent
        if isinstance(rich, RichText):
            rich.reveal_all()

    def draw(self, renderer: Renderer) -> None:
        """Nothing: the text is the RichText's."""


class RichText(Container):
    """Text from markup: styles, colours, sizes, fonts, images, links, effects, a reveal.

    Args:
        markup: the text in Godot's BBCode dialect (see `guikit.text.markup`).
        width: wrap at this many pixels; None wraps at the width a layout gives it
            (and otherwise only at line breaks).
        on_link: called with a link's target when it is followed (a click, or Return /
            A on the focused link); a bound method is held weakly.
        visible_characters: how many characters are shown (-1: all; with a
            `reveal_speed`, -1 starts the reveal at the first character).
        reveal_speed: characters per second the reveal adds, on the tree's time (0:
            it stays where `visible_characters` puts it).
        on_revealed: called when a reveal reaches the end (or is skipped).
        strict: raise ValueError for bad markup instead of showing it as text.
        images: name -> picture for ``[img=name]`` (before `register_image`'s and paths).
        fonts: name -> font for ``[font=name]`` (before the theme's).
        text_size: the body's text size in pixels, replacing the theme's.
        direction: the paragraphs' base direction: "auto", "ltr" or "rtl".
        position: (x, y) relative to the parent.

    Raises:
        TypeError: for markup that is not a str.
        ValueError: for a bad width, speed or direction, or (strict) bad markup.
    """

    style_section = "rich_text"
    family = "text"
    sequential_navigation = False
    on_link = CallbackSlot()
    on_revealed = CallbackSlot()
    width = Observable(None, convert=_wrap_width, layout=True, notify="_relayout",
                       doc="The wrap width in pixels, or None.")
    reveal_speed = Observable(0.0, convert=_speed, redraw=False, notify="_sync_time",
                              doc="Characters per second the reveal adds (0: none).")
    text_size = Observable(None, convert=lambda value: None if value is None
                           else checked_text_size(value), layout=True, notify="_relayout",
                           doc="The body's text size in pixels, or None for the theme's.")
    direction = Observable("auto", convert=check_direction, layout=True, notify="_relayout",
                           doc='The base direction: "auto", "ltr" or "rtl".')
    # The values behind the Observables, which the widget reads directly.
    _width: float | None
    _reveal_speed: float
    _text_size: int | None
    _direction: str

    def __init__(self, markup: str | Msg | list[str | Msg] = "", *,
                 width: float | None = None,
                 on_link: Callable[[str], object] | None = None,
                 visible_characters: int = -1, reveal_speed: float = 0.0,
                 on_revealed: Callable[[], object] | None = None, strict: bool = False,
                 images: Mapping[str, Picture] | None = None,
                 fonts: Mapping[str, Font] | None = None, text_size: int | None = None,
                 direction: str = "auto",
                 position: tuple[float, float] = (0.0, 0.0),
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(position=position, min_size=min_size, max_size=max_size)
        self._strict = bool(strict)
        self._images = dict(images or {})
        self._fonts = dict(fonts or {})
        self._parsed: Markup = parse_markup("")
        self._laid: RichLayout | None = None
        self._laid_key: tuple[Any, ...] | None = None
        # Without a width: the text's own width, laid out once (what a wrap compares with).
        self._unwrapped: RichLayout | None = None
        self._unwrapped_key: tuple[Any, ...] | None = None
        self._height_stale = False  # a new wrap width changed the height mid-layout
        self._link_starts: list[int] = []
        self._longest_link = 0
        # While it reveals or moves: the whole lines, recorded once (draw_background).
        self._still: tuple[Any, Any] | None = None
        # While it reveals: the line being typed, recorded whole (None: drawn each frame).
        self._typed: tuple[Any, TypedLine | None] | None = None
        self._links: list[_Link] = []
        self._shown = math.inf
        self._time = 0.0
        self._ticker: Ticker | None = None
        self._band: tuple[float, float] | None = None
        self._watched: list[weakref.ref[Any]] = []
        self._skip_input: tuple[object, ...] | None = None
        self._reveal_focus = _RevealFocus()
        super().pack(self._reveal_focus)
        self.on_link = on_link
        self.on_revealed = on_revealed
        self.width = width
        self.text_size = text_size
        self.direction = direction
        self.reveal_speed = reveal_speed
        self.markup = markup
        if visible_characters >= 0 or self._reveal_speed == 0:
            # With a reveal_speed and no start of its own, the text types itself out
            # from its first character (what a dialogue box made with a speed wants).
            self.visible_characters = visible_characters

    @classmethod
    def example(cls) -> RichText:
        """A typical rich text: styles, a colour and a link, wrapped."""
        return cls("[b]Rich[/b] [i]text[/i] in [color=accent]colour[/color], "
                   "with a [url=guide]link[/url].", width=220)

    # -- markup -----------------------------------------------------------------------------

    @property
    def markup(self) -> str:
        """The markup; setting it parses it (once) and lays it out again.

        A `guikit.i18n.Msg` (its message written in markup, its fields markup too), or a
        list of strings and messages joined, is shown in the current language and again
        after every `set_language` (resolved as markup: `guikit.i18n.markup_messages`).
        With a `reveal_speed`, new markup is revealed from its start.

        Raises:
            TypeError: when it is not a str.
            ValueError: in strict mode, naming the first bad tag and its offset.
        """
        return self._parsed.source

    @markup.setter
    def markup(self, value: str | Msg | list[str | Msg] | tuple[str | Msg, ...]) -> None:
        with localizer.default.markup():  # pseudo's brackets as [lb] and [rb]
            text = _markup_text(localize(self, "markup", value))
        if text == self._parsed.source and self._laid_key is not None:
            return
        parsed = parse_markup(text, strict=self._strict)
        self._parsed = parsed
        if parsed.errors:
            log.debug("markup problems: %s", "; ".join(map(str, parsed.errors)))
        self._relayout()
        if self._strict:
            problems = self._layout().problems
            if problems:
                raise ValueError(f"markup error: {problems[0]}")
        self._rebuild_links()
        if self._reveal_speed > 0:
            self._set_shown(0.0)
        # Whether the text can take the focus for the skip may change with the text alone
        # (from empty to a text shown up to 0 characters).
        self._place_reveal_focus()
        self._reveal_focus._notify_availability()
        self._sync_time()

    @property
    def plain_text(self) -> str:
        """The text without its tags (an inline image is one U+FFFC)."""
        return self._parsed.plain_text

    @property
    def parse_errors(self) -> tuple[MarkupError, ...]:
        """What is wrong with the markup, each with its offset: bad or unknown tags, tags
        never closed, and fonts or images that name nothing (found when laid out)."""
        problems = self._layout().problems
        return tuple(sorted((*self._parsed.errors, *problems), key=lambda e: e.offset))

    @property
    def links(self) -> tuple[str, ...]:
        """The links' targets, in order."""
        return tuple(link.target for link in self._parsed.links)

    @property
    def strict(self) -> bool:
        """Whether bad markup raises (set at construction)."""
        return self._strict

    # -- reveal -----------------------------------------------------------------------------

    @property
    def visible_characters(self) -> int:
        """How many characters are shown; -1 when all are."""
        if self._shown >= len(self._parsed.plain_text):
            return -1
        return int(self._shown)

    @visible_characters.setter
    def visible_characters(self, value: int) -> None:
        if isinstance(value, bool) or not isinstance(value, int):
            raise TypeError(f"visible_characters must be an int, got {value!r}")
        self._set_shown(math.inf if value < 0 else float(value))
        self._sync_time()

    @property
    def revealing(self) -> bool:
        """Whether part of the text is still hidden."""
        return self._shown < len(self._parsed.plain_text)

    def reveal_all(self) -> None:
        """Show the whole text now (calls `on_revealed` when something was hidden)."""
        if self.revealing:
            self._set_shown(math.inf)
            self._sync_time()
            callback = self.on_revealed
            if callback is not None:
                callback()

    def _set_shown(self, value: float) -> None:
        before = self._shown
        length = len(self._parsed.plain_text)
        was_revealing = before < length
        self._shown = value
        if int(min(before, length)) == int(min(value, length)):
            return
        self.invalidate_background()
        low, high = sorted((min(before, length), min(value, length)))
        # Only the links around the newly shown (or hidden) characters: links come in
        # the order they start, so two bisections find them among hundreds.
        starts = self._link_starts
        first = bisect.bisect_left(starts, low - self._longest_link)
        for link in self._links[first:bisect.bisect_left(starts, high)]:
            span = self._parsed.links[link.index]
            if span.start < high and span.end > low:
                link.invalidate()
            if (span.start < before) != (span.start < value):
                link._notify_availability()
        if was_revealing != (value < length):
            self._place_reveal_focus()
            self._reveal_focus._notify_availability()

    def _link_shown(self, index: int) -> bool:
        return self._enabled and self._parsed.links[index].start < self._shown

    # -- time -------------------------------------------------------------------------------

    def _wants_time(self) -> bool:
        return (self.revealing and self._reveal_speed > 0) or self._parsed.animated

    def _sync_time(self, *_: Any) -> None:
        """Ask the tree for time while the reveal or an effect needs it (again after moving
        to another tree: a ticker ends when its owner leaves its tree)."""
        wanted = self._wants_time()
        ticker = self._ticker
        if ticker is not None and (not wanted or not getattr(ticker, "active", True)):
            ticker.cancel()
            self._ticker = ticker = None
        if wanted and ticker is None:
            root = self.root
            if root is not None:
                self._ticker = root.add_ticker(self._tick, owner=self)

    def _set_parent(self, parent: Container | None) -> None:
        super()._set_parent(parent)
        if parent is not None:
            self._sync_time()  # packed: the reveal runs on this tree's time from now

    def _tick(self, dt: float) -> None:
        """The tree's time: the reveal moves on, effects move."""
        if self.revealing and self._reveal_speed > 0:
            self._set_shown(self._shown + self._reveal_speed * dt)
            if not self.revealing:
                self._sync_time()
                callback = self.on_revealed
                if callback is not None:
                    callback()
        if self._parsed.animated:
            self._time += dt
            self.invalidate_background()
            for link in self._links:
                if any((form.link == link.index and form.animated)
                       for _content, form in self._parsed.runs):
                    link.invalidate()

    # -- input ------------------------------------------------------------------------------

    def on_event(self, event: Event) -> bool:
        """A click, Return or A while revealing shows it all; then links' navigation."""
        if not (self._enabled and self._visible):
            return False
        if isinstance(event, MouseButtonPressed) and event.button == MouseButton.LEFT \
                and self.revealing:
            self.reveal_all()
            return True
        if isinstance(event, _ACCEPT_INPUTS):
            ident = _input_id(event)
            if is_press(event) and self.revealing and \
                    self.actions.action_for(event) is UIAction.ACCEPT:
                self._skip_input = ident
                self.reveal_all()
                return True
            if not is_press(event) and ident == self._skip_input:
                self._skip_input = None
                return True  # the skip's release follows no link
        return super().on_event(event)

    def _hit_local(self, x: float, y: float) -> Component | None:
        # A link is hit on its text only (a wrapped link's box covers other words).
        for link in self._links:
            if link._visible and any(rx <= x < rx + rw and ry <= y < ry + rh
                                     for rx, ry, rw, rh in link.rects):
                return link
        return None

    def _follow(self, index: int) -> None:
        callback = self.on_link
        if callback is not None:
            callback(self._parsed.links[index].target)

    # -- layout -----------------------------------------------------------------------------

    def _style(self, theme: Theme | None = None) -> RichTextStyle:
        return (theme or self.layout_theme).style_for(self, RichTextStyle)

    def _wrap_at(self) -> float | None:
        """Where lines wrap: `width`, else the narrower of the width a layout gave it and
        its max_size, when the text is wider than that; else nowhere."""
        if self._width is not None:
            return self._width
        natural = self._natural_width()
        limit = self._max_size[0]
        if self._size[0] > 0:
            limit = min(limit, self._size[0])
        if natural is not None and limit + 0.5 < natural:
            return max(1.0, limit)
        return None

    def _natural_width(self) -> float | None:
        laid = self._unwrapped
        return None if laid is None else laid.width

    def _layout(self, theme: Theme | None = None) -> RichLayout:
        """The text laid out with the theme's style at the wrap width (cached)."""
        theme = theme or self.layout_theme
        style = self._style(theme)
        size = self._text_size or style.text_size
        key: tuple[Any, ...]
        if self._width is None:
            key = (theme, id(self._parsed), None, size, self._direction)
            if self._unwrapped is None or self._unwrapped_key != key:
                self._unwrapped = self._make_layout(style, size, None)
                self._unwrapped_key = key
        wrap = self._wrap_at()
        key = (theme, id(self._parsed), wrap, size, self._direction)
        if self._laid is None or self._laid_key != key:
            if wrap is None and self._unwrapped is not None and self._width is None:
                self._laid = self._unwrapped
            else:
                self._laid = self._make_layout(style, size, wrap)
            self._laid_key = key
            self._place_links()
        return self._laid

    def _make_layout(self, style: RichTextStyle, size: int, wrap: float | None) -> RichLayout:
        faces = Faces(style.font, style.bold_font, style.italic_font, style.bold_italic_font,
                      {**style.fonts, **self._fonts})
        roles = {"text": style.color, "text_bright": style.text_bright,
                 "text_disabled": style.text_disabled, "accent": style.accent,
                 "accent_text": style.accent_text, "link": style.link}
        palette = Palette(style.color, roles, style.link)
        return RichLayout(self._parsed, faces, palette, size, wrap, self._image_named,
                          self._direction)

    def _image_named(self, name: str) -> Picture | None:
        return self._images.get(name) or _REGISTERED_IMAGES.get(name)

    def _relayout(self, *_: Any) -> None:
        self._laid = None
        self._laid_key = None
        self._unwrapped = None
        self._band = None
        self.invalidate_layout()
        self.invalidate_background()

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The laid-out text's size: its wrap width (or widest line) by its lines' height."""
        laid = self._layout(theme)
        width = self._width if self._width is not None else (self._natural_width() or 0.0)
        return math.ceil(width), math.ceil(laid.height)

    def whole_lines_height(self, limit: float) -> float:
        """The height of the lines from the top that fit in `limit` pixels whole (at least
        the first line's): a view of this height shows no line cut at its bottom."""
        block = self._layout().block
        height = 0.0
        for line in block.lines:
            bottom = line.y + line.height
            if bottom > limit and height > 0:
                break
            height = bottom
        return height

    def _sized_by_children(self) -> bool:
        return False

    def _on_resized(self) -> None:
        super()._on_resized()
        if self._width is None and self._laid_key is not None \
                and self._laid_key[2] != self._wrap_at():
            before = self._laid.height if self._laid is not None else 0.0
            laid = self._layout()
            self.invalidate_background()
            if math.ceil(laid.height) != math.ceil(before):
                # Height for width: the layout that gave this width is running now, so
                # the new height is asked for when it is done (at the next draw).
                self._height_stale = True

    def draw(self, renderer: Renderer) -> None:
        """The text and its links (see `draw_background`)."""
        if self._height_stale:
            self._height_stale = False
            self.invalidate_layout()
        self._sync_time()  # a text is drawn in a tree: the tree whose time it takes
        super().draw(renderer)

    def arrange(self) -> None:
        """The links over their text, the reveal's focus over everything while it reveals."""
        self._layout()
        self._place_reveal_focus()
        self._place_links()

    def _place_reveal_focus(self) -> None:
        # Only while revealing is there something to focus: otherwise it takes no room
        # (and covers no link).
        self._reveal_focus._apply_rect(0.0, 0.0, *(self._size if self.revealing else (0, 0)))

    def _rebuild_links(self) -> None:
        for link in self._links:
            super().remove(link)
        self._links = []
        spans = self._parsed.links
        self._link_starts = [span.start for span in spans]
        self._longest_link = max((span.end - span.start for span in spans), default=0)
        for index in range(len(self._parsed.links)):
            link = _Link(index)
            self._links.append(link)
            super().pack(link)
        self._place_links()

    def _place_links(self) -> None:
        laid = self._laid
        if laid is None:
            return
        for link in self._links:
            rects = laid.link_rects[link.index] if link.index < len(laid.link_rects) else []
            link.rects = rects
            if rects:
                left = min(r[0] for r in rects)
                top = min(r[1] for r in rects)
                right = max(r[0] + r[2] for r in rects)
                bottom = max(r[1] + r[3] for r in rects)
                link._apply_rect(left, top, right - left, bottom - top)
            else:
                link._apply_rect(0.0, 0.0, 0.0, 0.0)
            link.invalidate()

    def pack(self, component: ComponentT) -> ComponentT:
        """A RichText holds its links only.

        Raises:
            TypeError: always.
        """
        raise TypeError("a RichText holds its own links; put it in a box beside others")

    def remove(self, component: Component) -> None:
        """A RichText keeps its links.

        Raises:
            TypeError: always.
        """
        raise TypeError("a RichText keeps its links; set markup to change them")

    # -- drawing ----------------------------------------------------------------------------

    def _visible_band(self) -> tuple[float, float]:
        """The part of the text (pixels from its top) that the views around it show."""
        height = self._size[1]
        top, bottom = 0.0, height
        node = self.parent
        _, y = self.absolute_position
        views: list[Any] = []
        while node is not None:
            if getattr(node, "_clips_content", False):
                views.append(node)
                _, vy = node.absolute_position
                top = max(top, vy - y)
                bottom = min(bottom, vy + node._size[1] - y)
            node = node.parent
        self._watch(views)
        if bottom <= top:
            return (0.0, 0.0)
        return top, bottom

    def _watch(self, views: list[Any]) -> None:
        known = [ref() for ref in self._watched]
        if known == views:
            return
        self._watched = [weakref.ref(view) for view in views]
        for view in views:
            view._add_scroll_watcher(self)

    def _view_scrolled(self) -> None:
        """A view around the text scrolled: redraw when it shows more than was drawn."""
        drawn = self._band
        if drawn is None:
            return
        top, bottom = self._visible_band()
        if top < drawn[0] or bottom > drawn[1]:
            self.invalidate_background()
            for link in self._links:
                link.invalidate()

    def _drawn_band(self) -> tuple[float, float]:
        top, bottom = self._visible_band()
        margin = (bottom - top) * BAND_MARGIN if bottom > top else 0.0
        band = (max(0.0, top - margin), bottom + margin)
        self._band = band
        return band

    def _reveal_index(self) -> int:
        shown = self._shown
        return len(self._parsed.plain_text) if shown == math.inf else int(shown)

    def draw_background(self, renderer: Renderer) -> None:
        """The text (all but the links), only the lines near what is in view.

        While it reveals or moves, the lines already shown whole and the pieces that do
        not move are recorded once and replayed: a frame draws the line being typed and
        the moving pieces.
        """
        laid = self._layout(renderer.theme)
        band = self._drawn_band()
        reveal = self._reveal_index()
        if not (self.revealing or self._parsed.animated):
            self._still = self._typed = None
            draw_lines(renderer, laid, (0.0, 0.0), band, reveal=reveal, time=self._time)
            return
        whole, rest = shown_lines(laid, band, reveal)
        key = (renderer.cache_key, id(laid), whole)
        if self._still is None or self._still[0] != key:
            renderer.begin_recording()
            try:
                draw_lines(renderer, laid, (0.0, 0.0), whole, reveal=reveal, time=self._time,
                           animated=False)
            finally:
                self._still = (key, renderer.end_recording())
        renderer.replay(self._still[1])
        if rest and not self._parsed.animated:
            typed = self._typed_line(renderer, laid, rest.start)
            if typed is not None:
                renderer.replay(typed.shown(reveal))
                # The lines after it start past the reveal: nothing of them is drawn.
                rest = range(rest.start + 1, rest.stop)
        draw_lines(renderer, laid, (0.0, 0.0), rest, reveal=reveal, time=self._time,
                   animated=False)
        if self._parsed.animated:
            draw_lines(renderer, laid, (0.0, 0.0), band, reveal=reveal, time=self._time,
                       animated=True)


    def _typed_line(self, renderer: Renderer, laid: RichLayout, number: int) -> TypedLine | None:
        key = (renderer.cache_key, id(laid), number)
        if self._typed is None or self._typed[0] != key:
            self._typed = (key, typed_line(renderer, laid, number))
        return self._typed[1]

    def _draw_link(self, renderer: Renderer, link: _Link) -> None:
        laid = self._layout(renderer.theme)
        span = self._parsed.links[link.index]
        reveal = self._reveal_index()
        if span.start >= reveal:
            return
        band = self._band or self._drawn_band()
        style = self._style(renderer.theme)
        color = style.link
        if link.is_selected and self._enabled and style.link_focus_fill is not None:
            shown = laid.block.selection_rects(span.start, min(span.end, reveal))
            for rx, ry, rw, rh in shown:
                if ry + rh >= band[0] and ry <= band[1]:
                    draw_box(renderer, (rx - 2, ry, rw + 4, rh), style.link_focus_fill,
                             radius=style.link_radius)
            color = style.link_focus_text
        elif link.hovered or link.is_selected:
            color = style.link_hover
        draw_lines(renderer, laid, (0.0, 0.0), band, reveal=reveal, time=self._time,
                   link=link.index, link_color=color, underline_links=style.link_underline)

    def __repr__(self) -> str:
        text = self._parsed.plain_text
        return f"<RichText {text[:24]!r}{'...' if len(text) > 24 else ''}>"


def _input_id(event: Event) -> tuple[object, ...]:
    if isinstance(event, KeyPressed | KeyReleased):
        return ("key", int(event.key))
    return ("pad", getattr(event, "controller", 0), int(getattr(event, "button", 0)))


__all__ = ["BAND_MARGIN", "RichText", "RichTextStyle", "register_image"]
