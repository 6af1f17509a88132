"""Theme files: parsing, defaults, and errors that name the file, key and value."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from guikit import ButtonState
from guikit.imageio import save_png
from guikit.theme import Theme, ThemeError, parse_color, rounded_box


def luminance(color) -> float:
    """WCAG 2 relative luminance of an sRGB colour."""
    r, g, b = (c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in color[:3])
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast(a, b) -> float:
    high, low = sorted((luminance(a), luminance(b)), reverse=True)
    return (high + 0.05) / (low + 0.05)


def centre(skin) -> tuple[float, ...]:
    pixels = skin.image.pixels
    return tuple(pixels[pixels.shape[0] // 2, pixels.shape[1] // 2] / 255.0)


@pytest.mark.parametrize("name", ["default", "light"])
def test_bundled_themes_are_readable_and_the_selection_stands_out(name: str) -> None:
    theme = Theme.builtin(name)
    skins = theme.button.skins
    for state in ButtonState:
        skin = skins.for_state(state.value)
        assert contrast(skin.text_color, centre(skin)) >= 4.5, state
    assert contrast(centre(skins.selected), centre(skins.normal)) >= 3.0
    assert contrast(theme.label.color, theme.background) >= 7.0
    assert skins.for_state("normal", enabled=False) is skins.disabled
    assert theme.button.font.name == "DejaVuSans-Bold.ttf"


@pytest.mark.parametrize(("text", "expected"), [
    ("#ff8000", (1.0, 128 / 255, 0.0, 1.0)),
    ("#f80", (1.0, 136 / 255, 0.0, 1.0)),
    ("#00000080", (0.0, 0.0, 0.0, 128 / 255)),
    ([255, 0, 0], (1.0, 0.0, 0.0, 1.0)),
])
def test_colours(text, expected) -> None:
    assert parse_color(text) == pytest.approx(expected)


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "mine.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_unknown_key_names_file_key_and_value(tmp_path: Path) -> None:
    path = write(tmp_path, '[button.selected]\nfil = "#ffffff"\n')
    with pytest.raises(ThemeError) as caught:
        Theme.load(path)
    message = str(caught.value)
    assert "mine.toml" in message and "button.selected.fil" in message and "#ffffff" in message
    assert caught.value.key == "button.selected.fil"


def test_a_key_a_former_release_read_says_where_it_went(tmp_path: Path) -> None:
    from guikit.gui.tabs import TabsStyle

    path = write(tmp_path, '[tabs]\nhover_fill = "#334455"\n')
    with pytest.raises(ThemeError, match=r"mine\.toml: tabs\.hover_fill = '#334455'.*no longer "
                                         r"read: the tab under the pointer is \[tabs\.selected\]"):
        Theme.load(path).style(TabsStyle)
    moved = write(tmp_path, '[tabs.selected]\nfill = "#334455"\n')
    skin = Theme.load(moved).style(TabsStyle).skins.for_state("selected")
    assert tuple(skin.image.pixels[skin.image.height // 2, skin.image.width // 2]) == \
        (0x33, 0x44, 0x55, 255)


def test_bad_colour_names_file_key_and_value(tmp_path: Path) -> None:
    path = write(tmp_path, '[label]\ncolor = "#12345"\n')
    with pytest.raises(ThemeError, match=r"mine\.toml: label\.color = '#12345'"):
        Theme.load(path)
    with pytest.raises(ThemeError, match=r"button\.normal\.border"):
        Theme.load(write(tmp_path, "[button.normal]\nborder = [300, 0, 0]\n"))


def test_other_bad_values(tmp_path: Path) -> None:
    for text, key in (("[surprise]\na = 1\n", "surprise"),
                      ("[font]\nsize = 0\n", "font.size"),
                      ("[button]\npadding = 3\n", "button.padding"),
                      ('[button]\nfont = "nowhere.ttf"\n', "button.font"),
                      ("[theme]\nname = 5\n", "theme.name"),
                      ("this is = not toml [", "not valid TOML")):
        with pytest.raises(ThemeError, match=key.replace(".", r"\.")):
            Theme.load(write(tmp_path, text))
    with pytest.raises(FileNotFoundError, match="absent"):
        Theme.load(tmp_path / "absent.toml")


def test_textured_skins_from_images(tmp_path: Path) -> None:
    for name, value in (("normal", 60), ("selected", 200), ("pressed", 120)):
        save_png(tmp_path / f"{name}.png", np.full((24, 24, 4), value, np.uint8))
    text = "".join(f'[button.{name}]\nimage = "{name}.png"\nslice = 8\ntext = "#000000"\n'
                   for name in ("normal", "selected", "pressed"))
    theme = Theme.load(write(tmp_path, text))
    skin = theme.button.skins.selected
    assert skin.margins == (8, 8, 8, 8)
    assert skin.image.pixels[0, 0, 0] == 200
    bad = '[button.normal]\nimage = "normal.png"\nslice = [20, 0, 20, 0]\n'
    with pytest.raises(ThemeError, match=r"button\.normal\.slice"):
        Theme.load(write(tmp_path, bad))


def test_rounded_box_is_antialiased_and_stretchable() -> None:
    image, margins = rounded_box(fill=(0.2, 0.3, 0.4, 1.0), fill_bottom=(0.1, 0.1, 0.2, 1.0),
                                 border=(1, 1, 1, 1), border_width=2, radius=8)
    alpha = image.pixels[..., 3]
    assert alpha[0, 0] == 0 and alpha[image.height // 2, image.width // 2] == 255
    assert 0 < alpha[1, 3] < 255, "the corner is anti-aliased"
    assert margins[0] + margins[2] < image.width and margins[1] + margins[3] < image.height
    top, bottom = image.pixels[margins[1], image.width // 2], image.pixels[-margins[3] - 1,
                                                                         image.width // 2]
    assert top[2] > bottom[2], "the gradient runs down the stretching middle"
