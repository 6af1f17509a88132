"""What TextInput and TextArea share: the platform's text input and clipboard, and a blink.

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
import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from guikit.backends import text_service

if TYPE_CHECKING:
    from guikit.gui.component import Component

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
        self._ticker: Any = None

    def focus(self, focused: bool) -> None:
        """The widget gained or lost the focus: blink on its tree's time only while focused."""
        self.reset()
        widget = self._widget()
        if focused and self._ticker is None and widget is not None:
            add = getattr(widget.root, "add_ticker", None)
            if add is not None:
                self._ticker = add(self._advance, owner=widget)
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


__all__ = ["BLINK_OFF", "BLINK_ON", "CaretBlink", "TextServiceLink", "call_safely"]
