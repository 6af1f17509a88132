"""A toggle switch: a rounded track with a knob that slides to "on", and a caption.

Written from the public widget kit alone (docs/widgets.md, "Writing a widget", builds it
step by step): `Pressable` gives the taps, `draw_box` the track, `skin_state` the
knob's skin, and palette roles the colours, so it matches both bundled themes with
no section in either file.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from guikit.gui.kit import (
    Pressable,
    checked_bool,
    checked_str,
    draw_box,
    draw_caption,
    skin_state,
    state_look,
)
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.text.font import Font
from guikit.theme import Color, Skins, Style, fields

if TYPE_CHECKING:
    from guikit.i18n.message import Msg
    from guikit.render.base import Renderer
    from guikit.theme import Theme


def _on(value: object) -> bool:
    return checked_bool(value, "a toggle switch's `on`")


def _caption(value: object) -> str:
    return checked_str(value, "a toggle switch's text")


@dataclass(frozen=True, eq=False)
class ToggleSwitchStyle(Style):
    """How toggle switches look: a track (the accent when on), a knob, the caption.

    The knob wears the button's skins ([toggle_switch.normal], .pressed while the mouse
    holds it, optional .disabled, each falling back to [button.*]), so it matches the
    buttons beside it; focus and hover ring the track in `focus_ring` (the selected
    skin is drawn only when focus_ring is none). Colours default to the palette.
    """

    section = "toggle_switch"
    fallback = ("button",)

    caption_font: Font = fields.font()
    caption_size: int = fields.text_size()
    text: Color = fields.color("@text")
    text_selected: Color = fields.color("@text_bright")
    text_disabled: Color = fields.color("@text_disabled")
    track_off: Color = fields.color("@field")
    track_on: Color = fields.color("@accent")
    track_disabled: Color = fields.color("@disabled")
    track_border: Color | None = fields.color("@field_border")
    focus_ring: Color | None = fields.color("@accent")
    focus_ring_width: int = fields.pixels(2, 1, 16)
    focus_gap: int = fields.pixels(2, 0, 16)
    track_width: int = fields.pixels(46, 16, 512)
    track_height: int = fields.pixels(24, 8, 256)
    knob_inset: int = fields.pixels(3, 0, 64)
    gap: int = fields.pixels(12, 0, 256)
    inset: tuple[int, int] = fields.padding((0, 4))
    skins: Skins = fields.skins(("normal", "selected", "pressed"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""


class ToggleSwitch(Pressable[ToggleSwitchStyle]):
    """On or off, flipped by a tap: a click, Return, Space or the gamepad's A.

    Args:
        text: the caption, right of the switch ("" for none).
        on: the start state.
        on_change: called with the new state after every change (a bound method is
            held weakly); setting `on` to what it is calls nothing.
        size: (width, height); None measures the switch and its caption.
        enabled: a disabled switch is dimmed and ignores input.
        tooltip: text a TooltipLayer shows over it.

    Raises:
        TypeError: when `on` is not a bool or `text` not a str.
    """

    style_section = "toggle_switch"
    family = "value"
    redraw_on_arm = True  # the knob shows its pressed skin while the mouse holds it
    on_change = CallbackSlot()
    on = Observable(False, convert=_on, notify="_on_changed", doc="Whether it is on.")
    text = Observable("", convert=_caption, layout=True, localized=True,
                      doc="The caption (a str, or a guikit.i18n.Msg).")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    # The values behind the Observables, which the widget reads directly.
    _on: bool
    _text: str
    _tooltip: str

    def __init__(self, text: str | Msg = "", on: bool = False, *,
                 on_change: Callable[[bool], object] | None = None,
                 size: tuple[float, float] | None = None, enabled: bool = True,
                 tooltip: str | Msg = "", min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self.text = text
        self.on = on
        self.tooltip = tooltip
        self.on_change = on_change

    @classmethod
    def example(cls) -> ToggleSwitch:
        """A typical switch, for galleries and tests."""
        return cls("Fullscreen", True)

    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    def toggle(self) -> None:
        """Flip `on` (calls `on_change`)."""
        self.on = not self._on

    def on_tap(self) -> None:
        """A tap flips it."""
        self.toggle()

    def _on_changed(self, value: bool) -> None:
        callback = self.on_change
        if callback is not None:
            callback(value)

    # -- layout and drawing ---------------------------------------------------------------

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The track, the gap and the caption side by side, plus the inset."""
        style = theme.style_for(self, ToggleSwitchStyle)
        ring = style.focus_gap + style.focus_ring_width
        inset_x, inset_y = style.inset[0] + ring, style.inset[1]
        width, height = float(style.track_width), float(style.track_height) + 2 * ring
        if self._text:
            text_width, _ = style.caption_font.measure(self._text, style.caption_size)
            width += style.gap + text_width
            height = max(height, style.caption_font.metrics(style.caption_size).box_height)
        return width + 2 * inset_x, height + 2 * inset_y

    def draw(self, renderer: Renderer) -> None:
        """The track in its state's colour, the knob at its end, the caption beside it."""
        style = renderer.theme.style_for(self, ToggleSwitchStyle)
        x, y = self._position
        height = self._size[1]
        track_w, track_h = style.track_width, style.track_height
        left = x + style.inset[0] + style.focus_gap + style.focus_ring_width
        rtl = self.is_layout_rtl  # the track on the right, the caption on its left
        if rtl:
            left = x + self._size[0] - (left - x) - track_w
        top = round(y + (height - track_h) / 2.0)
        state = skin_state(self, pressed=self.armed)
        look = state_look(self, style, state, self._enabled)  # eased by style.transition
        for _state, enabled in look.passes(renderer):
            if not enabled:
                track = style.track_disabled
            else:
                track = style.track_on if self._on else style.track_off
            draw_box(renderer, (left, top, track_w, track_h), track,
                     border=None if self._on else style.track_border, border_width=1,
                     radius=track_h // 2)
        ring = look.share("selected")
        if ring and style.focus_ring is not None:
            # Focus (or hover) rings the track: a knob in the selected skin would melt into
            # a track in the same accent.
            gap, width = style.focus_gap, style.focus_ring_width
            grow = gap + width
            with renderer.effect(opacity=ring):
                draw_box(renderer, (left - grow, top - grow, track_w + 2 * grow,
                                    track_h + 2 * grow), (0.0, 0.0, 0.0, 0.0),
                         border=style.focus_ring, border_width=width, radius=track_h // 2 + grow)
        knob = max(1, track_h - 2 * style.knob_inset)
        knob_x = left + (track_w - knob - style.knob_inset if self._on else style.knob_inset)
        for state, enabled in look.passes(renderer):
            skin = style.skins.for_state("normal" if state == "selected" else state,
                                         enabled=enabled)
            skin.draw(renderer, (round(knob_x), top + style.knob_inset, knob, knob))
        if not self._text:
            return
        color = look.color(style.text, style.text_selected, style.text_disabled)
        text_x = left + track_w + style.gap
        if rtl:
            caption_width = style.caption_font.measure(self._text, style.caption_size)[0]
            text_x = left - style.gap - caption_width
        draw_caption(renderer, self._text, text_x, (top, track_h), style.caption_font,
                     style.caption_size, color)

    def __repr__(self) -> str:
        return f"<ToggleSwitch {self._text!r} {'on' if self._on else 'off'}>"


__all__ = ["ToggleSwitch", "ToggleSwitchStyle"]
