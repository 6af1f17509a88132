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
"""

from __future__ import annotations

import weakref
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from guikit.events import Event
    from guikit.gui.container import Container
    from guikit.render.base import Renderer


class Component(ABC):
    """A widget: selectable or not, positioned relative to its parent, drawn through a Renderer.

    Components cannot be copied (the book's NonCopyable): a copy would share
    or lose the parent link, so `copy.copy` and `copy.deepcopy` raise TypeError.

    Args:
        position: (x, y) relative to the parent's origin, in pixels.
        size: (width, height) in pixels.
        visible: hidden components are not drawn, hit or selected.
        enabled: disabled components are drawn but cannot be selected or activated.
    """

    def __init__(
        self,
        *,
        position: tuple[float, float] = (0.0, 0.0),
        size: tuple[float, float] = (0.0, 0.0),
        visible: bool = True,
        enabled: bool = True,
    ) -> None:
        self._parent_ref: weakref.ref[Container] | None = None
        self._position = (float(position[0]), float(position[1]))
        self._size = (float(size[0]), float(size[1]))
        self._visible = bool(visible)
        self._enabled = bool(enabled)
        self._is_selected = False
        self._is_active = False
        # True while the cached drawing of this component is stale.
        self._dirty = True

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
        """Whether keyboard or mouse navigation can select this component."""

    @property
    def is_selected(self) -> bool:
        """Whether this component is its container's selected child."""
        return self._is_selected

    @property
    def is_active(self) -> bool:
        """Whether this component is active (an active child takes every event)."""
        return self._is_active

    @property
    def can_be_selected(self) -> bool:
        """Selectable, visible and enabled: what navigation looks for."""
        return self.is_selectable and self._visible and self._enabled

    def select(self) -> None:
        """Mark this component selected."""
        if not self._is_selected:
            self._is_selected = True
            self.invalidate()

    def deselect(self) -> None:
        """Mark this component not selected."""
        if self._is_selected:
            self._is_selected = False
            self.invalidate()

    def activate(self) -> None:
        """Mark this component active."""
        if not self._is_active:
            self._is_active = True
            self.invalidate()

    def deactivate(self) -> None:
        """Mark this component inactive."""
        if self._is_active:
            self._is_active = False
            self.invalidate()

    # -- tree -----------------------------------------------------------------------------

    @property
    def parent(self) -> Container | None:
        """The container this component was packed into, or None (also once that is gone)."""
        ref = self._parent_ref
        return None if ref is None else ref()

    def _set_parent(self, parent: Container | None) -> None:
        self._parent_ref = None if parent is None else weakref.ref(parent)

    # -- geometry -------------------------------------------------------------------------

    @property
    def position(self) -> tuple[float, float]:
        """(x, y) of the top-left corner relative to the parent's origin, in pixels."""
        return self._position

    @position.setter
    def position(self, value: tuple[float, float]) -> None:
        new = (float(value[0]), float(value[1]))
        if new != self._position:
            self._position = new
            self.invalidate()

    @property
    def size(self) -> tuple[float, float]:
        """(width, height) in pixels."""
        return self._size

    @size.setter
    def size(self, value: tuple[float, float]) -> None:
        new = (float(value[0]), float(value[1]))
        if new[0] < 0 or new[1] < 0:
            raise ValueError(f"size must not be negative, got {value!r}")
        if new != self._size:
            self._size = new
            self.invalidate()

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

    def contains_point(self, x: float, y: float) -> bool:
        """Whether window pixel (x, y) lies inside this component's rectangle."""
        left, top = self.absolute_position
        width, height = self.size
        return left <= x < left + width and top <= y < top + height

    # -- visibility and enabled state -----------------------------------------------------

    @property
    def visible(self) -> bool:
        """Hidden components are neither drawn, hit by the mouse, nor selected."""
        return self._visible

    @visible.setter
    def visible(self, value: bool) -> None:
        value = bool(value)
        if value != self._visible:
            self._visible = value
            self.invalidate()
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

    # -- drawing --------------------------------------------------------------------------

    @property
    def is_dirty(self) -> bool:
        """Whether the cached drawing of this component is stale."""
        return self._dirty

    def invalidate(self) -> None:
        """Mark the drawing stale and tell the parent chain, so the next frame redraws it.

        Subclasses call this from setters, only when a value really changed.
        """
        self._dirty = True
        parent = self.parent
        if parent is not None:
            parent._on_child_invalidated(self)

    def _mark_clean(self) -> None:
        self._dirty = False

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Offer an event to this component.

        Args:
            event: a guikit event, mouse coordinates in window pixels.

        Returns:
            True when the component consumed the event.
        """
        return False

    @abstractmethod
    def draw(self, renderer: Renderer) -> None:
        """Draw at `position`, relative to the origin the renderer is drawing at."""

    def __repr__(self) -> str:
        x, y = self._position
        w, h = self._size
        return f"<{type(self).__name__} at ({x:g}, {y:g}) size ({w:g}, {h:g})>"
