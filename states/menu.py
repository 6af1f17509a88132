"""The "menu" state: Play, High Scores, Settings, How to Play and Exit, by keyboard, gamepad
and mouse.

Exit asks first, in a Dialog ("Quit the game?", Quit / Cancel): a stray Return
on the last button must not close the game.
"""

from __future__ import annotations

from guikit.events import Event
from guikit.i18n import N_, Msg

from . import ids, look
from .base import ColumnScreen
from .logic import sound

MENU_ITEMS = (N_("Play"), N_("High Scores"), N_("Settings"), N_("How to Play"), N_("Exit"))
QUIT_TITLE = N_("Quit the game?")
QUIT_TEXT = N_("Your settings and high scores are saved.")
QUIT_YES, QUIT_NO = N_("Quit"), N_("Cancel")


class MenuState(ColumnScreen):
    """The main menu: a heading over a column of buttons, centred in the window.

    Play pops the menu and pushes "loadout" (whose Start begins the round, with "intro"
    before the first round of a session); High Scores pushes "highscores";
    Settings pushes "settings"; How to Play pushes "howtoplay"; Exit opens the quit
    Dialog, whose Quit pops the menu (the stack empties, so the application closes)
    and whose Cancel (or Escape, or a controller's B) returns to the menu with Exit
    still selected.

    Attributes:
        container: the column of buttons.
        buttons: caption -> button.
        dialog: the quit Dialog once asked (`dialog_open` while it asks).
    """

    offset = 20

    def build(self) -> None:
        """The heading, a gap and the four buttons."""
        self.heading = self.add_heading(Msg("Main Menu"), 56)
        self.add_gap(60)
        callbacks = (self._on_play, self._on_highscores, self._on_settings, self._on_howto,
                     self._on_exit)
        self.container = self.add_buttons(zip(MENU_ITEMS, callbacks, strict=True))

    def _on_play(self) -> None:
        self.request_stack_pop()
        self.request_stack_push(ids.LOADOUT, look.FORWARD, look.SLIDE_SECONDS)

    def _on_highscores(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push(ids.HIGHSCORES, look.FORWARD, look.SLIDE_SECONDS)

    def _on_settings(self) -> None:
        self.request_stack_push(ids.SETTINGS, look.FORWARD, look.SLIDE_SECONDS)

    def _on_howto(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push(ids.HOWTOPLAY)

    def _on_exit(self) -> None:
        sound.play(self.context, "accept")
        self.open_dialog(look.question(QUIT_TITLE, QUIT_TEXT, (QUIT_YES, QUIT_NO),
                                       on_choice=self._answered), focus=Msg(QUIT_NO))

    def _answered(self, choice: str) -> None:
        if choice == QUIT_YES:
            self.request_stack_pop()
        else:
            sound.play(self.context, "back")
            self.buttons["Exit"].grab_focus()

    def handle_event(self, event: Event) -> bool:
        """The buttons (or the open dialog) take the event; a move between them clicks."""
        before = self.container.selected
        passed_on = super().handle_event(event)
        if self.container.selected is not before and not self.dialog_open:
            sound.play(self.context, "move")
        return passed_on


__all__ = ["MENU_ITEMS", "QUIT_NO", "QUIT_TEXT", "QUIT_TITLE", "QUIT_YES", "MenuState"]
