"""Right-to-left layouts: which way a container runs, and mirroring what it placed.

Every container has a `layout_direction`: "inherit" (the default) takes its
parent's, and the top of a tree takes the current language's
(`guikit.i18n.direction()`: "rtl" for Arabic, Hebrew, Persian, Urdu...).
"rtl" or "ltr" on a container decides for it and everything inside it that
inherits: ``layout_direction="ltr"`` keeps the 3D view's HUD numbers or a
phone-number field unmirrored under an Arabic UI.

In a right-to-left container, what layout places is mirrored across the
container's box once `arrange` has placed it: HBox and Grid run from the right
("start" means the right edge, the first child or column is the rightmost),
VBox aligns "start" to the right, and a plain Container's anchored children
swap sides (top_left becomes top_right, with the offset mirrored). Children a
plain Container leaves where they were put (hand-placed positions) stay put:
their position is the program's own. Navigation by geometry follows what is on
screen by itself; Slider and ProgressBar fill from the right; Tabs run from the
right.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

from guikit.errors import shown
from guikit.i18n import localizer

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container

DIRECTIONS = ("inherit", "ltr", "rtl")
"""The values of `Container.layout_direction`."""


def checked_direction(value: object) -> str:
    """`value` as a layout direction.

    Raises:
        ValueError: naming the value and the known directions.
    """
    if value not in DIRECTIONS:
        raise ValueError(f"layout_direction must be one of {', '.join(DIRECTIONS)}, got "
                         f"{shown(value)}")
    return str(value)


def direction_of(component: Component) -> str:
    """"ltr" or "rtl": the nearest container's own direction up from `component` (itself
    when it is a container), else the current language's."""
    node: Component | None = component
    while node is not None:
        own = getattr(node, "_layout_direction", "inherit")
        if own != "inherit":
            return own
        node = node.parent
    return localizer.default.direction()


def mirror_placed(container: Container, placed: list[Component]) -> None:
    """Mirror the children `arrange` just placed across the container's box (or, for a top
    of size 0 x 0, across the window it anchors in)."""
    area = container._anchor_area()
    if area is None:
        return
    left, width = area[0], area[2]
    for child in placed:
        x, y = child._position
        child_width, child_height = child._size
        child._apply_rect(2 * left + width - x - child_width, y, child_width, child_height)


def relayout_tree(top: Container) -> None:
    """Arrange every container of `top`'s tree again (its direction changed)."""
    stack: list[Component] = [top]
    while stack:
        node = stack.pop()
        if node.is_container:
            box = cast("Container", node)
            box._layout_dirty = True
            box._subtree_dirty = True
            stack.extend(box._children)


__all__ = ["DIRECTIONS", "checked_direction", "direction_of", "mirror_placed", "relayout_tree"]
