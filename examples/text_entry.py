"""Text entry with validation: a sign-up form that says what is wrong, field by field.

Three `TextInput` fields. The name field refuses what it can never hold (its
`validate` rejects an edit that would make it longer than 16 characters or put
in anything but letters, digits, spaces, - and _); the age and e-mail fields
take any text, and each change (`on_change`) checks it and writes what is
wrong under the field. Create is enabled only when all three are right.

    python examples/text_entry.py

Click a field (or Tab to it) and type; Return in a field moves to the next;
Escape quits. ``--fill "Ada,36,ada@example.org"`` types into the fields at
start; ``--headless --frames 30 --screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Button, Grid, Label, Panel, State, TextInput, VBox
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer

SIZE = (720, 460)
NAME = re.compile(r"[\w \-]{0,16}")
EMAIL = re.compile(r"[^@\s]+@[^@\s]+\.[a-z]{2,}", re.I)


def name_problem(text: str) -> str:
    """What is wrong with a player name, or ""."""
    return "" if text.strip() else "a name is needed"


def age_problem(text: str) -> str:
    """What is wrong with an age, or ""."""
    if not text.isdigit():
        return "a whole number of years"
    return "" if 13 <= int(text) <= 120 else "from 13 to 120"


def email_problem(text: str) -> str:
    """What is wrong with an e-mail address, or ""."""
    return "" if EMAIL.fullmatch(text) else "like name@example.org"


class SignUp(State):
    """The form: a grid of captions, fields and their messages, and Create."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center")
        panel = self.root.pack(Panel("New player", spacing=14, align="stretch"))
        grid = panel.pack(Grid(3, spacing=(14, 12), align="center"))
        self.fields: dict[str, tuple[TextInput, Label, Any]] = {}
        for caption, hint, check, refuse in (
                ("Name", "Ada", name_problem, NAME.fullmatch),
                ("Age", "36", age_problem, None),
                ("E-mail", "ada@example.org", email_problem, None)):
            grid.pack(Label(caption, size=17))
            field = grid.pack(TextInput(placeholder=hint, validate=refuse, size=(260, 40),
                                        on_change=lambda _text: self._check(),
                                        on_submit=lambda _text: self._next()))
            message = grid.pack(Label("", size=14, color=(0.94, 0.45, 0.45, 1.0)))
            message.min_size = (170, 0)
            self.fields[caption] = (field, message, check)
        self.create = panel.pack(Button("Create", on_click=self._create))
        self._check()

    def _check(self) -> None:
        problems = []
        for field, message, check in self.fields.values():
            problem = check(field.text)
            message.text = problem if field.text else ""
            problems.append(problem)
        self.create.enabled = not any(problems)

    def _next(self) -> None:
        fields = [field for field, _, _ in self.fields.values()]
        focused = next((i for i, field in enumerate(fields) if field.is_selected), -1)
        fields[(focused + 1) % len(fields)].grab_focus()

    def _create(self) -> None:
        print("created", {caption: field.text for caption, (field, _, _) in self.fields.items()})

    def fill(self, texts: list[str]) -> None:
        """Put texts into the fields, as typing would (for --fill)."""
        for (field, _, _), text in zip(self.fields.values(), texts, strict=False):
            field.text = text
        self._check()

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fill", help="comma-separated texts for the fields")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("Text entry with validation", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("signup", SignUp)
        app.stack.push("signup")
        app.stack.apply_pending_changes()
        if args.fill is not None:
            app.stack.top.fill(args.fill.split(","))
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
