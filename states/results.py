"""The "results" state: the round's score and time; a name for a new high score; what next.

It shows ``context.last_result`` (a `demo.game.objective.RoundResult`, left there by
the Game state). A score that enters the top-10 table first asks for a name
(typed into a `NameField`, a guikit TextInput: Return, a controller's A or
Start saves it, Escape or B skips); then "Play again" starts a new round,
"High Scores" shows the table and "Back to menu" returns to the menu.
"""

from __future__ import annotations

import logging

from guikit import VBox
from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Event,
    KeyPressed,
    KeyReleased,
)
from guikit.i18n import N_, Msg

from . import ids, look
from .base import ColumnScreen
from .common import weak_callback
from .logic import highscores, objective, sound
from .name_field import NameField

DEFAULT_NAME = highscores.DEFAULT_NAME
save_for, table_for = highscores.save_for, highscores.table_for
RoundResult, format_time = objective.RoundResult, objective.format_time

log = logging.getLogger(__name__)

BUTTONS = (N_("Play again"), N_("High Scores"), N_("Back to menu"))
DETAIL_LINES = 3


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

    def _play_again(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_pop()
        self.request_stack_push(ids.GAME)

    def _show_scores(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push(ids.HIGHSCORES)

    def _back_to_menu(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()
        self.request_stack_push(ids.MENU)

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
        if self.rank is not None:
            lines.append(Msg("Saved as {name}: #{rank} in the table",
                             name=self.context.player_name, rank=self.rank + 1))
        elif self.table.entries and not self.entering_name:
            best = self.table.entries[0]
            lines.append(Msg("Best: {score} by {name}", score=best.score, name=best.name))
        return lines[:DETAIL_LINES]

    def fit_parts(self, size: tuple[int, int]) -> None:
        """The name field: room for the longest name, its text smaller in a narrow window."""
        width, height = size
        look.fit_width([self.heading_label, self.score_label, *self.detail_labels,
                        self.prompt_label, self.keys_label],
                       width - 2 * look.edge_margin(height))
        self.field.fit(max(1, width - 2 * look.edge_margin(height)),
                       look.scaled_text(26, height), look.MIN_TEXT_SIZE)
        self.name_box.spacing = look.scaled(10, height)

    def needs_redraw(self) -> bool:
        """While the name is typed its caret blinks; the buttons screen is still."""
        return self.entering_name


def _release_of(event: Event) -> tuple[str, int] | None:
    """("key", key) or ("button", button) for a release, else None."""
    if isinstance(event, KeyReleased):
        return ("key", int(event.key))
    if isinstance(event, ControllerButtonReleased):
        return ("button", int(event.button))
    return None


__all__ = ["BUTTONS", "ResultsState"]
