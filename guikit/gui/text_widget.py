"""What TextInput and TextArea share: focus and the platform's text input, the clipboard,
the caret's blink, click counting and the keys that type.

`EditsText` is the mixin both widgets list before Component: as the focus comes and
goes it starts and stops the platform's text input, drops a composition, ends a
drag and starts or stops the blink; it counts double and triple clicks and keeps
track of Shift for Shift+click.

`TextServiceLink` is a text widget's link to `guikit.backends.text_service`: it
starts the platform's text input (IME) when the widget gains focus, tells the
input method where the caret is (so its candidate window sits beside it), stops
it when the focus goes, and reaches the clipboard (SDL's or pygame's, or an
in-memory one with no window). A failing service is logged and never breaks the
widget.

`CaretBlink` is the caret's on/off cycle on the tree's time: shown for
`BLINK_ON` seconds, hidden for `BLINK_OFF`, and shown again at once whenever the
caret moves or the text changes (so a typing user always sees it).
"""

from __future__ import annotations

import logging
import time
import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from guikit.backends import text_service
from guikit.input.events import (
    Event,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    TextEditing,
    TextTyped,
)

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.root import Ticker

log = logging.getLogger(__name__)

BLINK_ON = 0.53
"""Seconds the caret is shown in each blink (about what desktop systems use)."""

BLINK_OFF = 0.53
"""Seconds it is hidden."""

Rect = tuple[float, float, float, float]


def call_safely(function: Callable[..., Any], *args: Any) -> Any:
    """`function(*args)`, or None (logged) when it raises: the platform's text input and
    clipboard are helpers, and a failing one must not break the field or the frame."""
    try:
        return function(*args)
    except Exception:
        log.exception("the text service failed in %s", getattr(function, "__name__", "?"))
        return None


class TextServiceLink:
    """A text widget's use of the text service: text input while focused, the clipboard.

    Args:
        widget: the widget (held weakly); its tree's service is the one used.
    """

    def __init__(self, widget: Component) -> None:
        self._widget = weakref.ref(widget)
        self.on = False
        self._started_on: weakref.ref[text_service.TextService] | None = None
        self._rect: Rect | None = None

    def _service(self) -> text_service.TextService:
        widget = self._widget()
        return text_service.active() if widget is None else text_service.service_for(widget)

    def sync(self, wanted: bool) -> None:
        """Start or stop the platform's text input to match `wanted` (the widget's focus)."""
        if wanted == self.on:
            return
        self.on = wanted
        service = self._service()
        if wanted:
            self._start(service)
        else:
            self._started_on = None
            call_safely(service.stop_text_input)

    def _start(self, service: text_service.TextService) -> None:
        call_safely(service.start_text_input)
        self._started_on = weakref.ref(service)
        self._rect = None  # told at the next draw, when the caret's place is known

    def tell_caret(self, rect: Rect) -> None:
        """Give the input method the caret's rectangle (window pixels) when it moved.

        A widget focused before its window's service was installed (a menu built before
        its overlay) starts text input on that service here, at its first draw.
        """
        if not self.on:
            return
        service = self._service()
        started = self._started_on
        if started is None or started() is not service:
            self._start(service)
        if rect == self._rect:
            return
        self._rect = rect
        call_safely(service.set_text_input_rect, rect)

    def copy(self, text: str) -> None:
        """Put `text` on the clipboard (nothing for "")."""
        if text:
            call_safely(self._service().set_clipboard, text)

    def paste(self) -> str:
        """The clipboard's text ("" when empty or unreadable)."""
        pasted = call_safely(self._service().get_clipboard)
        return pasted if isinstance(pasted, str) else ""


class CaretBlink:
    """A caret's blink: `visible` flips on the tree's time, `reset()` shows it at once.

    Args:
        widget: the text widget (held weakly); redrawn whenever the caret shows or hides.
    """

    __slots__ = ("__weakref__", "_clock", "_ticker", "_widget", "visible")

    def __init__(self, widget: Component) -> None:
        self._widget = weakref.ref(widget)
        self.visible = True
        self._clock = 0.0
        self._ticker: Ticker | None = None

    def focus(self, focused: bool) -> None:
        """The widget gained or lost the focus: blink on its tree's time only while focused."""
        self.reset()
        widget = self._widget()
        if self._ticker is not None and not self._ticker.active:
            self._ticker = None  # it ended when the widget left its tree
        if focused and self._ticker is None and widget is not None:
            root = widget.root
            if root is not None:
                self._ticker = root.add_ticker(self._advance, owner=widget)
        elif not focused and self._ticker is not None:
            self._ticker.cancel()
            self._ticker = None

    def reset(self) -> bool:
        """Show the caret and start the cycle again; whether it was hidden."""
        hidden = not self.visible
        self.visible = True
        self._clock = 0.0
        return hidden

    def tick(self, dt: float) -> bool:
        """Advance by `dt` seconds; whether `visible` changed."""
        self._clock += dt
        period = BLINK_ON + BLINK_OFF
        if self._clock >= period:
            self._clock %= period
        visible = self._clock < BLINK_ON
        changed = visible != self.visible
        self.visible = visible
        return changed

    def _advance(self, dt: float) -> None:
        widget = self._widget()
        if self.tick(dt) and widget is not None:
            widget.invalidate()


DOUBLE_CLICK_SECONDS = 0.4
"""Two presses closer than this (and a few pixels apart) are a double click."""

CLICK_PIXELS = 4.0
"""How far apart (each way) two presses of one double or triple click may be."""

SHIFT_KEYS = frozenset({Key.LSHIFT, Key.RSHIFT})
TYPING_KEYPAD = frozenset({Key.KP_0, Key.KP_1, Key.KP_2, Key.KP_3, Key.KP_4, Key.KP_5,
                           Key.KP_6, Key.KP_7, Key.KP_8, Key.KP_9, Key.KP_PERIOD,
                           Key.KP_DIVIDE, Key.KP_MULTIPLY, Key.KP_MINUS, Key.KP_PLUS})
"""The keypad's keys that type (their text comes as TextInput events)."""


class EditsText:
    """Focus, text input, blink, clicks and Shift for a text widget (a mixin before
    Component; the widget calls `_init_editing()` and has a `_model` with
    `clear_composition()`)."""

    _model: Any
    _is_selected: bool
    _enabled: bool
    _visible: bool

    def _init_editing(self) -> None:
        self._service = TextServiceLink(self)  # type: ignore[arg-type]
        self._blink = CaretBlink(self)  # type: ignore[arg-type]
        self._dragging = False
        self._clicks = 0
        self._last_press: tuple[float, float, float] | None = None
        # Mouse events carry no modifiers: Shift+click needs the Shift keys' own events.
        self._shift_down = False
        self.double_click_seconds = DOUBLE_CLICK_SECONDS

    @property
    def has_focus(self) -> bool:
        """Whether it is focused (selected) and enabled: the caret shows, keys go to it."""
        return self._is_selected and self._enabled and self._visible

    @property
    def caret_visible(self) -> bool:
        """Whether the caret is drawn now: focused, and in the blink's on phase (it blinks
        on the tree's time, and shows at once when it moves or the text changes)."""
        return self.has_focus and self._blink.visible

    def _mark_selected(self, value: bool) -> None:
        # Containers set the focus path through this: it is where focus comes and goes.
        super()._mark_selected(value)  # type: ignore[misc]
        if not value:
            if self._model.clear_composition():
                self.invalidate()  # type: ignore[attr-defined]
            self._dragging = False
        self._sync_text_input()

    def _notify_availability(self) -> None:
        # Disabled or hidden while focused: the platform's text input stops too.
        super()._notify_availability()  # type: ignore[misc]
        self._sync_text_input()

    def _sync_text_input(self) -> None:
        self._service.sync(self.has_focus)
        self._blink.focus(self.has_focus)

    def _note_shift(self, event: KeyPressed | KeyReleased) -> None:
        if isinstance(event, KeyPressed):
            self._shift_down = event.key in SHIFT_KEYS or bool(event.mods & KeyMod.SHIFT)
        else:
            self._shift_down = event.key not in SHIFT_KEYS and bool(event.mods & KeyMod.SHIFT)

    def _count_click(self, event: MouseButtonPressed) -> int:
        """1, 2 or 3 (or more) for a press that starts, doubles or triples a click."""
        now = time.monotonic()
        last = self._last_press
        near = last is not None and now - last[2] <= self.double_click_seconds and \
            abs(event.x - last[0]) <= CLICK_PIXELS and abs(event.y - last[1]) <= CLICK_PIXELS
        self._clicks = self._clicks + 1 if near else 1
        self._last_press = (event.x, event.y, now)
        return self._clicks


__all__ = ["BLINK_OFF", "BLINK_ON", "CLICK_PIXELS", "DOUBLE_CLICK_SECONDS", "SHIFT_KEYS",
           "TYPING_KEYPAD", "CaretBlink", "EditsText", "TextServiceLink", "call_safely"]


def route_edit_event(widget: Any, event: Event) -> bool:
    """The events every text-editing widget takes alike (TextInput and TextArea).

    Text and compositions go to the focused widget's model; keys to its `_on_key`
    (press) and `_takes_key` (release), noting Shift; a press and a drag to `_on_press`
    and `_on_drag`; a left release to `_on_left_release`. Any other event goes to the
    widget's `_on_other_event` (a TextArea's wheel). Returns True when consumed.
    """
    if isinstance(event, TextTyped | TextEditing):
        if not widget.has_focus:
            return False
        if isinstance(event, TextTyped):
            widget._model.insert(event.text)
        else:
            widget._model.set_composition(event.text, event.start, event.length)
        return True
    if isinstance(event, KeyPressed):
        widget._note_shift(event)
        return bool(widget._on_key(event))
    if isinstance(event, KeyReleased):
        widget._note_shift(event)
        return bool(widget.has_focus and widget._takes_key(event.key, event.mods))
    if isinstance(event, MouseButtonPressed):
        return bool(widget._on_press(event))
    if isinstance(event, MouseMoved):
        return bool(widget._on_drag(event))
    if isinstance(event, MouseButtonReleased):
        return event.button == MouseButton.LEFT and bool(widget._on_left_release())
    return bool(widget._on_other_event(event))
