"""How a root container routes events through its tree.

Keys, controller buttons and text go to the focused widget first and bubble up
through its containers (`Component.handle_event`, then each container's
`on_event`) until one consumes them; what nobody takes reaches the root's own
fallback (Tab order, wrapping). Pointer events go to the widget under the
pointer and bubble the same way, except while a widget captures the pointer
(automatically from a left press on it until the release): then they all go
to it. The wheel goes to the widget under the pointer and bubbles to the
nearest container that scrolls. An active widget (a latched toggle button)
takes every event, as in the book; one that neither consumes an event nor stays
active (a text field ended by a click elsewhere) lets it be routed as usual.

A press the GUI consumed has its release consumed too (the root remembers it),
so a host game never sees half of a key; a release whose press this root never
saw (the key was held when the screen opened) is not acted on.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING, cast

from guikit.gui import navigation
from guikit.input.events import (
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    Resized,
)

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.root import Root
    from guikit.input.events import Event

PRESSES = (KeyPressed, ControllerButtonPressed)
DRAG_WATCHED = (MouseButtonPressed, MouseMoved, MouseButtonReleased, KeyPressed, KeyReleased,
                ControllerButtonPressed, ControllerButtonReleased)
"""What a tree's drag and drop looks at before the tree (a press on a draggable)."""
RELEASES = (KeyReleased, ControllerButtonReleased)


def input_id(event: Event) -> tuple[object, ...]:
    """What identifies a key or controller button across its press and release."""
    if isinstance(event, KeyPressed | KeyReleased):
        return ("key", int(event.key))
    if isinstance(event, ControllerButtonPressed | ControllerButtonReleased):
        return ("pad", event.controller, int(event.button))
    raise TypeError(f"{event!r} is not a key or controller button event")


class Router:
    """What a Root remembers between events: held inputs, the pointer, hover, capture."""

    __slots__ = ("_capture", "_hover", "consumed", "down", "pointer")

    def __init__(self) -> None:
        self.down: set[tuple[object, ...]] = set()
        self.consumed: set[tuple[object, ...]] = set()
        self.pointer: tuple[float, float] | None = None
        self._hover: weakref.ref[Component] | None = None
        self._capture: weakref.ref[Component] | None = None

    @property
    def hover(self) -> Component | None:
        """The hovered widget, or None."""
        return None if self._hover is None else self._hover()

    def set_hover(self, widget: Component | None) -> None:
        """Hover `widget` (None: nothing), telling the old and the new one."""
        old = self.hover
        if old is widget:
            return
        if old is not None:
            old.hovered = False
        self._hover = None if widget is None else weakref.ref(widget)
        if widget is not None:
            widget.hovered = True

    @property
    def capture(self) -> Component | None:
        """The widget holding the pointer, or None."""
        return None if self._capture is None else self._capture()

    @capture.setter
    def capture(self, widget: Component | None) -> None:
        self._capture = None if widget is None else weakref.ref(widget)

    def forget(self, event: Event) -> None:
        """Forget that the key or button of `event` is down."""
        ident = input_id(event)
        self.down.discard(ident)
        self.consumed.discard(ident)


def offer(node: Component, event: Event) -> bool:
    """Give one component its own chance at an event (a container's `on_event`)."""
    if node.is_container:
        return cast("Container", node).on_event(event)
    return node.handle_event(event)


def bubble(start: Component | None, top: Container, event: Event) -> Component | None:
    """Offer the event to `start`, then its ancestors up to `top`; the consumer or None."""
    node: Component | None = top if start is None else start
    while node is not None:
        if offer(node, event):
            return node
        if node is top:
            return None
        node = node.parent
    return None


def dispatch(root: Root, router: Router, top: Container, event: Event) -> bool:
    """Route one event through `root`'s tree (`top` and below); True when consumed."""
    if not (top.enabled and top.visible):
        return False
    if root.dragging:  # a drag in progress (guikit.gui.drag) takes its events first
        decided = root.drag.dispatch(event, top)
        if decided is not None:
            return decided
    if root.has_popups:
        decided = root.popups.dispatch(event)  # popups (guikit.gui.popup) decide first
        if decided is not None:
            return decided
    if root.has_windows:
        decided = root.windows.dispatch(event)  # then the windows (guikit.gui.window)
        if decided is not None:
            return decided
    if isinstance(event, DRAG_WATCHED) and not root.dragging:
        decided = root.drag.dispatch(event, top)  # a press that may become a drag
        if decided is not None:
            return decided
    if isinstance(event, Resized):
        root.window_size = (event.width, event.height)
        top.layout()
        return False  # every screen needs to know: never consumed
    top.layout()
    if isinstance(event, PRESSES):
        ident = input_id(event)
        router.down.add(ident)
        consumed = _to_focus(root, top, event)
        if consumed:
            router.consumed.add(ident)
        return consumed
    if isinstance(event, RELEASES):
        return _release(root, router, top, event)
    if isinstance(event, MouseMoved):
        return _pointer_moved(root, router, top, event)
    if isinstance(event, MouseButtonPressed):
        return _pointer_pressed(root, router, top, event)
    if isinstance(event, MouseButtonReleased):
        return _pointer_released(root, router, top, event)
    if isinstance(event, MouseWheel):
        return _wheel(router, top, event)
    return _to_focus(root, top, event)


def _active(top: Container) -> Component | None:
    leaf = top.focused
    return leaf if leaf is not None and leaf.is_active else None


def _active_takes(top: Container, event: Event) -> bool | None:
    """The active widget's answer, or None when there is none or it let go of both the
    event and its activity (a text field that a click outside ends): route it as usual."""
    active = _active(top)
    if active is None:
        return None
    consumed = active.handle_event(event)
    if consumed or active.is_active:
        return consumed
    return None


def _to_focus(root: Root, top: Container, event: Event) -> bool:
    taken = _active_takes(top, event)
    if taken is not None:
        return taken
    leaf = top.focused
    if leaf is not None:
        # Activation belongs to the container, as in the book: a widget answers it in
        # `activate()`, and sees the rest of its input only once active.
        parent = leaf.parent
        # A text field sees its keys first, Space and Return included (it types and submits).
        if (leaf.accepts_text or not (parent is not None
                                      and navigation.is_activate_input(parent, event))) \
                and leaf.handle_event(event):
            return True
    start = top if leaf is None else leaf.parent
    return bubble(start, top, event) is not None or navigation.fallback(top, event)


def _release(root: Root, router: Router, top: Container, event: Event) -> bool:
    ident = input_id(event)
    seen = ident in router.down
    owed = ident in router.consumed
    router.down.discard(ident)
    router.consumed.discard(ident)
    taken = _active_takes(top, event)
    if taken is not None:
        return taken or owed
    if not seen and not top.keys.on_release:
        return owed
    return _to_focus(root, top, event) or owed


def _deliver_captured(root: Root, widget: Component, event: Event) -> None:
    if widget.root is root:  # a widget removed while it held the pointer gets nothing
        offer(widget, event)


def _pointer_moved(root: Root, router: Router, top: Container, event: MouseMoved) -> bool:
    position = (event.x, event.y)
    moved = position != router.pointer
    router.pointer = position
    captured = router.capture
    if captured is not None:
        _deliver_captured(root, captured, event)
        return True
    taken = _active_takes(top, event)
    if taken is not None:
        return taken
    hit = top.hit(event.x, event.y)
    focusable = hit is not None and hit.focusable
    router.set_hover(hit if focusable else None)
    # Hover never takes the focus from a text field being typed in.
    if hit is not None and focusable and moved and top.keys.hover_focus \
            and not root.wants_text_input:
        top.select_path_to(hit)
    return bubble(hit, top, event) is not None or focusable


def _pointer_pressed(root: Root, router: Router, top: Container,
                     event: MouseButtonPressed) -> bool:
    router.pointer = (event.x, event.y)
    taken = _active_takes(top, event)
    if taken is not None:
        return taken
    hit = top.hit(event.x, event.y)
    left = event.button == MouseButton.LEFT
    if left and hit is not None and hit.focusable:
        # Click to focus, then the pressed widget keeps the pointer until the release.
        top.select_path_to(hit)
        router.set_hover(hit)
        router.capture = bubble(hit, top, event) or hit
        return True
    consumer = bubble(hit, top, event)
    if consumer is not None and left:
        router.capture = consumer
    return consumer is not None


def _pointer_released(root: Root, router: Router, top: Container,
                      event: MouseButtonReleased) -> bool:
    router.pointer = (event.x, event.y)
    captured = router.capture
    if captured is not None and event.button == MouseButton.LEFT:
        router.capture = None
        _deliver_captured(root, captured, event)
        return True
    taken = _active_takes(top, event)
    if taken is not None:
        return taken
    return bubble(top.hit(event.x, event.y), top, event) is not None


def _wheel(router: Router, top: Container, event: MouseWheel) -> bool:
    taken = _active_takes(top, event)
    if taken is not None:
        return taken
    pointer = router.pointer
    target = top.hit(*pointer) if pointer is not None else top.focused
    return bubble(target, top, event) is not None


__all__ = ["Router", "bubble", "dispatch", "input_id", "offer"]
