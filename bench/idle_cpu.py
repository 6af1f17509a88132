"""Idle CPU of the demo's Title, Menu and Pause screens, with and without the frame cap.

An idle screen (nobody presses anything) should leave the CPU alone. With vsync
the swap waits for the display; without it (off, or refused by the driver, as
llvmpipe under Xvfb does) only the frame cap keeps the loop from redrawing as
fast as it can. This runs the real Application offscreen (where the swap never
waits, the refused-vsync case) at 1280x720, each screen for `--seconds`, and
reports the process's CPU time over wall time (llvmpipe's rasteriser threads
are in the process, so they count) for the loop as it was (no cap, every frame
drawn), with the cap at 60 fps alone, and with the cap and unchanged frames
skipped (the default).

The peer is pygame_gui 0.6 on pygame-ce: a menu of four buttons, idle, with
`clock.tick(60)` (pygame_gui's own way to cap), run in its own process (pygame
and pysdl2 must not share one), in the same invocation, rounds alternating.

Run:  python bench/idle_cpu.py [--seconds 4] [--rounds 3] [--size 1280x720]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

SCREENS = ("title", "menu", "pause")


def measure_guikit(screen: str, cap: float, seconds: float, size: tuple[int, int],
                   every_frame: bool) -> tuple[float, float, float]:
    """(CPU share, 1.0 = one core; loops a second; frames drawn a second) of `screen`
    left idle for `seconds`; `every_frame` draws even the frames where nothing changed."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from demo import build_app, screens

    with tempfile.TemporaryDirectory() as config:
        app = build_app(headless=True, size=size, config_dir=config, vsync=False, fps_cap=cap)
        with app:
            app.fixed_step_per_frame = False  # follow the clock, as on screen
            app.redraw_when_idle = every_frame
            if screen == "pause":  # as a player pauses: a fresh game (Auto scale), Escape
                screens.show(app, "game")
                app.stack.top.scene_view.set_render_scale("auto")
                app.run(frames=30)
                app.stack.push("pause")
                app.stack.apply_pending_changes()
            else:
                screens.show(app, screen)
            app.run(frames=30)  # past the first frames (GL objects, the pause's frozen frame)
            frames, drawn = app.frames, app.frames_drawn
            wall, cpu = time.perf_counter(), time.process_time()
            deadline = wall + seconds
            while time.perf_counter() < deadline:
                app.run(frames=10)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            rate, drawn = (app.frames - frames) / wall, (app.frames_drawn - drawn) / wall
    return cpu / wall, rate, drawn


PEER = r"""
import json, os, sys, time
os.environ["SDL_VIDEODRIVER"] = "offscreen"
import pygame, pygame_gui
seconds, width, height = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
pygame.init()
screen = pygame.display.set_mode((width, height))
manager = pygame_gui.UIManager((width, height))
for row, text in enumerate(("Play", "High Scores", "Settings", "Exit")):
    pygame_gui.elements.UIButton(pygame.Rect(width // 2 - 150, height // 3 + 68 * row, 300, 52),
                                 text, manager)
clock = pygame.time.Clock()
def frame():
    dt = clock.tick(60) / 1000.0
    for event in pygame.event.get():
        manager.process_events(event)
    manager.update(dt)
    screen.fill((20, 22, 34))
    manager.draw_ui(screen)
    pygame.display.flip()
for _ in range(30):
    frame()
wall, cpu, frames = time.perf_counter(), time.process_time(), 0
while time.perf_counter() - wall < seconds:
    frame(); frames += 1
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
print(json.dumps({"cpu": cpu / wall, "fps": frames / wall}))
"""


def measure_peer(seconds: float, size: tuple[int, int]) -> tuple[float, float] | None:
    """pygame_gui's idle menu at clock.tick(60): (CPU share, fps), or None without it."""
    result = subprocess.run([sys.executable, "-c", PEER, str(seconds), str(size[0]), str(size[1])],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        print(f"pygame_gui peer did not run: {result.stderr.strip().splitlines()[-1:]}")
        return None
    data = json.loads(result.stdout.strip().splitlines()[-1])
    return data["cpu"], data["fps"]


def child(screen: str, cap: float, seconds: float, size: tuple[int, int],
          every_frame: bool) -> None:
    share, rate, drawn = measure_guikit(screen, cap, seconds, size, every_frame)
    print(json.dumps({"cpu": share, "fps": rate, "drawn": drawn}))


def run_child(screen: str, cap: float, seconds: float, size: tuple[int, int],
              every_frame: bool) -> tuple[float, float, float]:
    result = subprocess.run([sys.executable, __file__, "--child", screen, "--cap", str(cap),
                             "--seconds", str(seconds), "--size", f"{size[0]}x{size[1]}",
                             *(["--every-frame"] if every_frame else [])],
                            capture_output=True, text=True, check=True)
    data = json.loads(result.stdout.strip().splitlines()[-1])
    return data["cpu"], data["fps"], data["drawn"]


VARIANTS = (("no cap, every frame drawn (before)", 0.0, True),
            ("cap 60, every frame drawn", 60.0, True),
            ("cap 60, unchanged frames skipped", 60.0, False))
"""(label, cap, every_frame): the loop before the cap, the cap alone, the cap and the skip."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--child", choices=SCREENS)
    parser.add_argument("--cap", type=float, default=60.0)
    parser.add_argument("--every-frame", action="store_true")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.lower().split("x"))
    if args.child:
        child(args.child, args.cap, args.seconds, size, args.every_frame)
        return
    results: dict[str, list[tuple[float, ...]]] = {}
    for _ in range(args.rounds):
        peer = measure_peer(args.seconds, size)
        if peer is not None:
            results.setdefault("pygame_gui menu, clock.tick(60)", []).append((*peer, peer[1]))
        for screen in SCREENS:
            for name, cap, every_frame in VARIANTS:
                results.setdefault(f"guikit {screen}, {name}", []).append(
                    run_child(screen, cap, args.seconds, size, every_frame))
    load = os.getloadavg()
    print(f"idle CPU at {size[0]}x{size[1]}, offscreen (the swap never waits), "
          f"{args.rounds} rounds of {args.seconds:g} s, medians; load average "
          f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} cores")
    peer = results.get("pygame_gui menu, clock.tick(60)")
    peer_cpu = statistics.median(v[0] for v in peer) if peer else None
    for label, values in results.items():
        cpu = statistics.median(v[0] for v in values)
        loops = statistics.median(v[1] for v in values)
        drawn = statistics.median(v[2] for v in values)
        ratio = f"  ({cpu / peer_cpu:.2f}x the peer)" if peer_cpu and "guikit" in label else ""
        print(f"  {label:56s} {100 * cpu:6.1f} % of a core, {loops:8.1f} loops/s, "
              f"{drawn:6.1f} drawn/s{ratio}")


if __name__ == "__main__":
    main()
