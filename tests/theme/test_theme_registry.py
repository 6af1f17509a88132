"""The theme imports no widget: styles register on import, late sections are checked when a
style first asks (or by Theme.check()), palette roles give defaults that follow the theme,
and Theme.scaled scales exactly the fields that declare sizes."""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
from dataclasses import dataclass

import pytest

from guikit.theme import Color, Style, Theme, ThemeError, fields


def test_the_default_theme_imports_no_widget_module():
    code = ("import sys, json\n"
            "from guikit.theme import Theme\n"
            "before = {m for m in sys.modules if m.startswith('guikit')}\n"
            "Theme.default().button\n"
            "after = sorted(m for m in sys.modules if m.startswith('guikit'))\n"
            "print(json.dumps([len(before), after]))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    before, after = json.loads(out)
    widgets = [name for name in after if name.startswith("guikit.gui.")]
    assert widgets == [], f"Theme.default() imported {widgets}"
    assert len(after) == before, "building the default theme loads no module at all"


def test_bundled_themes_pass_the_full_check():
    for name in Theme.builtin_names():
        theme = Theme.builtin(name)
        assert theme.check() is theme


def test_a_section_of_a_widget_not_imported_yet_waits_for_its_style():
    text = "[late_gauge]\nthickness = 5\n[late_dial]\nturns = 99\n"
    theme = Theme.from_toml(text, check=False)  # accepted: no style claims them yet
    with pytest.raises(ThemeError, match=r"late_gauge = .*unknown section"):
        theme.check()

    @dataclass(frozen=True, eq=False)
    class LateGaugeStyle(Style):
        section = "late_gauge"
        thickness: int = fields.pixels(2, 1, 64)

    @dataclass(frozen=True, eq=False)
    class LateDialStyle(Style):
        section = "late_dial"
        turns: int = fields.integer(3, 0, 10)

    assert theme.style(LateGaugeStyle).thickness == 5, "read when the style first asks"
    with pytest.raises(ThemeError, match=r"late_dial\.turns = 99: must be a whole number"):
        theme.style(LateDialStyle)
    with pytest.raises(ThemeError, match=r"late_dial\.turns"):
        theme.check()
    # Loading checks the whole file by default, now that both styles are registered.
    with pytest.raises(ThemeError, match=r"late_dial\.turns"):
        Theme.from_toml(text)


# -- the palette ----------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class SwatchStyle(Style):
    section = "test_swatch"
    fill: Color = fields.color("@accent")
    faint: Color = fields.color("@accent/0.5")
    text: Color = fields.color("@text")


def test_role_defaults_follow_each_theme_and_files_may_name_roles():
    dark, light = Theme.default(), Theme.builtin("light")
    assert dark.style(SwatchStyle).fill == dark.palette["accent"]
    assert light.style(SwatchStyle).fill == light.palette["accent"] != dark.palette["accent"]
    assert light.style(SwatchStyle).text == light.palette["text"]
    faint = light.style(SwatchStyle).faint
    assert faint[:3] == light.palette["accent"][:3]
    assert faint[3] == pytest.approx(light.palette["accent"][3] * 0.5)
    themed = Theme.from_toml('[theme]\naccent = "#102030"\n[test_swatch]\ntext = "@accent"\n')
    assert themed.style(SwatchStyle).text == themed.palette["accent"]
    assert themed.style(SwatchStyle).fill[:3] == pytest.approx((16 / 255, 32 / 255, 48 / 255))
    with pytest.raises(ThemeError, match=r"test_swatch\.text = '@acent': unknown palette role"):
        Theme.from_toml('[test_swatch]\ntext = "@acent"\n')
    with pytest.raises(ThemeError, match=r"alpha"):
        Theme.from_toml('[test_swatch]\ntext = "@accent/2"\n')


# -- Theme.scaled ---------------------------------------------------------------------------


def test_scaled_multiplies_sizes_and_only_sizes():
    for module in ("dropdown", "scroll_view", "tooltip"):
        importlib.import_module(f"guikit.gui.{module}")  # its style registers on import

    base = Theme.default()
    half = base.scaled(0.5)
    assert half.scale == 0.5 and half.base is base and base.scaled(1.0) is base
    assert half.text_size == round(base.text_size * 0.5)
    button, small = base.button, half.button
    assert small.padding == (round(button.padding[0] * 0.5), round(button.padding[1] * 0.5))
    assert small.text_size == round(button.text_size * 0.5)
    dropdown, small_dropdown = base.style("dropdown"), half.style("dropdown")
    assert small_dropdown.max_rows == dropdown.max_rows, "a count does not scale"
    assert small_dropdown.list_fill == dropdown.list_fill, "a colour does not scale"
    assert small_dropdown.arrow_size == round(dropdown.arrow_size * 0.5)
    # Sizes the old key-name guessing missed (no _size/_width suffix) scale too.
    assert half.style("scroll_view").line_step == round(base.style("scroll_view").line_step / 2)
    assert half.style("tooltip").offset == round(base.style("tooltip").offset * 0.5)
    # A hairline stays a pixel; the skins are drawn with the scaled corners.
    tiny = base.scaled(0.1)
    assert tiny.style("dropdown").list_border_width == 1
    assert tiny.button.skins.normal.image.width < button.skins.normal.image.width


def test_scaled_keeps_text_in_limits_composes_and_is_shared_while_used():
    base = Theme.default()
    legible = base.scaled(0.25, min_text_size=12)
    assert legible.text_size == 12 and legible.button.text_size == 12
    capped = base.scaled(4.0, max_text_size=40)
    assert capped.button.text_size == 40
    twice = base.scaled(0.5).scaled(2.0)
    assert twice is base, "scaling a scaled theme scales its base by the product"
    assert base.scaled(0.5) is base.scaled(0.5), "one copy per factor while it is in use"
    for bad in (0, -1, float("inf"), float("nan")):
        with pytest.raises(ValueError, match="theme scale"):
            base.scaled(bad)
    with pytest.raises(ValueError, match="text size limits"):
        base.scaled(2.0, min_text_size=50, max_text_size=20)
