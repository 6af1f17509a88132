"""The "title" state: the game's title and a blinking "Press any key to start"."""

from __future__ import annotations

from typing import Any

from guikit import Spacer, State, StateStack
from guikit.events import ControllerButtonReleased, Event, KeyReleased, MouseButtonReleased
from guikit.i18n import N_, Msg

from . import look

BLINK_SECONDS = 0.5
"""The prompt is shown, then hidden, for this long each (as in the book)."""

TITLE = N_("Ambient Occlusion")
SUBTITLE = N_("a guikit demo")
PROMPT = N_("Press any key or button to start")
HIDDEN = (0.0, 0.0, 0.0, 0.0)


class TitleState(State):
    """Any key release (or a click) pops the title and pushes "menu"."""

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self._blink_time = 0.0
        self.show_prompt = True
        self._drawn_prompt: bool | None = None
        self.screen = look.screen_column(context)
        self.title = self.screen.pack(look.heading(context, Msg(TITLE)))
        self._under_title = self.screen.pack(Spacer())
        self.subtitle = self.screen.pack(
            look.heading(context, Msg(SUBTITLE), color="subtle", bold=False))
        self._above_prompt = self.screen.pack(Spacer())
        # The prompt blinks by colour, not visibility, so the column never reflows.
        self.prompt = self.screen.pack(
            look.heading(context, Msg(PROMPT), color="accent", bold=False))
        self._laid_out_for: Any = None
        self._layout()

    def _layout(self) -> None:
        key = look.layout_key(self.context)
        if key == self._laid_out_for:
            return
        self._laid_out_for = key
        size = key[0]
        height = size[1]
        look.paint(self.context, self.screen)
        self.title.text_size = look.scaled_text(72, height)
        self.subtitle.text_size = look.scaled_text(26, height)
        self.prompt.text_size = look.scaled_text(28, height)
        self._under_title.size = (0, look.scaled(10, height))
        self._above_prompt.size = (0, look.scaled(200, height))
        look.fit_column(self.screen, size, gaps=[self._under_title, self._above_prompt])

    def handle_event(self, event: Event) -> bool:
        """Leave for the menu on any key release, mouse click or controller button."""
        if isinstance(event, KeyReleased | MouseButtonReleased | ControllerButtonReleased):
            self.request_stack_pop()
            self.request_stack_push("menu", "fade", look.FADE_SECONDS)
        return True

    def update(self, dt: float) -> bool:
        """Blink the prompt every BLINK_SECONDS."""
        self._blink_time += dt
        while self._blink_time >= BLINK_SECONDS:
            self._blink_time -= BLINK_SECONDS
            self.show_prompt = not self.show_prompt
        self.prompt.color = look.colors(self.context).accent if self.show_prompt else HIDDEN
        return True

    def draw(self, renderer: Any) -> None:
        """Background, title, subtitle and (half of the time) the prompt."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        self.screen.draw(renderer)
        self._drawn_prompt = self.show_prompt

    def needs_redraw(self) -> bool:
        """Only when the prompt blinked since the last frame drawn (twice a second)."""
        return self.show_prompt != self._drawn_prompt

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.screen]


__all__ = ["BLINK_SECONDS", "PROMPT", "TITLE", "TitleState"]
