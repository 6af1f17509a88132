"""Every bundled theme's text reads at WCAG 2.2 AA (4.5:1) in every state that carries text.

Two checks, both over every theme `Theme.builtin_names()` lists (default, light,
high_contrast, and any added later):

- the skins as guikit builds them (palette fallbacks included, such as a tab state a
  theme leaves out): each state's caption colour against every row of its face's fill
  (a gradient's lightest and darkest rows alike);
- the theme file's other text pairs (`guikit.accessibility.theme_contrast.TEXT_ON`:
  placeholders, list rows, tooltips, the demo's menu text).

Disabled states are exempt: WCAG 1.4.3 makes no demand of the text of an inactive
control, and a disabled control reads dimmer on purpose.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import guikit
from guikit.accessibility.colour import AA_TEXT, contrast_ratio
from guikit.accessibility.theme_contrast import SCENE, contrast_report, failures
from guikit.theme import Skin, Theme
from guikit.theme.skins import DISABLED

THEMES = Path(guikit.__file__).parent / "data" / "themes"
TEXT_SKINS = {"button": "button", "dropdown": "dropdown", "selector": "selector",
              "tabs": "tabs", "text_input": "text_input", "text_area": "text_area"}
"""The sections whose skins a caption is drawn on (style section -> widget module). The
slider's and toggle switch's skins are knobs with no text; the check box's skin text
colour is its tick, a part of a control (3:1, checked by the file check below)."""


def _style(theme: Theme, section: str):
    import importlib

    from guikit.theme.style import registered_sections

    importlib.import_module(f"guikit.gui.{TEXT_SKINS[section]}")
    return theme.style(registered_sections()[section], section)


def worst_ratio(skin: Skin) -> float:
    """The lowest contrast of the skin's text over the opaque rows of its face's middle."""
    pixels = skin.image.pixels.astype(np.float64) / 255.0
    height, width = pixels.shape[:2]
    _left, top, _right, bottom = skin.margins
    column = pixels[top:height - bottom, width // 2] if height - bottom > top else \
        pixels[height // 2:height // 2 + 1, width // 2]
    tint = np.asarray(skin.tint[:3])
    rows = {tuple(np.round(row[:3] * tint, 4)) for row in column if row[3] > 0.99}
    assert rows, "the face has an opaque middle"
    return min(contrast_ratio(skin.text_color, (*row, 1.0)) for row in rows)


@pytest.mark.parametrize("name", Theme.builtin_names())
def test_every_caption_reads_on_its_face_in_every_state(name: str) -> None:
    theme = Theme.builtin(name)
    low = []
    for section in TEXT_SKINS:
        skins = _style(theme, section).skins
        states = [state for state in skins if state != DISABLED]
        assert "normal" in states
        for state in states:
            ratio = worst_ratio(skins.for_state(state))
            if ratio < AA_TEXT:
                low.append(f"{section}.{state}: {ratio:.2f}:1")
    assert low == [], f"{name}: below {AA_TEXT}:1"


def test_the_face_check_bites() -> None:
    theme = Theme.from_toml('[tabs.selected]\nfill = "#2c3447"\ntext = "#8e97aa"\n')
    assert worst_ratio(_style(theme, "tabs").skins.for_state("selected")) == \
        pytest.approx(4.24, abs=0.01)


@pytest.mark.parametrize("name", Theme.builtin_names())
def test_every_text_pair_of_the_theme_file_reads(name: str) -> None:
    # The HUD over the 3D view is checked against a black and a white sky at once, a
    # worst case only the high-contrast theme claims (tests/accessibility/
    # test_demo_accessibility.py); every widget's and menu's pair must pass here.
    pairs = contrast_report(THEMES / f"{name}.toml", strict=False)
    assert len(pairs) > 50
    low = [str(pair) for pair in failures(pairs) if SCENE not in pair.background]
    assert low == []
