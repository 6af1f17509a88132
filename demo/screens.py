"""Every screen of the demo, at every window size and in every bundled theme, looked at as a player.

`show(app, name)` puts an application into one of `SCREENS` (Title, Menu, High
Scores, each Settings tab, the game, the game with its debug view and readout,
Pause and its question, Results with and without a name entry, the Exit
question), filled with the longest content it can hold (sixteen-letter names, a
full table, three result lines). `look_at` then checks it with
`guikit.screencheck`: the widget boxes and everything drawn, and, on request,
the pixels of a real GL frame, saved as a PNG.

A new screen is one entry in `SCREENS` (a function that reaches it); a new
language or theme runs through the same checks. From the command line::

    python -m demo --shots DIR          # every screen x size x theme, PNGs in DIR
    python -m demo.screens DIR [--sizes 320x180,1280x720] [--themes light] [--screens menu]

Both print every problem and exit 1 when there is one.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from guikit import i18n
from guikit.events import Key, KeyPressed, KeyReleased

from ._layout import states_module

if TYPE_CHECKING:
    import numpy as np

    from guikit.app import Application

SIZES: tuple[tuple[int, int], ...] = ((320, 180), (640, 360), (900, 500), (1280, 720),
                                      (1920, 1080), (3840, 2160))
"""The window sizes every screen is looked at: the smallest the demo supports to 4K."""
PORTRAIT_SIZES: tuple[tuple[int, int], ...] = ((360, 640), (320, 480))
"""Portrait windows (a phone's shape, a window dragged narrow) every screen is looked at
too, at 100%: far narrower than the 16:9 design, its headings, buttons and Settings rows
must keep within the width."""
THEMES = ("default", "light", "high_contrast")
"""The bundled themes (high_contrast: the Accessibility tab's)."""
LANGUAGES = ("en", "de", "ar", "ja", "pseudo")
"""The languages every screen is looked at in: the demo's four, and pseudolocalized English
(about 40% longer and accented, to find text a longer language would cut off)."""
LONG_NAME = "WWWWWWWWWWWWWWWW"
"""A name as wide as a name gets: sixteen of the widest letter."""
LONG_NOTES = ("Took the knot orb first, then both corners; next time try the pedestal "
              "route, it looks shorter\nand remember the one above the sphere")
"""Notes longer than the High Scores screen shows of them."""
SETTLE_FRAMES = 3
"""GL frames run before a screenshot (the layout, the fonts' atlas and Auto's first step)."""
GAME_RENDER_SCALE = 0.5
"""The 3D scale the game screens are looked at with: the floor Auto drops to for SSAO
(the scale a player on a slow machine sees, and cheap enough to draw at 4K)."""


# -- reaching each screen ---------------------------------------------------------------------


def _tap(app: Application, key: Key) -> None:
    """A key pressed and let go, handled now (as the Application would hand them over)."""
    app.stack.handle_event(KeyPressed(key))
    app.stack.handle_event(KeyReleased(key))


def _start(app: Application, *ids: str) -> Any:
    stack: Any = app.stack
    stack.clear()
    stack.apply_pending_changes()
    for state_id in ids:
        stack.push(state_id)
    stack.apply_pending_changes()
    return stack.top


def _full_table(app: Application, rows: int) -> Any:
    from .game import highscores

    table = highscores.HighScoreTable()
    for index in range(rows):
        table.add(LONG_NAME, 9990 - 10 * index, 88.0, 11)
    app.context.highscores = table
    return table


def _results(app: Application, *, name_entry: bool) -> Any:
    from .game import objective

    _full_table(app, 9)
    app.context.player_name = LONG_NAME
    app.context.last_result = objective.RoundResult(99999, 90.0, 11, 11, True, 900)
    results = _start(app, states_module().RESULTS)
    if not name_entry:
        results.submit_name()
    return results


def _settings(index: int) -> Callable[[Application], Any]:
    def reach(app: Application) -> Any:
        settings = _start(app, states_module().MENU, states_module().SETTINGS)
        settings.tabs.selected_index = index
        _show_widest_options(settings)
        return settings
    return reach


def _show_widest_options(settings: Any) -> None:
    """Each Selector of Settings shows its widest option (pseudo's "Baked (texture)"),
    quietly (the setting stays as it was), again after every layout: a layout shows the
    settings again (GraphicsPage.refresh), and every check lays the screen out. Each goes
    back to its setting's option first, so that showing the setting changes nothing."""
    from guikit import Selector

    selectors = [control for page in (settings.graphics, settings.audio,
                                      settings.accessibility)
                 for control in page.controls.values() if isinstance(control, Selector)]
    settings_indices = {selector: selector.index for selector in selectors}
    layout_for = settings.layout_for

    def widest() -> None:
        for selector in selectors:
            settings_indices[selector] = selector.index
            style = selector.layout_theme.style_for(selector)
            widths = [style.font.measure(str(option), style.text_size)[0]
                      for option in selector.options]
            _quietly(selector, widths.index(max(widths)))

    def laid_out_widest(size: tuple[int, int]) -> None:
        for selector in selectors:
            _quietly(selector, settings_indices[selector])
        layout_for(size)
        widest()

    settings.layout_for = laid_out_widest
    widest()


def _quietly(selector: Any, index: int) -> None:
    """Select `index` without calling the selector's on_change."""
    callback, selector.on_change = selector.on_change, None
    try:
        selector.index = index
    finally:
        selector.on_change = callback


def _game(app: Application, *, debug: bool = False) -> Any:
    ids = states_module()
    game = _start(app, ids.GAME)
    game.scene_view.set_render_scale(GAME_RENDER_SCALE)
    if debug:
        game.scene_view.readout_visible = True
        game.scene_view.debug_step = 1  # the ambient view, in its corner
    return game


def _intro(app: Application) -> Any:
    intro = _start(app, states_module().INTRO)
    intro.text.visible_characters = 60  # typing its first paragraph
    return intro


def _question(app: Application, owner: Any, button: str) -> Any:
    owner.buttons[button].grab_focus()
    _tap(app, Key.RETURN)
    return owner


def _screens() -> dict[str, Callable[[Application], Any]]:
    ids = states_module()

    def title(app: Application) -> Any:
        return _start(app, ids.TITLE)

    def menu(app: Application) -> Any:
        return _start(app, ids.MENU)

    def highscores(app: Application) -> Any:
        table = _full_table(app, 10)
        app.context.last_entry = table.set_notes(table.entries[3], LONG_NOTES)
        return _start(app, ids.MENU, ids.HIGHSCORES)

    def pause(app: Application) -> Any:
        game = _game(app, debug=True)  # the HUD at its fullest: readout on, a "+250" flash
        game.hud.flash("+250")
        stack: Any = app.stack
        stack.push(ids.PAUSE)
        stack.apply_pending_changes()
        return stack.top

    return {
        "title": title,
        "menu": menu,
        "highscores": highscores,
        "howtoplay": lambda app: _start(app, ids.MENU, ids.HOWTOPLAY),
        "intro": _intro,
        "settings-controls": _settings(0),
        "settings-graphics": _settings(1),
        "settings-audio": _settings(2),
        "settings-accessibility": _settings(3),
        "game": _game,
        "game-debug": lambda app: _game(app, debug=True),
        "pause": pause,
        "pause-question": lambda app: _question(app, pause(app), "Back to menu"),
        "results-name": lambda app: _results(app, name_entry=True),
        "results": lambda app: _results(app, name_entry=False),
        "exit-question": lambda app: _question(app, menu(app), "Exit"),
    }


SCREENS: tuple[str, ...] = tuple(_screens())
"""The names of every screen `show` can reach."""


def show(app: Application, name: str) -> Any:
    """Put `app` into screen `name` (one of SCREENS); returns the state on top.

    Raises:
        KeyError: naming the screen and the known ones.
    """
    screens = _screens()
    if name not in screens:
        raise KeyError(f"no screen {name!r}; the screens are {', '.join(screens)}")
    return screens[name](app)


def is_game(name: str) -> bool:
    """Whether the screen shows the 3D view (its edges are the scene, not a background)."""
    return name.startswith(("game", "pause"))


# -- looking at one -----------------------------------------------------------------------------


def visible_states(stack: Any) -> list[Any]:
    """The states drawn, bottom first: from the topmost opaque one up (as StateStack.draw)."""
    states = list(stack.states)
    first = max((i for i, state in enumerate(states) if state.opaque), default=0)
    return states[first:]


def screen_layers(stack: Any) -> list[Any]:
    """The screencheck layers of the states drawn: their widget roots, popups and extras."""
    from guikit.screencheck import layers_of

    layers = []
    for state in visible_states(stack):
        roots = state.widget_roots() if hasattr(state, "widget_roots") else []
        extra = state.drawn_extras() if hasattr(state, "drawn_extras") else {}
        scene = state.scene_extras() if hasattr(state, "scene_extras") else {}
        layers += layers_of(state.state_id, roots, extra=extra, scene=scene)
    return layers


def probe(app: Application, size: tuple[int, int]) -> tuple[list[str], Any]:
    """The problems of the screen shown at `size`, from its boxes and its drawing (no GL).

    The application's own window keeps its size: only the layout and the drawing are
    done at `size`, so a size is checked in milliseconds.
    """
    from guikit.screencheck import ProbeRenderer, find_problems

    width, height = app.context.window_size
    before = (int(width), int(height))
    _resized(app, (int(size[0]), int(size[1])))
    try:
        renderer = ProbeRenderer(size, theme=app.renderer.theme)
        renderer.begin_frame(*size)
        for state in visible_states(app.stack):
            renderer.layer = state.state_id
            state.draw(renderer)
        renderer.end_frame()
        return find_problems(screen_layers(app.stack), size, drawn=renderer.drawn), renderer
    finally:
        if before != tuple(size):
            _resized(app, before)


def _resized(app: Application, size: tuple[int, int]) -> None:
    """What the Application does with a Resized: the context's size, then the states."""
    from guikit.events import Resized

    app.context.window_size = size
    app.stack.handle_event(Resized(*size))


def largest(sizes: Iterable[tuple[int, int]]) -> tuple[int, int]:
    """The size to open the window at for looking at `sizes`.

    SDL's offscreen driver draws into a surface made with the window and never grows
    it: a window opened small and resized larger draws only its first size. Opened at
    the largest size, every smaller one is drawn (into its bottom-left part, which is
    what a frame's read gives back).
    """
    sizes = list(sizes)
    return max(w for w, _ in sizes), max(h for _, h in sizes)


def resize(app: Application, size: tuple[int, int]) -> None:
    """Give the window `size` (a Resized reaches the states, as from a player's drag)."""
    if tuple(app.size) != tuple(size):
        app.window.resize(*size)
    app.run(frames=1)
    app.context.window_size = tuple(app.size)


def frame(app: Application) -> np.ndarray:
    """The window as drawn now (RGBA, row 0 at the top), after `SETTLE_FRAMES` frames."""
    app.run(frames=SETTLE_FRAMES)
    return app.read_frame()


def background_frame(app: Application, veils: Sequence[Any] = ()) -> np.ndarray:
    """The screens' background alone, at the window's size, in the theme drawn now, with
    the window-wide fills (`veils`: Drawn fills, a dialog's backdrop) over it."""
    from OpenGL import GL

    from guikit.gl import Framebuffer, read_pixels

    look = states_module("look")
    width, height = app.size
    Framebuffer.use_default(width, height)
    GL.glClearColor(*app.clear_color)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    renderer = app.renderer
    renderer.begin_frame(width, height)
    look.draw_background(renderer, width, height, look.colors(app.context))
    for veil in veils:
        renderer.fill_rect(veil.rect, veil.color)
    renderer.end_frame()
    GL.glFinish()
    return read_pixels(0, 0, width, height)


def view_problems(image: np.ndarray, drawn: Sequence[Any]) -> list[str]:
    """The 3D view must show: flat where no widget is drawn (black under a pause, say) is
    a problem.

    The scene's columns, floor and sky differ by far more than the limit; the pixels
    looked at are those no widget, text or panel covers. The window-wide veils over the
    view (the pause's, a dialog's backdrop) each shrink its contrast by their opacity, so
    the spread is judged as the view's own, with the veils taken off: under two veils at
    320x180 and 200% only strips of sky and floor show, 11 levels apart on screen, 50
    in the view.
    """
    import numpy as np

    from guikit.screencheck import veils

    height, width = image.shape[:2]
    free = np.ones((height, width), bool)
    window_wide = veils(drawn, (width, height))
    for index, item in enumerate(drawn):
        if index in window_wide:
            continue
        x, y, w, h = item.rect
        free[max(0, int(y)): max(0, int(y + h + 1)), max(0, int(x)): max(0, int(x + w + 1))] = 0
    luminance = image[..., :3][free].astype(np.float64) @ np.array([0.2126, 0.7152, 0.0722])
    if luminance.size < 100:
        return []
    shown = 1.0  # how much of the view's contrast comes through the veils
    for index in window_wide:
        color = drawn[index].color
        shown *= 1.0 - (color[3] if color is not None else 0.0)
    spread = float(np.percentile(luminance, 95) - np.percentile(luminance, 5))
    spread /= max(shown, 0.05)  # a veil nearly opaque hides the view on purpose: no more
    if spread < 12.0:
        return [f"pixels: the 3D view does not show (where no widget is, the view spans "
                f"only {spread:.0f} levels of brightness under its veils)"]
    return []


def set_theme(app: Application, theme: str) -> None:
    """Draw with a bundled theme by name."""
    from guikit.theme import Theme

    app.renderer.theme = Theme.builtin(theme)


@dataclass
class Look:
    """What looking at one screen found.

    Attributes:
        name, size, theme, language: which screen, at which size, in which theme and
            language.
        problems: every problem, one line each ([] when it looks right).
        shot: the screenshot's path, when one was saved.
    """

    name: str
    size: tuple[int, int]
    theme: str
    problems: list[str] = field(default_factory=list)
    shot: Path | None = None
    language: str = "en"

    @property
    def label(self) -> str:
        where = f"{self.name} at {self.size[0]}x{self.size[1]}, {self.theme} theme"
        return where if self.language == "en" else f"{where}, in {self.language}"


def look_at(app: Application, name: str, size: tuple[int, int], theme: str = "default", *,
            pixels: bool = False, shots: Path | None = None, language: str = "en") -> Look:
    """Show screen `name` at `size` in `theme` and check it.

    Args:
        app: an application from `demo.build_app` (its own configuration folder).
        name: one of SCREENS.
        size: the window size.
        theme: a bundled theme.
        pixels: also draw it with GL at that size and check the frame's pixels (the
            edge band against the background, and each text's contrast).
        shots: save the GL frame there as ``<name>-<W>x<H>-<theme>.png`` (implies pixels;
            ``<name>-<W>x<H>-<theme>-<language>.png`` in a language other than English).
        language: the language the screen is shown in (one of LANGUAGES); the app is
            left in it.

    Returns:
        The Look, its problems prefixed with the screen, size, theme and language.
    """
    from guikit.screencheck import default_margin, edge_problems, legibility_problems, veils

    set_theme(app, theme)
    i18n.set_language(language)
    result = Look(name, (int(size[0]), int(size[1])), theme, language=language)
    if pixels or shots is not None:
        resize(app, size)
        show(app, name)
        image = frame(app)
        problems, drawing = probe(app, size)  # after the frame: what it showed (a blink)
        if not is_game(name):
            reference = background_frame(app, [drawing.drawn[i] for i in veils(drawing.drawn,
                                                                                size)])
            problems += edge_problems(image, reference, default_margin(size))
        else:
            problems += view_problems(image, drawing.drawn)
        problems += legibility_problems(image, drawing.drawn)
        if shots is not None:
            from guikit.imageio import save_png

            Path(shots).mkdir(parents=True, exist_ok=True)
            image[:, :, 3] = 255
            suffix = "" if language == "en" else f"-{language}"
            result.shot = save_png(
                Path(shots) / f"{name}-{size[0]}x{size[1]}-{theme}{suffix}.png", image)
    else:
        show(app, name)
        problems, _ = probe(app, size)
    result.problems = [f"{result.label}: {problem}" for problem in problems]
    return result


def look_at_all(app: Application, *, screens: Iterable[str] = SCREENS,
                sizes: Iterable[tuple[int, int]] = SIZES, themes: Iterable[str] = THEMES,
                pixels: bool = False, shots: Path | None = None,
                report: Callable[[Look], None] | None = None,
                languages: Iterable[str] = ("en",)) -> list[Look]:
    """`look_at` every screen x size x theme x language; each Look is reported as it comes."""
    looks = []
    for language in languages:
        for theme in themes:
            for size in sizes:
                for name in screens:
                    result = look_at(app, name, size, theme, pixels=pixels, shots=shots,
                                     language=language)
                    looks.append(result)
                    if report is not None:
                        report(result)
    i18n.set_language("en")
    return looks


def parse_sizes(text: str) -> tuple[tuple[int, int], ...]:
    """ "320x180,1280x720" as ((320, 180), (1280, 720))."""
    sizes = []
    for part in text.split(","):
        width, _, height = part.strip().lower().partition("x")
        sizes.append((int(width), int(height)))
    return tuple(sizes)


def main(argv: Sequence[str] | None = None) -> int:
    """`python -m demo.screens DIR`: save and check every screen; 1 when one has a problem."""
    parser = argparse.ArgumentParser(prog="python -m demo.screens", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("shots", type=Path, help="where the PNGs go")
    parser.add_argument("--sizes", type=parse_sizes, default=SIZES)
    parser.add_argument("--themes", type=lambda t: tuple(t.split(",")), default=THEMES)
    parser.add_argument("--screens", type=lambda t: tuple(t.split(",")), default=SCREENS)
    parser.add_argument("--languages", type=lambda t: tuple(t.split(",")), default=("en",),
                        help=f"comma-separated, of {','.join(LANGUAGES)} (default: en)")
    args = parser.parse_args(argv)
    return shoot(args.shots, screens=args.screens, sizes=args.sizes, themes=args.themes,
                 languages=args.languages)


def shoot(shots: Path, *, screens: Iterable[str] = SCREENS,
          sizes: Iterable[tuple[int, int]] = SIZES, themes: Iterable[str] = THEMES,
          languages: Iterable[str] = ("en",)) -> int:
    """Save every screen x size x theme x language into `shots`, checked; prints each
    problem."""
    import os
    import tempfile

    from . import build_app

    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    problems = 0

    def report(result: Look) -> None:
        nonlocal problems
        problems += len(result.problems)
        print(f"{result.shot}: {'ok' if not result.problems else 'PROBLEMS'}")
        for line in result.problems:
            print(f"  {line}")

    sizes = tuple(sizes)
    with tempfile.TemporaryDirectory(prefix="guikit-demo-shots-") as config:
        app = build_app(headless=True, size=largest(sizes), config_dir=config, vsync=False)
        with app:
            look_at_all(app, screens=screens, sizes=sizes, themes=themes, shots=shots,
                        report=report, languages=languages)
    print(f"{problems} problem(s)")
    return 1 if problems else 0


__all__ = ["GAME_RENDER_SCALE", "LANGUAGES", "LONG_NAME", "PORTRAIT_SIZES", "SCREENS", "SIZES",
           "THEMES", "Look", "background_frame", "frame", "is_game", "largest", "look_at",
           "look_at_all", "main", "probe", "resize", "screen_layers", "set_theme", "shoot",
           "show", "view_problems", "visible_states"]


if __name__ == "__main__":
    sys.exit(main())
