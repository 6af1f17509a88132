"""The "results" state: the round's score and time; a name for a new high score; what next.

It shows ``context.last_result`` (a `states.objective.RoundResult`, left there by
the Game state). A score that enters the top-10 table first asks for a name
(typed into a `NameField`; Return or a controller's A saves it, Escape or B
skips); then "Play again" starts a new round, "High Scores" shows the table and
"Back to menu" returns to the menu.
"""

from __future__ import annotations

import logging
from typing import Any

from guikit import Button, Container, State, StateStack
from guikit.actions import DEFAULT_ACTIONS, UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    Event,
    Key,
    KeyPressed,
    KeyReleased,
    TextInput,
)

from . import look, sound
from .common import weak_callback
from .highscores import DEFAULT_NAME, save_for, table_for
from .name_field import NameField
from .objective import RoundResult, format_time
from .pad_nav import navigate
from .screen_layout import button_column, column_height, readable

log = logging.getLogger(__name__)

BUTTONS = ("Play again", "High Scores", "Back to menu")
SUBMIT_KEYS = (Key.RETURN, Key.KP_ENTER)
CARET_BLINK = 0.5


class ResultsState(State):
    """The end of a round.

    Attributes:
        result: the round shown.
        entering_name: True while the new high score waits for its name.
        rank: the row the score went into (0 is the top), or None.
        field: the name entry.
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
        self.field = NameField(getattr(context, "player_name", DEFAULT_NAME),
                               font=look.font(context, bold=True))
        self.container = Container()
        callbacks = (self._play_again, self._show_scores, self._back_to_menu)
        self.buttons = {
            text: self.container.pack(Button(text, on_click=weak_callback(callback)))
            for text, callback in zip(BUTTONS, callbacks, strict=True)
        }
        self._pressed: set[Key] = set()
        self._time = 0.0
        self._laid_out_for: tuple[int, int] | None = None
        sound.play(context, "results")

    # -- what the buttons do --------------------------------------------------------------------

    def _play_again(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_pop()
        self.request_stack_push("game")

    def _show_scores(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push("highscores")

    def _back_to_menu(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()
        self.request_stack_push("menu")

    def submit_name(self) -> None:
        """Put the score into the table under the typed name and save it."""
        name = self.field.name
        self.rank = self.table.add(name, self.result.score, self.result.seconds,
                                   self.result.collected)
        self.context.player_name = name
        self.context.last_entry = self.table.entries[self.rank] if self.rank is not None else None
        save_for(self.context)
        self.entering_name = False
        sound.play(self.context, "accept")

    def skip_name(self) -> None:
        """Leave the score out of the table."""
        self.entering_name = False
        sound.play(self.context, "back")

    # -- events ---------------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """The name entry while it is open, then the buttons; the states below see nothing."""
        if self.entering_name:
            self._name_event(event)
            return False
        if isinstance(event, KeyPressed):
            self._pressed.add(event.key)
        elif isinstance(event, KeyReleased):
            # A key held in the game when it ended: its release must not move the selection.
            if event.key not in self._pressed:
                return False
            self._pressed.discard(event.key)
        before = self.container.selected_index
        if not navigate(self.container, event):
            self.container.handle_event(event)
        if self.container.selected_index != before:
            sound.play(self.context, "move")
        return False

    def _name_event(self, event: Event) -> None:
        if isinstance(event, TextInput) or (isinstance(event, KeyPressed)
                                            and event.key == Key.BACKSPACE):
            self.field.handle_event(event)
        elif isinstance(event, KeyPressed) and not event.repeat:
            if event.key in SUBMIT_KEYS:
                self.submit_name()
            elif event.key == Key.ESCAPE:
                self.skip_name()
        elif isinstance(event, ControllerButtonPressed) and is_press(event) and not event.repeat:
            action = DEFAULT_ACTIONS.action_for(event)
            if action is UIAction.ACCEPT or event.button == ControllerButton.START:
                self.submit_name()
            elif action is UIAction.CANCEL:
                self.skip_name()

    def update(self, dt: float) -> bool:
        """Blink the caret."""
        self._time += dt
        return True

    # -- drawing --------------------------------------------------------------------------------

    @property
    def heading(self) -> str:
        """"All orbs collected!" or "Time's up!"."""
        return "All orbs collected!" if self.result.cleared else "Time's up!"

    def detail_lines(self) -> list[str]:
        """The lines under the score."""
        result = self.result
        lines = [f"Orbs {result.collected} / {result.total}    Time {format_time(result.seconds)}"]
        if result.bonus:
            lines.append(f"Time bonus +{result.bonus}")
        if self.rank is not None:
            lines.append(f"Saved as {self.context.player_name}: #{self.rank + 1} in the table")
        elif self.table.entries and not self.entering_name:
            best = self.table.entries[0]
            lines.append(f"Best: {best.score} by {best.name}")
        return lines

    def _layout(self, size: tuple[int, int]) -> None:
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        width, height = size
        column = column_height(len(self.buttons), height)
        button_column(self.buttons.values(), size,
                      top=min(height * 0.58, height - column - readable(24, height, 6)))
        field_width = max(1, min(width - 16, readable(360, height, 140)))
        self.field.layout(width / 2, height * 0.64, field_width, readable(26, height, 11))

    def draw(self, renderer: Any) -> None:
        """Background, heading, score, details, and the name entry or the buttons."""
        size = look.screen_size(self.context)
        self._layout(size)
        width, height = size
        look.draw_background(renderer, width, height)
        bold, regular = look.font(self.context, bold=True), look.font(self.context)
        centre = width / 2
        look.text_centred(renderer, self.heading, centre, height * 0.08,
                          size=readable(48, height, 14), color=look.TITLE_COLOR, font=bold)
        look.text_centred(renderer, f"Score {self.result.score}", centre, height * 0.20,
                          size=readable(64, height, 18), color=look.ACCENT_COLOR, font=bold)
        line_gap = readable(32, height, 10)
        for index, line in enumerate(self.detail_lines()):
            look.text_centred(renderer, line, centre, height * 0.36 + index * line_gap,
                              size=readable(24, height), color=look.SUBTLE_COLOR, font=regular)
        if self.entering_name:
            look.text_centred(renderer, "New high score! Type your name:", centre,
                              height * 0.64 - readable(40, height, 12),
                              size=readable(26, height, 10), color=look.TITLE_COLOR, font=bold)
            self.field.draw(renderer, caret_on=int(self._time / CARET_BLINK) % 2 == 0)
            look.text_centred(renderer, "Return saves   Escape skips", centre,
                              self.field.rect[1] + self.field.rect[3] + readable(16, height, 4),
                              size=readable(20, height), color=look.SUBTLE_COLOR, font=regular)
        else:
            self.container.draw(renderer)


__all__ = ["BUTTONS", "ResultsState"]
