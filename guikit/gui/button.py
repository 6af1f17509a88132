"""A clickable, optionally toggling button (the book's GUI::Button)."""

from __future__ import annotations

import enum
from typing import TYPE_CHECKING

from guikit.gui.kit import checked_text_size, settle_look, state_look
from guikit.gui.kit.press import Pressable
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.theme import ButtonStyle

if TYPE_CHECKING:
    from collections.abc import Callable

    from guikit.i18n.message import Msg
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import ButtonSkins, Theme

DEFAULT_BUTTON_SIZE = (200.0, 44.0)


class ButtonState(enum.Enum):
    """Which skin a button shows, exactly as in the book."""

    NORMAL = "normal"
    SELECTED = "selected"
    PRESSED = "pressed"


def _text_size(value: int | None) -> int | None:
    return None if value is None else checked_text_size(value, "text_size")


class Button(Pressable[ButtonStyle]):
    """A selectable button with centred text and a skin per state.

    Behaviour follows the book: `select()` shows SELECTED and `deselect()`
    NORMAL; `activate()` shows PRESSED on a toggle button, then runs
    `on_click`, then a non-toggle button deactivates at once (so it stays
    SELECTED); `deactivate()` on a toggle button returns to SELECTED or NORMAL
    by whether it is selected. While a toggle button is active its container
    hands it every event; a click on it deactivates it again. A caption wider
    than the button less the theme's horizontal padding is cut at the padding.

    The state is derived from the flags (PRESSED while an active toggle, else
    SELECTED while selected, else NORMAL), so no sequence of calls can leave it
    out of step. A hovered button is drawn with the SELECTED skin.

    Args:
        text: the caption, drawn centred.
        on_click: called with no arguments on activation. A bound method is held
            weakly, so a button does not keep the screen that owns it alive.
        toggle: whether activation latches until `deactivate()`.
        position: (x, y) relative to the parent.
        size: (width, height); 200 x 44 when hand-placed, measured from the caption in
            layout containers. A size given here is kept by layouts too.
        skins: per-state skins that replace the theme's for this button.
        font: a font that replaces the theme's button font.
        text_size: a text size in pixels that replaces the theme's.
    """

    family = "value"
    style_section = "button"
    on_click = CallbackSlot()
    text = Observable("", convert=str, layout=True, localized=True,
                      doc="The caption (a str, or a guikit.i18n.Msg).")
    skins: Observable[ButtonSkins | None] = Observable(
        None, identity=True, doc="Per-button skins replacing the theme's, or None (the theme's).")
    font: Observable[Font | None] = Observable(
        None, identity=True, layout=True, doc="A font replacing the theme's button font, or None.")
    text_size = Observable(None, convert=_text_size, layout=True,
                           doc="A text size replacing the theme's, or None.")
    # The values behind the Observables, which the widget reads directly.
    _text: str
    _skins: ButtonSkins | None
    _font: Font | None
    _text_size: int | None

    def __init__(
        self,
        text: str | Msg = "",
        *,
        on_click: Callable[[], object] | None = None,
        toggle: bool = False,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] | None = None,
        skins: ButtonSkins | None = None,
        font: Font | None = None,
        text_size: int | None = None,
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(position=position, size=size, min_size=min_size, max_size=max_size)
        if size is None:
            self._size = DEFAULT_BUTTON_SIZE
        self.text = text
        self.on_click = on_click
        self._toggle = bool(toggle)
        self.skins = skins
        self.font = font
        self.text_size = text_size

    @classmethod
    def example(cls) -> Button:
        """A typical button."""
        return cls("Apply")
    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    # -- properties -----------------------------------------------------------------------

    @property
    def toggle(self) -> bool:
        """Whether activation latches (PRESSED) until `deactivate()`.

        Turning it off while the button is latched releases the button.
        """
        return self._toggle

    @toggle.setter
    def toggle(self, value: bool) -> None:
        value = bool(value)
        if value == self._toggle:
            return
        if not value and self._is_active:
            self.deactivate()
        self._toggle = value
        self.invalidate()

    @property
    def state(self) -> ButtonState:
        """NORMAL, SELECTED or PRESSED (the book's state; hover is not part of it)."""
        if self._is_active and self._toggle:
            return ButtonState.PRESSED
        return ButtonState.SELECTED if self._is_selected else ButtonState.NORMAL

    @property
    def _state(self) -> ButtonState:
        # The skin drawn: the book's state, with a hovered NORMAL button highlighted.
        state = self.state
        if state is ButtonState.NORMAL and self._hovered:
            return ButtonState.SELECTED
        return state

    # -- book behaviour -------------------------------------------------------------------

    @property
    def stays_active(self) -> bool:
        """A toggle button latches (PRESSED) until deactivated."""
        return self._toggle

    def on_tap(self) -> None:
        """Press: toggle buttons show PRESSED while `on_click` runs; others deactivate after
        it (`guikit.gui.kit.Pressable`), also when it raises."""
        callback = self.on_click
        if callback is not None:
            callback()

    def click(self) -> None:
        """A mouse click (press and release over it) activates; on a latched toggle button
        it releases the button instead."""
        if self._is_active and self._toggle:
            self.deactivate()
        else:
            super().click()

    # -- layout ---------------------------------------------------------------------------

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The caption's width and line height in the button's font, plus the padding."""
        style = self.style(theme)
        font = self._font or style.font
        size = self._text_size or style.text_size
        pad_x, pad_y = style.padding
        text_width, _ = font.measure(self._text, size) if self._text else (0.0, 0.0)
        return text_width + 2 * pad_x, font.metrics(size).box_height + 2 * pad_y

    # -- drawing --------------------------------------------------------------------------

    records_by_look = True  # its drawing: the invalidating properties, the theme, the flags

    _look_transition = 0.0  # the style's transition when the kept drawings were made

    def look_reused(self) -> bool:
        """A kept drawing may stand for this look unless a style fade would start."""
        return settle_look(self, self._state.value, self._enabled, self._look_transition)

    def draw(self, renderer: Renderer) -> None:
        """Draw the state's skin stretched to the button, and the caption centred on it."""
        style = renderer.theme.style_for(self)
        skins = self._skins or style.skins
        x, y = self._position
        width, height = self._size
        # A style transition cross-fades the skins and blends the caption's colour.
        look = state_look(self, style, self._state.value, self._enabled)
        # Kept by look (Component.records_by_look) when no fade runs in it; shown again only
        # where no fade would start (`look_reused`). A subclass drawing more may draw what
        # no setter invalidates: it is recorded afresh, as before.
        self._look_keepable = look.previous is None and type(self).draw is Button.draw
        self._look_transition = style.transition
        skin = look.skin(skins)
        skin.draw(renderer, (x, y, width, height))
        text_color = skin.text_color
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
            color=text_color,
        )
        if clipped:
            renderer.pop_clip()

    def __repr__(self) -> str:
        return f"<Button {self._text!r} {self.state.name}>"
