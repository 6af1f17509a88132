"""Rich text dialogue: a dialogue box that types its lines out, with colours, effects and a link.

Each line is `RichText` markup (Godot's BBCode: ``[b]``, ``[i]``, ``[color=...]``,
``[wave]``, ``[shake]``, ``[url=...]``) revealed 50 characters a second on the
tree's time (`reveal_speed`). Return, Space or A while a line types shows it all
(the RichText's own skip); once it is whole, Next is focused and the next press
goes on. The link is a focus stop like a button: Tab or the arrows reach it, and
Return or a click follows it (`on_link`), which here shows the note it names.

    python examples/rich_dialogue.py

Escape quits. ``--follow-link`` follows the first link once the line is whole, as
a player tabbing to it and pressing Return would; ``--headless --frames 150
--screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Button, HBox, Label, Panel, RichText, Spacer, State, VBox
from guikit.input.events import Event, Key, KeyPressed, KeyReleased
from guikit.render.base import Renderer

SIZE = (800, 450)
SPEED = 50  # characters a second
LINES = (
    ("Mira", "[b]Pilot![/b] The [color=#4fd8ff]cyan orbs[/color] are waking up. "
             "[wave amp=30 freq=4]Hurry![/wave] The [url=map]old map[/url] shows the way in."),
    ("Mira", "Each orb is worth [color=accent][b]100 points[/b][/color]. "
             "You have [i]ninety seconds[/i], no more."),
    ("Orin", "[i]Static...[/i] I read you, Mira. [shake rate=20 level=8]Going in.[/shake]"),
)
NOTES = {"map": "[i]The map:[/i] the way in is under the old mill, past the [b]east gate[/b]."}


class Dialogue(State):
    """A dialogue box at the bottom of the screen: the speaker, the line, Next."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.follow_link = False
        self.frame = 0
        self.line = 0
        self.root = VBox(anchor="bottom", anchor_offset=(0, -24), spacing=10, align="stretch")
        self.note = self.root.pack(RichText("", width=700))
        box = self.root.pack(Panel(spacing=10, align="stretch", min_size=(740, 170)))
        self.speaker = box.pack(Label("", size=20, color=(0.55, 0.9, 0.55, 1.0)))
        self.text = box.pack(RichText("", width=700, reveal_speed=SPEED,
                                      on_revealed=self._revealed, on_link=self._follow))
        box.pack(Spacer(expand=1))  # Next keeps to the bottom of the box
        row = box.pack(HBox())
        row.pack(Spacer(expand=1))
        self.next = row.pack(Button("Next", on_click=self._next_line, min_size=(120, 0)))
        self._show(0)

    def _show(self, line: int) -> None:
        self.line = line
        speaker, markup = LINES[line]
        self.speaker.text = speaker
        self.text.markup = markup  # with a reveal_speed: typed out again from the start
        self.next.enabled = False  # the text itself takes the skip while it types
        self.text.grab_focus()

    def _revealed(self) -> None:
        print(f"line {self.line + 1}: {len(self.text.plain_text)} characters shown "
              f"by frame {self.frame}")
        self.next.enabled = True
        self.next.grab_focus()
        if self.follow_link and self.text.links:
            # The links are the RichText's focusable children, each with its `target`.
            link = next(child for child in self.text.children
                        if getattr(child, "target", None) == self.text.links[0])
            self._press_return_on(link)

    def _press_return_on(self, link: Any) -> None:
        link.grab_focus()  # as Tab would; then a key press and release, as a player's
        self.root.handle_event(KeyPressed(Key.RETURN))
        self.root.handle_event(KeyReleased(Key.RETURN))

    def _follow(self, target: str) -> None:
        print(f"followed {target}")
        self.note.markup = NOTES.get(target, target)

    def _next_line(self) -> None:
        if self.line + 1 < len(LINES):
            self.note.markup = ""
            self._show(self.line + 1)
        else:
            self.request_stack_pop()

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def update(self, dt: float) -> bool:
        self.frame += 1
        self.root.update(dt)  # the tree's time: the reveal and the wave run on it
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--follow-link", action="store_true",
                        help="follow the first link once the line is whole")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("Rich text dialogue", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("dialogue", Dialogue)
        app.stack.push("dialogue")
        app.stack.apply_pending_changes()
        app.stack.top.follow_link = args.follow_link
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
