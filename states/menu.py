"""The "menu" state: Play, Settings and Exit, by keyboard and mouse."""

from __future__ import annotations

from typing import Any

from guikit import Button, Container, State, StateStack
from guikit.events import Event

from . import look
from .common import weak_callback

MENU_ITEMS = ("Play", "Settings", "Exit")


class MenuState(State):
    """The main menu.

    Play pops the menu and pushes "game"; Settings pushes "settings"; Exit pops
    the menu, which empties the stack, so the application closes.
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.container = Container()
        callbacks = (self._on_play, self._on_settings, self._on_exit)
        self.buttons = {
            text: self.container.pack(Button(text, on_click=weak_callback(callback)))
            for text, callback in zip(MENU_ITEMS, callbacks, strict=True)
        }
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
        look.menu_column(self.buttons.values(), size, top_fraction=0.48)

    def handle_event(self, event: Event) -> bool:
        """The buttons take the event; the states below never see it."""
        self._layout()
        self.container.handle_event(event)
        return False

    def draw(self, renderer: Any) -> None:
        """Background, heading and buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        look.text_centred(renderer, "Main Menu", width / 2, height * 0.24,
                          size=look.scaled(56, height), color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        self.container.draw(renderer)


__all__ = ["MENU_ITEMS", "MenuState"]
