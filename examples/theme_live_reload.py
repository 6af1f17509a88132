"""Theme live reload: edit a theme file while the game runs, and the window follows.

The example copies guikit's bundled dark theme into a file of its own (or uses
the one given with ``--theme``), draws a small screen with it through
`Application.watch_theme`, and prints the file's path: open it in an editor,
change a colour (try ``[button.selected] fill``), save, and the buttons change
at once. A save that does not load (bad TOML, a bad colour) keeps the last good
theme on screen and logs the error once, naming the file, line and key.

    python examples/theme_live_reload.py [--theme my_theme.toml]

``--recolour-at N`` rewrites the file's selected-button colour after N frames,
as an editor would (the headless run uses it to show the reload);
``--headless --frames 30 --screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Any

from guikit import Application, Button, Label, Panel, State, VBox
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer

SIZE = (640, 400)
BUNDLED = Path(__import__("guikit").__file__).parent / "data" / "themes" / "default.toml"
RECOLOURED = "#3fc1b0"
"""The selected button's fill that --recolour-at writes (a teal, where the theme has amber)."""


class ThemedScreen(State):
    """A panel with a title, a line of text and three buttons: enough to see a theme."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center")
        panel = self.root.pack(Panel("Live theme", spacing=12, align="stretch"))
        panel.pack(Label(f"Edit {context.theme_file.name} and save", size=17))
        for caption in ("New game", "Continue", "Options"):
            panel.pack(Button(caption))

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def recolour(theme_file: Path, fill: str = RECOLOURED) -> None:
    """Rewrite the [button.selected] section's fill (and its gradient's end) as an editor would."""
    lines, section = [], ""
    for line in theme_file.read_text(encoding="utf-8").splitlines():
        if line.startswith("["):
            section = line.strip()
        if section == "[button.selected]" and line.split("=")[0].strip() in ("fill",
                                                                              "fill_bottom"):
            line = f'{line.split("=")[0].rstrip()} = "{fill}"'
        lines.append(line)
    theme_file.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--theme", type=Path, help="the theme file to watch (default: a copy "
                        "of the bundled dark theme in a temporary folder)")
    parser.add_argument("--recolour-at", type=int, metavar="N",
                        help="rewrite the selected button's colour after N frames")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        theme_file = args.theme or Path(folder) / "my_theme.toml"
        if not theme_file.exists():
            shutil.copy(BUNDLED, theme_file)
        print(f"watching {theme_file}")
        with Application("Theme live reload", SIZE, headless=args.headless or None,
                         fixed_step_per_frame=args.frames is not None) as app:
            app.context.theme_file = theme_file
            app.clear_color = (0.07, 0.08, 0.11, 1.0)
            app.watch_theme(theme_file, interval=0.0 if args.recolour_at else 0.25)
            app.stack.register("screen", ThemedScreen)
            app.stack.push("screen")
            if args.recolour_at is not None:
                app.run(frames=args.recolour_at)
                recolour(theme_file)
            left = None if args.frames is None else max(1, args.frames - (args.recolour_at or 0))
            if app.is_running:
                app.run(frames=left)
            if args.screenshot and app.is_running:
                app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
