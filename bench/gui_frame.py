"""Frame cost of 1,000 buttons: guikit's GLRenderer against pygame_gui 0.6 on pygame-ce.

Layout: 1,000 buttons of 120x30 in 10 columns at 1280x720 (most rows lie below
the window, as in a long scrolled list). Each library runs in its own process
(pygame and pysdl2 must not share one), started by this script in the same
invocation, and reports medians over many frames:

* unchanged frame: guikit = glClear + begin_frame + a full-screen backdrop fill +
  draw + end_frame + glFinish; pygame_gui = manager.update + fill + draw_ui. The
  backdrop makes guikit's cached layer opaque, so it is copied, not blended (a menu
  screen has a background; the fill stands in for pygame's screen.fill).
* selection-moved frame: guikit = a Down key press (the container moves the
  selection one step) + the same; pygame_gui = unselect one button and select the
  next (it has no keyboard navigation), then the same. The selection cycles through
  the 200 buttons on screen, so every moved frame changes pixels.
* guikit's Python-side time for an unchanged frame: begin_frame + draw +
  end_frame without glFinish.

guikit is measured twice: with its default cached UI layer (repainting only what
changed) and with layer_cache=False (every quad drawn every frame).

Run:  python bench/gui_frame.py [--frames 150] [--rounds 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

WIDTH, HEIGHT = 1280, 720
COUNT, COLUMNS = 1000, 10
BUTTON_W, BUTTON_H = 120, 30
# The selection moves through the buttons on screen (the first 20 rows), as a player sees it.
VISIBLE = 200


def _layout(index: int) -> tuple[int, int]:
    return 8 + (index % COLUMNS) * (BUTTON_W + 6), 8 + (index // COLUMNS) * (BUTTON_H + 4)


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000.0


def run_guikit(frames: int, layer_cache: bool, backdrop: bool = True) -> dict[str, float]:
    """Measure guikit in this process (needs an offscreen GL context)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
    window.make_current()
    from OpenGL import GL

    from guikit import Button, Container
    from guikit.events import Key, KeyPressed
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
    renderer = GLRenderer(layer_cache=layer_cache)
    menu = Container()
    for index in range(COUNT):
        menu.pack(Button(f"Button {index}", position=_layout(index), size=(BUTTON_W, BUTTON_H),
                         text_size=14))
    background = renderer.theme.background
    step = KeyPressed(Key.DOWN)

    def frame(move: bool, finish: bool = True) -> float:
        start = time.perf_counter()
        if move:
            if menu.selected_index == VISIBLE - 1:
                menu.select(0)
            else:
                menu.handle_event(step)
        target.use()
        GL.glClearColor(*background)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        renderer.begin_frame(WIDTH, HEIGHT)
        if backdrop:
            renderer.fill_rect((0, 0, WIDTH, HEIGHT), background)
        menu.draw(renderer)
        renderer.end_frame()
        if finish:
            GL.glFinish()
        return time.perf_counter() - start

    composite: list[float] = []

    def python_side() -> float:
        target.use()
        GL.glFinish()
        start = time.perf_counter()
        renderer.begin_frame(WIDTH, HEIGHT)
        if backdrop:
            renderer.fill_rect((0, 0, WIDTH, HEIGHT), background)
        menu.draw(renderer)
        renderer.end_frame()
        elapsed = time.perf_counter() - start
        composite.append(renderer.stats.composite_ms / 1000.0)
        GL.glFinish()
        return elapsed

    for _ in range(20):
        frame(True)
        frame(False)
    unchanged = [frame(False) for _ in range(frames)]
    unchanged_stats = renderer.stats
    moved = [frame(True) for _ in range(frames)]
    moved_stats = renderer.stats
    python = [python_side() for _ in range(frames)]
    result = {
        "unchanged_ms": _median_ms(unchanged),
        "moved_ms": _median_ms(moved),
        "python_unchanged_ms": _median_ms(python),
        "python_minus_composite_ms": _median_ms([p - c for p, c in zip(python, composite,
                                                                       strict=True)]),
        "composite_ms": _median_ms(composite),
        "draw_calls_unchanged": unchanged_stats.draw_calls,
        "draw_calls_moved": moved_stats.draw_calls,
        "quads": moved_stats.quads,
        "repainted_quads_moved": moved_stats.repainted_quads,
        "vertex_rebuilds_unchanged": unchanged_stats.vertex_rebuilds,
    }
    renderer.release()
    target.release()
    window.close()
    return result


def run_pygame_gui(frames: int) -> dict[str, float]:
    """Measure pygame_gui in this process."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    screen = pygame.display.set_mode((WIDTH, HEIGHT))
    manager = pygame_gui.UIManager((WIDTH, HEIGHT))
    buttons = [
        pygame_gui.elements.UIButton(
            relative_rect=pygame.Rect(*_layout(index), BUTTON_W, BUTTON_H),
            text=f"Button {index}", manager=manager)
        for index in range(COUNT)
    ]
    selected = [0]
    buttons[0].select()

    def frame(move: bool) -> float:
        start = time.perf_counter()
        if move:
            buttons[selected[0]].unselect()
            selected[0] = (selected[0] + 1) % VISIBLE
            buttons[selected[0]].select()
        manager.update(1 / 60)
        screen.fill((13, 16, 23))
        manager.draw_ui(screen)
        return time.perf_counter() - start

    for _ in range(20):
        frame(True)
        frame(False)
    unchanged = [frame(False) for _ in range(frames)]
    moved = [frame(True) for _ in range(frames)]
    pygame.quit()
    return {"unchanged_ms": _median_ms(unchanged), "moved_ms": _median_ms(moved),
            "version": _version("pygame_gui")}


def _version(package: str) -> str:
    from importlib.metadata import version

    return version(package)


def _median_dict(runs: list[dict]) -> dict:
    """Each numeric entry's median over the runs (other entries from the first run)."""
    merged = dict(runs[0])
    for key, value in runs[0].items():
        if isinstance(value, float):
            merged[key] = statistics.median(run[key] for run in runs)
    return merged


def _spawn(kind: str, frames: int) -> dict[str, float]:
    command = [sys.executable, __file__, "--worker", kind, "--frames", str(frames)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=150, help="frames measured per case")
    parser.add_argument("--rounds", type=int, default=3,
                        help="alternating runs of each library; figures are medians over them")
    parser.add_argument("--worker", choices=["guikit", "guikit-direct", "pygame_gui"],
                        help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.frames, layer_cache=True)))
        return
    if args.worker == "guikit-direct":
        print(json.dumps(run_guikit(args.frames, layer_cache=False)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.frames)))
        return
    # Alternate the two libraries over several rounds and keep each figure's median
    # across rounds: the machine is shared, and its load drifts within a minute.
    peers, oursl = [], []
    for _ in range(args.rounds):
        peers.append(_spawn("pygame_gui", args.frames))
        oursl.append(_spawn("guikit", args.frames))
    peer = _median_dict(peers)
    ours = _median_dict(oursl)
    direct = _spawn("guikit-direct", args.frames)
    print(f"{COUNT} buttons of {BUTTON_W}x{BUTTON_H} in {COLUMNS} columns at {WIDTH}x{HEIGHT}, "
          f"medians of {args.frames} frames over {args.rounds} alternating rounds; "
          f"pygame_gui {peer['version']}")
    for name, runs in (("pygame_gui", peers), ("guikit", oursl)):
        spread = ", ".join(f"{run['unchanged_ms']:.2f}/{run['moved_ms']:.2f}" for run in runs)
        print(f"  {name} rounds (unchanged/moved ms): {spread}")
    print(f"{'case':<28}{'guikit ms':>11}{'no-cache ms':>13}{'pygame_gui ms':>15}{'ratio':>8}")
    for case, key in (("unchanged frame", "unchanged_ms"), ("selection moved", "moved_ms")):
        ratio = ours[key] / peer[key]
        print(f"{case:<28}{ours[key]:>11.3f}{direct[key]:>13.3f}{peer[key]:>15.3f}{ratio:>8.2f}")
    print(f"guikit Python-side, unchanged frame (begin_frame + draw + end_frame, no glFinish): "
          f"{ours['python_unchanged_ms']:.3f} ms (target <= 0.3 ms); without the layer cache "
          f"{direct['python_unchanged_ms']:.3f} ms")
    print(f"  of which the layer composite call: {ours['composite_ms']:.3f} ms (llvmpipe copies "
          f"there synchronously); the rest: {ours['python_minus_composite_ms']:.3f} ms")
    print(f"guikit draw calls: unchanged {ours['draw_calls_unchanged']}, "
          f"moved {ours['draw_calls_moved']}; visible quads {ours['quads']}, "
          f"repainted when the selection moves {ours['repainted_quads_moved']}; "
          f"vertex rebuilds on an unchanged frame {ours['vertex_rebuilds_unchanged']}")
    targets = (ours["unchanged_ms"] <= 0.5 * peer["unchanged_ms"],
               ours["moved_ms"] <= 0.5 * peer["moved_ms"],
               ours["python_unchanged_ms"] <= 0.3)
    print("targets (<= 0.5x, <= 0.5x, <= 0.3 ms):", " ".join("met" if t else "MISSED"
                                                             for t in targets))


if __name__ == "__main__":
    main()
