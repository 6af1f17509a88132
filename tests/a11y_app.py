"""A guikit app for the AT-SPI tests, run in its own process (see atspi_support).

Modes (the first argument):

- ``widgets``: a menu (Play, Options, Quit), a "Volume" Slider, a "Subtitles"
  Checkbox and a Tabs bar in an offscreen Application;
- ``demo CONFIG_DIR``: the demo game from its main menu;
- ``tour CONFIG_DIR``: the demo's own offscreen tour, stopping at each screen;
- ``pygame``: a pygame game with a guikit SurfaceOverlay.

Each prints ``ready`` once its first frame is drawn, then one line per thing a test
wants to know ("clicked Play", "screen menu"), and reads commands from stdin, one a
line: ``dialog`` opens a modal Dialog, ``key DOWN`` taps a key, ``announce TEXT``
has screen readers say TEXT, ``stats`` prints the request counts, ``next``
moves the tour on, ``quit`` ends.
"""

from __future__ import annotations

import os
import queue
import sys
import threading
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

TITLE = "a11y test app"


def say(text: str) -> None:
    print(text, flush=True)


def read_commands() -> queue.Queue[str]:
    commands: queue.Queue[str] = queue.Queue()

    def pump() -> None:
        for line in sys.stdin:
            commands.put(line.strip())
        commands.put("quit")

    threading.Thread(target=pump, daemon=True).start()
    return commands


def widgets_app():
    from guikit import (
        Application,
        Button,
        Checkbox,
        Dialog,
        Dropdown,
        HBox,
        Label,
        Slider,
        State,
        Tabs,
        VBox,
    )

    class Screen(State):
        opaque = True

        def __init__(self, stack, context) -> None:
            super().__init__(stack, context)
            self.root = VBox(anchor="center", spacing=8)
            self.menu = self.root.pack(VBox(spacing=4))
            for caption in ("Play", "Options", "Quit"):
                button = self.menu.pack(Button(caption, on_click=self._clicked(caption)))
                button.tooltip = f"{caption} the game" if caption == "Play" else ""
            row = self.root.pack(HBox(spacing=8))
            row.pack(Label("Volume"))
            self.slider = row.pack(Slider(0, 10, 4, step=1,
                                          on_change=lambda v: say(f"volume {v:g}")))
            self.checkbox = self.root.pack(Checkbox("Subtitles", checked=True,
                                                    on_change=lambda c: say(f"subtitles {c}")))
            choice = self.root.pack(HBox(spacing=8))
            choice.pack(Label("Difficulty"))
            self.dropdown = choice.pack(Dropdown(["Easy", "Hard"], on_change=lambda v: say(
                f"difficulty {v}")))
            self.tabs = self.root.pack(Tabs([("Video", Label("Video settings")),
                                             ("Audio", Label("Audio settings"))],
                                            on_change=lambda i: say(f"tab {i}")))
            self.dialog = None

        def _clicked(self, caption: str):
            return lambda: say(f"clicked {caption}")

        def open_dialog(self) -> None:
            self.dialog = Dialog("Quit the game?", "Your progress is saved.",
                                 ("Quit", "Cancel"), on_choice=lambda c: say(f"chose {c}"))
            self.dialog.open(over=self.root)

        def handle_event(self, event) -> bool:
            self.root.handle_event(event)
            return False

        def draw(self, renderer) -> None:
            self.root.draw(renderer)

    app = Application(TITLE, (800, 600), headless=True, fixed_step_per_frame=True)
    app.stack.register("screen", Screen)
    app.stack.push("screen")
    app.stack.apply_pending_changes()
    return app


def demo_app(config_dir: str):
    import demo

    app = demo.build_app(headless=True, size=(1280, 720), config_dir=config_dir)
    app.stack.clear()
    app.stack.push("menu")
    app.stack.apply_pending_changes()
    return app


def pygame_overlay(commands: queue.Queue[str]) -> int:
    """A pygame game with a guikit SurfaceOverlay, exposed through enable_accessibility."""
    os.environ["SDL_VIDEODRIVER"] = "dummy"
    import pygame

    from guikit import Button, VBox
    from guikit.backends.pygame import SurfaceOverlay

    pygame.init()
    screen = pygame.display.set_mode((640, 480))
    pygame.display.set_caption("a11y pygame host")
    menu = VBox(anchor="center")
    for caption in ("Resume", "Quit to desktop"):
        menu.pack(Button(caption, on_click=lambda c=caption: say(f"clicked {c}")))
    overlay = SurfaceOverlay(menu, gamepads=False)
    if overlay.enable_accessibility() is None:
        say("no accessibility")
        return 3
    clock = pygame.time.Clock()
    overlay.draw(screen)
    say("ready")
    while True:
        try:
            command = commands.get_nowait()
        except queue.Empty:
            command = None
        if command == "quit":
            break
        for event in pygame.event.get():
            overlay.handle_event(event)
        screen.fill((10, 20, 30))
        overlay.draw(screen)
        pygame.display.flip()
        clock.tick(120)
    overlay.release()
    pygame.quit()
    return 0


def tour(config_dir: str, commands: queue.Queue[str]) -> int:
    """The demo's own offscreen tour, stopping at each of its screenshots: it says
    ``screen NAME`` and keeps running frames until the reader says ``next``."""
    import demo
    from demo.tour import Tour

    class ReadTour(Tour):
        def shot(self, name: str) -> Path:
            self.app.run(frames=2)
            say(f"screen {name}")
            while True:
                try:
                    command = commands.get(timeout=1 / 120)
                except queue.Empty:
                    command = None
                if command in ("next", "quit"):
                    break
                self.app.run(frames=1)
            self.shots.append(Path(name))
            return Path(name)

    app = demo.build_app(headless=True, size=(480, 270), config_dir=config_dir)
    if app.accessibility is None:
        say("no accessibility")
        return 3
    say("ready")
    ReadTour(app, Path(config_dir) / "shots").play()
    say("tour done")
    return 0


def main() -> int:
    mode = sys.argv[1]
    if mode == "pygame":
        return pygame_overlay(read_commands())
    if mode == "tour":
        return tour(sys.argv[2], read_commands())
    app = widgets_app() if mode == "widgets" else demo_app(sys.argv[2])
    if app.accessibility is None:
        say("no accessibility")
        return 3
    commands = read_commands()
    app.run(frames=1)
    say("ready")
    last_state = None
    while app.is_running:
        try:
            command = commands.get(timeout=1 / 120)
        except queue.Empty:
            command = None
        if command == "quit":
            break
        if command == "dialog":
            app.stack.top.open_dialog()
        if command == "break":
            # A custom describer that fails: the game must go on without accessibility.
            from guikit.accessibility import register
            from guikit.gui import Checkbox

            def broken(_widget):
                raise RuntimeError("a describer that fails")

            register(Checkbox, broken)
            app.stack.top.checkbox.toggle()
        if command and command.startswith("key "):
            from guikit.events import Key, KeyPressed, KeyReleased

            key = Key[command.split(" ", 1)[1].upper()]
            app.post(KeyPressed(key))
            app.post(KeyReleased(key))
        if command and command.startswith("announce "):
            app.accessibility.announce(command.split(" ", 1)[1])
        if command == "stats":
            a11y = app.accessibility
            say(f"stats updates={a11y.updates_sent} done={a11y.requests_done} "
                f"dropped={a11y.requests_dropped + getattr(a11y._adapter, 'dropped', 0)}")
        app.run(frames=1)
        top = app.stack.top
        state_id = getattr(top, "state_id", None)
        if state_id != last_state:
            last_state = state_id
            say(f"state {state_id}")
    app.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
