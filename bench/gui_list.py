"""Scrolling a long list one row a frame: guikit's ListView against pygame_gui's
UISelectionList (0.6 on pygame-ce), at 1280x720.

Both lists fill the window, rows of 30 pixels (24 on screen). Each frame scrolls by
one row (back and forth between the ends, so every frame moves), then draws:

* guikit: `listing.scroll_offset` to the next row + glClear + begin_frame + draw +
  end_frame + glFinish (GLRenderer, its default cached layer; the list's own
  background covers the window, so no backdrop is drawn under it);
* pygame_gui: `scroll_bar.set_scroll_from_start_percentage(...)` to the next row +
  manager.update + screen.fill + manager.draw_ui.

Each library runs in its own process (pygame and pysdl2 must not share one), started
by this script in the same invocation, once per item count. guikit runs 100 and
100,000 items, and 100,000 items bounced over the 100-item list's rows (the same texts,
only the count differs); pygame_gui runs 100, 10,000 and 100,000 (its update walks every item
each frame the list scrolls, so its cost grows with the count; the largest count it
finishes is reported as such). Figures are medians over `--frames` frames; the
time to build each list is reported too.

Run:  python bench/gui_list.py [--frames 150]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

# This checkout's guikit, whatever the editable install points at.
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

WIDTH, HEIGHT = 1280, 720
ROW = 30
GUIKIT_COUNTS = (100, 100_000)
PEER_COUNTS = (100, 10_000, 100_000)
PEER_TIMEOUT_S = 600


def _items(count: int) -> list[str]:
    return [f"Save slot {index + 1:>6}   level {index % 40 + 1:>2}   {index * 37 % 86400:>5} s"
            for index in range(count)]


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000.0


class Bounce:
    """Row positions one step a frame, back and forth between 0 and `last`."""

    def __init__(self, last: int) -> None:
        self.last = max(1, last)
        self.row = 0
        self.step = 1

    def next(self) -> int:
        if not 0 <= self.row + self.step <= self.last:
            self.step = -self.step
        self.row += self.step
        return self.row


def run_guikit(count: int, frames: int, span: int = 0) -> dict[str, float]:
    """Measure guikit in this process (needs an offscreen GL context)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
    window.make_current()
    from OpenGL import GL

    from guikit import Container, ListView
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
    renderer = GLRenderer()
    items = _items(count)
    start = time.perf_counter()
    root = Container()
    listing = root.pack(ListView(items, row_height=ROW, size=(WIDTH, HEIGHT)))
    build_s = time.perf_counter() - start
    listing.selected_index = 3
    background = renderer.theme.background
    bounce = Bounce(span or int(listing._max_offset() // ROW))

    widget_side: list[float] = []

    def frame() -> float:
        start = time.perf_counter()
        listing.scroll_offset = bounce.next() * ROW
        target.use()
        GL.glClearColor(*background)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        renderer.begin_frame(WIDTH, HEIGHT)
        root.draw(renderer)
        widget_side.append(time.perf_counter() - start)
        renderer.end_frame()
        GL.glFinish()
        return time.perf_counter() - start

    for _ in range(20):
        frame()
    widget_side.clear()
    times = [frame() for _ in range(frames)]
    stats = renderer.stats
    result = {"scroll_ms": _median_ms(times), "build_ms": build_s * 1000.0,
              "widget_ms": _median_ms(widget_side),
              "rows": len(listing.children), "recorded": stats.recorded,
              "quads": stats.quads, "draw_calls": stats.draw_calls}
    renderer.release()
    target.release()
    window.close()
    return result


def run_pygame_gui(count: int, frames: int) -> dict[str, float]:
    """Measure pygame_gui in this process."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    screen = pygame.display.set_mode((WIDTH, HEIGHT))
    manager = pygame_gui.UIManager(
        (WIDTH, HEIGHT), {"selection_list": {"misc": {"list_item_height": str(ROW)}}})
    items = _items(count)
    start = time.perf_counter()
    listing = pygame_gui.elements.UISelectionList(
        pygame.Rect(0, 0, WIDTH, HEIGHT), items, manager)
    manager.update(1 / 60)
    build_s = time.perf_counter() - start
    bar = listing.scroll_bar
    visible = HEIGHT // ROW
    bounce = Bounce(count - visible)

    def frame() -> float:
        start = time.perf_counter()
        bar.set_scroll_from_start_percentage(bounce.next() / count)
        manager.update(1 / 60)
        screen.fill((13, 16, 23))
        manager.draw_ui(screen)
        return time.perf_counter() - start

    for _ in range(20):
        frame()
    times = [frame() for _ in range(frames)]
    shown = [item["text"] for item in listing.item_list if item["button_element"] is not None]
    pygame.quit()
    from importlib.metadata import version

    return {"scroll_ms": _median_ms(times), "build_ms": build_s * 1000.0,
            "rows": len(shown), "version": version("pygame_gui"),
            "last_first_row": shown[0] if shown else ""}


def _spawn(kind: str, count: int, frames: int, span: int = 0) -> dict[str, float] | None:
    command = [sys.executable, __file__, "--worker", kind, "--count", str(count),
               "--frames", str(frames), "--span", str(span)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, check=False,
                              timeout=PEER_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return None
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker ({count} items) failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=150, help="frames measured per case")
    parser.add_argument("--worker", choices=["guikit", "pygame_gui"], help=argparse.SUPPRESS)
    parser.add_argument("--count", type=int, default=100_000, help=argparse.SUPPRESS)
    parser.add_argument("--span", type=int, default=0, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.count, args.frames, args.span)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.count, args.frames)))
        return
    ours = {count: _spawn("guikit", count, args.frames) for count in GUIKIT_COUNTS}
    # The same rows scrolled as the 100-item list's (back and forth over the first 76), so
    # only the item count differs: no text the small list has not shown before.
    alike = _spawn("guikit", GUIKIT_COUNTS[-1], args.frames,
                   span=GUIKIT_COUNTS[0] - HEIGHT // ROW)
    peers = {}
    for count in PEER_COUNTS:
        peers[count] = _spawn("pygame_gui", count, args.frames)
        if peers[count] is None:
            break  # a larger list would not finish either
    version = next((p["version"] for p in peers.values() if p), "?")
    print(f"ListView vs pygame_gui {version} UISelectionList, {WIDTH}x{HEIGHT}, rows of {ROW} px,"
          f" scrolled one row a frame; medians of {args.frames} frames")
    print(f"{'library':<12}{'items':>9}{'scroll frame ms':>17}{'build ms':>11}{'rows':>6}")
    for name, runs in (("guikit", ours), ("pygame_gui", peers)):
        for count, run in runs.items():
            if run is None:
                print(f"{name:<12}{count:>9}   did not finish within {PEER_TIMEOUT_S} s")
                continue
            print(f"{name:<12}{count:>9}{run['scroll_ms']:>17.3f}{run['build_ms']:>11.1f}"
                  f"{run['rows']:>6}")
    big, small = ours[GUIKIT_COUNTS[-1]], ours[GUIKIT_COUNTS[0]]
    largest = max(count for count, run in peers.items() if run is not None)
    peer = peers[largest]
    ratio = big["scroll_ms"] / peer["scroll_ms"]
    spread = big["scroll_ms"] / small["scroll_ms"]
    same = [count for count in GUIKIT_COUNTS if peers.get(count)]
    print(f"guikit {GUIKIT_COUNTS[-1]:,} items / pygame_gui {largest:,} items (its largest "
          f"finished): {ratio:.3f} (target <= 0.25)")
    for count in same:
        print(f"  at {count:,} items each: "
              f"{ours[count]['scroll_ms'] / peers[count]['scroll_ms']:.3f}")
    print(f"guikit {GUIKIT_COUNTS[-1]:,} items / {GUIKIT_COUNTS[0]} items: {spread:.3f} "
          f"(target within 0.8..1.2); scrolling the same first rows as the small list: "
          f"{alike['scroll_ms']:.3f} ms, {alike['scroll_ms'] / small['scroll_ms']:.3f} "
          f"(widget part {alike['widget_ms']:.3f} ms)")
    print(f"guikit's own part of the frame (scroll + begin_frame + draw, before the GL "
          f"flush): {small['widget_ms']:.3f} ms at {GUIKIT_COUNTS[0]} items, "
          f"{big['widget_ms']:.3f} ms at {GUIKIT_COUNTS[-1]:,} "
          f"({big['widget_ms'] / small['widget_ms']:.3f})")
    print(f"guikit per scroll frame: {big['recorded']} draw lists re-recorded, "
          f"{big['quads']} quads, {big['draw_calls']} draw calls")
    alike_spread = alike["scroll_ms"] / small["scroll_ms"]
    met = (ratio <= 0.25, 0.8 <= spread <= 1.2, 0.8 <= alike_spread <= 1.2)
    print("targets (<= 0.25x, within 20% scrolling on, within 20% over the same rows):",
          " ".join("met" if t else "MISSED" for t in met))


if __name__ == "__main__":
    main()
