"""ListView: a virtualized, selectable list of any number of items.

Only the rows on screen exist as widgets: scrolling a list of 100,000 items by
one row retires the row that left (a default row is reused for the item that
came in) and moves the rest, so a frame costs the same for 100 items as for a
million. The rows live in a small container of their own, placed at -offset:
a scroll re-records only the row that changed, and the rest of the rows'
recorded drawing is replayed at the new offset and clipped to the list.

The list is one focusable widget (rows are for show): Up / Down / PageUp /
PageDown / Home / End move the selection and keep it in view, held keys repeat,
the wheel scrolls, a click selects, Return / A / a double click activate.

Columns: with ``columns=(60, 220, (120, "end"))`` the default rows draw an item
that is a tuple (or a string with tabs) one cell per column, each cut to its
width and aligned in it; a width of 0 is the rest of the row. Custom rows
(`make_row`) that declare `selected` and / or `tone` are told whenever those
change, so a row drawn on the selection's fill can change its text colour.
"""

from __future__ import annotations

import logging
import math
import numbers
import time
import weakref
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from guikit.errors import shown
from guikit.gui.component import Component
from guikit.gui.container import Container
from guikit.gui.properties import Observable
from guikit.gui.scrollbar import (
    ThumbDrag,
    bar_style,
    draw_bar,
    reserved_width,
    thumb_rect,
    track_rect,
)
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import DEFAULT_ACTIONS, UIAction, UIActions, is_press
from guikit.input.events import (
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
)
from guikit.text.font import Font
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.input.events import Event
    from guikit.render.base import Rect, Renderer
    from guikit.theme import Theme

log = logging.getLogger(__name__)

DOUBLE_CLICK_SECONDS = 0.4
"""Two presses on the same row within this long activate it."""
MIN_ROW_HEIGHT = 1.0
"""The lowest row height: a row below a pixel cannot be seen, and at 0.001 px every one
of 100,000 items was a visible row widget."""
MAX_ROW_HEIGHT = 16384.0
"""The highest row height: taller than the tallest window (beyond, a list's height
overflows to infinity)."""
MAX_ROW_WIDGETS = 16384
"""The most row widgets a list keeps: a window's height of one-pixel rows. A list given
a taller size shows this many rows from its top one and leaves the rest blank."""


@dataclass(frozen=True, eq=False)
class ListViewStyle(Style):
    """How lists look; fonts and the text colour fall back to [label].

    Attributes:
        font: the rows' font.
        text_size: the rows' text size.
        color: the rows' text colour.
        selected_color: the selected row's text colour.
        disabled_color: the text colour of a disabled list.
        background: fill behind the rows, or None.
        stripe: fill behind every other row, or None.
        selected_fill: the selected row's fill while the list has the focus.
        selected_fill_unfocused: the selected row's fill otherwise.
        hover_fill: the fill of the row under the pointer, or None.
        border: the frame's colour, or None.
        focus_border: the frame's colour while the list has the focus.
        border_width: the frame's thickness.
        padding: pixels before a row's text.
        wheel_rows: rows one notch of the wheel scrolls.
    """

    section = "list_view"
    fallback = ("label",)

    font: Font = fields.font()
    text_size: int = fields.text_size()
    color: Color = fields.color("@text")
    selected_color: Color = fields.color("@accent_text")
    disabled_color: Color = fields.color("@text_disabled")
    background: Color | None = fields.color("@base")
    stripe: Color | None = fields.color(None)
    selected_fill: Color = fields.color("@accent")
    selected_fill_unfocused: Color = fields.color("@accent/0.35")
    hover_fill: Color | None = fields.color("@text_bright/0.06")
    border: Color | None = fields.color("@line")
    focus_border: Color = fields.color("@accent")
    border_width: int = fields.pixels(1, 0, 16)
    padding: int = fields.pixels(10, 0, 256)
    wheel_rows: int = fields.integer(3, 1, 100)


def _row_height(value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"row_height must be a number of pixels, got {shown(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not MIN_ROW_HEIGHT <= number <= MAX_ROW_HEIGHT:
        raise ValueError(f"row_height must be from {MIN_ROW_HEIGHT:g} to {MAX_ROW_HEIGHT:g} "
                         f"pixels, got {shown(value)}")
    return number


def _items(value: object) -> list[Any]:
    if isinstance(value, str | bytes) or not isinstance(value, Iterable):
        raise TypeError(f"items must be a sequence or iterable of items, got {value!r}")
    return list(value)


def _text_of(item: object) -> str:
    try:
        return str(item)
    except Exception:  # an item that cannot print must not break the list
        return "?"


ALIGNS = ("start", "center", "end")
"""How a column places its cell's text."""

Column = tuple[float, str]
"""(width in pixels, alignment): 0 wide is the rest of the row."""


def _columns(value: object) -> tuple[Column, ...] | None:
    if value is None:
        return None
    if isinstance(value, str | bytes) or not isinstance(value, Iterable):
        raise TypeError(f"columns must be a sequence of widths or (width, align), got {value!r}")
    found = []
    for spec in value:
        width, align = (spec, "start") if not isinstance(spec, tuple | list) else (
            (spec[0], spec[1]) if len(spec) == 2 else (None, None))
        if isinstance(width, bool) or not isinstance(width, numbers.Real):
            raise TypeError(f"a column is a width in pixels or (width, align), got {spec!r}")
        pixels = float(width)
        if not (math.isfinite(pixels) and pixels >= 0):
            raise ValueError(f"a column's width must be a finite number >= 0, got {spec!r}")
        if align not in ALIGNS:
            raise ValueError(f"a column's align is one of {', '.join(ALIGNS)}, got {align!r}")
        found.append((pixels, str(align)))
    if not found:
        raise ValueError("columns must not be empty (None: one column)")
    return tuple(found)


@runtime_checkable
class KnowsSelected(Protocol):
    """A custom row that wants to know whether its item is the list's selection."""

    selected: bool


@runtime_checkable
class KnowsTone(Protocol):
    """A custom row that wants its tone: "normal", "selected" (on the focused list's
    selection fill: draw text in `ListViewStyle.selected_color`) or "disabled"."""

    tone: str


def _cells_of(item: object) -> tuple[str, ...]:
    if isinstance(item, tuple | list):
        return tuple(_text_of(part) for part in item)
    return tuple(_text_of(item).split("\t"))


class ListRow(Component):
    """The default row: `str(item)` on one line, or one cell per column, in the list's style."""

    text = Observable("", convert=str, doc="The row's text.")
    cells = Observable[tuple[str, ...]]((), convert=tuple,
                                       doc="The row's text per column (with columns).")
    tone = Observable("normal", convert=str,
                      doc='"normal", "selected" (the focused list\'s selection) or "disabled".')
    # The values behind the Observables, which the row reads directly.
    _text: str
    _cells: tuple[str, ...]
    _tone: str

    def __init__(self, owner: ListView, text: str = "") -> None:
        super().__init__()
        self._owner = weakref.ref(owner)
        self.text = text
        self.tone = "normal"

    @property
    def is_selectable(self) -> bool:
        """False: the list takes the focus, not its rows."""
        return False

    def draw(self, renderer: Renderer) -> None:
        """The text, vertically centred, in the list's colours."""
        owner = self._owner()
        if owner is None or not self._text:
            return
        style = renderer.theme.style_for(owner, ListViewStyle)
        x, y = self._position
        line = style.font.metrics(style.text_size).box_height
        color = {"selected": style.selected_color,
                 "disabled": style.disabled_color}.get(self._tone, style.color)
        top = y + round((self._size[1] - line) / 2)
        columns = owner.columns
        if columns is None:
            renderer.text(self._text, (x + style.padding, top), font=style.font,
                          size=style.text_size, color=color)
            return
        left = x
        right_edge = x + self._size[0]
        for (width, align), cell in zip(columns, self._cells, strict=False):
            room = (right_edge - left) if width == 0 else width
            inner = max(0.0, room - 2 * style.padding)
            if cell and inner > 0:
                text_width, _ = renderer.measure(cell, style.font, style.text_size)
                spare = max(0.0, inner - text_width)
                offset = {"start": 0.0, "center": spare / 2.0, "end": spare}[align]
                renderer.push_clip((left + style.padding, y, inner, self._size[1]))
                renderer.text(cell, (round(left + style.padding + offset), top),
                              font=style.font, size=style.text_size, color=color)
                renderer.pop_clip()
            left += room


class _Rows(Container):
    """The visible rows, a tree of their own: a change in a row redraws its list."""

    def __init__(self, owner: ListView) -> None:
        super().__init__()
        self._owner = weakref.ref(owner)

    def invalidate(self) -> None:
        super().invalidate()
        owner = self._owner()
        if owner is not None and not owner._drawing_rows:
            owner.invalidate()


class ListView(Component[ListViewStyle]):
    """A scrolling list showing `items`, only the visible ones as row widgets.

    Args:
        items: any iterable of items (copied into a list).
        row_height: each row's height in pixels.
        size: the list's (width, height); None: 320 pixels by eight rows (layouts
            may stretch it).
        make_row: `make_row(item) -> Component` builds a custom row (placed at the
            row's rectangle); None draws `str(item)`. A make_row that raises or
            returns something else shows a placeholder row and logs the error once.
            A custom row with a `selected` attribute is told whether its item is the
            selection, and one with `tone` its tone ("normal", "selected" while on
            the focused list's selection fill, or "disabled"), whenever they change.
        columns: the default rows' columns, each a width in pixels or (width, align)
            with align "start", "center" or "end"; 0 wide is the rest of the row.
            An item that is a tuple or list (or a string with tabs) fills one cell per
            column. None: one line of `str(item)`.
        on_select: called with the item whenever the selection changes to an item.
        on_activate: called with the selected item on Return, A or a double click.
        position: (x, y) relative to the parent.

    Raises:
        TypeError: items is a string or not iterable, row_height is not a number,
            make_row is not callable.
        ValueError: row_height is outside 1..16384 pixels (`MIN_ROW_HEIGHT`,
            `MAX_ROW_HEIGHT`), the size is negative or infinite, or a column is not a
            width >= 0 with a known align.
    """

    family = "scroll"
    style_section = "list_view"
    on_select = CallbackSlot()
    on_activate = CallbackSlot()

    def __init__(
        self,
        items: Iterable[Any],
        *,
        row_height: float,
        size: tuple[float, float] | None = None,
        make_row: Callable[[Any], Component] | None = None,
        on_select: Callable[[Any], object] | None = None,
        on_activate: Callable[[Any], object] | None = None,
        position: tuple[float, float] = (0.0, 0.0),
        columns: Iterable[float | tuple[float, str]] | None = None,
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        if make_row is not None and not callable(make_row):
            raise TypeError(f"make_row must be callable or None, got {make_row!r}")
        items_list = _items(items)
        height = _row_height(row_height)
        super().__init__(position=position, size=size, min_size=min_size, max_size=max_size)
        self._items = items_list
        self._row_height = height
        self._make_row = make_row
        self._columns = _columns(columns)
        self.on_select = on_select
        self.on_activate = on_activate
        self._offset = 0.0
        self._selected: int | None = None
        self._hover_index: int | None = None
        self._rows: dict[int, Component] = {}
        self._spare: list[ListRow] = []
        self._slots: list[ListRow] = []
        self._holder = _Rows(self)
        self._drawing_rows = False
        self._drag = ThumbDrag()
        self._last_press: tuple[int, float] | None = None
        self._row_error_logged = False
        self._sync_rows()

    # -- items ----------------------------------------------------------------------------

    @classmethod
    def example(cls) -> ListView:
        """A typical list: 1,000 numbered rows."""
        return cls([f"Row {index}" for index in range(1000)], row_height=28)
    @property
    def items(self) -> Sequence[Any]:
        """The items (a read-only view). Setting a new iterable replaces them: the
        selection is cleared and the offset kept where it still fits."""
        return tuple(self._items)

    @items.setter
    def items(self, value: Iterable[Any]) -> None:
        self._items = _items(value)
        self._selected = None
        self._last_press = None
        self._retire_all()
        self._set_offset(self._offset, force=True)

    def append(self, item: Any) -> None:
        """Add one item at the end."""
        self._items.append(item)
        self._after_growth()

    def extend(self, items: Iterable[Any]) -> None:
        """Add items at the end.

        Raises:
            TypeError: when `items` is a string or not iterable.
        """
        self._items.extend(_items(items))
        self._after_growth()

    def _after_growth(self) -> None:
        self._sync_rows()
        self.invalidate()

    def __len__(self) -> int:
        return len(self._items)

    @property
    def columns(self) -> tuple[Column, ...] | None:
        """The default rows' columns as (width, align), or None for one line of text.

        Setting them redraws the rows (ValueError for a bad column)."""
        return self._columns

    @columns.setter
    def columns(self, value: Iterable[float | tuple[float, str]] | None) -> None:
        columns = _columns(value)
        if columns != self._columns:
            self._columns = columns
            self._retire_all()
            self._set_offset(self._offset, force=True)
            for row in self._slots:
                row.invalidate()

    @property
    def row_height(self) -> float:
        """Each row's height in pixels."""
        return self._row_height

    @property
    def children(self) -> tuple[Component, ...]:
        """The row widgets that exist: the visible rows only, top to bottom."""
        return tuple(self._rows[index] for index in sorted(self._rows))

    # -- selection ------------------------------------------------------------------------

    @property
    def selected_index(self) -> int | None:
        """The selected item's index, or None. Setting it scrolls it into view.

        Raises:
            TypeError: when set to something other than an int or None.
            IndexError: when set outside the items.
        """
        return self._selected

    @selected_index.setter
    def selected_index(self, value: int | None) -> None:
        if value is not None:
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                raise TypeError(f"selected_index must be an int or None, got {value!r}")
            count = len(self._items)
            if not 0 <= int(value) < count:
                raise IndexError(f"selected_index {value!r} is outside the {count} items")
            value = int(value)
        self._select(value)

    @property
    def selected_item(self) -> Any:
        """The selected item, or None when nothing is selected."""
        return None if self._selected is None else self._items[self._selected]

    def _select(self, index: int | None) -> None:
        if index == self._selected:
            if index is not None:
                self.scroll_to_index(index)
            return
        self._selected = index
        self._refresh_tones()
        self.invalidate()
        if index is None:
            return
        self.scroll_to_index(index)
        callback = self.on_select
        if callback is not None:
            callback(self._items[index])

    # -- scrolling ------------------------------------------------------------------------

    @property
    def scroll_offset(self) -> float:
        """Pixels of rows scrolled off the top."""
        return self._offset

    @scroll_offset.setter
    def scroll_offset(self, value: float) -> None:
        number = float(value)
        if not math.isfinite(number):
            raise ValueError(f"scroll_offset must be a finite number, got {value!r}")
        self._set_offset(number)

    @property
    def first_visible_index(self) -> int:
        """The index of the item in the top row (0 for an empty list)."""
        return int(self._offset // self._row_height)

    @property
    def visible_rows(self) -> int:
        """How many whole rows the list shows at once (at least 1)."""
        return max(1, int(self._view_height() // self._row_height))

    def scroll_by(self, pixels: float) -> bool:
        """Scroll down by `pixels` (up when negative); True when the offset changed."""
        return self._set_offset(self._offset + float(pixels))

    def scroll_to_index(self, index: int) -> None:
        """Scroll just enough that the item at `index` is wholly visible."""
        top = index * self._row_height
        bottom = top + self._row_height
        offset = self._offset
        if top < offset:
            offset = top
        elif bottom > offset + self._view_height():
            offset = bottom - self._view_height()
        self._set_offset(offset)

    def _content_height(self) -> float:
        return len(self._items) * self._row_height

    def _max_offset(self) -> float:
        return max(0.0, self._content_height() - self._view_height())

    def _set_offset(self, value: float, *, force: bool = False) -> bool:
        clamped = min(max(0.0, value), self._max_offset())
        if clamped == self._offset and not force:
            return False
        self._offset = clamped
        self._sync_rows()
        self.invalidate()
        return True

    # -- geometry -------------------------------------------------------------------------

    def _inset(self) -> float:
        return float(self._style(self.layout_theme).border_width)

    def _view_height(self) -> float:
        return max(0.0, self._size[1] - 2.0 * self._inset())

    def _row_width(self) -> float:
        width = self._size[0] - 2.0 * self._inset()
        if self._content_height() > self._view_height():
            width -= reserved_width(bar_style(self.layout_theme))
        return max(0.0, width)

    def measure(self, theme: Theme) -> tuple[float, float]:
        """320 pixels wide, eight rows tall (plus the frame)."""
        border = 2.0 * self._style(theme).border_width
        return (320.0, 8 * self._row_height + border)

    def _on_resized(self) -> None:
        self._retire_all()
        self._set_offset(self._offset, force=True)

    def _forget_measurements(self) -> None:
        """A new theme: the rows are laid out again too (its frame's width and whether
        the scroll bar takes room may have changed with it)."""
        super()._forget_measurements()
        self._on_resized()

    def _set_parent(self, parent: Container | None) -> None:
        """Packed into a tree: its rows are laid out in that tree's theme (built before,
        they were laid out in the default one)."""
        super()._set_parent(parent)
        if parent is not None:
            self._on_resized()

    def _style(self, theme: Theme) -> ListViewStyle:
        return theme.style_for(self, ListViewStyle)

    # -- rows -----------------------------------------------------------------------------

    def _visible_range(self) -> range:
        count = len(self._items)
        if count == 0 or self._view_height() <= 0:
            return range(0)
        first = int(self._offset // self._row_height)
        last = math.ceil((self._offset + self._view_height()) / self._row_height)
        return range(max(0, first), min(count, last, max(0, first) + MAX_ROW_WIDGETS))

    def _sync_rows(self) -> None:
        """Make the rows match the visible range: retire what left, build what came in."""
        wanted = self._visible_range()
        if self._make_row is None:
            self._sync_slots(wanted)
            return
        holder = self._holder
        for index in [i for i in self._rows if i not in wanted]:
            row = self._rows.pop(index)
            holder.remove(row)
            if isinstance(row, ListRow):
                self._spare.append(row)
        width = self._row_width()
        for index in wanted:
            shown = self._rows.get(index)
            if shown is None:
                shown = self._rows[index] = holder.pack(self._new_row(index))
            shown._apply_rect(0.0, index * self._row_height, width, self._row_height)

    def _sync_slots(self, wanted: range) -> None:
        """Default rows keep their place on screen and take the items that scroll to them.

        A one-row scroll then changes only the rows' text, not where anything is drawn:
        the renderer repaints the text, not the whole list.
        """
        pool, holder = self._slots, self._holder
        while len(pool) < len(wanted):
            pool.append(holder.pack(ListRow(self)))
        while len(pool) > len(wanted):
            holder.remove(pool.pop())
        width, height, items = self._row_width(), self._row_height, self._items
        rows: dict[int, Component] = {}
        for row, index in zip(pool, wanted, strict=True):
            self._fill_default_row(row, items[index])
            row.tone = self._tone(index)
            row._apply_rect(0.0, index * height, width, height)
            rows[index] = row
        self._rows = rows

    def _retire_all(self) -> None:
        if self._make_row is None:
            return  # the slots are rebound by the next sync
        for index in list(self._rows):
            row = self._rows.pop(index)
            self._holder.remove(row)
            if isinstance(row, ListRow):
                self._spare.append(row)

    def _new_row(self, index: int) -> Component:
        item = self._items[index]
        if self._make_row is not None:
            try:
                row = self._make_row(item)
                if not isinstance(row, Component):
                    raise TypeError(f"make_row returned {row!r}, not a Component")
                if row.parent is not None:
                    raise ValueError(f"make_row returned {row!r}, which is already packed")
                self._tell_row(row, index)
                return row
            except Exception:
                if not self._row_error_logged:
                    self._row_error_logged = True
                    log.exception("ListView make_row failed for item %d; showing a "
                                  "placeholder row (logged once per list)", index)
        row = self._spare.pop() if self._spare else ListRow(self)
        self._fill_default_row(row, item)
        row.tone = self._tone(index)
        return row

    def _fill_default_row(self, row: ListRow, item: object) -> None:
        if self._columns is None:
            row.text = _text_of(item)
        else:
            cells = _cells_of(item)
            row.cells = cells
            row.text = "\t".join(cells)

    def _tone(self, index: int) -> str:
        if not self._enabled:
            return "disabled"
        return "selected" if index == self._selected and self._is_selected else "normal"

    def _refresh_tones(self) -> None:
        for index, row in self._rows.items():
            if isinstance(row, ListRow):
                row.tone = self._tone(index)
            else:
                self._tell_row(row, index)

    def _tell_row(self, row: Component, index: int) -> None:
        """A custom row that asks (has `selected` / `tone`) learns its state."""
        if isinstance(row, KnowsSelected):
            selected = index == self._selected
            if row.selected != selected:
                row.selected = selected
        if isinstance(row, KnowsTone):
            tone = self._tone(index)
            if row.tone != tone:
                row.tone = tone

    def _mark_selected(self, value: bool) -> None:
        super()._mark_selected(value)
        self._refresh_tones()

    def _notify_availability(self) -> None:
        self._refresh_tones()
        super()._notify_availability()

    # -- focus and activation -------------------------------------------------------------

    @property
    def is_selectable(self) -> bool:
        """True: the list takes the focus (its rows do not)."""
        return True

    def activate(self) -> None:
        """Return / A / a double click: `on_activate(selected_item)`, then done at once."""
        super().activate()
        if not self._is_active:
            return
        self.deactivate()
        if self._selected is not None and self.on_activate is not None:
            self.on_activate(self._items[self._selected])

    @property
    def actions(self) -> UIActions:
        """The UI action map of the nearest container (the default when unpacked)."""
        parent = self.parent
        return parent.actions if parent is not None else DEFAULT_ACTIONS

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Selection keys, the wheel, clicks and the thumb; True when consumed."""
        if not self._enabled:
            return False
        if isinstance(event, MouseWheel):
            if self._max_offset() <= 0:
                return False
            rows = self._style(self.layout_theme).wheel_rows
            self.scroll_by(-event.dy * rows * self._row_height)
            return True
        if isinstance(event, MouseButtonPressed | MouseMoved | MouseButtonReleased):
            return self._pointer(event)
        if not is_press(event):
            return False
        action = self.actions.action_for(event)
        target = self._key_target(action)
        if target is None:
            return False
        if target == self._selected and self._selected is not None:
            # At an end: a held key stays; a fresh press lets the focus leave.
            return bool(getattr(event, "repeat", False)) or action not in (UIAction.UP,
                                                                         UIAction.DOWN)
        self._select(target)
        return True

    def _key_target(self, action: UIAction | None) -> int | None:
        count = len(self._items)
        if count == 0 or action is None:
            return None
        current = self._selected
        page = self.visible_rows
        if action is UIAction.UP:
            return self.first_visible_index if current is None else max(0, current - 1)
        if action is UIAction.DOWN:
            return self.first_visible_index if current is None else min(count - 1, current + 1)
        if action is UIAction.PAGE_UP:
            return max(0, (current if current is not None else 0) - page)
        if action is UIAction.PAGE_DOWN:
            return min(count - 1, (current if current is not None else -1) + page)
        if action is UIAction.HOME:
            return 0
        if action is UIAction.END:
            return count - 1
        return None

    def _local(self, event: MouseButtonPressed | MouseMoved | MouseButtonReleased
               ) -> tuple[float, float]:
        ox, oy = self.absolute_position
        return event.x - ox, event.y - oy

    def _index_at(self, y: float) -> int | None:
        inner = y - self._inset()
        if not 0 <= inner < self._view_height():
            return None
        index = int((inner + self._offset) // self._row_height)
        return index if 0 <= index < len(self._items) else None

    def _bar(self) -> tuple[Rect, Rect | None]:
        style = bar_style(self.layout_theme)
        track = track_rect(self._size, style)
        return track, thumb_rect(track, self._view_height(), self._content_height(),
                                 self._offset, style)

    def _pointer(self, event: MouseButtonPressed | MouseMoved | MouseButtonReleased) -> bool:
        x, y = self._local(event)
        track, thumb = self._bar()
        in_bar = thumb is not None and x >= track[0] - bar_style(self.layout_theme).margin
        if isinstance(event, MouseMoved):
            if self._drag.active and thumb is not None:
                self._set_offset(self._drag.offset(y, track, thumb, self._view_height(),
                                                   self._content_height()))
                return True
            inside = 0 <= x < self._size[0] and not in_bar
            self._set_hover(self._index_at(y) if inside else None)
            return False
        if isinstance(event, MouseButtonReleased):
            return event.button == MouseButton.LEFT and self._drag.stop()
        if event.button != MouseButton.LEFT:
            return False
        if in_bar and thumb is not None:
            if thumb[1] <= y < thumb[1] + thumb[3]:
                self._drag.start(y, thumb)
            else:
                page = self._view_height() * (1 if y >= thumb[1] else -1)
                self.scroll_by(page)
            return True
        index = self._index_at(y)
        if index is None:
            return True
        now = time.monotonic()
        double = (getattr(event, "clicks", 1) >= 2 or (
            self._last_press is not None and self._last_press[0] == index
            and now - self._last_press[1] <= DOUBLE_CLICK_SECONDS))
        self._last_press = None if double else (index, now)
        self._select(index)
        if double:
            self.activate()
        return True

    def on_removed(self) -> None:
        """A thumb drag (and the hover and a pending double click) end with the tree."""
        if self._drag.stop():
            self.invalidate()
        self._set_hover(None)
        self._last_press = None

    def _set_hover(self, index: int | None) -> None:
        if index != self._hover_index:
            self._hover_index = index
            self.invalidate()

    def _set_hovered(self, value: bool) -> None:
        super()._set_hovered(value)
        if not value:
            self._set_hover(None)

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """Background, highlights, the visible rows (clipped), the bar and the frame."""
        style = renderer.theme.style_for(self, ListViewStyle)
        x, y = self._position
        width, height = self._size
        inset = float(style.border_width)
        inner = (x + inset, y + inset, max(0.0, width - 2 * inset),
                 max(0.0, height - 2 * inset))
        if style.background is not None:
            renderer.fill_rect((x, y, width, height), style.background)
        # Rows stop short of the scroll bar: a long line never runs under it.
        renderer.push_clip((inner[0], inner[1], min(inner[2], self._row_width()), inner[3]))
        self._draw_highlights(renderer, style, inner)
        holder = self._holder
        holder._position = (inner[0], inner[1] - self._offset)
        self._drawing_rows = True
        try:
            holder.draw(renderer)
        finally:
            self._drawing_rows = False
        renderer.pop_clip()
        draw_bar(renderer, (x + inset, y + inset), (inner[2] + 0.0, inner[3]), inner[3],
                 self._content_height(), self._offset, active=self._drag.active,
                 enabled=self._enabled)
        border = style.focus_border if self._is_selected and self._enabled else style.border
        if border is not None and style.border_width > 0:
            renderer.border_rect((x, y, width, height), border, style.border_width)

    def _draw_highlights(self, renderer: Renderer, style: ListViewStyle, inner: Rect) -> None:
        width = self._row_width()
        top = inner[1] - self._offset
        if style.stripe is not None:
            for index in self._visible_range():
                if index % 2:
                    renderer.fill_rect((inner[0], top + index * self._row_height, width,
                                        self._row_height), style.stripe)
        hover = self._hover_index
        if style.hover_fill is not None and hover is not None and hover != self._selected \
                and self._enabled and hover in self._visible_range():
            renderer.fill_rect((inner[0], top + hover * self._row_height, width,
                                self._row_height), style.hover_fill)
        selected = self._selected
        if selected is not None and selected in self._visible_range():
            fill = style.selected_fill if self._is_selected and self._enabled \
                else style.selected_fill_unfocused
            renderer.fill_rect((inner[0], top + selected * self._row_height, width,
                                self._row_height), fill)

    def __repr__(self) -> str:
        return (f"<ListView {len(self._items)} items, {len(self._rows)} rows, "
                f"selected {self._selected}>")


__all__ = ["ALIGNS", "DOUBLE_CLICK_SECONDS", "MAX_ROW_HEIGHT", "MAX_ROW_WIDGETS",
           "MIN_ROW_HEIGHT", "Column", "KnowsSelected", "KnowsTone", "ListRow", "ListView",
           "ListViewStyle"]
