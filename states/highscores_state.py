"""The "highscores" state: the top-10 table, best first, and Back.

Reached from the menu and from the Results screen; Back (or Escape, or a
controller's B) pops it, returning to whichever screen opened it. The row just
added (``context.last_entry``) is drawn in the accent colour. The rows are a
Grid of Labels (rank, name, score, orbs and time) in a centred column; a
ListView replaces them once the widget set lands.
"""

from __future__ import annotations

from typing import Any

from guikit import Grid, Label, Spacer, State, StateStack
from guikit.actions import UIAction, is_press
from guikit.events import Event

from . import look, sound
from .common import weak_callback
from .highscores import TABLE_SIZE, table_for
from .objective import format_time

EMPTY_TEXT = "No scores yet: play a round!"


def row_texts(table: Any) -> list[tuple[str, str, str, str]]:
    """(rank, name, score, orbs and time) for every row of the table."""
    return [(f"{index + 1}.", entry.name, str(entry.score),
             f"{entry.orbs} orb{'' if entry.orbs == 1 else 's'}  {format_time(entry.seconds)}")
            for index, entry in enumerate(table.entries)]


class HighScoresState(State):
    """Shows the high-score table.

    Attributes:
        rows: one list of four Labels (rank, name, score, details) per table row.
        screen: the root of the screen's widgets.
        back_button: pops the state.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.table = table_for(context)
        last = getattr(context, "last_entry", None)
        self.highlight = next((i for i, e in enumerate(self.table.entries) if e is last), None)
        bold, regular = look.font(context, bold=True), look.font(context)
        self.screen = look.screen_column(context)
        self.heading = self.screen.pack(look.heading(context, "High Scores"))
        self._gaps = [self.screen.pack(Spacer())]
        # A Grid's gaps are fixed when it is made: sized for the window it opens in.
        height = look.screen_size(context)[1]
        self.grid = self.screen.pack(Grid(columns=4, spacing=(look.scaled(28, height),
                                                              look.scaled(4, height))))
        self.rows: list[list[Label]] = []
        for index, texts in enumerate(row_texts(self.table)[:TABLE_SIZE]):
            color = look.ACCENT_COLOR if index == self.highlight else look.TITLE_COLOR
            row = [Label(texts[0], font=regular, color=look.SUBTLE_COLOR),
                   Label(texts[1], font=bold, color=color),
                   Label(texts[2], font=bold, color=color),
                   Label(texts[3], font=regular, color=look.SUBTLE_COLOR)]
            for column, label in enumerate(row):
                # Rank and name read from the left, the numbers line up on the right.
                self.grid.pack(label, align="start" if column < 2 else "end")
            self.rows.append(row)
        self.empty_label = self.screen.pack(
            look.heading(context, EMPTY_TEXT, color=look.SUBTLE_COLOR, bold=False))
        self.empty_label.visible = not self.rows
        self.grid.visible = bool(self.rows)
        self._gaps.append(self.screen.pack(Spacer()))
        self.container = self.screen.pack(
            look.menu_buttons(context, [("Back", weak_callback(self._back))]))
        self.back_button = self.container.children[0]
        self._laid_out_for: tuple[int, int] | None = None
        self._layout()

    def _back(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()

    def handle_event(self, event: Event) -> bool:
        """Escape or B goes back; the Back button takes the rest."""
        self._layout()
        if self.screen.actions.action_for(event) is UIAction.CANCEL and is_press(event):
            self._back()
            return False
        self.screen.handle_event(event)
        return False

    def _layout(self) -> None:
        size = look.screen_size(self.context)
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        height = size[1]
        self.heading.text_size = look.scaled_text(48, height)
        text_size = look.scaled_text(24, height)
        for row in self.rows:
            for label in row:
                label.text_size = text_size
        self.empty_label.text_size = look.scaled_text(26, height)
        for gap in self._gaps:
            gap.size = (0, look.scaled(24, height))
        look.fit_menu_buttons(self.container, height)
        self.screen.window_size = size
        self.screen.layout()

    def draw(self, renderer: Any) -> None:
        """Background and the column."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        self.screen.draw(renderer)


__all__ = ["EMPTY_TEXT", "HighScoresState", "row_texts"]
