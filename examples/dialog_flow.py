"""A dialog flow: a question, then a follow-up that depends on the answer.

Leaving an editor with unsaved changes asks "Save your changes?" (Save,
Discard, Cancel) in a modal `Dialog`; Save then asks for confirmation to
overwrite, and each answer is shown in the status line. The dialogs are modal:
while one is open the screen below gets no input, and Escape (or a controller's
B) answers Cancel. The focus returns to the Quit button when a dialog closes.

    python examples/dialog_flow.py

Return on Quit opens the first dialog; Left/Right and Return answer.
``--answer save`` opens the flow and answers the first question (the second one
is then on screen); ``--headless --frames 30 --screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Button, Dialog, Label, Panel, State, VBox
from guikit.input.events import Event
from guikit.render.base import Renderer

SIZE = (720, 420)


class Editor(State):
    """A pretend level editor with unsaved changes, and its Quit button."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center", spacing=16, align="center")
        panel = self.root.pack(Panel("Level editor", spacing=10, align="stretch"))
        panel.pack(Label("level_03.map  (3 unsaved changes)", size=17))
        self.status = panel.pack(Label("Ready", size=15))
        self.quit = panel.pack(Button("Quit", on_click=self.ask_to_save))
        self.dialog: Dialog | None = None

    def ask_to_save(self) -> None:
        """The first question."""
        self._ask(Dialog("Save your changes?", "level_03.map has 3 unsaved changes.",
                         ("Save", "Discard", "Cancel"), on_choice=self._saved_or_not))

    def _saved_or_not(self, choice: str) -> None:
        if choice == "Save":
            self._ask(Dialog("Overwrite level_03.map?", "The file on disk will be replaced.",
                             ("Overwrite", "Cancel"), on_choice=self._overwritten))
        elif choice == "Discard":
            self._finish("Changes discarded: quitting")
        else:
            self._finish("Still editing")

    def _overwritten(self, choice: str) -> None:
        self._finish("Saved: quitting" if choice == "Overwrite" else "Not saved: still editing")

    def _ask(self, dialog: Dialog) -> None:
        self.dialog = dialog.open(over=self.root)

    def _finish(self, status: str) -> None:
        self.dialog = None
        self.status.text = status
        print(status)
        self.quit.grab_focus()

    def answer(self, choice: str) -> None:
        """Answer the open dialog as its button would (for --answer)."""
        if self.dialog is None:
            raise RuntimeError("no dialog is open")
        (button,) = [b for b in self.dialog.buttons if b.text.lower() == choice]
        button.activate()

    def handle_event(self, event: Event) -> bool:
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--answer", choices=("save", "discard", "cancel"),
                        help="open the flow and answer its first question")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("A dialog flow", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("editor", Editor)
        app.stack.push("editor")
        app.stack.apply_pending_changes()
        if args.answer:
            editor = app.stack.top
            editor.ask_to_save()
            editor.answer(args.answer)
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
