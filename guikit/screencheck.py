"""Player's-eye checks of a screen: what is drawn must fit the window, not overlap, not be cut.

A screen is looked at two ways, and both are what the player sees rather than what
the code meant:

- its **widget trees** (`widget_boxes`): every visible widget's rectangle, whether
  it is interactive, the panel it sits on and the scroll view it is seen through;
- its **drawing** (`ProbeRenderer`): every text, fill and image the screen drew, at
  its rectangle in window pixels and with the clip it was drawn under. It draws
  nothing: states draw onto it exactly as onto the GL renderer, so custom-drawn
  text (a HUD readout, a table row) is seen as well as widgets.

`find_problems` applies the rules below to the layers of a screen (the states
drawn bottom to top, each with its popups) and returns one line per problem,
naming the layer, the widget or text and the rectangles:

- every drawn widget lies inside the window, at least `margin` pixels from its
  edges (a button flush against the bottom edge reads as cut off);
- inside the panel it sits on (a Panel, a Dialog, a list), and horizontally inside
  the scroll view it is seen through (nothing scrolls sideways);
- no two interactive widgets overlap, nor two drawn leaf widgets of one layer;
- a layer that is not modal (a pause menu over the game's HUD) covers none of the
  widgets of the layers below it; a modal one (a dialog and its veil) may;
- no text is cut by its clip (a button's padding, a list's frame), except
  vertically by a scroll view that shows part of a row; no text leaves the window;
- no text of any layer is drawn over a layer's scene rectangle (a debug inset in the
  3D view) or within `margin` pixels of it: a layer above may cover the view, but a
  heading beside an inset reads as crowded into it.

`edge_problems` is the pixel rule: the band along the window's edges holds what a
reference frame (the screen's background alone) holds there.

Typical use, with a state stack whose states have `widget_roots()`::

    probe = ProbeRenderer(theme=app.renderer.theme)
    problems = find_problems(look_at(stack.states, probe, size), size, drawn=probe.drawn)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from guikit.render.base import Renderer

if TYPE_CHECKING:
    import numpy as np

    from guikit.gui.component import Component
    from guikit.resources import Picture
    from guikit.text.font import Font
    from guikit.theme import Color, Theme

Rect = tuple[float, float, float, float]
"""(x, y, width, height) in window pixels, y down."""

TOLERANCE = 0.5
"""Pixels a rectangle may pass an edge by: layouts round to half pixels."""


def default_margin(size: tuple[int, int]) -> int:
    """The least distance from the window's edges: 0.8 % of the shorter side, at least 2 px.

    6 pixels at 1280x720, 2 at 320x180, 17 at 3840x2160: enough that an edge
    reads as the widget's own, not as the window cutting it.
    """
    return max(2, round(min(size) * 0.008))


# -- rectangles ---------------------------------------------------------------------------------


def intersect(a: Rect, b: Rect) -> Rect | None:
    """The common part of two rectangles, or None when they share no area."""
    left, top = max(a[0], b[0]), max(a[1], b[1])
    right, bottom = min(a[0] + a[2], b[0] + b[2]), min(a[1] + a[3], b[1] + b[3])
    if right - left <= 0 or bottom - top <= 0:
        return None
    return left, top, right - left, bottom - top


def overlap_area(a: Rect, b: Rect) -> float:
    """The area two rectangles share (0 when they only touch)."""
    common = intersect(a, b)
    return 0.0 if common is None else common[2] * common[3]


def inside(inner: Rect, outer: Rect, tolerance: float = TOLERANCE) -> bool:
    """Whether `inner` lies within `outer` (give or take `tolerance` pixels)."""
    return (inner[0] >= outer[0] - tolerance and inner[1] >= outer[1] - tolerance
            and inner[0] + inner[2] <= outer[0] + outer[2] + tolerance
            and inner[1] + inner[3] <= outer[1] + outer[3] + tolerance)


def _rect(rect: Sequence[float]) -> Rect:
    return float(rect[0]), float(rect[1]), float(rect[2]), float(rect[3])


def _fmt(rect: Rect | None) -> str:
    if rect is None:
        return "(none)"
    return "(" + ", ".join(f"{v:.0f}" for v in rect) + ")"


# -- the drawing ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Drawn:
    """One thing a screen drew, in window pixels.

    Attributes:
        kind: "text", "fill" or "image".
        rect: where (a text's advance width by its line boxes' height).
        clip: the clip it was drawn under (None: the whole window).
        layer: the layer the probe was drawing when it came (see `ProbeRenderer.layer`).
        text: the text, for "text".
        color: the fill's or the text's colour (None for an image).
        ink: for "text", the box its glyphs' bitmaps cover (None: no glyph): less than
            `rect` above and below (a font's ascender leaves room over its letters).
    """

    kind: str
    rect: Rect
    clip: Rect | None
    layer: str
    text: str = ""
    color: Color | None = None
    ink: Rect | None = None


class ProbeRenderer(Renderer):
    """A renderer that draws nothing and records where everything would go.

    States and widgets draw onto it as onto any renderer (it takes the theme they
    should be measured with); `drawn` then lists every text, fill and image of the
    frame at its absolute rectangle, with the clip in force. It makes no GL calls:
    `draws_3d` is False, and a state that draws a 3D view with GL directly skips it.

    Args:
        size: the frame's (width, height) in pixels.
        theme: the theme the widgets draw with (guikit's default when None).

    Attributes:
        layer: a name stamped on what is drawn from now on (set it before each state draws).
        drawn: what the current frame drew, in order.
    """

    draws_3d = False

    def __init__(self, size: tuple[int, int] = (1280, 720), theme: Theme | None = None) -> None:
        super().__init__(theme)
        self._frame_size = (int(size[0]), int(size[1]))
        self.layer = ""
        self.drawn: list[Drawn] = []
        self._clips: list[Rect | None] = []

    @property
    def size(self) -> tuple[int, int]:
        """The frame's size in pixels."""
        return self._frame_size

    def begin_frame(self, width: int, height: int) -> None:
        """Start a frame: forget what the last one drew."""
        if width < 1 or height < 1:
            raise ValueError(f"a frame must be at least 1x1 pixels, got {width}x{height}")
        self._frame_size = (int(width), int(height))
        self.drawn = []
        self._clips = []
        self.invalidate_caches()  # every container records again: each text is seen

    def end_frame(self) -> None:
        """Nothing to draw: the frame is the list."""
        if self._recordings:
            raise RuntimeError("end_frame() while a recording is still open")

    def flush(self) -> None:
        """Nothing is queued."""

    def release(self) -> None:
        """Nothing is held."""

    @property
    def _clip(self) -> Rect | None:
        return self._clips[-1] if self._clips else None

    def _draw_fill(self, rect: Rect, color: Color) -> None:
        self.drawn.append(Drawn("fill", _rect(rect), self._clip, self.layer, color=color))

    def _draw_image(self, image: Picture, rect: Rect, source: Rect | None, tint: Color) -> None:
        self.drawn.append(Drawn("image", _rect(rect), self._clip, self.layer))

    def _draw_text(self, text: str, position: tuple[float, float], font: Font, size: int,
                   color: Color) -> None:
        width, height = font.measure(text, size)
        x, y = float(position[0]), float(position[1])
        rect = (x, y, float(width), float(height))
        self.drawn.append(Drawn("text", rect, self._clip, self.layer, text=text, color=color,
                                ink=_ink(text, x, y, font, size)))

    def _push_clip(self, rect: Rect) -> None:
        current = self._clip
        clip = _rect(rect)
        if current is not None:
            clip = intersect(current, clip) or (clip[0], clip[1], 0.0, 0.0)
        self._clips.append(clip)

    def _pop_clip(self) -> None:
        if self._clips:
            self._clips.pop()

    def texts(self) -> list[Drawn]:
        """The texts drawn, in order."""
        return [item for item in self.drawn if item.kind == "text"]


def _ink(text: str, x: float, y: float, font: Font, size: int) -> Rect | None:
    """The box the glyphs of `text` drawn at (x, y) cover, in window pixels."""
    glyphs = font.layout(text, size).glyphs
    if not glyphs:
        return None
    left = min(glyph.x for glyph in glyphs)
    top = min(glyph.y for glyph in glyphs)
    right = max(glyph.x + glyph.width for glyph in glyphs)
    bottom = max(glyph.y + glyph.height for glyph in glyphs)
    return (x + left, y + top, float(right - left), float(bottom - top))


# -- the widget trees -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Box:
    """A visible widget as the screen shows it.

    Attributes:
        widget: the component.
        rect: its rectangle in window pixels.
        layer: the layer it belongs to.
        interactive: the player can focus or click it.
        leaf: it draws and holds no widgets (a label, a button, a slider, a list...).
        panel: the rectangle of the drawn container it sits on (a Panel, a Dialog), or None.
        view: the viewport of the scroll view it is seen through, or None.
    """

    widget: Any
    rect: Rect
    layer: str
    interactive: bool
    leaf: bool
    panel: Rect | None = None
    view: Rect | None = None
    ancestors: tuple[int, ...] = ()
    """The ids of the widgets it sits in (for telling a widget's own children apart)."""
    parts: tuple[Rect, ...] = ()
    """The pieces of `rect` it covers, in window pixels, when not all of it (its
    `fragments`: a link wrapped onto two lines); () for the whole rectangle."""

    @property
    def shown(self) -> Rect | None:
        """The part the player can see: the rectangle within its scroll view (None: none)."""
        return self.rect if self.view is None else intersect(self.rect, self.view)

    @property
    def shown_parts(self) -> tuple[Rect, ...]:
        """The pieces the player can see (`parts`, or the rectangle), within its view."""
        pieces = self.parts or (self.rect,)
        if self.view is None:
            return pieces
        return tuple(piece for piece in (intersect(p, self.view) for p in pieces)
                     if piece is not None)

    @property
    def name(self) -> str:
        """The widget's class and its text, as a problem report names it."""
        text = getattr(self.widget, "text", None)
        kind = type(self.widget).__name__
        return f"{kind} {text!r}" if isinstance(text, str) and text else kind


@dataclass
class Layer:
    """What one state (or one popup) puts on the screen.

    Attributes:
        name: shown in the problems ("pause", "pause/popup 1").
        boxes: its widgets.
        modal: it may cover the layers below (a dialog and its veil); a layer that is
            not modal must leave the widgets below it in view.
        extra: drawn rectangles that are no widget (a readout's panel), by name: checked
            like widgets.
        scene: rectangles drawn into the 3D view under the widgets (a debug inset), by
            name: they must stay in the window and clear of their own layer's widgets,
            but the layers above may cover them as they cover the view.
    """

    name: str
    boxes: list[Box] = field(default_factory=list)
    modal: bool = False
    extra: dict[str, Rect] = field(default_factory=dict)
    scene: dict[str, Rect] = field(default_factory=dict)


def _is_layout_only(widget: Any) -> bool:
    """A container that draws nothing of its own (VBox, HBox, Grid, Tabs), or a Spacer."""
    from guikit.gui.container import Container
    from guikit.gui.spacer import Spacer

    if isinstance(widget, Spacer):
        return True
    if isinstance(widget, Container):
        from guikit.gui.scroll_view import ScrollView

        if isinstance(widget, ScrollView):
            return False
        return type(widget).draw_background is Container.draw_background
    return False


def _children(widget: Any) -> Sequence[Any]:
    from guikit.gui.scroll_view import ScrollView

    if isinstance(widget, ScrollView):
        return (widget.content,)  # its focus target draws nothing
    return tuple(getattr(widget, "children", ()) or ())


def _own_tree(widget: Any) -> bool:
    """A widget (not a Container) whose children are a tree of their own that it draws
    clipped to itself, placed in its parent's coordinates (a ListView's rows)."""
    from guikit.gui.container import Container

    return not isinstance(widget, Container) and bool(_children(widget))


def _clips(widget: Any) -> bool:
    from guikit.gui.scroll_view import ScrollView

    return isinstance(widget, ScrollView) or _own_tree(widget)


@dataclass(frozen=True)
class _Seen:
    widget: Any
    rect: Rect
    panel: Rect | None
    view: Rect | None
    ancestors: tuple[int, ...]


def _walk(widget: Any, rect: Rect, panel: Rect | None, view: Rect | None,
          ancestors: tuple[int, ...]) -> Iterator[_Seen]:
    if not getattr(widget, "visible", True):
        return
    yield _Seen(widget, rect, panel, view, ancestors)
    if _clips(widget):
        view = rect if view is None else (intersect(view, rect) or (rect[0], rect[1], 0.0, 0.0))
        panel = rect
    elif not _is_layout_only(widget):
        panel = rect
    # A ListView places its rows' holder in its parent's coordinates.
    dx = rect[0] - widget.position[0] if _own_tree(widget) else 0.0
    dy = rect[1] - widget.position[1] if _own_tree(widget) else 0.0
    inner = (*ancestors, id(widget))
    for child in _children(widget):
        if _own_tree(widget):
            x, y = child.absolute_position
            x, y = x + dx, y + dy
        else:
            x, y = child.absolute_position
        yield from _walk(child, (x, y, *child.size), panel, view, inner)


def widget_boxes(root: Component, layer: str) -> list[Box]:
    """Every visible widget under `root` (itself included), as shown."""
    boxes = []
    x, y = root.absolute_position
    for seen in _walk(root, (x, y, *root.size), None, None, ()):
        widget = seen.widget
        if seen.rect[2] <= 0 or seen.rect[3] <= 0 or _is_layout_only(widget):
            continue
        interactive = bool(widget.is_selectable)
        leaf = not _children(widget) or _own_tree(widget)
        boxes.append(Box(widget, seen.rect, layer, interactive, leaf, seen.panel, seen.view,
                         seen.ancestors, _parts(widget, seen.rect)))
    return boxes


def _parts(widget: Any, rect: Rect) -> tuple[Rect, ...]:
    """The widget's `fragments` in window pixels; () when it covers its whole rectangle."""
    fragments = getattr(widget, "fragments", None)
    whole = (0.0, 0.0, rect[2], rect[3])
    if not fragments or (len(fragments) == 1 and _rect(fragments[0]) == whole):
        return ()
    return tuple((rect[0] + x, rect[1] + y, w, h) for x, y, w, h in fragments)


def parts_overlap(a: Sequence[Rect], b: Sequence[Rect]) -> float:
    """The area two widgets' pieces share (each a union of rectangles that do not overlap)."""
    if len(a) == 1 and len(b) == 1:  # nearly every widget: one rectangle each
        return overlap_area(a[0], b[0])
    return sum(overlap_area(piece, other) for piece in a for other in b)


def layers_of(name: str, roots: Iterable[Component], *,
              extra: dict[str, Rect] | None = None, scene: dict[str, Rect] | None = None,
              modal: bool = False) -> list[Layer]:
    """The layer of a state's widget roots, then one per popup open over them."""
    main = Layer(name, modal=modal, extra=dict(extra or {}), scene=dict(scene or {}))
    popups: list[Layer] = []
    for root in roots:
        main.boxes.extend(widget_boxes(root, name))
        tree = root.root  # the tree's Root (None for a widget in no container)
        open_popups = tree.popups.popups if tree is not None and tree.has_popups else []
        for index, popup in enumerate(open_popups, start=1):
            popup_name = f"{name}/popup {index}"
            modal_popup = bool(popup.modal and not popup.passive)
            popups.append(Layer(popup_name, widget_boxes(popup.content, popup_name),
                                modal=modal_popup))
    return [main, *popups]


# -- the rules --------------------------------------------------------------------------------


def find_problems(layers: Sequence[Layer], size: tuple[int, int], *,
                  margin: float | None = None, drawn: Sequence[Drawn] = ()) -> list[str]:
    """Every rule the screen breaks (see the module's docstring); [] when it looks right.

    Args:
        layers: the screen's layers, bottom first.
        size: the window's (width, height).
        margin: the least distance from the window's edges (`default_margin` when None).
        drawn: what a `ProbeRenderer` recorded of the same frame (its texts are checked).
    """
    width, height = size
    window = (0.0, 0.0, float(width), float(height))
    edge = default_margin(size) if margin is None else float(margin)
    safe = (edge, edge, width - 2 * edge, height - 2 * edge)
    problems: list[str] = []
    for layer in layers:
        problems += _placement(layer, window, safe, edge)
        problems += _overlaps_within(layer)
    for upper_index, upper in enumerate(layers):
        if upper.modal:
            continue
        for lower in layers[:upper_index]:
            problems += _covers(upper, lower)
    problems += _text_problems(drawn, window, layers)
    problems += _text_overlaps(drawn, window)
    problems += _crowded_scene(drawn, layers, edge)
    return problems


def _crowded_scene(drawn: Sequence[Drawn], layers: Sequence[Layer], gap: float) -> list[str]:
    """Texts over a scene rectangle, or within `gap` pixels of it."""
    problems = []
    for layer in layers:
        for name, rect in layer.scene.items():
            x, y, width, height = rect
            around = (x - gap, y - gap, width + 2 * gap, height + 2 * gap)
            for item in drawn:
                if item.kind != "text" or not item.text.strip():
                    continue
                seen = item.rect if item.clip is None else intersect(item.rect, item.clip)
                ink = item.ink if item.ink is not None else seen
                if seen is None or ink is None:
                    continue
                if intersect(ink, around) is not None:
                    problems.append(f"{item.layer}: text {item.text!r} {_fmt(item.rect)} is "
                                    f"within {gap:g} px of {layer.name}'s {name} {_fmt(rect)}")
    return problems


def _placement(layer: Layer, window: Rect, safe: Rect, edge: float) -> list[str]:
    problems = []
    for box in layer.boxes:
        shown = box.shown
        if shown is None:
            continue  # scrolled out of its view
        if not inside(shown, window):
            problems.append(f"{layer.name}: {box.name} {_fmt(shown)} leaves the window "
                            f"{_fmt(window)}")
        elif not inside(shown, safe):
            problems.append(f"{layer.name}: {box.name} {_fmt(shown)} is within {edge:g} px of "
                            "the window's edge")
        if box.panel is not None:
            within = box.panel if box.view is None else box.view
            rect = box.rect if box.view is None else (box.rect[0], shown[1], box.rect[2],
                                                      shown[3])
            if not inside(rect, within):
                problems.append(f"{layer.name}: {box.name} {_fmt(rect)} sticks out of its panel "
                                f"{_fmt(within)}")
    for name, rect in {**layer.extra, **layer.scene}.items():
        if not inside(rect, window):
            problems.append(f"{layer.name}: {name} {_fmt(rect)} leaves the window")
        elif not inside(rect, safe):
            problems.append(f"{layer.name}: {name} {_fmt(rect)} is within {edge:g} px of the "
                            "window's edge")
    return problems


def _related(a: Box, b: Box) -> bool:
    return id(a.widget) in b.ancestors or id(b.widget) in a.ancestors


def _overlaps_within(layer: Layer) -> list[str]:
    problems = []
    boxes = [box for box in layer.boxes if box.shown is not None]
    parts_of = {id(box): box.shown_parts for box in boxes}
    for index, a in enumerate(boxes):
        for b in boxes[index + 1:]:
            if _related(a, b):
                continue
            area = parts_overlap(parts_of[id(a)], parts_of[id(b)])
            if area > 1.0:
                what = "interactive widgets" if a.interactive and b.interactive else "widgets"
                problems.append(f"{layer.name}: {what} {a.name} {_fmt(a.shown)} and {b.name} "
                                f"{_fmt(b.shown)} overlap")
    for name, rect in {**layer.extra, **layer.scene}.items():
        for box in boxes:
            if parts_overlap((rect,), parts_of[id(box)]) > 1.0:
                problems.append(f"{layer.name}: {name} {_fmt(rect)} covers {box.name} "
                                f"{_fmt(box.shown)}")
    return problems


def _covers(upper: Layer, lower: Layer) -> list[str]:
    problems = []
    above = [(box.name, box.shown, box.shown_parts) for box in upper.boxes
             if box.leaf and box.shown is not None]
    above += [(name, rect, (rect,)) for name, rect in upper.extra.items()]
    below = [(box.name, box.shown, box.shown_parts) for box in lower.boxes
             if box.shown is not None]
    below += [(name, rect, (rect,)) for name, rect in lower.extra.items()]
    for name, rect, pieces in above:
        for other, shown, other_pieces in below:
            if parts_overlap(pieces, other_pieces) > 1.0:
                problems.append(f"{upper.name}: {name} {_fmt(rect)} covers {lower.name}'s "
                                f"{other} {_fmt(shown)}")
    return problems


def _text_problems(drawn: Sequence[Drawn], window: Rect, layers: Sequence[Layer]) -> list[str]:
    views = {box.view for layer in layers for box in layer.boxes if box.view is not None}
    problems = []
    for item in drawn:
        if item.kind != "text" or not item.text.strip():
            continue
        rect, clip = item.rect, item.clip
        scrolled = clip is not None and any(_same(clip, view) or inside(clip, view, 1.0)
                                            for view in views)
        seen = rect if clip is None else intersect(rect, clip)
        if seen is None and scrolled:
            continue  # a row scrolled out of its view
        if clip is not None and (clip[2] <= 0 or clip[3] <= 0):
            continue  # clipped to nothing (a widget scrolled wholly out of view): none shows
        if not inside(seen or rect, window, 1.0):
            problems.append(f"{item.layer}: text {item.text!r} {_fmt(rect)} leaves the window")
            continue
        if clip is None:
            continue
        across = rect[0] >= clip[0] - 1.0 and rect[0] + rect[2] <= clip[0] + clip[2] + 1.0
        down = rect[1] >= clip[1] - 1.0 and rect[1] + rect[3] <= clip[1] + clip[3] + 1.0
        if not across or (not down and not scrolled):
            problems.append(f"{item.layer}: text {item.text!r} {_fmt(rect)} is cut by its clip "
                            f"{_fmt(clip)}")
    return problems


def _text_overlaps(drawn: Sequence[Drawn], window: Rect) -> list[str]:
    """Two texts drawn over each other (after the last veil: what a veil covers recedes).

    Line boxes include the font's leading, so a share of the smaller box is allowed.
    """
    size = (int(window[2]), int(window[3]))
    covered = veils(drawn, size)
    start = covered[-1] + 1 if covered else 0
    seen: list[tuple[Drawn, Rect]] = []
    for item in drawn[start:]:
        if item.kind != "text" or not item.text.strip() or item.color is None \
                or item.color[3] < 0.5:
            continue
        rect = intersect(item.rect, item.clip) if item.clip else item.rect
        if rect is not None:
            seen.append((item, rect))
    texts = seen
    problems = []
    for index, (a, ra) in enumerate(texts):
        for b, rb in texts[index + 1:]:
            common = intersect(ra, rb)
            if common is None:
                continue
            smaller = min(ra[2] * ra[3], rb[2] * rb[3])
            if common[2] * common[3] > 0.15 * smaller and common[2] > 2 and common[3] > 2:
                problems.append(f"{b.layer}: text {b.text!r} {_fmt(b.rect)} is drawn over text "
                                f"{a.text!r} {_fmt(a.rect)}")
    return problems


def _same(a: Rect, b: Rect) -> bool:
    return all(math.isclose(x, y, abs_tol=1.0) for x, y in zip(a, b, strict=True))


# -- pixels -------------------------------------------------------------------------------------


def edge_problems(frame: np.ndarray, reference: np.ndarray, margin: float, *,
                  tolerance: int = 12) -> list[str]:
    """Where the band along the window's edges differs from a reference frame.

    Args:
        frame: the screen as drawn (H, W, 3 or 4), row 0 at the top.
        reference: the same frame without its widgets (its background alone).
        margin: the band's width in pixels.
        tolerance: the largest channel difference that still counts as the same.

    Returns:
        One line per edge that shows something of the screen's own in its band.
    """
    import numpy as np

    band = max(1, int(margin))
    diff = np.abs(frame[..., :3].astype(np.int16) - reference[..., :3].astype(np.int16))
    changed = diff.max(axis=2) > tolerance
    height, width = changed.shape
    edges = {"top": changed[:band, :], "bottom": changed[height - band:, :],
             "left": changed[:, :band], "right": changed[:, width - band:]}
    problems = []
    for name, part in edges.items():
        count = int(part.sum())
        if count:
            rows, cols = np.nonzero(part)
            problems.append(f"pixels: {count} pixel(s) drawn in the {band}-pixel band along the "
                            f"{name} edge (e.g. at x={int(cols[0])}, y={int(rows[0])} of the band)")
    return problems


def _luminance(rgb: Sequence[float]) -> float:
    """WCAG relative luminance of an sRGB colour given in 0..255."""
    def linear(channel: float) -> float:
        c = channel / 255.0
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (linear(c) for c in rgb[:3])
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast_ratio(a: Sequence[float], b: Sequence[float]) -> float:
    """WCAG contrast ratio (1 to 21) of two sRGB colours given in 0..255."""
    light, dark = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (light + 0.05) / (dark + 0.05)


def veils(drawn: Sequence[Drawn], size: tuple[int, int]) -> list[int]:
    """The indices of the fills that cover the whole window (a modal veil, a pause overlay)."""
    window = (0.0, 0.0, float(size[0]), float(size[1]))
    return [index for index, item in enumerate(drawn)
            if item.kind == "fill" and inside(window, item.rect) and item.color is not None
            and item.color[3] > 0.0]


MIN_INK_SEEN = 3
"""Pixels of a text's glyphs (across and down) `legibility_problems` must see to judge
it: a sliver of glyph edges is anti-aliasing, not strokes in the text's colour."""


def _seen(rect: Rect, clip: Rect | None, width: int, height: int) -> Rect | None:
    """The part of `rect` inside `clip` and a width x height frame."""
    shown = intersect(rect, clip) if clip is not None else rect
    return intersect(shown, (0.0, 0.0, float(width), float(height))) if shown else None


def legibility_problems(frame: np.ndarray, drawn: Sequence[Drawn], *,
                        min_contrast: float = 3.0, min_ink: float = 0.01) -> list[str]:
    """Texts the frame does not show legibly: not in their colour, or too faint against
    what is behind them.

    Every text a `ProbeRenderer` recorded after the last veil (a fill over the whole
    window: what lies under a modal dialog or a pause overlay is meant to recede) is
    looked for in the frame: its rectangle must hold its colour (at least `min_ink` of
    the pixels at least 60 % of the way from the background to it: the glyphs'
    strokes, anti-aliased), and the WCAG contrast ratio between it and the background
    behind it (the rectangle's median colour) must reach `min_contrast` (3 is WCAG's
    threshold for large text). A text clipped so that less than `MIN_INK_SEEN` pixels
    of its glyphs' box show (a line a scroll view shows the top of) is not judged.

    Args:
        frame: the screen as drawn (H, W, 3 or 4), row 0 at the top.
        drawn: what the probe recorded of the same frame.
        min_contrast: the least contrast ratio.
        min_ink: the least share of the rectangle's pixels in the text's colour.
    """
    import numpy as np

    height, width = frame.shape[:2]
    covered = veils(drawn, (width, height))
    start = covered[-1] + 1 if covered else 0
    problems = []
    for item in drawn[start:]:
        if item.kind != "text" or not item.text.strip() or item.color is None:
            continue
        if item.color[3] < 0.5:
            continue
        rect = _seen(item.rect, item.clip, width, height)
        if rect is None or rect[2] < 2 or rect[3] < 2:
            continue
        # Judge only what shows some of its glyphs: a line scrolled nearly out of a view
        # can show a strip of its box above the letters (the ascender's room), blank.
        glyphs = _seen(item.ink, item.clip, width, height) if item.ink is not None else rect
        if glyphs is None or glyphs[2] < MIN_INK_SEEN or glyphs[3] < MIN_INK_SEEN:
            continue
        x0, y0 = int(rect[0]), int(rect[1])
        x1, y1 = math.ceil(rect[0] + rect[2]), math.ceil(rect[1] + rect[3])
        region = frame[y0:y1, x0:x1, :3].reshape(-1, 3).astype(np.float64)
        colour = np.array([round(c * 255) for c in item.color[:3]], np.float64)
        background = np.median(region, axis=0)
        span = colour - background
        reach = float(span @ span)
        if reach < 1.0:
            problems.append(f"{item.layer}: text {item.text!r} {_fmt(item.rect)} is drawn in "
                            f"the colour of what is behind it {tuple(int(c) for c in colour)}")
            continue
        along = (region - background) @ span / reach
        ink = float((along > 0.6).mean())
        shown = tuple(int(c) for c in colour)
        if ink < min_ink:
            problems.append(f"{item.layer}: text {item.text!r} {_fmt(item.rect)} is not seen in "
                            f"its colour {shown} (covered, or drawn in another)")
            continue
        ratio = contrast_ratio(colour.tolist(), background.tolist())
        if ratio < min_contrast:
            problems.append(f"{item.layer}: text {item.text!r} {_fmt(item.rect)} in {shown} has "
                            f"a contrast of {ratio:.1f} against "
                            f"{tuple(int(c) for c in background)} (at least {min_contrast:g} "
                            "reads)")
    return problems


__all__ = [
    "MIN_INK_SEEN",
    "TOLERANCE",
    "Box",
    "Drawn",
    "Layer",
    "ProbeRenderer",
    "Rect",
    "contrast_ratio",
    "default_margin",
    "edge_problems",
    "find_problems",
    "inside",
    "intersect",
    "layers_of",
    "legibility_problems",
    "overlap_area",
    "veils",
    "widget_boxes",
]
