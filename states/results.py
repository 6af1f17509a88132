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
from typing import Any

from guikit import Spacer, State, StateStack, TextArea, VBox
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

from . import look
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


class ResultsState(State):
    """The end of a round: a centred column of labels, the name entry or the buttons.

    Attributes:
        result: the round shown.
        entering_name: True while the new high score waits for its name.
        rank: the row the score went into (0 is the top), or None.
        field: the name entry.
        screen: the root of the screen's widgets.
        container: the column of buttons.
        buttons: "Play again", "High Scores" and "Back to menu".
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.result: RoundResult = getattr(context, "last_result", None) or \
            RoundResult(0, 0.0, 0, 0, False)
        self.table = table_for(context)
        self.entering_name = self.table.qualifies(self.result.score)
        self.rank: int | None = None
        self.screen = look.screen_column(context)
        self.heading_label = self.screen.pack(look.heading(context, self.heading_message))
        self._gaps = [self.screen.pack(Spacer())]
        self.score_label = self.screen.pack(
            look.heading(context, Msg("Score {score}", score=self.result.score),
                         color="accent"))
        self.detail_labels = [
            self.screen.pack(look.heading(context, "", color="subtle", bold=False))
            for _ in range(DETAIL_LINES)]
        self._notes_gap = self.screen.pack(Spacer())
        self._gaps.append(self._notes_gap)
        self.notes = self.screen.pack(TextArea(placeholder=NOTES_PLACEHOLDER,
                                               max_length=NOTES_LENGTH,
                                               on_change=self._notes_changed))  # held weakly
        self._notes_unsaved = False
        self._gaps.append(self.screen.pack(Spacer()))
        self.name_box = self.screen.pack(VBox(align="center"))
        self.prompt_label = self.name_box.pack(
            look.heading(context, Msg("New high score! Type your name:")))
        self.field = self.name_box.pack(NameField(getattr(context, "player_name", DEFAULT_NAME),
                                                  font=look.font(context, bold=True),
                                                  on_submit=self._submitted))  # held weakly
        self.keys_label = self.name_box.pack(
            look.heading(context, Msg("Return saves   Escape skips"), color="subtle",
                         bold=False))
        callbacks = (self._play_again, self._show_scores, self._back_to_menu)
        self.container = self.screen.pack(look.menu_buttons(
            context, ((text, weak_callback(callback))
                      for text, callback in zip(BUTTONS, callbacks, strict=True))))
        # Keyed by the English caption (the msgid), which no language change alters.
        self.buttons = dict(zip(BUTTONS, self.container.children, strict=True))
        self._held: set[tuple[str, int]] = set()
        self._laid_out_for: Any = None
        self._show_phase()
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
        self.request_stack_push("game", "fade", look.FADE_SECONDS)

    def _show_scores(self) -> None:
        self.save_notes()
        sound.play(self.context, "accept")
        self.request_stack_push("highscores", look.FORWARD, look.SLIDE_SECONDS)

    def _back_to_menu(self) -> None:
        self.save_notes()
        sound.play(self.context, "back")
        self.request_stack_pop()
        self.request_stack_push("menu", "fade", look.FADE_SECONDS)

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

    def _show_phase(self) -> None:
        """The name entry while it is asked for, else the buttons; the details as they are."""
        self.name_box.visible = self.entering_name
        self.container.visible = not self.entering_name
        # Notes go with a row of the table: once the score is saved under a name.
        self.notes.visible = not self.entering_name and self.rank is not None
        self._notes_gap.visible = self.notes.visible
        if self.entering_name:
            self.field.grab_focus()  # typing goes to it (and starts the platform's text input)
        else:
            self.buttons["Play again"].grab_focus()
        lines = self.detail_messages()
        for index, label in enumerate(self.detail_labels):
            label.text = lines[index] if index < len(lines) else ""
            label.visible = index < len(lines)
        self._laid_out_for = None  # size what was hidden, now it shows

    # -- events ---------------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """The name entry while it is open, then the buttons; the states below see nothing."""
        self._layout()
        if self.entering_name:
            self._note_held(event)
            self._name_event(event)
            return False
        if _release_of(event) in self._held:
            # The Return (or A) that saved the name: its release must not also press
            # the button that now has the focus.
            self._held.discard(_release_of(event))
            return False
        before = self.container.selected
        self.screen.handle_event(event)
        if self.container.selected is not before:
            sound.play(self.context, "move")
        return False

    def _note_held(self, event: Event) -> None:
        if isinstance(event, KeyPressed):
            self._held.add(("key", int(event.key)))
        elif isinstance(event, ControllerButtonPressed):
            self._held.add(("button", int(event.button)))
        elif _release_of(event) is not None:
            self._held.discard(_release_of(event))

    def _name_event(self, event: Event) -> None:
        """The field types, edits and submits (Return, A); Escape or B skips; Start saves."""
        if self.screen.actions.action_for(event) is UIAction.CANCEL:
            if is_press(event):
                self.skip_name()
            return
        if isinstance(event, ControllerButtonPressed) and event.button == ControllerButton.START \
                and not event.repeat:
            self.submit_name()
            return
        self.screen.handle_event(event)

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

    def _layout(self) -> None:
        key = look.layout_key(self.context)
        if key == self._laid_out_for:
            return
        self._laid_out_for = key
        width, height = size = key[0]
        look.paint(self.context, self.screen)
        self.heading_label.text_size = look.scaled_text(48, height)
        self.score_label.text_size = look.scaled_text(64, height)
        for label in self.detail_labels:
            label.text_size = look.scaled_text(24, height)
        # Shown again in a window tall enough (a short one hid them below).
        self.notes.visible = self._notes_gap.visible = \
            not self.entering_name and self.rank is not None
        self.notes.text_size = look.scaled_text(20, height)
        # At least two lines of text and the field's padding, however short the window.
        self.notes.size = (min(look.scaled(NOTES_SIZE[0], height),
                               max(1, width - 2 * look.edge_margin(height))),
                           max(look.scaled(NOTES_SIZE[1], height),
                               2.6 * look.scaled_text(20, height) + 20))
        self.prompt_label.text_size = look.scaled_text(26, height)
        self.keys_label.text_size = look.scaled_text(20, height)
        look.fit_width([self.heading_label, self.score_label, *self.detail_labels,
                        self.prompt_label, self.keys_label],
                       width - 2 * look.edge_margin(height))
        self.field.fit(max(1, width - 2 * look.edge_margin(height)),
                       look.scaled_text(26, height), look.MIN_TEXT_SIZE)
        self.name_box.spacing = look.scaled(10, height)
        for gap in self._gaps:
            gap.size = (0, look.scaled(28 if gap is not self._notes_gap else 14, height))
        look.fit_menu_buttons(self.container, height, look.theme(self.context))
        self.container.spacing = look.scaled(12, height)
        look.fit_column(self.screen, size, gaps=self._gaps, boxes=[self.container])
        room = height - 2 * look.edge_margin(height)
        if self.notes.visible and self.screen.size[1] > room:
            # A window too short for them: the buttons come first.
            self.notes.visible = self._notes_gap.visible = False
            look.fit_column(self.screen, size, gaps=self._gaps, boxes=[self.container])

    def draw(self, renderer: Any) -> None:
        """Background and the column."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        self.screen.draw(renderer)

    def needs_redraw(self) -> bool:
        """While the name or the notes are typed the caret blinks; else the screen is still."""
        return self.entering_name or self.notes.has_focus

    def on_destroy(self) -> None:
        """Notes typed and the screen left another way (the window closed): kept too."""
        self.save_notes()

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.screen]


def _release_of(event: Event) -> tuple[str, int] | None:
    """("key", key) or ("button", button) for a release, else None."""
    if isinstance(event, KeyReleased):
        return ("key", int(event.key))
    if isinstance(event, ControllerButtonReleased):
        return ("button", int(event.button))
    return None


__all__ = ["BUTTONS", "ResultsState"]
