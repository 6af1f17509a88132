"""The "pause" state: a dark overlay over the frozen game, Resume and Back to menu."""

from __future__ import annotations

from typing import Any

from guikit import Button, Container, State, StateStack
from guikit.events import Event, Key, KeyPressed, KeyReleased

from . import look
from .common import weak_callback

OVERLAY_ALPHA = 150
"""The book's overlay: black at alpha 150 of 255 over the whole view."""


class PauseState(State):
    """Freezes the game beneath it (update returns False) while it stays drawn.

    Resume or Escape (pressed, as in the book) pops; "Back to menu" clears the
    stack and pushes "menu".
    """

    opaque = False

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.container = Container()
        self.buttons = {
            "Resume": self.container.pack(Button("Resume", on_click=weak_callback(self._resume))),
            "Back to menu": self.container.pack(
                Button("Back to menu", on_click=weak_callback(self._back_to_menu))),
        }
        # Keys the player held in the game when pausing: their releases come here,
        # and must not move the selection (a released W would select "Back to menu").
        below = self.stack.top
        self._held_before: set[Key] = set(getattr(below, "keys_down", ()))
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
        look.menu_column(self.buttons.values(), size, top_fraction=0.52)

    def handle_event(self, event: Event) -> bool:
        """Escape resumes; the buttons take the rest; the game sees nothing."""
        self._layout()
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not event.repeat:
            self._resume()
        elif isinstance(event, KeyPressed):
            self._held_before.discard(event.key)
            self.container.handle_event(event)
        elif isinstance(event, KeyReleased) and event.key in self._held_before:
            self._held_before.discard(event.key)
        else:
            self.container.handle_event(event)
        return False

    def update(self, dt: float) -> bool:
        """Nothing moves here, and False keeps the game beneath frozen."""
        return False

    def draw(self, renderer: Any) -> None:
        """The translucent overlay, "Game Paused" (size 70, as in the book) and the buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.fill(renderer, (0, 0, width, height), (0.0, 0.0, 0.0, OVERLAY_ALPHA / 255.0))
        look.text_centred(renderer, "Game Paused", width / 2, height * 0.30,
                          size=look.scaled(70, height), color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        self.container.draw(renderer)


__all__ = ["OVERLAY_ALPHA", "PauseState"]
