"""Dropdown: a button showing the chosen option that opens a list of all of them.

The open list is a popup (`guikit.gui.popup`): drawn above every other widget and
outside any container's rectangle, below the dropdown or above it when there is
no room below, always inside the window. While it is open it takes all input:
Up/Down (D-pad) move in it, PageUp/PageDown/Home/End jump, typing a letter jumps to
the next option starting with it, the wheel scrolls,
Return or A (or a click on a row) chooses, Escape or B (or a press outside it)
closes it unchanged.

Long lists cost what a short one does: the open list draws only the rows it
shows (`max_rows`), and the width of the widest option is measured once per
options and theme, not on every layout and opening. Past `MEASURED_ALL`
options only the `MEASURED_LONGEST` longest (by characters) are measured: a
rarer option wider than those is cut at the list's edge. Typing a letter looks
the options up in an index of their first letters.
"""

from __future__ import annotations

import bisect
import heapq
import math
import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.container import Container
from guikit.gui.kit import (
    FittedObservable,
    Pressable,
    action_of,
    checked_index,
    checked_options,
    draw_box,
    draw_chevron,
    enabled_in_tree,
    state_look,
)
from guikit.gui.popup import Popup, popups_of
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    TextTyped,
)
from guikit.text.font import Font
from guikit.theme import Color, Skins, Style, fields

if TYPE_CHECKING:
    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

MEASURED_ALL = 1000
"""Up to this many options, every one is measured for the width."""
MEASURED_LONGEST = 64
"""Past `MEASURED_ALL` options, how many of the longest are measured (100,000 options
took 2-4 s to measure at each layout and each opening of the list)."""

_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)
_MOVES = {UIAction.UP: -1, UIAction.DOWN: 1}


@dataclass(frozen=True, eq=False)
class DropdownStyle(Style):
    """How dropdowns look: a button-like box with an arrow, and the list it opens.

    Skins ([dropdown.normal], [dropdown.selected], [dropdown.pressed], optional
    [dropdown.disabled]) fall back to the button's; the arrow uses the skin's text
    colour. The open list is a rounded box of rows; the highlighted row is filled
    with `row_highlight`, the chosen option has a bar of it on its left.
    """

    section = "dropdown"
    fallback = ("button",)

    font: Font = fields.font()
    text_size: int = fields.text_size()
    padding: tuple[int, int] = fields.padding((14, 10))
    arrow_size: int = fields.pixels(12, 4, 128)
    min_width: int = fields.pixels(160, 0, 4096)
    skins: Skins = fields.skins(("normal", "selected", "pressed"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""
    list_fill: Color = fields.color("@field")
    list_border: Color | None = fields.color("@field_border")
    list_border_width: int = fields.pixels(1, 0, 16)
    list_radius: int = fields.pixels(6, 0, 64)
    list_gap: int = fields.pixels(4, 0, 64)
    max_rows: int = fields.integer(8, 1, 200)
    row_padding: tuple[int, int] = fields.padding((14, 6))
    row_text: Color = fields.color("@surface_text")
    row_highlight: Color = fields.color("@accent")
    row_highlight_text: Color = fields.color("@accent_text")
    window_margin: int = fields.pixels(4, 0, 256)


def place_list(anchor: tuple[float, float, float, float], width: float, row_height: float,
               rows: int, window: tuple[float, float] | None, *, gap: float, margin: float,
               chrome: float) -> tuple[float, float, float, float, int]:
    """Where a list of `rows` rows goes under (or over) `anchor`, inside `window`.

    Below when it fits there, else above when it fits there, else on the roomier side
    with as many rows as fit (at least one). `chrome` is the list's border, top plus
    bottom.

    Returns:
        (x, y, width, height, rows shown).
    """
    ax, ay, _aw, ah = anchor
    height = rows * row_height + chrome
    if window is None:
        return ax, ay + ah + gap, width, height, rows
    win_w, win_h = window
    below = win_h - margin - (ay + ah + gap)
    above = ay - gap - margin
    if height <= below or (height > above and below >= above):
        room, downward = below, True
    else:
        room, downward = above, False
    if height > room:
        rows = max(1, min(rows, int((room - chrome) // row_height)))
        height = rows * row_height + chrome
    y = ay + ah + gap if downward else ay - gap - height
    y = min(max(margin, y), win_h - margin - height)
    x = min(ax, win_w - margin - width)
    return round(max(margin, x)), round(max(0.0, y)), width, height, rows


class Dropdown(Pressable[DropdownStyle]):
    """One of `options`, chosen from a list that opens over everything.

    Args:
        options: the choices (any values, shown with `str`); at least one.
        index: the chosen option's index.
        on_change: called with the chosen option (`value`) after every change of
            `index` (held weakly when a bound method); never when it stays the same.
        position: (x, y) relative to the parent.
        size: (width, height); None: the widest option plus the arrow and padding.
        enabled: a disabled dropdown is dimmed and ignores input.
        tooltip: text a tooltip layer shows over it.

    Raises:
        TypeError: when options is not a sequence (or is a string), or index not an int.
        ValueError: when options is empty or index is out of range.
    """

    family = "overlay"
    style_section = "dropdown"
    on_change = CallbackSlot()
    options: FittedObservable[tuple[Any, ...]] = FittedObservable(
        (), fit="_fit_options", layout=True, localized=True, notify="_options_changed",
        doc="The choices (a tuple; guikit.i18n.Msg ones show translated).")
    index: FittedObservable[int] = FittedObservable(
        0, fit="_fit_index", notify="_index_changed",
        doc="The chosen option's index (ValueError out of range).")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    # The values behind the Observables, which the widget reads directly.
    _options: tuple[Any, ...]
    _index: int
    _tooltip: str

    def __init__(self, options: Sequence[Any], index: int = 0, *,
                 on_change: Callable[[Any], object] | None = None,
                 position: tuple[float, float] = (0.0, 0.0),
                 size: tuple[float, float] | None = None, enabled: bool = True,
                 tooltip: str | Msg = "", min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(position=position, size=size, enabled=enabled, min_size=min_size,
                         max_size=max_size)
        self.options = options
        self.index = index
        self.on_change = on_change
        self.tooltip = tooltip
        self._popup: Popup | None = None
        self._texts: tuple[str, ...] | None = None
        self._folded: dict[str, list[int]] | None = None
        self._widest: tuple[Font, int, float] | None = None

    @classmethod
    def example(cls) -> Dropdown:
        """A typical dropdown."""
        return cls(["640 x 360", "1280 x 720", "1920 x 1080"], 1)
    def _fit_options(self, value: Any) -> tuple[Any, ...]:
        return checked_options(value)

    def _fit_index(self, value: Any) -> int:
        return checked_index(value, len(self._options))

    def _options_changed(self, _options: tuple[Any, ...]) -> None:
        self._texts = self._folded = self._widest = None
        self.close()
        if self._index >= len(self._options):
            self.index = 0

    def _index_changed(self, _index: int) -> None:
        callback = self.on_change
        if callback is not None:
            callback(self.value)

    @property
    def value(self) -> Any:
        """The chosen option; setting it chooses that option (ValueError when absent)."""
        return self._options[self._index]

    @value.setter
    def value(self, option: Any) -> None:
        if option not in self._options:
            raise ValueError(f"{option!r} is not one of the options {list(self._options)!r}")
        self.index = self._options.index(option)

    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    def option_texts(self) -> tuple[str, ...]:
        """Each option as shown (`str(option)`), made once per options."""
        if self._texts is None:
            self._texts = tuple(str(option) for option in self._options)
        return self._texts

    def next_starting_with(self, letter: str, after: int) -> int | None:
        """The first option after index `after` (wrapping round) whose text starts with
        `letter`, ignoring case; None when none does."""
        letter = letter.casefold()
        if not letter:
            return None
        if self._folded is None:
            starts: dict[str, list[int]] = {}
            for index, text in enumerate(self.option_texts()):
                starts.setdefault(text.casefold()[:1], []).append(index)
            self._folded = starts
        if len(letter) > 1:  # "ß" folds to "ss": no one-character key holds it
            folded = [text.casefold() for text in self.option_texts()]
            found = [i for i, text in enumerate(folded) if text.startswith(letter)]
        else:
            found = self._folded.get(letter, [])
        if not found:
            return None
        position = bisect.bisect_right(found, after)
        return found[position] if position < len(found) else found[0]

    def widest_option(self, style: DropdownStyle) -> float:
        """The width of the widest option in `style`'s font, measured once per font and size.

        Past `MEASURED_ALL` options, the widest of the `MEASURED_LONGEST` longest.
        """
        font, size = style.font, style.text_size
        cached = self._widest
        if cached is not None and cached[0] is font and cached[1] == size:
            return cached[2]
        texts = self.option_texts()
        if len(texts) > MEASURED_ALL:
            texts = tuple(heapq.nlargest(MEASURED_LONGEST, texts, key=len))
        width = float(max(font.measure(text, size)[0] for text in texts))
        self._widest = (font, size, width)
        return width

    # -- the list -------------------------------------------------------------------------

    @property
    def is_open(self) -> bool:
        """Whether the list is open (it then takes all input)."""
        return self._popup is not None and self._popup.is_open

    @property
    def list_rect(self) -> tuple[float, float, float, float] | None:
        """The open list's rectangle in window pixels, or None when closed."""
        popup = self._popup
        if popup is None or not popup.is_open:
            return None
        content = popup.content
        content.layout()
        return (*content.position, *content.size)

    def open(self) -> bool:
        """Open the list over everything (the chosen option highlighted).

        Returns:
            False when it cannot open: disabled, hidden, or not packed into a container.
        """
        if self.is_open:
            return True
        if not (self._visible and enabled_in_tree(self)) or self.parent is None:
            return False
        options = _OptionList(self)
        content = Container()
        content.pack(options)
        self._popup = popups_of(self).open(
            content, modal=True, close_on_outside=True, on_close=self._list_closed,
            on_resize=options.place, owner=self)
        if self._popup.content.window_size is None:
            options.place(None)
        self.invalidate()
        return True

    def close(self) -> None:
        """Close the list; the chosen option stays as it was."""
        popup = self._popup
        if popup is not None:
            popup.close()

    def _list_closed(self, _dismissed: bool) -> None:
        self._popup = None
        self.invalidate()

    def _choose(self, index: int) -> None:
        self.close()
        self.index = index

    # -- events ---------------------------------------------------------------------------

    def on_tap(self) -> None:
        """A tap (Return, A, or a click on it) opens the list."""
        self.deactivate()
        self.open()

    # -- layout and drawing ---------------------------------------------------------------

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The widest option plus the padding and the arrow; the style's min_width at least."""
        style = theme.style_for(self, DropdownStyle)
        pad_x, pad_y = style.padding
        width = self.widest_option(style) + 3 * pad_x + style.arrow_size
        height = style.font.metrics(style.text_size).box_height + 2 * pad_y
        return max(float(style.min_width), float(width)), float(height)

    def draw(self, renderer: Renderer) -> None:
        """The skin of the state, the chosen option, and the arrow at the right."""
        style = renderer.theme.style_for(self, DropdownStyle)
        if self.is_open:
            state = "pressed"
        elif self._is_selected or self._hovered:
            state = "selected"
        else:
            state = "normal"
        look = state_look(self, style, state, enabled_in_tree(self))  # style.transition
        skin = look.skin(style.skins)
        x, y = self._position
        width, height = self._size
        skin.draw(renderer, (x, y, width, height))
        pad_x, _pad_y = style.padding
        arrow_x = x + width - pad_x - style.arrow_size / 2
        draw_chevron(renderer, (arrow_x, y + height / 2), style.arrow_size, skin.text_color,
                     pointing="up" if self.is_open and self._opens_upward() else "down")
        metrics = style.font.metrics(style.text_size)
        baseline = y + (height + metrics.cap_height) / 2.0
        room = max(0.0, width - 3 * pad_x - style.arrow_size)
        renderer.push_clip((x + pad_x, y, room, height))
        renderer.text(str(self.value), (round(x + pad_x), round(baseline - metrics.ascender)),
                      font=style.font, size=style.text_size, color=skin.text_color)
        renderer.pop_clip()

    def _opens_upward(self) -> bool:
        rect = self.list_rect
        return rect is not None and rect[1] < self.absolute_position[1]

    def __repr__(self) -> str:
        return f"<Dropdown {self.value!r} ({self._index + 1}/{len(self._options)})>"


class _OptionList(Component):
    """The open list: every option as a row, one highlighted; scrolls past `max_rows`."""

    def __init__(self, owner: Dropdown) -> None:
        super().__init__()
        self._owner = weakref.ref(owner)
        self._count = len(owner.options)
        self.highlight = owner.index
        self.first = 0
        self.rows = self._count
        self._armed = False

    @property
    def is_selectable(self) -> bool:
        return True

    @property
    def owner(self) -> Dropdown | None:
        return self._owner()

    def _style(self) -> DropdownStyle:
        owner = self.owner
        theme = owner.layout_theme if owner is not None else self.layout_theme
        return theme.style(DropdownStyle, owner.style_section if owner else "dropdown")

    def row_height(self, style: DropdownStyle) -> float:
        return float(style.font.metrics(style.text_size).box_height + 2 * style.row_padding[1])

    def place(self, window: tuple[float, float] | None) -> None:
        """Put the list under (or over) its dropdown, inside the window."""
        owner = self.owner
        content = self.parent
        if owner is None or content is None:
            return
        root = owner.root
        if root is not None:
            root.layout()
        style = self._style()
        row = self.row_height(style)
        border = style.list_border_width if style.list_border is not None else 0
        widest = owner.widest_option(style)
        width = max(owner.size[0], widest + 2 * style.row_padding[0] + 2 * border)
        anchor = (*owner.absolute_position, *owner.size)
        x, y, width, height, rows = place_list(
            anchor, width, row, min(self._count, style.max_rows), window,
            gap=style.list_gap, margin=style.window_margin, chrome=2 * border)
        self.rows = rows
        self._scroll_to(self.highlight)
        content.position = (x, y)
        content.size = (width, height)
        self._apply_rect(0.0, 0.0, width, height)
        self.invalidate()

    def _scroll_to(self, index: int) -> None:
        if index < self.first:
            self.first = index
        elif index >= self.first + self.rows:
            self.first = index - self.rows + 1
        self.first = max(0, min(self.first, self._count - self.rows))

    def _move_to(self, index: int) -> None:
        index = max(0, min(self._count - 1, index))
        if index != self.highlight:
            self.highlight = index
            self._scroll_to(index)
            self.invalidate()

    def _row_at(self, x: float, y: float) -> int | None:
        if not self.contains_point(x, y):
            return None
        style = self._style()
        border = style.list_border_width if style.list_border is not None else 0
        top = self.absolute_position[1] + border
        row = math.floor((y - top) / self.row_height(style))
        if not 0 <= row < self.rows:
            return None
        return self.first + row

    def activate(self) -> None:
        """Choose the highlighted option (Return or A)."""
        owner = self.owner
        if owner is not None:
            owner._choose(self.highlight)

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, _KEYS):
            return self._key(event)
        if isinstance(event, MouseMoved):
            row = self._row_at(event.x, event.y)
            if row is not None:
                self._move_to(row)
            return row is not None
        if isinstance(event, MouseButtonPressed | MouseButtonReleased):
            if event.button != MouseButton.LEFT:
                return True
            row = self._row_at(event.x, event.y)
            if isinstance(event, MouseButtonPressed):
                self._armed = row is not None
                return True
            armed, self._armed = self._armed, False
            if armed and row is not None:
                self.highlight = row
                self.activate()
            return True
        if isinstance(event, TextTyped):
            self._jump_to_letter(event.text)
            return True
        if isinstance(event, MouseWheel):
            steps = -int(math.copysign(math.ceil(abs(event.dy)), event.dy)) if event.dy else 0
            self.first = max(0, min(self._count - self.rows, self.first + steps))
            self.invalidate()
            return True
        return False

    def _jump_to_letter(self, text: str) -> None:
        # Typing a letter highlights the next option starting with it (wrapping round).
        owner = self.owner
        index = None if owner is None else owner.next_starting_with(text[:1], self.highlight)
        if index is not None:
            self._move_to(index)

    def _key(self, event: Event) -> bool:
        action = action_of(self, event)
        press = is_press(event)
        if action is UIAction.CANCEL:
            if not press:
                owner = self.owner
                if owner is not None:
                    owner.close()
            return True
        jumps = {UIAction.PAGE_UP: -self.rows, UIAction.PAGE_DOWN: self.rows,
                 UIAction.HOME: -self._count, UIAction.END: self._count, **_MOVES}
        if action in jumps:
            if press:
                self._move_to(self.highlight + jumps[action])
            return True
        return action in (UIAction.LEFT, UIAction.RIGHT)

    def draw(self, renderer: Renderer) -> None:
        owner = self.owner
        if owner is None:
            return
        style = renderer.theme.style(DropdownStyle, owner.style_section)
        x, y = self._position
        width, height = self._size
        border = style.list_border_width if style.list_border is not None else 0
        draw_box(renderer, (x, y, width, height), style.list_fill, border=style.list_border,
                 border_width=border, radius=style.list_radius)
        row_h = self.row_height(style)
        pad_x, pad_y = style.row_padding
        renderer.push_clip((x + border, y + border, width - 2 * border, height - 2 * border))
        for slot in range(self.rows):
            index = self.first + slot
            top = y + border + slot * row_h
            color = style.row_text
            if index == self.highlight:
                renderer.fill_rect((x + border, top, width - 2 * border, row_h),
                                   style.row_highlight)
                color = style.row_highlight_text
            if index == owner.index:
                renderer.fill_rect((x + border, top + 3, 4, row_h - 6), style.row_highlight
                                   if index != self.highlight else style.row_highlight_text)
            renderer.text(owner.option_texts()[index], (round(x + pad_x), round(top + pad_y)),
                          font=style.font, size=style.text_size, color=color)
        if self.rows < self._count:
            # A thin scroll bar: where the rows shown sit in the whole list.
            track = height - 2 * border
            bar = max(8.0, track * self.rows / self._count)
            offset = (track - bar) * self.first / max(1, self._count - self.rows)
            renderer.fill_rect((x + width - border - 4, y + border + offset, 3, bar),
                               style.row_text)
        renderer.pop_clip()


__all__ = ["MEASURED_ALL", "MEASURED_LONGEST", "Dropdown", "DropdownStyle", "place_list"]
