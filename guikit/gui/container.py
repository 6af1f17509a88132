"""A component that holds other components (the book's GUI::Container).

The container owns its children (a plain list: strong references); each child
points back only through a weak reference.

What a whole tree shares (the input state, popups, window size, theme, UI
actions, text service, time) lives in its `guikit.gui.root.Root`. The top
container of a tree makes its Root on first use, so a plain Container is a GUI
root as in the book: `menu.handle_event(event)` and `menu.draw(renderer)` go
through it. A Container keeps its children, the selection path, layout and
retained drawing.

Focus: every container on the path from the root to the focused widget has
that path's child selected (`selected`); `focused` is the widget at its end.
A plain Container navigates its children in pack order with the keyboard or
gamepad (the book's W/S, Up/Down, with wrap), entering nested containers;
layout containers (VBox, HBox, Grid) move by geometry. Routing is described in
`guikit.gui.routing`.

Drawing is retained: the container keeps one recorded draw list per child and
a composed list for all of them. A frame where nothing changed replays the
composed list (one dirty check); a frame where two buttons changed re-records
those two and recomposes.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING, Any, TypeVar, cast

from guikit.gui import focus_walk, navigation
from guikit.gui.component import Component
from guikit.gui.direction import checked_direction, direction_of, mirror_placed, relayout_tree
from guikit.gui.navigation import DEFAULT_KEYS, NavigationKeys
from guikit.gui.properties import Observable
from guikit.gui.root import Root
from guikit.i18n import localizer
from guikit.input.actions import UIActions
from guikit.theme.style import Style

if TYPE_CHECKING:
    from guikit.backends.text_service import TextService
    from guikit.gui.popup import PopupLayer
    from guikit.input.events import Event
    from guikit.render.base import DrawList, Renderer
    from guikit.theme import Theme

ComponentT = TypeVar("ComponentT", bound=Component)
"""Any Component type: `pack` returns the component with the type it was given."""

MAX_DEPTH = 160
"""The deepest a tree may nest (components above the deepest one). Deeper trees would
exhaust Python's recursion limit in layout and drawing, so `pack` refuses them."""


class Container(Component[Style]):
    """Holds children, moves the focus between them and routes events.

    Args:
        position: (x, y) of the container's origin relative to its own parent.
        size: (width, height); hit tests go to the children. None: (0, 0).
        keys: which inputs navigate and activate, and when (see NavigationKeys).
        actions: the UI action map (the root's serves the whole tree; default
            `guikit.actions.DEFAULT_ACTIONS`).
        theme: the theme layout measures with (the root's serves the whole tree;
            None: the theme it is drawn with, else `Theme.default()`).
        visible: a hidden container draws nothing and takes no events.
        enabled: a disabled container ignores every event.
        min_size, max_size: what layout may give it (see Component).
        layout_direction: "inherit" (the parent's; at the top, the language's), "ltr" or
            "rtl" (see guikit.gui.direction).
    """

    family = "layout"
    is_container = True
    layout_direction: Observable[str] = Observable(
        "inherit", convert=checked_direction, redraw=False, notify="_direction_changed",
        doc="'inherit', 'ltr' or 'rtl': which way the children run.")
    _layout_direction: str  # the value behind `layout_direction`
    sequential_navigation = True
    """Plain containers step through children in pack order; layout boxes by geometry."""

    def __init__(
        self,
        *,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] | None = None,
        keys: NavigationKeys = DEFAULT_KEYS,
        actions: UIActions | None = None,
        theme: Theme | None = None,
        visible: bool = True,
        enabled: bool = True,
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
        layout_direction: str = "inherit",
    ) -> None:
        super().__init__(position=position, size=size, visible=visible, enabled=enabled,
                         min_size=min_size, max_size=max_size)
        self.layout_direction = layout_direction
        self._language_direction: str | None = None
        self._children: list[Component] = []
        self._selected_index: int | None = None
        self.keys = keys
        self._actions = actions
        # This container's Root while it is the top of a tree (or was, and keeps its
        # settings): held when made here, weakly when made by hand (`Root(content)`).
        self._root_slot: Root | weakref.ref[Root] | None = None
        # How many levels of components lie below this container (the depth limit).
        self._height = 0
        # Layout: this container must re-arrange its children / something below must.
        self._layout_dirty = True
        self._subtree_dirty = False
        self._arranged_for: tuple[float, float] | None = None
        self._container_count = 0
        # Retained drawing: one recorded list per child, the composed list, and the
        # renderer cache key they were recorded under (a theme change replaces it).
        self._segments: list[DrawList | None] = []
        self._drawing: DrawList | None = None
        self._background: DrawList | None = None
        self._background_stale = True
        self._cache_key: object = None
        # Children whose drawing went stale since the last rebuild: a rebuild visits
        # only these, not every child.
        self._stale: set[Component] = set()
        self._indices: dict[Component, int] = {}
        if theme is not None:
            self.theme = theme

    @property
    def is_selectable(self) -> bool:
        """Always False: a container is never focused itself (it may be on the path)."""
        return False

    # -- the Root ---------------------------------------------------------------------------

    @property
    def root(self) -> Root:
        """The Root of this container's tree (the top's, made on first use)."""
        top = cast("Container", self.top)  # the top of a container's tree is one
        return top._tree_root()

    def _own_root(self) -> Root | None:
        slot = self._root_slot
        if isinstance(slot, weakref.ref):
            root = slot()
            if root is None or root.content is not self:
                self._root_slot = None  # the Root made by hand is gone, or holds another
                return None
            return root
        return slot

    def _tree_root(self) -> Root:
        root = self._own_root()
        if root is None:
            root = Root.for_container(self)
            self._root_slot = root
        return root

    def attach_root(self, root: Root | None) -> None:
        """Become (or, with None, stop being) the content of `root`; `Root.content` calls
        this (set that instead).

        Raises:
            ValueError: when another Root made by hand holds this container.
        """
        current = self._own_root()
        if root is None:
            if current is not None and isinstance(self._root_slot, weakref.ref):
                self._root_slot = None
            return
        if current is root:
            return
        if current is not None and isinstance(self._root_slot, weakref.ref):
            raise ValueError(f"{self!r} is already the content of {current!r}")
        if current is not None:
            # The Root this container made for itself: what it was given carries over.
            root.theme = root.theme or current.theme
            if root.window_size is None:
                root.window_size = current.window_size
            current.reset()
        self._root_slot = weakref.ref(root)

    # -- configuration --------------------------------------------------------------------

    @property
    def actions(self) -> UIActions:
        """The UI action map: this container's own, else an ancestor's, else the Root's."""
        return super().actions

    @actions.setter
    def actions(self, value: UIActions | None) -> None:
        self._actions = value

    @property
    def theme(self) -> Theme | None:
        """The theme layout measures with, or None (the drawing theme / the default).

        It is the Root's (`root.theme`): setting it on a container packed into another
        keeps it for when the container is the top of a tree again.
        """
        root = self._own_root()
        return None if root is None else root.theme

    @theme.setter
    def theme(self, value: Theme | None) -> None:
        if value is None and self._own_root() is None:
            return
        self._tree_root().theme = value

    @property
    def window_size(self) -> tuple[float, float] | None:
        """The window's size, for a top anchored in it (the Root's `window_size`)."""
        root = self._own_root()
        return None if root is None else root.window_size

    @window_size.setter
    def window_size(self, value: tuple[float, float] | None) -> None:
        if value is None and self._own_root() is None:
            return
        self._tree_root().window_size = value

    @property
    def text_service(self) -> TextService:
        """Where this tree's text fields start text input (the Root's `text_service`)."""
        return self.root.text_service

    @text_service.setter
    def text_service(self, value: TextService | None) -> None:
        self._tree_root().text_service = value

    # -- children -------------------------------------------------------------------------

    @property
    def children(self) -> Sequence[Component]:
        """The packed components, in pack (drawing) order; a read-only view."""
        return tuple(self._children)

    def __len__(self) -> int:
        return len(self._children)

    def __iter__(self) -> Iterator[Component]:
        return iter(tuple(self._children))

    def pack(self, component: ComponentT) -> ComponentT:
        """Add a child; focus it when nothing is focused yet and it can take focus.

        Args:
            component: a component that has no parent yet.

        Returns:
            The component, so `button = menu.pack(Button("Play"))` reads well.

        Raises:
            ValueError: when the component already has a parent, is this container or one
                of its ancestors, is the content of a Root made by hand, or would nest
                the tree deeper than `MAX_DEPTH`.
            TypeError: when it is not a Component.
        """
        if not isinstance(component, Component):
            raise TypeError(f"can only pack a Component, got {type(component).__name__}")
        if component.parent is not None:
            raise ValueError(f"{component!r} is already packed into {component.parent!r}")
        depth = 0
        ancestor: Component | None = self
        while ancestor is not None:
            if ancestor is component:
                raise ValueError(f"cannot pack {component!r} into itself or its descendant")
            depth += 1
            ancestor = ancestor.parent
        # The class flag, not isinstance: against these ABCs it is slow, and this runs for
        # every row a ListView brings into view.
        box = cast("Container", component) if component.is_container else None
        below = 0 if box is None else box._height
        if depth + below > MAX_DEPTH:
            raise ValueError(f"packing {component!r} would nest the tree {depth + below} "
                             f"levels deep; the limit is MAX_DEPTH = {MAX_DEPTH}")
        if box is not None:
            own = box._own_root()
            if own is not None and isinstance(box._root_slot, weakref.ref):
                raise ValueError(f"{component!r} is the content of {own!r}; set its "
                                 "content to None before packing it")
            if own is not None:
                own.reset()  # its popups and input state belong to the tree it leaves
            # A packed subtree starts off the focus path; it enters it when selected.
            box.clear_focus()
            self._container_count += 1
        else:
            component._mark_selected(False)
            component.deactivate()
        component._set_hovered(False)
        index = len(self._children)
        self._indices[component] = index
        self._children.append(component)
        self._segments.append(None)
        component._set_parent(self)
        self._grow_height(below + 1)
        component._dirty = True
        self._stale.add(component)
        self.invalidate()
        self._on_child_layout_changed(component)
        if self._selected_index is None and _can_take_focus(component):
            if self._on_path():
                self._select_child(index, 1)
            else:
                self._notify_availability()
        return component

    def remove(self, component: Component) -> None:
        """Take a child out; its parent becomes None.

        When it held the focus, the next child that can take focus takes over. The
        removed component is deselected and deactivated (a removed container keeps
        a focus of its own, as any root does).

        Raises:
            ValueError: when the component is not a child of this container.
        """
        index = self._index_of(component)
        root = self.root
        was_selected = index == self._selected_index
        if was_selected:
            self._release_child(component)
            self._selected_index = None
        elif self._selected_index is not None and index < self._selected_index:
            self._selected_index -= 1
        del self._children[index]
        del self._segments[index]
        self._indices = {child: i for i, child in enumerate(self._children)}
        self._stale.discard(component)
        component._set_parent(None)
        component._set_hovered(False)
        if component.is_container:
            box = cast("Container", component)
            self._container_count -= 1
            box.clear_focus()
            box._select_first_from(0)
            self._shrink_height(box._height + 1)
        else:
            component.deactivate()
            self._shrink_height(1)
        if was_selected and not self._select_first_from(index):
            self._notify_availability()
        self.invalidate()
        self._on_child_layout_changed(component)
        _tell_removed(component)
        root.left_tree(component)

    def _grow_height(self, height: int) -> None:
        node: Container | None = self
        while node is not None and node._height < height:
            node._height = height
            height += 1
            node = node.parent

    def _shrink_height(self, removed: int) -> None:
        """A child `removed` levels tall left: the heights above may drop (only a child as
        tall as its container's height can lower it, so most removals stop at once)."""
        node: Container | None = self
        while node is not None and removed >= node._height:
            height = max((cast("Container", child)._height + 1 if child.is_container else 1
                          for child in node._children), default=0)
            if height == node._height:
                return
            removed = node._height + 1  # what this node gave its parent before
            node._height = height
            node = node.parent

    def clear(self) -> None:
        """Remove every child."""
        for child in list(self._children):
            self.remove(child)

    def _index_of(self, component: Component) -> int:
        index = self._indices.get(component)
        if index is None:
            raise ValueError(f"{component!r} is not a child of {self!r}")
        return index

    # -- selection (the focus path) ---------------------------------------------------------

    @property
    def selected_index(self) -> int | None:
        """Index of the selected child (the one on the focus path), or None."""
        return self._selected_index

    @property
    def selected(self) -> Component | None:
        """The selected child (a widget, or a container holding the focus), or None."""
        index = self._selected_index
        return None if index is None else self._children[index]

    @property
    def focused(self) -> Component | None:
        """The focused widget under this container: the end of the selection path."""
        node: Component = self
        while node.is_container:  # a class flag: isinstance against ABCs is slow here
            container = cast("Container", node)
            index = container._selected_index
            if index is None:
                return None
            node = container._children[index]
        return node

    def select(self, index: int | None = None) -> bool:  # type: ignore[override]  # by index
        """Select the child at `index` (moving the tree's focus to it or into it).

        A child that cannot take focus (not selectable, hidden, disabled, or a container
        with nothing focusable) is left alone.

        Args:
            index: a child index (negative counts from the end).

        Returns:
            True when the child at `index` is now selected.

        Raises:
            TypeError: when called without an index (a container is never selected).
            IndexError: when there is no child at `index`.
        """
        if index is None:
            raise TypeError("Container.select needs a child index; a container is not selectable")
        count = len(self._children)
        if not -count <= index < count:
            raise IndexError(f"no child at index {index} (the container has {count})")
        index %= count
        if not _can_take_focus(self._children[index]):
            return False
        self._select_child(index, 1)
        self._clear_hover()
        return True

    def select_next(self) -> None:
        """Select the next child that can take focus, wrapping; nothing when there is none."""
        if self.step_focus(1, wrap=True):
            self._clear_hover()

    def select_previous(self) -> None:
        """Select the previous child that can take focus, wrapping; nothing when none can."""
        if self.step_focus(-1, wrap=True):
            self._clear_hover()

    def _clear_hover(self) -> None:
        self.root.clear_hover()

    def _on_path(self) -> bool:
        return self.parent is None or self._is_selected

    def _ensure_on_path(self) -> None:
        if self._on_path():
            return
        parent = self.parent
        assert parent is not None
        parent._ensure_on_path()
        parent._select_child(parent._index_of(self), None)

    def _release_child(self, child: Component) -> None:
        if child.is_container:
            cast("Container", child).clear_focus()
        else:
            child._mark_selected(False)

    def clear_focus(self) -> None:
        """Take this container and everything under it off the focus path."""
        current = self.selected
        self._selected_index = None
        if current is not None:
            self._release_child(current)
        self._is_selected = False

    def _select_child(self, index: int, enter: int | None) -> None:
        """Put the child at `index` on the focus path; a container child then focuses its
        first (enter=1) or last (-1) focusable widget, or nothing yet (None)."""
        self._ensure_on_path()
        child = self._children[index]
        if index != self._selected_index:
            current = self.selected
            self._selected_index = index
            if current is not None:
                self._release_child(current)
            if child.is_container:
                child._is_selected = True
            else:
                child._mark_selected(True)
        if child.is_container and enter is not None:
            box = cast("Container", child)
            if box._selected_index is None:
                box._enter(enter)

    def _descendant_focused(self, widget: Component) -> None:
        """Hook: `widget`, somewhere under this container, just took the focus."""

    def _enter(self, step: int) -> bool:
        order = range(len(self._children)) if step > 0 else range(len(self._children) - 1, -1, -1)
        for index in order:
            if _can_take_focus(self._children[index]):
                self._select_child(index, step)
                return True
        return False

    def select_path_to(self, widget: Component) -> None:
        """Select the path from this container down to `widget`, making it the focused one
        (`Root.focus` checks it can take focus first).

        Raises:
            ValueError: when `widget` is not inside this container.
        """
        path = []
        node: Component | None = widget
        while node is not None and node is not self:
            path.append(node)
            node = node.parent
        if node is None:
            raise ValueError(f"{widget!r} is not inside {self!r}")
        container: Container = self
        for child in reversed(path):
            container._select_child(container._index_of(child), None)
            if child.is_container:
                container = cast("Container", child)

    def step_focus(self, step: int, *, wrap: bool) -> bool:
        """Select the next (step=1) or previous (-1) child that can take focus, entering
        a container child at its first (last) widget.

        Returns:
            True when a child was selected.
        """
        count = len(self._children)
        start = self._selected_index
        if start is None:
            # Nothing selected (say every child was disabled): start from the edge.
            start = -1 if step > 0 else count
        for offset in range(1, count + 1):
            index = start + step * offset
            if not wrap and not 0 <= index < count:
                return False
            index %= count
            if _can_take_focus(self._children[index]):
                child = self._children[index]
                if index == self._selected_index and child.is_container:
                    # Wrapped round to the container holding the focus: start it over.
                    cast("Container", child).clear_focus()
                    self._selected_index = None
                self._select_child(index, step)
                return True
        return False

    def _select_first_from(self, start: int) -> bool:
        count = len(self._children)
        for offset in range(count):
            index = (start + offset) % count
            if _can_take_focus(self._children[index]):
                self._select_child(index, 1)
                return True
        return False

    def _on_child_availability_changed(self, child: Component) -> None:
        # A selected child that was hidden or disabled hands the focus on; a child that
        # became available takes it when nothing has it.
        index = self._index_of(child)
        if index == self._selected_index and not _can_take_focus(child):
            self._release_child(child)
            self._selected_index = None
            if not self._select_first_from(index + 1):
                self._notify_availability()
        elif self._selected_index is None and _can_take_focus(child):
            if self._on_path():
                self._select_child(index, 1)
            else:
                self._notify_availability()
        if child.is_container and not (child._visible and child._enabled):
            cast("Container", child).clear_focus()

    @property
    def wants_text_input(self) -> bool:
        """Whether the focused widget takes typed text (a backend may start IME input)."""
        focused = self.focused
        return focused is not None and focused.accepts_text

    @property
    def popups(self) -> PopupLayer:
        """The popups drawn above this container's whole tree (its Root's layer)."""
        return self.root.popups

    # -- hover and pointer capture (the Root's) -------------------------------------------

    @property
    def hovered_widget(self) -> Component | None:
        """The selectable widget under the pointer (`root.hovered`), or None."""
        return self.root.hovered

    @property
    def pointer_capture(self) -> Component | None:
        """The component receiving every pointer event until the release, or None."""
        return self.root.pointer_capture

    def capture_pointer_for(self, widget: Component) -> None:
        """Send every pointer event to `widget` until the left button's release."""
        self.root.capture_pointer(widget)

    def release_pointer(self) -> None:
        """End a pointer capture early."""
        self.root.release_pointer()

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Route an event through this container's tree: its Root's `handle_event`
        (see `guikit.gui.routing`).

        Returns:
            True when the event was consumed here or by a child.
        """
        return self.root.handle_event(event)

    def on_event(self, event: Event) -> bool:
        """This container's own reaction to an event a descendant did not consume.

        The default navigates (`guikit.gui.navigation.react`): the NavigationKeys' inputs
        and the UI actions' directions. Subclasses (a scroll box taking the wheel, a
        dialog trapping Tab) override it and call `super().on_event(event)` for the rest.

        Returns:
            True when consumed.
        """
        return navigation.react(self, event)

    def update(self, dt: float) -> None:
        """Advance the tree's time by `dt` seconds (`Root.update`: tooltips, animations)."""
        self.root.update(dt)

    def focus_candidates(self) -> list[tuple[Component, tuple[float, float, float, float]]]:
        """Every widget under this container that can take focus, depth-first in pack
        order, with its window rectangle (x, y, width, height); hidden or disabled
        containers are skipped with all they hold. `guikit.gui.focus` chooses among them."""
        found: list[tuple[Component, tuple[float, float, float, float]]] = []
        ox, oy = self.absolute_position
        # An explicit stack of (children, next index, x, y): no recursion, since directional
        # moves walk the tree on every key press and trees may nest MAX_DEPTH deep.
        # Children typed Any: no cast() call per child in this loop.
        stack: list[tuple[list[Any], int, float, float]] = [(self._children, 0, ox, oy)]
        while stack:
            children, index, ox, oy = stack.pop()
            while index < len(children):
                child = children[index]
                index += 1
                if not (child._visible and child._enabled):
                    continue
                cx, cy = child._position
                if child.is_container:
                    stack.append((children, index, ox, oy))
                    stack.append((child._children, 0, ox + cx, oy + cy))
                    break
                if child.is_selectable:
                    width, height = child._size
                    found.append((child, (ox + cx, oy + cy, width, height)))
        return found

    def directional_target(self, current: Component | None, direction: str, *,
                           wrap: bool) -> tuple[Component | None, bool, Component | None]:
        """Where a directional move from `current` goes among this container's focusable
        widgets, in one walk of the tree (`guikit.gui.focus.spatial_target`'s choice over
        `focus_candidates()`, then with `wrap` `wrap_target`'s).

        Returns:
            (the first candidate in tab order, or None when there is none; whether
            `current` is a candidate; the target, or None).
        """
        return focus_walk.directional_target(self, current, direction, wrap=wrap)

    def hit(self, x: float, y: float) -> Component | None:
        """The deepest visible component under window pixel (x, y), or None."""
        ox, oy = self.absolute_position
        return self._hit_local(x - ox, y - oy)

    def _hit_local(self, x: float, y: float) -> Component | None:
        # Local rectangles only, topmost (last drawn) first: cheap for 1,000 buttons.
        children: list[Any] = self._children  # Any: no cast() call per child in this loop
        for index in range(len(children) - 1, -1, -1):
            child = children[index]
            if not child._visible:
                continue
            left, top = child._position
            if child.is_container:
                if not child._enabled:
                    continue
                found = child._hit_local(x - left, y - top)
                if found is not None:
                    return found
            # The size only for a child whose corner lies above and left of the point.
            if left <= x and top <= y:
                width, height = child._size
                if x < left + width and y < top + height:
                    return child
        return None

    # -- layout ---------------------------------------------------------------------------

    def layout(self) -> None:
        """Run the pending layout of this container's whole tree now.

        Drawing, hit testing and navigation run it themselves; call it to read
        positions right after building or changing a screen.
        """
        top = self.top
        if top.is_container:
            cast("Container", top)._run_layout()

    def _run_layout(self) -> None:
        """Lay out the tree this container is the root of, only what changed."""
        language = localizer.default.direction()
        if language != self._language_direction:  # a language written the other way
            self._language_direction = language
            relayout_tree(self)
        if not (self._layout_dirty or self._subtree_dirty):
            return
        if self.parent is None:
            self._place_as_root()
        self._layout_pass()

    def _place_as_root(self) -> None:
        width, height = self.preferred_size
        x, y = self._position
        window = self.window_size
        if self._anchor is not None and window is not None:
            x, y = anchored_position(self._anchor, self._anchor_offset, (width, height),
                                     (0.0, 0.0, *window))
            if direction_of(self) == "rtl":  # anchored in the window: mirrored in it too
                x = window[0] - x - width
        self._apply_rect(x, y, width, height)

    def _layout_pass(self) -> None:
        if self._layout_dirty or self._arranged_for != self._size:
            self._layout_dirty = False
            self._arranged_for = self._size
            self.arrange()
            if direction_of(self) == "rtl":
                mirror_placed(self, self._mirrored_children())
        if self._container_count:
            for child in self._children:
                if not child.is_container:  # a class flag: isinstance against ABCs is slow
                    continue
                box = cast("Container", child)
                if box._layout_dirty or box._subtree_dirty or box._arranged_for != box._size:
                    box._layout_pass()
        self._layout_dirty = False
        self._subtree_dirty = False

    def arrange(self) -> None:
        """Place the children (a layout container's one job).

        A plain Container leaves hand-placed children where they are; it gives anchored
        children and child containers their preferred size, and places anchored ones in
        its own rectangle (a root of size 0 x 0 uses the window).
        """
        area = self._anchor_area()
        for child in self._children:
            if child._anchor is None and not child.is_container:
                continue
            if not child._visible:
                continue
            width, height = child.preferred_size
            x, y = child._position
            if child._anchor is not None and area is not None:
                x, y = anchored_position(child._anchor, child._anchor_offset, (width, height),
                                         area)
            child._apply_rect(x, y, width, height)

    def _mirrored_children(self) -> list[Component]:
        """What `arrange` placed by rule, which a right-to-left direction mirrors: here the
        anchored children (hand-placed ones keep their positions)."""
        return [child for child in self._children if child._visible and child._anchor is not None]

    def _direction_changed(self, _direction: str) -> None:
        relayout_tree(self)
        self._mark_ancestors()
        self.invalidate()

    def _anchor_area(self) -> tuple[float, float, float, float] | None:
        width, height = self._size
        if width > 0 and height > 0:
            return (0.0, 0.0, width, height)
        window = self.window_size if self.parent is None else None
        if window is not None:
            wx, wy = self._position
            return (-wx, -wy, *window)
        return None

    def _on_child_layout_changed(self, child: Component) -> None:
        if not self._layout_affected_by(child):
            return
        self._layout_dirty = True
        if self._sized_by_children():
            self.invalidate_layout()
        self._mark_ancestors()

    def _layout_affected_by(self, child: Component) -> bool:
        # A hand-placed leaf changes nothing in a plain container's arrangement.
        return child._anchor is not None or child.is_container

    def _sized_by_children(self) -> bool:
        return False

    def invalidate_layout(self) -> None:
        """Re-arrange this container's children, and tell the parent if its size changed."""
        self._layout_dirty = True
        self._mark_ancestors()
        super().invalidate_layout()

    def _placement_changed(self) -> None:
        self._layout_dirty = True  # a root re-anchors itself in the window
        super()._placement_changed()

    @property
    def layout_pending(self) -> bool:
        """Whether this container, or something below it, waits for a layout run."""
        return self._layout_dirty or self._subtree_dirty

    def invalidate_placement(self) -> None:
        """Place this container again on the next layout (a top re-anchors in the window)."""
        self._layout_dirty = True

    def _mark_ancestors(self) -> None:
        node = self.parent
        while node is not None and not node._subtree_dirty:
            node._subtree_dirty = True
            node = node.parent

    def invalidate_background(self) -> None:
        """The background (`draw_background`) changed: record it again on the next draw."""
        self._background_stale = True
        self.invalidate()

    def _on_resized(self) -> None:
        self._background_stale = True
        self._layout_dirty = True
        self._mark_ancestors()

    def remeasure(self) -> None:
        """Forget every measured size in this container's tree (the theme changed)."""
        stack: list[Component] = [self]
        while stack:
            node = stack.pop()
            node._forget_measurements()
            if node.is_container:
                box = cast("Container", node)
                box._layout_dirty = True
                box._subtree_dirty = True
                stack.extend(box._children)

    # -- drawing --------------------------------------------------------------------------

    def _on_child_invalidated(self, child: Component) -> None:
        self._stale.add(child)
        if not self._dirty:
            self.invalidate()

    def draw_background(self, renderer: Renderer) -> None:
        """Hook: draw behind the children, in this container's coordinates (origin 0, 0).

        Recorded once per rebuild (when something in the container changed) and replayed
        each frame; the plain Container draws nothing here.
        """

    def draw(self, renderer: Renderer) -> None:
        """Draw the children under this container's position, re-recording only what changed."""
        if not self._visible:
            return
        root = self._prepare_top(renderer)
        if self._dirty or self._cache_key is not renderer.cache_key:
            self._rebuild(renderer)
        if root is not None and self.has_effect:  # a child's effect is its parent's to apply
            with renderer.effect(opacity=self.opacity, offset=self.offset):
                self._replay(renderer)
        else:
            self._replay(renderer)
        if root is not None:
            root.draw_popups(renderer)

    def _replay(self, renderer: Renderer) -> None:
        if self._background is not None:
            renderer.replay(self._background, self._position)
        if self._drawing is not None:
            renderer.replay(self._drawing, self._position)

    def _prepare_top(self, renderer: Renderer) -> Root | None:
        """For the top of a tree: its Root, prepared for drawing (theme, window, layout)."""
        if self.parent is not None:
            return None
        root = self._tree_root()
        root.prepare(renderer)
        return root

    def _rebuild(self, renderer: Renderer) -> None:
        key = renderer.cache_key
        everything = self._cache_key is not key or self._drawing is None
        segments = self._segments
        if everything:
            changed = list(range(len(self._children)))
        else:
            where = self._indices
            stale = self._stale
            if len(stale) == 1:  # the common case: one child changed (a label's text)
                index = where.get(next(iter(stale)))
                changed = [] if index is None else [index]
            else:
                changed = sorted(where[child] for child in stale if child in where)
        self._stale = set()
        for index in changed:
            segments[index] = self._record_child(renderer, self._children[index])
        self._drawing = renderer.compose(
            segments, None if everything else self._drawing, None if everything else changed
        )
        if type(self).draw_background is not Container.draw_background and (
                everything or self._background_stale or self._background is None):
            self._background_stale = False
            renderer.begin_recording()
            try:
                self.draw_background(renderer)
            finally:
                self._background = renderer.end_recording()
        self._cache_key = key
        self._dirty = False

    def _mark_clean(self) -> None:
        # A container skipped while hidden keeps its stale children: stay dirty for them.
        if not self._stale:
            self._dirty = False

    @staticmethod
    def _record_child(renderer: Renderer, child: Component) -> DrawList:
        look = None
        if child.records_by_look and child._visible and child._opacity_value == 1.0 \
                and child._draw_offset == (0.0, 0.0):
            look = child.look_key()
            looks = child._looks
            if looks is not None and child._looks_for is renderer.cache_key:
                kept = looks.get(look)
                if kept is not None and child.look_reused():  # a look it had, and no more
                    child._mark_clean()
                    return kept
        renderer.begin_recording()
        try:
            if child._visible:
                # A fade or a drawn move (Component.opacity, offset): has_effect, read
                # without the property (this runs for every re-recorded child).
                if child._opacity_value != 1.0 or child._draw_offset != (0.0, 0.0):
                    with renderer.effect(opacity=child.opacity, offset=child.offset):
                        child.draw(renderer)
                else:
                    child.draw(renderer)
        finally:
            drawing = renderer.end_recording()
        if look is not None and child._look_keepable:
            _keep_look(renderer, child, look, drawing)
        child._mark_clean()
        return drawing

    def __repr__(self) -> str:
        return f"<{type(self).__name__} with {len(self._children)} children>"


LOOKS_KEPT = 8
"""At most this many drawings are kept by look for one widget (a state combination
seen more is recorded again)."""


def _keep_look(renderer: Renderer, child: Component, look: object, drawing: DrawList) -> None:
    """Keep `drawing` as `child`'s drawing of `look` under the renderer's cache key."""
    looks = child._looks
    if looks is None or child._looks_for is not renderer.cache_key:
        looks = child._looks = {}
        child._looks_for = renderer.cache_key
    if len(looks) >= LOOKS_KEPT:
        looks.clear()
    looks[look] = drawing


def _can_take_focus(component: Component) -> bool:
    """A widget that can be selected, or a shown, enabled container holding one."""
    # An explicit stack, not recursion: trees may nest up to MAX_DEPTH.
    stack = [component]
    while stack:
        node = stack.pop()
        if node.is_container:
            if node._visible and node._enabled:
                stack.extend(cast("Container", node)._children)
        elif node.can_be_selected:
            return True
    return False


def _tell_removed(component: Component) -> None:
    """Call `on_removed` on `component` and everything it holds."""
    stack = [component]
    while stack:
        node = stack.pop()
        node.on_removed()
        if node.is_container:
            stack.extend(cast("Container", node)._children)


def anchored_position(anchor: str, offset: tuple[float, float], size: tuple[float, float],
                      area: tuple[float, float, float, float]) -> tuple[float, float]:
    """Top-left corner of a `size` box anchored in `area` (x, y, width, height)."""
    ax, ay, aw, ah = area
    width, height = size
    horizontal = "left" if "left" in anchor else "right" if "right" in anchor else "center"
    vertical = "top" if "top" in anchor else "bottom" if "bottom" in anchor else "center"
    x = {"left": ax, "center": ax + (aw - width) / 2.0, "right": ax + aw - width}[horizontal]
    y = {"top": ay, "center": ay + (ah - height) / 2.0, "bottom": ay + ah - height}[vertical]
    return round(x + offset[0]), round(y + offset[1])
