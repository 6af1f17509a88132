"""Windows: movable, resizable, closable panels over a game screen, opened from its toolbar.

`Window(title, content)` is a panel with a title bar holding one content component.
Opened over a tree (`window.open(over=root)`) it joins the tree's window layer: drag
it by its title bar, resize it from an edge or a corner, close it with its close
button or Escape; a press on a window brings it to the front and gives it the
keyboard (its border turns the accent colour), Ctrl+Tab or the pad's Back button
passes the keyboard on. Each window is a tree of its own, with its own focus.

    python examples/windows.py

The toolbar's buttons open the windows again once closed; Escape with no window
holding the keyboard quits. ``--drag-title Stats:200,40`` drags a window's title bar
by that many pixels with the mouse, as a player would; ``--headless --frames 6
--screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import (
    Application,
    Button,
    Checkbox,
    Grid,
    HBox,
    Label,
    ProgressBar,
    Slider,
    State,
    VBox,
    Window,
)
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer
from guikit.testing import Driver

SIZE = (800, 480)


def stats_page() -> VBox:
    """The Stats window's content: a few numbers and a bar."""
    page = VBox(spacing=8, padding=4)
    for line in ("Orbs collected: 12", "Best time: 01:27", "Rounds played: 31"):
        page.pack(Label(line, size=16))
    page.pack(ProgressBar(0.4, size=(200, 20)))
    return page


def sound_page() -> Grid:
    """The Sound window's content: labelled sliders and a check box."""
    page = Grid(2, spacing=(12, 10), align_y="center", padding=4)
    for caption, value in (("Music", 0.6), ("Effects", 0.8)):
        page.pack(Label(caption, size=16))
        page.pack(Slider(0, 1, value, size=(170, 26)))
    page.pack(Label("Mute", size=16))
    page.pack(Checkbox("", False))
    return page


class GameScreen(State):
    """A toolbar over the 'game'; the windows open above it."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="top_left", anchor_offset=(16, 12), spacing=10)
        bar = self.root.pack(HBox(spacing=10))
        self.windows = {
            "Stats": Window("Stats", stats_page(), position=(40, 90), min_size=(200, 120),
                            on_close=lambda: print("closed Stats")),
            "Sound": Window("Sound", sound_page(), position=(330, 150), min_size=(220, 120),
                            on_close=lambda: print("closed Sound")),
        }
        for name in self.windows:
            bar.pack(Button(name, on_click=lambda name=name: self.show(name), min_size=(110, 0)))
        self.root.pack(Label("(the game is drawn here)", size=15, color=(0.5, 0.55, 0.65, 1.0)))

    def show(self, name: str) -> None:
        """Open a window (at the front, with the keyboard), or bring it forward."""
        window = self.windows[name]
        if window.is_open:
            self.root.root.windows.raise_window(window)  # type: ignore[union-attr]
        else:
            window.open(over=self.root)

    def report(self) -> None:
        """Say where each window is and which has the keyboard, back to front."""
        for window in self.root.root.windows.windows:  # type: ignore[union-attr]
            x, y, width, height = window.rect
            keys = ", the keyboard" if window.has_keyboard else ""
            print(f"{window.title} at ({x:.0f}, {y:.0f}) {width:.0f}x{height:.0f}{keys}")

    def handle_event(self, event: Event) -> bool:
        consumed = self.root.handle_event(event)
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not consumed:
            self.request_stack_pop()
        return False

    def update(self, dt: float) -> bool:
        self.root.update(dt)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drag-title", action="append", default=[], metavar="NAME:DX,DY",
                        help="drag a window by its title bar with the mouse")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("Windows", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("game", GameScreen)
        app.stack.push("game")
        app.stack.apply_pending_changes()
        screen = app.stack.top
        screen.show("Stats")
        screen.show("Sound")  # opened last: at the front, with the keyboard
        drive = Driver(app, through_sdl=True)  # real SDL mouse events, as a player's
        drive.step(1)
        for move in args.drag_title:
            name, _, by = move.partition(":")
            dx, dy = (float(value) for value in by.split(","))
            x, y, width, height = screen.windows[name].title_bar_rect()
            start = (x + width / 3, y + height / 2)
            drive.drag(start, (start[0] + dx, start[1] + dy))
        app.run(frames=args.frames)
        screen.report()
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
