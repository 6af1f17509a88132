"""The "title" state: the game's title and a blinking "Press any key to start"."""

from __future__ import annotations

from typing import Any

from guikit import State, StateStack
from guikit.events import Event, KeyReleased, MouseButtonReleased

from . import look

BLINK_SECONDS = 0.5
"""The prompt is shown, then hidden, for this long each (as in the book)."""

TITLE = "Ambient Occlusion"
SUBTITLE = "a guikit demo"
PROMPT = "Press any key to start"


class TitleState(State):
    """Any key release (or a click) pops the title and pushes "menu"."""

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self._blink_time = 0.0
        self.show_prompt = True

    def handle_event(self, event: Event) -> bool:
        """Leave for the menu on any key release or mouse click."""
        if isinstance(event, KeyReleased | MouseButtonReleased):
            self.request_stack_pop()
            self.request_stack_push("menu")
        return True

    def update(self, dt: float) -> bool:
        """Blink the prompt every BLINK_SECONDS."""
        self._blink_time += dt
        while self._blink_time >= BLINK_SECONDS:
            self._blink_time -= BLINK_SECONDS
            self.show_prompt = not self.show_prompt
        return True

    def draw(self, renderer: Any) -> None:
        """Background, title, subtitle and (half of the time) the prompt."""
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        centre = width / 2
        look.text_centred(renderer, TITLE, centre, height * 0.30, size=look.scaled(72, height),
                          color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        look.text_centred(renderer, SUBTITLE, centre, height * 0.30 + look.scaled(96, height),
                          size=look.scaled(26, height), color=look.SUBTLE_COLOR,
                          font=look.font(self.context))
        if self.show_prompt:
            look.text_centred(renderer, PROMPT, centre, height * 0.72,
                              size=look.scaled(28, height), color=look.ACCENT_COLOR,
                          font=look.font(self.context))


__all__ = ["BLINK_SECONDS", "PROMPT", "TITLE", "TitleState"]
