"""A main menu and a settings screen, built from layout boxes, on a state stack.

The menu is a `VBox` of equally wide buttons, anchored at the window's centre;
Settings is pushed over it: a `Panel` holding a two-column `Grid` of labels and
controls (a `Slider`, a `Checkbox`, a `Selector`, a `Dropdown`) and an `HBox` of
buttons, with a `Spacer` that pushes Apply to the right. No widget is placed by
hand: resize the window and both screens stay centred.

    python examples/main_menu_settings.py

Up/Down/Left/Right (or the D-pad, or the mouse) and Return; Escape goes back.
``--screen settings`` starts on the settings screen; ``--headless --frames 30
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
    Dropdown,
    Grid,
    HBox,
    Label,
    Panel,
    Selector,
    Slider,
    Spacer,
    State,
    VBox,
)
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer

SIZE = (800, 500)


class Screen(State):
    """A state whose widgets are one tree: events go to it, and it draws."""

    opaque = True
    root: VBox

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        else:
            self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


class MainMenu(Screen):
    """Play, Settings, Quit."""

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center", spacing=24, align="center")
        self.root.pack(Label("Star Courier", size=48))
        buttons = self.root.pack(VBox(spacing=10, align="stretch"))
        buttons.pack(Button("Play", on_click=self._play))
        buttons.pack(Button("Settings", on_click=lambda: self.request_stack_push("settings")))
        buttons.pack(Button("Quit", on_click=self.request_stack_pop))

    def _play(self) -> None:
        print("play")


class SettingsScreen(Screen):
    """The settings in a panel: a grid of labelled controls over Back and Apply."""

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center")
        panel = self.root.pack(Panel("Settings", spacing=18, align="stretch"))
        grid = panel.pack(Grid(2, spacing=(24, 14), align="center"))
        self.volume = Slider(0, 100, 70, step=5, size=(220, 28))
        self.fullscreen = Checkbox("Fill the screen", False)
        self.quality = Selector(["Low", "Medium", "High"], 1, size=(220, 44))
        self.resolution = Dropdown(["1280 x 720", "1600 x 900", "1920 x 1080"], 2,
                                   size=(220, 44))
        for caption, control in (("Volume", self.volume), ("Display", self.fullscreen),
                                 ("Quality", self.quality), ("Resolution", self.resolution)):
            grid.pack(Label(caption, size=18), align="center")
            grid.pack(control, align="start")
        row = panel.pack(HBox(spacing=10))
        row.pack(Button("Back", on_click=self.request_stack_pop))
        row.pack(Spacer(expand=1))
        row.pack(Button("Apply", on_click=self._apply))

    def _apply(self) -> None:
        print(f"volume {self.volume.value:.0f}, fullscreen {self.fullscreen.checked}, "
              f"quality {self.quality.value}, resolution {self.resolution.value}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--screen", choices=("menu", "settings"), default="menu",
                        help="the screen to start on")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("Main menu and settings", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("menu", MainMenu)
        app.stack.register("settings", SettingsScreen)
        app.stack.push("menu")
        if args.screen == "settings":
            app.stack.push("settings")
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
