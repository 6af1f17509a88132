"""Soak the demo: play every screen over and over for N minutes, watching for leaks.

    python bench/soak.py [--minutes 10] [--interval 60] [--size 640x360]

It builds the demo offscreen (`demo.build_app`) and repeats one round through
every state with posted events, as a player would: title, menu (with pictures that
come and go through the UI renderer), settings (a key
rebound and put back), game (flying with held keys, mouse look, every AO mode
in turn, debug views, lights, the tuning panel), pause and back, window resizes
(real SDL window resizes and posted Resized events) and the menu again. After
each interval it prints, taken at the menu between two rounds:

- Python memory: tracemalloc's current and peak traced bytes
- RSS of the process
- live GL objects by kind (glIs* over the names in use)
- open file descriptors and threads (Python's and the OS's)
- frame-time percentiles (p50, p95, p99, max) of the interval, all frames and game frames
- the UI atlas: its pages' memory and count, and the pictures it holds (each round
  shows 40 new pictures one frame each and drops them, so it must plateau)

It exits 1 when any of those counts or sizes grows without bound: higher at the
end than at the baseline by more than its tolerance, and still rising (every
sample of the last half above every sample of the first half). The baseline is
taken after five warm-up rounds (one per AO mode: shader compiles, numba, the
AO bake). Python memory is judged outside the bounded text caches, whose
entries are counted and checked against their limits, and in all (the caches are
least-recently-used, so the total levels off once they are full); RSS less
tracemalloc's own memory. A round whose key route does not reach the expected screen (the game
changed its menus) is counted and reported, and the round starts again from the
title, so the soak still covers the rest.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
import tracemalloc
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

GL_KINDS = ("Texture", "Buffer", "Framebuffer", "Renderbuffer", "VertexArray", "Program",
            "Shader", "Sampler", "Query")
"""The GL object kinds counted, by the name of their glIs* function."""

TOLERANCE = {"python_mb": 4.0, "python_total_mb": 16.0, "rss_mb": 64.0, "files": 2,
             "threads": 2, "os_threads": 2, "gl_total": 0, "atlas_mb": 4.0, "pictures": 4}
"""How much each figure may end above its baseline without counting as growth."""

WARMUP_ROUNDS = 5
"""Rounds before the baseline: one per AO mode, so shaders are compiled, numba is
loaded and the "baked" mode's bake is done (or read from its cache) before anything
is compared."""

RESIZES = ((640, 360), (320, 180), (1280, 720), (200, 600), (960, 540))

PICTURES_PER_ROUND = 40
"""Pictures made, shown for one frame and dropped each round (a shop's icons, a level's
portraits): the atlas must reuse their space, not grow. Every fifth round one of them is
wider than an atlas page, so it gets a texture of its own."""


# ----------------------------------------------------------------- measurements
def rss_mb() -> float:
    with open("/proc/self/status", encoding="ascii") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def open_files() -> int:
    return len(os.listdir("/proc/self/fd"))


def os_threads() -> int:
    return len(os.listdir("/proc/self/task"))


class GLCounter:
    """Counts live GL objects of each kind by asking glIs* about every name in use.

    Drivers hand out small names and reuse freed ones, so names up to twice the
    highest live one (and at least 512) are asked about.
    """

    def __init__(self) -> None:
        from OpenGL import GL

        self._is = {kind: getattr(GL, f"glIs{kind}") for kind in GL_KINDS}
        self._limit = 512

    def count(self) -> dict[str, int]:
        counts, highest = {}, 0
        for kind, is_kind in self._is.items():
            live = [name for name in range(1, self._limit) if is_kind(name)]
            counts[kind] = len(live)
            highest = max([highest, *live])
        self._limit = max(512, 2 * highest + 64)
        return counts


@dataclass
class Sample:
    minute: float
    python_mb: float
    python_peak_mb: float
    python_total_mb: float
    rss_mb: float
    files: int
    threads: int
    os_threads: int
    gl: dict[str, int]
    frames: int
    frame_ms: dict[str, float]
    game_frame_ms: dict[str, float]
    caches: dict[str, int] = field(default_factory=dict)
    atlas_mb: float = 0.0
    atlas_pages: int = 0
    pictures: int = 0

    @property
    def gl_total(self) -> int:
        return sum(self.gl.values())


def percentiles(values: list[float]) -> dict[str, float]:
    if len(values) < 2:
        return {"p50": float("nan"), "p95": float("nan"), "p99": float("nan"),
                "max": max(values, default=float("nan"))}
    cuts = statistics.quantiles(values, n=100, method="inclusive")
    return {"p50": cuts[49], "p95": cuts[94], "p99": cuts[98], "max": max(values)}


def format_sample(sample: Sample) -> str:
    gl = " ".join(f"{kind}={count}" for kind, count in sample.gl.items() if count)
    ms = sample.frame_ms
    game = sample.game_frame_ms
    return (f"[{sample.minute:6.2f} min] python {sample.python_mb:7.2f} MB outside the text "
            f"caches ({sample.python_total_mb:.1f} in all, peak {sample.python_peak_mb:.1f}), "
            f"rss {sample.rss_mb:7.1f} MB (less tracemalloc's own), "
            f"files {sample.files}, threads {sample.threads}/{sample.os_threads} os, "
            f"GL {sample.gl_total} ({gl}); {sample.frames} frames, ms p50 {ms['p50']:.2f} "
            f"p95 {ms['p95']:.2f} p99 {ms['p99']:.2f} max {ms['max']:.1f}; game p50 "
            f"{game['p50']:.2f} p95 {game['p95']:.2f}; atlas {sample.atlas_mb:.1f} MB in "
            f"{sample.atlas_pages} pages, {sample.pictures} pictures; bounded caches "
            + " ".join(f"{name}={size}" for name, size in sample.caches.items()))


def growth(samples: list[Sample]) -> list[str]:
    """The figures that grew without bound: above baseline + tolerance, and still rising."""
    if len(samples) < 3:
        return []
    baseline, rest = samples[0], samples[1:]
    half = len(rest) // 2
    found = []
    for name, tolerance in TOLERANCE.items():
        values = [getattr(sample, name) for sample in rest]
        first, last = values[:max(half, 1)], values[max(half, 1):]
        increase = values[-1] - getattr(baseline, name)
        rising = bool(last) and min(last) > max(first)
        if increase > tolerance and rising:
            found.append(f"{name} grew from {getattr(baseline, name)} to {values[-1]} "
                         f"(tolerance {tolerance})")
    return found


# ---------------------------------------------------------------------- driving
@dataclass
class Player:
    """Plays rounds of the demo with posted events, timing every frame."""

    app: object
    frame_ms: list[float] = field(default_factory=list)
    game_frame_ms: list[float] = field(default_factory=list)
    rounds: int = 0
    detours: dict[str, int] = field(default_factory=dict)
    ao_step: int = 0
    fly_frames: int = 20
    """Frames each movement key is held in the game (a test makes rounds quicker)."""

    def frames(self, count: int) -> None:
        for _ in range(count):
            self.app.run(frames=1)
            ms = 1000.0 * self.app.last_frame_seconds
            self.frame_ms.append(ms)
            if self.top() == "game":
                self.game_frame_ms.append(ms)

    def top(self) -> str | None:
        top = self.app.stack.top
        return None if top is None else top.state_id

    def tap(self, key, frames: int = 2) -> None:
        from guikit.events import KeyPressed, KeyReleased

        self.app.post(KeyPressed(key))
        self.app.post(KeyReleased(key))
        self.frames(frames)

    def hold(self, key, frames: int) -> None:
        from guikit.events import KeyPressed, KeyReleased

        self.app.post(KeyPressed(key))
        self.frames(frames)
        self.app.post(KeyReleased(key))
        self.frames(1)

    def drag(self, dx: float, dy: float) -> None:
        from guikit.events import MouseButtonPressed, MouseButtonReleased, MouseMoved

        self.app.post(MouseButtonPressed(100, 100, 3))
        for step in range(1, 5):
            self.app.post(MouseMoved(100 + dx * step / 4, 100 + dy * step / 4))
            self.frames(1)
        self.app.post(MouseButtonReleased(100 + dx, 100 + dy, 3))

    def expect(self, state_id: str, leg: str) -> bool:
        if self.top() == state_id:
            return True
        self.detours[leg] = self.detours.get(leg, 0) + 1
        self.restart()
        return False

    def restart(self) -> None:
        """Back to a fresh title screen, as a new player would find it."""
        stack = self.app.stack
        stack.clear()
        stack.push("title")
        stack.apply_pending_changes()
        self.frames(2)

    def resize(self, size: tuple[int, int]) -> None:
        """A real window resize (SDL makes the event) and a posted Resized, like a test's."""
        import sdl2

        from guikit.events import Resized

        window = getattr(self.app.window, "_window", None)
        if window is not None:
            sdl2.SDL_SetWindowSize(window, *size)
        self.app.post(Resized(*size))
        self.frames(2)

    def play_round(self) -> None:
        from guikit.events import Key

        self.rounds += 1
        self.restart()
        self.tap(Key.RETURN)  # any key: the menu
        if not self.expect("menu", "title to menu"):
            return
        self.resize(RESIZES[self.rounds % len(RESIZES)])
        self.pictures()
        self.settings()
        self.game()
        self.resize(RESIZES[0])

    def pictures(self, count: int = PICTURES_PER_ROUND) -> None:
        """Show `count` new pictures of assorted sizes through the app's renderer, one a
        frame, dropping each; then a frame that lets the renderer free their space."""
        import numpy as np

        from guikit.resources import Picture

        renderer = self.app.renderer
        size = self.app.window.drawable_size
        rng = np.random.default_rng(self.rounds)
        for index in range(count):
            wide = index == 0 and self.rounds % 5 == 0
            width, height = (2100, 40) if wide else tuple(int(v) for v in rng.integers(8, 200, 2))
            pixels = rng.integers(0, 256, (height, width, 4), dtype=np.uint8)
            picture = Picture(pixels, name=f"soak picture {self.rounds}.{index}")
            renderer.begin_frame(*size)
            renderer.image(picture, (8, 8, min(width, 200), min(height, 200)))
            renderer.end_frame()
            del picture
        renderer.begin_frame(*size)
        renderer.fill_rect((0, 0, 4, 4), (0.0, 0.0, 0.0, 1.0))
        renderer.end_frame()

    def settings(self) -> None:
        from guikit.events import Key

        self.tap(Key.DOWN)  # past High Scores
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        if not self.expect("settings", "menu to settings"):
            return
        self.tap(Key.RETURN)  # rebind the first action to J...
        self.tap(Key.J)
        self.tap(Key.RETURN)  # ...and back to W, so the bindings file stays the same size
        self.tap(Key.W)
        self.tap(Key.DOWN)
        self.frames(3)
        self.tap(Key.ESCAPE)
        if self.expect("menu", "settings to menu"):
            self.tap(Key.UP)
            self.tap(Key.UP)

    def game(self) -> None:
        from guikit.events import Key

        self.tap(Key.RETURN, frames=3)
        if not self.expect("loadout", "menu to loadout"):
            return
        self.tap(Key.RETURN, frames=3)  # Start, focused first
        if self.top() == "intro":  # a session's first round opens with the intro: skip it
            self.tap(Key.ESCAPE, frames=3)
        if not self.expect("game", "loadout to game"):
            return
        self.hold(Key.W, self.fly_frames)
        self.hold(Key.A, max(1, self.fly_frames // 2))
        self.drag(40, 10)
        self.tap(Key.M)  # the next AO mode; a different one each round
        for _ in range(self.ao_step % 5):
            self.tap(Key.M, frames=1)
        self.ao_step += 1
        self.frames(8)
        self.tap(Key.V)  # debug views
        self.tap(Key.V)
        self.tap(Key.L)  # lights paused and back
        self.tap(Key.L)
        self.tap(Key.TAB)  # the tuning panel
        self.tap(Key.RIGHT)
        self.tap(Key.LEFT)
        self.tap(Key.TAB)
        self.resize(RESIZES[(self.rounds + 2) % len(RESIZES)])
        self.frames(5)
        self.tap(Key.ESCAPE)
        if not self.expect("pause", "game to pause"):
            return
        self.frames(3)
        self.tap(Key.ESCAPE)  # resume
        if not self.expect("game", "pause to game"):
            return
        self.tap(Key.ESCAPE)
        self.tap(Key.DOWN)
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)  # Back to menu: the pause asks first
        # From Keep playing, where the question puts the focus, to its first button, Back
        # to menu: on its left, or above it where a small window stacks the buttons (the
        # move that finds nothing that way does nothing).
        self.tap(Key.UP)
        self.tap(Key.LEFT)
        self.tap(Key.RETURN)
        self.expect("menu", "pause to menu")

    def take_frames(self) -> tuple[list[float], list[float]]:
        frames, game = self.frame_ms, self.game_frame_ms
        self.frame_ms, self.game_frame_ms = [], []
        return frames, game


def _fonts(app) -> list:
    from guikit.text.font import default_font

    fonts = {id(font): font for font in (default_font(), default_font(bold=True))}
    holder = getattr(app.context, "fonts", None)
    for name in ("regular", "bold"):
        if holder is not None and name in holder:
            fonts[id(holder.get(name))] = holder.get(name)
    return list(fonts.values())


def cache_sizes(app) -> dict[str, int]:
    """Entries in the per-string text caches, least-recently-used and bounded (see
    guikit.text.lru): they fill to their limits, then stay there."""
    fonts = _fonts(app)
    text = getattr(app.renderer, "_text", None)
    return {"font_layouts": sum(font.cache_sizes()["layouts"] for font in fonts),
            "font_measures": sum(font.cache_sizes()["measures"] for font in fonts),
            "text_templates": getattr(text, "cached_texts", 0),
            "fonts": len(fonts)}


CACHE_MODULES = ("*/guikit/text/font.py", "*/guikit/text/lru.py",
                 "*/guikit/render/textquads.py", "*/guikit/render/gl/renderer.py")
"""Where the bounded text caches allocate: the font's layouts, the renderer's templates."""


def python_mb_outside_caches() -> float:
    """Traced Python memory, less what was allocated in `CACHE_MODULES`.

    The text caches fill in the first minutes (the HUD's changing timings add a few
    hundred entries a minute until the least recently used go), so their entries are
    counted (and checked against their limits) on their own; the total is reported too.
    """
    snapshot = tracemalloc.take_snapshot().filter_traces(
        [tracemalloc.Filter(False, pattern) for pattern in CACHE_MODULES])
    return sum(stat.size for stat in snapshot.statistics("filename")) / 2**20


def caches_within_limits(sample: Sample) -> list[str]:
    """The caches holding more entries than their limits allow."""
    from guikit.render.textquads import TEMPLATE_CACHE_ENTRIES
    from guikit.text.font import LAYOUT_CACHE_ENTRIES, MEASURE_CACHE_ENTRIES

    fonts = max(1, sample.caches.get("fonts", 2))
    limits = {"font_layouts": fonts * LAYOUT_CACHE_ENTRIES,
              "font_measures": fonts * MEASURE_CACHE_ENTRIES,
              "text_templates": TEMPLATE_CACHE_ENTRIES}
    return [f"{name} holds {sample.caches[name]} entries, over its limit {limit}"
            for name, limit in limits.items() if sample.caches.get(name, 0) > limit]


def measure(player: Player, counter: GLCounter, started: float) -> Sample:
    import gc

    gc.collect()  # cycles are not leaks: count what survives a collection
    frames, game = player.take_frames()
    current, peak = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    return Sample(minute=(time.perf_counter() - started) / 60.0,
                  python_mb=python_mb_outside_caches(), python_total_mb=current / 2**20,
                  python_peak_mb=peak / 2**20,
                  rss_mb=rss_mb() - tracemalloc.get_tracemalloc_memory() / 2**20,
                  files=open_files(),
                  threads=threading.active_count(), os_threads=os_threads(),
                  gl=counter.count(), frames=len(frames), frame_ms=percentiles(frames),
                  game_frame_ms=percentiles(game), caches=cache_sizes(player.app),
                  **atlas_figures(player.app))


def atlas_figures(app) -> dict[str, float | int]:
    """The UI atlas's numpy pages (MB and count) and the pictures packed in it or held as
    textures of their own."""
    textures = getattr(app.renderer, "atlas_textures", None)
    if textures is None:
        return {}
    pages = textures.atlas.pages
    return {"atlas_mb": sum(page.pixels.nbytes for page in pages) / 2**20,
            "atlas_pages": len(pages), "pictures": getattr(textures, "pictures", 0)}


def print_top_growth(before: tracemalloc.Snapshot, after: tracemalloc.Snapshot,
                     count: int) -> None:
    """The source lines whose live Python memory grew most from `before` to `after`."""
    ignore = [tracemalloc.Filter(False, tracemalloc.__file__)]
    stats = after.filter_traces(ignore).compare_to(before.filter_traces(ignore), "lineno")
    print(f"Python memory grown most since the baseline (top {count}, by line):")
    for stat in stats[:count]:
        frame = stat.traceback[0]
        print(f"  {stat.size_diff / 1024:+9.1f} KiB {stat.count_diff:+7d} blocks  "
              f"{frame.filename}:{frame.lineno}")


MMAP_THRESHOLD = "131072"


def fixed_mmap_threshold() -> None:
    """Run again with glibc's mmap threshold fixed at 128 KiB, unless it already is.

    glibc raises its threshold each time a large mmapped block is freed, so after
    the scene's render targets are freed and reallocated at a new window size,
    later blocks of that size come from the heap, whose top cannot shrink past
    blocks still in use: RSS climbs with every resize with nothing leaked. Measured
    with 25 resizes in the Game state: +30 MB and rising with the dynamic
    threshold, flat (a repeating 187-208 MB cycle) with it fixed. Fixed, RSS shows
    leaks rather than the allocator's choices. The variable must be set before
    the process starts, hence the exec.
    """
    if not sys.platform.startswith("linux") or os.environ.get("MALLOC_MMAP_THRESHOLD_"):
        return
    env = {**os.environ, "MALLOC_MMAP_THRESHOLD_": MMAP_THRESHOLD}
    os.execve(sys.executable, [sys.executable, *sys.argv], env)


def parse_size(text: str) -> tuple[int, int]:
    width, _, height = text.lower().partition("x")
    return int(width), int(height)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python bench/soak.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--minutes", type=float, default=10.0, help="how long (default 10)")
    parser.add_argument("--interval", type=float, default=60.0,
                        help="seconds between reports (default 60)")
    parser.add_argument("--size", type=parse_size, default=(640, 360), metavar="WxH",
                        help="the window size between resizes (default 640x360)")
    parser.add_argument("--glibc-malloc-as-is", action="store_true",
                        help="keep glibc's dynamic mmap threshold (see fixed_mmap_threshold)")
    parser.add_argument("--top", type=int, default=10, metavar="N",
                        help="print the N source lines whose Python memory grew most between "
                             "the baseline and the end (tracemalloc snapshots; 0: none)")
    args = parser.parse_args(argv)
    if not args.glibc_malloc_as_is:
        fixed_mmap_threshold()
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    tracemalloc.start()
    from demo import build_app

    config = tempfile.mkdtemp(prefix="guikit-soak-")
    app = build_app(headless=True, size=args.size, config_dir=config)
    samples: list[Sample] = []
    with app:
        player = Player(app)
        counter = GLCounter()
        started = time.perf_counter()
        deadline = started + 60.0 * args.minutes
        next_report = started + args.interval
        print(f"soaking the demo for {args.minutes:g} min, a report every {args.interval:g} s",
              flush=True)
        for _ in range(WARMUP_ROUNDS):
            player.play_round()
        samples.append(measure(player, counter, started))
        print(format_sample(samples[-1]), "<- baseline, after the warm-up rounds", flush=True)
        first_snapshot = tracemalloc.take_snapshot() if args.top > 0 else None
        next_report = time.perf_counter() + args.interval
        while True:
            player.play_round()
            now = time.perf_counter()
            if now >= next_report or now >= deadline:
                samples.append(measure(player, counter, started))
                print(format_sample(samples[-1]), flush=True)
                next_report += args.interval
            if now >= deadline:
                break
        if first_snapshot is not None:
            print_top_growth(first_snapshot, tracemalloc.take_snapshot(), args.top)
    print(f"{player.rounds} rounds; routes that missed their screen: {player.detours or 'none'}")
    grown = growth(samples) + [line for sample in samples[-1:]
                               for line in caches_within_limits(sample)]
    for line in grown:
        print(f"GROWTH: {line}")
    if len(samples) < 3:
        print("too few samples to judge growth (run at least three intervals)")
    print("no growth" if not grown else "growth found")
    return 1 if grown else 0


if __name__ == "__main__":
    sys.exit(main())
