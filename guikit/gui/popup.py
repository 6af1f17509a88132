"""Popups: containers drawn above a whole GUI tree, in window coordinates.

A tree's Root keeps a stack of popups (`root.popups`, a `PopupLayer` made on
first use; a top container's `popups` is its Root's). Each popup is a
`Container` that is the top of a tree of its own, with its own Root (its own
focus, routing and pointer capture), placed in window pixels and drawn after
the whole tree, so no container of the tree clips or covers it. A Dropdown's
open list, a Dialog and a tooltip bubble are popups.

Routing: the root hands each event to its layer first (`guikit.gui.routing`).

- A *modal* popup on top takes every input event (keys, controller, text, the
  pointer, the wheel) whether it consumes it or not: nothing below sees input
  while it is open, and its own tree keeps the focus (Tab and arrows move only
  inside it). Other events (Quit, ...) go to it and then on to the tree.
- With ``close_on_outside=True`` a press outside the popup's rectangle closes it
  (``on_close`` is told it was dismissed) and is consumed.
- A non-modal popup gets the pointer events over it and the keys first; what it
  does not consume goes on to the tree.
- A *passive* popup (a tooltip) never gets events: it is only drawn.

Every popup gets `Resized` (so it can re-centre or re-place itself) and the
tree gets it too.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING

from guikit.gui.weak import CallbackSlot
from guikit.input.actions import DEFAULT_ACTIONS
from guikit.input.events import (
    ControllerAxisMoved,
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    Resized,
    TextEditing,
    TextTyped,
)

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.root import Root
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Color, Theme

INPUT_EVENTS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased,
                ControllerAxisMoved, TextTyped, TextEditing, MouseMoved, MouseButtonPressed,
                MouseButtonReleased, MouseWheel)
"""The events a modal popup keeps from the tree below it."""

POINTER_EVENTS = (MouseMoved, MouseButtonPressed, MouseButtonReleased, MouseWheel)


class Popup:
    """One open popup: its container and how it takes events.

    Attributes:
        content: the container shown; its `position` is in window pixels.
        modal: takes every input event while on top.
        close_on_outside: a press outside `content` closes it (and is consumed).
        passive: never gets events (drawn only).
        backdrop: a colour drawn over the whole window under it (a modal's veil), or None.
        on_close: called with True when the popup was dismissed (an outside press),
            False when closed by `PopupLayer.close`. A bound method is held weakly.
        on_resize: called with the window's (width, height) on open (when known) and on
            every Resized, to place the content. A bound method is held weakly.
        owner: the widget the popup belongs to (held weakly), or None: once it is gone,
            no longer in the layer's tree (removed, or on a tab page switched away), hidden
            or disabled, the popup closes before the next event or frame.
    """

    on_close = CallbackSlot()
    on_resize = CallbackSlot()

    def __init__(self, content: Container, *, modal: bool = True,
                 close_on_outside: bool = False, passive: bool = False,
                 backdrop: Color | None = None,
                 on_close: Callable[[bool], object] | None = None,
                 on_resize: Callable[[tuple[float, float]], object] | None = None,
                 owner: Component | None = None) -> None:
        self.content = content
        self._owner = None if owner is None else weakref.ref(owner)
        self.modal = bool(modal)
        self.close_on_outside = bool(close_on_outside)
        self.passive = bool(passive)
        self.backdrop = backdrop
        self.on_close = on_close
        self.on_resize = on_resize
        self._layer: weakref.ref[PopupLayer] | None = None
        # Opened without a theme of its own: it takes the tree's, now and when it changes.
        self._follows_theme = False

    def __repr__(self) -> str:
        kind = "passive" if self.passive else "modal" if self.modal else "non-modal"
        return f"<Popup {kind} {self.content!r}>"

    @property
    def is_open(self) -> bool:
        """Whether the popup is still in a layer."""
        layer = None if self._layer is None else self._layer()
        return layer is not None and self in layer.popups

    @property
    def owner(self) -> Component | None:
        """The widget the popup belongs to, or None."""
        return None if self._owner is None else self._owner()

    def close(self) -> None:
        """Close this popup (nothing happens when it is closed already)."""
        layer = None if self._layer is None else self._layer()
        if layer is not None:
            layer.close(self)

    def contains_point(self, x: float, y: float) -> bool:
        """Whether window pixel (x, y) is inside the content's rectangle."""
        self.content.layout()
        left, top = self.content.position
        width, height = self.content.size
        return left <= x < left + width and top <= y < top + height


class PopupLayer:
    """The popups above one tree, bottom first (a Root's `popups`).

    Args:
        root: the Root whose tree the popups cover.
    """

    def __init__(self, root: Root) -> None:
        self._root = weakref.ref(root)
        self.popups: list[Popup] = []
        self.window_size: tuple[float, float] | None = None

    @property
    def top(self) -> Popup | None:
        """The topmost popup that takes events, or None."""
        for popup in reversed(self.popups):
            if not popup.passive:
                return popup
        return None

    @property
    def has_modal(self) -> bool:
        """Whether a modal popup is open."""
        return any(popup.modal and not popup.passive for popup in self.popups)

    def open(self, content: Container, *, modal: bool = True, close_on_outside: bool = False,
             passive: bool = False, backdrop: Color | None = None,
             on_close: Callable[[bool], object] | None = None,
             on_resize: Callable[[tuple[float, float]], object] | None = None,
             owner: Component | None = None) -> Popup:
        """Show `content` above the tree (and above the popups open already).

        Args:
            content: a container with no parent; its position is in window pixels.
            modal, close_on_outside, passive, backdrop, on_close, on_resize, owner: see
                `Popup`.

        Returns:
            The Popup, to close it later.

        Raises:
            TypeError: when content is not a Container.
            ValueError: when it has a parent, or is open already.
        """
        from guikit.gui.container import Container

        if not isinstance(content, Container):
            raise TypeError(f"a popup's content must be a Container, got {content!r}")
        if content.parent is not None:
            raise ValueError(f"{content!r} is packed into {content.parent!r}; a popup's "
                             "content must be a root of its own")
        if any(popup.content is content for popup in self.popups):
            raise ValueError(f"{content!r} is open already")
        popup = Popup(content, modal=modal, close_on_outside=close_on_outside, passive=passive,
                      backdrop=backdrop, on_close=on_close, on_resize=on_resize, owner=owner)
        popup._layer = weakref.ref(self)
        root = self._root()
        if root is not None:
            own = content.root
            if own.actions is DEFAULT_ACTIONS:
                own.actions = root.actions  # the tree's bindings hold in the popup too
            if own.theme is None:
                own.theme = root.theme
                popup._follows_theme = True
            if modal and not passive:
                # The tree below loses the pointer: no widget stays hovered or captured.
                root.clear_hover()
                root.release_pointer()
        window = self._window()
        if window is not None:
            content.window_size = window
            place = popup.on_resize
            if place is not None:
                place(window)
        self.popups.append(popup)
        if root is not None:
            root.invalidate()
        return popup

    def follow_theme(self, theme: Theme | None) -> None:
        """The tree's theme changed to `theme`: the popups opened without one of their own
        take it too (a window resized under an open question scales its theme, and the
        question must be measured and drawn at that size)."""
        for popup in self.popups:
            if popup._follows_theme:
                popup.content.root.theme = theme

    def close(self, popup: Popup | Container, *, dismissed: bool = False) -> None:
        """Close a popup (given as the Popup or its content); closed ones are ignored."""
        for index, entry in enumerate(self.popups):
            if entry is popup or entry.content is popup:
                del self.popups[index]
                root = self._root()
                if root is not None:
                    root.invalidate()
                callback = entry.on_close
                if callback is not None:
                    callback(dismissed)
                return

    def close_all(self) -> None:
        """Close every popup, topmost first."""
        while self.popups:
            self.close(self.popups[-1])

    def prune(self) -> None:
        """Close the popups whose owner is gone, has left this layer's tree, or is hidden or
        disabled (itself or a container above it)."""
        root = self._root()
        for popup in list(self.popups):
            if popup._owner is None:
                continue
            owner = popup._owner()
            if owner is None or owner.root is not root or not _shown_and_enabled(owner):
                self.close(popup, dismissed=True)

    def _window(self) -> tuple[float, float] | None:
        root = self._root()
        if root is not None and root.window_size is not None:
            return root.window_size
        return self.window_size

    # -- events ---------------------------------------------------------------------------

    def dispatch(self, event: Event) -> bool | None:
        """Offer an event to the popups: True/False when they decided, None for the tree."""
        self.prune()
        if isinstance(event, Resized):
            self.window_size = (float(event.width), float(event.height))
            for popup in list(self.popups):
                popup.content.handle_event(event)
                place = popup.on_resize
                if place is not None:
                    place(self.window_size)
            return None
        top = self.top
        if top is None:
            return None
        popup = top
        pointer = isinstance(event, POINTER_EVENTS)
        if isinstance(event, MouseButtonPressed) and not popup.contains_point(event.x, event.y) \
                and popup.content.pointer_capture is None:
            if popup.close_on_outside:
                self.close(popup, dismissed=True)
                return True
            if popup.modal:
                return True
            return None
        if pointer and not popup.modal and popup.content.pointer_capture is None \
                and not isinstance(event, MouseButtonReleased) \
                and not popup.contains_point(*_pointer_of(event, popup)):
            return None
        consumed = popup.content.handle_event(event)
        if popup.modal and isinstance(event, INPUT_EVENTS):
            self._forget_release(event)
            return True
        return True if consumed else None

    def _forget_release(self, event: Event) -> None:
        # A key held when the popup opened is released inside it: the tree below must
        # not keep thinking it is down.
        if isinstance(event, KeyReleased | ControllerButtonReleased):
            root = self._root()
            if root is not None:
                root.forget_input(event)

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """Draw every popup, bottom first, each over a backdrop if it has one."""
        self.prune()
        size = (float(renderer.size[0]), float(renderer.size[1]))
        root = self._root()
        if self.window_size != size and root is not None and root.window_size is None:
            self.window_size = size
            for popup in self.popups:
                place = popup.on_resize
                if place is not None:
                    place(size)
        for popup in list(self.popups):
            if popup.backdrop is not None:
                renderer.fill_rect((0.0, 0.0, *size), popup.backdrop)
            popup.content.draw(renderer)


def _shown_and_enabled(component: Component) -> bool:
    node: Component | None = component
    while node is not None:
        if not (node.visible and node.enabled):
            return False
        node = node.parent
    return True


def _pointer_of(event: Event, popup: Popup) -> tuple[float, float]:
    x = getattr(event, "x", None)
    y = getattr(event, "y", None)
    if x is None or y is None:  # a wheel event: where the pointer last was
        pointer = popup.content.root.pointer
        return pointer if pointer is not None else (-1.0, -1.0)
    return float(x), float(y)


def popups_of(component: Component) -> PopupLayer:
    """The popup layer of `component`'s Root (made on first use).

    Raises:
        TypeError: when the component is in no container (so it has no Root).
    """
    root = component.root
    if root is None:
        raise TypeError(f"{component!r} is not inside a container, so it has no popup layer")
    return root.popups


__all__ = ["INPUT_EVENTS", "Popup", "PopupLayer", "popups_of"]
