"""A picture: a guikit `Image` (e.g. from a TextureHolder) scaled into the widget's box.

Scale modes:
- "fit": the whole picture, aspect kept, centred; the rest of the box stays empty.
- "fill": the box covered, aspect kept, centred; what overhangs is cut off.
- "stretch": the picture stretched to the box (aspect not kept).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.properties import Observable
from guikit.resources import Picture
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.theme import Theme

SCALE_MODES = ("fit", "fill", "stretch")
"""How an Image widget scales its picture into its box (see the module documentation)."""

Rect = tuple[float, float, float, float]


def _picture(value: Any) -> Picture:
    if not isinstance(value, Picture):
        raise TypeError(f"an Image widget shows a guikit.resources.Picture (e.g. "
                        f"TextureHolder.get(id)), got {value!r}")
    return value


def _scale_mode(value: Any) -> str:
    if not isinstance(value, str):
        raise TypeError(f"scale_mode must be a str, got {value!r}")
    if value not in SCALE_MODES:
        raise ValueError(f"unknown scale_mode {value!r}; known: {', '.join(SCALE_MODES)}")
    return value


def placement(mode: str, picture: tuple[int, int], box: Rect) -> tuple[Rect, Rect]:
    """(where it is drawn, which part of the picture) for a scale mode.

    Args:
        mode: "fit", "fill" or "stretch".
        picture: the picture's (width, height) in pixels.
        box: (x, y, width, height) of the widget.

    Returns:
        The destination rectangle and the source rectangle in picture pixels.
    """
    x, y, width, height = box
    pw, ph = picture
    whole = (0.0, 0.0, float(pw), float(ph))
    if mode == "stretch" or pw == 0 or ph == 0 or width <= 0 or height <= 0:
        return box, whole
    if mode == "fit":
        scale = min(width / pw, height / ph)
        w, h = pw * scale, ph * scale
        return (x + (width - w) / 2.0, y + (height - h) / 2.0, w, h), whole
    scale = max(width / pw, height / ph)  # fill: crop the source instead of clipping
    sw, sh = width / scale, height / scale
    return box, ((pw - sw) / 2.0, (ph - sh) / 2.0, sw, sh)


@dataclass(frozen=True, eq=False)
class ImageStyle(Style):
    """How Image widgets look: an optional backdrop, the tint of a disabled picture."""

    section = "image"

    background: Color | None = fields.color(None)
    disabled_tint: Color = fields.color("#8c8c8cb4")



def example_picture() -> Picture:
    """A small landscape (sky, sun and hills, 160 x 90) made in numpy, for examples."""
    import numpy as np

    h, w = 90, 160
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    sky = np.stack([70 + ys, 120 + ys, 220 - ys * 0.3], axis=2)
    sun = np.hypot(xs - 118, ys - 28) < 14
    sky[sun] = (255, 214, 120)
    hill = ys > 62 + 10 * np.sin(xs / 17.0)
    sky[hill] = np.stack([40 + 0 * xs, 130 - ys * 0.5, 70 + 0 * xs], axis=2)[hill]
    return Picture(np.clip(sky, 0, 255).astype(np.uint8), name="landscape")


class Image(Component[ImageStyle]):
    """Shows a guikit Image scaled into its box by `scale_mode` (not focusable).

    Args:
        image: a `guikit.resources.Picture` (what `TextureHolder.get(id)` returns).
        size: (width, height) of the box; None: the picture's own size.
        scale_mode: "fit", "fill" or "stretch" (see the module documentation).
        tint: multiplies the picture's colours and alpha.
        enabled: a disabled image is drawn greyed (the theme's disabled tint).
        tooltip: text the `TooltipLayer` shows over it.

    Raises:
        TypeError: when `image` is not a guikit Image, or scale_mode not a str.
        ValueError: for an unknown scale_mode.
    """

    family = "value"
    style_section = "image"
    image = Observable(convert=_picture, identity=True, layout=True, doc="The picture shown.")
    scale_mode = Observable("fit", convert=_scale_mode, doc="'fit', 'fill' or 'stretch'.")
    tint: Observable[Color] = Observable(
        (1.0, 1.0, 1.0, 1.0), convert=tuple, doc="Multiplies the colours.")
    tooltip = Observable("", convert=str, redraw=False, doc="The tooltip text ('' for none).")
    # The values behind the Observables, which the widget reads directly.
    _image: Picture
    _scale_mode: str
    _tint: Color
    _tooltip: str

    def __init__(self, image: Picture, *, size: tuple[float, float] | None = None,
                 scale_mode: str = "fit", tint: Color = (1.0, 1.0, 1.0, 1.0),
                 enabled: bool = True, tooltip: str = "",
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self.image = image
        self.scale_mode = scale_mode
        self.tint = tint
        self.tooltip = tooltip

    @classmethod
    def example(cls) -> Image:
        """A typical picture: a small landscape made in numpy (no file needed)."""
        return cls(example_picture(), size=(96, 54), scale_mode="fill")
    @property
    def is_selectable(self) -> bool:
        """Always False: an image only shows."""
        return False

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The picture's own size."""
        width, height = self._image.size
        return float(width), float(height)

    def draw(self, renderer: Renderer) -> None:
        """The backdrop (when the theme gives one) and the picture placed by scale_mode."""
        style = renderer.theme.style_for(self, ImageStyle)
        box = (*self._position, *self._size)
        if style.background is not None:
            renderer.fill_rect(box, style.background)
        target, source = placement(self._scale_mode, self._image.size, box)
        if self._enabled:
            tint = self._tint
        else:
            (r, g, b, a), (dr, dg, db, da) = self._tint, style.disabled_tint
            tint = (r * dr, g * dg, b * db, a * da)
        renderer.image(self._image, target, source=source, tint=tint)

    def __repr__(self) -> str:
        return f"<Image {self._image.name} {self._scale_mode}>"


__all__ = ["SCALE_MODES", "Image", "ImageStyle", "placement"]
