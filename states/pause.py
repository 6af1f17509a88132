"""The "pause" state: a dark overlay over the frozen game; Resume, Settings, Back to menu.

Settings opened here comes back here (it is pushed above the pause and pops
itself). Back to menu asks first, in a Dialog: the round would be lost.
"""

from __future__ import annotations

from typing import Any

from guikit import Dialog, Spacer, State, StateStack
from guikit.events import Event, Key, KeyPressed
from guikit.i18n import N_, Msg

from . import look, ui_scale

OVERLAY_ALPHA = 150
"""The book's overlay: black at alpha 150 of 255 over the whole view (the default theme's
[demo] overlay; a theme may give another)."""

QUIT_TITLE = N_("Leave this game?")
QUIT_TEXT = N_("The round in progress will be lost.")
QUIT_YES, QUIT_NO = N_("Back to menu"), N_("Keep playing")


class PauseState(State):
    """Freezes the game beneath it (update returns False) while it stays drawn.

    Resume or Escape (pressed, as in the book) pops; Settings pushes "settings"
    above the pause; "Back to menu" asks in a Dialog, and its yes clears the
    stack and pushes "menu". Keys held in the game when pausing do nothing here:
    the menu acts on presses, and a release whose press it never saw is ignored.

    Attributes:
        dialog: the open confirmation Dialog, or None.
    """

    opaque = False

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.screen = look.screen_column(context)
        self.heading = self.screen.pack(look.heading(context, Msg("Game Paused")))
        self._gap = self.screen.pack(Spacer())
        self.container = self.screen.pack(look.menu_buttons(
            context, ((N_("Resume"), self._resume), (N_("Settings"), self._settings),
                      (N_("Back to menu"), self._confirm_back_to_menu))))
        # Keyed by the English caption (the msgid), which no language change alters.
        self.buttons = dict(zip(("Resume", "Settings", "Back to menu"),
                                self.container.children, strict=True))
        self.dialog: Dialog | None = None
        self._theme = ui_scale.ThemeSwap()
        self._laid_out_for: Any = None
        self._layout()

    def _resume(self) -> None:
        self.request_stack_pop("fade", look.FADE_SECONDS)

    def _settings(self) -> None:
        self.request_stack_push("settings", look.FORWARD, look.SLIDE_SECONDS)

    def _confirm_back_to_menu(self) -> None:
        self.dialog = look.ask(look.question(QUIT_TITLE, QUIT_TEXT, (QUIT_YES, QUIT_NO),
                                      on_choice=self._answered), over=self.screen)

    def _answered(self, choice: str) -> None:
        self.dialog = None
        if choice == QUIT_YES:
            self._back_to_menu()
        else:
            self.buttons["Back to menu"].grab_focus()

    def _back_to_menu(self) -> None:
        self.request_state_clear()
        self.request_stack_push("menu", "fade", look.FADE_SECONDS)

    @property
    def dialog_open(self) -> bool:
        """True while the confirmation is asked."""
        return self.dialog is not None and self.dialog.is_open

    def _layout(self) -> None:
        key = (look.layout_key(self.context), tuple(self._hud_corners()))
        if key == self._laid_out_for:
            return
        self._laid_out_for = key
        size = key[0][0]
        height = size[1]
        look.paint(self.context, self.screen)
        self.heading.text_size = look.scaled_text(70, height)
        look.fit_width([self.heading], self._heading_room(size))
        self._gap.size = (0, look.scaled(56, height))
        look.fit_menu_buttons(self.container, height, look.theme(self.context))
        # The dialog reads its sizes from the theme: scaled to the window, as Settings is.
        look.set_screen_theme(self.screen,
                              ui_scale.scaled_theme(ui_scale.base_theme(self.context), height))
        look.fit_column(self.screen, size, gaps=[self._gap], boxes=[self.container])

    def _heading_room(self, size: tuple[int, int]) -> float:
        """How wide the heading may be: the window less its margins, and less the game's
        HUD panels in the top corners it must not cover (the game shows through)."""
        width, height = size
        margin = look.edge_margin(height)
        room = width - 2 * margin
        middle = width / 2
        for x, y, w, _h in self._hud_corners():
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

    def handle_event(self, event: Event) -> bool:
        """Escape resumes (unless the dialog asks); the widgets take the rest; the game
        sees nothing."""
        self._layout()
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE and not event.repeat \
                and not self.dialog_open:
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
        look.fill(renderer, (0, 0, width, height), look.colors(self.context).overlay)
        if self.dialog_open:
            self._theme.use(renderer, height)
        else:
            self._theme.restore()
        self.screen.draw(renderer)

    def on_destroy(self) -> None:
        """Give the renderer its own theme back."""
        self._theme.restore()

    def needs_redraw(self) -> bool:
        """False: the game beneath is frozen and nothing here moves by itself."""
        return False

    def widget_roots(self) -> list[Any]:
        """The roots of what the screen shows (for the player's-eye checks)."""
        return [self.screen]


__all__ = ["OVERLAY_ALPHA", "QUIT_NO", "QUIT_TEXT", "QUIT_TITLE", "QUIT_YES", "PauseState"]
