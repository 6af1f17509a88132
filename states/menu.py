"""The "menu" state: Play, Settings and Exit, by keyboard, gamepad and mouse."""

from __future__ import annotations

from typing import Any

from guikit import Spacer, State, StateStack
from guikit.events import Event

from . import look

MENU_ITEMS = ("Play", "Settings", "Exit")


class MenuState(State):
    """The main menu: a heading over a column of buttons, centred in the window.

    Play pops the menu and pushes "game"; Settings pushes "settings"; Exit pops
    the menu, which empties the stack, so the application closes.

    Attributes:
        screen: the root of the screen's widgets (events go to it).
        container: the column of buttons.
        buttons: caption -> button.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        callbacks = (self._on_play, self._on_settings, self._on_exit)
        self.screen = look.screen_column(context, offset=20)
        self.heading = self.screen.pack(look.heading(context, "Main Menu"))
        self._gap = self.screen.pack(Spacer())
        self.container = self.screen.pack(
            look.menu_buttons(context, zip(MENU_ITEMS, callbacks, strict=True)))
        self.buttons = {button.text: button for button in self.container.children}
        self._laid_out_for: tuple[int, int] | None = None
        self._layout()

    def _on_play(self) -> None:
        self.request_stack_pop()
        self.request_stack_push("game")

    def _on_settings(self) -> None:
        self.request_stack_push("settings")

    def _on_exit(self) -> None:
        self.request_stack_pop()

    def _layout(self) -> None:
        size = look.screen_size(self.context)
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        height = size[1]
        self.heading.text_size = look.scaled_text(56, height)
        self._gap.size = (0, look.scaled(70, height))
        look.fit_menu_buttons(self.container, height)
        self.screen.anchor_offset = (0, look.scaled(20, height))
        self.screen.window_size = size
        self.screen.layout()

    def handle_event(self, event: Event) -> bool:
        """The buttons take the event; the states below never see it."""
        self._layout()
        self.screen.handle_event(event)
        return False

    def draw(self, renderer: Any) -> None:
        """Background, heading and buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        self.screen.draw(renderer)


__all__ = ["MENU_ITEMS", "MenuState"]
