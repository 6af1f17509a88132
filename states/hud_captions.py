"""The HUD's captions: sound cues as text, and the score and time read on request.

With the Sound captions setting, each sound cue the game plays shows its caption
("[orb collected]", "[10 seconds left]", `demo.game.assist.CAPTIONS`) in a panel
above the hint line for `CAPTION_SECONDS`; a newer cue replaces it. In
screen-reader mode, `READ_KEY` (R, or the right stick's click) reads the score, the
orbs and the time: the line is spoken through the accessibility bridge (a live
label a screen reader announces) and shown in the same panel.
"""

from __future__ import annotations

import dataclasses
import weakref
from typing import Any

from guikit import Label, Panel
from guikit.events import ControllerButton, Key
from guikit.i18n import ntr

from . import look
from .logic import assist, objective

READ_KEY = Key.R
"""Reads the score and the time in screen-reader mode."""
READ_BUTTON = ControllerButton.RIGHT_STICK
"""... and on a gamepad."""


def status_line(game_round: Any) -> str:
    """What the HUD says of `game_round`: "Score 300, orbs 3 of 11, 1:12 left"."""
    return ntr("Score {score}, orb {got} of {n}, {time} left",
               "Score {score}, orbs {got} of {n}, {time} left", len(game_round.orbs),
               score=game_round.score, got=len(game_round.collected),
               time=objective.format_time(game_round.time_left))


class HudCaptions:
    """The caption panel of a GameHud (bottom centre, above the hint line).

    Attributes:
        label: the caption shown ("" when none).
        panel: its panel, hidden while there is no caption.
        spoken: the last line read on request (the tests read it).
    """

    def __init__(self, hud: Any) -> None:
        # Weakly: the HUD owns this panel, and a reference back would make a cycle that
        # keeps a dropped HUD (and its live, relocalized labels) alive until a gc pass.
        self._hud_ref = weakref.ref(hud)
        self.label = Label("", font=look.font(hud.context, bold=True))
        self.panel = hud.root.pack(Panel(style=hud.score_panel.panel_style, padding=4,
                                         anchor="bottom"))
        self.panel.pack(self.label)
        self.panel.visible = False
        self._left = 0.0
        self.spoken = ""

    @property
    def _hud(self) -> Any:
        return self._hud_ref()

    @property
    def text(self) -> str:
        """The caption shown now ("" when none)."""
        return self.label.text if self.panel.visible else ""

    def cue(self, name: str, **detail: Any) -> None:
        """Sound cue `name` was played: caption it, when the setting is on."""
        if assist.enabled(self._hud.context, "captions"):
            self.show(assist.caption_for(name, **detail))

    def show(self, text: str) -> None:
        """Show `text` for `assist.CAPTION_SECONDS` (replacing what is shown)."""
        if not text:
            return
        self.label.text = text
        self.panel.visible = True
        self._left = assist.CAPTION_SECONDS
        self._hud.relayout()

    def read(self, game_round: Any) -> str:
        """Read the score and the time aloud (and show them); returns the line."""
        line = status_line(game_round)
        self.spoken = line
        assist.announce(self._hud.context, line)
        self.show(line)
        return line

    def update(self, dt: float) -> None:
        """Let the caption time out."""
        if self.panel.visible:
            self._left -= dt
            if self._left <= 0.0:
                self.panel.visible = False
                self._hud.relayout()

    def fit(self, height: int, margin: int, pad: int, colors: Any) -> None:
        """Sizes for a window `height` pixels high, just above the hint panel."""
        self.label.text_size = look.text_size(17, height)
        self.label.color = colors.hud_text
        self.panel.panel_style = dataclasses.replace(self._hud.score_panel.panel_style)
        self.panel.padding = (pad, max(1, pad // 2))
        hint = self._hud.hint_panel
        hint_gap = -hint.anchor_offset[1]  # the hint line's own gap from the bottom edge
        self.panel.anchor_offset = (0, -(hint_gap + hint.preferred_size[1] + margin // 2))


__all__ = ["READ_BUTTON", "READ_KEY", "HudCaptions", "status_line"]
