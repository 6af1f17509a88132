"""The "pause" state: a dark overlay over the frozen game; Resume, Settings, Back to menu.

Settings opened here comes back here (it is pushed above the pause and pops
itself). Back to menu asks first, in a Dialog: the round would be lost.
"""

from __future__ import annotations

from typing import Any

from guikit.events import Event, Key, KeyPressed
from guikit.i18n import N_, Msg

from . import ids, look
from .base import ColumnScreen

OVERLAY_ALPHA = 150
"""The book's overlay: black at alpha 150 of 255 over the whole view (the default theme's
[demo] overlay; a theme may give another)."""

QUIT_TITLE = N_("Leave this game?")
QUIT_TEXT = N_("The round in progress will be lost.")
QUIT_YES, QUIT_NO = N_("Back to menu"), N_("Keep playing")


class PauseState(ColumnScreen):
    """Freezes the game beneath it (update returns False) while it stays drawn.

    Resume or Escape (pressed, as in the book) pops; Settings pushes "settings"
    above the pause; "Back to menu" asks in a Dialog, and its yes clears the
    stack and pushes "menu". Keys held in the game when pausing do nothing here:
    the menu acts on presses, and a release whose press it never saw is ignored.

    Attributes:
        dialog: the confirmation Dialog once asked (`dialog_open` while it asks).
    """

    opaque = False

    def build(self) -> None:
        """ "Game Paused" (size 70, as in the book) over the three buttons."""
        self.heading = self.add_heading(Msg("Game Paused"), 70)
        self.add_gap(56)
        self.container = self.add_buttons(((N_("Resume"), self._resume),
                                           (N_("Settings"), self._settings),
                                           (N_("Back to menu"), self._confirm_back_to_menu)))
        self._corners: tuple[tuple[float, float, float, float], ...] = ()

    def _resume(self) -> None:
        self.request_stack_pop("fade", look.FADE_SECONDS)

    def _settings(self) -> None:
        self.request_stack_push(ids.SETTINGS, look.FORWARD, look.SLIDE_SECONDS)

    def _confirm_back_to_menu(self) -> None:
        self.open_dialog(look.question(QUIT_TITLE, QUIT_TEXT, (QUIT_YES, QUIT_NO),
                                       on_choice=self._answered), focus=Msg(QUIT_NO))

    def _answered(self, choice: str) -> None:
        if choice == QUIT_YES:
            self.request_state_clear()
            self.request_stack_push(ids.MENU, "fade", look.FADE_SECONDS)
        else:
            self.buttons["Back to menu"].grab_focus()

    def handle_event(self, event: Event) -> bool:
        """Escape resumes (unless the dialog asks); the widgets take the rest; the game
        sees nothing but a Resized."""
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not event.repeat \
                and not self.dialog_open:
            self._resume()
            return False
        return super().handle_event(event)

    def update(self, dt: float) -> bool:
        """Nothing moves here, and False keeps the game beneath frozen."""
        super().update(dt)
        return False

    def fit_parts(self, size: tuple[int, int]) -> None:
        """The heading no wider than the room the game's HUD leaves it."""
        self._corners = tuple(self._hud_corners())
        look.fit_width([self.heading], self._heading_room(size))

    def _heading_room(self, size: tuple[int, int]) -> float:
        """How wide the heading may be: the window less its margins, and less the game's
        HUD panels in the top corners it must not cover (the game shows through)."""
        width, height = size
        margin = look.edge_margin(height)
        room = width - 2 * margin
        middle = width / 2
        for x, y, w, _h in self._corners:
            if y > height / 3:
                continue
            if x + w <= middle:  # left of the centred heading: it may reach so far
                room = min(room, 2 * (middle - (x + w) - margin))
            elif x >= middle:
                room = min(room, 2 * (x - middle - margin))
        return max(1.0, room)

    def _hud_corners(self) -> list[tuple[float, float, float, float]]:
        """The game's score and time panels (laid out for the window now), if a game is
        below."""
        for state in self.stack.states:
            rects = getattr(getattr(state, "hud", None), "rects", None)
            if rects:
                return list(rects[:2])
        return []

    def draw(self, renderer: Any) -> None:
        """As every screen; first, the layout follows the HUD beneath when it moved (the
        game lays it out for a new window as it draws, after this screen saw the Resized)."""
        if tuple(self._hud_corners()) != self._corners:
            self.relayout()
        super().draw(renderer)

    def draw_background(self, renderer: Any) -> None:
        """The translucent veil over the frozen game."""
        width, height = renderer.size
        renderer.fill_rect((0, 0, width, height), self.colors.overlay)


__all__ = ["OVERLAY_ALPHA", "QUIT_NO", "QUIT_TEXT", "QUIT_TITLE", "QUIT_YES", "PauseState"]
