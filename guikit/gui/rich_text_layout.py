"""How a RichText's parsed markup becomes laid-out text: fonts, colours, images, one block.

`RichLayout` takes a `guikit.text.markup.Markup` and the widget's style and
resources, turns every run's `Format` into a `guikit.text.layout.TextStyle`
(the format rides along as the style's ``extra``), every image into an
`InlineBox`, and lays the whole text out with the shared engine, each
paragraph with its own alignment. What it keeps for drawing and input:
the `TextBlock`, each link's rectangles, and the problems met resolving names
(a font or image that is not there), each with the offset of its tag.

Nothing here draws or holds a widget.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from guikit.text.font import PACKAGED_FONTS, default_font, packaged_font
from guikit.text.layout import InlineBox, TextBlock, TextStyle, layout
from guikit.text.markup import BASIC_COLORS, Format, ImageRef, Markup, MarkupError
from guikit.theme.color import parse_color

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.font import Font
    from guikit.theme import Color

log = logging.getLogger(__name__)

Rect = tuple[float, float, float, float]

_DEFAULT_FAMILY = {
    (False, False): "default", (True, False): "default-bold",
    (False, True): "default-italic", (True, True): "default-bold-italic",
}
_FAMILY_OF = {name: key for key, name in _DEFAULT_FAMILY.items()}


@dataclass(frozen=True, slots=True)
class Faces:
    """The fonts a RichText draws with.

    Attributes:
        regular, bold, italic, bold_italic: the four faces of the body text.
        named: fonts [font=name] may ask for, by name (the style's, then the widget's).
    """

    regular: Font
    bold: Font
    italic: Font
    bold_italic: Font
    named: Mapping[str, Font]

    def face(self, bold: bool, italic: bool) -> Font:
        """The body face for a bold / italic combination."""
        if bold:
            return self.bold_italic if italic else self.bold
        return self.italic if italic else self.regular


@dataclass(frozen=True, slots=True)
class Palette:
    """The colours a RichText resolves names with.

    Attributes:
        text: the body colour (also "text").
        roles: the theme's named colours (palette roles), name -> colour.
        link: the colour of link text.
    """

    text: Color
    roles: Mapping[str, Color]
    link: Color

    def resolve(self, value: str | None) -> Color | None:
        """A [color=...] value as a colour; None when it names nothing known."""
        if value is None:
            return None
        if value.startswith("#"):
            try:
                return parse_color(value)
            except ValueError:
                return None
        name = value.removeprefix("@").lower()
        if name in self.roles:
            return self.roles[name]
        hex_value = BASIC_COLORS.get(name)
        return None if hex_value is None else parse_color(hex_value)


ImageSource = Callable[[str], "Picture | None"]
"""Looks an image up by name (a registered one), None when there is none by that name."""


class RichLayout:
    """The laid-out text of one markup at one width.

    Args:
        markup: the parsed markup.
        faces: the fonts.
        palette: the colours.
        size: the body text size in pixels.
        width: wrap at this many pixels (None: lines end only at line breaks).
        images: finds a registered image by name (paths are tried after it).
        direction: the paragraphs' base direction.

    Attributes:
        block: the TextBlock (its text is `markup.plain_text`).
        link_rects: per link of the markup, its rectangles (one per line it covers).
        problems: names that resolved to nothing (MarkupError with the tag's offset).
        pictures: an InlineBox's key -> the picture drawn there (missing ones are absent).
    """

    def __init__(self, markup: Markup, faces: Faces, palette: Palette, size: int,
                 width: float | None, images: ImageSource,
                 direction: str = "auto") -> None:
        self.markup = markup
        self.problems: list[MarkupError] = []
        self.pictures: dict[Any, Picture] = {}
        spans: list[tuple[Any, TextStyle]] = []
        styles: dict[Format, TextStyle] = {}
        for content, form in markup.runs:
            style = styles.get(form)
            if style is None:
                style = styles[form] = self._style(form, faces, palette, size)
            if isinstance(content, ImageRef):
                spans.append((self._box(content, style, images), style))
            else:
                spans.append((content, style))
        if not spans:
            spans.append(("", TextStyle(faces.regular, size, palette.text, Format())))
        self.block: TextBlock = layout(spans, width=width, align=markup.aligns,
                                       direction=direction)
        self.link_rects: list[list[Rect]] = [
            self.block.selection_rects(link.start, link.end) for link in markup.links]

    @property
    def width(self) -> float:
        """The block's width in pixels."""
        return self.block.width

    @property
    def height(self) -> float:
        """The block's height in pixels."""
        return self.block.height

    # -- styles -------------------------------------------------------------------------

    def _style(self, form: Format, faces: Faces, palette: Palette, size: int) -> TextStyle:
        font = self._font(form, faces)
        color = palette.link if form.link is not None else palette.resolve(form.color)
        if color is None:
            color = palette.text
        return TextStyle(font, form.size or size, color, form)

    def _font(self, form: Format, faces: Faces) -> Font:
        if form.font is None:
            return faces.face(form.bold, form.italic)
        name = form.font
        family = _FAMILY_OF.get(name)
        if family is not None:
            # The packaged family: [b] and [i] still pick its real bold and oblique files.
            bold, italic = family[0] or form.bold, family[1] or form.italic
            return default_font(bold, italic)
        font = faces.named.get(name)
        if font is None and name in PACKAGED_FONTS:
            font = packaged_font(name).with_fallbacks(faces.regular.fallbacks)
        if font is None:
            known = ", ".join(sorted({*faces.named, *PACKAGED_FONTS}))
            problem = MarkupError(self._offset_of(f"[font={name}"), f"[font={name}]",
                                  f"no font named {name!r} (known: {known})")
            if problem not in self.problems:
                self.problems.append(problem)
            return faces.face(form.bold, form.italic)
        return font

    def _offset_of(self, written: str) -> int:
        """Where a tag starts in the markup (-1 when it is written some other way)."""
        source = self.markup.source.lower()
        written = written.lower()
        found = source.find(written)
        return found if found >= 0 else source.find(written.replace("=", '="', 1))

    # -- images -------------------------------------------------------------------------

    def _box(self, ref: ImageRef, style: TextStyle, images: ImageSource) -> InlineBox:
        picture = images(ref.name)
        if picture is None:
            picture = _picture_at(ref.name)
        metrics = style.font.metrics(style.size)
        line = float(metrics.box_height)
        if picture is None:
            self.problems.append(MarkupError(ref.offset, f"[img={ref.name}]",
                                             f"no image named {ref.name!r} (neither a "
                                             "registered name nor an image file)"))
            width = float(ref.width or ref.height or line)
            height = float(ref.height or ref.width or line)
        else:
            width, height = _image_size(ref, picture.width, picture.height, line)
        # Standing on the baseline like a capital letter, sunk by the descent when it is
        # as tall as the line box.
        ascent = min(height, float(metrics.ascender)) if height <= line else \
            height - float(metrics.descender)
        box = InlineBox(width, height, ascent,
                        key=(ref.name, None if picture is None else picture.key))
        if picture is not None:
            self.pictures[box.key] = picture
        return box

    def picture(self, box: InlineBox) -> Picture | None:
        """The picture drawn in an inline box (None for a missing image)."""
        return self.pictures.get(box.key)


def _image_size(ref: ImageRef, width: int, height: int, line: float) -> tuple[float, float]:
    aspect = width / height if height else 1.0
    if ref.width is not None and ref.height is not None:
        return float(ref.width), float(ref.height)
    if ref.width is not None:
        return float(ref.width), float(ref.width) / aspect
    if ref.height is not None:
        return float(ref.height) * aspect, float(ref.height)
    return line * aspect, line


@cache
def _picture_at(path: str) -> Picture | None:
    from guikit.resources import Picture

    if not path or not Path(path).is_file():
        return None
    try:
        return Picture.load(path)
    except (OSError, ValueError) as error:
        log.warning("rich text image %s cannot be read: %s", path, error)
        return None


__all__ = ["Faces", "ImageSource", "Palette", "RichLayout"]
