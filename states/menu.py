"""The "menu" state: Play, High Scores, Settings, How to Play and Exit, by keyboard, gamepad
and mouse.

Exit asks first, in a Dialog ("Quit the game?", Quit / Cancel): a stray Return
on the last button must not close the game.
"""

from __future__ import annotations

from typing import Any

from guikit import Dialog, Spacer, State, StateStack
from guikit.events import Event
from guikit.i18n import N_, Msg

from . import look, ui_scale
from .logic import sound

MENU_ITEMS = (N_("Play"), N_("High Scores"), N_("Settings"), N_("How to Play"),
              N_("Exit"))
QUIT_TITLE = N_("Quit the game?")
QUIT_TEXT = N_("Your settings and high scores are saved.")
QUIT_YES, QUIT_NO = N_("Quit"), N_("Cancel")


class MenuState(State):
    """The main menu: a heading over a column of buttons, centred in the window.

    Play pops the menu and pushes "loadout" (whose Start begins the round, with "intro"
    before the first round of a session); High Scores pushes "highscores";
    Settings pushes "settings"; How to Play pushes "howtoplay"; Exit opens the quit
    Dialog, whose Quit pops the menu (the stack empties, so the application closes)
    and whose Cancel (or Escape, or a controller's B) returns to the menu with Exit
    still selected.

    Attributes:
        screen: the root of the screen's widgets (events go to it).
        container: the column of buttons.
        buttons: caption -> button.
        dialog: the open quit Dialog, or None.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        callbacks = (self._on_play, self._on_highscores, self._on_settings, self._on_howto,
                     self._on_exit)
        self.screen = look.screen_column(context, offset=20)
        self.heading = self.screen.pack(look.heading(context, Msg("Main Menu")))
        self._gap = self.screen.pack(Spacer())
        self.container = self.screen.pack(
            look.menu_buttons(context, zip(MENU_ITEMS, callbacks, strict=True)))
        # Keyed by the English caption (the msgid), which no language change alters.
        self.buttons = dict(zip(MENU_ITEMS, self.container.children, strict=True))
        self.dialog: Dialog | None = None
        self._theme = ui_scale.ThemeSwap()
        self._laid_out_for: Any = None
        self._layout()

    def _on_play(self) -> None:
        self.request_stack_pop()
        self.request_stack_push("loadout", look.FORWARD, look.SLIDE_SECONDS)

    def _on_highscores(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push("highscores", look.FORWARD, look.SLIDE_SECONDS)

    def _on_settings(self) -> None:
        self.request_stack_push("settings", look.FORWARD, look.SLIDE_SECONDS)

    def _on_howto(self) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push("howtoplay")

    def _on_exit(self) -> None:
        sound.play(self.context, "accept")
        self.dialog = look.ask(look.question(QUIT_TITLE, QUIT_TEXT, (QUIT_YES, QUIT_NO),
                                      on_choice=self._answered), over=self.screen)

    def _answered(self, choice: str) -> None:
        self.dialog = None
        if choice == QUIT_YES:
            self.request_stack_pop()
        else:
            sound.play(self.context, "back")
            self.buttons["Exit"].grab_focus()

    @property
    def dialog_open(self) -> bool:
        """True while the quit question is asked."""
        return self.dialog is not None and self.dialog.is_open

    def _layout(self) -> None:
        key = look.layout_key(self.context)
        if key == self._laid_out_for:
            return
        self._laid_out_for = key
        size = key[0]
        height = size[1]
        look.paint(self.context, self.screen)
        self.heading.text_size = look.scaled_text(56, height)
        self._gap.size = (0, look.scaled(60, height))
        look.fit_menu_buttons(self.container, height, look.theme(self.context))
        # The dialog reads its sizes from the theme: scaled to the window, as Pause's is.
        look.set_screen_theme(self.screen,
                              ui_scale.scaled_theme(ui_scale.base_theme(self.context), height))
        self.screen.anchor_offset = (0, look.scaled(20, height))
        look.fit_column(self.screen, size, gaps=[self._gap], boxes=[self.container])

    def handle_event(self, event: Event) -> bool:
        """The buttons (or the open dialog) take the event; the states below never see it."""
        self._layout()
        before = self.container.selected
        self.screen.handle_event(event)
        if self.container.selected is not before and not self.dialog_open:
            sound.play(self.context, "move")
        return False

    def draw(self, renderer: Any) -> None:
        """Background, heading and buttons, and the dialog over them while it asks."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        if self.dialog_open:
            self._theme.use(renderer, height)
        else:
            self._theme.restore()
        self.screen.draw(renderer)

    def on_destroy(self) -> None:
        """Give the renderer its own theme back."""
        self._theme.restore()

    def needs_redraw(self) -> bool:
        """False: nothing on this screen moves by itself (an event redraws it)."""
        return False

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.screen]


__all__ = ["MENU_ITEMS", "QUIT_NO", "QUIT_TEXT", "QUIT_TITLE", "QUIT_YES", "MenuState"]
