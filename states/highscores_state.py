"""The "highscores" state: the top-10 table, best first, in a ListView, and Back.

Reached from the menu and from the Results screen; Back (or Escape, or a
controller's B) pops it, returning to whichever screen opened it. The row just
added (``context.last_entry``) is drawn in the accent colour and starts
selected. Each row shows rank, name, score, and orbs and time in columns; the
list scrolls (arrows, D-pad, wheel) when the window is too small for all ten.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from typing import Any

from guikit import ListView, VBox
from guikit.actions import UIAction, is_press
from guikit.events import Event
from guikit.gui.component import Component
from guikit.gui.list_view import ListViewStyle
from guikit.i18n import N_, Msg, ntr

from . import look
from .base import ColumnScreen
from .common import weak_callback
from .logic import highscores, objective, sound

TABLE_SIZE, table_for = highscores.TABLE_SIZE, highscores.table_for
format_time = objective.format_time

EMPTY_TEXT = N_("No scores yet: play a round!")
LIST_SIZE = (620, 0)
"""The list's width at 720 pixels high (its height follows the rows that fit)."""
ROW_HEIGHT = 38
TEXT_SIZE = 22
COLUMN_GAP = 18
"""Design pixels between two columns of a row (the columns are as wide as their
widest text: a sixteen-letter name never runs into its score)."""
BAR_ROOM = 16
"""Design pixels kept at the right of the rows for the list's scroll bar (at least the
bar's own width in the theme)."""
MAX_VISIBLE_ROWS = TABLE_SIZE
NOTES_SHOWN = 60
"""Characters of the selected row's notes shown under the list (the rest as "...")."""


def row_texts(table: Any) -> list[tuple[str, str, str, str]]:
    """(rank, name, score, orbs and time) for every row of the table."""
    return [(f"{index + 1}.", entry.name, str(entry.score),
             ntr("{n} orb  {time}", "{n} orbs  {time}", entry.orbs,
                 time=format_time(entry.seconds)))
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
        columns: where each column sits from the row's left edge, in pixels: rank and
            name start there, score and details end there (numbers line up on the right).
        colors: the demo's colours in the theme drawn.
    """

    def __init__(self, owner: Callable[[], ListView | None], index: int,
                 texts: tuple[str, str, str, str], *, highlight: bool,
                 fonts: tuple[Any, Any], text_size: int,
                 columns: tuple[float, float, float, float],
                 colors: look.DemoStyle | None = None) -> None:
        super().__init__()
        self.columns = columns
        self.colors = colors or look.builtin_colors()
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
        main = self.colors.accent if self.highlight else self.colors.heading
        return main, self.colors.subtle

    def draw(self, renderer: Any) -> None:
        """The four columns, vertically centred in the row."""
        x, y = self._position
        _width, height = self._size
        regular, bold = self.fonts
        main, subtle = self._colors(renderer)
        for column, text in enumerate(self.texts):
            if not text:  # a details column left out where the window has no room
                continue
            font = bold if column in (1, 2) else regular
            color = main if column in (1, 2) else subtle
            text_width, text_height = renderer.measure(text, font, self.text_size)
            left = x + self.columns[column]
            if column >= 2:
                left -= text_width
            renderer.text(text, (round(left), round(y + (height - text_height) / 2)),
                          font=font, size=self.text_size, color=color)


class HighScoresState(ColumnScreen):
    """Shows the high-score table.

    Attributes:
        list_view: the ListView of rows (rebuilt when the window's size or theme changes).
        back_button: pops the state.
    """

    def build(self) -> None:
        """The heading, the list (or a line saying it is empty) and Back."""
        self.table = table_for(self.context)
        last = getattr(self.context, "last_entry", None)
        self.highlight = next((i for i, e in enumerate(self.table.entries) if e is last), None)
        self.texts = row_texts(self.table)[:TABLE_SIZE]
        self._fonts = (look.font(self.context), look.font(self.context, bold=True))
        self.heading = self.add_heading(Msg("High Scores"), 48)
        self.add_gap(24)
        self._list_box = self.root.pack(VBox(align="center"))
        self.list_view: ListView | None = None
        self.empty_label = self.add_heading(Msg(EMPTY_TEXT), 26, color="subtle", bold=False)
        self.empty_label.visible = not self.texts
        self._list_box.visible = bool(self.texts)
        # The selected row's notes (typed on its Results screen), one line of them.
        self.notes_label = self.add_heading("", 20, color="subtle", bold=False)
        self.add_gap(24)
        self.container = self.add_buttons([("Back", weak_callback(self._back))])
        self.back_button = self.buttons["Back"]
        self._list_focused = False

    @property
    def rows(self) -> list[tuple[str, str, str, str]]:
        """The texts of every row (rank, name, score, details), best first."""
        return list(self.texts)

    def _back(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop(look.BACK, look.SLIDE_SECONDS)

    def handle_event(self, event: Event) -> bool:
        """Escape or B goes back; the list and the Back button take the rest."""
        if self.gui.actions.action_for(event) is UIAction.CANCEL and is_press(event):
            self._back()
            return False
        passed_on = super().handle_event(event)
        self._follow_focus()
        return passed_on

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
        self._show_notes()

    def _show_notes(self) -> None:
        index = self.list_view.selected_index if self.list_view is not None else None
        entries = self.table.entries
        notes = entries[index].notes if index is not None and index < len(entries) else ""
        line = " ".join(notes.split())
        if len(line) > NOTES_SHOWN:
            line = line[:NOTES_SHOWN - 1].rstrip() + "\u2026"
        width, height = self.window_size
        room = max(1, width - 2 * look.edge_margin(height))
        label = self.notes_label
        font = label.font or self.theme.label.font
        while len(line) > 1 and font.measure(line, label.text_size)[0] > room:
            line = line[:-2].rstrip() + "\u2026"  # as much as the window holds
        label.text = line

    def _build_list(self, size: tuple[int, int]) -> None:
        """A ListView sized for a window `size` pixels, keeping the selection."""
        window_width, height = size
        selected = self.list_view.selected_index if self.list_view is not None else None
        focused = self.list_view is not None and self.list_view.is_selected
        if self.list_view is not None:
            self._list_box.remove(self.list_view)
        room_width = max(1, window_width - 2 * look.edge_margin(height))
        text_size = look.scaled_text(TEXT_SIZE, height)
        # The widest row (a sixteen-letter name) must fit the window: smaller text first,
        # then (a long language in a tiny window) without the orbs-and-time column.
        texts = self.texts
        while True:
            columns, needed = self._columns(texts, text_size, height)
            if needed <= room_width or text_size <= look.MIN_TEXT_SIZE:
                break
            text_size -= 1
        if needed > room_width:
            texts = [(rank, name, score, "") for rank, name, score, _details in self.texts]
            columns, needed = self._columns(texts, text_size, height)
        # Sizes follow the text, which stops shrinking at look.MIN_TEXT_SIZE: a tiny
        # window keeps readable rows that do not overlap, and scrolls more of them.
        grow = text_size / TEXT_SIZE
        row_height = max(look.scaled(ROW_HEIGHT, height), round(ROW_HEIGHT * grow))
        room = max(1, int(self._list_room(height) // row_height))
        rows = max(1, min(len(self.texts), MAX_VISIBLE_ROWS, room))
        design = max(look.scaled(LIST_SIZE[0], height), round(LIST_SIZE[0] * grow))
        width = min(room_width, max(design, needed))
        spare = max(0.0, width - needed)
        columns = (columns[0], columns[1], columns[2] + spare, columns[3] + spare)
        view_ref: list[weakref.ref[ListView]] = []
        colors = self.colors

        def make_row(index: int) -> Component:
            return ScoreRow(lambda: view_ref[0]() if view_ref else None, index,
                            texts[index], highlight=index == self.highlight, fonts=self._fonts,
                            text_size=text_size, columns=columns, colors=colors)

        frame = 2 * self.theme.style(ListViewStyle).border_width  # all rows in, no bar
        view = ListView(range(len(self.texts)), row_height=row_height,
                        size=(width, rows * row_height + frame), make_row=make_row,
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

    def _list_room(self, height: int) -> float:
        """How tall the list may be: the window less its margins and the column's other
        parts, sized for it already (the notes a line of their text). Estimated in design
        pixels, the room left at a UI scale of 200% was half the real one (the heading
        grows less than the rest), and the table showed one row of ten."""
        root = self.root
        others = [child for child in root.children
                  if child is not self._list_box and child is not self.notes_label
                  and child.visible]
        label = self.notes_label
        font = label.font or self.theme.label.font
        used = sum(child.preferred_size[1] for child in others)
        used += font.metrics(label.text_size).box_height
        used += root.spacing * (len(others) + 1) + root.padding[1] + root.padding[3]
        return height - 2 * look.edge_margin(height) - used

    def _columns(self, texts: Sequence[tuple[str, str, str, str]], text_size: int,
                 height: int) -> tuple[tuple[float, float, float, float], float]:
        """Where the columns go for `texts` in `text_size` px, and the list's width they
        need (a details column of "" takes no room)."""
        regular, bold = self._fonts
        widths = [max(((bold if column in (1, 2) else regular).measure(row[column], text_size)[0]
                       for row in texts), default=0.0)
                  for column in range(4)]
        gap = max(look.scaled(COLUMN_GAP, height), text_size * 0.8)
        pad = text_size * 0.6
        rank, name, score, details = widths
        name_left = pad + rank + gap
        score_right = name_left + name + gap + score
        details_right = score_right + (gap + details if details else 0.0)
        needed = details_right + pad + max(look.scaled(BAR_ROOM, height), self._bar_room())
        return (pad, name_left, score_right, details_right), needed

    def _bar_room(self) -> float:
        """The width a list's scroll bar takes in the theme (with its margins and frame)."""
        from guikit.gui.scrollbar import bar_style, reserved_width

        border = self.theme.style(ListViewStyle).border_width
        return reserved_width(bar_style(self.theme)) + 2 * border

    def fit_parts(self, size: tuple[int, int]) -> None:
        """A new size or theme: the rows, their text, widths and colours all follow it."""
        self.texts = row_texts(self.table)[:TABLE_SIZE]  # in the language of now
        if self.texts:
            self._build_list(size)
        self._show_notes()


__all__ = ["EMPTY_TEXT", "HighScoresState", "ScoreRow", "row_texts"]
