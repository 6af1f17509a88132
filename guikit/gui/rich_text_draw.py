"""How a RichText is drawn: its laid-out lines, piece by piece, through the renderer.

Every piece of a line (one font, one style, one direction) is drawn as the text
it is, at the place the layout gave it, so both renderers draw it alike. What
markup adds on top:

* colours per run, links in the link colour of their state;
* underline and strikethrough as filled rectangles, inline images as images;
* the reveal: characters from `visible_characters` on are not drawn (a piece cut
  by it is drawn up to its last shown cluster);
* effects: a [wave] or [shake] moves each cluster on its own, and a [fade] fades
  each cluster's alpha, so those pieces are drawn cluster by cluster.

Only the lines that overlap the band asked for are drawn.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from guikit.gui.text_pieces import draw_piece
from guikit.render.quads import QUAD_FLOATS, QuadList, W, X
from guikit.text.markup import PLAIN, Format

if TYPE_CHECKING:
    from guikit.gui.rich_text_layout import RichLayout
    from guikit.render.base import Renderer
    from guikit.text.layout import Line, Piece
    from guikit.theme import Color

BODY = -1
"""`draw_lines(link=BODY)`: everything but the links (each link draws itself)."""


class Decor:
    """Where underlines and strikethrough go for a text size (pixels from the baseline)."""

    __slots__ = ("strike", "thickness", "under")

    def __init__(self, size: int) -> None:
        self.thickness = max(1, round(size / 14))
        self.under = max(1, round(size * 0.12))
        self.strike = -max(2, round(size * 0.3))


def wave_offset(amp: float, freq: float, time: float, x: float) -> float:
    """Godot's [wave]: pixels down (negative: up) for a cluster at x at `time` seconds."""
    return math.sin(freq * time + x / 50.0) * amp / 10.0


def shake_offset(rate: float, level: float, time: float, index: int) -> tuple[float, float]:
    """[shake]: a cluster's jitter, a new random place `rate` times a second, up to level/10
    pixels each way (the same for the same cluster and moment: frames can be redrawn)."""
    step = int(time * max(rate, 0.0))
    seed = (index * 73856093) ^ (step * 19349663)
    seed = (seed * 1103515245 + 12345) & 0x7FFFFFFF
    first = (seed % 2001) / 1000.0 - 1.0
    seed = (seed * 1103515245 + 12345) & 0x7FFFFFFF
    second = (seed % 2001) / 1000.0 - 1.0
    reach = level / 10.0
    return first * reach, second * reach


def fade_alpha(fade: tuple[int, int], index: int) -> float:
    """Godot's [fade]: 1 before its first character, down to 0 over its length."""
    first, length = fade
    return max(0.0, min(1.0, 1.0 - (index - first) / float(length)))


def draw_lines(renderer: Renderer, laid: RichLayout, origin: tuple[float, float],
               band: tuple[float, float] | range, *, reveal: int, time: float,
               link: int = BODY, link_color: Color | None = None,
               underline_links: bool = True, animated: bool | None = None) -> None:
    """Draw the lines of `laid` that overlap `band`.

    Args:
        renderer: where to draw.
        laid: the layout.
        origin: window pixels of the block's top-left corner.
        band: (top, bottom) in the block's pixels, or a range of line numbers.
        reveal: how many characters are shown (those from this index on are not).
        time: seconds, for the effects.
        link: BODY for every piece but the links', else the index of the one link drawn.
        link_color: the colour of link text (the link's state), None for the style's.
        underline_links: whether link text is underlined.
        animated: True: only the pieces that move ([wave], [shake]); False: only those
            that do not; None: both.
    """
    block = laid.block
    numbers = band if isinstance(band, range) else block.lines_between(*band)
    for number in numbers:
        line = block.lines[number]
        if line.start >= reveal:
            break
        for piece in line.pieces:
            form: Format = piece.style.extra or PLAIN
            if (form.link is None) != (link == BODY) or (link != BODY and form.link != link):
                continue
            if animated is not None and form.animated != animated:
                continue
            start = line.offset + piece.start
            if start >= reveal:
                continue
            color = link_color if form.link is not None and link_color is not None \
                else piece.style.color
            _draw_piece(renderer, laid, line, piece, form, origin, reveal, time,
                        color or (1.0, 1.0, 1.0, 1.0),
                        underline_links and form.link is not None)


def shown_lines(laid: RichLayout, band: tuple[float, float], reveal: int) -> tuple[range, range]:
    """The lines of `band` split in two: those wholly shown by the reveal, then the rest
    (the one it is typing, and those after it)."""
    block = laid.block
    numbers = block.lines_between(*band)
    split = numbers.start
    while split < numbers.stop and block.lines[split].end <= reveal and \
            (split + 1 >= len(block.lines) or block.lines[split + 1].start <= reveal):
        split += 1
    return range(numbers.start, split), range(split, numbers.stop)


class TypedLine:
    """The line a reveal is typing, recorded once whole, shown up to the reveal per frame.

    Its quads are recorded as the line is drawn when wholly shown, each tagged with the
    text index of its glyph's cluster; a frame keeps those before the reveal. Typing on
    costs a mask, not a layout, a shaping and a template per partial word; the glyphs
    stand where they stand once the line is whole (no shift as a word completes).

    Attributes:
        quads: the line's body quads, wholly shown.
        keys: per quad, the first text index of its glyph's cluster.
    """

    __slots__ = ("keys", "quads")

    def __init__(self, quads: np.ndarray, keys: np.ndarray) -> None:
        self.quads = quads
        self.keys = keys

    def shown(self, reveal: int) -> QuadList:
        """The quads of the clusters before `reveal` (those the reveal has typed)."""
        shown = self.keys < reveal
        return QuadList(self.quads if shown.all() else self.quads[shown])


def typed_line(renderer: Renderer, laid: RichLayout, number: int) -> TypedLine | None:
    """Line `number`'s body recorded whole, for `TypedLine.shown`; None when the renderer
    does not record quads or the line has what a cut changes besides glyphs (underline,
    strikethrough, images, fades, effects): those are drawn by `draw_lines` each frame."""
    renderer.begin_recording()  # what this renderer records (nothing drawn yet)
    if not isinstance(renderer.end_recording(), QuadList):
        return None
    line = laid.block.lines[number]
    pieces = []
    for piece in line.pieces:
        form: Format = piece.style.extra or PLAIN
        if form.link is not None:
            continue  # each link draws itself
        if piece.box is not None or form.underline or form.strike or form.animated \
                or form.fade is not None:
            return None
        if piece.ids:
            pieces.append(piece)
    arrays: list[np.ndarray] = []
    keys: list[np.ndarray] = []
    for piece in pieces:
        renderer.begin_recording()
        try:
            draw_piece(renderer, laid.block, line, piece, (0.0, 0.0),
                       piece.style.color or (1.0, 1.0, 1.0, 1.0))
        finally:
            drawing = renderer.end_recording()
        if isinstance(drawing, QuadList) and len(drawing):
            arrays.append(drawing.quads)
            keys.append(_cluster_keys(line, piece, drawing.quads))
    if not arrays:
        return TypedLine(np.zeros((0, QUAD_FLOATS), np.float32), np.zeros(0, np.intp))
    quads = np.concatenate(arrays)
    quads.setflags(write=False)  # replayed by reference: nothing may change it
    return TypedLine(quads, np.concatenate(keys))


def _cluster_keys(line: Line, piece: Piece, quads: np.ndarray) -> np.ndarray:
    """Per quad of `piece`, its cluster's first text index: the glyph whose advance holds
    the quad's middle (glyph bitmaps overhang their advance, never by half of it)."""
    left = line.x + piece.x
    lefts = left + np.asarray(piece.pens, np.float64) / 64.0
    order = np.argsort(lefts, kind="stable")
    middles = quads[:, X].astype(np.float64) + quads[:, W] / 2.0
    glyph = np.searchsorted(lefts[order], middles, side="right") - 1
    glyph = order[np.clip(glyph, 0, len(order) - 1)]
    return line.offset + np.asarray(piece.clusters, np.intp)[glyph]


def _draw_piece(renderer: Renderer, laid: RichLayout, line: Line, piece: Piece, form: Format,
                origin: tuple[float, float], reveal: int, time: float, color: Color,
                link_underline: bool) -> None:
    ox, oy = origin
    start = line.offset + piece.start
    end = line.offset + piece.end
    left = ox + line.x + piece.x
    baseline = oy + line.baseline
    if piece.box is not None:
        picture = laid.picture(piece.box)
        top = baseline - piece.box.above
        rect = (round(left), round(top), piece.box.width, piece.box.height)
        if picture is not None:
            renderer.image(picture, rect)
        else:
            renderer.border_rect(rect, color, 1.0)
        return
    cut = end > reveal
    clusters = None
    if cut or form.animated or form.fade is not None:
        clusters = [cluster for cluster in line.clusters()
                    if start <= cluster[2] < end and cluster[2] < reveal]
        if not clusters:
            return
    if form.animated or form.fade is not None:
        _draw_clusters(renderer, laid, line, piece, form, (ox, baseline), clusters or [],
                       time, color)
    elif cut and clusters:
        _draw_typed(renderer, laid, line, piece, origin, clusters, color)
    else:
        draw_piece(renderer, laid.block, line, piece, origin, color)
    if form.underline or form.strike or link_underline:
        _decorate(renderer, piece, form, left, baseline, ox, clusters, color, link_underline)


def _draw_typed(renderer: Renderer, laid: RichLayout, line: Line, piece: Piece,
                origin: tuple[float, float], clusters: list[tuple[float, float, int, int, bool]],
                color: Color) -> None:
    """A piece the reveal is typing: its shown clusters as texts of their own, the whole
    words in one (the same text frame after frame, drawn from caches) and the word being
    typed in another. No clip: one that moved every frame would have the software
    renderer repaint everything drawn after it."""
    text = laid.block.text
    stop = max(cluster[3] for cluster in clusters)
    start = line.offset + piece.start
    word = max(start, text.rfind(" ", start, stop) + 1)
    for low, high in ((start, word), (word, stop)):
        shown = [cluster for cluster in clusters if low <= cluster[2] < high]
        if shown:
            draw_piece(renderer, laid.block, line, piece, origin, color, stop=high,
                       left=min(cluster[0] for cluster in shown), first=low)


def _draw_clusters(renderer: Renderer, laid: RichLayout, line: Line, piece: Piece,
                   form: Format, origin: tuple[float, float],
                   clusters: list[tuple[float, float, int, int, bool]], time: float,
                   color: Color) -> None:
    """Each cluster on its own: moved by a wave or shake, faded by a fade."""
    ox, baseline = origin
    font = piece.font or piece.style.font
    size = piece.style.size
    ascender = font.metrics(size).ascender
    text = laid.block.text
    direction = "rtl" if piece.rtl else "ltr"
    for left, _right, start, end, _rtl in clusters:
        shown = text[start:end]
        if shown.isspace():
            continue
        dx = dy = 0.0
        if form.wave is not None:
            dy += wave_offset(form.wave[0], form.wave[1], time, left)
        if form.shake is not None:
            sx, sy = shake_offset(form.shake[0], form.shake[1], time, start)
            dx += sx
            dy += sy
        tint = color
        if form.fade is not None:
            alpha = fade_alpha(form.fade, start)
            if alpha <= 0.0:
                continue
            tint = (color[0], color[1], color[2], color[3] * alpha)
        renderer.text(shown, (round(ox + left + dx), round(baseline - ascender + dy)),
                      font=font, size=size, color=tint, direction=direction)


def _decorate(renderer: Renderer, piece: Piece, form: Format, left: float, baseline: float,
              ox: float, clusters: list[tuple[float, float, int, int, bool]] | None,
              color: Color, link_underline: bool) -> None:
    if clusters:
        low = ox + min(cluster[0] for cluster in clusters)
        high = ox + max(cluster[1] for cluster in clusters)
    else:
        low, high = left, left + piece.width
    decor = Decor(piece.style.size)
    width = high - low
    if width <= 0:
        return
    if form.underline or link_underline:
        renderer.fill_rect((round(low), round(baseline) + decor.under, round(width),
                            decor.thickness), color)
    if form.strike:
        renderer.fill_rect((round(low), round(baseline) + decor.strike, round(width),
                            decor.thickness), color)


__all__ = ["BODY", "Decor", "TypedLine", "draw_lines", "fade_alpha", "shake_offset", "shown_lines",
           "typed_line", "wave_offset"]
