"""The game's HUD: score and orbs (top left), time left and its bar (top right), a hint line.

The HUD is a tree of guikit layout widgets: a root Container the size of the
window holding three anchored Panels (top left, top right, bottom), so the
middle of the view stays free at any size from 320x180 to 4K. Sizes follow the
window's height (designed at 720 px, never below a readable minimum). The hint
line names the keys the player has bound now, or the controller's buttons
when the controller was used last.

The time left is also a ProgressBar under the time (the time turns red for the
last ten seconds).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from typing import Any

import numpy as np

from guikit import Container, HBox, Image, Label, Panel, ProgressBar, i18n
from guikit.gui.panel import PanelStyle
from guikit.i18n import Msg
from guikit.resources import Picture
from guikit.theme import Theme

from . import look
from .hud_captions import HudCaptions
from .hud_marks import Crosshair, OrbPointer
from .key_names import key_name
from .logic import actions, assist, objective

Action = actions.Action
Round, format_time = objective.Round, objective.format_time


def _hud_panel_style(background: Any = None) -> PanelStyle:
    """The theme's panel look, made translucent and borderless so the view shows through."""
    return dataclasses.replace(Theme.default().style(PanelStyle),
                               background=background or PANEL_COLOR, border=None)


PANEL_COLOR = (0.02, 0.03, 0.06, 0.55)
"""The built-in HUD panel colour (a theme's [demo] hud_panel replaces it)."""
ORB_ICON_PIXELS = 64
"""The orb icon is drawn at this size and scaled down to the counter's text height."""
LOW_TIME_COLOR = (1.0, 0.42, 0.30, 1.0)
"""The built-in colour of the last ten seconds (a theme's [demo] low_time replaces it)."""
LOW_TIME = 10.0
"""Seconds left below which the time turns red."""

READOUT_KEY_NAME = "F3"

KEYBOARD = "keyboard"
GAMEPAD = "gamepad"


_SHORT_BUTTONS = {"Left Shoulder": "LB", "Right Shoulder": "RB", "Left Stick": "L3",
                  "Right Stick": "R3"}
"""Button names that are too long for the hint line, by their (English) display name."""


def _button(bindings: Any, action: Action) -> str:
    button_for = getattr(bindings, "button_for", None)
    button = button_for(action) if button_for is not None else None
    if button is None:
        return "?"
    return _SHORT_BUTTONS.get(button.display_name, button.display_name)


def _key(bindings: Any, action: Action) -> str | Msg:
    key = bindings.key_for(action)
    return key_name(key) if key is not None else "?"


def hint_texts(bindings: Any, device: str = KEYBOARD, captured_mouse: bool = False) -> list[str]:
    """The hint line, longest first, then shorter ones for narrow windows, in the current
    language (the game asks again every frame, so a language change shows at once).

    The keys are the ones bound now (or the controller's, when it was used last).
    """
    return [str(hint) for hint in _hint_messages(bindings, device, captured_mouse)]


def _hint_messages(bindings: Any, device: str, captured_mouse: bool) -> list[Msg]:
    if device == GAMEPAD:
        mode = _button(bindings, Action.NEXT_AO_MODE)
        updown = f"{_button(bindings, Action.MOVE_DOWN)}/{_button(bindings, Action.MOVE_UP)}"
        return [Msg("Left stick move   Right stick look   LT/RT or {updown} down/up   "
                    "{mode} AO mode   Start pause", updown=updown, mode=mode),
                Msg("L stick move   R stick look   LT/RT down/up   Start pause"),
                Msg("L stick move  R stick look  Start pause")]
    keys = [_key(bindings, a) for a in (Action.MOVE_FORWARD, Action.MOVE_LEFT,
                                        Action.MOVE_BACK, Action.MOVE_RIGHT)]
    # Single letters read as one word (WASD); a rebound key with a long name needs slashes.
    shown = [str(key) for key in keys]
    move = "".join(shown) if all(len(k) == 1 for k in shown) else "/".join(shown)
    updown = f"{_key(bindings, Action.MOVE_UP)}/{_key(bindings, Action.MOVE_DOWN)}"
    look_hint = Msg("mouse look") if captured_mouse else Msg("drag to look")
    mode, panel = _key(bindings, Action.NEXT_AO_MODE), _key(bindings, Action.TOGGLE_PANEL)
    return [Msg("{move} move   {updown} up/down   {look}   Esc pause   {mode} AO mode   "
                "{panel} tuning   {stats} stats", move=move, updown=updown, look=look_hint,
                mode=mode, panel=panel, stats=READOUT_KEY_NAME),
            Msg("{move} move   {updown} up/down   {look}   Esc pause   {mode} AO mode",
                move=move, updown=updown, look=look_hint, mode=mode),
            Msg("{move} move  {updown} up/down  Esc pause", move=move, updown=updown)]


def hint_text(bindings: Any, device: str = KEYBOARD, captured_mouse: bool = False) -> str:
    """The full hint line in the current language (see `hint_texts`)."""
    return hint_texts(bindings, device, captured_mouse)[0]


ORB_ICON_HALO = (0.35, 0.85, 1.0)
"""The icon's halo without a colour setting: the scene's easy orb, a little deeper."""


def orb_icon(size: int = ORB_ICON_PIXELS,
             halo_colour: tuple[float, float, float] = ORB_ICON_HALO) -> Picture:
    """A glowing orb like the ones in the scene: a bright core fading into a halo of
    `halo_colour` (RGB 0..1: the easy orb's colour, so the counter matches the orbs a
    player collects, in the colour-safe pair too)."""
    centre = (size - 1) / 2.0
    y, x = np.mgrid[0:size, 0:size]
    radius = np.hypot(x - centre, y - centre) / (size / 2.0)
    core = np.clip(1.0 - radius / 0.8, 0.0, 1.0) ** 0.5
    halo = np.clip(1.0 - radius, 0.0, 1.0) ** 2
    rgb = np.stack([c + (1.0 - c) * core for c in halo_colour], axis=-1)
    alpha = np.clip(core * 1.6 + halo * 0.7, 0.0, 1.0)
    pixels = np.concatenate([rgb, alpha[..., None]], axis=-1)
    return Picture(np.round(pixels * 255).astype(np.uint8), name="orb icon")


class GameHud:
    """The widgets of the game's HUD.

    Args:
        context: the demo's context (fonts, bindings).

    Attributes:
        root: the HUD's root container (the window's size).
        score_label, orbs_label, time_label, hint_label, flash_label: its labels.
        time_bar: the ProgressBar under the time.
        readout_origin: where the scene's frame-time readout goes (under the score).
        crosshair: the plus sign at the centre of the view.
        pointer: the arrow toward the nearest orb while it is out of view.
    """

    def __init__(self, context: Any) -> None:
        self.context = context
        bold, regular = look.font(context, bold=True), look.font(context)
        self.score_label = Label("", font=bold)
        self.orbs_label = Label("", font=regular)
        self.time_label = Label("", font=bold)
        self.hint_label = Label("", font=regular)
        self.flash_label = Label("", font=bold)
        """"+100" beside the score for a moment after a pickup ("" when nothing to show)."""
        self.time_bar = ProgressBar(1.0)
        # The HUD keeps its corners in every language: the numbers a player glances at
        # stay where the 3D view's players expect them (its texts are still translated).
        self.root = Container(layout_direction="ltr")
        self.crosshair = self.root.pack(Crosshair())
        self.pointer = self.root.pack(OrbPointer())
        self._top_left = self.root.pack(HBox(anchor="top_left", align="start"))
        self.score_panel = self._top_left.pack(self._panel())
        self.score_panel.pack(self.score_label)
        self._icon_halo_drawn = self._icon_halo()
        self.orb_icon = Image(orb_icon(halo_colour=self._icon_halo_drawn), size=(16, 16))
        self._orbs_row = self.score_panel.pack(HBox(align="center"))
        self._orbs_row.pack(self.orb_icon)
        self._orbs_row.pack(self.orbs_label)
        self._top_left.pack(self.flash_label)
        self.time_panel = self.root.pack(self._panel(anchor="top_right", align="end"))
        self.time_panel.pack(self.time_label)
        self.time_panel.pack(self.time_bar)
        self.hint_panel = self.root.pack(self._panel(anchor="bottom"))
        self.hint_panel.pack(self.hint_label)
        self.captions = HudCaptions(self)
        """Sound cues as text, and the score and time read on request (`states.hud_captions`)."""
        self.readout_origin = (8.0, 8.0)
        self._hints: list[str | Msg] = [""]
        self._laid_out_for: tuple[Any, ...] | None = None
        self._colors: look.DemoStyle = look.builtin_colors()
        self._arrow_side = 40
        self.free_area: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
        """The middle of the view the HUD's panels leave free (Debug View's inset goes in it)."""
        self.arrow_bounds: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
        """Where the arrow may go: the window less its margin (clear of the panels)."""
        self._panel_gap = 2

    @staticmethod
    def _panel(**options: Any) -> Panel:
        return Panel(style=_hud_panel_style(), padding=4, **options)

    @property
    def labels(self) -> list[Label]:
        return [self.score_label, self.orbs_label, self.time_label, self.hint_label,
                self.flash_label]

    @property
    def time_fraction(self) -> float:
        """How full the time bar is (0..1)."""
        return self.time_bar.value

    def _icon_halo(self) -> tuple[float, float, float]:
        """The orb icon's halo: the easy orbs' colour as the settings choose it (the
        standard pair keeps the icon's own deeper cyan)."""
        if not assist.enabled(self.context, "safe_orb_colours"):
            return ORB_ICON_HALO
        return assist.orb_colours(self.context)[0]

    def relayout(self) -> None:
        """Lay the HUD out again at the next `update` (a caption came or went)."""
        self._laid_out_for = None

    def flash(self, text: str) -> None:
        """Show `text` (e.g. "+250") beside the score until `flash("")`."""
        self.flash_label.text = text

    def update(self, game_round: Round, screen: tuple[int, int],
               hint: str | Msg | list[str] | list[Msg]) -> None:
        """Set the texts for `game_round` and lay everything out for `screen`.

        Args:
            game_round: the round shown.
            screen: the window's (width, height).
            hint: the hint line, or several, longest first: the longest that fits is shown.
        """
        hints = [hint] if isinstance(hint, str | Msg) else list(hint)
        low = game_round.time_left <= LOW_TIME
        self.time_bar.value = game_round.time_left / game_round.duration
        colors = look.colors(self.context)
        halo = self._icon_halo()
        key = (tuple(screen), tuple(hints), game_round.score, len(game_round.collected),
               format_time(game_round.time_left), low, self.flash_label.text, id(colors),
               i18n.current_language(), look.user_scales(), halo)
        if key == self._laid_out_for:
            return  # nothing to measure again: the widgets keep their drawings
        self._laid_out_for = key
        if halo != self._icon_halo_drawn:
            self._icon_halo_drawn = halo
            self.orb_icon.image = orb_icon(halo_colour=halo)
        self._hints = hints
        if colors is not self._colors:
            self._paint(colors)
        self.score_label.text = Msg("Score {score}", score=game_round.score)
        self.orbs_label.text = Msg("Orbs {taken} / {total}", taken=len(game_round.collected),
                                   total=len(game_round.orbs))
        self.time_label.text = format_time(game_round.time_left)
        self.time_label.color = colors.low_time if low else colors.hud_text
        self._layout(screen)

    def _paint(self, colors: look.DemoStyle) -> None:
        """The theme's HUD colours on every label and panel."""
        self._colors = colors
        self.score_label.color = colors.hud_text
        self.orbs_label.color = self.flash_label.color = colors.hud_accent
        self.hint_label.color = colors.hud_subtle
        style = _hud_panel_style(colors.hud_panel)
        for panel in (self.score_panel, self.time_panel, self.hint_panel):
            panel.panel_style = style
        self.pointer.tint = colors.pointer

    def aim(self, direction: tuple[float, float] | None,
            avoid: tuple[tuple[float, float, float, float], ...] = ()) -> None:
        """Point the arrow toward an orb out of view (dx, dy from the centre, y down), or
        hide it (None): at the window's edge, clear of the panels (and of `avoid`)."""
        self.pointer.aim(direction, self.arrow_bounds, self._arrow_side,
                         tuple(self._grown(rect) for rect in (*self.rects, *avoid)))

    def _layout(self, screen: tuple[int, int]) -> None:
        width, height = screen
        margin = max(4, look.scaled(12, height))
        pad = max(3, look.scaled(8, height))
        big = max(10, look.text_size(26, height))
        self.score_panel.padding = self.time_panel.padding = pad
        self.hint_panel.padding = (pad, max(1, pad // 2))  # one thin line along the bottom
        self.score_label.text_size = self.time_label.text_size = big
        self.flash_label.text_size = big
        self.orbs_label.text_size = max(9, look.text_size(17, height))
        icon = self.orbs_label.text_size * 1.1
        self.orb_icon.size = (icon, icon)
        self._orbs_row.spacing = max(2, pad // 2)
        self._top_left.spacing = pad
        self._top_left.anchor_offset = (margin, margin)
        self.time_panel.anchor_offset = (-margin, margin)
        self.time_panel.spacing = max(2, pad // 2)
        self.time_bar.size = (max(self.time_label.size[0], look.scaled(160, height)),
                              max(3, look.scaled(8, height)))
        # Half the margin along the bottom, but never nearer than a small UI scale
        # would put it: the window's edge cuts a panel hugging it at any scale.
        self.hint_panel.anchor_offset = (0, -max(margin // 2, look.edge_gap(height)))
        self._fit_hint(width - 2 * (margin + pad), max(8, look.text_size(15, height)))
        self.captions.fit(height, margin, pad, self._colors)
        colors = self._colors
        self.crosshair.fit(max(9, look.scaled(22, height)), max(1, look.scaled(2, height)),
                           colors.crosshair, colors.crosshair_outline)
        self._arrow_side = max(12, look.scaled(40, height))
        self.root.window_size = screen
        self.root.layout()
        self._fit_top_row(width, margin, pad, look.scaled(160, height))
        x, y = self.score_panel.absolute_position
        self.readout_origin = (x, y + self.score_panel.size[1] + pad)
        top = max(py + ph for _, py, _, ph in self.rects[:2]) + margin
        bottom = self.hint_panel.absolute_position[1] - margin
        self.free_area = (float(margin), float(top), float(width - 2 * margin),
                          float(max(0, bottom - top)))
        gap = max(2, margin // 2)  # the arrow keeps clear of the panels by this much
        self.arrow_bounds = (float(margin), float(margin), float(width - 2 * margin),
                             float(height - 2 * margin))
        self._panel_gap = gap

    def _fit_top_row(self, width: int, margin: int, pad: int, bar_width: int) -> None:
        """The score (with its "+250") and the time side by side within a narrow window
        (a portrait one): the time bar gives up its length first, down to its label's
        width, then their texts a pixel at a time (down to `look.MIN_TEXT_SIZE`), as
        `look.fit_width` shrinks a label."""
        big = [self.score_label, self.time_label, self.flash_label]
        while True:
            left = self._top_left.size[0]
            time_room = width - 2 * margin - left - pad - 2 * self.time_panel.padding[0]
            bar = max(self.time_label.size[0], min(bar_width, time_room))
            self.time_bar.size = (bar, self.time_bar.size[1])
            self.root.layout()
            if left + pad + self.time_panel.size[0] <= width - 2 * margin:
                return
            shrinkable = [label for label in (*big, self.orbs_label)
                          if label.text_size > look.MIN_TEXT_SIZE]
            if not shrinkable:
                return
            for label in shrinkable:
                label.text_size -= 1
            icon = self.orbs_label.text_size * 1.1
            self.orb_icon.size = (icon, icon)

    def _fit_hint(self, room: float, size: int) -> None:
        """The longest hint that fits `room` at `size` px, shrinking (to 8 px) only the last."""
        label = self.hint_label
        label.text_size = size
        for text in self._hints:
            label.text = text
            if label.size[0] <= room:
                return
        while label.text_size > 8 and label.size[0] > room:
            label.text_size -= 1

    @property
    def rects(self) -> list[tuple[float, float, float, float]]:
        """The HUD's panels (x, y, width, height), for tests and layout checks."""
        return [(*panel.absolute_position, *panel.size)
                for panel in (self.score_panel, self.time_panel, self.hint_panel)]

    def _grown(self, rect: tuple[float, float, float, float]) -> tuple[float, float, float,
                                                                         float]:
        gap = self._panel_gap
        return rect[0] - gap, rect[1] - gap, rect[2] + 2 * gap, rect[3] + 2 * gap

    def draw(self, renderer: Any) -> None:
        """Queue the panels, the time bar and the labels."""
        self.root.draw(renderer)


def overlaps(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    """True when two (x, y, width, height) rectangles share any area."""
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def covered_fraction(rects: Iterable[tuple[float, float, float, float]],
                     screen: tuple[int, int]) -> float:
    """The share of the screen the rectangles cover (overlaps counted twice)."""
    total = sum(w * h for _, _, w, h in rects)
    return total / float(screen[0] * screen[1])


__all__ = ["GAMEPAD", "KEYBOARD", "GameHud", "covered_fraction", "hint_text",
           "hint_texts", "overlaps"]
