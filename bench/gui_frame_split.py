"""bench/gui_frame.py's GL cases, each frame's main-thread CPU split: GL calls, guikit's Python.

On llvmpipe the calling thread does work a GPU machine's driver would hand to the
GPU (a glBlitFramebuffer's copy, a draw's vertex setup and binning), and the
rasteriser threads, running on the same two cores, evict the caches the next
frame's Python runs in. This bench runs every GL case of bench/gui_frame.py (the
same scenes and updates, its runners called with this bench's `measure`) three
times over one renderer, and pygame_gui (bench/gui_frame.py's own worker) in
alternating rounds:

* plain: bench/gui_frame.py's measurement, nothing wrapped (its wall and cpu);
* split: every GL entry point guikit calls timed around its call, the namespace
  `guikit.gl.calls.gl_calls(...)` hands out (the renderer's hot path) and the
  PyOpenGL functions of `OpenGL.GL` (uploads, framebuffer binds, queries made
  outside it), both replaced in place, so every holder of them calls the timed
  one. Each frame's main-thread CPU is then: *host* (the host's framebuffer bind,
  clear and closing glFinish), *gl* (inside guikit's GL calls: ctypes' dispatch
  and llvmpipe's work on the calling thread), *python* (the rest of the update
  and of begin_frame..end_frame: guikit's own work);
* no-raster: the same, with the calls that make pixels (glClear, the draws,
  glBlitFramebuffer) not made and the host not clearing, so llvmpipe rasterises
  and copies nothing; the renderer is held to the path the split run took (its
  `layer_cache` set to True or False when every frame took one path), so its
  Python does the same work. Its *python* against the split run's is what the
  rasteriser threads' and the copies' cache pollution costs guikit's Python; a
  GPU machine's figure is nearer the no-raster one.

The wrappers' cost: a call that can wait for llvmpipe or copy (the draws, clears,
blits, uploads, reads, glFinish) is timed with `time.thread_time` (about 1 us a
read here), every other one (state changes and queries, binds, uniforms: a
microsecond, no wait) with `time.perf_counter` (0.2 us a read; within such a call
wall time is CPU time but for a rare preemption, which the medians leave out).
Each wrapper kind's cost is calibrated in the worker (a wrapped no-op, timed with
and without the wrapper) as the part its clocks count inside the call and the part
outside; per frame, calls times those are subtracted from *gl*, *host* and
*python*, and the corrected sum is printed beside the plain run's cpu as a check.

Ratios are to pygame_gui's frame (its wall time, as bench/gui_frame.py's targets
are) from the same rounds.

Run:  python bench/gui_frame_split.py [--frames 150] [--rounds 3] [--cases a,b]
      cases: buttons1000, settings30, hud12, text1, settings40, screen
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import gui_frame  # the bench next to this script

CASES = ("buttons1000", "settings30", "hud12", "text1", "settings40", "screen")
# Calls that can wait for llvmpipe's threads or copy memory: timed with thread_time.
_BLOCKING_PREFIXES = ("glClear", "glDraw", "glBlit", "glBuffer", "glTex", "glReadPixels",
                      "glGetTexImage", "glGetBufferSubData", "glFinish", "glFlush", "glMap",
                      "glCopy", "glGenerateMipmap", "glInvalidate")
# Calls the no-raster run leaves out: every one that makes pixels.
_PIXELS = ("glClear", "glDrawArrays", "glDrawArraysInstanced",
           "glDrawArraysInstancedBaseInstance", "glDrawElements", "glDrawElementsInstanced",
           "glBlitFramebuffer")
_PARTS = ("total", "host", "gl", "python")


class _Clock:
    """What the wrapped GL calls took: [seconds, perf_counter calls, thread_time calls]."""

    def __init__(self) -> None:
        self.tally = [0.0, 0, 0]
        # Per call, the wrappers' cost counted inside the call and outside it, by kind.
        self.inside = [0.0, 0.0]
        self.outside = [0.0, 0.0]

    def read(self) -> tuple[float, int, int]:
        seconds, fast, slow = self.tally
        return seconds, fast, slow


def _wrap(function: Callable[..., Any], blocking: bool, skip: bool,
          tally: list) -> Callable[..., Any]:
    """`function`, timed into `tally` (skip: not called at all, its call still counted)."""
    if skip:
        def skipped(*args: Any) -> Any:
            tally[2] += 1
        return skipped
    if blocking:
        clock = time.thread_time

        def slow(*args: Any) -> Any:
            start = clock()
            result = function(*args)
            tally[0] += clock() - start
            tally[2] += 1
            return result
        return slow
    wall = time.perf_counter

    def fast(*args: Any) -> Any:
        start = wall()
        result = function(*args)
        tally[0] += wall() - start
        tally[1] += 1
        return result
    return fast


class _Wrapping:
    """The timed entry points, put in place of guikit's and PyOpenGL's and taken out."""

    def __init__(self, clock: _Clock) -> None:
        from OpenGL import GL

        from guikit.gl.calls import debug_default, gl_calls

        self.clock = clock
        self.namespace = gl_calls(debug_default())
        self.module = GL
        self.original = {
            "namespace": {name: value for name, value in vars(self.namespace).items()
                          if name.startswith("gl") and callable(value)},
            "module": {name: getattr(GL, name) for name in dir(GL)
                       if name.startswith("gl") and callable(getattr(GL, name))},
        }
        self.finish = self.original["module"]["glFinish"]
        self.clear_colour = self.original["module"]["glClearColor"]
        self.clear = self.original["module"]["glClear"]

    def install(self, skip_pixels: bool) -> None:
        tally = self.clock.tally
        for where, holder in (("namespace", self.namespace), ("module", self.module)):
            for name, function in self.original[where].items():
                setattr(holder, name, _wrap(function, name.startswith(_BLOCKING_PREFIXES),
                                            skip_pixels and name in _PIXELS, tally))

    def remove(self) -> None:
        for where, holder in (("namespace", self.namespace), ("module", self.module)):
            for name, function in self.original[where].items():
                setattr(holder, name, function)


def _calibrate(clock: _Clock, count: int = 100, repeats: int = 400) -> None:
    """Each wrapper kind's cost a call: the part its clocks count inside and the rest."""
    for index, blocking in enumerate((False, True)):
        samples_in, samples_out = [], []
        # Short loops, the median of many: a preemption inside a perf_counter-timed
        # loop would count as the wrapper's cost.
        for _ in range(repeats):
            tally = [0.0, 0, 0]
            wrapped = _wrap(abs, blocking, False, tally)
            start = time.thread_time()
            for _ in range(count):
                abs(1)
            plain = time.thread_time() - start
            start = time.thread_time()
            for _ in range(count):
                wrapped(1)
            timed = time.thread_time() - start
            samples_in.append(tally[0] / count)
            samples_out.append((timed - plain) / count - tally[0] / count)
        clock.inside[index] = statistics.median(samples_in)
        clock.outside[index] = statistics.median(samples_out)


class _SplitBench(gui_frame._GuikitBench):
    """bench/gui_frame.py's GL bench whose `measure` also times the split runs."""

    def __init__(self, frames: int) -> None:
        super().__init__(frames)
        self.clock = _Clock()
        _calibrate(self.clock)
        self.wrapping = _Wrapping(self.clock)

    def measure(self, roots: list, *, update: Callable[[int], None] | None = None,
                backdrop: bool = True, clear: bool = True, renderer=None,
                legacy_python: bool = False, target=None) -> dict:
        own = renderer is None
        renderer = renderer or self.renderer_type()
        options = {"update": update, "backdrop": backdrop, "clear": clear,
                   "renderer": renderer, "target": target}
        result = super().measure(roots, legacy_python=legacy_python, **options)
        if not legacy_python:
            # Each run's frames are numbered afresh (from 1000, 2000): a text shaped in an
            # earlier run would come from the shaping cache (`Font.line_runs_cache`).
            split, paths = self._timed(roots, skip_pixels=False, replay=None, start=1000,
                                       **options)
            result["split"] = split
            result["path"] = _path(paths[30:])
            raster_off, off_paths = self._timed(roots, skip_pixels=True, replay=paths,
                                                start=2000, **options)
            result["noraster"] = raster_off
            result["noraster_path"] = _path(off_paths[30:])
        if own:
            renderer.release()
        return result

    def _timed(self, roots: list, *, update, backdrop: bool, clear: bool, renderer,
               target, skip_pixels: bool, replay: list[tuple[int, int, int]] | None,
               start: int) -> tuple[dict, list[tuple[int, int, int]]]:
        """Median parts (ms) of `frames` frames with the GL calls timed, and every frame's
        (flushes, direct flushes, repainted quads), warm-up included; `update` is given
        frame numbers from `start`. With `replay` (an
        earlier run's), each frame is held to the path that run's frame took: the
        renderer's chooser times the frames, and frames without pixels would time else."""
        wrapping, clock = self.wrapping, self.clock
        keep = {} if clear else {"cleared": False}
        target = target or self.target
        width, height = target.size
        host_clears = clear and not skip_pixels
        rows: list[tuple[float, ...]] = []
        paths = []
        chooser = renderer.layer_cache
        wrapping.install(skip_pixels)
        try:
            for number in range(30 + self.frames):
                if replay is not None and chooser == "auto":
                    renderer.layer_cache = _held(replay[number])
                wrapping.finish()
                c0, a0 = time.thread_time(), clock.read()
                if update is not None:
                    update(start + number)
                c1, a1 = time.thread_time(), clock.read()
                target.use()
                if host_clears:
                    wrapping.clear_colour(*gui_frame.BACKDROP)
                    wrapping.clear(self.gl.GL_COLOR_BUFFER_BIT)
                c2, a2 = time.thread_time(), clock.read()
                renderer.begin_frame(width, height, **keep)
                if backdrop:
                    renderer.fill_rect((0, 0, width, height), gui_frame.BACKDROP)
                for root in roots:
                    root.draw(renderer)
                renderer.end_frame()
                c3, a3 = time.thread_time(), clock.read()
                wrapping.finish()
                c4 = time.thread_time()
                stats = renderer.stats
                paths.append((stats.flushes, stats.direct_flushes, stats.repainted_quads))
                if number >= 30:
                    rows.append(self._parts((c0, c1, c2, c3, c4), (a0, a1, a2, a3)))
        finally:
            wrapping.remove()
            renderer.layer_cache = chooser
        names = (*_PARTS, "calls", "gl_raw")
        return ({name: statistics.median(column) * (1.0 if name == "calls" else 1000.0)
                 for name, column in zip(names, zip(*rows, strict=True), strict=True)},
                paths)

    def _parts(self, cpu: tuple[float, ...], calls: tuple[tuple[float, int, int], ...]
               ) -> tuple[float, ...]:
        """(total, host, gl, python, calls, gl uncorrected) of one frame, seconds, the
        wrappers' calibrated cost taken out."""
        inside, outside = self.clock.inside, self.clock.outside

        def between(first: tuple[float, int, int], last: tuple[float, int, int]
                    ) -> tuple[float, float, float, int]:
            seconds = last[0] - first[0]
            fast, slow = last[1] - first[1], last[2] - first[2]
            return (seconds - fast * inside[0] - slow * inside[1], seconds,
                    fast * outside[0] + slow * outside[1], fast + slow)

        c0, c1, c2, c3, c4 = cpu
        a0, a1, a2, a3 = calls
        updating, drawing, host_use = between(a0, a1), between(a2, a3), between(a1, a2)
        gl = updating[0] + drawing[0]
        python = (c1 - c0) + (c3 - c2) - updating[1] - drawing[1] - updating[2] - drawing[2]
        # The host's bind goes through guikit's Framebuffer (wrapped); its clear and finish
        # through the unwrapped originals.
        host = (c2 - c1) + (c4 - c3) - host_use[1] + host_use[0] - host_use[2]
        return (host + gl + python, host, gl, python, float(updating[3] + drawing[3]),
                updating[1] + drawing[1])


def _held(path: tuple[int, int, int]) -> bool | str:
    """The `layer_cache` that makes a frame take `path` (a frame whose flushes took both
    paths is left to the chooser)."""
    flushes, direct, _ = path
    if direct == 0:
        return True
    return False if direct == flushes else "auto"


def _path(paths: list[tuple[int, int, int]]) -> str:
    """Which path the frames took: layered, direct, or the share of frames layered."""
    held = [_held(path) for path in paths]
    if "auto" in held:
        return "mixed flushes"
    layered = held.count(True)
    if layered in (0, len(held)):
        return "layered" if layered else "direct"
    return f"{layered / len(held):.0%} layered"


def run_guikit(frames: int, cases: list[str]) -> dict:
    """Every chosen case, measured in this process."""
    bench = _SplitBench(frames)
    runners = {"buttons1000": gui_frame._guikit_buttons, "settings30": gui_frame._guikit_settings,
               "hud12": gui_frame._guikit_hud, "text1": gui_frame._guikit_text,
               "settings40": gui_frame._guikit_settings40, "screen": gui_frame._guikit_screen}
    out: dict = {"calibration_us": {"fast": [bench.clock.inside[0] * 1e6,
                                             bench.clock.outside[0] * 1e6],
                                    "blocking": [bench.clock.inside[1] * 1e6,
                                                 bench.clock.outside[1] * 1e6]}}
    for case in cases:
        runners[case](bench, out)
    bench.close()
    return out


def _merge(runs: list[dict]) -> dict:
    """Each case's figures, the median over the rounds (nested split figures too)."""
    merged: dict = {}
    for case, value in runs[0].items():
        if not isinstance(value, dict) or case == "calibration_us":
            merged[case] = value
            continue
        merged[case] = {}
        for key, entry in value.items():
            if isinstance(entry, dict):
                merged[case][key] = {part: statistics.median(run[case][key][part]
                                                              for run in runs)
                                     for part in entry}
            elif isinstance(entry, float):
                merged[case][key] = statistics.median(run[case][key] for run in runs)
            else:
                merged[case][key] = entry
    return merged


def _cell(value: float | None, width: int, digits: int = 3) -> str:
    return f"{value:>{width}.{digits}f}" if value is not None else f"{'-':>{width}}"


def report(ours: dict, peer: dict, rounds: int, frames: int, loads: list[float]) -> None:
    """The split table and its ratios to pygame_gui's frame."""
    calibration = ours["calibration_us"]
    print(f"guikit (GL) against pygame_gui {peer['version']}, medians of {frames} frames over "
          f"{rounds} alternating rounds; load average (1 min) {min(loads):.2f} to "
          f"{max(loads):.2f} ({', '.join(f'{load:.2f}' for load in loads)})")
    print(f"wrapper cost a call, us (inside the call's clocks, outside): perf_counter-timed "
          f"{calibration['fast'][0]:.3f}, {calibration['fast'][1]:.3f}; thread_time-timed "
          f"{calibration['blocking'][0]:.3f}, {calibration['blocking'][1]:.3f}; taken out")
    print("ms of main-thread CPU per frame (medians); plain: unwrapped run's cpu; split: "
          "total = host (bind, clear, glFinish) + gl (inside guikit's GL calls) + python "
          "(guikit's own); no-raster python: the same frames with no pixels made")
    print(f"{'case':<46}{'plain':>7}{'total':>7}{'host':>7}{'gl':>7}{'python':>7}"
          f"{'nr.py':>7}{'calls':>6}{'peer':>7}{'p.cpu':>7}{'cpu xw':>7}{'cpu x':>7}"
          f"{'gl+h x':>7}{'py x':>6}{'nr.py x':>8}  path")
    for key, title in gui_frame._ROWS:
        row = ours.get(key)
        if row is None or "split" not in row:
            continue
        split, off = row["split"], row["noraster"]
        other = peer.get(gui_frame._peer_key(key), {})
        wall, cpu = other.get("ms"), other.get("cpu_ms")

        def ratio(value: float, width: int = 7, to: float | None = cpu) -> str:
            return _cell(value / to if to else None, width, 2)

        off_path = row["noraster_path"]
        same = "" if off_path == row["path"] else f" (no-raster: {off_path})"
        print(f"{title:<46}{row['cpu_ms']:>7.3f}{split['total']:>7.3f}{split['host']:>7.3f}"
              f"{split['gl']:>7.3f}{split['python']:>7.3f}{off['python']:>7.3f}"
              f"{split['calls']:>6.0f}{_cell(wall, 7)}{_cell(cpu, 7)}"
              f"{ratio(row['cpu_ms'], to=wall)}{ratio(row['cpu_ms'])}"
              f"{ratio(split['gl'] + split['host'])}{ratio(split['python'], 6)}"
              f"{ratio(off['python'], 8)}  {row['path']}{same}")
    print("cpu xw: the plain run's main-thread CPU / pygame_gui's wall (bench/gui_frame.py's "
          "ratio; issue 21's target <= 0.5); cpu x: the same / pygame_gui's own main-thread "
          "CPU (its frame is all on that thread: under load its wall counts the waits for a "
          "core); gl+h x, py x, nr.py x: the split's host and GL calls (llvmpipe's), guikit's "
          "Python, and guikit's Python with no pixels made (no cache pollution), to pygame_gui's "
          "CPU; path: the share of frames the renderer drew from its cached layer")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--cases", default=",".join(CASES),
                        help=f"comma-separated, from {', '.join(CASES)}")
    parser.add_argument("--worker", choices=["guikit"], help=argparse.SUPPRESS)
    parser.add_argument("--json", help="also write every round's figures to this file")
    args = parser.parse_args()
    cases = [case for case in args.cases.split(",") if case]
    unknown = sorted(set(cases) - set(CASES))
    if unknown:
        raise SystemExit(f"unknown case(s) {unknown}; known: {list(CASES)}")
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.frames, cases)))
        return
    ours_runs, peer_runs, loads = [], [], [os.getloadavg()[0]]
    for _ in range(args.rounds):
        peer_runs.append(gui_frame._spawn("pygame_gui", args.frames, cases))
        ours_runs.append(gui_frame._spawn("guikit", args.frames, cases, __file__))
        loads.append(os.getloadavg()[0])
    ours, peer = _merge(ours_runs), gui_frame._median_runs(peer_runs)
    report(ours, peer, args.rounds, args.frames, loads)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"guikit": ours, "pygame_gui": peer, "rounds": ours_runs,
                       "peer_rounds": peer_runs, "loads": loads}, handle, indent=1)


if __name__ == "__main__":
    main()
