"""The Accessibility tab of Settings: scale, text size, contrast, motion, input and captions.

Every row writes through `settings_apply.change` as the other tabs do, so a
setting applies the moment it changes and is saved with the others. What each
setting does in the game is `demo.game.assist`'s; docs/accessibility.md says it
for players.
"""

from __future__ import annotations

from typing import Any

from guikit import Checkbox, Slider
from guikit.i18n import N_

from .settings_pages import TOOLTIPS, SettingsPage

ACCESSIBILITY_TOOLTIPS = {
    "ui_scale": N_("How big every screen's widgets and text are, 75% to 200%"),
    "text_scale": N_("How big the text is, apart from the widgets"),
    "high_contrast": N_("White and yellow on black: every text at 7:1 contrast or more"),
    "reduce_motion": N_("Screens change at once, and nothing slides, fades, bobs or shakes"),
    "hold_to_toggle": N_("Press a movement key once to keep moving; press it again to stop"),
    "captions": N_("Show a caption for each sound: [orb collected], [10 seconds left]"),
    "safe_orb_colours": N_("Blue and amber orbs, told apart with any colour vision"),
    "screen_reader": N_("Focus on each screen's first control; in the game R reads the score"),
}
"""What hovering each of the tab's controls explains."""
TOOLTIPS.update(ACCESSIBILITY_TOOLTIPS)


def percent(value: float) -> str:
    """0.75 as "75%"."""
    return f"{round(value * 100)}%"


class AccessibilityPage(SettingsPage):
    """UI scale, text size, high contrast, reduce motion, hold-to-toggle, captions,
    colour-blind-safe orbs and the screen-reader mode.

    The two sliders move in steps of 5%; each step lays the screen out again at once
    (a DemoScreen lays out again when the scales change), so the player sees the size chosen.
    """

    def _build(self) -> None:
        self._slider("ui_scale", N_("UI scale"), 0.75, 2.0, 0.05, percent)
        self._slider("text_scale", N_("Text size"), 0.75, 2.0, 0.05, percent)
        self._checkbox("high_contrast", N_("High contrast"))
        self._checkbox("reduce_motion", N_("Reduce motion"))
        self._checkbox("hold_to_toggle", N_("Hold to toggle"))
        self._checkbox("captions", N_("Sound captions"))
        self._checkbox("safe_orb_colours", N_("Colour-blind-safe orbs"))
        self._checkbox("screen_reader", N_("Screen reader mode"))

    @property
    def scale(self) -> Slider:
        """The UI scale slider."""
        return self.controls["ui_scale"]  # type: ignore[return-value]

    @property
    def text_size(self) -> Slider:
        """The text size slider."""
        return self.controls["text_scale"]  # type: ignore[return-value]

    def checkbox(self, name: str) -> Checkbox:
        """The check box of setting `name`."""
        return self.controls[name]  # type: ignore[return-value]

    def _change(self, name: str, value: Any) -> None:
        if name in ("ui_scale", "text_scale"):
            value = round(float(value), 2)  # 1.1500000000000001 is no setting to save
        super()._change(name, value)


__all__ = ["ACCESSIBILITY_TOOLTIPS", "AccessibilityPage", "percent"]
