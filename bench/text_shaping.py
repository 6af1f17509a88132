"""What shaping costs a frame: one Label changing in Latin, Arabic and Japanese.

Each frame sets one Label's text (a HUD readout of about 30 characters, its
number changing) and draws it with the GLRenderer into an offscreen
framebuffer, as bench/gui_frame.py's text1 case does; the figure is the
Python-side CPU time of the frame (`time.thread_time`, from the text change to
the return of end_frame). The same is measured with pygame_gui's UILabel
(`set_text`, update, draw_ui) in its own process, and, with ``--baseline
PATH``, with the guikit of another checkout (the code before HarfBuzz shaping),
all in alternating rounds of the same invocation; the "/before" column is the
median over rounds of each round's ratio to the baseline run just before it.

Before the measured scripts each worker draws a Latin label for as many frames,
unmeasured, with a renderer of its own: the first renderer of a process meets
llvmpipe's first draws, and choosing its path by their times it could keep the
slower one for hundreds of frames (the first script measured 1.5x in some runs).

The label's font is the shipped DejaVu Sans with the shipped Noto Sans CJK JP
subset as its fallback (see bench/_label_bench.py, which bench/label_change.py
shares). A second figure per script counts the calls
into HarfBuzz over 100 frames in which nothing changed (it must be 0; a guikit
without shaping prints "-").

Run:  python bench/text_shaping.py [--frames 200] [--rounds 3] [--baseline DIR]
      [--layer-cache direct|auto]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _label_bench import (  # (the helper next to this script)
    HEIGHT,
    SCRIPTS,
    WIDTH,
    alternate,
    median_ms,
    open_guikit,
    open_pygame_gui,
    pygame_gui_label,
    text,
    worker_arguments,
)

WARM_UP = "latin"
"""The script drawn first, unmeasured, by a renderer of its own (see run_guikit)."""


def run_guikit(root: Path, frames: int, layer_cache: str = "direct") -> dict:
    """Measure the guikit found at `root` in this process (`layer_cache`: "direct" draws
    every frame's quads, "auto" lets the renderer choose its path by measured times)."""
    window, font = open_guikit(root)
    from OpenGL import GL

    from guikit import Container, Label
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    try:
        from guikit.text import shaping
    except ImportError:
        shaping = None
    target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
    out: dict = {}
    for index, script in enumerate((WARM_UP, *SCRIPTS)):
        renderer = GLRenderer(layer_cache=False if layer_cache == "direct" else "auto")
        box = Container()
        label = box.pack(Label(text(script, 0), font=font, size=18, position=(40, 40)))
        # (The warm-up's numbers are others: no text measured after it was laid out by it.)
        shift = 50000 if index == 0 else 0

        def frame(number: int, change: bool, label=label, box=box, renderer=renderer,
                  script=script, shift=shift) -> float:
            GL.glFinish()
            cpu = time.thread_time()
            if change:
                label.text = text(script, number + shift)
            target.use()
            GL.glClearColor(0.05, 0.06, 0.09, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            renderer.begin_frame(WIDTH, HEIGHT)
            box.draw(renderer)
            renderer.end_frame()
            return time.thread_time() - cpu

        for number in range(30):
            frame(number, True)
        if index == 0:
            # The process's first renderer: llvmpipe's first draws are slow, and a renderer
            # that measures its paths then may keep a slower one for hundreds of frames
            # (whichever script came first measured 1.5x): draw it, measure nothing.
            for number in range(30, 30 + frames):
                frame(number, True)
            renderer.release()
            continue
        samples = [frame(number, True) for number in range(30, 30 + frames)]
        calls = "-"
        if shaping is not None:
            before = shaping.stats.shape_calls
            for _ in range(100):
                frame(0, False)
            calls = shaping.stats.shape_calls - before
        out[script] = {"python_ms": median_ms(samples), "unchanged_shape_calls": calls}
        renderer.release()
    target.release()
    window.close()
    return out


def run_pygame_gui(frames: int) -> dict:
    """Measure pygame_gui's UILabel.set_text + update + draw_ui in this process."""
    pygame, pygame_gui, screen = open_pygame_gui()
    out: dict = {}
    for script in SCRIPTS:
        manager, label = pygame_gui_label(pygame, pygame_gui, script)
        samples = []
        for number in range(30 + frames):
            start = time.thread_time()
            label.set_text(text(script, number))
            for event in pygame.event.get():
                manager.process_events(event)
            manager.update(1 / 60)
            screen.fill((0, 0, 0))
            manager.draw_ui(screen)
            if number >= 30:
                samples.append(time.thread_time() - start)
        out[script] = {"python_ms": median_ms(samples)}
    pygame.quit()
    return out


def _median_of(runs: list[dict], script: str) -> float:
    return statistics.median(run[script]["python_ms"] for run in runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--baseline", type=Path,
                        help="a checkout of guikit before shaping, measured alternately")
    parser.add_argument("--layer-cache", choices=["direct", "auto"], default="direct",
                        help="guikit's path: direct (the default) draws every frame's quads, "
                             "so the figure is the text's; auto lets the renderer choose by "
                             "measured times, which moves it by up to 1.5x between runs")
    worker_arguments(parser)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.root, args.frames, args.layer_cache)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.frames)))
        return
    ours, peers, bases, _ = alternate(
        __file__, ["--frames", str(args.frames), "--layer-cache", args.layer_cache],
        args.rounds, args.baseline)
    load = os.getloadavg()
    print(f"one Label changing each frame, Python-side ms (medians of {args.frames} frames "
          f"over {args.rounds} alternating rounds; load {load[0]:.2f} {load[1]:.2f}; "
          f"guikit's path: {args.layer_cache})")
    header = f"{'script':<10}{'guikit':>9}"
    if bases:
        header += f"{'before':>9}{'/before':>9}"
    header += f"{'pygame_gui':>12}{'/peer':>8}{'shapes, unchanged':>19}"
    print(header)
    for script in SCRIPTS:
        mine, peer = _median_of(ours, script), _median_of(peers, script)
        row = f"{script:<10}{mine:>9.3f}"
        if bases:
            # The median of each round's ratio to the run just before it: the load drifts
            # between rounds, much less within one.
            base = _median_of(bases, script)
            ratio = statistics.median(o[script]["python_ms"] / b[script]["python_ms"]
                                      for o, b in zip(ours, bases, strict=True))
            row += f"{base:>9.3f}{ratio:>9.2f}"
        row += f"{peer:>12.3f}{mine / peer:>8.2f}{ours[-1][script]['unchanged_shape_calls']!s:>19}"
        print(row)


if __name__ == "__main__":
    main()
