"""A drag-and-drop inventory: a bag of items and three equipment slots that take only their kind.

Each slot is a `Component` that takes part in guikit's drag and drop by overriding
`drag_data` (what a drag from it carries), `can_drop` (a helmet goes on the head,
a sword in the hand, anything in the bag), `drop`, `drag_finished` and
`drop_refused`, and draws the hint the drag gives it (`drop_hint`: an accent border
where the item may go, a red one where it may not) and its item dimmed while it is
dragged (`is_dragged`). Mouse, keyboard and gamepad all drag: press and move, or
Return / A to pick up, the arrows or D-pad to a slot, Return / A to drop, Escape /
B to put it back.

    python examples/inventory.py

Escape (with nothing held) quits. ``--drag bag1:hand`` drags with the mouse, as a
player would, from one slot to another (bag1..bag8, head, hand, body; repeat it for
more drags); ``--hold`` leaves the last drag held over its target;
``--headless --frames 8 --screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import Application, Grid, HBox, Label, Panel, State, VBox
from guikit.gui.component import Component
from guikit.gui.drag import drop_hint, is_dragged
from guikit.gui.kit import draw_box
from guikit.input.events import Event, Key, KeyPressed, MouseButtonPressed, MouseMoved
from guikit.render.base import Renderer
from guikit.testing import Driver
from guikit.theme import Theme

SIZE = (760, 440)
SLOT = 84
ACCENT = (0.96, 0.74, 0.29, 1.0)
REFUSE = (0.93, 0.33, 0.33, 1.0)
QUIET = (0.30, 0.34, 0.42, 1.0)
FILL = (0.12, 0.14, 0.19, 1.0)
DARK = (0.05, 0.05, 0.08, 1.0)


@dataclass(frozen=True)
class Item:
    """Something to carry: its name, the slot kind it fits, its colour."""

    name: str
    kind: str
    color: tuple[float, float, float, float]


ITEMS = (Item("Sword", "hand", (0.47, 0.63, 0.86, 1.0)),
         Item("Helmet", "head", (0.80, 0.55, 0.33, 1.0)),
         Item("Cloak", "body", (0.55, 0.38, 0.72, 1.0)),
         Item("Potion", "bag", (0.36, 0.76, 0.45, 1.0)),
         Item("Bow", "hand", (0.70, 0.70, 0.40, 1.0)))


class ItemSlot(Component):
    """A square that may hold one Item; `kind` is what it takes ("bag": anything)."""

    def __init__(self, name: str, kind: str, item: Item | None = None) -> None:
        super().__init__()
        self.name = name
        self.kind = kind
        self.item = item

    @property
    def is_selectable(self) -> bool:
        """Focusable, so the keyboard and the pad can pick items up."""
        return True

    def measure(self, theme: Theme) -> tuple[float, float]:
        """A fixed square."""
        return (SLOT, SLOT)

    # -- drag and drop: the protocol every Component has ---------------------------------
    def drag_data(self, position: tuple[float, float]) -> Any:
        """The item, if there is one: None means no drag starts here."""
        return self.item

    def can_drop(self, data: Any, position: tuple[float, float]) -> bool:
        """An empty slot of the item's kind, or any empty bag slot."""
        return self.item is None and self.kind in ("bag", data.kind)

    def drop(self, data: Any, position: tuple[float, float]) -> None:
        """Take the item."""
        source = self.root.drag.source if self.root is not None else None
        print(f"{data.name}: {getattr(source, 'name', '?')} -> {self.name}")
        self.item = data
        self.invalidate()

    def drag_finished(self, data: Any, dropped: bool) -> None:
        """The item went elsewhere: this slot is empty now."""
        if dropped:
            self.item = None
        self.invalidate()

    def drop_refused(self, data: Any) -> None:
        """Say why the item does not go here."""
        print(f"refused: {data.name} does not go in {self.name}")

    # -- drawing ------------------------------------------------------------------------
    def draw(self, renderer: Renderer) -> None:
        """The slot, its hint or focus border, and the item (dimmed while dragged)."""
        x, y = self.position
        hint = drop_hint(self)
        border = REFUSE if hint == "refuse" else ACCENT if hint or self.is_selected else QUIET
        draw_box(renderer, (x, y, SLOT, SLOT), FILL, border=border,
                 border_width=3 if hint or self.is_selected else 1, radius=10)
        if self.item is None:
            return
        with renderer.effect(opacity=0.3 if is_dragged(self) else 1.0):
            draw_item(renderer, self.item, (x + 8, y + 8, SLOT - 16, SLOT - 16))

    def drag_preview(self, data: Any) -> Component:
        """The item itself follows the pointer."""
        return ItemChip(data)


class ItemChip(Component):
    """An item drawn on its own: the drag's preview."""

    def __init__(self, item: Item) -> None:
        super().__init__()
        self.item = item

    @property
    def is_selectable(self) -> bool:
        """Never focused."""
        return False

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The size of an item in a slot."""
        return (SLOT - 16, SLOT - 16)

    def draw(self, renderer: Renderer) -> None:
        """The item."""
        draw_item(renderer, self.item, (*self.position, *self.size))


def draw_item(renderer: Renderer, item: Item, rect: tuple[float, float, float, float]) -> None:
    """An item's coloured tile and its name."""
    draw_box(renderer, rect, item.color, radius=8)
    width, height = renderer.measure(item.name, size=14)
    renderer.text(item.name, (rect[0] + (rect[2] - width) / 2, rect[1] + (rect[3] - height) / 2),
                  size=14, color=DARK)


class Inventory(State):
    """The bag (four by two) and the equipment (head, hand, body) side by side."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center", spacing=14, align="center")
        self.root.pack(Label("Inventory", size=30))
        row = self.root.pack(HBox(spacing=24, align="start"))
        bag = row.pack(Panel("Bag", spacing=10)).pack(Grid(4, spacing=10))
        self.slots: dict[str, ItemSlot] = {}
        for index in range(8):
            item = ITEMS[index] if index < len(ITEMS) else None
            self.slots[f"bag{index + 1}"] = bag.pack(ItemSlot(f"bag{index + 1}", "bag", item))
        worn = row.pack(Panel("Equipped", spacing=10)).pack(Grid(2, spacing=(12, 10),
                                                                  align_y="center"))
        for kind in ("head", "hand", "body"):
            worn.pack(Label(kind.capitalize(), size=17))
            self.slots[kind] = worn.pack(ItemSlot(kind, kind))

    def centre(self, name: str) -> tuple[float, float]:
        """Where a slot's middle is, in window pixels."""
        self.root.layout()
        slot = self.slots[name]
        (x, y), (width, height) = slot.absolute_position, slot.size
        return (x + width / 2, y + height / 2)

    def handle_event(self, event: Event) -> bool:
        holding = self.root.root is not None and self.root.root.drag.active
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not holding:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def update(self, dt: float) -> bool:
        self.root.update(dt)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def drag(drive: Driver, start: tuple[float, float], end: tuple[float, float],
         *, release: bool = True) -> None:
    """Press at `start`, move to `end` in steps, and (unless not `release`) let go there."""
    if release:
        drive.drag(start, end)
        return
    drive.send(MouseMoved(*start), MouseButtonPressed(*start, 1))
    for step in range(1, 7):
        t = step / 6
        drive.send(MouseMoved(start[0] + (end[0] - start[0]) * t,
                              start[1] + (end[1] - start[1]) * t))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drag", action="append", default=[], metavar="FROM:TO",
                        help="drag with the mouse from one slot to another")
    parser.add_argument("--hold", action="store_true", help="keep the last drag held")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("A drag-and-drop inventory", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("inventory", Inventory)
        app.stack.push("inventory")
        app.stack.apply_pending_changes()
        screen = app.stack.top
        drive = Driver(app, through_sdl=True)  # real SDL mouse events, as a player's
        drive.step(1)  # one frame: the screen laid out in the window, where the slots are
        for number, move in enumerate(args.drag, 1):
            start, _, end = move.partition(":")
            drag(drive, screen.centre(start), screen.centre(end),
                 release=not (args.hold and number == len(args.drag)))
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
