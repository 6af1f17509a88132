"""A component that holds other components (the book's GUI::Container).

The container owns its children (a plain list: strong references); each child
points back only through a weak reference. It moves the selection with the
keyboard on key *release* (so a tap moves exactly one step), follows the mouse,
and while its selected child is active hands that child every event.

Drawing is retained: the container keeps one recorded draw list per child and
a composed list for all of them. A frame where nothing changed replays the
composed list (one dirty check); a frame where two buttons changed re-records
those two and recomposes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.events import (
    Key,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.gui.component import Component

if TYPE_CHECKING:
    from guikit.events import Event
    from guikit.render.base import DrawList, Renderer


@dataclass(frozen=True)
class NavigationKeys:
    """Which keys move a container's selection and activate its selected child.

    The defaults are the book's: W or Up selects the previous child, S or Down
    the next, Return or Space activates.
    """

    previous: frozenset[Key] = frozenset({Key.W, Key.UP})
    next: frozenset[Key] = frozenset({Key.S, Key.DOWN})
    activate: frozenset[Key] = frozenset({Key.RETURN, Key.SPACE})

    @classmethod
    def of(
        cls,
        *,
        previous: Iterable[Key] = (Key.W, Key.UP),
        next: Iterable[Key] = (Key.S, Key.DOWN),
        activate: Iterable[Key] = (Key.RETURN, Key.SPACE),
    ) -> NavigationKeys:
        """Build from any iterables of keys."""
        return cls(frozenset(previous), frozenset(next), frozenset(activate))


DEFAULT_KEYS = NavigationKeys()


class Container(Component):
    """Holds children, moves the selection between them and routes events.

    Args:
        position: (x, y) of the container's origin relative to its own parent.
        size: (width, height); used only for layout, hit tests go to the children.
        keys: which keys navigate and activate (default: W/Up, S/Down, Return/Space).
        visible: a hidden container draws nothing and takes no mouse events.
        enabled: a disabled container ignores every event.
    """

    def __init__(
        self,
        *,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] = (0.0, 0.0),
        keys: NavigationKeys = DEFAULT_KEYS,
        visible: bool = True,
        enabled: bool = True,
    ) -> None:
        super().__init__(position=position, size=size, visible=visible, enabled=enabled)
        self._children: list[Component] = []
        self._selected_index: int | None = None
        self._pressed: Component | None = None
        self.keys = keys
        # Retained drawing: one recorded list per child, the composed list, and the
        # renderer cache key they were recorded under (a theme change replaces it).
        self._segments: list[DrawList | None] = []
        self._drawing: DrawList | None = None
        self._cache_key: object = None
        # Children whose drawing went stale since the last rebuild: a rebuild visits
        # only these, not every child.
        self._stale: set[Component] = set()
        self._indices: dict[Component, int] = {}

    @property
    def is_selectable(self) -> bool:
        """Always False: a container is never selected itself."""
        return False

    # -- children -------------------------------------------------------------------------

    @property
    def children(self) -> Sequence[Component]:
        """The packed components, in pack (drawing) order; a read-only view."""
        return tuple(self._children)

    def __len__(self) -> int:
        return len(self._children)

    def __iter__(self) -> Any:
        return iter(tuple(self._children))

    def pack(self, component: Component) -> Component:
        """Add a child; select it when nothing is selected yet and it can be selected.

        Args:
            component: a component that has no parent yet.

        Returns:
            The component, so `button = menu.pack(Button("Play"))` reads well.

        Raises:
            ValueError: when the component already has a parent, or is this container
                or one of its ancestors.
            TypeError: when it is not a Component.
        """
        if not isinstance(component, Component):
            raise TypeError(f"can only pack a Component, got {type(component).__name__}")
        if component.parent is not None:
            raise ValueError(f"{component!r} is already packed into {component.parent!r}")
        ancestor: Component | None = self
        while ancestor is not None:
            if ancestor is component:
                raise ValueError(f"cannot pack {component!r} into itself or its descendant")
            ancestor = ancestor.parent
        self._indices[component] = len(self._children)
        self._children.append(component)
        self._segments.append(None)
        component._set_parent(self)
        component._dirty = True
        self._stale.add(component)
        self.invalidate()
        if self._selected_index is None and component.can_be_selected:
            self.select(len(self._children) - 1)
        return component

    def remove(self, component: Component) -> None:
        """Take a child out; its parent becomes None.

        When it was the selected child, the next one that can be selected takes over.

        Raises:
            ValueError: when the component is not a child of this container.
        """
        index = self._index_of(component)
        was_selected = index == self._selected_index
        if was_selected:
            component.deselect()
            self._selected_index = None
        elif self._selected_index is not None and index < self._selected_index:
            self._selected_index -= 1
        del self._children[index]
        del self._segments[index]
        self._indices = {child: i for i, child in enumerate(self._children)}
        self._stale.discard(component)
        component._set_parent(None)
        if self._pressed is component:
            self._pressed = None
        if was_selected:
            self._select_first_from(index)
        self.invalidate()

    def clear(self) -> None:
        """Remove every child."""
        for child in list(self._children):
            self.remove(child)

    def _index_of(self, component: Component) -> int:
        index = self._indices.get(component)
        if index is None:
            raise ValueError(f"{component!r} is not a child of {self!r}")
        return index

    # -- selection ------------------------------------------------------------------------

    @property
    def selected_index(self) -> int | None:
        """Index of the selected child, or None."""
        return self._selected_index

    @property
    def selected(self) -> Component | None:
        """The selected child, or None."""
        index = self._selected_index
        return None if index is None else self._children[index]

    def select(self, index: int | None = None) -> bool:  # type: ignore[override]
        """Select the child at `index`, deselecting the previous one.

        A child that is not selectable, not visible or not enabled is left alone.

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
        child = self._children[index]
        if not child.can_be_selected:
            return False
        if index != self._selected_index:
            current = self.selected
            if current is not None:
                current.deselect()
            child.select()
            self._selected_index = index
        return True

    def select_next(self) -> None:
        """Select the next child that can be selected, wrapping; nothing when there is none."""
        self._step(+1)

    def select_previous(self) -> None:
        """Select the previous child that can be selected, wrapping; nothing when there is none."""
        self._step(-1)

    def _step(self, direction: int) -> None:
        count = len(self._children)
        start = self._selected_index
        if start is None:
            # Nothing selected (say every child was disabled): start from the edge.
            start = -1 if direction > 0 else count
        for offset in range(1, count + 1):
            index = (start + direction * offset) % count
            if self._children[index].can_be_selected:
                self.select(index)
                return

    def _select_first_from(self, start: int) -> None:
        count = len(self._children)
        for offset in range(count):
            index = (start + offset) % count
            if self._children[index].can_be_selected:
                self.select(index)
                return

    def _on_child_availability_changed(self, child: Component) -> None:
        # A selected child that was hidden or disabled hands the selection on; a child
        # that became available is selected when nothing is.
        index = self._index_of(child)
        if index == self._selected_index and not child.can_be_selected:
            child.deselect()
            self._selected_index = None
            if child.is_active:
                child.deactivate()
            self._select_first_from(index + 1)
        elif self._selected_index is None and child.can_be_selected:
            self.select(index)

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Route an event: to the active child alone, else to navigation and the mouse.

        Returns:
            True when the event was consumed here or by a child.
        """
        if not (self._enabled and self._visible):
            return False
        selected = self.selected
        if selected is not None and selected.is_active:
            return selected.handle_event(event)
        if isinstance(event, KeyReleased):
            return self._handle_key(event.key)
        if isinstance(event, MouseMoved):
            return self._handle_hover(event)
        if isinstance(event, MouseButtonPressed) and event.button == MouseButton.LEFT:
            return self._handle_press(event)
        if isinstance(event, MouseButtonReleased) and event.button == MouseButton.LEFT:
            return self._handle_release(event)
        return False

    def _handle_key(self, key: Key) -> bool:
        keys = self.keys
        if key in keys.previous:
            self.select_previous()
            return True
        if key in keys.next:
            self.select_next()
            return True
        if key in keys.activate:
            selected = self.selected
            if selected is not None and selected.can_be_selected:
                selected.activate()
                return True
        return False

    def _child_at(self, x: float, y: float) -> tuple[int, Component] | None:
        """The topmost visible leaf child under (x, y) (nested containers excluded)."""
        # One walk up the parent chain, then local rectangles: cheap for 1,000 buttons.
        origin_x, origin_y = self.absolute_position
        x -= origin_x
        y -= origin_y
        for index in range(len(self._children) - 1, -1, -1):
            child = self._children[index]
            if not child._visible or isinstance(child, Container):
                continue
            left, top = child._position
            width, height = child._size
            if left <= x < left + width and top <= y < top + height:
                return index, child
        return None

    def _forward_to_containers(self, event: Event) -> bool:
        for child in reversed(self._children):
            if isinstance(child, Container) and child.handle_event(event):
                return True
        return False

    def _handle_hover(self, event: MouseMoved) -> bool:
        hit = self._child_at(event.x, event.y)
        if hit is not None and hit[1].can_be_selected:
            self.select(hit[0])
            return True
        return self._forward_to_containers(event)

    def _handle_press(self, event: MouseButtonPressed) -> bool:
        hit = self._child_at(event.x, event.y)
        if hit is not None and hit[1].can_be_selected:
            self.select(hit[0])
            self._pressed = hit[1]
            return True
        self._pressed = None
        return self._forward_to_containers(event)

    def _handle_release(self, event: MouseButtonReleased) -> bool:
        pressed, self._pressed = self._pressed, None
        hit = self._child_at(event.x, event.y)
        if pressed is not None and hit is not None and hit[1] is pressed \
                and pressed.can_be_selected:
            pressed.activate()
            return True
        return self._forward_to_containers(event) or pressed is not None

    # -- drawing --------------------------------------------------------------------------

    def _on_child_invalidated(self, child: Component) -> None:
        self._stale.add(child)
        if not self._dirty:
            self.invalidate()

    def draw(self, renderer: Renderer) -> None:
        """Draw the children under this container's position, re-recording only what changed."""
        if not self._visible:
            return
        if self._dirty or self._cache_key is not renderer.cache_key:
            self._rebuild(renderer)
        renderer.replay(self._drawing, self._position)

    def _rebuild(self, renderer: Renderer) -> None:
        key = renderer.cache_key
        everything = self._cache_key is not key or self._drawing is None
        segments = self._segments
        if everything:
            changed = list(range(len(self._children)))
        else:
            where = self._indices
            changed = sorted(where[child] for child in self._stale if child in where)
        self._stale = set()
        for index in changed:
            segments[index] = self._record_child(renderer, self._children[index])
        self._drawing = renderer.compose(
            segments, None if everything else self._drawing, None if everything else changed
        )
        self._cache_key = key
        self._dirty = False

    def _mark_clean(self) -> None:
        # A container skipped while hidden keeps its stale children: stay dirty for them.
        if not self._stale:
            self._dirty = False

    @staticmethod
    def _record_child(renderer: Renderer, child: Component) -> DrawList:
        renderer.begin_recording()
        try:
            if child._visible:
                child.draw(renderer)
        finally:
            drawing = renderer.end_recording()
        child._mark_clean()
        return drawing

    def __repr__(self) -> str:
        return f"<{type(self).__name__} with {len(self._children)} children>"
