"""Spacer: empty room in a layout box (a fixed gap, or a share of the spare room)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from guikit.gui.component import Component
from guikit.gui.kit import real

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.theme import Theme


class Spacer(Component):
    """Takes room in a VBox, HBox or Grid and draws nothing.

    Args:
        width: preferred width in pixels.
        height: preferred height in pixels.
        expand: share of the box's spare room along its axis (0: only the fixed size).

    Raises:
        TypeError: when a side is not a number.
        ValueError: naming the side when it is negative, NaN or infinite (use `expand`
            for a spacer that takes whatever room there is).
    """

    family = "layout"

    def __init__(self, width: float = 0.0, height: float = 0.0, *, expand: float = 0.0,
                 min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        sides = (real(width, "Spacer width"), real(height, "Spacer height"))
        for name, side in zip(("width", "height"), sides, strict=True):
            if side < 0:
                raise ValueError(f"Spacer {name} must not be negative, got {side:g}")
        super().__init__(size=sides, min_size=min_size, max_size=max_size)
        self.expand = expand

    @property
    def is_selectable(self) -> bool:
        """Always False."""
        return False

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The given width and height."""
        return self._size

    def draw(self, renderer: Renderer) -> None:
        """Nothing: a spacer is only room."""

    def __repr__(self) -> str:
        return f"<Spacer {self._size[0]:g} x {self._size[1]:g}>"
