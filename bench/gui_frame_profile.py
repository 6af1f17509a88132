"""Where a GL frame of bench/gui_frame.py goes: guikit's Python, each GL entry point, waiting.

For one of the 1280x720 screens of bench/gui_frame.py, over a frame the host
cleared (or kept, ``--kept``), every frame is split into:

* the frame's phases, main-thread CPU (`time.thread_time`): the case's update (an
  event, a text change), the host's clear, guikit's draw traversal (recording and
  queueing), and `end_frame` (the flush: diffing, damage, the GL calls);
* the renderer's steps inside `end_frame` (state snapshot, build, damage, repaint,
  composite, copy), CPU, each timed around its call;
* every GL entry point the renderer calls, CPU on the calling thread: on llvmpipe
  that is the driver's own work there (state validation, vertex processing and
  binning, a blit's memcpy), which a GPU machine does not spend on the CPU;
* wall minus CPU: the main thread waiting, mostly for llvmpipe's rasteriser threads
  (the host's clear, the layer's repaint, the blended quads) at a blit or glFinish;
* the process's CPU time over the frame (`time.process_time`, every thread): the
  frame's whole work, llvmpipe's rasteriser threads included; on two shared cores the
  wall follows it more than the main thread's;
* the floor: a bare glClear + glFinish of the same framebuffer, in the same process.

Timing wrappers cost a few microseconds a call, so the breakdown's total runs a
little over the plain frame's (printed first, measured without them).

Run:  python bench/gui_frame_profile.py [case ...] [--frames 200] [--kept]
      cases: unchanged, hover, text1, text1-unchanged, hud12 (all when none is named)
"""

from __future__ import annotations

import argparse
import collections
import os
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import gui_frame as bench_frame  # the bench next to this script

CASES = ("unchanged", "hover", "text1", "text1-unchanged", "hud12")
# The renderer's steps, timed around their calls: (object path, method, label).
STEPS = (
    ("state", "capture", "state: capture"),
    ("state", "restore", "state: restore"),
    ("painter", "prepare", "state: set for UI drawing"),
    ("slot_type", "build", "build: diff or patch the queued quads"),
    ("slot_type", "show", "show: backdrop, costs"),
    ("slot_type", "upload", "upload: changed rows to the buffer"),
    ("drawer", "choose", "choose: direct or layer"),
    ("drawer", "_damage", "damage rectangles"),
    ("drawer", "_paint_rects", "repaint damage (scissored)"),
    ("drawer", "_repaint_all", "repaint the whole layer"),
    ("drawer", "_draw_direct", "draw every quad directly"),
    ("drawer", "_cover_plan", "composite: cover, backdrop clears"),
    ("drawer", "_put_layer", "composite: put the layer on the host"),
    ("compositor", "copy", "  of which: blits (copy)"),
    ("compositor", "blend", "  of which: blend"),
    ("drawer", "_sampled_texture", "    of which: the sampled copy brought up to date"),
)


def _scene(case: str) -> tuple[Any, Callable[[int], None] | None, bool]:
    """(root, update, backdrop) of a case, built as bench/gui_frame.py builds it."""
    from guikit import Container, Label
    from guikit.events import MouseMoved

    if case in ("unchanged", "hover"):
        root, _ = bench_frame._settings_screen(30)
        if case == "unchanged":
            return root, None, True

        def hover(number: int) -> None:
            root.handle_event(MouseMoved(bench_frame.BUTTON_X + 50,
                                         bench_frame._row_top(number % 30, 30) + 10))

        return root, hover, True
    if case in ("text1", "text1-unchanged"):
        root = Container()
        label = root.pack(Label(bench_frame._caption_text(0), size=16, position=(40, 40)))
        if case == "text1-unchanged":
            return root, None, False
        return root, lambda n: setattr(label, "text", bench_frame._caption_text(n)), False
    hud = Container()
    labels = [hud.pack(Label(bench_frame._hud_text(i, 0), size=16, position=spot))
              for i, spot in enumerate(bench_frame.HUD_SPOTS)]

    def change(number: int) -> None:
        for index, item in enumerate(labels):
            item.text = bench_frame._hud_text(index, number)

    return hud, change, False


class _Timers:
    """Thread-time totals of wrapped calls, by label."""

    def __init__(self) -> None:
        self.total: collections.Counter[str] = collections.Counter()
        self.calls: collections.Counter[str] = collections.Counter()

    def wrap(self, function: Callable[..., Any], label: str) -> Callable[..., Any]:
        total, calls = self.total, self.calls

        def timed(*args: Any, **kwargs: Any) -> Any:
            start = time.thread_time()
            try:
                return function(*args, **kwargs)
            finally:
                total[label] += time.thread_time() - start
                calls[label] += 1

        return timed

    def clear(self) -> None:
        self.total.clear()
        self.calls.clear()


def _instrument(renderer: Any, steps: _Timers, gl: _Timers) -> None:
    """Time the renderer's steps and every GL entry point it calls."""
    from guikit.render.gl import layer

    calls = SimpleNamespace(**{name: gl.wrap(function, name)
                               for name, function in vars(renderer.calls).items()})
    for holder in (renderer, renderer.painter, renderer.compositor):
        holder.calls = calls
    owners = {"state": renderer._state, "painter": renderer.painter,
              "drawer": renderer._drawer, "compositor": renderer.compositor,
              "slot_type": layer.FlushSlot}
    for owner, method, label in STEPS:
        target = owners[owner]
        setattr(target, method, steps.wrap(getattr(target, method), label))


def _frames(bench: Any, renderer: Any, root: Any, update: Callable[[int], None] | None,
            backdrop: bool, clear: bool, frames: int, on_start: Callable[[], None]
            ) -> dict[str, float]:
    """Median phases (CPU), wall and CPU of `frames` frames after 30 warm-up frames."""
    gl = bench.gl
    rows: list[tuple[float, ...]] = []
    for number in range(30 + frames):
        if number == 30:
            on_start()
        gl.glFinish()
        wall, cpu, work = time.perf_counter(), time.thread_time(), time.process_time()
        if update is not None:
            update(number)
        updated = time.thread_time()
        bench.target.use()
        if clear:
            gl.glClearColor(*bench_frame.BACKDROP)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        cleared = time.thread_time()
        renderer.begin_frame(bench_frame.WIDTH, bench_frame.HEIGHT, cleared=clear)
        if backdrop:
            renderer.fill_rect((0, 0, bench_frame.WIDTH, bench_frame.HEIGHT),
                               bench_frame.BACKDROP)
        root.draw(renderer)
        drawn = time.thread_time()
        renderer.end_frame()
        ended = time.thread_time()
        gl.glFinish()
        if number >= 30:
            rows.append((updated - cpu, cleared - updated, drawn - cleared, ended - drawn,
                         time.thread_time() - cpu, time.perf_counter() - wall,
                         time.process_time() - work))
    names = ("update", "host clear", "draw traversal", "end_frame", "cpu", "wall", "process")
    return {name: statistics.median(column) * 1000.0
            for name, column in zip(names, zip(*rows, strict=True), strict=True)}


def _floor_work(bench: Any, frames: int) -> float:
    """Median CPU time of every thread over a bare glClear + glFinish, ms."""
    gl, samples = bench.gl, []
    for number in range(30 + frames):
        gl.glFinish()
        work = time.process_time()
        bench.target.use()
        gl.glClearColor(*bench_frame.BACKDROP)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glFinish()
        if number >= 30:
            samples.append(time.process_time() - work)
    return statistics.median(samples) * 1000.0


def profile(case: str, frames: int, kept: bool) -> None:
    """Print the breakdown of one case."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    bench = bench_frame._GuikitBench(frames)
    root, update, backdrop = _scene(case)
    plain = bench.renderer_type()
    figures = _frames(bench, plain, root, update, backdrop, not kept, frames, lambda: None)
    plain.release()
    root, update, backdrop = _scene(case)
    renderer = bench.renderer_type()
    steps, gl = _Timers(), _Timers()
    _instrument(renderer, steps, gl)

    def start() -> None:
        steps.clear()
        gl.clear()

    timed = _frames(bench, renderer, root, update, backdrop, not kept, frames, start)
    stats = renderer.stats
    renderer.release()
    floor = bench.floor()
    floor_work = _floor_work(bench, frames)
    bench.close()
    host = "host keeps" if kept else "host clears"
    print(f"\n{case} ({host}), medians of {frames} frames, ms; load average "
          f"{os.getloadavg()[0]:.2f}")
    print(f"  wall {figures['wall']:.3f}, main-thread CPU {figures['cpu']:.3f}, waiting "
          f"{figures['wall'] - figures['cpu']:.3f}; floor (glClear + glFinish) wall "
          f"{floor['ms']:.3f}, CPU {floor['cpu_ms']:.3f}")
    print(f"  every thread's CPU {figures['process']:.3f} (llvmpipe's threads "
          f"{figures['process'] - figures['cpu']:.3f}); the floor's {floor_work:.3f}")
    print("  phases (CPU): " + ", ".join(
        f"{name} {figures[name]:.3f}"
        for name in ("update", "host clear", "draw traversal", "end_frame")))
    print(f"  last frame: {stats.quads} quads, {stats.repainted_quads} drawn, "
          f"{stats.draw_calls} draw calls or blits, {stats.composited_pixels} pixels "
          f"composited, {'layered' if stats.direct_flushes == 0 else 'direct'}")
    print(f"  timed run (wrappers on): wall {timed['wall']:.3f}, CPU {timed['cpu']:.3f}, "
          f"end_frame {timed['end_frame']:.3f}")
    print("  renderer steps, CPU per frame (mean):")
    for label, total in steps.total.most_common():
        print(f"    {label:<44}{total * 1000.0 / frames:8.3f}")
    in_gl = sum(gl.total.values()) * 1000.0 / frames
    print(f"  GL entry points, CPU on the calling thread per frame (mean), {in_gl:.3f} "
          f"in all:")
    for name, total in gl.total.most_common(10):
        print(f"    {name:<36}{gl.calls[name] / frames:6.1f} calls{total * 1000.0 / frames:8.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", default=[],
                        help=f"from {', '.join(CASES)} (all when none is named)")
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--kept", action="store_true",
                        help="the host keeps its framebuffer (begin_frame(cleared=False))")
    args = parser.parse_args()
    unknown = sorted(set(args.cases) - set(CASES))
    if unknown:
        raise SystemExit(f"unknown case(s) {unknown}; known: {list(CASES)}")
    for case in args.cases or CASES:
        profile(case, args.frames, args.kept)


if __name__ == "__main__":
    main()
