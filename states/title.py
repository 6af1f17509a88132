"""The "title" state: the game's title and a blinking "Press any key to start"."""

from __future__ import annotations

from typing import Any

from guikit.events import ControllerButtonReleased, Event, KeyReleased, MouseButtonReleased
from guikit.i18n import N_, Msg

from . import ids, look
from .base import ColumnScreen

BLINK_SECONDS = 0.5
"""The prompt is shown, then hidden, for this long each (as in the book)."""

TITLE = N_("Ambient Occlusion")
SUBTITLE = N_("a guikit demo")
PROMPT = N_("Press any key or button to start")
HIDDEN = (0.0, 0.0, 0.0, 0.0)


class TitleState(ColumnScreen):
    """Any key release (or a click) pops the title and pushes "menu"."""

    def build(self) -> None:
        """Title, subtitle and the prompt, with room between them."""
        self._blink_time = 0.0
        self.show_prompt = True
        self._drawn_prompt: bool | None = None
        self.title = self.add_heading(Msg(TITLE), 72)
        self.add_gap(10)
        self.subtitle = self.add_heading(Msg(SUBTITLE), 26, color="subtle", bold=False)
        self.add_gap(200)
        # The prompt blinks by colour, not visibility, so the column never reflows.
        self.prompt = self.add_heading(Msg(PROMPT), 28, color="accent", bold=False)

    def handle_event(self, event: Event) -> bool:
        """Leave for the menu on any key release, mouse click or controller button."""
        super().handle_event(event)
        if isinstance(event, KeyReleased | MouseButtonReleased | ControllerButtonReleased):
            self.request_stack_pop()
            self.request_stack_push(ids.MENU, "fade", look.FADE_SECONDS)
        return True

    def update(self, dt: float) -> bool:
        """Blink the prompt every BLINK_SECONDS."""
        self._blink_time += dt
        while self._blink_time >= BLINK_SECONDS:
            self._blink_time -= BLINK_SECONDS
            self.show_prompt = not self.show_prompt
        self.prompt.color = self.colors.accent if self.show_prompt else HIDDEN
        return True

    def draw(self, renderer: Any) -> None:
        """Background, title, subtitle and (half of the time) the prompt."""
        super().draw(renderer)
        self._drawn_prompt = self.show_prompt

    def needs_redraw(self) -> bool:
        """Only when the prompt blinked since the last frame drawn (twice a second)."""
        return self.show_prompt != self._drawn_prompt


__all__ = ["BLINK_SECONDS", "PROMPT", "TITLE", "TitleState"]
