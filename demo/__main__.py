"""`python -m demo`: play the guikit demo, or render it offscreen.

With no display (or with --headless) the demo runs on SDL's offscreen driver
and plays a tour from Title to Exit with posted events, saving a screenshot of
every screen and printing where each went. With --frames or --screenshot it
runs that many frames of the title screen instead and saves the last one.
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

from guikit.errors import GLUnavailableError

if TYPE_CHECKING:
    from guikit.app import Application

OFFSCREEN_FRAMES = 180  # three seconds at 60 frames per second


def parse_size(text: str) -> tuple[int, int]:
    """Parse "WIDTHxHEIGHT" (e.g. "1280x720") for argparse."""
    width, sep, height = text.lower().partition("x")
    if not sep or not width.isdigit() or not height.isdigit() or int(width) < 1 or int(height) < 1:
        raise argparse.ArgumentTypeError(f"size must look like 1280x720, got {text!r}")
    return int(width), int(height)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m demo", description=__doc__)
    parser.add_argument("--headless", action="store_true",
                        help="render offscreen (automatic when there is no display)")
    parser.add_argument("--frames", type=int, metavar="N", help="run N frames, then exit")
    parser.add_argument("--screenshot", type=Path, metavar="PATH",
                        help="save the last frame as a PNG")
    parser.add_argument("--size", type=parse_size, default=(1280, 720), metavar="WxH",
                        help="window size (default 1280x720)")
    parser.add_argument("--config-dir", type=Path, metavar="DIR",
                        help="where key bindings are saved (default: the user config folder)")
    parser.add_argument("--no-vsync", action="store_true", help="do not wait for vsync")
    parser.add_argument("--tour-dir", type=Path, metavar="DIR",
                        help="where the offscreen tour saves its screenshots "
                             "(default: guikit-demo-tour in the temporary folder)")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the demo; returns the process exit code."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("OpenGL").setLevel(logging.WARNING)  # its INFO lines are for its developers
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

        app = build_app(headless=True if headless else None, size=args.size,
                        config_dir=config_dir, vsync=not args.no_vsync and not headless)
    except GLUnavailableError as error:
        print(f"guikit demo: {error}", file=sys.stderr)
        return 1
    with app:
        if tour:
            play_tour(app, args.tour_dir)
        else:
            run(app, args, headless)
    return 0


def play_tour(app: Application, tour_dir: Path | None) -> None:
    """Play Title to Exit with posted events, printing each screenshot's path."""
    from .tour import Tour

    out_dir = tour_dir or Path(tempfile.gettempdir()) / "guikit-demo-tour"
    print(f"playing the tour offscreen; screenshots go to {out_dir}")
    Tour(app, out_dir, report=lambda path: print(f"screenshot: {path}")).play()


def run(app: Application, args: argparse.Namespace, headless: bool) -> None:
    """Play with a real keyboard, or run --frames frames and save --screenshot."""
    frames = args.frames if args.frames is not None else (OFFSCREEN_FRAMES if headless else None)
    screenshot = args.screenshot
    if headless and screenshot is None:
        screenshot = Path(tempfile.gettempdir()) / "guikit-demo.png"
    app.run(frames=frames)
    if screenshot is not None and app.is_running:
        print(f"screenshot: {app.screenshot(screenshot)}")


if __name__ == "__main__":
    sys.exit(main())
