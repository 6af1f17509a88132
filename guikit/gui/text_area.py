"""TextArea: a multi-line text editor: caret, selection, undo, clipboard, IME, scrolling.

Text arrives as `TextInput` events (composed by the platform, so every keyboard
layout and input method works), an input method's composition as `TextEditing`,
drawn underlined at the caret until committed, as in TextInput. While focused
the area takes its editing keys:

* the arrows (Ctrl: by word), Home / End (the visual line), Ctrl+Home / Ctrl+End
  (the text), Page Up / Page Down (a view's height), each with Shift to select;
* Backspace / Delete (Ctrl: a word), Return (a new line), Tab (a tab, only with
  ``tab_inserts``; otherwise Tab and Shift+Tab move the focus on);
* Ctrl+A, Ctrl+C / Ctrl+X / Ctrl+V (and Ctrl+Insert, Shift+Delete, Shift+Insert)
  through the platform's clipboard, Ctrl+Z, and Ctrl+Y or Ctrl+Shift+Z.

The mouse: a click puts the caret (Shift+click extends the selection), a drag
selects, a double click selects a word and a triple click the line; the wheel
scrolls. The view follows the caret. Escape and the controller's buttons are left
to the containers, so the focus can still leave by gamepad.

However long the text (100,000 lines), an edit changes one line of a chunked
store and only the lines in view are laid out (`guikit.gui.text_area_view`).
The editing model is `guikit.gui.text_area_model.TextAreaModel`.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from guikit.gui.component import Component
from guikit.gui.kit import checked_text_size
from guikit.gui.properties import Observable
from guikit.gui.scrollbar import ThumbDrag, bar_style, reserved_width, thumb_rect, track_rect
from guikit.gui.text_area_draw import draw_area
from guikit.gui.text_area_model import Position, TextAreaModel
from guikit.gui.text_area_view import TextAreaView
from guikit.gui.text_edit import Composition, check_max_length
from guikit.gui.text_widget import TYPING_KEYPAD, EditsText, route_edit_event
from guikit.gui.weak import CallbackSlot
from guikit.input.events import (
    Key,
    KeyMod,
    KeyPressed,
    MouseButton,
    MouseButtonPressed,
    MouseMoved,
    MouseWheel,
)
from guikit.text.bidi import check_direction
from guikit.theme import Color, Skins, Style, fields

if TYPE_CHECKING:
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Theme

DEFAULT_SIZE = (360.0, 160.0)
"""A text area's size unless it is given one."""



@dataclass(frozen=True, eq=False)
class TextAreaStyle(Style):
    """How text areas look: as text fields ([text_input] fills in what [text_area] lacks),
    plus the wheel's step and the gap between lines."""

    section = "text_area"
    fallback = ("text_input",)

    font: Font = fields.font()
    text_size: int = fields.text_size()
    padding: tuple[int, int] = fields.padding((10, 8))
    skins: Skins = fields.skins(("normal", "focused"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""
    placeholder: Color = fields.color("@text/0.6")
    caret: Color = fields.color("@text_bright")
    caret_width: int = fields.pixels(2, 1, 8)
    selection: Color = fields.color("@accent/0.6")
    composition_underline: int = fields.pixels(1, 1, 4)
    wheel_lines: int = fields.integer(3, 1, 50)


def _text(value: Any, name: str) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {type(value).__name__} {value!r}")
    return value


def _callable(value: Any, name: str) -> Any:
    if value is not None and not callable(value):
        raise TypeError(f"{name} must be callable or None, got {value!r}")
    return value


class TextArea(EditsText, Component[TextAreaStyle]):
    """A multi-line text editor.

    Args:
        text: the starting text (any line breaks become "\\n").
        placeholder: shown dimmed while the text is empty.
        max_length: the most characters (line breaks included) the text may hold, or
            None; typed or pasted text beyond it is dropped.
        read_only: the text can be selected, copied and scrolled, not changed.
        wrap: wrap lines at the area's width (False: they scroll sideways).
        size: (width, height); DEFAULT_SIZE unless given.
        on_change: called with the TextArea after every change of its text (typed,
            pasted, deleted, undone, or set); read `.text` if you need it (joining a
            100,000-line text costs a millisecond, so it is not joined for you).
        tab_inserts: Tab types a tab; otherwise it moves the focus, as in a form.
        font: a font replacing the theme's.
        text_size: a text size in pixels replacing the theme's.
        direction: each line's base direction: "auto" (from its first strong
            character), "ltr" or "rtl".
        enabled: a disabled area is dimmed and takes no focus and no input.
        position: (x, y) relative to the parent.

    Raises:
        TypeError: for a text or placeholder that is not a str, a max_length that is not
            an int or None, or an on_change that is not callable.
        ValueError: for a negative max_length or an unknown direction.
    """

    family = "text"
    accepts_text: ClassVar[bool] = True
    style_section: ClassVar[str] = "text_area"

    on_change = CallbackSlot()
    placeholder = Observable("", convert=lambda value: _text(value, "placeholder"),
                             doc="The dimmed hint shown while the text is empty.")
    wrap = Observable(True, convert=bool, notify="_view_changed",
                      doc="Whether lines wrap at the area's width.")
    tab_inserts = Observable(False, convert=bool, redraw=False,
                             doc="Whether Tab types a tab (else it moves the focus).")
    font = Observable(None, identity=True, notify="_view_changed",
                      doc="A font replacing the theme's, or None.")
    text_size = Observable(None, convert=lambda value: None if value is None
                           else checked_text_size(value), notify="_view_changed",
                           doc="A text size in pixels replacing the theme's, or None.")
    direction = Observable("auto", convert=check_direction, notify="_view_changed",
                           doc='Each line\'s base direction: "auto", "ltr" or "rtl".')
    # The values behind the Observables, which the widget reads directly.
    _placeholder: str
    _wrap: bool
    _tab_inserts: bool
    _font: Font | None
    _text_size: int | None
    _direction: str

    def __init__(self, text: str = "", *, placeholder: str = "",
                 max_length: int | None = None, read_only: bool = False, wrap: bool = True,
                 size: tuple[float, float] | None = None,
                 on_change: Callable[[TextArea], object] | None = None,
                 tab_inserts: bool = False, font: Font | None = None,
                 text_size: int | None = None, direction: str = "auto",
                 enabled: bool = True, position: tuple[float, float] = (0.0, 0.0),
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(position=position, size=size, enabled=enabled, min_size=min_size,
                         max_size=max_size)
        self._model = TextAreaModel(_text(text, "text"), max_length=check_max_length(max_length),
                                    read_only=bool(read_only))
        self._view = TextAreaView(*_weak_line_sources(self))
        self.placeholder = placeholder
        self.wrap = wrap
        self.tab_inserts = tab_inserts
        self.font = font
        self.text_size = text_size
        self.direction = direction
        self.on_change = _callable(on_change, "on_change")
        self._init_editing()
        self._thumb = ThumbDrag()
        self._follow = True  # bring the caret into view at the next layout
        self._keep_goal = False  # a vertical move keeps the x that Up/Down aim for
        # What the lines above and below the caret's drew last (text_area_draw): replayed
        # while they stay the same, so a typed character redraws one line.
        self._row_drawings: list[tuple[Any, Any] | None] = [None, None]

    @classmethod
    def example(cls) -> TextArea:
        """A typical text area: a few lines of notes."""
        return cls("Notes\nA second line\nAnd a third", placeholder="Notes", size=(240, 90))

    @property
    def is_selectable(self) -> bool:
        """Always True: text areas take focus."""
        return True

    # -- the text ---------------------------------------------------------------------------

    @property
    def text(self) -> str:
        """The text; setting it replaces it (caret at its start) and forgets the undo steps."""
        return self._model.text

    @text.setter
    def text(self, value: str) -> None:
        if self._model.set_text(_text(value, "text")):
            self._view.anchor_line, self._view.anchor_offset = 0, 0.0
            self._changed()
        else:
            self._moved()

    @property
    def model(self) -> TextAreaModel:
        """The editing model (lines, caret, selection, undo)."""
        return self._model

    @property
    def line_count(self) -> int:
        """How many lines the text has (an empty text has one)."""
        return self._model.line_count

    def line(self, number: int) -> str:
        """The text of line `number` (from 0)."""
        return self._model.store.line(number)

    @property
    def caret(self) -> int:
        """The caret's character index (a line break counts one); setting it moves it."""
        return self._model.caret

    @caret.setter
    def caret(self, value: int) -> None:
        if self._model.move_to_index(int(value)):
            self._moved()

    @property
    def caret_position(self) -> Position:
        """The caret as (line, column)."""
        return self._model.caret_position

    @property
    def selection(self) -> tuple[int, int]:
        """(start, end) character indices of the selection; equal when nothing is selected."""
        return self._model.selection

    @property
    def selected_text(self) -> str:
        """The selected text."""
        return self._model.selected_text

    def set_selection(self, start: int, end: int) -> None:
        """Select from index `start` to `end` (the caret goes to `end`)."""
        if self._model.select(start, end):
            self._moved()

    def select_all(self) -> None:
        """Select the whole text."""
        if self._model.select_all():
            self._moved()

    @property
    def composition(self) -> Composition | None:
        """The input method's composition being shown, or None."""
        return self._model.composition

    @property
    def read_only(self) -> bool:
        """Whether edits are refused."""
        return self._model.read_only

    @read_only.setter
    def read_only(self, value: bool) -> None:
        self._model.read_only = bool(value)

    @property
    def max_length(self) -> int | None:
        """The most characters the text may hold (None: no limit)."""
        return self._model.max_length

    @max_length.setter
    def max_length(self, value: int | None) -> None:
        value = check_max_length(value)
        self._model.max_length = value
        if value is not None and self._model.store.length > value:
            self._model.set_text(self._model.text[:value])
            self._changed()

    def undo(self) -> bool:
        """Undo the last step (a word typed, a paste...); whether there was one."""
        if self._model.undo():
            self._changed()
            return True
        return False

    def redo(self) -> bool:
        """Do the last undone step again; whether there was one."""
        if self._model.redo():
            self._changed()
            return True
        return False

    def insert(self, text: str) -> bool:
        """Insert `text` at the caret as a paste would (an undo step of its own)."""
        if self._model.insert(_text(text, "text"), kind="paste"):
            self._changed()
            return True
        return False

    @property
    def view(self) -> TextAreaView:
        """What is in view: the anchor line, the laid-out lines (for tests and tools)."""
        return self._view

    @property
    def first_visible_line(self) -> int:
        """The line at the top of the view."""
        self._update_view()
        return self._view.anchor_line

    # -- changes ----------------------------------------------------------------------------

    def _changed(self) -> None:
        self._moved()
        callback = self.on_change
        if callback is not None:
            callback(self)

    def _moved(self) -> None:
        self._view.revision += 1  # the caret's line shows a composition, or no longer
        if not self._keep_goal:
            self._view.goal_x = None
        self._keep_goal = False
        self._follow = True
        self._blink.reset()
        self.invalidate()

    def _view_changed(self, *_: Any) -> None:
        self._follow = True
        self.invalidate()

    # -- focus and time ---------------------------------------------------------------------

    def activate(self) -> None:
        """Accept on a focused area (a controller's A): nothing to do but keep the focus.

        An area never latches active: it takes its keys while focused anyway.
        """
        if not self._is_selected:
            self.grab_focus()

    # -- events -----------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Edit with text, compositions, keys and the mouse; True when consumed."""
        if not (self._enabled and self._visible):
            return False
        model = self._model
        version = model.store.version
        state = (model.caret_position, model.anchor_position, model.composition)
        consumed = self._handle(event)
        if model.store.version != version:
            self._changed()
        elif (model.caret_position, model.anchor_position, model.composition) != state:
            self._moved()
        return consumed

    def _handle(self, event: Event) -> bool:
        return route_edit_event(self, event)

    def _on_left_release(self) -> bool:
        stopped = self._dragging or self._thumb.stop()
        self._dragging = False
        return stopped

    def _on_other_event(self, event: Event) -> bool:
        return isinstance(event, MouseWheel) and self._on_wheel(event)

    def _takes_key(self, key: int, mods: int) -> bool:
        """Whether the area keeps this key (press and release alike)."""
        if key in _LEAVES:
            return False
        if key == Key.TAB:
            return self._tab_inserts and not mods & (KeyMod.SHIFT | KeyMod.CTRL)
        if mods & (KeyMod.ALT | KeyMod.GUI):
            return False
        if key in _EDIT_KEYS or key in TYPING_KEYPAD:
            return True
        if mods & KeyMod.CTRL:
            return key in _CTRL_KEYS
        return 32 <= key < 127  # a key that types: its text comes as a TextInput

    def _on_key(self, event: KeyPressed) -> bool:
        if not self.has_focus or not self._takes_key(event.key, event.mods):
            return False
        if self._model.composition is not None:
            return True  # the input method is composing: its keys are its own
        key, mods = event.key, event.mods
        shift, ctrl = bool(mods & KeyMod.SHIFT), bool(mods & KeyMod.CTRL)
        if key in _MOVES:
            self._move(key, shift=shift, ctrl=ctrl)
        elif key == Key.BACKSPACE:
            self._backspace(ctrl)
        elif key == Key.DELETE:
            if shift and not ctrl:
                self._cut()
            else:
                self._delete(ctrl)
        elif key == Key.INSERT:
            if shift:
                self._paste()
            elif ctrl:
                self._service.copy(self._model.selected_text)
        elif key in (Key.RETURN, Key.KP_ENTER):
            self._model.insert("\n", kind="newline")
        elif key == Key.TAB:
            self._model.insert("\t")
        elif ctrl:
            self._ctrl_key(key, shift)
        return True

    def _ctrl_key(self, key: int, shift: bool) -> None:
        model = self._model
        if key == Key.A:
            model.select_all()
        elif key == Key.C:
            self._service.copy(model.selected_text)
        elif key == Key.X:
            self._cut()
        elif key == Key.V:
            self._paste()
        elif key == Key.Z:
            model.redo() if shift else model.undo()
        elif key == Key.Y:
            model.redo()

    def _cut(self) -> None:
        taken = self._model.selected_text
        if taken and self._model.delete_selection(kind="cut"):
            self._service.copy(taken)

    def _paste(self) -> None:
        pasted = self._service.paste()
        if pasted:
            self._model.insert(pasted, kind="paste")

    def _backspace(self, word: bool) -> None:
        # One code point, as TextInput does (a mistyped vowel sign can be corrected).
        self._model.delete_backward(word=word)

    def _delete(self, word: bool) -> None:
        model = self._model
        if word or model.has_selection:
            model.delete_forward(word=word)
            return
        line, column = model.caret_position
        block = self._view_block(line)
        model.delete_forward(end=block.move(column, 1, visual=False))

    def _move(self, key: int, *, shift: bool, ctrl: bool) -> None:
        model = self._model
        view = self._view
        self._update_view()
        vertical = key in (Key.UP, Key.DOWN, Key.PAGEUP, Key.PAGEDOWN)
        if not vertical:
            view.goal_x = None
        if key in (Key.LEFT, Key.RIGHT):
            step = -1 if key == Key.LEFT else 1
            if ctrl:
                model.word_step(step, extend=shift)
            else:
                self._arrow(step, shift)
        elif key in (Key.UP, Key.DOWN):
            model.move_to(view.vertical(model.caret_position, -1 if key == Key.UP else 1),
                          extend=shift)
        elif key in (Key.HOME, Key.END):
            if ctrl:
                model.document_edge(key == Key.END, extend=shift)
            else:
                line = model.caret_position[0]
                column = view.line_edge(model.caret_position, key == Key.END)
                model.move_to((line, column), extend=shift)
        elif key in (Key.PAGEUP, Key.PAGEDOWN):
            self._page(-1 if key == Key.PAGEUP else 1, shift)
        self._keep_goal = vertical
        self._follow = True

    def _arrow(self, step: int, shift: bool) -> None:
        model = self._model
        if model.has_selection and not shift:
            model.step(step)
            return
        line, column = model.caret_position
        block = self._view_block(line)
        target = block.move(column, step)
        if target == column:  # the edge of the line: on to the next or previous one
            model.step(step, extend=shift)
        else:
            model.move_to((line, target), extend=shift)

    def _page(self, direction: int, shift: bool) -> None:
        """A view's height up or down: the caret moves as many visual lines as fit, and
        the view with it, so the caret keeps its place on screen."""
        view = self._view
        model = self._model
        height = self._inner()[3]
        position = model.caret_position
        top = view.top_of(position[0])
        caret_y = view.caret_rect(position)[1]
        screen_y = None if top is None else top + caret_y
        for _ in range(max(1, int(height // view.pitch) - 1)):
            step = view.vertical(position, direction)
            if step == position:
                break
            position = step
        model.move_to(position, extend=shift)
        if screen_y is not None and 0 <= screen_y < height:
            view.anchor_to_bottom(position[0], view.caret_rect(position)[1], screen_y)
            view.clamp(height)

    # -- the mouse --------------------------------------------------------------------------

    def _inner(self) -> tuple[float, float, float, float]:
        """The text's rectangle in window pixels (inside the padding, left of the bar)."""
        theme = self.layout_theme
        style = self._style(theme)
        x, y = self.absolute_position
        width, height = self._size
        pad_x, pad_y = style.padding
        # The bar's room is always kept: the wrap width never changes as the bar comes
        # and goes (which would lay every line out again, and could flip back).
        bar = reserved_width(bar_style(theme))
        return (x + pad_x, y + pad_y, max(1.0, width - 2 * pad_x - bar),
                max(1.0, height - 2 * pad_y))

    def _position_at(self, x: float, y: float) -> Position:
        left, top, _width, height = self._inner()
        self._update_view()
        return self._view.hit(x - left, y - top, height)

    def _on_press(self, event: MouseButtonPressed) -> bool:
        if event.button != MouseButton.LEFT or not self.contains_point(event.x, event.y):
            return False
        if not self._is_selected:
            self.grab_focus()
        if self._on_bar(event):
            return True
        position = self._position_at(event.x, event.y)
        clicks = self._count_click(event)
        if clicks == 2:
            self._model.select_word_at(position)
        elif clicks >= 3:
            self._model.select_line(position[0])
        else:
            self._model.move_to(position, extend=self._shift_down)
            self._dragging = True
            self.capture_pointer()
        return True

    def _on_drag(self, event: MouseMoved) -> bool:
        if self._thumb.active:
            self._drag_thumb(event.y)
            return True
        if not self._dragging:
            return False
        _left, top, _width, height = self._inner()
        if event.y < top:
            self._view.scroll_by(event.y - top, height)
        elif event.y > top + height:
            self._view.scroll_by(event.y - top - height, height)
        self._model.move_to(self._position_at(event.x, event.y), extend=True)
        self._follow = False
        self.invalidate()
        return True

    def _on_wheel(self, event: MouseWheel) -> bool:
        height = self._inner()[3]
        self._update_view()
        step = self._style(self.layout_theme).wheel_lines * self._view.pitch
        if self._view.scroll_by(-event.dy * step, height):
            self.invalidate()
            return True
        return False  # at the end already: an outer scroller may take it

    # -- the scroll bar ---------------------------------------------------------------------

    def _needs_bar(self) -> bool:
        """Whether the text is taller than the view (the view must be up to date)."""
        view = self._view
        if view.anchor_line > 0 or view.anchor_offset > 0:
            return True
        height = self._inner()[3]
        shown = view.visible(height)
        return bool(shown) and (shown[-1][0] < self._model.line_count - 1 or
                                shown[-1][1] + view.height(shown[-1][0]) > height + 0.5)

    def bar_geometry(self) -> tuple[tuple[float, float, float, float],
                                    tuple[float, float, float, float] | None]:
        """(track, thumb) of the scroll bar, relative to the area (thumb None: no bar)."""
        style = bar_style(self.layout_theme)
        track = track_rect(self._size, style)
        self._update_view()
        if not self._needs_bar():
            return track, None
        height = self._inner()[3]
        view = self._view
        start, _ = view.scroll_fraction()
        shown = max(1.0, len(view.visible(height)) - 1.0)
        count = float(self._model.line_count)
        return track, thumb_rect(track, shown, max(count, shown), start, style)

    def _on_bar(self, event: MouseButtonPressed) -> bool:
        x, y = self.absolute_position
        track, thumb = self.bar_geometry()
        if thumb is None or event.x - x < track[0] - bar_style(self.layout_theme).margin:
            return False
        local_y = event.y - y
        if thumb[1] <= local_y < thumb[1] + thumb[3]:
            self._thumb.start(local_y, thumb)
            self.capture_pointer()
        else:
            height = self._inner()[3]
            self._view.scroll_by(height if local_y > thumb[1] else -height, height)
            self.invalidate()
        return True

    def _drag_thumb(self, pointer_y: float) -> None:
        _x, y = self.absolute_position
        track, thumb = self.bar_geometry()
        if thumb is None:
            return
        height = self._inner()[3]
        shown = max(1.0, len(self._view.visible(height)) - 1.0)
        count = float(self._model.line_count)
        line = self._thumb.offset(pointer_y - y, track, thumb, shown, max(count, shown))
        self._view.jump_to_line(line, height)
        self._follow = False
        self.invalidate()

    # -- layout -----------------------------------------------------------------------------

    def _style(self, theme: Theme) -> TextAreaStyle:
        return theme.style_for(self, TextAreaStyle)

    def _font_and_size(self, theme: Theme) -> tuple[Font, int]:
        style = self._style(theme)
        return self._font or style.font, self._text_size or style.text_size

    def measure(self, theme: Theme) -> tuple[float, float]:
        """DEFAULT_SIZE (the text scrolls; it never sizes the area)."""
        return DEFAULT_SIZE

    def _shown_line(self, number: int) -> str:
        """A line as shown: the caret's line with the composition in it."""
        model = self._model
        text = model.store.line(number)
        composition = model.composition
        if composition is None or number != model.caret_position[0]:
            return text
        column = model.caret_position[1]
        return text[:column] + composition.text + text[column:]

    def _shown_lines(self, first: int, stop: int) -> Iterable[str]:
        """Lines first..stop-1 as shown."""
        model = self._model
        caret_line = model.caret_position[0]
        if model.composition is None or not first <= caret_line < stop:
            return model.store.lines(first, stop)
        return [self._shown_line(number) if number == caret_line else text
                for number, text in enumerate(model.store.lines(first, stop), first)]

    def _view_block(self, line: int) -> Any:
        self._update_view()
        return self._view.block(line, self._model.store.line(line))

    def _update_view(self, theme: Theme | None = None) -> None:
        """Lay out with the current font and width; bring the caret into view if it moved."""
        theme = theme or self.layout_theme
        font, size = self._font_and_size(theme)
        style = self._style(theme)
        pad_x, pad_y = style.padding
        width, height = self._size
        bar = reserved_width(bar_style(theme))
        wrap = max(8.0, width - 2 * pad_x - bar - style.caret_width) if self._wrap else None
        self._view.configure(font, size, wrap, self._direction)
        inner_height = max(1.0, height - 2 * pad_y)
        if self._follow:
            self._follow = False
            self._scroll_to_caret(inner_height, width - 2 * pad_x - bar - style.caret_width)
        self._view.clamp(inner_height)

    def _scroll_to_caret(self, height: float, width: float) -> None:
        model = self._model
        line, column = model.caret_position
        composition = model.composition
        if composition is not None:
            column += composition.start
        x, y, caret_height = self._view.caret_rect((line, column))
        self._view.reveal(line, y, caret_height, height)
        if not self._wrap:
            view = self._view
            if x - view.scroll_x > width:
                view.scroll_x = x - width
            elif x < view.scroll_x:
                view.scroll_x = max(0.0, x - width / 3)

    def caret_rect(self) -> tuple[float, float, float, float] | None:
        """The caret's rectangle in window pixels (None when scrolled out of view)."""
        self._update_view()
        left, top, _width, height = self._inner()
        model = self._model
        line, column = model.caret_position
        if model.composition is not None:
            column += model.composition.start
        line_top = self._view.top_of(line)
        if line_top is None:
            return None
        x, y, caret_height = self._view.caret_rect((line, column))
        if line_top + y + caret_height < 0 or line_top + y > height:
            return None
        style = self._style(self.layout_theme)
        return (left + x - self._view.scroll_x, top + line_top + y, float(style.caret_width),
                caret_height)

    # -- drawing ----------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """The box, the lines in view, selection, composition, caret and scroll bar."""
        self._update_view(renderer.theme)
        style = self._style(renderer.theme)
        draw_area(self, renderer, style)
        if self._service.on:
            rect = self.caret_rect()
            if rect is not None:
                self._service.tell_caret(rect)

    def __repr__(self) -> str:
        line, column = self._model.caret_position
        return f"<TextArea {self._model.line_count} lines caret {line}:{column}>"


_LEAVES = frozenset({Key.ESCAPE})
_MOVES = frozenset({Key.LEFT, Key.RIGHT, Key.UP, Key.DOWN, Key.HOME, Key.END, Key.PAGEUP,
                    Key.PAGEDOWN})
_EDIT_KEYS = frozenset({*_MOVES, Key.BACKSPACE, Key.DELETE, Key.INSERT, Key.RETURN,
                        Key.KP_ENTER, Key.SPACE})
_CTRL_KEYS = frozenset({Key.A, Key.C, Key.X, Key.V, Key.Z, Key.Y})


def _weak_line_sources(area: TextArea) -> tuple[Callable[[int], str], Callable[[], int],
                                                 Callable[[int, int], Iterable[str]]]:
    """The view's line sources, holding `area` weakly: a view that held its area's bound
    methods would make a cycle, and the area would outlive its tree until a gc pass."""
    owner = weakref.ref(area)

    def line_text(number: int) -> str:
        alive = owner()
        return "" if alive is None else alive._shown_line(number)

    def line_count() -> int:
        alive = owner()
        return 0 if alive is None else alive._model.line_count

    def lines(first: int, stop: int) -> Iterable[str]:
        alive = owner()
        return () if alive is None else alive._shown_lines(first, stop)

    return line_text, line_count, lines

__all__ = ["DEFAULT_SIZE", "TextArea", "TextAreaStyle"]
