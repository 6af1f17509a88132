"""The "highscores" state: the top-10 table, best first, in a ListView, and Back.

Reached from the menu and from the Results screen; Back (or Escape, or a
controller's B) pops it, returning to whichever screen opened it. The row just
added (``context.last_entry``) is drawn in the accent colour and starts
selected. Each row shows rank, name, score, and orbs and time in columns; the
list scrolls (arrows, D-pad, wheel) when the window is too small for all ten.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any

from guikit import ListView, Spacer, State, StateStack, VBox
from guikit.actions import UIAction, is_press
from guikit.events import Event
from guikit.gui.component import Component
from guikit.gui.list_view import ListViewStyle

from . import look
from .common import weak_callback
from .logic import highscores, objective, sound

TABLE_SIZE, table_for = highscores.TABLE_SIZE, highscores.table_for
format_time = objective.format_time

EMPTY_TEXT = "No scores yet: play a round!"
LIST_SIZE = (620, 0)
"""The list's width at 720 pixels high (its height follows the rows that fit)."""
ROW_HEIGHT = 38
TEXT_SIZE = 22
COLUMNS = (0.03, 0.12, 0.66, 0.97)
"""Where each column sits across a row: rank and name from the left edge there,
score and details ending there (numbers line up on the right)."""
MAX_VISIBLE_ROWS = TABLE_SIZE


def row_texts(table: Any) -> list[tuple[str, str, str, str]]:
    """(rank, name, score, orbs and time) for every row of the table."""
    return [(f"{index + 1}.", entry.name, str(entry.score),
             f"{entry.orbs} orb{'' if entry.orbs == 1 else 's'}  {format_time(entry.seconds)}")
            for index, entry in enumerate(table.entries)]


class ScoreRow(Component):
    """One table row: four texts in columns, coloured by rank, highlight and selection.

    Args:
        owner: gives the ListView the row belongs to (or None): the list makes its
            first rows before it can be named.
        index: the row's index in the table.
        texts: rank, name, score, details.
        highlight: True for the score just added.
        fonts: (regular, bold).
        text_size: the texts' size in pixels.
    """

    def __init__(self, owner: Callable[[], ListView | None], index: int,
                 texts: tuple[str, str, str, str], *, highlight: bool,
                 fonts: tuple[Any, Any], text_size: int) -> None:
        super().__init__()
        self._owner = owner
        self.index = index
        self.texts = texts
        self.highlight = highlight
        self.fonts = fonts
        self.text_size = text_size

    @property
    def is_selectable(self) -> bool:
        """False: the list takes the focus, not its rows."""
        return False

    def _colors(self, renderer: Any) -> tuple[Any, Any]:
        """(main, subtle) text colours: dark on the focused list's selection fill."""
        owner = self._owner()
        if owner is not None and owner.selected_index == self.index and owner.is_selected:
            dark = renderer.theme.style_for(owner, ListViewStyle).selected_color
            return dark, dark
        main = look.ACCENT_COLOR if self.highlight else look.TITLE_COLOR
        return main, look.SUBTLE_COLOR

    def draw(self, renderer: Any) -> None:
        """The four columns, vertically centred in the row."""
        x, y = self._position
        width, height = self._size
        regular, bold = self.fonts
        main, subtle = self._colors(renderer)
        for column, text in enumerate(self.texts):
            font = bold if column in (1, 2) else regular
            color = main if column in (1, 2) else subtle
            text_width, text_height = renderer.measure(text, font, self.text_size)
            left = x + width * COLUMNS[column]
            if column >= 2:
                left -= text_width
            renderer.text(text, (round(left), round(y + (height - text_height) / 2)),
                          font=font, size=self.text_size, color=color)


class HighScoresState(State):
    """Shows the high-score table.

    Attributes:
        list_view: the ListView of rows (rebuilt when the window's height changes).
        screen: the root of the screen's widgets.
        back_button: pops the state.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.table = table_for(context)
        last = getattr(context, "last_entry", None)
        self.highlight = next((i for i, e in enumerate(self.table.entries) if e is last), None)
        self.texts = row_texts(self.table)[:TABLE_SIZE]
        self._fonts = (look.font(context), look.font(context, bold=True))
        self.screen = look.screen_column(context)
        self.heading = self.screen.pack(look.heading(context, "High Scores"))
        self._gaps = [self.screen.pack(Spacer())]
        self._list_box = self.screen.pack(VBox(align="center"))
        self.list_view: ListView | None = None
        self.empty_label = self.screen.pack(
            look.heading(context, EMPTY_TEXT, color=look.SUBTLE_COLOR, bold=False))
        self.empty_label.visible = not self.texts
        self._list_box.visible = bool(self.texts)
        self._gaps.append(self.screen.pack(Spacer()))
        self.container = self.screen.pack(
            look.menu_buttons(context, [("Back", weak_callback(self._back))]))
        self.back_button = self.container.children[0]
        self._list_focused = False
        self._laid_out_for: tuple[int, int] | None = None
        self._layout()

    @property
    def rows(self) -> list[tuple[str, str, str, str]]:
        """The texts of every row (rank, name, score, details), best first."""
        return list(self.texts)

    def _back(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()

    def handle_event(self, event: Event) -> bool:
        """Escape or B goes back; the list and the Back button take the rest."""
        self._layout()
        if self.screen.actions.action_for(event) is UIAction.CANCEL and is_press(event):
            self._back()
            return False
        self.screen.handle_event(event)
        self._follow_focus()
        return False

    def _follow_focus(self) -> None:
        """The selected row's text colour depends on the list's focus: redraw on a change."""
        focused = self.list_view is not None and self.list_view.is_selected
        if focused != self._list_focused:
            self._list_focused = focused
            self._repaint_rows()

    def _repaint_rows(self, _item: Any = None) -> None:
        if self.list_view is not None:
            for row in self.list_view.children:
                row.invalidate()

    def _build_list(self, height: int) -> None:
        """A ListView sized for a window `height` pixels high, keeping the selection."""
        selected = self.list_view.selected_index if self.list_view is not None else None
        focused = self.list_view is not None and self.list_view.is_selected
        if self.list_view is not None:
            self._list_box.remove(self.list_view)
        text_size = look.scaled_text(TEXT_SIZE, height)
        # Sizes follow the text, which stops shrinking at look.MIN_TEXT_SIZE: a tiny
        # window keeps readable rows that do not overlap, and scrolls more of them.
        grow = text_size / TEXT_SIZE
        row_height = max(look.scaled(ROW_HEIGHT, height), round(ROW_HEIGHT * grow))
        room = max(1, (height - look.scaled(300, height)) // row_height)
        rows = max(1, min(len(self.texts), MAX_VISIBLE_ROWS, room))
        width = min(look.screen_size(self.context)[0] - 8,
                    max(look.scaled(LIST_SIZE[0], height), round(LIST_SIZE[0] * grow)))
        view_ref: list[weakref.ref[ListView]] = []

        def make_row(index: int) -> Component:
            return ScoreRow(lambda: view_ref[0]() if view_ref else None, index,
                            self.texts[index], highlight=index == self.highlight, fonts=self._fonts,
                            text_size=text_size)

        view = ListView(range(len(self.texts)), row_height=row_height,
                        size=(width, rows * row_height + 2), make_row=make_row,
                        on_select=self._repaint_rows)
        view_ref.append(weakref.ref(view))
        self.list_view = self._list_box.pack(view)
        start = selected if selected is not None else (self.highlight or 0)
        if self.texts:
            view.selected_index = start
        if focused or (self.highlight is not None and self.texts):
            view.grab_focus()
        else:
            self.back_button.grab_focus()
        self._list_focused = view.is_selected

    def _layout(self) -> None:
        size = look.screen_size(self.context)
        if size == self._laid_out_for:
            return
        height = size[1]
        if self.texts:  # a new size: rows, text and widths all follow it
            self._build_list(height)
        self._laid_out_for = size
        self.heading.text_size = look.scaled_text(48, height)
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


__all__ = ["EMPTY_TEXT", "HighScoresState", "ScoreRow", "row_texts"]
