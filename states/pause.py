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
        self._hud: tuple[Any, ...] = ()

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
        self._hud = self._hud_layout()
        look.fit_width([self.heading], self._heading_room(size))

    def column_area(self, size: tuple[int, int]) -> tuple[float, float, float, float] | None:
        """The middle of the view the game's HUD leaves free (below its score and time,
        above its hint line: the game shows through the veil, and its hints stay readable),
        or the window (no game below)."""
        return self._hud[1] if self._hud else None

    def _heading_room(self, size: tuple[int, int]) -> float:
        """How wide the heading may be: the HUD's free area (or the window less its
        margins)."""
        width, height = size
        if self._hud:
            return max(1.0, self._hud[1][2])
        return max(1.0, width - 2 * look.edge_margin(height))

    def _hud_layout(self) -> tuple[Any, ...]:
        """The game's HUD panels and the area they leave free (laid out for the window
        now), if a game is below; () if not."""
        for state in self.stack.states:
            hud = getattr(state, "hud", None)
            if hud is not None and getattr(hud, "rects", None) and hud.free_area[3] > 0:
                return tuple(hud.rects), tuple(hud.free_area)
        return ()

    def draw(self, renderer: Any) -> None:
        """As every screen; first, the layout follows the HUD beneath when it moved (the
        game lays it out for a new window as it draws, after this screen saw the Resized)."""
        if self._hud_layout() != self._hud:
            self.relayout()
        super().draw(renderer)

    def draw_background(self, renderer: Any) -> None:
        """The translucent veil over the frozen game."""
        width, height = renderer.size
        renderer.fill_rect((0, 0, width, height), self.colors.overlay)


__all__ = ["OVERLAY_ALPHA", "QUIT_NO", "QUIT_TEXT", "QUIT_TITLE", "QUIT_YES", "PauseState"]
