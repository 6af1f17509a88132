"""A menu played with a game controller alone: D-pad or left stick, A and B.

Until a controller is plugged in the screen says so; then the menu takes the
controller's `ui_*` actions (the D-pad or the left stick moves, A presses, B
goes back), with held directions repeating and button hints at the bottom.
SDL's game controller API is used, so any pad SDL knows works, hot-plugged.

    python examples/gamepad_menu.py

``--virtual-pad`` plugs in SDL's virtual controller (no hardware) and presses
D-pad Down twice, then A, as a player would: the real event path runs, from
SDL's joystick code to the menu. ``--headless --frames 30 --screenshot
shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Button, Label, State, VBox
from guikit.input.events import ControllerAdded, ControllerButton, ControllerRemoved, Event
from guikit.render.base import Renderer

SIZE = (720, 440)
ITEMS = ("Continue", "New game", "Co-op", "Options", "Quit")


class PadMenu(State):
    """The menu, or "Connect a controller" while none is plugged in."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.pads: set[int] = set()
        self.chosen: list[str] = []
        self.waiting = VBox(anchor="center")
        self.waiting.pack(Label("Connect a controller", size=28))
        self.menu = VBox(anchor="center", spacing=10, align="stretch")
        self.menu.pack(Label("Couch Racer", size=40))
        for item in ITEMS:
            self.menu.pack(Button(item, on_click=lambda item=item: self._choose(item)))
        self.status = self.menu.pack(Label("", size=16))
        self.hints = Label("(A) Select    (B) Back", size=16)
        self.hints.anchor, self.hints.anchor_offset = "bottom", (0, -14)
        self.menu.pack(self.hints)

    def _choose(self, item: str) -> None:
        self.chosen.append(item)
        self.status.text = f"Chose {item}"
        print(f"chose {item}")

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, ControllerAdded):
            self.pads.add(event.controller)
        elif isinstance(event, ControllerRemoved):
            self.pads.discard(event.controller)
        elif self.pads:
            self.menu.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        (self.menu if self.pads else self.waiting).draw(renderer)


def play_with_a_virtual_pad(app: Application) -> None:
    """Plug SDL's virtual controller in, press D-pad Down twice and A, a few frames apart."""
    from guikit.backends.virtual_controller import VirtualController

    pad = VirtualController("pysdl2")
    app.on_close(pad.close)
    app.run(frames=3)  # SDL reports the new controller
    for button in (ControllerButton.DPAD_DOWN, ControllerButton.DPAD_DOWN, ControllerButton.A):
        pad.press(button)
        app.run(frames=2)
        pad.release(button)
        app.run(frames=2)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--virtual-pad", action="store_true",
                        help="play with SDL's virtual controller: Down, Down, A")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("A gamepad menu", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("menu", PadMenu)
        app.stack.push("menu")
        app.stack.apply_pending_changes()  # the menu must exist to see the first ControllerAdded
        if args.virtual_pad:
            play_with_a_virtual_pad(app)
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
