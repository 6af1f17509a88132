"""Layout containers: VBox and HBox stack their children, Grid puts them in cells.

Each one sizes itself from its children's preferred sizes (plus spacing and
padding) unless given a size, and places them on every layout pass that
something changed for: a caption change re-arranges the caption's box (and its
ancestors while their own preferred size follows), never the untouched boxes
beside it.

Alignment across the axis (`align`, or a child's own `align`): "start",
"center", "end" or "stretch". Along the axis, spare room goes to children with
`expand` > 0 in proportion (within their `max_size`), else `justify` places the
run at the "start", "center" or "end".

Overflow: when the children need more room than a fixed-size box has, they keep
their preferred sizes and run past the box's far edge (start-justified, nothing
is shrunk, no size goes negative); stretch across the axis never goes below 0.
Directional navigation in these boxes is geometric (see `guikit.gui.focus`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from guikit.errors import shown
from guikit.gui.component import Component
from guikit.gui.container import DEFAULT_KEYS, ComponentT, Container, NavigationKeys
from guikit.gui.properties import Observable

if TYPE_CHECKING:
    from guikit.input.actions import UIActions
    from guikit.theme import Theme


ALIGNS = ("start", "center", "end", "stretch")
JUSTIFIES = ("start", "center", "end")

Insets = tuple[float, float, float, float]


def _align(value: str) -> str:
    name = str(value).lower().replace("centre", "center")
    if name not in ALIGNS:
        raise ValueError(f"unknown align {value!r}; known: {', '.join(ALIGNS)}")
    return name


def _justify(value: str) -> str:
    name = str(value).lower().replace("centre", "center")
    if name not in JUSTIFIES:
        raise ValueError(f"unknown justify {value!r}; known: {', '.join(JUSTIFIES)}")
    return name


def _insets(value: float | tuple[float, ...]) -> Insets:
    """Padding as (left, top, right, bottom) from a number, (x, y) or four numbers."""
    try:
        if isinstance(value, int | float):
            values: tuple[float, ...] = (float(value),) * 4
        else:
            values = tuple(float(v) for v in value)
            if len(values) == 2:
                values = (values[0], values[1], values[0], values[1])
    except (TypeError, ValueError, OverflowError):
        values = ()
    if len(values) != 4 or not all(0 <= v < math.inf for v in values):
        raise ValueError(f"padding must be a number, (x, y) or (left, top, right, bottom), "
                         f"each finite and none negative; got {shown(value)}")
    return values[0], values[1], values[2], values[3]


def _spacing(value: float) -> float:
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not 0 <= number < math.inf:
        raise ValueError(f"spacing must be a finite number >= 0, got {shown(value)}")
    return number


def _child_align(value: str | tuple[str, str] | None) -> str | tuple[str, str] | None:
    """A child's own alignment: one name for both axes, or (across x, down y)."""
    if value is None:
        return None
    if isinstance(value, tuple | list):
        if len(value) != 2:
            raise ValueError(f"align is a name or (x, y) names, got {value!r}")
        return _align(value[0]), _align(value[1])
    return _align(value)


def _axis_align(value: str | None) -> str | None:
    return None if value is None else _align(value)


def _gap_pair(value: float | tuple[float, float]) -> tuple[float, float]:
    pair = (value, value) if isinstance(value, int | float) else tuple(value)
    if len(pair) != 2:
        raise ValueError(f"Grid spacing must be a number or (across, down), got {value!r}")
    return _spacing(pair[0]), _spacing(pair[1])


class LayoutBox(Container):
    """Base of the layout containers: spacing, padding, alignment, own size from children.

    Args:
        spacing: pixels between neighbouring children.
        padding: inside margin: a number, (x, y) or (left, top, right, bottom).
        align: how children sit across the axis ("start", "center", "end", "stretch").
        justify: where the run of children sits along the axis when there is spare room
            and no child expands ("start", "center", "end").
        size: a fixed (width, height); None sizes the box from its children.
        anchor: where the parent (or, for a root, the window) places the box; see
            `guikit.gui.component.ANCHORS`.
        anchor_offset: (dx, dy) added to the anchored position.
        position, keys, actions, theme, visible, enabled, min_size, max_size: as for
            Container.
    """

    sequential_navigation = False
    spacing = Observable(0.0, convert=_spacing, layout=True, redraw=False,
                         doc="Pixels between neighbouring children.")
    padding = Observable((0.0, 0.0, 0.0, 0.0), convert=_insets, layout=True, redraw=False,
                         doc="Inside margin (left, top, right, bottom).")
    align = Observable("start", convert=_align, layout=True, redraw=False,
                       doc="Cross-axis alignment of the children.")
    justify = Observable("start", convert=_justify, layout=True, redraw=False,
                         doc="Where the children sit along the axis when there is room.")
    # The values behind the Observables, which layout reads directly.
    _spacing: float
    _padding: Insets
    _align: str
    _justify: str

    def __init__(
        self,
        *,
        spacing: float = 0.0,
        padding: float | tuple[float, ...] = 0.0,
        align: str = "start",
        justify: str = "start",
        size: tuple[float, float] | None = None,
        anchor: str | None = None,
        anchor_offset: tuple[float, float] = (0.0, 0.0),
        position: tuple[float, float] = (0.0, 0.0),
        keys: NavigationKeys = DEFAULT_KEYS,
        actions: UIActions | None = None,
        theme: Theme | None = None,
        visible: bool = True,
        enabled: bool = True,
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
        layout_direction: str = "inherit",
    ) -> None:
        super().__init__(position=position, size=size, keys=keys, actions=actions,
                         theme=theme, visible=visible, enabled=enabled, min_size=min_size,
                         max_size=max_size, layout_direction=layout_direction)
        self.spacing = spacing
        self.padding = padding
        self.align = align
        self.justify = justify
        self.anchor = anchor
        self.anchor_offset = anchor_offset

    def pack(self, component: ComponentT, *, expand: float | None = None,
             align: str | tuple[str, str] | None = None) -> ComponentT:
        """Add a child, optionally with its layout options.

        Args:
            component: the child.
            expand: its share of spare room along the axis (sets `component.expand`).
            align: its own alignment (sets `component.align_self`): one of ALIGNS, or
                (x, y) names; a stack uses the one across its axis, a Grid both.
        """
        if expand is not None:
            component.expand = expand
        if align is not None:
            component.align_self = _child_align(align)
        return super().pack(component)

    def _layout_affected_by(self, child: Component) -> bool:
        return True

    def _sized_by_children(self) -> bool:
        return not self._size_given

    def _laid_out(self) -> list[Component]:
        return [child for child in self._children if child._visible]

    def _mirrored_children(self) -> list[Component]:
        return self._laid_out()

    def content_insets(self, theme: Theme) -> Insets:
        """(left, top, right, bottom) between the box's edge and its children."""
        return self._padding

    def _child_align_of(self, child: Component, axis: int) -> str:
        """How `child` sits along `axis` (0: x, 1: y): its own align, else the box's."""
        own = child._align_self
        if own is None:
            return self._align
        return own[axis] if isinstance(own, tuple) else own


class _Stack(LayoutBox):
    """VBox and HBox: children in a row along `_axis` (0: x, 1: y)."""

    _axis = 1

    def measure(self, theme: Theme) -> tuple[float, float]:
        """Children's preferred sizes summed along the axis, the largest across, plus
        spacing and padding."""
        axis = self._axis
        children = self._laid_out()
        sizes = [child.preferred_size for child in children]
        along = sum(size[axis] for size in sizes) + self._spacing * max(0, len(sizes) - 1)
        across = max((size[1 - axis] for size in sizes), default=0.0)
        left, top, right, bottom = self.content_insets(theme)
        if axis == 1:
            return across + left + right, along + top + bottom
        return along + left + right, across + top + bottom

    def arrange(self) -> None:
        """Place the children one after another along the axis."""
        axis = self._axis
        theme = self.layout_theme
        left, top, right, bottom = self.content_insets(theme)
        width, height = self._size
        inner = (max(0.0, width - left - right), max(0.0, height - top - bottom))
        origin = (left, top)
        children = self._laid_out()
        sizes = [list(child.preferred_size) for child in children]
        used = sum(size[axis] for size in sizes) + self._spacing * max(0, len(sizes) - 1)
        spare = inner[axis] - used
        cursor = origin[axis]
        if spare > 0:
            spare = _share(children, sizes, axis, spare)
            if spare > 0 and self._justify != "start":
                cursor += spare if self._justify == "end" else spare / 2.0
        for child, size in zip(children, sizes, strict=True):
            across_room = inner[1 - axis]
            mode = self._child_align_of(child, 1 - axis)
            extent = size[1 - axis]
            if mode == "stretch":
                extent = max(0.0, min(across_room, child._max_size[1 - axis]))
                extent = max(extent, child._min_size[1 - axis])
            offset = origin[1 - axis] + _place(mode, across_room, extent)
            along = size[axis]
            if axis == 1:
                child._apply_rect(round(offset), round(cursor), round(extent), round(along))
            else:
                child._apply_rect(round(cursor), round(offset), round(along), round(extent))
            cursor += along + self._spacing


def _share(children: list[Component], sizes: list[list[float]], axis: int, spare: float) -> float:
    """Give spare room to expanding children by weight (within max sizes); what is left."""
    for _ in range(len(children)):
        weights = [(i, child._expand) for i, child in enumerate(children)
                   if child._expand > 0 and sizes[i][axis] < child._max_size[axis]]
        total = sum(weight for _, weight in weights)
        if total <= 0 or spare <= 0.5:
            break
        given = 0.0
        for i, weight in weights:
            room = children[i]._max_size[axis] - sizes[i][axis]
            extra = min(room, spare * weight / total)
            sizes[i][axis] += extra
            given += extra
        spare -= given
    return spare


def _place(mode: str, room: float, extent: float) -> float:
    if mode == "center":
        return max(0.0, (room - extent) / 2.0)
    if mode == "end":
        return max(0.0, room - extent)
    return 0.0


class VBox(_Stack):
    """Children stacked top to bottom. See LayoutBox for the arguments."""

    _axis = 1


class HBox(_Stack):
    """Children side by side, left to right. See LayoutBox for the arguments."""

    _axis = 0


class Grid(LayoutBox):
    """Children in rows of `columns` cells, filled left to right, top to bottom.

    A column is as wide as its widest child and a row as tall as its tallest; spare
    room goes to columns (rows) holding a child with `expand` > 0, evenly. Each child
    sits in its cell by its own `align_self` (a name for both axes, or (x, y) names),
    else by the grid's `align_x` / `align_y`, which default to `align`: labels can be
    left-aligned and vertically centred at once (``align_x="start", align_y="center"``).

    Args:
        columns: cells per row (at least 1).
        spacing: pixels between cells: a number, or (across, down).
        align_x: how cells place their child across (None: `align`).
        align_y: how cells place their child down (None: `align`).
        others: as for LayoutBox.
    """

    # A Grid's spacing is a pair where a stack's is one number: the one name keeps the one
    # idea (the pixels between children), so the type differs from LayoutBox's.
    spacing = Observable((0.0, 0.0), convert=_gap_pair, layout=True,  # type: ignore[assignment]
                         redraw=False, doc="(across, down) pixels between cells.")

    align_x = Observable[str | None](None, convert=_axis_align, layout=True, redraw=False,
                                     doc="How cells place their child across (None: align).")
    align_y = Observable[str | None](None, convert=_axis_align, layout=True, redraw=False,
                                     doc="How cells place their child down (None: align).")
    _align_x: str | None
    _align_y: str | None

    def __init__(self, columns: int = 2, *, spacing: float | tuple[float, float] = 0.0,
                 align_x: str | None = None, align_y: str | None = None,
                 **options: Any) -> None:
        if isinstance(columns, bool) or not isinstance(columns, int) or columns < 1:
            raise ValueError(f"a Grid needs columns >= 1, got {shown(columns)}")
        self._columns = columns
        super().__init__(**options)
        self.spacing = spacing  # a pair here (LayoutBox takes one number)
        self.align_x = align_x
        self.align_y = align_y

    @property
    def _gap(self) -> tuple[float, float]:
        gap: tuple[float, float] = self._spacing  # type: ignore[assignment]
        return gap

    def _child_align_of(self, child: Component, axis: int) -> str:
        own = child._align_self
        if own is not None:
            return own[axis] if isinstance(own, tuple) else own
        box = self._align_x if axis == 0 else self._align_y
        return box if box is not None else self._align

    @property
    def columns(self) -> int:
        """Cells per row."""
        return self._columns

    def _tracks(self) -> tuple[list[Component], list[float], list[float]]:
        children = self._laid_out()
        columns = self._columns
        rows = (len(children) + columns - 1) // columns
        # Only the columns that hold a child exist: Grid(10**9) with one child has one
        # (a list per declared column ran out of memory). Empty columns take no room.
        widths = [0.0] * min(columns, len(children))
        heights = [0.0] * rows
        for index, child in enumerate(children):
            width, height = child.preferred_size
            row, column = divmod(index, columns)
            widths[column] = max(widths[column], width)
            heights[row] = max(heights[row], height)
        return children, widths, heights

    def measure(self, theme: Theme) -> tuple[float, float]:
        """Column widths and row heights summed, plus spacing and padding."""
        _, widths, heights = self._tracks()
        gap_x, gap_y = self._gap
        left, top, right, bottom = self.content_insets(theme)
        width = sum(widths) + gap_x * max(0, len(widths) - 1) if heights else 0.0
        height = sum(heights) + gap_y * max(0, len(heights) - 1)
        return width + left + right, height + top + bottom

    def arrange(self) -> None:
        """Place each child in its cell."""
        children, widths, heights = self._tracks()
        if not children:
            return
        columns = self._columns
        gap_x, gap_y = self._gap
        left, top, right, bottom = self.content_insets(self.layout_theme)
        width, height = self._size
        _grow(widths, children, lambda i: i % columns,
              width - left - right - sum(widths) - gap_x * (len(widths) - 1))
        _grow(heights, children, lambda i: i // columns,
              height - top - bottom - sum(heights) - gap_y * (len(heights) - 1))
        xs = _starts(left, widths, gap_x)
        ys = _starts(top, heights, gap_y)
        for index, child in enumerate(children):
            row, column = divmod(index, columns)
            mode_x = self._child_align_of(child, 0)
            mode_y = self._child_align_of(child, 1)
            pref_w, pref_h = child.preferred_size
            cell_w, cell_h = widths[column], heights[row]
            w = cell_w if mode_x == "stretch" else min(pref_w, cell_w)
            h = cell_h if mode_y == "stretch" else min(pref_h, cell_h)
            w = max(child._min_size[0], min(w, child._max_size[0]))
            h = max(child._min_size[1], min(h, child._max_size[1]))
            x = xs[column] + _place(mode_x, cell_w, w)
            y = ys[row] + _place(mode_y, cell_h, h)
            child._apply_rect(round(x), round(y), round(w), round(h))


def _grow(tracks: list[float], children: list[Component], track_of: Callable[[int], int],
          spare: float) -> None:
    """Share spare room evenly among tracks holding an expanding child."""
    if spare <= 0:
        return
    growing = sorted({track_of(i) for i, child in enumerate(children) if child._expand > 0})
    for track in growing:
        tracks[track] += spare / len(growing)


def _starts(first: float, tracks: list[float], gap: float) -> list[float]:
    starts = []
    cursor = first
    for extent in tracks:
        starts.append(cursor)
        cursor += extent + gap
    return starts




class FormRow(HBox):
    """A form's row: a name (the first child), then its controls side by side.

    Stacked (`stacked`, or `fit_width` finding the row wider than the room), the name
    sits on its own line and the controls in a line under it, both from the start
    side: how a settings page fits a narrow window (or a longer language) without
    cutting a name off or letting a control run out of the page. A right-to-left
    layout mirrors both lines, as it mirrors an HBox.

    Args:
        stacked: the name above the controls (False: side by side, as an HBox).
        line_gap: pixels between the name's line and the controls' when stacked.
        **options: as for HBox (spacing between the controls, padding, align, ...).
    """

    stacked = Observable(False, convert=bool, layout=True, redraw=False,
                         doc="Whether the name sits above the controls (a narrow room).")
    line_gap = Observable(0.0, convert=_spacing, layout=True, redraw=False,
                          doc="Pixels between the name's line and the controls' line.")
    _stacked: bool
    _line_gap: float

    def __init__(self, *, stacked: bool = False, line_gap: float = 0.0, **options: Any) -> None:
        super().__init__(**options)
        self.stacked = stacked
        self.line_gap = line_gap

    def side_by_side_width(self) -> float:
        """The width the row needs with its name beside its controls (padding included)."""
        sizes = [child.preferred_size[0] for child in self._laid_out()]
        left, _top, right, _bottom = self._padding
        return sum(sizes) + self._spacing * max(0, len(sizes) - 1) + left + right

    def fit_width(self, width: float) -> bool:
        """Stack the row when `width` pixels cannot hold it side by side; whether it did."""
        self.stacked = self.side_by_side_width() > width
        return self._stacked

    def _lines(self) -> tuple[list[Component], list[Component]]:
        children = self._laid_out()
        return children[:1], children[1:]

    def measure(self, theme: Theme) -> tuple[float, float]:
        """As an HBox; stacked, the name's line over the controls' line."""
        if not self._stacked:
            return super().measure(theme)
        name, controls = self._lines()
        name_w, name_h = name[0].preferred_size if name else (0.0, 0.0)
        sizes = [child.preferred_size for child in controls]
        controls_w = sum(w for w, _h in sizes) + self._spacing * max(0, len(sizes) - 1)
        controls_h = max((h for _w, h in sizes), default=0.0)
        gap = self._line_gap if name and controls else 0.0
        left, top, right, bottom = self.content_insets(theme)
        return (max(name_w, controls_w) + left + right,
                name_h + gap + controls_h + top + bottom)

    def arrange(self) -> None:
        """As an HBox; stacked, the name from the start, the controls in a line under it
        (each centred across that line, as `align` says)."""
        if not self._stacked:
            super().arrange()
            return
        left, top, _right, _bottom = self.content_insets(self.layout_theme)
        name, controls = self._lines()
        y = top
        if name:
            width, height = name[0].preferred_size
            name[0]._apply_rect(round(left), round(y), round(width), round(height))
            y += height + (self._line_gap if controls else 0.0)
        sizes = [child.preferred_size for child in controls]
        line_h = max((h for _w, h in sizes), default=0.0)
        x = left
        for child, (width, height) in zip(controls, sizes, strict=True):
            offset = _place(self._child_align_of(child, 1), line_h, height)
            child._apply_rect(round(x), round(y + offset), round(width), round(height))
            x += width + self._spacing


__all__ = ["ALIGNS", "JUSTIFIES", "FormRow", "Grid", "HBox", "LayoutBox", "VBox"]
