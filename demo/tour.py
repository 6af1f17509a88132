"""The offscreen tour: the demo game played from Title to Exit with posted events.

With no display nobody can press keys, so `python -m demo` plays this instead:
every screen is visited the way a player would (keyboard for the menus, held
movement keys to fly the camera) and a screenshot of each is saved. The round
is real: the camera flies to the nearest orb through the game's own movement,
collision and pickup (`demo.game.autopilot`), the clock runs out, a name goes
into the high-score table and the table is shown. Only the round is shorter
(`TOUR_ROUND_SECONDS`), so the tour takes seconds.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from guikit.events import Key, KeyPressed, KeyReleased, TextTyped

from ._layout import states_module

if TYPE_CHECKING:
    from guikit.app import Application

SETTLE_FRAMES = 4
"""Frames run after each input, so the screen shows its result."""
TRANSITION_FRAMES = 120
"""The most frames a screenshot waits for a screen change's transition to end."""
TOUR_ROUND_SECONDS = 5.0
"""The tour's round: long enough for Auto to settle (about a second) and to reach the
nearest orb (about 2.2 s), short enough that the clock then runs out within two seconds."""
AUTO_SETTLE_MAX_FRAMES = 150
"""The most frames the tour waits for the Auto render scale to settle."""
TOUR_NAME = "Tour"
"""The name the tour types for its high score."""
MAX_WAIT_FRAMES = 60 * 30
"""The most frames the tour waits for a screen (half a minute of game time)."""


LANGUAGE_SCREENS = ("menu", "settings-graphics", "game")
"""The screens the tour saves in every language: the menu, Settings and the HUD."""
LANGUAGE_SHOTS = (("en", "de", "ar", "ja"), ((1280, 720), (320, 180)))
"""The languages and the window sizes of those screenshots."""


class TourError(RuntimeError):
    """The game did not reach the screen the tour expected; the message names both."""


class Tour:
    """Drives an Application with posted events and saves screenshots.

    Args:
        app: an application built by `demo.build_app`, showing the title.
        out_dir: where the screenshots go (created if missing).
        report: called with each screenshot's path as it is saved.

    Attributes:
        shots: the screenshots saved so far, in order.
        collected: the orbs the round collected (set once the round is played).
    """

    def __init__(self, app: Application, out_dir: Path,
                 report: Callable[[Path], None] | None = None) -> None:
        self.app = app
        self.out_dir = Path(out_dir)
        self.report = report
        self.shots: list[Path] = []
        self.collected = 0
        self.auto_scale: float | None = None
        """The render scale Auto settled at before the round's screenshots (None: not Auto)."""
        self.settle_frames = 0
        """Frames run for the Auto render scale to settle before the game's screenshots."""
        self.game_shot_scale: float | None = None
        """The render scale the game's first screenshot was drawn at."""

    # -- input ----------------------------------------------------------------------------------

    def tap(self, key: Key, frames: int = SETTLE_FRAMES) -> None:
        """Press and release a key, then run a few frames."""
        self.app.post(KeyPressed(key))
        self.app.post(KeyReleased(key))
        self.app.run(frames=frames)

    def hold(self, key: Key, frames: int) -> None:
        """Hold a key down for `frames` frames, then release it."""
        self.app.post(KeyPressed(key))
        self.app.run(frames=frames)
        self.app.post(KeyReleased(key))
        self.app.run(frames=1)

    def type_text(self, text: str) -> None:
        """Type `text` as the platform's text input would deliver it."""
        for character in text:
            self.app.post(TextTyped(character))
        self.app.run(frames=SETTLE_FRAMES)

    # -- where the game is -----------------------------------------------------------------------

    def top_id(self) -> str | None:
        """The id of the state on top of the stack, or None when it is empty."""
        top = self.app.stack.top if not self.app.stack.is_empty else None
        return None if top is None else top.state_id

    def expect(self, state_id: str, after: str) -> None:
        """Raise TourError unless `state_id` is on top."""
        if self.top_id() != state_id:
            raise TourError(f"after {after} the tour expected {state_id!r}, "
                            f"but the game shows {self.top_id()!r}")

    def shot(self, name: str) -> Path:
        """Save what the window shows as ``NN-name.png`` (once a screen change has settled)."""
        for _ in range(TRANSITION_FRAMES):
            if self.app.stack.transition is None:
                break
            self.app.run(frames=1)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        path = self.app.screenshot(self.out_dir / f"{len(self.shots) + 1:02d}-{name}.png")
        self.shots.append(path)
        if self.report is not None:
            self.report(path)
        return path

    # -- the tour --------------------------------------------------------------------------------

    def play(self) -> list[Path]:
        """Title, menu, high scores, settings, the loadout, a round, pause, results, the table,
        exit."""
        ids = states_module()
        self.app.context.round_seconds = TOUR_ROUND_SECONDS
        self.app.run(frames=SETTLE_FRAMES)
        self.shot("title")
        self.tap(Key.RETURN)
        self.expect(ids.MENU, "a key on the title")
        self.shot("menu")
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        self.expect(ids.HIGHSCORES, "High Scores in the menu")
        self.shot("highscores-empty")
        self.tap(Key.ESCAPE)
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        self.expect(ids.SETTINGS, "Settings in the menu")
        self.settings()
        self.tap(Key.ESCAPE)
        self.expect(ids.MENU, "Escape in Settings")
        self.tap(Key.UP)
        self.tap(Key.UP)
        self.tap(Key.RETURN)
        self.expect(getattr(ids, "LOADOUT", "loadout"), "Play in the menu")
        self.shot("loadout")
        self.tap(Key.RETURN)  # Start, focused first: the saved perks
        self.expect(ids.INTRO, "Start in the Loadout, the first round")
        self.app.run(frames=SETTLE_FRAMES * 20)  # a few words typed
        self.shot("intro")
        self.tap(Key.RETURN)  # the whole text at once
        self.tap(Key.RETURN)  # and the round
        self.expect(ids.GAME, "Return twice in the intro")
        self.play_round(ids)
        self.results(ids)
        self.exit(ids)
        return self.shots

    def languages(self, languages: tuple[str, ...] = LANGUAGE_SHOTS[0],
                  sizes: tuple[tuple[int, int], ...] = LANGUAGE_SHOTS[1]) -> list[Path]:
        """The menu, the Graphics tab (with the Language row) and the HUD in each language
        at each size, checked as a player sees them and saved in ``<out_dir>/languages``
        (``menu-1280x720-default-ar.png``...); the app is back on the title, in its own
        size and language, afterwards.

        Raises:
            TourError: naming every problem the player's-eye checks found.
        """
        from guikit import i18n

        from . import screens

        before, size, theme = i18n.current_language(), tuple(self.app.size), \
            self.app.renderer.theme
        folder = self.out_dir / "languages"
        problems: list[str] = []
        saved: list[Path] = []
        try:
            for language in languages:
                for shot_size in sizes:
                    for name in LANGUAGE_SCREENS:
                        look = screens.look_at(self.app, name, shot_size, language=language,
                                               shots=folder)
                        problems += look.problems
                        if look.shot is not None:
                            saved.append(look.shot)
                            if self.report is not None:
                                self.report(look.shot)
        finally:
            i18n.set_language(before)
            self.app.renderer.theme = theme  # --theme's, if one was given
            screens.resize(self.app, size)
            screens.show(self.app, "title")
        if problems:
            raise TourError("; ".join(problems))
        self.shots.extend(saved)
        return saved

    def settings(self) -> None:
        """A screenshot of each Settings tab, stepping through them with E as a player
        would (or of the one screen, without tabs)."""
        tabs = getattr(self.app.stack.top, "tabs", None)
        titles = tuple(getattr(tabs, "titles", ()))
        if len(titles) < 2:
            self.shot("settings")
            return
        for index, title in enumerate(titles):
            if index:
                self.tap(Key.E)  # the next tab (a gamepad's right shoulder)
            if tabs.selected_index != index:
                raise TourError(f"E in Settings should show the {title} tab")
            self.shot(f"settings-{_slug(title)}")

    def play_round(self, ids: object) -> None:
        """Fly to the nearest orb and take it, pause and resume, then let the clock run out."""
        from .game import autopilot

        game = self.app.stack.top
        self.settle_auto(game)
        target = autopilot.nearest_orb(game)
        holds = autopilot.key_holds(game, target)
        first_key, first_frames = holds[0]
        self.hold(first_key, first_frames // 2)
        self.shot("game")
        self.game_shot_scale = game.scene_view.render_scale
        self.hold(first_key, first_frames - first_frames // 2)
        for key, frames in holds[1:]:
            self.hold(key, frames)
        self.collected = len(game.round.collected)
        if not self.collected:
            raise TourError(f"the tour flew to the orb at {target} but collected none")
        self.shot("game-orb-collected")
        self.tap(Key.ESCAPE)
        self.expect(ids.PAUSE, "Escape in the game")
        self.shot("pause")
        self.tap(Key.DOWN)  # past Settings to Back to menu, which asks first
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        self.expect(ids.PAUSE, "Back to menu in Pause")
        self.shot("pause-confirm")
        self.tap(Key.ESCAPE)  # keep playing: the question closes, the pause stays
        self.expect(ids.PAUSE, "Escape in the pause's question")
        self.tap(Key.ESCAPE)
        self.expect(ids.GAME, "Escape in Pause")
        self.wait_for(ids.RESULTS, "the clock running out")

    def settle_auto(self, game: object) -> None:
        """Let the Auto render scale settle before the game's screenshots.

        With a fresh configuration the render scale is Auto: on a slow machine it drops
        within a second or two, and what the player sees then (the orbs at a lower
        scale) is what the screenshots must show, not the first frames at scale 1.
        Runs frames, with no input, until the scale has held for two of Auto's
        windows (at most AUTO_SETTLE_MAX_FRAMES).
        """
        view = getattr(game, "scene_view", None)
        if view is None or view.render_scale_setting != "auto":
            return
        hold = 2 * view.auto_scale.window
        steady, last = 0, view.render_scale
        for _ in range(AUTO_SETTLE_MAX_FRAMES):
            self.app.run(frames=1)
            self.settle_frames += 1
            scale = view.render_scale
            steady = steady + 1 if scale == last else 0
            last = scale
            if (steady >= hold and view.auto_scale.changes) or steady >= 3 * hold:
                break
        self.auto_scale = last

    def wait_for(self, state_id: str, what: str) -> None:
        """Run frames until `state_id` is on top (TourError after MAX_WAIT_FRAMES)."""
        for _ in range(MAX_WAIT_FRAMES // 10):
            if self.top_id() == state_id:
                break
            self.app.run(frames=10)
        self.app.run(frames=SETTLE_FRAMES)
        self.expect(state_id, what)

    def results(self, ids: object) -> None:
        """Type a name for the high score, save it, and look at the table."""
        results = self.app.stack.top
        if getattr(results, "entering_name", False):
            self.type_text(TOUR_NAME)
            self.shot("results-name")
            self.tap(Key.RETURN)
        self.shot("results")
        self.tap(Key.DOWN)  # from Play again to High Scores
        self.tap(Key.RETURN)
        self.expect(ids.HIGHSCORES, "High Scores on the results")
        self.shot("highscores")
        self.tap(Key.ESCAPE)
        self.expect(ids.RESULTS, "Escape in High Scores")
        self.tap(Key.DOWN)  # Back to menu
        self.tap(Key.RETURN)
        self.expect(ids.MENU, "Back to menu on the results")

    def exit(self, ids: object) -> None:
        """Exit asks first; its Quit empties the stack and the application closes."""
        for _ in range(states_module("menu").MENU_ITEMS.index("Exit")):
            self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        self.expect(ids.MENU, "Exit in the menu")
        self.shot("menu-quit")
        self.tap(Key.LEFT)  # the question's focus is on Cancel: over to Quit
        self.tap(Key.RETURN)  # Quit


def _slug(title: str) -> str:
    return "-".join(title.lower().split()) or "tab"


__all__ = ["AUTO_SETTLE_MAX_FRAMES", "MAX_WAIT_FRAMES", "SETTLE_FRAMES", "TOUR_NAME",
           "TOUR_ROUND_SECONDS", "Tour", "TourError"]
