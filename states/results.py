"""The "results" state: the round's score and time; a name for a new high score; what next.

It shows ``context.last_result`` (a `demo.game.objective.RoundResult`, left there by
the Game state). A score that enters the top-10 table first asks for a name
(typed into a `NameField`, a guikit TextInput: Return, a controller's A or
Start saves it, Escape or B skips); then a notes field (a guikit TextArea) takes
the player's notes on the round, kept with its row of the table, and "Play again"
starts a new round, "High Scores" shows the table and "Back to menu" returns to
the menu (each saves the notes first).
"""

from __future__ import annotations

import logging

from guikit import TextArea, VBox
from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Event,
    KeyPressed,
    KeyReleased,
)
from guikit.i18n import N_, Msg, tr

from . import ids, look
from .base import ColumnScreen
from .common import weak_callback
from .logic import highscores, objective, sound
from .name_field import NameField

DEFAULT_NAME, NOTES_LENGTH = highscores.DEFAULT_NAME, highscores.NOTES_LENGTH
save_for, table_for = highscores.save_for, highscores.table_for
RoundResult, format_time = objective.RoundResult, objective.format_time

log = logging.getLogger(__name__)

BUTTONS = (N_("Play again"), N_("High Scores"), N_("Back to menu"))
DETAIL_LINES = 4  # the perks' line too
NOTES_PLACEHOLDER = N_("Notes on this round")
NOTES_SIZE = (560, 84)
"""The notes field's size at 720 pixels high (three lines of text)."""


class ResultsState(ColumnScreen):
    """The end of a round: a centred column of labels, the name entry or the buttons.

    Attributes:
        result: the round shown.
        entering_name: True while the new high score waits for its name.
        rank: the row the score went into (0 is the top), or None.
        field: the name entry.
        container: the column of buttons.
        buttons: "Play again", "High Scores" and "Back to menu".
    """

    def build(self) -> None:
        """The heading, the score and its details, then the name entry and the buttons."""
        context = self.context
        self.result: RoundResult = getattr(context, "last_result", None) or \
            RoundResult(0, 0.0, 0, 0, False)
        self.table = table_for(context)
        self.entering_name = self.table.qualifies(self.result.score)
        self.rank: int | None = None
        self.heading_label = self.add_heading(self.heading_message, 48)
        self.add_gap(28)
        self.score_label = self.add_heading(Msg("Score {score}", score=self.result.score), 64,
                                            color="accent")
        self.detail_labels = [self.add_heading("", 24, color="subtle", bold=False)
                              for _ in range(DETAIL_LINES)]
        self._notes_gap = self.add_gap(14)
        self.notes = self.root.pack(TextArea(placeholder=NOTES_PLACEHOLDER,
                                             max_length=NOTES_LENGTH,
                                             on_change=self._notes_changed))  # held weakly
        self._notes_unsaved = False
        self._notes_fit = True
        self.add_gap(28)
        self.name_box = self.root.pack(VBox(align="center"))
        self.prompt_label = self.add_heading(Msg("New high score! Type your name:"), 26,
                                             into=self.name_box)
        self.field = self.name_box.pack(NameField(getattr(context, "player_name", DEFAULT_NAME),
                                                  font=look.font(context, bold=True),
                                                  on_submit=self._submitted))  # held weakly
        self.keys_label = self.add_heading(Msg("Return saves   Escape skips"), 20,
                                           color="subtle", bold=False, into=self.name_box)
        callbacks = (self._play_again, self._show_scores, self._back_to_menu)
        self.container = self.add_buttons(
            ((text, weak_callback(callback)) for text, callback in zip(BUTTONS, callbacks,
                                                                      strict=True)),
            spacing=12)
        self._held: set[tuple[str, int]] = set()
        self._show_phase(relayout=False)
        sound.play(context, "results")

    # -- what the buttons do --------------------------------------------------------------------

    def _notes_changed(self, notes: TextArea) -> None:
        entry = getattr(self.context, "last_entry", None)
        if entry is None or self.rank is None:
            return
        try:
            self.context.last_entry = self.table.set_notes(entry, notes.text)
        except ValueError:
            return  # the row left the table (another instance's better scores)
        self._notes_unsaved = True

    def save_notes(self) -> None:
        """Keep the notes typed for this round's row in the saved table."""
        if self._notes_unsaved:
            self._notes_unsaved = False
            save_for(self.context)

    def _play_again(self) -> None:
        self.save_notes()
        sound.play(self.context, "accept")
        self.request_stack_pop()
        self.request_stack_push(ids.GAME, "fade", look.FADE_SECONDS)

    def _show_scores(self) -> None:
        self.save_notes()
        sound.play(self.context, "accept")
        self.request_stack_push(ids.HIGHSCORES, look.FORWARD, look.SLIDE_SECONDS)

    def _back_to_menu(self) -> None:
        self.save_notes()
        sound.play(self.context, "back")
        self.request_stack_pop()
        self.request_stack_push(ids.MENU, "fade", look.FADE_SECONDS)

    def _submitted(self, _text: str) -> None:
        if self.entering_name:
            self.submit_name()

    def submit_name(self) -> None:
        """Put the score into the table under the typed name and save it."""
        name = self.field.name
        self.rank = self.table.add(name, self.result.score, self.result.seconds,
                                   self.result.collected)
        self.context.player_name = name
        self.context.last_entry = self.table.entries[self.rank] if self.rank is not None else None
        save_for(self.context)
        self.entering_name = False
        self._show_phase()
        sound.play(self.context, "accept")

    def skip_name(self) -> None:
        """Leave the score out of the table."""
        self.entering_name = False
        self._show_phase()
        sound.play(self.context, "back")

    def _show_phase(self, *, relayout: bool = True) -> None:
        """The name entry while it is asked for, else the buttons; the details as they are."""
        self.name_box.visible = self.entering_name
        self.container.visible = not self.entering_name
        self._show_notes()
        if self.entering_name:
            self.field.grab_focus()  # typing goes to it (and starts the platform's text input)
        else:
            self.buttons["Play again"].grab_focus()
        lines = self.detail_messages()
        for index, label in enumerate(self.detail_labels):
            label.text = lines[index] if index < len(lines) else ""
            label.visible = index < len(lines)
        if relayout:
            self.relayout()  # size what was hidden, now it shows

    # -- events ---------------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """The name entry while it is open, then the buttons; the states below see nothing."""
        if self.entering_name:
            self._note_held(event)
            return self._name_event(event)
        if _release_of(event) in self._held:
            # The Return (or A) that saved the name: its release must not also press
            # the button that now has the focus.
            self._held.discard(_release_of(event))
            return False
        before = self.container.selected
        passed_on = super().handle_event(event)
        if self.container.selected is not before:
            sound.play(self.context, "move")
        return passed_on

    def _note_held(self, event: Event) -> None:
        if isinstance(event, KeyPressed):
            self._held.add(("key", int(event.key)))
        elif isinstance(event, ControllerButtonPressed):
            self._held.add(("button", int(event.button)))
        elif _release_of(event) is not None:
            self._held.discard(_release_of(event))

    def _name_event(self, event: Event) -> bool:
        """The field types, edits and submits (Return, A); Escape or B skips; Start saves."""
        if self.gui.actions.action_for(event) is UIAction.CANCEL:
            if is_press(event):
                self.skip_name()
            return False
        if isinstance(event, ControllerButtonPressed) and event.button == ControllerButton.START \
                and not event.repeat:
            self.submit_name()
            return False
        return super().handle_event(event)

    # -- drawing --------------------------------------------------------------------------------

    @property
    def heading(self) -> str:
        """"All orbs collected!" or "Time's up!", in the current language."""
        return str(self.heading_message)

    @property
    def heading_message(self) -> Msg:
        """The heading as a message (its label follows a language change)."""
        return Msg("All orbs collected!") if self.result.cleared else Msg("Time's up!")

    def detail_lines(self) -> list[str]:
        """The lines under the score, in the current language."""
        return [str(line) for line in self.detail_messages()]

    def detail_messages(self) -> list[Msg]:
        """The lines under the score, as messages (their labels follow a language change)."""
        result = self.result
        lines = [Msg("Orbs {taken} / {total}    Time {time}", taken=result.collected,
                     total=result.total, time=format_time(result.seconds))]
        if result.bonus:
            lines.append(Msg("Time bonus +{bonus}", bonus=result.bonus))
        perks = getattr(result, "perks", ())
        if perks:
            lines.append(Msg("Perks: {perks}", perks=", ".join(tr(name) for name in perks)))
        if self.rank is not None:
            lines.append(Msg("Saved as {name}: #{rank} in the table",
                             name=self.context.player_name, rank=self.rank + 1))
        elif self.table.entries and not self.entering_name:
            best = self.table.entries[0]
            lines.append(Msg("Best: {score} by {name}", score=best.score, name=best.name))
        return lines[:DETAIL_LINES]

    def _show_notes(self) -> None:
        """Notes go with a row of the table: once the score is saved under a name (and
        when the window has room for them)."""
        self.notes.visible = (not self.entering_name and self.rank is not None
                              and self._notes_fit)
        self._notes_gap.visible = self.notes.visible

    def layout_for(self, size: tuple[int, int]) -> None:
        """The column; in a window too short for the notes too, the buttons come first."""
        self._notes_fit = True
        super().layout_for(size)
        room = size[1] - 2 * look.edge_margin(size[1])
        if self.notes.visible and self.root.size[1] > room:
            self._notes_fit = False
            super().layout_for(size)

    def fit_parts(self, size: tuple[int, int]) -> None:
        """The name field: room for the longest name, its text smaller in a narrow window;
        the notes field as wide as the design or the window allows."""
        width, height = size
        self._show_notes()
        self.notes.text_size = look.scaled_text(20, height)
        # At least two lines of text and the field's padding, however short the window.
        self.notes.size = (min(look.scaled(NOTES_SIZE[0], height),
                               max(1, width - 2 * look.edge_margin(height))),
                           max(look.scaled(NOTES_SIZE[1], height),
                               2.6 * look.scaled_text(20, height) + 20))
        look.fit_width([self.heading_label, self.score_label, *self.detail_labels,
                        self.prompt_label, self.keys_label],
                       width - 2 * look.edge_margin(height))
        self.field.fit(max(1, width - 2 * look.edge_margin(height)),
                       look.scaled_text(26, height), look.MIN_TEXT_SIZE)
        self.name_box.spacing = look.scaled(10, height)

    def needs_redraw(self) -> bool:
        """While the name or the notes are typed the caret blinks; else the screen is still."""
        return self.entering_name or self.notes.has_focus

    def on_destroy(self) -> None:
        """Notes typed and the screen left another way (the window closed): kept too."""
        self.save_notes()


def _release_of(event: Event) -> tuple[str, int] | None:
    """("key", key) or ("button", button) for a release, else None."""
    if isinstance(event, KeyReleased):
        return ("key", int(event.key))
    if isinstance(event, ControllerButtonReleased):
        return ("button", int(event.button))
    return None


__all__ = ["BUTTONS", "ResultsState"]
