"""A clickable, optionally toggling button (the book's GUI::Button)."""

from __future__ import annotations

import enum
from collections.abc import Callable
from typing import TYPE_CHECKING

from guikit.events import MouseButton, MouseButtonPressed, MouseButtonReleased
from guikit.gui.component import Component

if TYPE_CHECKING:
    from guikit.events import Event
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import ButtonSkins

DEFAULT_BUTTON_SIZE = (200.0, 44.0)


class ButtonState(enum.Enum):
    """Which skin a button shows, exactly as in the book."""

    NORMAL = "normal"
    SELECTED = "selected"
    PRESSED = "pressed"


class Button(Component):
    """A selectable button with centred text and a skin per state.

    Behaviour follows the book: `select()` shows SELECTED and `deselect()`
    NORMAL; `activate()` shows PRESSED on a toggle button, then runs
    `on_click`, then a non-toggle button deactivates at once (so it stays
    SELECTED); `deactivate()` on a toggle button returns to SELECTED or NORMAL
    by whether it is selected. While a toggle button is active its container
    hands it every event; a click on it deactivates it again. A caption wider
    than the button less the theme's horizontal padding is cut at the padding.

    Args:
        text: the caption, drawn centred.
        on_click: called with no arguments on activation. Keep it from holding its
            owner strongly (see docs/gui.md: weakref.WeakMethod or a weak self).
        toggle: whether activation latches until `deactivate()`.
        position: (x, y) relative to the parent.
        size: (width, height); 200 x 44 by default.
        skins: per-state skins that replace the theme's for this button.
        font: a font that replaces the theme's button font.
        text_size: a text size in pixels that replaces the theme's.
    """

    style_section = "button"

    def __init__(
        self,
        text: str = "",
        *,
        on_click: Callable[[], object] | None = None,
        toggle: bool = False,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] = DEFAULT_BUTTON_SIZE,
        skins: ButtonSkins | None = None,
        font: Font | None = None,
        text_size: int | None = None,
    ) -> None:
        super().__init__(position=position, size=size)
        self._text = str(text)
        self.on_click = on_click
        self._toggle = bool(toggle)
        self._state = ButtonState.NORMAL
        self._skins = skins
        self._font = font
        self._text_size = text_size

    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    # -- properties -----------------------------------------------------------------------

    @property
    def text(self) -> str:
        """The caption."""
        return self._text

    @text.setter
    def text(self, value: str) -> None:
        value = str(value)
        if value != self._text:
            self._text = value
            self.invalidate()

    @property
    def toggle(self) -> bool:
        """Whether activation latches (PRESSED) until `deactivate()`."""
        return self._toggle

    @toggle.setter
    def toggle(self, value: bool) -> None:
        self._toggle = bool(value)

    @property
    def state(self) -> ButtonState:
        """NORMAL, SELECTED or PRESSED."""
        return self._state

    def _set_state(self, state: ButtonState) -> None:
        if state is not self._state:
            self._state = state
            self.invalidate()

    @property
    def skins(self) -> ButtonSkins | None:
        """Per-button skins replacing the theme's, or None to use the theme."""
        return self._skins

    @skins.setter
    def skins(self, value: ButtonSkins | None) -> None:
        if value is not self._skins:
            self._skins = value
            self.invalidate()

    @property
    def font(self) -> Font | None:
        """A font replacing the theme's button font, or None."""
        return self._font

    @font.setter
    def font(self, value: Font | None) -> None:
        if value is not self._font:
            self._font = value
            self.invalidate()

    @property
    def text_size(self) -> int | None:
        """A text size replacing the theme's, or None."""
        return self._text_size

    @text_size.setter
    def text_size(self, value: int | None) -> None:
        if value != self._text_size:
            self._text_size = value
            self.invalidate()

    # -- book behaviour -------------------------------------------------------------------

    def select(self) -> None:
        """Select and show the SELECTED skin."""
        super().select()
        self._set_state(ButtonState.SELECTED)

    def deselect(self) -> None:
        """Deselect and show the NORMAL skin."""
        super().deselect()
        self._set_state(ButtonState.NORMAL)

    def activate(self) -> None:
        """Press: toggle buttons show PRESSED, the callback runs, others deactivate at once."""
        super().activate()
        if self._toggle:
            self._set_state(ButtonState.PRESSED)
        if self.on_click is not None:
            self.on_click()
        if not self._toggle:
            self.deactivate()

    def deactivate(self) -> None:
        """Release; a toggle button goes back to SELECTED or NORMAL."""
        super().deactivate()
        if self._toggle:
            self._set_state(ButtonState.SELECTED if self._is_selected else ButtonState.NORMAL)

    def handle_event(self, event: Event) -> bool:
        """An active toggle button takes clicks: a click on it deactivates it."""
        if not (self._is_active and self._toggle):
            return False
        if isinstance(event, MouseButtonPressed | MouseButtonReleased):
            if event.button != MouseButton.LEFT or not self.contains_point(event.x, event.y):
                return False
            if isinstance(event, MouseButtonReleased):
                self.deactivate()
            return True
        return False

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """Draw the state's skin stretched to the button, and the caption centred on it."""
        style = renderer.theme.style_for(self)
        skins = self._skins or style.skins
        skin = skins.for_state(self._state.value, enabled=self._enabled)
        x, y = self._position
        width, height = self._size
        skin.draw(renderer, (x, y, width, height))
        if not self._text:
            return
        font = self._font or style.font
        size = self._text_size or style.text_size
        text_width, _ = renderer.measure(self._text, font, size)
        metrics = font.metrics(size)
        # Centre the capital letters, not the line box: it looks centred to people.
        baseline = y + (height + metrics.cap_height) / 2.0
        pad = style.padding[0]
        room = width - 2 * pad
        # A caption too long for the padded width starts at the padding and is cut there.
        left = x + (width - text_width) / 2.0 if text_width <= room else x + pad
        clipped = text_width > room
        if clipped:
            renderer.push_clip((x + pad, y, max(0.0, room), height))
        renderer.text(
            self._text,
            (round(left), round(baseline - metrics.ascender)),
            font=font,
            size=size,
            color=skin.text_color,
        )
        if clipped:
            renderer.pop_clip()

    def __repr__(self) -> str:
        return f"<Button {self._text!r} {self._state.name}>"
