"""The "highscores" state: the top-10 table, best first, and Back.

Reached from the menu and from the Results screen; Back (or Escape, or a
controller's B) pops it, returning to whichever screen opened it. The row just
added (``context.last_entry``) is drawn in the accent colour. The rows are
Labels in a column for now; a ListView replaces them once the widget set lands.
"""

from __future__ import annotations

from typing import Any

from guikit import Button, Container, Label, State, StateStack
from guikit.actions import DEFAULT_ACTIONS, UIAction
from guikit.events import ControllerButtonPressed, Event, Key, KeyPressed, KeyReleased

from . import look, sound
from .common import weak_callback
from .highscores import TABLE_SIZE, table_for
from .objective import format_time
from .pad_nav import navigate
from .screen_layout import button_column, column_height, readable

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
        back_button: pops the state.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.table = table_for(context)
        last = getattr(context, "last_entry", None)
        self.highlight = next((i for i, e in enumerate(self.table.entries) if e is last), None)
        bold, regular = look.font(context, bold=True), look.font(context)
        self.rows: list[list[Label]] = []
        for index, texts in enumerate(row_texts(self.table)[:TABLE_SIZE]):
            color = look.ACCENT_COLOR if index == self.highlight else look.TITLE_COLOR
            self.rows.append([Label(texts[0], font=regular, color=look.SUBTLE_COLOR),
                              Label(texts[1], font=bold, color=color),
                              Label(texts[2], font=bold, color=color),
                              Label(texts[3], font=regular, color=look.SUBTLE_COLOR)])
        self.container = Container()
        self.back_button = self.container.pack(
            Button("Back", on_click=weak_callback(self._back)))
        self._pressed: set[Key] = set()
        self._laid_out_for: tuple[int, int] | None = None

    def _back(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()

    def handle_event(self, event: Event) -> bool:
        """Escape or B goes back; the Back button takes the rest."""
        if isinstance(event, KeyPressed):
            self._pressed.add(event.key)
            if event.key == Key.ESCAPE and not event.repeat:
                self._back()
                return False
        elif isinstance(event, KeyReleased):
            if event.key not in self._pressed:
                return False  # the release of the key that opened this screen
            self._pressed.discard(event.key)
        elif isinstance(event, ControllerButtonPressed) and \
                DEFAULT_ACTIONS.action_for(event) is UIAction.CANCEL:
            self._back()
            return False
        if not navigate(self.container, event):
            self.container.handle_event(event)
        return False

    def _layout(self, size: tuple[int, int]) -> None:
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        width, height = size
        top = height * 0.20
        back_top = height - column_height(1, height) - readable(40, height, 6)
        # Ten rows between the heading and Back, smaller text on a small window.
        line = min(round(readable(24, height, 8) * 1.45), (back_top - top) / TABLE_SIZE)
        text_size = max(7, min(readable(24, height, 8), round(line / 1.3)))
        table_width = max(1, min(width - 16, readable(640, height, 220)))
        left = (width - table_width) / 2
        # rank, name, score (right-aligned), details (right-aligned), as shares of the width
        for index, (rank, name, score, detail) in enumerate(self.rows):
            y = round(top + index * line)
            for label in (rank, name, score, detail):
                label.text_size = text_size
            rank.position = (round(left), y)
            name.position = (round(left + table_width * 0.08), y)
            score.position = (round(left + table_width * 0.62 - score.size[0]), y)
            detail.position = (round(left + table_width - detail.size[0]), y)
        button_column([self.back_button], size, top=back_top)

    def draw(self, renderer: Any) -> None:
        """Background, heading, the rows (or a note that there are none), Back."""
        size = look.screen_size(self.context)
        self._layout(size)
        width, height = size
        look.draw_background(renderer, width, height)
        look.text_centred(renderer, "High Scores", width / 2, height * 0.05,
                          size=readable(48, height, 14), color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        if not self.rows:
            look.text_centred(renderer, EMPTY_TEXT, width / 2, height * 0.40,
                              size=readable(26, height), color=look.SUBTLE_COLOR,
                              font=look.font(self.context))
        for row in self.rows:
            for label in row:
                label.draw(renderer)
        self.container.draw(renderer)


__all__ = ["EMPTY_TEXT", "HighScoresState", "row_texts"]
