"""The "pause" state: a dark overlay over the frozen game, Resume and Back to menu."""

from __future__ import annotations

from typing import Any

from guikit import Spacer, State, StateStack
from guikit.events import Event, Key, KeyPressed

from . import look

OVERLAY_ALPHA = 150
"""The book's overlay: black at alpha 150 of 255 over the whole view."""


class PauseState(State):
    """Freezes the game beneath it (update returns False) while it stays drawn.

    Resume or Escape (pressed, as in the book) pops; "Back to menu" clears the
    stack and pushes "menu". Keys held in the game when pausing do nothing here:
    the menu acts on presses, and a release whose press it never saw is ignored.
    """

    opaque = False

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.screen = look.screen_column(context)
        self.heading = self.screen.pack(look.heading(context, "Game Paused"))
        self._gap = self.screen.pack(Spacer())
        self.container = self.screen.pack(look.menu_buttons(
            context, (("Resume", self._resume), ("Back to menu", self._back_to_menu))))
        self.buttons = {button.text: button for button in self.container.children}
        self._laid_out_for: tuple[int, int] | None = None
        self._layout()

    def _resume(self) -> None:
        self.request_stack_pop()

    def _back_to_menu(self) -> None:
        self.request_state_clear()
        self.request_stack_push("menu")

    def _layout(self) -> None:
        size = look.screen_size(self.context)
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        height = size[1]
        self.heading.text_size = look.scaled_text(70, height)
        self._gap.size = (0, look.scaled(56, height))
        look.fit_menu_buttons(self.container, height)
        self.screen.window_size = size
        self.screen.layout()

    def handle_event(self, event: Event) -> bool:
        """Escape resumes; the buttons take the rest; the game sees nothing."""
        self._layout()
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not event.repeat:
            self._resume()
        else:
            self.screen.handle_event(event)
        return False

    def update(self, dt: float) -> bool:
        """Nothing moves here, and False keeps the game beneath frozen."""
        return False

    def draw(self, renderer: Any) -> None:
        """The translucent overlay, "Game Paused" (size 70, as in the book) and the buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.fill(renderer, (0, 0, width, height), (0.0, 0.0, 0.0, OVERLAY_ALPHA / 255.0))
        self.screen.draw(renderer)


__all__ = ["OVERLAY_ALPHA", "PauseState"]
