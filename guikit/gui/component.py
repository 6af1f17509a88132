"""The abstract base of every widget (the book's GUI::Component).

A component knows whether it can be selected, whether it is selected and
whether it is active, where it sits relative to its parent and how big it is.
It keeps its parent only through a `weakref.ref`, so a container and its
children never form a strong reference cycle: dropping the last reference to
a container frees the whole tree at once, without the cycle collector.

Retained drawing: every property setter that changes what a component looks
like calls `invalidate()`, and only when the value really changed. That sets
the component's dirty flag and tells the parent chain, so a container redraws
only the children that changed and a frame where nothing changed costs one
dirty check at the root.

Layout: a component reports the size it would like (`preferred_size`, from
`measure(theme)` unless a size was given), clamped to `min_size` / `max_size`.
A setter that changes that size calls `invalidate_layout()`, which tells the
parent; the layout containers re-arrange only what changed, before the next
draw, hit test or navigation.
"""

from __future__ import annotations

import math
import weakref
from abc import ABC, abstractmethod
from collections.abc import Callable, Hashable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar, Generic, Self, TypeVar

from guikit.accessibility import overrides as _a11y
from guikit.gui.direction import direction_of
from guikit.gui.properties import Observable, as_point, as_size, finite_size, non_negative_size
from guikit.gui.weak import weak_ref_callable
from guikit.input.actions import DEFAULT_ACTIONS, UIActions

if TYPE_CHECKING:
    from guikit.gui.container import Container
    from guikit.gui.root import Root
    from guikit.input.events import Event
    from guikit.render.base import DrawList, Renderer
    from guikit.theme import Style, Theme

StyleT = TypeVar("StyleT", bound="Style", covariant=True)
"""The style type a widget class reads from the theme (`Component.style`)."""

FOCUS_DIRECTIONS = ("up", "down", "left", "right", "next", "previous")
"""The keys of `Component.focus_neighbors`."""

ANCHORS = ("center", "top", "bottom", "left", "right", "top_left", "top_right", "bottom_left",
           "bottom_right")
"""Where a component can be anchored in its parent (or, for a root, in the window)."""

_INF = math.inf


def _anchor(value: str | None) -> str | None:
    if value is None:
        return None
    name = str(value).lower().replace("-", "_").replace("centre", "center")
    if name not in ANCHORS:
        raise ValueError(f"unknown anchor {value!r}; known: {', '.join(ANCHORS)}")
    return name


def _offset(value: tuple[float, float]) -> tuple[float, float]:
    return as_point(value, "anchor_offset")


def _expand(value: float) -> float:
    number = float(value)
    if not number >= 0 or number == _INF:
        raise ValueError(f"expand must be a finite number >= 0, got {value!r}")
    return number


class Component(ABC, Generic[StyleT]):
    """A widget: selectable or not, positioned relative to its parent, drawn through a Renderer.

    Components cannot be copied (the book's NonCopyable): a copy would share
    or lose the parent link, so `copy.copy` and `copy.deepcopy` raise TypeError.

    Args:
        position: (x, y) relative to the parent's origin, in pixels.
        size: (width, height) in pixels. A size given here (or set later) is also the
            component's `preferred_size` in layout containers; None measures it.
        visible: hidden components are not drawn, hit, selected or laid out.
        enabled: disabled components are drawn but cannot be selected or activated.
        min_size: the smallest (width, height) layout gives it (None: (0, 0)); every
            widget takes this and `max_size` as keyword arguments.
        max_size: the largest (width, height) layout gives it (None: no limit).
    """

    accepts_text: ClassVar[bool] = False
    """Whether the widget takes TextInput / TextEditing when focused (text fields)."""

    is_container: ClassVar[bool] = False
    """True for Container and its subclasses (a class flag: isinstance against these ABCs
    is slow in the loops that walk the tree on every event)."""

    style_section: ClassVar[str] = ""
    """The theme section the widget's style is read from ("" when it has none)."""

    family: ClassVar[str] = "widget"
    """The widget's group in `guikit.gui.CATALOG` (galleries draw one family each):
    "value" (buttons and value widgets), "overlay" (widgets that open popups or pages),
    "scroll", "text", "layout", or "widget"."""

    min_size = Observable((0.0, 0.0), convert=as_size, validate=finite_size,
                          layout=True, placement=True, redraw=False,
                          doc="The smallest (width, height) layout may give this component.")
    max_size = Observable((_INF, _INF), convert=as_size, validate=non_negative_size,
                          layout=True, placement=True, redraw=False,
                          doc="The largest (width, height) layout may give this component.")
    expand = Observable(0.0, convert=_expand, placement=True, redraw=False,
                        doc="Share of a layout box's spare room along its axis (0: none).")
    align_self: Observable[str | tuple[str, str] | None] = Observable(
        None, placement=True, redraw=False,
        doc="This child's own alignment in a layout box: one name, or (x, y) names for a "
            "Grid's two axes (a stack uses the one across it); None: the box's `align`.")
    anchor: Observable[str | None] = Observable(
        None, convert=_anchor, placement=True, redraw=False,
        doc="Where the parent (or the window, for a root) places this component: one of "
            "ANCHORS, or None for its own position.")
    anchor_offset = Observable((0.0, 0.0), convert=_offset, placement=True, redraw=False,
                               doc="(dx, dy) added to the anchored position.")
    # The values behind the Observables, which layout reads directly.
    _min_size: tuple[float, float]
    _max_size: tuple[float, float]
    _expand: float
    _align_self: str | tuple[str, str] | None
    _anchor: str | None
    _anchor_offset: tuple[float, float]
    # What screen readers are told instead of what the widget says itself (None: its own).
    accessible_name = _a11y.accessible_name()
    accessible_description = _a11y.accessible_description()
    accessible_role = _a11y.accessible_role()

    def __init__(
        self,
        *,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] | None = None,
        visible: bool = True,
        enabled: bool = True,
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        self._parent_ref: weakref.ref[Container] | None = None
        self._holder_ref: weakref.ref[Container] | None = None
        self._position = as_point(position)
        self._size_given = size is not None
        self._size = (0.0, 0.0) if size is None else self._checked_size(size)
        # The size the user gave (the preferred size), kept apart from `_size`, which a
        # layout may stretch: a stretched width must not become the preferred one.
        self._given_size = self._size
        self._visible = bool(visible)
        self._enabled = bool(enabled)
        self._is_selected = False
        self._is_active = False
        self._hovered = False
        # True while the cached drawing of this component is stale.
        self._dirty = True
        # The measured-and-clamped preferred size, None until asked (or when stale).
        self._preferred: tuple[float, float] | None = None
        self._neighbors: dict[str, Callable[[], Component | None]] = {}
        self._observers: dict[str, list[Callable[[], Any]]] = {}
        self.min_size = (0.0, 0.0) if min_size is None else min_size
        self.max_size = (_INF, _INF) if max_size is None else max_size
        self.expand = 0.0
        self.align_self = None
        self.anchor = None
        self.anchor_offset = (0.0, 0.0)

    @classmethod
    def example(cls) -> Self:
        """A typical instance, for `guikit.gui.CATALOG` (galleries, the fuzz, render tests).

        `cls()` by default; a widget whose constructor needs arguments overrides this.
        """
        return cls()

    # -- copying is forbidden -------------------------------------------------------------

    def __copy__(self) -> Any:
        raise TypeError(f"{type(self).__name__} cannot be copied (components are NonCopyable)")

    def __deepcopy__(self, memo: dict[int, Any]) -> Any:
        raise TypeError(f"{type(self).__name__} cannot be copied (components are NonCopyable)")

    def __reduce_ex__(self, protocol: Any) -> Any:
        raise TypeError(f"{type(self).__name__} cannot be copied or pickled")

    # -- selection and activation ---------------------------------------------------------

    @property
    @abstractmethod
    def is_selectable(self) -> bool:
        """Whether keyboard or mouse navigation can select (focus) this component."""

    @property
    def is_selected(self) -> bool:
        """Whether this component is on the focus path (its container's selected child)."""
        return self._is_selected

    @property
    def is_active(self) -> bool:
        """Whether this component is active (an active child takes every event)."""
        return self._is_active

    @property
    def can_be_selected(self) -> bool:
        """Selectable, visible and enabled: what navigation looks for."""
        return self.is_selectable and self._visible and self._enabled

    @property
    def hovered(self) -> bool:
        """Whether the pointer is over this component (set by its tree's Root)."""
        return self._hovered

    @hovered.setter
    def hovered(self, value: bool) -> None:
        self._set_hovered(bool(value))

    def _set_hovered(self, value: bool) -> None:
        if value != self._hovered:
            self._hovered = value
            self._look_changed()

    def select(self) -> None:
        """Select this component.

        A packed component takes its tree's focus (as `grab_focus`, so its containers'
        selection follows); one that cannot take focus is left alone.
        """
        if self._is_selected:
            return
        if self.parent is not None:
            self.grab_focus()
        else:
            self._mark_selected(True)

    def deselect(self) -> None:
        """Deselect this component; an active component is deactivated first.

        Losing the selection always ends activity, so no container is left routing
        every event to a child it no longer selects. A packed component that has the
        focus hands it to the next widget in tab order (with no other, nothing in its
        tree is focused until the next move, click or pack).
        """
        root = self.root if self.parent is not None else None
        if self._is_selected and root is not None:
            root.release_focus(self)
        else:
            self._mark_selected(False)

    def _mark_selected(self, value: bool) -> None:
        """Set the selected flag itself (containers call this along the focus path)."""
        if not value and self._is_active:
            self.deactivate()
        if value != self._is_selected:
            self._is_selected = value
            self._look_changed()
            if value:
                # Each ancestor may react to focus arriving below it (a scroll box reveals it).
                node = self.parent
                while node is not None:
                    node._descendant_focused(self)
                    node = node.parent

    def activate(self) -> None:
        """Mark this component active.

        A packed component is focused first (only the focused widget can be active);
        one that cannot take focus stays inactive.
        """
        if self._is_active:
            return
        if self.parent is not None and not self._is_selected and not self.grab_focus():
            return
        if self.parent is not None and not self.focusable:
            return
        self._is_active = True
        self._look_changed()

    def deactivate(self) -> None:
        """Mark this component inactive."""
        if self._is_active:
            self._is_active = False
            self._look_changed()

    def grab_focus(self) -> bool:
        """Make this component the focused one of its tree (selecting the path to it).

        Returns:
            False (and nothing changes) when it cannot be selected: not selectable,
            hidden or disabled, or inside a hidden or disabled container.
        """
        if not self.focusable:
            return False
        root = self.root if self.parent is not None else None
        if root is None:
            self._mark_selected(True)
            return True
        root.focus(self)
        root.clear_hover()
        return True

    @property
    def focusable(self) -> bool:
        """Whether this component can take its tree's focus now: `can_be_selected`, and
        every container above it shown and enabled."""
        if not self.can_be_selected:
            return False
        parent = self.parent
        while parent is not None:
            if not (parent._visible and parent._enabled):
                return False
            parent = parent.parent
        return True

    @property
    def focus_neighbors(self) -> dict[str, Component]:
        """Explicit neighbours for directional moves: {"down": other, ...}.

        Keys are "up", "down", "left", "right", "next" and "previous". Neighbours are
        held weakly; one that is gone, hidden or disabled is skipped (its own neighbour
        in the same direction is tried, and cycles end), then geometry decides.
        """
        live = {}
        for direction, ref in self._neighbors.items():
            target = ref()
            if target is not None:
                live[direction] = target
        return live

    @focus_neighbors.setter
    def focus_neighbors(self, value: Mapping[str, Component]) -> None:
        neighbors: dict[str, Callable[[], Component | None]] = {}
        for direction, target in dict(value).items():
            if direction not in FOCUS_DIRECTIONS:
                raise ValueError(f"unknown focus direction {direction!r}; known: "
                                 f"{', '.join(FOCUS_DIRECTIONS)}")
            if not isinstance(target, Component):
                raise TypeError(f"focus neighbour {direction!r} must be a Component, "
                                f"got {target!r}")
            neighbors[direction] = weakref.ref(target)
        self._neighbors = neighbors

    def focus_neighbor(self, direction: str) -> Component | None:
        """The explicit neighbour for `direction` ("up", ..., "previous"), or None (also
        once it is gone)."""
        ref = self._neighbors.get(direction)
        return None if ref is None else ref()

    # -- tree -----------------------------------------------------------------------------

    @property
    def parent(self) -> Container | None:
        """The container this component was packed into, or None (also once that is gone)."""
        ref = self._parent_ref
        return None if ref is None else ref()

    def _set_parent(self, parent: Container | None) -> None:
        # Both trees change: the one left (or this subtree's own, when it had no parent)
        # and the one joined. A tween's tree check (guikit.anim) skips its walk up while
        # the tree its target was seen in has the generation it had then.
        self.top._tree_generation += 1
        self._parent_ref = None if parent is None else weakref.ref(parent)
        if parent is not None:
            self.top._tree_generation += 1

    @property
    def holder(self) -> Container | None:
        """The container that keeps this component without packing it (the Tabs of a page
        not shown), or None. While the component has no parent, it is measured in the
        holder's theme and a change of its size reaches the holder."""
        ref = self._holder_ref
        return None if ref is None else ref()

    def _set_holder(self, holder: Container | None) -> None:
        """`holder` keeps this component without packing it (a Tabs' hidden page) and
        measures it: while it has no parent, a change of its preferred size tells the
        holder (held weakly)."""
        self._holder_ref = None if holder is None else weakref.ref(holder)

    def on_removed(self) -> None:
        """Hook: this component left its tree (it, or a container above it, was removed).

        End whatever waits for the pointer or a release here (a press that armed a
        button, a drag): the tree's Root has already let go of the pointer capture.
        """

    _tree_generation: int = 0
    """Bumped on the top of a tree whenever a component joins or leaves it (anywhere in
    it), so a widget whose tree top and that top's generation are unchanged is still in
    the same tree: the top holds its descendants, and only packing and removing relink."""

    @property
    def top(self) -> Component:
        """The top of this component's tree (itself when it has no parent)."""
        # Through the references, not the `parent` property: every tween step asks this.
        node: Component = self
        ref = node._parent_ref
        while ref is not None:
            parent = ref()
            if parent is None:
                break
            node = parent
            ref = node._parent_ref
        return node

    @property
    def root(self) -> Root | None:
        """The Root of this component's tree (`guikit.gui.root`): the one its top
        container has (made on first use), or None for a widget in no container."""
        top = self.top
        return top._tree_root() if top.is_container else None

    def _tree_root(self) -> Root | None:
        """Hook: Container returns its Root; a plain widget has none."""
        return None

    @property
    def children(self) -> Sequence[Component]:
        """The components inside this one, in drawing order (none for a plain widget)."""
        return ()

    @property
    def actions(self) -> UIActions:
        """The UI action map in force here: the nearest container's (or root's) given one,
        else `guikit.actions.DEFAULT_ACTIONS`. Widgets ask it what an event means."""
        node: Component | None = self
        top: Component = self
        while node is not None:
            own: UIActions | None = node.__dict__.get("_actions")
            if own is not None:
                return own
            top = node
            node = node.parent
        root = top._tree_root()
        return DEFAULT_ACTIONS if root is None else root.actions

    def capture_pointer(self) -> None:
        """Send every pointer event to this component until the button is released."""
        root = self.root if self.parent is not None else None
        if root is not None:
            root.capture_pointer(self)

    # -- geometry -------------------------------------------------------------------------

    @staticmethod
    def _checked_size(value: tuple[float, float]) -> tuple[float, float]:
        new = as_size(value)
        if not (new[0] >= 0 and new[1] >= 0):
            raise ValueError(f"size must not be negative, got {value!r}")
        finite_size(new)  # an infinite size fails at layout or draw, far from its cause
        return new

    @property
    def position(self) -> tuple[float, float]:
        """(x, y) of the top-left corner relative to the parent's origin, in pixels."""
        return self._position

    @position.setter
    def position(self, value: tuple[float, float]) -> None:
        new = as_point(value)
        if new != self._position:
            self._position = new
            self.invalidate()

    @property
    def size(self) -> tuple[float, float]:
        """(width, height) in pixels. Setting it also makes it the preferred size."""
        return self._size

    @size.setter
    def size(self, value: tuple[float, float]) -> None:
        new = self._checked_size(value)
        # Compared with the size given before, not the laid-out one: a layout may have
        # stretched the component to exactly `new`, and the preferred size still changes.
        preference_changed = not self._size_given or new != self._given_size
        self._size_given = True
        self._given_size = new
        if new != self._size:
            self._size = new
            self.invalidate()
            self._on_resized()
        if preference_changed:
            self.invalidate_layout()

    def _on_resized(self) -> None:
        """Hook: the size changed (containers re-arrange their children)."""

    def _apply_rect(self, x: float, y: float, width: float, height: float) -> None:
        """Place the component where a layout put it (not a size given by the user)."""
        position = (float(x), float(y))
        size = (max(0.0, float(width)), max(0.0, float(height)))
        changed = False
        if position != self._position:
            self._position = position
            changed = True
        if size != self._size:
            self._size = size
            changed = True
            self._on_resized()
        if changed:
            self.invalidate()

    # -- drawn effects (they never change layout) ------------------------------------------

    _opacity_value: float = 1.0
    _draw_offset: tuple[float, float] = (0.0, 0.0)

    @property
    def opacity(self) -> float:
        """How opaque the widget and everything it holds are drawn: 0 (invisible) to 1.

        A tween can move it (`guikit.anim.tween(widget, "opacity", 0.0, 0.3)`). Layout,
        hit tests and focus are unchanged; only the drawing fades.

        Raises:
            ValueError: when set outside [0, 1] or to NaN.
        """
        return self._opacity_value

    @opacity.setter
    def opacity(self, value: float) -> None:
        alpha = float(value)
        if not 0.0 <= alpha <= 1.0:
            raise ValueError(f"opacity must be a number from 0 to 1, got {value!r}")
        if alpha != self._opacity_value:
            self._opacity_value = alpha
            self.invalidate()

    @property
    def offset(self) -> tuple[float, float]:
        """(dx, dy) pixels the widget and its subtree are drawn moved by, without
        changing layout (a slide, a shake, an item easing into place).

        Hit tests use the laid-out place. Only this widget's drawing is redone, and a
        container moved this way replays its recorded drawing where it now is.

        Raises:
            ValueError: when set to anything but two finite numbers.
        """
        return self._draw_offset

    @offset.setter
    def offset(self, value: tuple[float, float]) -> None:
        try:
            dx, dy = float(value[0]), float(value[1])
        except (TypeError, ValueError, IndexError):
            raise ValueError(f"offset must be two numbers (dx, dy), got {value!r}") from None
        if not (math.isfinite(dx) and math.isfinite(dy)) or len(value) != 2:
            raise ValueError(f"offset must be two finite numbers (dx, dy), got {value!r}")
        if (dx, dy) != self._draw_offset:
            self._draw_offset = (dx, dy)
            self.invalidate()

    # -- trusted writes: a tween's mixed values (guikit.anim) --------------------------------

    def _set_mixed_position(self, point: tuple[float, float]) -> None:
        """`position = point` for a pair of floats mixed from two checked positions: the
        conversion is skipped, the finite check (an overflow, a NaN) and the invalidation
        are not."""
        if point != self._position:
            x, y = point
            if x - x or y - y:  # not 0.0: NaN or infinite; the setter says so
                self.position = point
            self._position = point
            self.invalidate()

    def _set_mixed_offset(self, delta: tuple[float, float]) -> None:
        """`offset = delta` for a pair of floats, as `_set_mixed_position`."""
        if delta != self._draw_offset:
            dx, dy = delta
            if dx - dx or dy - dy:
                self.offset = delta
            self._draw_offset = delta
            self.invalidate()

    def _set_mixed_opacity(self, alpha: float) -> None:
        """`opacity = alpha` for a float: the range check (an overshooting easing can
        leave [0, 1]) and the invalidation are kept."""
        if alpha != self._opacity_value:
            if not 0.0 <= alpha <= 1.0:
                self.opacity = alpha
            self._opacity_value = alpha
            self.invalidate()

    @classmethod
    def _mixed_setter(cls, name: str) -> Callable[[Any, Any], None] | None:
        """The trusted write of property `name` (position, offset, opacity) for values a
        tween mixed (floats), or None: another property, or one this class redefines."""
        found = _MIXED_SETTERS.get(name)
        if found is None or getattr(cls, name, None) is not found[0]:
            return None
        return found[1]

    @property
    def has_effect(self) -> bool:
        """Whether `opacity` or `offset` changes how the widget is drawn."""
        return self._opacity_value != 1.0 or self._draw_offset != (0.0, 0.0)

    @property
    def is_layout_rtl(self) -> bool:
        """Whether this widget lays out and fills right to left: its nearest container's
        `layout_direction`, else the current language's (see guikit.gui.direction). The
        text's own base direction is another thing (`direction` on text widgets)."""
        return direction_of(self) == "rtl"

    @property
    def absolute_position(self) -> tuple[float, float]:
        """(x, y) in window pixels: this position plus every ancestor's."""
        x, y = self._position
        parent = self.parent
        while parent is not None:
            px, py = parent._position
            x += px
            y += py
            parent = parent.parent
        return x, y

    @property
    def fragments(self) -> tuple[tuple[float, float, float, float], ...]:
        """The parts of its rectangle the component covers, (x, y, width, height) in its own
        coordinates (0, 0 at its top-left corner): the whole rectangle, for most. A widget
        that covers less says so (a link wrapped onto two lines covers the end of one line
        and the start of the next, not the words its rectangle spans between them), and
        what looks at a screen (`guikit.screencheck`) takes these pieces for it."""
        return ((0.0, 0.0, *self.size),)

    def contains_point(self, x: float, y: float) -> bool:
        """Whether window pixel (x, y) lies inside this component's rectangle."""
        left, top = self.absolute_position
        width, height = self.size
        return left <= x < left + width and top <= y < top + height

    # -- layout ---------------------------------------------------------------------------

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The size this component's content needs with `theme` (before min/max).

        Widgets override this; the default is the current size.
        """
        return self._size

    @property
    def preferred_size(self) -> tuple[float, float]:
        """The (width, height) a layout gives this component unless it stretches it.

        A size given to the component wins; otherwise `measure` with the tree's theme.
        Either is clamped to `min_size` and `max_size`.
        """
        preferred = self._preferred
        if preferred is None:
            width, height = (self._given_size if self._size_given
                             else self.measure(self.layout_theme))
            low_w, low_h = self._min_size
            high_w, high_h = self._max_size
            preferred = (max(low_w, min(high_w, max(0.0, width))),
                         max(low_h, min(high_h, max(0.0, height))))
            self._preferred = preferred
        return preferred

    @property
    def layout_theme(self) -> Theme:
        """The theme measurements use: the root's `theme`, else the one it was last drawn
        with, else `Theme.default()` (measuring needs fonts only, no GL)."""
        root = self.root
        if root is not None:
            return root.layout_theme
        from guikit.theme import Theme

        return Theme.default()

    def style(self, theme: Theme) -> StyleT:
        """This widget's style in `theme` (its `style_section`), typed as the style type the
        class names: ``class Slider(Component[SliderStyle])``."""
        style: StyleT = theme.style_for(self)
        return style

    def invalidate_layout(self) -> None:
        """The preferred size may have changed: re-measure, and let the parent re-arrange
        when it really did (a caption change inside a fixed-size button moves nothing)."""
        old = self._preferred
        self._preferred = None
        ref = self._parent_ref  # (not the property: every text change comes through here)
        parent = None if ref is None else ref()
        if parent is None:
            holder = self.holder
            if holder is not None and (old is None or self.preferred_size != old):
                holder.invalidate_layout()
            return
        if old is not None and self.preferred_size == old:
            return
        parent._on_child_layout_changed(self)

    def _placement_changed(self) -> None:
        """Where the parent puts this component changed (expand, alignment, anchor, shown)."""
        parent = self.parent
        if parent is not None:
            parent._on_child_layout_changed(self)

    def _forget_measurements(self) -> None:
        """The theme changed: every measured size is stale."""
        self._preferred = None

    # -- visibility and enabled state -----------------------------------------------------

    @property
    def visible(self) -> bool:
        """Hidden components are neither drawn, hit by the mouse, selected nor laid out."""
        return self._visible

    @visible.setter
    def visible(self, value: bool) -> None:
        value = bool(value)
        if value != self._visible:
            self._visible = value
            self.invalidate()
            self._placement_changed()  # hidden children take no room
            self._notify_availability()

    @property
    def enabled(self) -> bool:
        """Disabled components are drawn (dimmed) but cannot be selected or activated."""
        return self._enabled

    @enabled.setter
    def enabled(self, value: bool) -> None:
        value = bool(value)
        if value != self._enabled:
            self._enabled = value
            self.invalidate()
            self._notify_availability()

    def _notify_availability(self) -> None:
        parent = self.parent
        if parent is not None:
            parent._on_child_availability_changed(self)

    # -- observers ------------------------------------------------------------------------

    def bind(self, name: str, callback: Callable[[Any], object]) -> None:
        """Call `callback(value)` whenever the observable property `name` changes.

        A bound method is held weakly (the widget does not keep its owner alive).

        Raises:
            AttributeError: when the class has no observable property `name`.
        """
        if not isinstance(getattr(type(self), name, None), Observable):
            raise AttributeError(f"{type(self).__name__} has no observable property {name!r}")
        self._observers.setdefault(name, []).append(weak_ref_callable(callback))

    def _property_changed(self, name: str, value: Any) -> None:
        refs = self._observers.get(name)
        if not refs:
            return
        live = []
        for ref in refs:
            callback = ref()
            if callback is not None:
                live.append(ref)
                callback(value)
        refs[:] = live

    # -- drawing --------------------------------------------------------------------------

    @property
    def is_dirty(self) -> bool:
        """Whether the cached drawing of this component is stale."""
        return self._dirty

    def invalidate(self) -> None:
        """Mark the drawing stale and tell the parent chain, so the next frame redraws it.

        Subclasses call this from setters, only when a value really changed. It also drops
        the drawings kept by look (`records_by_look`): whatever changed may show in them.
        """
        self._dirty = True
        if self._looks is not None:
            self._looks = None
        # Through the reference, not the `parent` property: every tweened widget asks
        # this every frame.
        ref = self._parent_ref
        if ref is not None:
            parent = ref()
            if parent is not None:
                parent._on_child_invalidated(self)

    def _mark_clean(self) -> None:
        self._dirty = False

    # -- drawings kept by look (Container._record_child) -----------------------------------

    records_by_look: ClassVar[bool] = False
    """Whether a container may keep this widget's recordings by `look_key()` and show a
    kept one again instead of drawing (a button going back to a look it had: hover and
    selection moving down a list). Only a widget whose drawing depends on nothing but its
    invalidating properties and the `look_key` flags opts in; its `draw` says each time
    whether what it drew may be kept (`_look_keepable`: not mid-fade), and `look_reused`
    whether a kept one may be shown now (not where a style fade would start)."""

    # Drawings by look key, recorded under the renderer cache key `_looks_for`; None until
    # kept. `invalidate()` drops them; the state flags' own changes (`_look_changed`) keep
    # them, since those flags are in the key.
    _looks: dict[Hashable, DrawList] | None = None
    _looks_for: object = None
    _look_keepable: bool = False

    def look_key(self) -> Hashable:
        """What, beside the properties whose setters invalidate, this widget's drawing
        depends on: its state flags (selected, active, hovered, enabled)."""
        return (self._is_selected, self._is_active, self._hovered, self._enabled)

    def look_reused(self) -> bool:
        """Hook: whether a kept drawing of the current `look_key` may be shown instead of
        drawing (False: draw, a style fade would start). A widget that says True keeps
        what drawing would have updated (its fade's state) in step."""
        return True

    def _look_changed(self) -> None:
        """`invalidate()` for a change of the flags `look_key` covers: kept drawings of
        other looks stay good (an override of `invalidate` still runs)."""
        looks = self._looks
        self.invalidate()
        if looks is not None:
            self._looks = looks

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Offer an event to this component.

        The root container calls it with the focused widget's events (keys, controller
        buttons, text), and with pointer events over the widget (or while it captures
        the pointer); what it does not consume bubbles up to its containers.

        Args:
            event: a guikit event, mouse coordinates in window pixels.

        Returns:
            True when the component consumed the event.
        """
        return False

    # -- drag and drop (guikit.gui.drag) -----------------------------------------------------

    def drag_data(self, position: tuple[float, float]) -> Any:
        """What a drag starting at `position` (this widget's own pixels) carries, or None
        for no drag. Override it to make the widget draggable."""
        return None

    def can_drop(self, data: Any, position: tuple[float, float]) -> bool:
        """Whether the widget takes `data` dropped at `position` (its own pixels). Override
        it to make the widget a drop target."""
        return False

    def drop(self, data: Any, position: tuple[float, float]) -> None:
        """Take `data` dropped at `position` (called only after `can_drop` said yes)."""

    def drag_preview(self, data: Any) -> Component | None:
        """The component drawn under the pointer while `data` is dragged from this widget
        (None: a label naming the data)."""
        return None

    def drag_finished(self, data: Any, dropped: bool) -> None:
        """Told on the source once a drag of `data` ended, dropped on a target or not."""

    def drop_refused(self, data: Any) -> None:
        """Told on a drop target that refused `data` it was offered (show why)."""

    @abstractmethod
    def draw(self, renderer: Renderer) -> None:
        """Draw at `position`, relative to the origin the renderer is drawing at."""

    def __repr__(self) -> str:
        x, y = self._position
        w, h = self._size
        return f"<{type(self).__name__} at ({x:g}, {y:g}) size ({w:g}, {h:g})>"


_MIXED_SETTERS: dict[str, tuple[object, Callable[[Any, Any], None]]] = {
    "position": (Component.position, Component._set_mixed_position),
    "offset": (Component.offset, Component._set_mixed_offset),
    "opacity": (Component.opacity, Component._set_mixed_opacity),
}
"""Property name -> (Component's property, its trusted write), for `_mixed_setter`."""
