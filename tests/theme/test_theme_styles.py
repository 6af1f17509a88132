"""Per-widget styles: declared in the widget's own module, looked up by widget, with fallbacks."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from guikit import Button, Label
from guikit.theme import Color, Section, Skins, Style, Theme, ThemeError, fields
from guikit.theme.widget_styles import ButtonStyle, LabelStyle


# A widget's style as a widget module outside guikit.theme declares it.
@dataclass(frozen=True, eq=False)
class GaugeStyle(Style):
    section = "test_gauge"
    fallback = ("button",)

    track: Color = fields.color("#102030")
    thickness: int = fields.integer(6, 1, 64)
    padding: tuple[int, int] = fields.padding((4, 2))
    font: object = fields.font()
    skins: Skins = fields.skins(("normal", "selected"))


class Gauge:
    """Stands in for a widget: all the style lookup needs is `style_section`."""

    style_section = "test_gauge"


@dataclass(frozen=True, eq=False)
class KnobStyle(Style):
    """A style that reads a field with its own code."""

    section = "test_knob"

    turns: float
    marks: int

    @classmethod
    def read(cls, section: Section) -> KnobStyle:
        turns = section.number("turns", 1.0, 0.0, 10.0)
        return cls(turns, section.integer("marks", round(turns * 12), 0, 1000))


def test_a_custom_style_reads_its_own_section_from_the_theme_file() -> None:
    theme = Theme.from_toml('[test_gauge]\ntrack = "#ff0000"\nthickness = 9\n'
                            '[test_gauge.selected]\nfill = "#00ff00"\n')
    style = theme.style_for(Gauge())
    assert isinstance(style, GaugeStyle)
    assert style.track == (1.0, 0.0, 0.0, 1.0) and style.thickness == 9
    assert theme.style(GaugeStyle) is style, "styles are read once per theme"
    assert theme.style("test_gauge") is style
    selected = style.skins.for_state("selected")
    centre = selected.image.pixels[selected.image.height // 2, selected.image.width // 2]
    assert tuple(centre[:3]) == (0, 255, 0)


def test_a_missing_section_gives_the_fallback_sections_values_then_the_defaults() -> None:
    theme = Theme.from_toml("[button]\npadding = [30, 12]\n")
    style = theme.style(GaugeStyle)
    assert style.padding == (30, 12), "borrowed from [button]"
    assert style.track == pytest.approx((0x10 / 255, 0x20 / 255, 0x30 / 255, 1.0)), "default"
    assert style.font is theme.font
    bare = Theme.from_toml("")
    assert bare.style(GaugeStyle).padding == (4, 2)
    assert bare.style(KnobStyle).marks == 12


def test_a_variant_section_falls_back_to_its_style_types_own_section() -> None:
    theme = Theme.from_toml('[label]\ncolor = "#112233"\nfont = "default-bold"\n'
                            '[title]\ncolor = "#ffffff"\n')
    assert theme.title.color == (1.0, 1.0, 1.0, 1.0)
    assert theme.title.font is theme.label.font
    label = Label("Heading")
    assert theme.style_for(label) is theme.label
    label.style_section = "title"
    assert theme.style_for(label, LabelStyle) is theme.title
    assert theme.style_for(Button("b"), ButtonStyle) is theme.button


def test_a_subclassed_widget_keeps_its_parents_style_unless_it_names_its_own() -> None:
    class BigButton(Button):
        pass

    class GaugeButton(Button):
        style_section = "test_gauge"

    theme = Theme.default()
    assert theme.style_for(BigButton("x")) is theme.button
    assert isinstance(theme.style_for(GaugeButton("x")), GaugeStyle)
    with pytest.raises(TypeError, match=r"GaugeButton.*GaugeStyle, not a ButtonStyle"):
        theme.style_for(GaugeButton("x"), ButtonStyle)
    with pytest.raises(TypeError, match="style_section"):
        theme.style_for(object())


def test_bad_values_in_a_custom_section_fail_at_load_naming_file_key_and_value(
        tmp_path: Path) -> None:
    path = tmp_path / "mine.toml"
    for text, match in (
            ("[test_gauge]\nthickness = 0\n", r"mine\.toml: test_gauge\.thickness = 0: "
                                             r"must be a whole number from 1 to 64"),
            ("[test_gauge]\nthicknes = 3\n", r"test_gauge\.thicknes = 3: unknown key \(known: .*"
                                            r"thickness"),
            ('[test_gauge.normal]\nfill = "red"\n', r"test_gauge\.normal\.fill = 'red'"),
            ("[test_knob]\nturns = 11\n", r"test_knob\.turns = 11"),
            # A bad value in the fallback section is named where it is.
            ("[button]\npadding = [1, true]\n", r"button\.padding = \[1, true\]")):
        path.write_text(text, encoding="utf-8")
        with pytest.raises(ThemeError, match=match):
            Theme.load(path)


def test_a_section_no_style_reads_is_an_error_listing_the_known_ones() -> None:
    with pytest.raises(ThemeError, match=r"<string>: buton = .*unknown section \(known: .*button"):
        Theme.from_toml("[buton]\npadding = [1, 2]\n")
    with pytest.raises(KeyError, match="no style reads theme section 'nothing'"):
        Theme.default().style("nothing")


def test_two_style_types_cannot_claim_one_section() -> None:
    with pytest.raises(TypeError, match="'button' is already read by"):
        @dataclass(frozen=True, eq=False)
        class Rival(Style):
            section = "button"
