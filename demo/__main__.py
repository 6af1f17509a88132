"""The guikit demo game: play it, or render it offscreen.

With no display (or with --headless) the demo runs on SDL's offscreen driver
and plays a tour from Title to Exit with posted events, saving a screenshot of
every screen and printing where each went. With --frames or --screenshot it
runs that many frames of the title screen instead and saves the last one.
--theme draws the game with a theme file, reloaded whenever it is saved, or
with a bundled theme by name ("light"). --shots DIR saves and checks every
screen at every size in both themes (see demo/screens.py).
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
import typing
from pathlib import Path
from typing import TYPE_CHECKING

from guikit.errors import GLUnavailableError

if TYPE_CHECKING:
    from guikit.app import Application

OFFSCREEN_FRAMES = 180  # three seconds at 60 frames per second
MAX_SIDE = 16384  # guikit.event_guard.MAX_WINDOW_SIDE: most GL drivers' framebuffer limit
_VALUE_OPTIONS = ("--frames", "--screenshot", "--size", "--config-dir", "--tour-dir", "--theme",
                  "--fps-cap", "--shots")


class UsageError(Exception):
    """A command-line value the demo cannot use; the message names it."""


def parse_size(text: str) -> tuple[int, int]:
    """Parse "WIDTHxHEIGHT" (e.g. "1280x720") for argparse."""
    width, sep, height = text.strip().lower().partition("x")
    if not sep or not width.isdigit() or not height.isdigit():
        raise argparse.ArgumentTypeError(f"size must look like 1280x720, got {text!r}")
    size = int(width), int(height)
    if not all(1 <= side <= MAX_SIDE for side in size):
        raise argparse.ArgumentTypeError(
            f"size must be 1x1 to {MAX_SIDE}x{MAX_SIDE}, got {text!r}")
    return size


def parse_frames(text: str) -> int:
    """Parse a frame count for argparse: a whole number, at least 1."""
    try:
        frames = int(text)
    except ValueError:
        frames = 0
    if frames < 1:
        raise argparse.ArgumentTypeError(f"frames must be a whole number, 1 or more, got {text!r}")
    return frames


def parse_fps_cap(text: str) -> float:
    """Parse a frame cap for argparse: frames per second, 0 for none."""
    try:
        cap = float(text)
    except ValueError:
        cap = -1.0
    if not 0 <= cap <= 1000 or cap != cap:
        raise argparse.ArgumentTypeError(
            f"fps cap must be 0 (no cap) to 1000 frames per second, got {text!r}")
    return cap


def program_name() -> str:
    """How the user started the demo: "guikit-demo", or "python -m" and the package."""
    if Path(sys.argv[0]).name.startswith("guikit-demo"):
        return "guikit-demo"
    return f"python -m {__package__ or 'demo'}"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> typing.NoReturn:
        # One line naming the value, not the usage block: the user sees what to fix.
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=program_name(), description=__doc__,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--headless", action="store_true",
                        help="render offscreen (automatic when there is no display)")
    parser.add_argument("--frames", type=parse_frames, metavar="N",
                        help="run N frames of the title screen, then exit")
    parser.add_argument("--screenshot", type=Path, metavar="PATH",
                        help="save the last frame as a PNG (the folder must exist)")
    parser.add_argument("--size", type=parse_size, default=None, metavar="WxH",
                        help="window size (default 1280x720, or the resolution chosen "
                             "in Settings)")
    parser.add_argument("--config-dir", type=Path, metavar="DIR",
                        help="where key bindings and settings are saved "
                             "(default: the user config folder)")
    parser.add_argument("--no-vsync", action="store_true", help="do not wait for vsync")
    parser.add_argument("--fps-cap", type=parse_fps_cap, default=None, metavar="N",
                        help="the most frames a second when vsync is off or refused "
                             "(default: the display's refresh rate, or 60; 0 for none)")
    parser.add_argument("--shots", type=Path, metavar="DIR",
                        help="save a checked screenshot of every screen at six window "
                             "sizes in both themes into DIR, list any problem, then exit "
                             "(status 1 when there is one)")
    parser.add_argument("--tour-dir", type=Path, metavar="DIR",
                        help="where the offscreen tour saves its screenshots "
                             "(default: guikit-demo-tour in the temporary folder)")
    parser.add_argument("--theme", metavar="PATH|NAME",
                        help="draw the widgets with this theme file, reloaded whenever it is "
                             "saved, or a bundled theme by name (light, default)")
    return parser


def join_dash_values(argv: list[str]) -> list[str]:
    """Write "--size -5x3" as "--size=-5x3", so argparse reads the value as the option's.

    argparse takes any word starting with "-" for an option and would say only
    "expected one argument"; joined, the value reaches its check, which names it.
    """
    joined: list[str] = []
    words = iter(argv)
    for word in words:
        if word in _VALUE_OPTIONS:
            value = next(words, None)
            if value is not None and value.startswith("-") and value not in _VALUE_OPTIONS:
                joined.append(f"{word}={value}")
                continue
            joined.append(word)
            if value is not None:
                joined.append(value)
        else:
            joined.append(word)
    return joined


def _check_can_write_in(folder: Path, what: str) -> None:
    """Raise UsageError unless a file can be made in `folder` (made and removed unseen)."""
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        raise UsageError(f"{what}: cannot write in {str(folder)!r} "
                         f"({error.strerror or error})") from None


def check_screenshot_path(path: Path) -> None:
    """The screenshot must be a file in an existing folder the demo can write in."""
    if path.is_dir():
        raise UsageError(f"--screenshot: {str(path)!r} is a folder; give a file name")
    folder = path.parent
    if not folder.is_dir():
        raise UsageError(f"--screenshot: the folder {str(folder)!r} does not exist")
    _check_can_write_in(folder, "--screenshot")


def check_output_folder(path: Path, option: str) -> None:
    """`path` is a folder or can be made one, and files can be written in it."""
    if path.exists() and not path.is_dir():
        raise UsageError(f"{option}: {str(path)!r} is not a folder")
    existing = path
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise UsageError(f"{option}: {str(existing)!r} is not a folder")
    _check_can_write_in(existing, option)


def check_arguments(args: argparse.Namespace) -> None:
    """Check the paths before any window opens, so a bad one costs nothing and writes nothing."""
    if args.screenshot is not None:
        check_screenshot_path(args.screenshot)
    if args.tour_dir is not None:
        check_output_folder(args.tour_dir, "--tour-dir")
    if args.shots is not None:
        check_output_folder(args.shots, "--shots")
    if args.config_dir is not None and args.config_dir.exists() and not args.config_dir.is_dir():
        raise UsageError(f"--config-dir: {str(args.config_dir)!r} is not a folder")
    if args.theme is not None:
        check_theme(args.theme)


def bundled_theme_name(value: str) -> str | None:
    """`value` when it names a bundled theme and no file of that name is here, else None."""
    from guikit.theme import Theme

    if value in Theme.builtin_names() and not Path(value).exists():
        return value
    return None


def check_theme(value: str) -> None:
    """A theme file must load now: a broken one is one line naming the file, not a window."""
    if bundled_theme_name(value) is not None:
        return
    from guikit.theme import Theme

    from ._layout import states_module

    states_module("look")  # the demo's own [demo] section is known before the file is read

    try:
        Theme.load(value)
    except FileNotFoundError:
        raise UsageError(f"--theme: no theme file {value!r} (bundled themes: "
                         f"{', '.join(Theme.builtin_names())})") from None
    except (OSError, ValueError) as error:  # ThemeError is a ValueError naming the file
        text = " ".join(str(error).split())  # one line, whatever the parser said
        raise UsageError(f"--theme: {text}") from None


def apply_theme(app: Application, value: str) -> None:
    """Draw `app` with the bundled theme `value`, or watch the theme file `value`."""
    name = bundled_theme_name(value)
    if name is not None:
        from guikit.theme import Theme

        app.renderer.theme = Theme.builtin(name)
    else:
        app.watch_theme(value)  # a later broken save keeps the last good theme, logged once


def main(argv: list[str] | None = None) -> int:
    """Run the demo; returns the process exit code (2 for a bad command line)."""
    parser = build_parser()
    args = parser.parse_args(join_dash_values(sys.argv[1:] if argv is None else list(argv)))
    try:
        check_arguments(args)
    except UsageError as error:
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 2
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("OpenGL").setLevel(logging.WARNING)  # its INFO lines are for its developers
    if args.shots is not None:
        from .screens import shoot

        try:
            return shoot(args.shots)
        except GLUnavailableError as error:
            print(f"guikit demo: {error}", file=sys.stderr)
            return 1
    from guikit.backends.sdl import choose_video_driver

    headless = choose_video_driver(True if args.headless else None) == "offscreen"
    if headless and not args.headless:
        print("no display found: running offscreen")
    tour = headless and args.frames is None and args.screenshot is None
    config_dir = args.config_dir
    if tour and config_dir is None:
        # The tour rebinds a key; it must not rewrite the player's own settings.
        config_dir = Path(tempfile.mkdtemp(prefix="guikit-demo-config-"))
    try:
        from . import build_app

        if tour:
            play_language_tour(args.tour_dir, config_dir)
        app = build_app(headless=True if headless else None, size=args.size,
                        config_dir=config_dir, vsync=not args.no_vsync and not headless,
                        fps_cap=args.fps_cap)
    except GLUnavailableError as error:
        print(f"guikit demo: {error}", file=sys.stderr)
        return 1
    with app:
        try:
            if args.theme is not None:
                apply_theme(app, args.theme)
            if tour:
                play_tour(app, args.tour_dir)
            else:
                run(app, args, headless)
        except UsageError as error:  # e.g. the screenshot folder went away while running
            print(f"{parser.prog}: error: {error}", file=sys.stderr)
            return 2
    return 0


def play_tour(app: Application, tour_dir: Path | None) -> None:
    """Play Title to Exit with posted events, printing each screenshot's path."""
    from .tour import Tour

    out_dir = tour_dir or Path(tempfile.gettempdir()) / "guikit-demo-tour"
    print(f"playing the tour offscreen; screenshots go to {out_dir}")
    try:
        Tour(app, out_dir, report=lambda path: print(f"screenshot: {path}")).play()
    except OSError as error:
        raise UsageError(f"--tour-dir: cannot write in {str(out_dir)!r} "
                         f"({error.strerror or error})") from None


def play_language_tour(tour_dir: Path | None, config_dir: Path) -> None:
    """The menu, Settings and the HUD in English, German, Arabic and Japanese at 1280x720
    and 320x180, checked and saved in ``<tour dir>/languages``, printing each path.

    It runs in an application of its own, opened at the largest size (an offscreen
    window draws no larger than it was opened), and closed before the tour's.
    """
    from . import build_app
    from .tour import LANGUAGE_SHOTS, Tour

    out_dir = tour_dir or Path(tempfile.gettempdir()) / "guikit-demo-tour"
    largest = max(LANGUAGE_SHOTS[1], key=lambda size: size[0] * size[1])
    with build_app(headless=True, size=largest, config_dir=config_dir, vsync=False) as app:
        try:
            Tour(app, out_dir,
                 report=lambda path: print(f"language screenshot: {path}")).languages()
        except OSError as error:
            raise UsageError(f"--tour-dir: cannot write in {str(out_dir)!r} "
                             f"({error.strerror or error})") from None


def run(app: Application, args: argparse.Namespace, headless: bool) -> None:
    """Play with a real keyboard, or run --frames frames and save --screenshot."""
    frames = args.frames if args.frames is not None else (OFFSCREEN_FRAMES if headless else None)
    screenshot = args.screenshot
    if headless and screenshot is None:
        screenshot = Path(tempfile.gettempdir()) / "guikit-demo.png"
    app.run(frames=frames)
    if screenshot is not None and app.is_running:
        try:
            saved = app.screenshot(screenshot)
        except OSError as error:
            raise UsageError(f"--screenshot: cannot write {str(screenshot)!r} "
                             f"({error.strerror or error})") from None
        print(f"screenshot: {saved}")


if __name__ == "__main__":
    sys.exit(main())
