"""A virtualized list of 100,000 rows: only the rows on screen exist as widgets.

`ListView` keeps the items as data and builds row widgets for the visible rows
alone, so 100,000 items cost what twelve do. Each row here is a custom widget
(`make_row`): the rank, the player and the score, in columns. It subclasses the
list's own `ListRow`, whose `tone` the list sets ("selected" on the focused
list's selection), so the custom row is drawn in the selection's colours too.
The text field above filters the list as you type.

    python examples/big_list.py

Up/Down, Page Up/Page Down, Home/End, the wheel, or drag the bar; Tab moves
between the filter and the list; Return on a row prints it; Escape quits.
``--jump N`` selects row N at start; ``--headless --frames 30 --screenshot
shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Label, ListView, State, TextInput, VBox
from guikit.gui.list_view import ListRow, ListViewStyle
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer

SIZE = (720, 520)
ROWS = 100_000
NAMES = ("Ada", "Grace", "Linus", "Guido", "Barbara", "Ken", "Margaret", "Dennis")
COLUMNS = (0, 120, 400)
"""Where each column starts, in pixels from the row's left padding."""


def entries(count: int = ROWS) -> list[tuple[int, str, int]]:
    """(rank, player, score) rows, made up but stable."""
    return [(rank, f"{NAMES[rank % len(NAMES)]} {rank % 97:02d}", 1_000_000 - rank * 7)
            for rank in range(1, count + 1)]


class ScoreRow(ListRow):
    """One row: rank, player and score in columns, in the list's colours for its tone."""

    def __init__(self, owner: ListView, entry: tuple[int, str, int]) -> None:
        super().__init__(owner)
        rank, player, score = entry
        self.cells = (f"#{rank:,}", player, f"{score:,}")

    def draw(self, renderer: Renderer) -> None:
        owner = self._owner()
        if owner is None:
            return
        style = renderer.theme.style_for(owner, ListViewStyle)
        colour = {"selected": style.selected_color,
                  "disabled": style.disabled_color}.get(self.tone, style.color)
        x, y = self.position
        line = style.font.metrics(style.text_size).box_height
        top = y + round((self.size[1] - line) / 2)
        for column, text in zip(COLUMNS, self.cells, strict=True):
            renderer.text(text, (x + style.padding + column, top), font=style.font,
                          size=style.text_size, color=colour)


class Leaderboard(State):
    """A filter field over the list."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.all = entries()
        self.root = VBox(anchor="center", spacing=12, align="stretch")
        self.root.pack(Label(f"Leaderboard: {ROWS:,} rows", size=26))
        self.filter = self.root.pack(TextInput(placeholder="Filter by player",
                                               on_change=self._filter))
        # Empty at first: the rows need the list itself (for its style and tone).
        self.list = self.root.pack(ListView([], row_height=30, size=(600, 360),
                                            make_row=self._row, on_activate=print))
        self.list.items = self.all
        self.list.grab_focus()

    def _row(self, entry: tuple[int, str, int]) -> ScoreRow:
        return ScoreRow(self.list, entry)

    def _filter(self, text: str) -> None:
        wanted = text.strip().lower()
        self.list.items = [entry for entry in self.all if wanted in entry[1].lower()]

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jump", type=int, metavar="N", help="select row N (0-based) at start")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("100,000 rows", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("board", Leaderboard)
        app.stack.push("board")
        if args.jump is not None:
            app.stack.apply_pending_changes()
            board = app.stack.top
            board.list.selected_index = args.jump
            board.list.scroll_to_index(args.jump)
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
