"""What bench/label_change.py and bench/text_shaping.py share: one changing Label.

Both measure one Label (a HUD readout of about 30 characters, its number changing)
in guikit and in pygame_gui, each library in its own worker process, in alternating
rounds; this module holds the readouts, the fonts, the window and pygame_gui set-up,
and the worker plumbing (a script runs itself with ``--worker guikit|pygame_gui``
and prints one JSON line).

The label's font is the shipped DejaVu Sans with the shipped Noto Sans CJK JP
subset as its fallback (passed explicitly, so a guikit whose default font has no
fallbacks, as the code before HarfBuzz shaping, draws the same glyphs).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
WIDTH, HEIGHT = 640, 360
FONTS = ROOT / "guikit" / "data" / "fonts"
SCRIPTS = {
    "latin": "Score: {n:05d}  Time: 01:{s:02d}.4",
    "arabic": "النقاط: {n:05d}  الوقت: 01:{s:02d}",
    "japanese": "スコア: {n:05d}  時間: 01:{s:02d}.4",
}
"""The readout in each script; `text(script, number)` fills it in."""


def text(script: str, number: int) -> str:
    """The readout of `script` showing `number` (and a clock from it)."""
    return SCRIPTS[script].format(n=number % 100000, s=number % 60)


def median_ms(samples: list[float]) -> float:
    """The median of seconds, in milliseconds."""
    return statistics.median(samples) * 1000.0


def open_guikit(root: Path) -> tuple[Any, Any]:
    """Put the guikit found at `root` first on the path, open a hidden GL window on SDL's
    offscreen driver, and return (window, the label's font)."""
    sys.path.insert(0, str(root))
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
    window.make_current()
    from guikit.text import Font

    cjk = Font(FONTS / "NotoSansCJKjp-Subset.otf")
    return window, Font(FONTS / "DejaVuSans.ttf", fallbacks=[cjk])


def open_pygame_gui() -> tuple[Any, Any, Any]:
    """Start pygame on SDL's offscreen and dummy drivers; (pygame, pygame_gui, screen)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    return pygame, pygame_gui, pygame.display.set_mode((WIDTH, HEIGHT))


def pygame_gui_label(pygame: Any, pygame_gui: Any, script: str) -> tuple[Any, Any]:
    """A UIManager and its UILabel showing the readout of `script` at 0: (manager, label)."""
    manager = pygame_gui.UIManager((WIDTH, HEIGHT))
    label = pygame_gui.elements.UILabel(pygame.Rect(40, 40, 400, 28), text(script, 0),
                                        manager=manager)
    return manager, label


def worker_arguments(parser: argparse.ArgumentParser) -> None:
    """The hidden arguments a script runs its workers with."""
    parser.add_argument("--worker", choices=["guikit", "pygame_gui"], help=argparse.SUPPRESS)
    parser.add_argument("--root", type=Path, default=ROOT, help=argparse.SUPPRESS)


def spawn(script: str, kind: str, arguments: list[str], root: Path | None = None) -> dict:
    """Run `script` as a `kind` worker (with `arguments`, and the guikit at `root`) and
    return the JSON it printed last.

    Raises:
        SystemExit: with the worker's error output when it failed.
    """
    command = [sys.executable, script, "--worker", kind, *arguments]
    if root is not None:
        command += ["--root", str(root)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker failed:\n{done.stderr}")
    result: dict = json.loads(done.stdout.strip().splitlines()[-1])
    return result


def alternate(script: str, arguments: list[str], rounds: int,
              baseline: Path | None) -> tuple[list[dict], list[dict], list[dict], list[float]]:
    """`rounds` alternating rounds of `script`'s workers: pygame_gui, then the guikit at
    `baseline` (when given), then this guikit.

    Returns:
        (this guikit's runs, pygame_gui's, the baseline's (empty without one), the
        1-minute load average at the start of each round).
    """
    ours: list[dict] = []
    peers: list[dict] = []
    bases: list[dict] = []
    loads: list[float] = []
    for _ in range(rounds):
        loads.append(os.getloadavg()[0])
        peers.append(spawn(script, "pygame_gui", arguments))
        if baseline is not None:
            bases.append(spawn(script, "guikit", arguments, baseline.resolve()))
        ours.append(spawn(script, "guikit", arguments))
    return ours, peers, bases, loads

