"""ResourceHolder, FontHolder, TextureHolder and Picture."""

from __future__ import annotations

import enum
from pathlib import Path

import numpy as np
import pytest

from guikit.imageio import save_png
from guikit.resources import FontHolder, Picture, ResourceHolder, TextureHolder
from guikit.text import Font

FONT = Path(__file__).resolve().parents[2] / "guikit" / "data" / "fonts" / "DejaVuSans.ttf"


class Fonts(enum.Enum):
    MAIN = 1
    TITLE = 2


def test_font_holder_loads_and_gets() -> None:
    fonts = FontHolder()
    font = fonts.load(Fonts.MAIN, FONT)
    assert isinstance(font, Font) and fonts.get(Fonts.MAIN) is font
    assert Fonts.MAIN in fonts and len(fonts) == 1


def test_unknown_id_names_it_and_the_loaded_ones() -> None:
    fonts = FontHolder()
    fonts.load(Fonts.MAIN, FONT)
    with pytest.raises(KeyError, match=r"TITLE.*loaded: <Fonts.MAIN: 1>"):
        fonts.get(Fonts.TITLE)


def test_missing_and_wrong_files(tmp_path: Path) -> None:
    fonts, textures = FontHolder(), TextureHolder()
    with pytest.raises(FileNotFoundError, match=r"nothing\.ttf"):
        fonts.load("x", tmp_path / "nothing.ttf")
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not an image at all")
    with pytest.raises(ValueError, match=r"junk\.png"):
        textures.load("x", junk)
    with pytest.raises(ValueError, match=r"junk\.png"):
        fonts.load("x", junk)
    assert "x" not in fonts and "x" not in textures


def test_texture_holder_reads_pngs(tmp_path: Path) -> None:
    pixels = np.zeros((3, 5, 4), np.uint8)
    pixels[0, 0] = (255, 0, 0, 128)
    save_png(tmp_path / "skin.png", pixels)
    textures = TextureHolder()
    image = textures.load("skin", tmp_path / "skin.png")
    assert image.size == (5, 3)
    assert tuple(image.pixels[0, 0]) == (255, 0, 0, 128)
    assert tuple(image.premultiplied()[0, 0]) == (128, 0, 0, 128)
    with pytest.raises(ValueError, match="already loaded"):
        textures.load("skin", tmp_path / "skin.png")


def test_generic_holder_with_extra_loader_arguments(tmp_path: Path) -> None:
    (tmp_path / "a.txt").write_text("hello")
    holder: ResourceHolder[str, str] = ResourceHolder(
        lambda path, upper: path.read_text().upper() if upper else path.read_text(), kind="text")
    assert holder.load("a", tmp_path / "a.txt", True) == "HELLO"
    holder.insert("b", "made")
    assert holder["b"] == "made"
    holder.unload("a")
    with pytest.raises(KeyError, match="text 'a'"):
        holder.get("a")


def test_image_checks_its_pixels() -> None:
    with pytest.raises(ValueError, match="uint8"):
        Picture(np.zeros((2, 2), np.float32))
    rgb = Picture(np.zeros((2, 2, 3), np.uint8))
    assert rgb.pixels.shape == (2, 2, 4) and rgb.pixels[0, 0, 3] == 255
    assert Picture(np.zeros((1, 1, 4), np.uint8)).key != rgb.key
