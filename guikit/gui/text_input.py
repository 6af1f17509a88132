"""A single-line text field with a caret, selection, the clipboard and IME compositions.

Text arrives as `TextInput` events (composed by the platform, so every
keyboard layout and input method works) and is never guessed from key codes.
An input method's composition arrives as `TextEditing` and is drawn underlined
at the caret until it is committed. The field starts the platform's text input
when it gains focus, tells it where the caret is (so the candidate window sits
beside it) and stops it when it loses focus, through the text service of
`guikit.backends.text_service` (SDL's or pygame's, or an in-memory one with no
window). The caret blinks on the tree's time and shows at once when it moves
(`guikit.gui.text_widget`, shared with TextArea).

While focused the field takes the keys it edits with: Left/Right (Ctrl: by word,
Shift: selecting), Home/End, Backspace/Delete (Ctrl: a word), Ctrl+A, Ctrl+C,
Ctrl+X, Ctrl+V, Return (submits), Space and every key that types. Up/Down, Tab,
Escape, Page Up/Down, the function keys and controller buttons are left to the
containers, so focus still moves away from a field.

The editing itself is `guikit.gui.text_edit.TextEditModel`.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from guikit.gui.component import Component
from guikit.gui.properties import Observable
from guikit.gui.text_edit import Composition, TextEditModel, Validator, check_max_length
from guikit.gui.text_input_draw import FieldGeometry, draw_field, shown_block
from guikit.gui.text_widget import TYPING_KEYPAD, EditsText, route_edit_event
from guikit.gui.weak import CallbackSlot, weak_ref_callable
from guikit.input.events import (
    Key,
    KeyMod,
    KeyPressed,
    MouseButton,
    MouseButtonPressed,
    MouseMoved,
)
from guikit.text.bidi import check_direction, strong_direction
from guikit.theme import Color, Skins, Style, fields

if TYPE_CHECKING:
    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Theme

DEFAULT_WIDTH = 240.0
"""A field's width unless it is given one (its text never sizes it: it scrolls)."""

DEFAULT_MAX_LENGTH = 10_000
"""A field's max_length unless it is given one (None: no limit): far more than a name,
a search or a chat line needs, and a paste of a whole file is cut instead of kept."""



@dataclass(frozen=True, eq=False)
class TextInputStyle(Style):
    """How text fields look: the box per state, text, placeholder, caret and selection.

    The box's shape comes from [text_input] corner_radius and border_width; its
    colours (and the text colour) from [text_input.normal], [text_input.focused]
    and the optional [text_input.disabled].
    """

    section = "text_input"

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
    selection_text: Color | None = fields.color(None)
    composition_underline: int = fields.pixels(1, 1, 4)


def _optional_callable(value: Any, name: str) -> Any:
    if value is not None and not callable(value):
        raise TypeError(f"{name} must be callable or None, got {value!r}")
    return value


def _text_size(value: Any) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"text_size must be an int or None, got {type(value).__name__} "
                        f"{value!r}")
    if not 1 <= value <= 1024:
        raise ValueError(f"text_size must be from 1 to 1024 pixels, got {value}")
    return value


def _caret_rect(geometry: FieldGeometry, style: TextInputStyle, dx: float,
                dy: float) -> tuple[float, float, float, float]:
    return (geometry.text_left + geometry.caret_offset + dx, geometry.top + dy,
            float(style.caret_width), float(geometry.line_height))


def _validator_of(field_ref: weakref.ref[TextInput]) -> Validator:
    """The model's gate: the field's `validate`, reached without holding the field."""

    def run(new_text: str) -> object:
        field = field_ref()
        return True if field is None else field._run_validate(new_text)

    return run


def _text(value: Any, name: str) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {type(value).__name__} {value!r}")
    return value


class TextInput(EditsText, Component[TextInputStyle]):
    """A one-line text field: caret, selection, clipboard, IME, horizontal scrolling.

    Args:
        text: the starting text.
        placeholder: shown dimmed while the field is empty.
        max_length: the most characters the text may hold (DEFAULT_MAX_LENGTH, 10,000,
            unless given; None: no limit); typed or pasted text beyond it is dropped.
            However long the text, only the part around the caret is laid out.
        validate: ``validate(new_text) -> bool`` decides whether an edit may
            happen (a refused edit leaves the text as it was); one that raises
            refuses the edit and the error is logged.
        on_change: called with the new text after every change (typed, pasted,
            deleted, or set by code).
        on_submit: called with the text when Return is pressed in the field.
        position: (x, y) relative to the parent.
        size: (width, height); by default 240 wide and one line of text plus
            the theme's padding high.
        font: a font replacing the theme's.
        text_size: a text size in pixels replacing the theme's.
        enabled: a disabled field is dimmed and takes no focus and no input.
        tooltip: text a `TooltipLayer` shows for the field ("" for none).
        direction: the text's base direction: "auto" (from its first strong
            character), "ltr" or "rtl". A right-to-left text sits on the field's right.

    Raises:
        TypeError: for a text or placeholder that is not a str, a max_length that
            is not an int or None, or callbacks that are not callable.
        ValueError: for a negative max_length or an unknown direction.
    """

    family = "text"
    accepts_text: ClassVar[bool] = True
    style_section: ClassVar[str] = "text_input"

    on_change = CallbackSlot()
    on_submit = CallbackSlot()
    placeholder: Observable[str] = Observable(
        "", convert=lambda value: _text(value, "placeholder"), localized=True,
        doc="The dimmed hint shown while the field is empty.")
    font: Observable[Font | None] = Observable(
        None, identity=True, layout=True, doc="A font replacing the theme's, or None.")
    text_size = Observable(None, convert=_text_size, layout=True,
                           doc="A text size in pixels replacing the theme's, or None.")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    direction = Observable("auto", convert=check_direction, layout=True,
                           doc='The base direction: "auto", "ltr" or "rtl".')
    # The values behind the Observables, which the widget reads directly.
    _placeholder: str
    _font: Font | None
    _text_size: int | None
    _tooltip: str
    _direction: str

    def __init__(
        self,
        text: str | Msg = "",
        *,
        placeholder: str = "",
        max_length: int | None = DEFAULT_MAX_LENGTH,
        validate: Validator | None = None,
        on_change: Callable[[str], object] | None = None,
        on_submit: Callable[[str], object] | None = None,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] | None = None,
        font: Font | None = None,
        text_size: int | None = None,
        enabled: bool = True,
        tooltip: str | Msg = "",
        direction: str = "auto",
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(position=position, size=size, enabled=enabled, min_size=min_size,
                         max_size=max_size)
        self.tooltip = tooltip
        self.direction = direction
        self._model = TextEditModel(_text(text, "text"), max_length=check_max_length(max_length),
                                    validate=_validator_of(weakref.ref(self)))
        self._validate_ref: Callable[[], Validator | None] | None = None
        self.validate = validate
        self.placeholder = placeholder
        self.on_change = _optional_callable(on_change, "on_change")
        self.on_submit = _optional_callable(on_submit, "on_submit")
        self.font = font
        self.text_size = text_size
        self._scroll = 0.0
        self._window_start = 0
        self._caret_in_field = 0.0
        self._caret_stop: tuple[int, int, float] | None = None
        self._init_editing()

    @classmethod
    def example(cls) -> TextInput:
        """A typical text field."""
        return cls("Player", placeholder="Your name")
    @property
    def is_selectable(self) -> bool:
        """Always True: fields take focus."""
        return True

    # -- properties -----------------------------------------------------------------------

    @property
    def paragraph_direction(self) -> str:
        """The base direction the text lays out with: `direction`; for "auto", the first
        strong letter's, and with none (an empty field, digits) the layout's, so a field
        in a right-to-left screen starts on the right."""
        if self._direction != "auto":
            return self._direction
        return strong_direction(self._model.text) or ("rtl" if self.is_layout_rtl else "auto")

    @property
    def text(self) -> str:
        """The text (never the composition in progress); setting it calls on_change."""
        return self._model.text

    @text.setter
    def text(self, value: str) -> None:
        before = (self._model.caret, self._model.anchor)
        if self._model.set_text(_text(value, "text")):
            self._changed()
        elif (self._model.caret, self._model.anchor) != before:
            self.invalidate()  # the same text, but the caret went to its end

    @property
    def max_length(self) -> int | None:
        """The most characters the text may hold (None: no limit); lowering it cuts the text."""
        return self._model.max_length

    @max_length.setter
    def max_length(self, value: int | None) -> None:
        before = self._model.text
        self._model.max_length = check_max_length(value)
        if self._model.text != before:
            self._changed()

    @property
    def validate(self) -> Validator | None:
        """``validate(new_text) -> bool``: the gate every edit passes, or None.

        A bound method is held weakly (as every widget callback): once its object is
        gone, edits are no longer checked.
        """
        ref = self._validate_ref
        return None if ref is None else ref()

    @validate.setter
    def validate(self, value: Validator | None) -> None:
        _optional_callable(value, "validate")
        self._validate_ref = None if value is None else weak_ref_callable(value)

    def _run_validate(self, new_text: str) -> object:
        check = self.validate
        return True if check is None else check(new_text)

    @property
    def caret(self) -> int:
        """The caret's index in the text (0..len(text))."""
        return self._model.caret

    @property
    def selection(self) -> tuple[int, int]:
        """(start, end) of the selected text; equal when nothing is selected."""
        return self._model.selection

    @property
    def selected_text(self) -> str:
        """The selected part of the text."""
        return self._model.selected_text

    @property
    def composition(self) -> Composition | None:
        """The input method's composition being shown, or None."""
        return self._model.composition

    @property
    def scroll(self) -> float:
        """How many pixels of text are scrolled out on the left (as last drawn)."""
        return self._scroll

    @property
    def model(self) -> TextEditModel:
        """The editing model (text, caret, selection); edit through the field's methods."""
        return self._model

    def set_selection(self, start: int, end: int) -> None:
        """Select from `start` to `end` (the caret goes to `end`); indices are clamped."""
        changed = self._model.move_to(start)
        changed = self._model.move_to(end, extend=True) or changed
        if changed:
            self.invalidate()

    def select_all(self) -> None:
        """Select the whole text."""
        if self._model.select_all():
            self.invalidate()

    # -- focus ----------------------------------------------------------------------------

    def activate(self) -> None:
        """Accept on a focused field (a controller's A): submit, as Return does.

        A field never latches active: it takes its keys while focused anyway, and an
        active widget would keep Up/Down and Tab from leaving it.
        """
        if not self._is_selected and not self.grab_focus():
            return
        if self._enabled and self.on_submit is not None:
            self.on_submit(self._model.text)

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Edit with text, compositions, editing keys and the mouse; True when consumed.

        Whatever the event changed is redrawn; a change of the text calls `on_change`
        once. An event that changes nothing redraws nothing.
        """
        if not (self._enabled and self._visible):
            return False
        model = self._model
        text_before = model.text
        state_before = (model.caret, model.anchor, model.composition)
        consumed = self._handle(event)
        if model.text != text_before:
            self._blink.reset()
            self._changed()
        elif (model.caret, model.anchor, model.composition) != state_before:
            self._blink.reset()
            self.invalidate()
        return consumed

    def _handle(self, event: Event) -> bool:
        return route_edit_event(self, event)

    def _on_left_release(self) -> bool:
        dragged, self._dragging = self._dragging, False
        return dragged

    def _on_other_event(self, event: Event) -> bool:
        return False

    def _takes_key(self, key: int, mods: int) -> bool:
        """Whether the field keeps this key for itself (press and release alike)."""
        if key in _LEAVES_FIELD:
            return False
        if mods & (KeyMod.ALT | KeyMod.GUI):
            return False
        if key in _EDIT_KEYS or key in TYPING_KEYPAD:
            return True
        if mods & KeyMod.CTRL:
            return key in _CTRL_KEYS
        # A key that types (letters, digits, punctuation, space): its text comes as a
        # TextInput; the key itself must not also move focus (W/S navigate menus).
        return 32 <= key < 127

    def _on_key(self, event: KeyPressed) -> bool:
        if not self.has_focus or not self._takes_key(event.key, event.mods):
            return False
        if self._model.composition is not None:
            return True  # the input method is composing: its keys are its own
        key, mods = event.key, event.mods
        shift = bool(mods & KeyMod.SHIFT)
        ctrl = bool(mods & KeyMod.CTRL)
        model = self._model
        if key in (Key.LEFT, Key.RIGHT):
            self._arrow(-1 if key == Key.LEFT else 1, extend=shift, word=ctrl)
        elif key == Key.HOME:
            model.home(extend=shift)
        elif key == Key.END:
            model.end(extend=shift)
        elif key == Key.BACKSPACE:
            model.delete_backward(word=ctrl)
        elif key == Key.DELETE:
            if shift and not ctrl:
                self._cut()
            elif ctrl or model.has_selection:
                model.delete_forward(word=ctrl)
            else:  # a whole cluster: never half a ligature or an accent without its letter
                model.delete_forward(end=self._layout_step(model.caret, 1, visual=False))
        elif key == Key.INSERT:
            if shift:
                self._paste()
            elif ctrl:
                self._copy()
        elif key in (Key.RETURN, Key.KP_ENTER):
            if not event.repeat and self.on_submit is not None:
                self.on_submit(model.text)
        elif ctrl:
            self._ctrl_key(key)
        return True

    def _arrow(self, step: int, *, extend: bool, word: bool) -> None:
        """Left/Right: by word (Ctrl, in the text's order), else one caret stop on screen
        (clusters; right-to-left runs move as they look). Without Shift a selection
        collapses to its start (Left) or end (Right)."""
        model = self._model
        if word or (model.has_selection and not extend):
            if step < 0:
                model.move_left(extend=extend, word=word)
            else:
                model.move_right(extend=extend, word=word)
            return
        font, size = self._font_and_size(self.layout_theme)
        block, start = shown_block(self, font, size, model.text, model.caret)
        hint = self._caret_stop
        x = hint[2] if hint is not None and hint[:2] == (model.caret, start) else None
        target, landed = block.move_stop(model.caret - start, step, x)
        model.move_to(target + start, extend=extend)
        # Where the caret was drawn: an index shows at two places where directions meet.
        self._caret_stop = (model.caret, start, landed)

    def _layout_step(self, index: int, step: int, *, visual: bool) -> int:
        """The caret index one stop from `index` in the laid-out text."""
        font, size = self._font_and_size(self.layout_theme)
        block, start = shown_block(self, font, size, self._model.text, index)
        return block.move(index - start, step, visual=visual) + start

    def caret_stop_x(self, index: int, window_start: int) -> float | None:
        """The x (in the laid-out window) the last arrow key left the caret at, if the
        caret is still there; None otherwise."""
        hint = self._caret_stop
        return hint[2] if hint is not None and hint[:2] == (index, window_start) else None

    def _ctrl_key(self, key: int) -> None:
        if key == Key.A:
            self._model.select_all()
        elif key == Key.C:
            self._copy()
        elif key == Key.X:
            self._cut()
        elif key == Key.V:
            self._paste()

    def _copy(self) -> None:
        self._service.copy(self._model.selected_text)

    def _cut(self) -> None:
        selected = self._model.selected_text
        if selected and self._model.cut():
            self._service.copy(selected)

    def _paste(self) -> None:
        pasted = self._service.paste()
        if pasted:
            self._model.insert(pasted)

    # -- the mouse ------------------------------------------------------------------------

    def _on_press(self, event: MouseButtonPressed) -> bool:
        if event.button != MouseButton.LEFT or not self.contains_point(event.x, event.y):
            return False
        if not self._is_selected:
            self.grab_focus()
        index = self.index_at(event.x)
        clicks = self._count_click(event)
        if clicks == 2:
            self._model.select_word_at(index)
        elif clicks >= 3:
            self._model.select_all()
        else:
            # Shift+click extends the selection; a plain click puts the caret and starts a drag.
            self._model.move_to(index, extend=self._shift_down)
            self._dragging = True
            self.capture_pointer()
        return True

    def _on_drag(self, event: MouseMoved) -> bool:
        if not self._dragging:
            return False
        self._model.move_to(self.index_at(event.x), extend=True)
        return True

    def index_at(self, x: float) -> int:
        """The caret index nearest to window x (as the field was last drawn)."""
        theme = self.layout_theme
        font, size = self._font_and_size(theme)
        left = self.absolute_position[0] + self._padding_x(theme) - self._scroll
        block, start = shown_block(self, font, size, self._model.text, self._model.caret)
        return block.index_at(x - left) + start

    # -- changes --------------------------------------------------------------------------

    def _changed(self) -> None:
        self.invalidate()
        if self.on_change is not None:
            self.on_change(self._model.text)

    # -- layout ---------------------------------------------------------------------------

    def _style(self, theme: Theme) -> TextInputStyle:
        return theme.style_for(self, TextInputStyle)

    def _font_and_size(self, theme: Theme) -> tuple[Font, int]:
        style = self._style(theme)
        return self._font or style.font, self._text_size or style.text_size

    def _padding_x(self, theme: Theme) -> float:
        return float(self._style(theme).padding[0])

    def measure(self, theme: Theme) -> tuple[float, float]:
        """240 wide (the text scrolls, it never widens the field), one line plus padding high."""
        font, size = self._font_and_size(theme)
        padding = self._style(theme).padding
        return DEFAULT_WIDTH, float(font.metrics(size).box_height + 2 * padding[1])

    def caret_rect(self) -> tuple[float, float, float, float]:
        """The caret's rectangle in window pixels (where the IME's candidates go)."""
        theme = self.layout_theme
        font, size = self._font_and_size(theme)
        x, y = self.absolute_position
        style = self._style(theme)
        return _caret_rect(FieldGeometry(self, style, font, size, x, y), style, 0.0, 0.0)

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """Draw the box, the text (scrolled to keep the caret in view), selection and caret."""
        style = self._style(renderer.theme)
        geometry = draw_field(self, renderer, style)
        if self._service.on:
            # Drawn relative to the parent; the input method wants window pixels.
            (ax, ay), (px, py) = self.absolute_position, self._position
            self._service.tell_caret(_caret_rect(geometry, style, ax - px, ay - py))

    def __repr__(self) -> str:
        return f"<TextInput {self._model.text!r} caret {self._model.caret}>"


_LEAVES_FIELD = frozenset({Key.UP, Key.DOWN, Key.TAB, Key.ESCAPE, Key.PAGEUP, Key.PAGEDOWN})
_EDIT_KEYS = frozenset({Key.LEFT, Key.RIGHT, Key.HOME, Key.END, Key.BACKSPACE, Key.DELETE,
                        Key.INSERT, Key.RETURN, Key.KP_ENTER, Key.SPACE})
_CTRL_KEYS = frozenset({Key.A, Key.C, Key.X, Key.V})
