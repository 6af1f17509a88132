"""The "intro" state: a few lines that type themselves out before the first round.

Shown once a session, when Play is chosen in the menu for the first time
(``context.intro_seen``). The text is a `guikit.RichText` with a reveal speed on
the tree's time; Return or A while it types shows it all (the RichText's own
skip), as does a click anywhere; the same again (or Escape, B or Start at any
time) starts the round,
and a few seconds after the text is whole the round starts by itself.
"""

from __future__ import annotations

from typing import Any

from guikit import RichText, Spacer, State, StateStack
from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    Event,
    KeyPressed,
    MouseButtonPressed,
)

from . import look
from .howtoplay import ORB_COLOURS, page_kind

REVEAL_SPEED = 45.0
"""Characters a second."""
HOLD_SECONDS = 3.0
"""How long the whole text stays before the round starts by itself."""
TEXT_SIZE = 24
WIDTH = 680
"""The text's width at 720 pixels high."""
SKIP_HINT = "Return or A shows it all   Escape starts"
START_HINT = "Return or A starts the round"


def intro_markup(heading_size: int, page: str = "dark") -> str:
    """The intro's text ("dark" or "light": which orb colours read on the page)."""
    cyan, magenta = ORB_COLOURS[page]
    return (f"[center][b][size={heading_size}]The arena wakes.[/size][/b]\n"
            "Orbs drift between the columns, glowing in the half light. Fly into them "
            f"before the clock runs out: the [color={cyan}][b]cyan[/b][/color] ones are "
            f"worth 100, the three [color={magenta}][b]magenta[/b][/color] ones, harder to "
            "reach, 250.\n"
            "[wave amp=40 freq=4]Good luck.[/wave][/center]")


class IntroState(State):
    """The typewriter intro.

    Attributes:
        screen: the root of the screen's widgets.
        text: the RichText typing itself out.
        hint: the line under it (how to skip, then how to start).
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.screen = look.screen_column(context)
        self.text = self.screen.pack(RichText("", reveal_speed=REVEAL_SPEED,
                                              on_revealed=self._revealed))  # held weakly
        self._gap = self.screen.pack(Spacer())
        self.hint = self.screen.pack(look.heading(context, SKIP_HINT, color="subtle",
                                                  bold=False))
        self._held = 0.0
        self._started = False
        self._laid_out_for: Any = None
        self._layout()
        self.text.visible_characters = 0

    def _revealed(self) -> None:
        self.hint.text = START_HINT
        self._held = 0.0

    def start_round(self) -> None:
        """Leave for the game (once)."""
        if self._started:
            return
        self._started = True
        self.context.intro_seen = True
        self.request_stack_pop()
        self.request_stack_push("game")

    def handle_event(self, event: Event) -> bool:
        """Escape, B or Start start the round; Return, A or a click show it all, then start."""
        self._layout()
        action = self.screen.actions.action_for(event)
        press = isinstance(event, KeyPressed | ControllerButtonPressed) and \
            is_press(event) and not event.repeat
        start = isinstance(event, ControllerButtonPressed) and \
            event.button == ControllerButton.START
        if press and (action is UIAction.CANCEL or start):
            self.start_round()
            return False
        click = isinstance(event, MouseButtonPressed)
        if click and self.text.revealing:
            self.text.reveal_all()  # a click anywhere, not only on the text
            return False
        if ((press and action is UIAction.ACCEPT) or click) and not self.text.revealing:
            self.start_round()
            return False
        self.screen.handle_event(event)  # Return or A while it types: the text's own skip
        return False

    def update(self, dt: float) -> bool:
        """The text types on; once whole, the round starts after HOLD_SECONDS."""
        root = self.screen.root
        if root is not None:
            root.update(dt)  # the tree's time: the RichText reveals on it
        if not self.text.revealing:
            self._held += dt
            if self._held >= HOLD_SECONDS:
                self.start_round()
        return False

    def _layout(self) -> None:
        key = look.layout_key(self.context)
        if key == self._laid_out_for:
            return
        self._laid_out_for = key
        size = key[0]
        width, height = size
        page = page_kind(look.paint(self.context, self.screen))
        shown = self.text.visible_characters
        self.text.text_size = look.scaled_text(TEXT_SIZE, height)
        self.text.width = max(40, min(look.scaled(WIDTH, height),
                                      width - 2 * look.edge_margin(height)))
        markup = intro_markup(look.scaled_text(TEXT_SIZE + 16, height), page)
        if markup != self.text.markup:
            self.text.markup = markup
            if shown >= 0:
                self.text.visible_characters = shown  # a new size keeps what is shown
        self.hint.text_size = look.scaled_text(20, height)
        self._gap.size = (0, look.scaled(36, height))
        look.fit_column(self.screen, size, gaps=[self._gap])

    def draw(self, renderer: Any) -> None:
        """Background, the text and the hint."""
        self._layout()
        width, height = look.screen_size(self.context)
        look.draw_background(renderer, width, height)
        self.screen.draw(renderer)

    def needs_redraw(self) -> bool:
        """True: the text types itself out and waves."""
        return True

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.screen]


__all__ = ["HOLD_SECONDS", "REVEAL_SPEED", "IntroState", "intro_markup"]
