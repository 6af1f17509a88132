"""Drag and drop on any Component, by the mouse, the keyboard and the gamepad.

A widget takes part by overriding the protocol methods every `Component` has:

- `drag_data(position)`: what a drag starting at `position` (the widget's own
  pixels) carries, or None for no drag. A widget that overrides it is *draggable*.
- `can_drop(data, position) -> bool`: whether it accepts `data` there. A widget
  that overrides it is a *drop target*.
- `drop(data, position)`: take the data (only called after `can_drop` said yes).
- `drag_preview(data)`: the Component drawn under the pointer while dragging
  (None: a small label naming the data).
- `drag_finished(data, dropped)`: told on the source once the drag ends, dropped or not.
- `drop_refused(data)`: told on a target that refused a drop it was offered (a
  release over it, or `ui_accept` on it), to show why (shake, flash).

**Mouse.** A left press on a draggable and a move of `THRESHOLD` pixels start a
drag (a shorter press-and-release stays a click). The press is taken back from
the widget (a Button is disarmed, not clicked). The preview follows the pointer;
the drop target under it (the nearest one among the widget and its containers)
reads `drop_hint(target)` as "accept" or "refuse" to draw it. The release drops
on an accepting target; over a refusing one it is refused and ends; elsewhere it
ends with nothing dropped. Escape (`ui_cancel`) cancels.

**Keyboard and gamepad.** `ui_accept` (Return, Space, A) on a focused draggable
picks it up; `ui_up` / `ui_down` / `ui_left` / `ui_right` (arrows, D-pad) move
the held item to the nearest drop target that way, and `ui_focus_next` /
`ui_focus_previous` (Tab) through them in tree order, each showing its hint
(a target whose class sets ``skipped_when_refusing = True`` is passed over while it
refuses the held data: the Loadout's perk cards, which only take a slot's perk back);
`ui_accept` drops (a refusing target refuses and the item stays held);
`ui_cancel` (Escape, B) puts it back. Every action takes effect on its release,
as a button's does.

A drop target that leaves the tree (or is hidden or disabled) while it is
hovered or chosen cancels the drag. Drags stay inside one tree: a Window or a
popup is a tree of its own. The drag is the Root's (`root.drag`); `drop_hint`
and `is_dragged` are what widgets read while drawing.
"""

from __future__ import annotations

import math
import weakref
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.kit import enabled_in_tree
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerAxisMoved,
    ControllerButtonPressed,
    ControllerButtonReleased,
    KeyPressed,
    KeyReleased,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    TextEditing,
    TextTyped,
)

if TYPE_CHECKING:
    from guikit.gui.container import Container
    from guikit.gui.root import Root
    from guikit.input.events import Event
    from guikit.render.base import Renderer

THRESHOLD = 5.0
"""How many pixels the pointer moves with the button down before a press becomes a drag."""
PREVIEW_OPACITY = 0.85
"""How opaque the preview under the pointer is drawn (the targets show through a little)."""
_OUTSIDE = -1.0e9
_KEYS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)
_DIRECTIONS = {UIAction.UP: (0.0, -1.0), UIAction.DOWN: (0.0, 1.0),
               UIAction.LEFT: (-1.0, 0.0), UIAction.RIGHT: (1.0, 0.0)}


def is_draggable(widget: Component) -> bool:
    """Whether the widget's class overrides `drag_data`."""
    return type(widget).drag_data is not Component.drag_data


def is_drop_target(widget: Component) -> bool:
    """Whether the widget's class overrides `can_drop`."""
    return type(widget).can_drop is not Component.can_drop


def drop_hint(widget: Component) -> str | None:
    """"accept" or "refuse" while a drag offers its data to `widget`, else None."""
    drag = _drag_of(widget)
    if drag is None or drag.target is not widget:
        return None
    return "accept" if drag.accepted else "refuse"


def is_dragged(widget: Component) -> bool:
    """Whether `widget` is the source of the drag in progress in its tree."""
    drag = _drag_of(widget)
    return drag is not None and drag.source is widget


def _drag_of(widget: Component) -> DragAndDrop | None:
    root = widget.root
    drag = getattr(root, "_drag", None)
    return drag if isinstance(drag, DragAndDrop) and drag.active else None


def _live(widget: Component | None, root: Root) -> bool:
    if widget is None or widget.root is not root:
        return False
    node: Component | None = widget
    while node is not None:
        if not node.visible:
            return False
        node = node.parent
    return enabled_in_tree(widget)


def _centre(widget: Component) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def _local(widget: Component, point: tuple[float, float]) -> tuple[float, float]:
    x, y = widget.absolute_position
    return point[0] - x, point[1] - y


class DragAndDrop:
    """One tree's drag: pending presses, the drag in progress, its preview.

    Made by the Root on first use (`root.drag`); routing offers it every event.

    Attributes:
        data: what the drag in progress carries (None when none runs).
        by_pointer: whether the mouse drives it (else the keyboard or a gamepad).
        pointer: where the preview is drawn (window pixels).
    """

    def __init__(self, root: Root) -> None:
        self._root = weakref.ref(root)
        self._pending: tuple[weakref.ref[Component], float, float] | None = None
        self._pickup: tuple[weakref.ref[Component], Any] | None = None
        self._source: weakref.ref[Component] | None = None
        self._target: weakref.ref[Component] | None = None
        self.accepted = False
        self.data: Any = None
        self.by_pointer = True
        self.pointer = (0.0, 0.0)
        self._preview: Container | None = None
        self._swallow: set[tuple[str, int]] = set()
        self._disarming = False

    # -- what it is doing -------------------------------------------------------------------

    @property
    def active(self) -> bool:
        """Whether a drag is in progress."""
        return self._source is not None

    @property
    def source(self) -> Component | None:
        """The widget the drag started on, or None."""
        return None if self._source is None else self._source()

    @property
    def target(self) -> Component | None:
        """The drop target the data is offered to now, or None."""
        return None if self._target is None else self._target()

    @property
    def preview(self) -> Container | None:
        """The container the preview is drawn in (None when no drag runs)."""
        return self._preview

    # -- starting, ending -------------------------------------------------------------------

    def start(self, source: Component, data: Any, *, by_pointer: bool,
              pointer: tuple[float, float] | None = None) -> None:
        """Begin dragging `data` from `source` (what a press-and-move or `ui_accept` does).

        Raises:
            ValueError: when a drag is in progress already, or `data` is None.
        """
        if self.active:
            raise ValueError("a drag is in progress already; cancel() it first")
        if data is None:
            raise ValueError(f"{source!r} has nothing to drag (its drag_data gave None)")
        from guikit.gui.container import Container
        from guikit.gui.label import Label
        from guikit.gui.layout import VBox

        self._pending = None
        self._pickup = None
        self._source = weakref.ref(source)
        self.data = data
        self.by_pointer = by_pointer
        self.pointer = pointer if pointer is not None else _centre(source)
        self.accepted = False
        self._target = None
        preview = source.drag_preview(data)
        if preview is None:
            preview = Label(str(data))
        if not isinstance(preview, Container) or preview.parent is not None:
            holder = VBox()  # sized by the preview, unlike a plain Container
            holder.pack(preview)
            preview = holder
        self._preview = preview
        root = self._root()
        if root is not None:
            preview.root.theme = root.theme
            source.invalidate()
            root.invalidate()

    def cancel(self) -> None:
        """End the drag with nothing dropped (`drag_finished(data, False)` on the source)."""
        self._end(dropped=False)

    def _end(self, *, dropped: bool) -> None:
        source, data, target = self.source, self.data, self.target
        self._source = None
        self._target = None
        self._preview = None
        self.data = None
        self.accepted = False
        root = self._root()
        if root is not None:
            root.invalidate()
        for widget in (source, target):
            if widget is not None:
                widget.invalidate()
        if source is not None:
            source.drag_finished(data, dropped)

    def _drop(self) -> None:
        """Drop on the target: taken, refused, or nothing there."""
        root = self._root()
        target = self.target
        if root is None:
            return
        if target is not None and not _live(target, root):
            self.cancel()
            return
        if target is None:
            if self.by_pointer:
                self.cancel()
            return
        position = _local(target, self.pointer)
        data = self.data
        if target.can_drop(data, position):
            target.drop(data, position)
            self._end(dropped=True)
            return
        target.drop_refused(data)
        if self.by_pointer:
            self.cancel()

    # -- targets ----------------------------------------------------------------------------

    def _set_target(self, target: Component | None) -> None:
        old = self.target
        accepted = False
        if target is not None:
            accepted = bool(target.can_drop(self.data, _local(target, self.pointer)))
        if target is not old or accepted != self.accepted:
            for widget in (old, target):
                if widget is not None:
                    widget.invalidate()
        self._target = None if target is None else weakref.ref(target)
        self.accepted = accepted

    def _target_under(self, top: Container, x: float, y: float) -> Component | None:
        node = top.hit(x, y)
        while node is not None and not is_drop_target(node):
            node = node.parent
        return node

    def targets(self) -> list[Component]:
        """Every drop target in the tree that is shown and enabled, in tree order."""
        root = self._root()
        top = None if root is None else root.content
        if top is None or root is None:
            return []
        found: list[Component] = []
        stack: list[Component] = [top]
        while stack:
            node = stack.pop()
            if not node.visible:
                continue
            if is_drop_target(node) and _live(node, root) and not (
                    getattr(node, "skipped_when_refusing", False)
                    and not node.can_drop(self.data, _local(node, _centre(node)))):
                found.append(node)
            if node.is_container:
                stack.extend(reversed(node.children))
        return found

    def _step(self, direction: tuple[float, float]) -> None:
        here = self.target or self.source
        if here is None:
            return
        origin = _centre(here)
        best: tuple[float, Component] | None = None
        for candidate in self.targets():
            if candidate is here:
                continue
            cx, cy = _centre(candidate)
            dx, dy = cx - origin[0], cy - origin[1]
            along = dx * direction[0] + dy * direction[1]
            if along <= 0.5:
                continue
            across = abs(dx * direction[1] - dy * direction[0])
            score = along + 2.0 * across
            if best is None or score < best[0]:
                best = (score, candidate)
        if best is not None:
            self._offer_to(best[1])

    def _cycle(self, step: int) -> None:
        targets = self.targets()
        if not targets:
            return
        current = self.target
        index = targets.index(current) + step if current in targets else (0 if step > 0 else -1)
        self._offer_to(targets[index % len(targets)])

    def _offer_to(self, target: Component) -> None:
        self.pointer = _centre(target)
        self._set_target(target)

    # -- events -----------------------------------------------------------------------------

    def dispatch(self, event: Event, top: Container) -> bool | None:
        """Offer an event: True when the drag took it, None for the tree."""
        root = self._root()
        if root is None or self._disarming:
            return None
        if isinstance(event, KeyReleased | ControllerButtonReleased):
            ident = _ident(event)
            if ident in self._swallow:
                self._swallow.discard(ident)
                return True
        if self.active:
            target = self.target
            if (target is not None and not _live(target, root)) or not _live(self.source, root):
                self.cancel()  # the target (or the source) left the tree: nothing drops
                return True if isinstance(event, _KEYS) and is_press(event) else None
            return self._pointer_drag(event, top) if self.by_pointer \
                else self._keyboard_drag(event)
        if isinstance(event, MouseButtonPressed | MouseMoved | MouseButtonReleased):
            return self._watch_pointer(event, top)
        if isinstance(event, _KEYS):
            return self._watch_accept(event, root)
        return None

    def _watch_pointer(self, event: Event, top: Container) -> bool | None:
        if isinstance(event, MouseButtonPressed):
            self._pending = None
            if event.button == MouseButton.LEFT:
                node = top.hit(event.x, event.y)
                while node is not None and not is_draggable(node):
                    node = node.parent
                if node is not None:
                    self._pending = (weakref.ref(node), float(event.x), float(event.y))
            return None
        if isinstance(event, MouseButtonReleased):
            self._pending = None
            return None
        pending = self._pending
        if pending is None or not isinstance(event, MouseMoved):
            return None
        source, x, y = pending[0](), pending[1], pending[2]
        if source is None:
            self._pending = None
            return None
        if math.hypot(event.x - x, event.y - y) < THRESHOLD:
            return None
        self._pending = None
        data = source.drag_data(_local(source, (x, y)))
        if data is None:
            return None
        self._take_back_press()
        self.start(source, data, by_pointer=True, pointer=(float(event.x), float(event.y)))
        self._set_target(self._target_under(top, event.x, event.y))
        return True

    def _take_back_press(self) -> None:
        # The press went to the widget (a Button armed itself, the Root gave it the
        # pointer). A release far outside disarms it without a click and frees the pointer.
        root = self._root()
        if root is None:
            return
        self._disarming = True
        try:
            root.handle_event(MouseButtonReleased(_OUTSIDE, _OUTSIDE, MouseButton.LEFT))
        finally:
            self._disarming = False

    def _watch_accept(self, event: Event, root: Root) -> bool | None:
        if _action(root, event) is not UIAction.ACCEPT:
            return None
        focused = root.focused
        if is_press(event):
            if focused is None or not is_draggable(focused) or root.wants_text_input:
                return None
            data = focused.drag_data(_local(focused, _centre(focused)))
            if data is None:
                return None
            if not getattr(event, "repeat", False):
                self._pickup = (weakref.ref(focused), data)
            return True
        pickup = self._pickup
        self._pickup = None
        if pickup is None:
            return None
        source = pickup[0]()
        if source is None or source is not focused:
            return True
        self.start(source, pickup[1], by_pointer=False)
        return True

    def _pointer_drag(self, event: Event, top: Container) -> bool:
        if isinstance(event, MouseMoved):
            self.pointer = (float(event.x), float(event.y))
            self._set_target(self._target_under(top, event.x, event.y))
        elif isinstance(event, MouseButtonReleased) and event.button == MouseButton.LEFT:
            self.pointer = (float(event.x), float(event.y))
            self._set_target(self._target_under(top, event.x, event.y))
            self._drop()
        elif isinstance(event, _KEYS) and is_press(event):
            root = self._root()
            if root is not None and _action(root, event) is UIAction.CANCEL:
                self._swallow.add(_ident(event))
                self.cancel()
        return True

    def _keyboard_drag(self, event: Event) -> bool | None:
        root = self._root()
        if root is None:
            return None
        if isinstance(event, MouseButtonPressed):
            self.cancel()
            return None
        if isinstance(event, MouseMoved | MouseButtonReleased | MouseWheel):
            return None
        if isinstance(event, TextTyped | TextEditing | ControllerAxisMoved):
            return True
        if not isinstance(event, _KEYS):
            return None
        action = _action(root, event)
        if is_press(event):
            if action in _DIRECTIONS:
                self._step(_DIRECTIONS[action])
            elif action is UIAction.FOCUS_NEXT:
                self._cycle(1)
            elif action is UIAction.FOCUS_PREVIOUS:
                self._cycle(-1)
            return True
        if action is UIAction.ACCEPT:
            self._drop()
        elif action is UIAction.CANCEL:
            self.cancel()
        return True

    # -- drawing ----------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """The preview, centred under the pointer (or on the chosen target), see-through."""
        preview = self._preview
        if preview is None:
            return
        preview.layout()
        width, height = preview.preferred_size
        preview.position = (round(self.pointer[0] - width / 2),
                            round(self.pointer[1] - height / 2))
        with renderer.effect(opacity=PREVIEW_OPACITY):
            preview.draw(renderer)


def _action(root: Root, event: Event) -> UIAction | None:
    return root.actions.action_for(event)


def _ident(event: Event) -> tuple[str, int]:
    if isinstance(event, KeyPressed | KeyReleased):
        return ("key", int(event.key))
    return ("pad", int(getattr(event, "button", -1)))


__all__ = [
    "PREVIEW_OPACITY",
    "THRESHOLD",
    "DragAndDrop",
    "drop_hint",
    "is_draggable",
    "is_dragged",
    "is_drop_target",
]
