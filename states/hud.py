"""The game's HUD: score and orbs (top left), time left and its bar (top right), a hint line.

Everything is placed in the corners and along the bottom edge, scaled with the
window's height (designed at 720 px, never below a readable minimum), so the
middle of the view stays free at any size from 320x180 to 4K. The hint line
names the keys the player has bound now, or the controller's buttons when the
controller was used last.

The placement is a small anchored layout (`anchored`) until guikit's layout
containers replace it; the time bar becomes a ProgressBar then.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from guikit.gui.label import Label

from . import look
from .actions import Action
from .objective import Round, format_time

PANEL_COLOR = (0.02, 0.03, 0.06, 0.55)
BAR_BACK = (1.0, 1.0, 1.0, 0.18)
BAR_FILL = (0.35, 0.85, 1.0, 0.95)
BAR_LOW = (1.0, 0.42, 0.30, 0.95)
LOW_TIME = 10.0
"""Seconds left below which the time turns red."""

READOUT_KEY_NAME = "F3"

KEYBOARD = "keyboard"
GAMEPAD = "gamepad"


def anchored(size: tuple[float, float], screen: tuple[int, int], anchor: str,
             margin: float) -> tuple[float, float]:
    """The top-left corner that puts a box of `size` at `anchor` of the screen.

    Args:
        size: the box's (width, height).
        screen: the screen's (width, height).
        anchor: "top-left", "top-right", "bottom-left", "bottom-right" or "bottom".
        margin: the gap to the screen's edges.

    Raises:
        ValueError: for an unknown anchor.
    """
    width, height = size
    screen_width, screen_height = screen
    vertical, _, horizontal = anchor.partition("-")
    if vertical not in ("top", "bottom") or horizontal not in ("left", "right", ""):
        raise ValueError(f"unknown anchor {anchor!r}")
    y = margin if vertical == "top" else screen_height - margin - height
    if horizontal == "left":
        x = margin
    elif horizontal == "right":
        x = screen_width - margin - width
    else:
        x = (screen_width - width) / 2
    return round(x), round(y)


_SHORT_BUTTONS = {"Left Shoulder": "LB", "Right Shoulder": "RB", "Left Stick": "L3",
                  "Right Stick": "R3"}


def _button(bindings: Any, action: Action) -> str:
    button_for = getattr(bindings, "button_for", None)
    button = button_for(action) if button_for is not None else None
    if button is None:
        return "?"
    return _SHORT_BUTTONS.get(button.display_name, button.display_name)


def _key(bindings: Any, action: Action) -> str:
    key = bindings.key_for(action)
    return key.display_name if key is not None else "?"


def hint_texts(bindings: Any, device: str = KEYBOARD, captured_mouse: bool = False) -> list[str]:
    """The hint line, longest first, then shorter ones for narrow windows.

    The keys are the ones bound now (or the controller's, when it was used last).
    """
    if device == GAMEPAD:
        mode = _button(bindings, Action.NEXT_AO_MODE)
        updown = f"{_button(bindings, Action.MOVE_DOWN)}/{_button(bindings, Action.MOVE_UP)}"
        return [f"Left stick move   Right stick look   LT/RT or {updown} down/up   "
                f"{mode} AO mode   Start pause",
                "L stick move   R stick look   LT/RT down/up   Start pause",
                "L stick move  R stick look  Start pause"]
    keys = [_key(bindings, a) for a in (Action.MOVE_FORWARD, Action.MOVE_LEFT,
                                        Action.MOVE_BACK, Action.MOVE_RIGHT)]
    # Single letters read as one word (WASD); a rebound key with a long name needs slashes.
    move = "".join(keys) if all(len(k) == 1 for k in keys) else "/".join(keys)
    updown = f"{_key(bindings, Action.MOVE_UP)}/{_key(bindings, Action.MOVE_DOWN)}"
    look_hint = "mouse look" if captured_mouse else "drag to look"
    mode, panel = _key(bindings, Action.NEXT_AO_MODE), _key(bindings, Action.TOGGLE_PANEL)
    return [f"{move} move   {updown} up/down   {look_hint}   Esc pause   {mode} AO mode   "
            f"{panel} tuning   {READOUT_KEY_NAME} stats",
            f"{move} move   {updown} up/down   {look_hint}   Esc pause   {mode} AO mode",
            f"{move} move  {updown} up/down  Esc pause"]


def hint_text(bindings: Any, device: str = KEYBOARD, captured_mouse: bool = False) -> str:
    """The full hint line (see `hint_texts`)."""
    return hint_texts(bindings, device, captured_mouse)[0]


class GameHud:
    """The labels and panels of the game's HUD.

    Args:
        context: the demo's context (fonts, bindings).

    Attributes:
        score_label, orbs_label, time_label, hint_label: the HUD's labels.
        time_fraction: how full the time bar is (0..1).
        readout_origin: where the scene's frame-time readout goes (under the score).
    """

    def __init__(self, context: Any) -> None:
        self.context = context
        bold, regular = look.font(context, bold=True), look.font(context)
        self.score_label = Label("", font=bold, color=look.TITLE_COLOR)
        self.orbs_label = Label("", font=regular, color=look.ACCENT_COLOR)
        self.time_label = Label("", font=bold, color=look.TITLE_COLOR)
        self.hint_label = Label("", font=regular, color=look.SUBTLE_COLOR)
        self.flash_label = Label("", font=bold, color=look.ACCENT_COLOR)
        """"+100" beside the score for a moment after a pickup ("" when nothing to show)."""
        self.time_fraction = 1.0
        self.low_time = False
        self.readout_origin = (8, 8)
        self._hints: list[str] = [""]
        self._laid_out_for: tuple[Any, ...] | None = None
        self._panels: list[tuple[tuple[float, float, float, float], Any]] = []
        self._bar: tuple[float, float, float, float] = (0, 0, 0, 0)

    @property
    def labels(self) -> list[Label]:
        return [self.score_label, self.orbs_label, self.time_label, self.hint_label,
                self.flash_label]

    def flash(self, text: str) -> None:
        """Show `text` (e.g. "+250") beside the score until `flash("")`."""
        self.flash_label.text = text

    def update(self, game_round: Round, screen: tuple[int, int],
               hint: str | list[str]) -> None:
        """Set the texts for `game_round` and lay everything out for `screen`.

        Args:
            game_round: the round shown.
            screen: the window's (width, height).
            hint: the hint line, or several, longest first: the longest that fits is shown.
        """
        hints = [hint] if isinstance(hint, str) else list(hint)
        score = f"Score {game_round.score}"
        orbs = f"Orbs {len(game_round.collected)} / {len(game_round.orbs)}"
        time_text = format_time(game_round.time_left)
        self.low_time = game_round.time_left <= LOW_TIME
        self.time_fraction = max(0.0, min(1.0, game_round.time_left / game_round.duration))
        key = (tuple(screen), tuple(hints), score, orbs, time_text, self.low_time,
               self.flash_label.text)
        if key == self._laid_out_for:
            return  # nothing to measure again: the labels keep their drawings
        self._laid_out_for = key
        self._hints = hints
        self.score_label.text, self.orbs_label.text, self.time_label.text = score, orbs, time_text
        self.time_label.color = BAR_LOW if self.low_time else look.TITLE_COLOR
        self._layout(screen)

    def _layout(self, screen: tuple[int, int]) -> None:
        width, height = screen
        margin = max(4, look.scaled(12, height))
        pad = max(3, look.scaled(8, height))
        big = max(10, look.scaled(26, height))
        small = max(9, look.scaled(17, height))
        self.score_label.text_size = self.time_label.text_size = big
        self.orbs_label.text_size = small
        self._fit_hint(width - 2 * (margin + pad), max(8, look.scaled(15, height)))

        score_w = max(self.score_label.size[0], self.orbs_label.size[0])
        score_h = self.score_label.size[1] + self.orbs_label.size[1]
        left_box = (score_w + 2 * pad, score_h + 2 * pad)
        lx, ly = anchored(left_box, screen, "top-left", margin)
        self.score_label.position = (lx + pad, ly + pad)
        self.orbs_label.position = (lx + pad, ly + pad + self.score_label.size[1])
        self.flash_label.text_size = big
        self.flash_label.position = (lx + left_box[0] + pad, ly + pad)

        bar_w = max(self.time_label.size[0], look.scaled(160, height))
        bar_h = max(3, look.scaled(8, height))
        right_box = (bar_w + 2 * pad, self.time_label.size[1] + bar_h + 2 * pad + pad // 2)
        rx, ry = anchored(right_box, screen, "top-right", margin)
        self.time_label.position = (rx + right_box[0] - pad - self.time_label.size[0], ry + pad)
        self._bar = (rx + pad, ry + pad + self.time_label.size[1] + pad // 2, bar_w, bar_h)

        hint_box = (self.hint_label.size[0] + 2 * pad, self.hint_label.size[1] + pad)
        hx, hy = anchored(hint_box, screen, "bottom", margin // 2)
        self.hint_label.position = (hx + pad, hy + pad // 2)

        self._panels = [((lx, ly, *left_box), PANEL_COLOR), ((rx, ry, *right_box), PANEL_COLOR),
                        ((hx, hy, *hint_box), PANEL_COLOR)]
        self.readout_origin = (lx, ly + left_box[1] + pad)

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
        return [rect for rect, _ in self._panels]

    def draw(self, renderer: Any) -> None:
        """Queue the panels, the time bar and the labels."""
        for rect, color in self._panels:
            renderer.fill_rect(rect, color)
        x, y, w, h = self._bar
        renderer.fill_rect((x, y, w, h), BAR_BACK)
        if self.time_fraction > 0:
            renderer.fill_rect((x, y, max(1.0, w * self.time_fraction), h),
                               BAR_LOW if self.low_time else BAR_FILL)
        for label in self.labels:
            label.draw(renderer)


def overlaps(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    """True when two (x, y, width, height) rectangles share any area."""
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def covered_fraction(rects: Iterable[tuple[float, float, float, float]],
                     screen: tuple[int, int]) -> float:
    """The share of the screen the rectangles cover (overlaps counted twice)."""
    total = sum(w * h for _, _, w, h in rects)
    return total / float(screen[0] * screen[1])


__all__ = ["GAMEPAD", "KEYBOARD", "GameHud", "anchored", "covered_fraction", "hint_text",
           "hint_texts", "overlaps"]
