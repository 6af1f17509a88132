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
from typing import TYPE_CHECKING

from guikit.events import (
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
    from guikit.events import Event
    from guikit.gui.component import Component
    from guikit.gui.container import Container

PRESSES = (KeyPressed, ControllerButtonPressed)
RELEASES = (KeyReleased, ControllerButtonReleased)


def input_id(event: Event) -> tuple[object, ...]:
    """What identifies a key or controller button across its press and release."""
    if isinstance(event, KeyPressed | KeyReleased):
        return ("key", int(event.key))
    return ("pad", event.controller, int(event.button))  # type: ignore[union-attr]


class Router:
    """What a root remembers between events: held inputs, the pointer, hover, capture."""

    __slots__ = ("_capture", "_hover", "consumed", "down", "pointer")

    def __init__(self) -> None:
        self.down: set[tuple[object, ...]] = set()
        self.consumed: set[tuple[object, ...]] = set()
        self.pointer: tuple[float, float] | None = None
        self._hover: weakref.ref[Component] | None = None
        self._capture: weakref.ref[Component] | None = None

    @property
    def hover(self) -> Component | None:
        return None if self._hover is None else self._hover()

    def set_hover(self, widget: Component | None) -> None:
        old = self.hover
        if old is widget:
            return
        if old is not None:
            old._set_hovered(False)
        self._hover = None if widget is None else weakref.ref(widget)
        if widget is not None:
            widget._set_hovered(True)

    @property
    def capture(self) -> Component | None:
        return None if self._capture is None else self._capture()

    @capture.setter
    def capture(self, widget: Component | None) -> None:
        self._capture = None if widget is None else weakref.ref(widget)


def offer(node: Component, event: Event) -> bool:
    """Give one component its own chance at an event (a container's `on_event`)."""

    if node._is_container:
        return node.on_event(event)
    return node.handle_event(event)


def bubble(start: Component | None, root: Container, event: Event) -> Component | None:
    """Offer the event to `start`, then its ancestors up to `root`; the consumer or None."""
    node: Component | None = root if start is None else start
    while node is not None:
        if offer(node, event):
            return node
        if node is root:
            return None
        node = node.parent
    return None


def dispatch(root: Container, event: Event) -> bool:
    """Route one event through `root`'s tree; True when something consumed it."""
    if not (root._enabled and root._visible):
        return False
    layer = root._popup_layer
    if layer is not None and layer.popups:
        decided = layer.dispatch(event)  # popups (guikit.gui.popup) decide first
        if decided is not None:
            return decided
    if isinstance(event, Resized):
        root.window_size = (event.width, event.height)
        root._run_layout()
        return False  # every screen needs to know: never consumed
    root._run_layout()
    router = root._router
    if isinstance(event, PRESSES):
        ident = input_id(event)
        router.down.add(ident)
        consumed = _to_focus(root, event)
        if consumed:
            router.consumed.add(ident)
        return consumed
    if isinstance(event, RELEASES):
        return _release(root, router, event)
    if isinstance(event, MouseMoved):
        return _pointer_moved(root, router, event)
    if isinstance(event, MouseButtonPressed):
        return _pointer_pressed(root, router, event)
    if isinstance(event, MouseButtonReleased):
        return _pointer_released(root, router, event)
    if isinstance(event, MouseWheel):
        return _wheel(root, router, event)
    return _to_focus(root, event)


def _active(root: Container) -> Component | None:
    leaf = root.focused
    return leaf if leaf is not None and leaf._is_active else None


def _active_takes(root: Container, event: Event) -> bool | None:
    """The active widget's answer, or None when there is none or it let go of both the
    event and its activity (a text field that a click outside ends): route it as usual."""
    active = _active(root)
    if active is None:
        return None
    consumed = active.handle_event(event)
    if consumed or active._is_active:
        return consumed
    return None


def _to_focus(root: Container, event: Event) -> bool:
    taken = _active_takes(root, event)
    if taken is not None:
        return taken
    leaf = root.focused
    if leaf is not None:
        # Activation belongs to the container, as in the book: a widget answers it in
        # `activate()`, and sees the rest of its input only once active.
        parent = leaf.parent
        # A text field sees its keys first, Space and Return included (it types and submits).
        if (leaf.accepts_text or not (parent is not None and parent._is_activate_input(event))) \
                and leaf.handle_event(event):
            return True
    start = root if leaf is None else leaf.parent
    return bubble(start, root, event) is not None or root._fallback(event)


def _release(root: Container, router: Router, event: Event) -> bool:
    ident = input_id(event)
    seen = ident in router.down
    owed = ident in router.consumed
    router.down.discard(ident)
    router.consumed.discard(ident)
    taken = _active_takes(root, event)
    if taken is not None:
        return taken or owed
    if not seen and not root.keys.on_release:
        return owed
    return _to_focus(root, event) or owed


def _deliver_captured(root: Container, widget: Component, event: Event) -> None:
    if widget.root is root:  # a widget removed while it held the pointer gets nothing
        offer(widget, event)


def _pointer_moved(root: Container, router: Router, event: MouseMoved) -> bool:
    position = (event.x, event.y)
    moved = position != router.pointer
    router.pointer = position
    captured = router.capture
    if captured is not None:
        _deliver_captured(root, captured, event)
        return True
    taken = _active_takes(root, event)
    if taken is not None:
        return taken
    hit = root._hit(event.x, event.y)
    focusable = hit is not None and hit._focusable_in_tree()
    router.set_hover(hit if focusable else None)
    # Hover never takes the focus from a text field being typed in.
    if focusable and moved and root.keys.hover_focus and not root.wants_text_input:
        root._focus_descendant(hit)  # type: ignore[arg-type]
    return bubble(hit, root, event) is not None or focusable


def _pointer_pressed(root: Container, router: Router, event: MouseButtonPressed) -> bool:
    router.pointer = (event.x, event.y)
    taken = _active_takes(root, event)
    if taken is not None:
        return taken
    hit = root._hit(event.x, event.y)
    left = event.button == MouseButton.LEFT
    if left and hit is not None and hit._focusable_in_tree():
        # Click to focus, then the pressed widget keeps the pointer until the release.
        root._focus_descendant(hit)
        router.set_hover(hit)
        router.capture = bubble(hit, root, event) or hit
        return True
    consumer = bubble(hit, root, event)
    if consumer is not None and left:
        router.capture = consumer
    return consumer is not None


def _pointer_released(root: Container, router: Router, event: MouseButtonReleased) -> bool:
    router.pointer = (event.x, event.y)
    captured = router.capture
    if captured is not None and event.button == MouseButton.LEFT:
        router.capture = None
        _deliver_captured(root, captured, event)
        return True
    taken = _active_takes(root, event)
    if taken is not None:
        return taken
    return bubble(root._hit(event.x, event.y), root, event) is not None


def _wheel(root: Container, router: Router, event: MouseWheel) -> bool:
    taken = _active_takes(root, event)
    if taken is not None:
        return taken
    pointer = router.pointer
    target = root._hit(*pointer) if pointer is not None else root.focused
    return bubble(target, root, event) is not None


__all__ = ["Router", "bubble", "dispatch", "input_id", "offer"]
