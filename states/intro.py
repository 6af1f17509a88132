"""The "intro" state: a few lines that type themselves out before the first round.

Shown once a session, when Play is chosen in the menu for the first time
(``context.intro_seen``). The text is a `guikit.RichText` with a reveal speed on
the tree's time; Return or A while it types shows it all (the RichText's own
skip), as does a click anywhere; the same again (or Escape, B or Start at any
time) starts the round,
and a few seconds after the text is whole the round starts by itself.
"""

from __future__ import annotations

from guikit import RichText
from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    Event,
    KeyPressed,
    MouseButtonPressed,
)
from guikit.i18n import Msg, markup_messages

from . import ids, look
from .base import ColumnScreen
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
    """The intro's text in the current language (`intro_message`'s, as markup)."""
    with markup_messages():
        return intro_message(heading_size, page).text()


def intro_message(heading_size: int, page: str = "dark") -> Msg:
    """The intro's text as a markup message ("dark" or "light": which orb colours read on
    the page)."""
    cyan, magenta = ORB_COLOURS[page]
    return Msg("[center][b][size={heading}]The arena wakes.[/size][/b]\n"
               "Orbs drift between the columns, glowing in the half light. Fly into them "
               "before the clock runs out: the [color={cyan}][b]cyan[/b][/color] ones are "
               "worth 100, the three [color={magenta}][b]magenta[/b][/color] ones, harder to "
               "reach, 250.\n"
               "[wave amp=40 freq=4]Good luck.[/wave][/center]",
               heading=heading_size, cyan=cyan, magenta=magenta)


class IntroState(ColumnScreen):
    """The typewriter intro.

    Attributes:
        text: the RichText typing itself out.
        hint: the line under it (how to skip, then how to start).
    """

    def build(self) -> None:
        """The text, a gap and the hint."""
        self.text = self.root.pack(RichText("", reveal_speed=REVEAL_SPEED,
                                            on_revealed=self._revealed))  # held weakly
        self.add_gap(36)
        self.hint = self.add_heading(SKIP_HINT, 20, color="subtle", bold=False)
        self._held = 0.0
        self._started = False
        self._revealing_from_start = True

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
        self.request_stack_push(ids.GAME)

    def handle_event(self, event: Event) -> bool:
        """Escape, B or Start start the round; Return, A or a click show it all, then start."""
        action = self.gui.actions.action_for(event)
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
        return super().handle_event(event)  # Return or A while it types: the text's skip

    def update(self, dt: float) -> bool:
        """The text types on (on the tree's time); once whole, the round starts after
        HOLD_SECONDS."""
        super().update(dt)
        if not self.text.revealing:
            self._held += dt
            if self._held >= HOLD_SECONDS:
                self.start_round()
        return False

    def fit_parts(self, size: tuple[int, int]) -> None:
        """The text as wide as the design or the window allows, in the theme's orb colours."""
        width, height = size
        shown = self.text.visible_characters
        self.text.width = max(40, min(look.scaled(WIDTH, height),
                                      width - 2 * look.edge_margin(height)))
        body, heading = look.scaled_text(TEXT_SIZE, height), look.scaled_text(TEXT_SIZE + 16,
                                                                              height)
        self._size_text(body, heading, shown)
        # Taller than the window leaves it under the hint (a portrait window at 200%): the
        # text a pixel smaller at a time, as `look.fit_width` shrinks a label; the column's
        # fit then gives up the gap.
        room = height - 2 * look.edge_margin(height) - self.hint.preferred_size[1]
        while self.text.preferred_size[1] > room and body > look.MIN_TEXT_SIZE:
            body, heading = body - 1, max(body - 1, heading - 1)
            self._size_text(body, heading, shown)
        self._revealing_from_start = False

    def _size_text(self, body: int, heading: int, shown: int) -> None:
        """The text at `body` px, its heading at `heading`, in the theme's orb colours."""
        page = page_kind(self.colors)
        self.text.text_size = body
        if intro_markup(heading, page) != self.text.markup:
            self.text.markup = intro_message(heading, page)
            # The first layout starts the typing; a later one keeps what is shown.
            self.text.visible_characters = 0 if self._revealing_from_start else shown

    def needs_redraw(self) -> bool:
        """True: the text types itself out and waves."""
        return True


__all__ = ["HOLD_SECONDS", "REVEAL_SPEED", "IntroState", "intro_markup", "intro_message"]
