"""A check box with a caption: Return, Space, A or a click toggles it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from guikit.gui._glyphs import check_mark
from guikit.gui.kit import (
    Pressable,
    checked_bool,
    checked_str,
    draw_caption,
    skin_state,
    state_look,
)
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.text.font import Font
from guikit.theme import Color, Skins, Style, fields

if TYPE_CHECKING:
    from collections.abc import Callable

    from guikit.i18n.message import Msg
    from guikit.render.base import Renderer
    from guikit.theme import Theme


def _text(value: object) -> str:
    return checked_str(value, "a check box's text")


def _checked(value: object) -> bool:
    return checked_bool(value, "checked")


@dataclass(frozen=True, eq=False)
class CheckboxStyle(Style):
    """How check boxes look: a box in the button's state skins, a tick, the caption.

    The box's skins ([checkbox.normal], [checkbox.selected] for focused or hovered,
    [checkbox.pressed] while the mouse holds it, optional [checkbox.disabled]) fall
    back to the button's; the tick is drawn in the skin's text colour.
    """

    section = "checkbox"
    fallback = ("button",)

    font: Font = fields.font()
    text_size: int = fields.text_size()
    text: Color = fields.color("@text")
    text_selected: Color = fields.color("@text_bright")
    text_disabled: Color = fields.color("@text_disabled")
    box_size: int = fields.pixels(24, 8, 128)
    spacing: int = fields.pixels(12, 0, 128)
    padding: tuple[int, int] = fields.padding((0, 4))
    skins: Skins = fields.skins(("normal", "selected", "pressed"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""


class Checkbox(Pressable[CheckboxStyle]):
    """A box that is checked or not, with a caption to its right.

    Return, Space, the gamepad's A or a click (press and release over it) toggles
    `checked` and calls `on_change(checked)`; setting `checked` to what it already is
    calls nothing.

    Args:
        text: the caption ("" for a bare box).
        checked: the start state.
        on_change: called with the new state after every change (held weakly when a
            bound method).
        size: (width, height); None measures the box and caption.
        enabled: a disabled check box is dimmed and ignores input.
        tooltip: text the `TooltipLayer` shows over it.

    Raises:
        TypeError: when `checked` is not a bool or `text` not a str.
    """

    family = "value"
    style_section = "checkbox"
    redraw_on_arm = True  # the box shows its pressed skin while the mouse holds it
    on_change = CallbackSlot()
    checked = Observable(False, convert=_checked, notify="_checked_changed",
                         doc="Whether the box is ticked.")
    text = Observable("", convert=_text, layout=True, localized=True,
                      doc="The caption (a str, or a guikit.i18n.Msg).")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    # The values behind the Observables, which the widget reads directly.
    _checked: bool
    _text: str
    _tooltip: str

    def __init__(
        self,
        text: str | Msg = "",
        checked: bool = False,
        *,
        on_change: Callable[[bool], object] | None = None,
        size: tuple[float, float] | None = None,
        enabled: bool = True,
        tooltip: str | Msg = "",
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self.text = text
        self.checked = checked
        self.tooltip = tooltip
        self.on_change = on_change

    @classmethod
    def example(cls) -> Checkbox:
        """A typical check box."""
        return cls("Vertical sync", True)
    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    def toggle(self) -> None:
        """Flip `checked` (calls `on_change`)."""
        self.checked = not self._checked

    def _checked_changed(self, value: bool) -> None:
        callback = self.on_change
        if callback is not None:
            callback(value)

    def on_tap(self) -> None:
        """A tap (a click on the box or caption, Return, Space, A) toggles it."""
        self.toggle()

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The box, the spacing and the caption side by side, plus the padding."""
        style = theme.style_for(self, CheckboxStyle)
        pad_x, pad_y = style.padding
        width = float(style.box_size)
        height = float(style.box_size)
        if self._text:
            text_width, _ = style.font.measure(self._text, style.text_size)
            width += style.spacing + text_width
            height = max(height, style.font.metrics(style.text_size).box_height)
        return width + 2 * pad_x, height + 2 * pad_y

    def draw(self, renderer: Renderer) -> None:
        """The box in its state's skin, the tick when checked, the caption beside it."""
        style = renderer.theme.style_for(self, CheckboxStyle)
        x, y = self._position
        width, height = self._size
        box = style.box_size
        rtl = self.is_layout_rtl  # the box on the right, the caption on its left
        left = x + width - style.padding[0] - box if rtl else x + style.padding[0]
        top = round(y + (height - box) / 2.0)
        look = state_look(self, style, skin_state(self, pressed=self._armed), self._enabled)
        look.skin(style.skins).draw(renderer, (left, top, box, box))
        if self._checked:
            inset = max(2, box // 8)
            mark = box - 2 * inset
            for state, enabled in look.passes(renderer):  # a tick image per colour, faded
                tick = style.skins.for_state(state, enabled=enabled).text_color
                renderer.image(check_mark(mark, tick), (left + inset, top + inset, mark, mark))
        if not self._text:
            return
        color = look.color(style.text, style.text_selected, style.text_disabled)
        text_x = left + box + style.spacing
        if rtl:
            text_x = left - style.spacing - style.font.measure(self._text, style.text_size)[0]
        draw_caption(renderer, self._text, text_x, (top, box), style.font, style.text_size, color)

    def __repr__(self) -> str:
        return f"<Checkbox {self._text!r} {'checked' if self._checked else 'unchecked'}>"


__all__ = ["Checkbox", "CheckboxStyle"]
