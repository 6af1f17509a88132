"""Drawing laid-out text through a renderer, one piece at a time (RichText and TextArea).

A piece of a `guikit.text.layout.Line` is one font, one style and one direction,
so it is drawn as the text it is, at the place the layout gave it: its left edge
at ``line.x + piece.x`` and its font's ascender above the line's baseline (a
fallback font's piece stands on the same baseline as the rest). Both renderers
draw a piece alike. Inline boxes are not drawn here (the widget knows what they
hold).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.text.layout import Line, Piece, TextBlock
    from guikit.theme import Color


def draw_piece(renderer: Renderer, block: TextBlock, line: Line, piece: Piece,
               origin: tuple[float, float], color: Color, *, first: int | None = None,
               stop: int | None = None, left: float | None = None) -> None:
    """Draw one text piece of `line` with the block's top-left corner at `origin`.

    Args:
        first, stop: draw only the piece's characters first..stop-1 (indices in the
            block's text: a reveal typing it out), at `left` (pixels from the block's
            left edge where the leftmost of those clusters is on screen).
    """
    start = line.offset + piece.start if first is None else first
    text = block.text[start:line.offset + piece.end if stop is None else stop]
    if not text or text.isspace():
        return
    font = piece.font or piece.style.font
    size = piece.style.size
    ox, oy = origin
    top = round(oy + line.baseline - font.metrics(size).ascender)
    # A left-to-right piece at level 0 holds no right-to-left letter: "auto" finds its
    # direction without the marks a forced direction adds (a regex per call).
    direction = "rtl" if piece.rtl else ("auto" if piece.level == 0 else "ltr")
    x = line.x + piece.x if left is None else left
    renderer.text(text, (round(ox + x), top), font=font, size=size, color=color,
                  direction=direction)


def draw_line(renderer: Renderer, block: TextBlock, line: Line, origin: tuple[float, float],
              color: Color) -> None:
    """Draw every text piece of `line` in one colour."""
    for piece in line.pieces:
        if piece.box is None:
            draw_piece(renderer, block, line, piece, origin, color)


__all__ = ["draw_line", "draw_piece"]
