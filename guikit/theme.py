"""Themes: colours, fonts, text sizes, padding and per-state skins, read from TOML.

A theme file looks like guikit/data/themes/default.toml. Every key is checked:
an unknown key or a bad colour raises `ThemeError` naming the file, the key and
the value. Skins are 9-slice images, either drawn in code from colours (a
rounded, bordered box with a vertical gradient and an optional glow) or read
from image files (normal / selected / pressed), so they stretch to any button.
"""

from __future__ import annotations

import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from guikit.resources import Image
from guikit.text.font import Font, default_font

if TYPE_CHECKING:
    from guikit.gui.button import ButtonState
    from guikit.render.base import Renderer

Color = tuple[float, float, float, float]
"""Straight-alpha RGBA, each channel in [0, 1]."""

WHITE: Color = (1.0, 1.0, 1.0, 1.0)
BLACK: Color = (0.0, 0.0, 0.0, 1.0)


class ThemeError(ValueError):
    """A theme file is wrong; the message names the file, the key and the value."""

    def __init__(self, file: str, key: str, value: object, problem: str) -> None:
        if key == "<syntax>":
            super().__init__(f"{file}: not valid TOML: {problem}")
        else:
            super().__init__(f"{file}: {key} = {value!r}: {problem}")
        self.file = file
        self.key = key
        self.value = value


def parse_color(value: object) -> Color:
    """Read "#rgb", "#rrggbb", "#rrggbbaa" or [r, g, b(, a)] with 0-255 channels.

    Raises:
        ValueError: describing what is wrong with the value.
    """
    if isinstance(value, str):
        text = value.strip()
        digits = text[1:] if text.startswith("#") else ""
        if len(digits) == 3:
            digits = "".join(c * 2 for c in digits)
        if len(digits) not in (6, 8) or any(c not in "0123456789abcdefABCDEF" for c in digits):
            raise ValueError("a colour is '#rrggbb', '#rrggbbaa', '#rgb' or [r, g, b, a]")
        channels = [int(digits[i:i + 2], 16) for i in range(0, len(digits), 2)]
    elif isinstance(value, list | tuple) and len(value) in (3, 4):
        if not all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255
                   for c in value):
            raise ValueError("colour channels are whole numbers from 0 to 255")
        channels = list(value)
    else:
        raise ValueError("a colour is '#rrggbb', '#rrggbbaa', '#rgb' or [r, g, b, a]")
    if len(channels) == 3:
        channels.append(255)
    r, g, b, a = (c / 255.0 for c in channels)
    return (r, g, b, a)


# -- skins ------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Skin:
    """How one state of a widget looks: a 9-slice image, and the text colour on it.

    Attributes:
        image: the picture, stretched with its corners kept.
        margins: (left, top, right, bottom) pixels of the image that do not stretch.
        text_color: colour of the caption drawn on it.
        outset: pixels the image reaches beyond the widget on every side (a glow).
        tint: multiplies the image's colours.
    """

    image: Image
    margins: tuple[int, int, int, int]
    text_color: Color = WHITE
    outset: int = 0
    tint: Color = WHITE

    def draw(self, renderer: Renderer, rect: tuple[float, float, float, float]) -> None:
        """Draw the skin stretched over `rect` (x, y, width, height)."""
        x, y, width, height = rect
        out = self.outset
        renderer.nine_slice(self.image, (x - out, y - out, width + 2 * out, height + 2 * out),
                            self.margins, tint=self.tint)


@dataclass(frozen=True, eq=False)
class ButtonSkins:
    """A button's skins per state; `disabled` falls back to a dimmed `normal`."""

    normal: Skin
    selected: Skin
    pressed: Skin
    disabled: Skin | None = None

    def for_state(self, state: ButtonState, *, enabled: bool = True) -> Skin:
        """The skin to draw for a ButtonState (and the enabled flag)."""
        if not enabled:
            if self.disabled is not None:
                return self.disabled
            normal = self.normal
            return Skin(normal.image, normal.margins,
                        _fade(normal.text_color, 0.45), normal.outset, (0.55, 0.55, 0.55, 0.8))
        return getattr(self, state.value)

    @classmethod
    def from_images(
        cls,
        normal: Image,
        selected: Image,
        pressed: Image,
        margins: int | tuple[int, int, int, int],
        *,
        text_color: Color = WHITE,
    ) -> ButtonSkins:
        """Skins from three pictures (the book's normal / selected / pressed textures)."""
        edges = (margins,) * 4 if isinstance(margins, int) else tuple(margins)
        return cls(*(Skin(image, edges, text_color) for image in (normal, selected, pressed)))


def _fade(color: Color, amount: float) -> Color:
    r, g, b, a = color
    return (r, g, b, a * amount)


def rounded_box(
    *,
    fill: Color,
    fill_bottom: Color | None = None,
    border: Color | None = None,
    border_width: int = 0,
    radius: int = 6,
    glow: Color | None = None,
    glow_size: int = 0,
    highlight: float = 0.0,
) -> tuple[Image, tuple[int, int, int, int]]:
    """Draw an anti-aliased rounded box for 9-slicing, and its margins.

    The image is tall enough that the gradient lies in the stretching middle band,
    so it spreads over any button height.

    Args:
        fill: colour at the top of the inside.
        fill_bottom: colour at the bottom of the inside (a vertical gradient), or None.
        border: border colour, or None for no border.
        border_width: border thickness in pixels.
        radius: corner radius in pixels.
        glow: colour of a soft halo outside the box, or None.
        glow_size: how far the halo reaches, in pixels (it is the skin's outset).
        highlight: strength (0..1) of a 1-pixel light line along the inside top edge.

    Returns:
        (image, margins) where margins are (left, top, right, bottom).
    """
    glow_px = glow_size if glow is not None else 0
    corner = max(radius, border_width) + 1
    margin = corner + glow_px
    middle = 32
    size_x = 2 * margin + 4
    size_y = 2 * margin + middle
    ys, xs = np.mgrid[0:size_y, 0:size_x].astype(np.float32) + 0.5
    # Signed distance to the box (negative inside), the box inset by the glow.
    half_w, half_h = size_x / 2 - glow_px, size_y / 2 - glow_px
    qx = np.abs(xs - size_x / 2) - (half_w - radius)
    qy = np.abs(ys - size_y / 2) - (half_h - radius)
    outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0))
    distance = outside + np.minimum(np.maximum(qx, qy), 0) - radius
    shape = np.clip(0.5 - distance, 0.0, 1.0)
    inner = np.clip(0.5 - (distance + border_width), 0.0, 1.0) if border is not None else shape
    top = np.array(fill, np.float32)
    bottom = np.array(fill_bottom if fill_bottom is not None else fill, np.float32)
    t = np.clip((ys - margin) / middle, 0.0, 1.0)[..., None]
    inside = top * (1 - t) + bottom * t
    if highlight > 0:
        line = (np.abs(ys - (glow_px + border_width + 1.0)) < 0.75)[..., None] * highlight
        inside = inside + (1.0 - inside) * line * np.array([1, 1, 1, 0], np.float32)
    edge = np.array(border if border is not None else fill, np.float32)
    # Premultiply to blend the layers, then go back to straight alpha for Image.
    pre_inside = inside * inside[..., 3:4]
    pre_edge = edge * edge[..., 3:4]
    rgba = pre_inside * inner[..., None] + pre_edge * (shape - inner)[..., None]
    if glow is not None and glow_px:
        falloff = np.clip(1.0 - distance / glow_px, 0.0, 1.0) ** 2 * (distance > 0)
        halo = np.array(glow, np.float32)
        rgba = rgba + (halo * halo[3])[None, None, :] * (falloff * (1.0 - shape))[..., None]
    alpha = rgba[..., 3:4]
    color = np.where(alpha > 1e-6, rgba[..., :3] / np.maximum(alpha, 1e-6), 0.0)
    straight = np.concatenate([color, alpha], axis=2)
    pixels = np.clip(np.round(straight * 255.0), 0, 255).astype(np.uint8)
    return Image(pixels, name="rounded box"), (margin, margin, margin, margin)


# -- styles and the theme -------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class LabelStyle:
    """How labels look: font and colour (labels keep their own text size)."""

    font: Font
    color: Color


@dataclass(frozen=True, eq=False)
class ButtonStyle:
    """How buttons look: font, text size, padding and per-state skins."""

    font: Font
    text_size: int
    padding: tuple[int, int]
    skins: ButtonSkins


@dataclass(frozen=True, eq=False)
class Theme:
    """Everything a widget needs to draw itself.

    Attributes:
        name: the theme's name.
        source: the file it was read from ("<default>" for the shipped one).
        background: a colour for the screen behind the menu (the app clears with it).
        font: the base font.
        text_size: the base text size in pixels.
        label: label style.
        title: style of large headings (title labels and the like).
        button: button style.
    """

    name: str
    source: str
    background: Color
    font: Font
    text_size: int
    label: LabelStyle
    title: LabelStyle
    button: ButtonStyle

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Theme:
        """Read a theme file.

        Raises:
            FileNotFoundError: naming the path when there is no such file.
            ThemeError: naming the file, the key and the value that are wrong.
        """
        source = Path(path)
        if not source.is_file():
            raise FileNotFoundError(f"theme file not found: {source}")
        return cls.from_toml(source.read_text(encoding="utf-8"), file=str(source),
                             folder=source.parent)

    @classmethod
    def from_toml(cls, text: str, *, file: str = "<string>", folder: Path | None = None) -> Theme:
        """Build a theme from TOML text; `folder` resolves relative font and image paths.

        Raises:
            ThemeError: naming the file, the key and the value that are wrong.
        """
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as error:
            raise ThemeError(file, "<syntax>", None, str(error)) from None
        return _ThemeReader(file, folder).read(data)

    @classmethod
    def default(cls) -> Theme:
        """The theme that ships with guikit (built once)."""
        return _default_theme()


@cache
def _default_theme() -> Theme:
    text = resources.files("guikit").joinpath("data", "themes", "default.toml").read_text("utf-8")
    return Theme.from_toml(text, file="guikit/data/themes/default.toml")


_STATE_KEYS = {"fill", "fill_bottom", "border", "text", "glow", "image", "slice", "tint",
               "highlight"}
_BUTTON_KEYS = {"font", "text_size", "padding", "corner_radius", "border_width", "glow_size",
                "normal", "selected", "pressed", "disabled"}
_TOP_KEYS = {"theme", "font", "label", "title", "button"}


class _ThemeReader:
    """Checks and converts a parsed theme file, naming the file in every error."""

    def __init__(self, file: str, folder: Path | None) -> None:
        self.file = file
        self.folder = folder

    def fail(self, key: str, value: object, problem: str) -> ThemeError:
        return ThemeError(self.file, key, value, problem)

    def table(self, data: Mapping[str, Any], key: str, allowed: set[str]) -> Mapping[str, Any]:
        value = data.get(key.rsplit(".", 1)[-1], {})
        if not isinstance(value, dict):
            raise self.fail(key, value, "must be a table")
        for name in value:
            if name not in allowed:
                raise self.fail(f"{key}.{name}", value[name],
                                f"unknown key (known: {', '.join(sorted(allowed))})")
        return value

    def color(self, table: Mapping[str, Any], key: str, name: str, default: Any = None) -> Any:
        if name not in table:
            return default
        try:
            return parse_color(table[name])
        except ValueError as error:
            raise self.fail(f"{key}.{name}", table[name], str(error)) from None

    def integer(self, table: Mapping[str, Any], key: str, name: str, default: int,
                low: int = 0, high: int = 512) -> int:
        value = table.get(name, default)
        if not isinstance(value, int) or isinstance(value, bool) or not low <= value <= high:
            raise self.fail(f"{key}.{name}", value, f"must be a whole number from {low} to {high}")
        return value

    def number(self, table: Mapping[str, Any], key: str, name: str, default: float) -> float:
        value = table.get(name, default)
        if not isinstance(value, int | float) or isinstance(value, bool) or not 0 <= value <= 1:
            raise self.fail(f"{key}.{name}", value, "must be a number from 0 to 1")
        return float(value)

    def font(self, table: Mapping[str, Any], key: str, default: Font) -> Font:
        if "font" not in table:
            return default
        value = table["font"]
        if value == "default":
            return default_font()
        if value == "default-bold":
            return default_font(bold=True)
        if not isinstance(value, str):
            raise self.fail(f"{key}.font", value, "must be 'default', 'default-bold' or a path")
        path = Path(value)
        if not path.is_absolute() and self.folder is not None:
            path = self.folder / path
        try:
            return _load_font(str(path))
        except (OSError, ValueError) as error:
            raise self.fail(f"{key}.font", value, str(error)) from None

    def read(self, data: Mapping[str, Any]) -> Theme:
        for name in data:
            if name not in _TOP_KEYS:
                raise self.fail(name, data[name],
                                f"unknown key (known: {', '.join(sorted(_TOP_KEYS))})")
        head = self.table(data, "theme", {"name", "background"})
        name = head.get("name", Path(self.file).stem)
        if not isinstance(name, str):
            raise self.fail("theme.name", name, "must be a string")
        background = self.color(head, "theme", "background", (0.06, 0.07, 0.1, 1.0))
        base = self.table(data, "font", {"font", "size"})
        font = self.font(base, "font", default_font())
        text_size = self.integer(base, "font", "size", 18, 1, 1024)
        label = self.label(data, "label", font, (0.9, 0.9, 0.92, 1.0))
        title = self.label(data, "title", font, label.color)
        button = self.button(data, font, text_size)
        return Theme(name, self.file, background, font, text_size, label, title, button)

    def label(self, data: Mapping[str, Any], key: str, font: Font, color: Color) -> LabelStyle:
        table = self.table(data, key, {"font", "color"})
        return LabelStyle(self.font(table, key, font), self.color(table, key, "color", color))

    def button(self, data: Mapping[str, Any], font: Font, text_size: int) -> ButtonStyle:
        table = self.table(data, "button", _BUTTON_KEYS)
        padding = table.get("padding", [16, 8])
        if (not isinstance(padding, list) or len(padding) != 2
                or not all(isinstance(p, int) and p >= 0 for p in padding)):
            raise self.fail("button.padding", padding, "must be [horizontal, vertical] pixels")
        shape = {
            "radius": self.integer(table, "button", "corner_radius", 8, 0, 64),
            "border_width": self.integer(table, "button", "border_width", 2, 0, 32),
            "glow_size": self.integer(table, "button", "glow_size", 0, 0, 64),
        }
        skins = {state: self.skin(table, f"button.{state}", shape)
                 for state in ("normal", "selected", "pressed")}
        disabled = self.skin(table, "button.disabled", shape) if "disabled" in table else None
        return ButtonStyle(
            self.font(table, "button", font),
            self.integer(table, "button", "text_size", text_size, 1, 1024),
            (padding[0], padding[1]),
            ButtonSkins(skins["normal"], skins["selected"], skins["pressed"], disabled),
        )

    def skin(self, button: Mapping[str, Any], key: str, shape: Mapping[str, int]) -> Skin:
        table = self.table(button, key, _STATE_KEYS)
        text = self.color(table, key, "text", WHITE)
        tint = self.color(table, key, "tint", WHITE)
        if "image" in table:
            return self.image_skin(table, key, text, tint)
        fill = self.color(table, key, "fill", (0.2, 0.22, 0.28, 1.0))
        glow = self.color(table, key, "glow")
        image, margins = _cached_box(
            fill, self.color(table, key, "fill_bottom"), self.color(table, key, "border"),
            shape["border_width"], shape["radius"], glow, shape["glow_size"],
            self.number(table, key, "highlight", 0.0),
        )
        return Skin(image, margins, text, shape["glow_size"] if glow is not None else 0, tint)

    def image_skin(self, table: Mapping[str, Any], key: str, text: Color, tint: Color) -> Skin:
        value = table["image"]
        if not isinstance(value, str):
            raise self.fail(f"{key}.image", value, "must be a path to an image file")
        path = Path(value)
        if not path.is_absolute() and self.folder is not None:
            path = self.folder / path
        try:
            image = Image.load(path)
        except (OSError, ValueError) as error:
            raise self.fail(f"{key}.image", value, str(error)) from None
        edges = table.get("slice", 0)
        if isinstance(edges, int) and not isinstance(edges, bool):
            edges = [edges] * 4
        if (not isinstance(edges, list) or len(edges) != 4
                or not all(isinstance(e, int) and e >= 0 for e in edges)
                or edges[0] + edges[2] > image.width or edges[1] + edges[3] > image.height):
            raise self.fail(f"{key}.slice", table.get("slice"),
                            "must be one margin or [left, top, right, bottom] that fit the image")
        return Skin(image, (edges[0], edges[1], edges[2], edges[3]), text, 0, tint)


@cache
def _load_font(path: str) -> Font:
    return Font(path)


@cache
def _cached_box(
    fill: Color, fill_bottom: Color | None, border: Color | None, border_width: int,
    radius: int, glow: Color | None, glow_size: int, highlight: float,
) -> tuple[Image, tuple[int, int, int, int]]:
    return rounded_box(fill=fill, fill_bottom=fill_bottom, border=border,
                       border_width=border_width, radius=radius, glow=glow,
                       glow_size=glow_size, highlight=highlight)
