"""Frame cost of guikit's GLRenderer against pygame_gui 0.6 on pygame-ce, screen by screen.

Each library runs in its own process (pygame and pysdl2 must not share one),
started by this script in the same invocation, over several alternating rounds;
every figure is a median over frames, then over rounds. All at 1280x720 into an
offscreen framebuffer; a guikit frame ends with glFinish, so the rasteriser's
work is in the time (llvmpipe rasterises on its own threads).

The screens:

* buttons1000: 1,000 buttons of 120x30 in 10 columns (most rows lie below the
  window, as in a long scrolled list), under a full-screen backdrop fill; the
  host clears first (and, for guikit, also with `cleared=False`). Unchanged,
  and the selection moved one step (a Down key tap; pygame_gui: unselect one
  button, select the next) among the 200 buttons on screen.
* settings30: a settings screen of 30 rows, a Label and a Button each, under a
  backdrop fill. Unchanged, and the pointer moving onto the next row's button
  each frame (pygame_gui: its real pointer moved, so its button is hovered).
  Measured twice for guikit: over a frame the host cleared, and with
  `begin_frame(cleared=False)` (the host did not clear: the backdrop covers the
  window, as pygame's `screen.fill` does).
* hud12: 12 Labels (score, timer, fps, ...) whose texts change every frame,
  over a frame the host cleared (as over a 3D view); no backdrop.
* text1: one Label of about 30 characters changing every frame (Python-side
  cost of a text change and its redraw).
* ".own" rows: the same with `GLRenderer(preserve_state=False)`, a host that sets
  its own GL state (no state snapshot around a flush).
* settings40: a 40-row settings screen in a layout box anchored at the centre
  of the window: unchanged, the selection moved (Down key), one caption changed.
  Built with `guikit.VBox`/`guikit.HBox` when this guikit has them, else with
  hand-placed rows at the same positions (the report says which).
* screen: the settings screen of bench/frame_settings.py (Tabs, Slider, Checkbox,
  Dropdown, Selector, TextInput, a 1,000-row list, a Dialog) at 1024x640 over a
  frame the host cleared: unchanged, the slider dragged, a Label changed, the hover
  moving down the list, the dialog open. pygame_gui runs the same screen built with
  its own widgets.
* surface: the same screen through guikit's `SurfaceOverlay` onto pygame's display
  surface, in a pygame process: each frame the host fills the screen, hands the
  overlay its events and lets it draw (pygame_gui's loop, with `manager.update` and
  `draw_ui`).
* empty: begin_frame + end_frame with only a full-screen backdrop, and with
  nothing at all; floor: a bare glClear + glFinish (pygame: `screen.fill`).

Neither library presents (no buffer swap, no `display.flip`): both frames end when
the frame is drawn (guikit's with glFinish, pygame's software blits are done when
they return), into a 1280x720 target of the same window size.

"UI x" divides what each library adds over its own host's floor, measured in the
same worker: guikit's wall minus a bare glClear + glFinish (only where the host
clears), pygame_gui's minus a bare `screen.fill`. On llvmpipe that floor alone
(0.7-3 ms with the machine's load) can exceed pygame_gui's whole frame, so the
whole-frame ratio measures the software rasteriser's clear as much as the UI; the
targets stay on the whole frame.

Every case reports wall time and the main thread's CPU time over the whole frame
(`time.thread_time`: it leaves out llvmpipe's rasteriser threads, so it stands in
for what a machine with a GPU would spend on the calling thread), for both libraries.

guikit's Python-side time is the CPU time of the calling thread from the start
of the frame to the return of end_frame (`time.thread_time`): guikit's own work
plus what llvmpipe does synchronously on that thread (a blit's copy), not the
time spent waiting for llvmpipe's rasteriser threads. For the 1,000 buttons the
earlier bench's figure is printed too (wall time of begin_frame + draw +
end_frame on an idle pipeline with no host clear).

Run:  python bench/gui_frame.py [--frames 150] [--rounds 3] [--cases a,b]
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

# Measure the guikit of this checkout, not whichever one the environment installed.
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

WIDTH, HEIGHT = 1280, 720
COUNT, COLUMNS = 1000, 10
BUTTON_W, BUTTON_H = 120, 30
# The selection moves through the buttons on screen (the first 20 rows), as a player sees it.
VISIBLE = 200
ROW_PITCH, ROW_H, LABEL_X, BUTTON_X, ROW_BUTTON_W = 22, 20, 380, 700, 200
BACKDROP = (13 / 255, 16 / 255, 23 / 255, 1.0)
HUD_SPOTS = [(16 + 420 * (i % 3), 12 + 30 * (i // 3)) for i in range(9)] + [
    (16, 680), (560, 680), (1100, 680)]
CASES = ("buttons1000", "settings30", "hud12", "text1", "settings40", "screen", "surface",
         "empty", "floor")


def _layout(index: int) -> tuple[int, int]:
    return 8 + (index % COLUMNS) * (BUTTON_W + 6), 8 + (index // COLUMNS) * (BUTTON_H + 4)


def _row_geometry(rows: int) -> tuple[int, int, int]:
    """(row pitch, row height, text size): 40 rows must fit the window too."""
    return (ROW_PITCH, ROW_H, 14) if rows <= 30 else (17, 16, 12)


def _row_top(index: int, rows: int) -> int:
    pitch = _row_geometry(rows)[0]
    return (HEIGHT - rows * pitch) // 2 + index * pitch


def _hud_text(index: int, frame: int) -> str:
    return (f"Score {frame * 37 + index:08d}", f"Time {frame // 3600:02d}:"
            f"{frame // 60 % 60:02d}.{frame % 60:02d}", f"FPS {59 + frame % 3}")[index % 3]


def _caption_text(frame: int) -> str:
    return f"Score {frame * 73:07d}  Time {frame % 6000 / 100:06.2f}s"


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000.0


# -- guikit -------------------------------------------------------------------------------


class _GuikitBench:
    """Runs each case with its own renderer in one GL context."""

    def __init__(self, frames: int) -> None:
        os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
        from guikit.backends.sdl import SDLWindow

        self.window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
        self.window.make_current()
        from OpenGL import GL

        from guikit.gl import Framebuffer, Texture2D
        from guikit.render.gl import GLRenderer

        self.gl = GL
        self.frames = frames
        self.target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
        self.renderer_type = GLRenderer
        # An older guikit had no way to say the host did not clear.
        self.can_keep = "cleared" in inspect.signature(GLRenderer.begin_frame).parameters
        # A host that sets its own GL state (preserve_state=False): measured where this
        # guikit's flushes then skip the state snapshot (an older one still queried).
        from guikit.render import gl as gl_module

        self.can_own = hasattr(gl_module.GLRenderer, "host_sample_buffers")

    def close(self) -> None:
        self.target.release()
        self.window.close()

    def measure(self, roots: list, *, update: Callable[[int], None] | None = None,
                backdrop: bool = True, clear: bool = True, renderer=None,
                legacy_python: bool = False, target=None) -> dict:
        """Median wall, main-thread CPU and Python-side ms of `frames` frames (into
        `target`, the 1280x720 framebuffer if None), and the last frame's stats."""
        gl = self.gl
        own = renderer is None
        renderer = renderer or self.renderer_type()
        keep = {} if clear or not self.can_keep else {"cleared": False}
        target = target or self.target
        width, height = target.size
        totals, python, cpus = [], [], []

        def frame(number: int) -> tuple[float, float, float]:
            gl.glFinish()
            start = time.perf_counter()
            cpu = time.thread_time()
            if update is not None:
                update(number)
            target.use()
            if clear:
                gl.glClearColor(*BACKDROP)
                gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            renderer.begin_frame(width, height, **keep)
            if backdrop:
                renderer.fill_rect((0, 0, width, height), BACKDROP)
            for root in roots:
                root.draw(renderer)
            renderer.end_frame()
            middle = time.thread_time()
            gl.glFinish()
            return time.perf_counter() - start, middle - cpu, time.thread_time() - cpu

        for number in range(30):
            frame(number)
        for number in range(30, 30 + self.frames):
            total, py, whole = frame(number)
            totals.append(total)
            python.append(py)
            cpus.append(whole)
        stats = renderer.stats
        if legacy_python:
            python = [self._legacy_python(renderer, roots) for _ in range(self.frames)]
        result = {"ms": _median_ms(totals), "cpu_ms": _median_ms(cpus),
                  "python_ms": _median_ms(python),
                  "draw_calls": stats.draw_calls, "quads": stats.quads,
                  "repainted": stats.repainted_quads, "rebuilds": stats.vertex_rebuilds,
                  "direct_flushes": stats.direct_flushes}
        if own:
            renderer.release()
        return result

    def _legacy_python(self, renderer, roots: list) -> float:
        """The earlier bench's Python-side figure: wall time of begin_frame + backdrop + draw +
        end_frame on an idle pipeline, the host not clearing, no glFinish."""
        self.target.use()
        self.gl.glFinish()
        start = time.perf_counter()
        renderer.begin_frame(WIDTH, HEIGHT)
        renderer.fill_rect((0, 0, WIDTH, HEIGHT), BACKDROP)
        for root in roots:
            root.draw(renderer)
        renderer.end_frame()
        elapsed = time.perf_counter() - start
        self.gl.glFinish()
        return elapsed

    def floor(self) -> dict:
        gl = self.gl
        samples, cpus = [], []
        for number in range(30 + self.frames):
            gl.glFinish()
            start = time.perf_counter()
            cpu = time.thread_time()
            self.target.use()
            gl.glClearColor(*BACKDROP)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            gl.glFinish()
            if number >= 30:
                samples.append(time.perf_counter() - start)
                cpus.append(time.thread_time() - cpu)
        return {"ms": _median_ms(samples), "cpu_ms": _median_ms(cpus), "python_ms": 0.0,
                "draw_calls": 0}


def _guikit_buttons(bench: _GuikitBench, out: dict) -> None:
    from guikit import Button, Container

    menu = Container()
    for index in range(COUNT):
        menu.pack(Button(f"Button {index}", position=_layout(index), size=(BUTTON_W, BUTTON_H),
                         text_size=14))
    def move(_: int) -> None:
        if menu.selected_index == VISIBLE - 1:
            menu.select(0)
        else:
            _step_down(menu)

    renderer = bench.renderer_type()
    out["buttons1000.unchanged"] = bench.measure([menu], renderer=renderer)
    out["buttons1000.unchanged.legacy-python"] = bench.measure([menu], renderer=renderer,
                                                               legacy_python=True)
    out["buttons1000.moved"] = bench.measure([menu], update=move, renderer=renderer)
    if bench.can_keep:
        out["buttons1000.unchanged.kept"] = bench.measure([menu], clear=False,
                                                          renderer=renderer)
        out["buttons1000.moved.kept"] = bench.measure([menu], update=move, clear=False,
                                                      renderer=renderer)
    renderer.release()
    direct = bench.renderer_type(layer_cache=False)
    out["buttons1000.unchanged.no-cache"] = bench.measure([menu], renderer=direct)
    direct.release()


def _step_down(root) -> None:
    """A Down key tap: press and release (guikit navigates on one of them)."""
    from guikit.events import Key, KeyPressed, KeyReleased

    root.handle_event(KeyPressed(Key.DOWN))
    root.handle_event(KeyReleased(Key.DOWN))


def _settings_screen(rows: int):
    from guikit import Button, Container, Label

    screen = Container()
    buttons = []
    for index in range(rows):
        top = _row_top(index, rows)
        _, height, text = _row_geometry(rows)
        screen.pack(Label(f"Setting {index + 1}: option name", size=text,
                          position=(LABEL_X, top + 2)))
        buttons.append(screen.pack(Button(f"Value {index}", position=(BUTTON_X, top),
                                          size=(ROW_BUTTON_W, height), text_size=text)))
    return screen, buttons


def _guikit_settings(bench: _GuikitBench, out: dict) -> None:
    from guikit.events import MouseMoved

    screen, _ = _settings_screen(30)

    def hover(number: int) -> None:
        screen.handle_event(MouseMoved(BUTTON_X + 50, _row_top(number % 30, 30) + 10))

    for clear, suffix in ((True, ""), (False, ".kept")):
        if not clear and not bench.can_keep:
            continue
        renderer = bench.renderer_type()
        out[f"settings30.unchanged{suffix}"] = bench.measure([screen], clear=clear,
                                                             renderer=renderer)
        out[f"settings30.hover{suffix}"] = bench.measure([screen], update=hover, clear=clear,
                                                         renderer=renderer)
        renderer.release()
    if bench.can_keep and bench.can_own:
        owned = bench.renderer_type(preserve_state=False)
        out["settings30.hover.kept.own"] = bench.measure([screen], update=hover, clear=False,
                                                         renderer=owned)
        owned.release()


def _guikit_hud(bench: _GuikitBench, out: dict) -> None:
    from guikit import Container, Label

    hud = Container()
    labels = [hud.pack(Label(_hud_text(i, 0), size=16, position=spot))
              for i, spot in enumerate(HUD_SPOTS)]

    def change(number: int) -> None:
        for index, label in enumerate(labels):
            label.text = _hud_text(index, number)

    out["hud12.changing"] = bench.measure([hud], update=change, backdrop=False)


def _guikit_text(bench: _GuikitBench, out: dict) -> None:
    from guikit import Container, Label

    root = Container()
    label = root.pack(Label(_caption_text(0), size=16, position=(40, 40)))

    def change(number: int) -> None:
        label.text = _caption_text(number)

    out["text1.changing"] = bench.measure([root], update=change, backdrop=False)
    out["text1.unchanged"] = bench.measure([root], backdrop=False)
    if bench.can_own:
        for case, update in (("changing", change), ("unchanged", None)):
            owned = bench.renderer_type(preserve_state=False)
            out[f"text1.{case}.own"] = bench.measure([root], update=update, backdrop=False,
                                                     renderer=owned)
            owned.release()


def _vbox_settings(rows: int):
    """The 40-row screen in guikit's layout boxes, or hand-placed when there are none."""
    import guikit
    from guikit import Button, Label

    vbox_type = getattr(guikit, "VBox", None)
    hbox_type = getattr(guikit, "HBox", None)
    if vbox_type is None or hbox_type is None:
        screen, buttons = _settings_screen(rows)
        return screen, buttons, [c for c in screen.children if isinstance(c, Label)], False
    pitch, height, text = _row_geometry(rows)
    box = vbox_type(spacing=pitch - height)
    if hasattr(box, "window_size"):
        box.window_size = (WIDTH, HEIGHT)
    buttons, labels = [], []
    for index in range(rows):
        row = hbox_type(spacing=BUTTON_X - LABEL_X - 280)
        labels.append(row.pack(Label(f"Setting {index + 1}: option name", size=text)))
        buttons.append(row.pack(Button(f"Value {index}", size=(ROW_BUTTON_W, height),
                                       text_size=text)))
        box.pack(row)
    _anchor_centre(box)
    return box, buttons, labels, True


def _anchor_centre(box) -> None:
    """Anchor a layout box at the window's centre with whichever spelling guikit has."""
    anchor = getattr(box, "anchor_to", None) or getattr(box, "anchor", None)
    if callable(anchor):
        anchor("center")
    else:
        box.anchor = "center"
    if hasattr(box, "layout"):
        box.layout()


def _guikit_settings40(bench: _GuikitBench, out: dict) -> None:
    screen, buttons, _, laid_out = _vbox_settings(40)
    out["settings40.layout"] = "guikit.VBox" if laid_out else "hand-placed rows"

    def move(_: int) -> None:
        _step_down(screen)

    def caption(number: int) -> None:
        buttons[7].text = f"Value {number % 1000}"

    renderer = bench.renderer_type()
    for case, update in (("unchanged", None), ("moved", move), ("caption", caption)):
        out[f"settings40.{case}"] = bench.measure([screen], update=update, renderer=renderer)
        if bench.can_keep:
            out[f"settings40.{case}.kept"] = bench.measure([screen], update=update, clear=False,
                                                           renderer=renderer)
    renderer.release()
    if bench.can_keep and bench.can_own:
        owned = bench.renderer_type(preserve_state=False)
        for case, update in (("moved", move), ("caption", caption)):
            out[f"settings40.{case}.kept.own"] = bench.measure(
                [screen], update=update, clear=False, renderer=owned)
        owned.release()


def _guikit_screen(bench: _GuikitBench, out: dict) -> None:
    """The settings screen of bench/frame_settings.py at 1024x640 over a frame the host
    cleared, as a 3D game does (no backdrop: the host's clear shows between widgets)."""
    from frame_settings import CASES as SCREEN_CASES
    from frame_settings import HEIGHT as SCREEN_H
    from frame_settings import WIDTH as SCREEN_W
    from frame_settings import GuikitScreen

    from guikit.gl import Framebuffer, Texture2D

    target = Framebuffer(Texture2D(SCREEN_W, SCREEN_H, "rgba8"))
    screen = GuikitScreen()
    renderer = bench.renderer_type()
    for case in SCREEN_CASES:
        update = screen.prepare(case)
        out[f"screen.{case}"] = bench.measure([screen], update=update, backdrop=False,
                                              renderer=renderer, target=target)
    screen.prepare("unchanged")
    renderer.release()
    target.release()


def _guikit_empty(bench: _GuikitBench, out: dict) -> None:
    out["empty.backdrop"] = bench.measure([])
    out["empty.nothing"] = bench.measure([], backdrop=False)
    out["floor.clear+finish"] = bench.floor()


def run_guikit(frames: int, cases: list[str]) -> dict:
    """Measure guikit in this process."""
    bench = _GuikitBench(frames)
    out: dict = {}
    runners = {"buttons1000": _guikit_buttons, "settings30": _guikit_settings,
               "hud12": _guikit_hud, "text1": _guikit_text, "settings40": _guikit_settings40,
               "screen": _guikit_screen, "empty": _guikit_empty, "floor": lambda b, o: None}
    for case in cases:
        if case in runners:
            runners[case](bench, out)
    bench.close()
    return out


# -- guikit on a pygame Surface ------------------------------------------------------------


def _pygame_display(width: int, height: int):
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame

    pygame.init()
    return pygame, pygame.display.set_mode((width, height))


def _timed_frames(frames: int, frame: Callable[[int], None]) -> dict:
    """Median wall and main-thread CPU ms of `frames` frames after 30 warm-up frames."""
    walls, cpus = [], []
    for number in range(30 + frames):
        start = time.perf_counter()
        cpu = time.thread_time()
        frame(number)
        if number >= 30:
            walls.append(time.perf_counter() - start)
            cpus.append(time.thread_time() - cpu)
    return {"ms": _median_ms(walls), "cpu_ms": _median_ms(cpus)}


def run_surface(frames: int, cases: list[str]) -> dict:
    """guikit's SurfaceOverlay on pygame's display surface: the host fills the screen,
    hands the overlay its events and lets it draw, every frame (pygame_gui's loop)."""
    from frame_settings import BACKGROUND, GuikitScreen
    from frame_settings import CASES as SCREEN_CASES
    from frame_settings import HEIGHT as SCREEN_H
    from frame_settings import WIDTH as SCREEN_W

    out: dict = {}
    if "surface" not in cases:
        return out
    pygame, display = _pygame_display(SCREEN_W, SCREEN_H)
    from guikit.backends.pygame import SurfaceOverlay

    screen = GuikitScreen()
    overlay = SurfaceOverlay(screen.root, gamepads=False)
    for case in SCREEN_CASES:
        update = screen.prepare(case)

        def frame(number: int, update=update) -> None:
            if update is not None:
                update(number)
            for event in pygame.event.get():
                overlay.handle_event(event)
            display.fill(BACKGROUND)
            overlay.draw(display)

        out[f"surface.{case}"] = _timed_frames(frames, frame)
        stats = overlay.renderer.stats
        out[f"surface.{case}"]["quads"] = stats.quads
    overlay.release()
    pygame.quit()
    return out


# -- pygame_gui ---------------------------------------------------------------------------


def run_pygame_gui(frames: int, cases: list[str]) -> dict:
    """Measure pygame_gui in this process, each screen with its own UIManager."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    screen = pygame.display.set_mode((WIDTH, HEIGHT))
    fill = tuple(round(c * 255) for c in BACKDROP[:3])
    out: dict = {"version": _version("pygame_gui")}

    def measure(manager, update=None, *, background: bool = True) -> dict:
        def frame(number: int) -> None:
            if update is not None:
                update(number)
            for event in pygame.event.get():
                manager.process_events(event)
            manager.update(1 / 60)
            screen.fill(fill if background else (0, 0, 0))
            manager.draw_ui(screen)

        return _timed_frames(frames, frame)

    rect = pygame.Rect
    if "buttons1000" in cases:
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        buttons = [pygame_gui.elements.UIButton(relative_rect=rect(*_layout(i), BUTTON_W,
                                                                   BUTTON_H),
                                                text=f"Button {i}", manager=manager)
                   for i in range(COUNT)]
        selected = [0]
        buttons[0].select()

        def move(_: int) -> None:
            buttons[selected[0]].unselect()
            selected[0] = (selected[0] + 1) % VISIBLE
            buttons[selected[0]].select()

        out["buttons1000.unchanged"] = measure(manager)
        out["buttons1000.moved"] = measure(manager, move)
    for rows, case in ((30, "settings30"), (40, "settings40")):
        if case not in cases:
            continue
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        buttons = []
        for index in range(rows):
            top = _row_top(index, rows)
            height = _row_geometry(rows)[1]
            pygame_gui.elements.UILabel(rect(LABEL_X, top, 260, height),
                                        f"Setting {index + 1}: option name", manager=manager)
            buttons.append(pygame_gui.elements.UIButton(rect(BUTTON_X, top, ROW_BUTTON_W, height),
                                                        f"Value {index}", manager=manager))
        out[f"{case}.unchanged"] = measure(manager)
        if case == "settings30":
            def hover(number: int) -> None:
                pygame.mouse.set_pos((BUTTON_X + 50, _row_top(number % 30, 30) + 10))

            out["settings30.hover"] = measure(manager, hover)
            continue
        selected = [0]
        buttons[0].select()

        def select_next(_: int, buttons=buttons, selected=selected) -> None:
            buttons[selected[0]].unselect()
            selected[0] = (selected[0] + 1) % len(buttons)
            buttons[selected[0]].select()

        def caption(number: int, buttons=buttons) -> None:
            buttons[7].set_text(f"Value {number % 1000}")

        out["settings40.moved"] = measure(manager, select_next)
        out["settings40.caption"] = measure(manager, caption)
    if "hud12" in cases:
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        labels = [pygame_gui.elements.UILabel(rect(x, y, 300, 24), _hud_text(i, 0),
                                              manager=manager)
                  for i, (x, y) in enumerate(HUD_SPOTS)]

        def change(number: int) -> None:
            for index, label in enumerate(labels):
                label.set_text(_hud_text(index, number))

        out["hud12.changing"] = measure(manager, change, background=False)
    if "text1" in cases:
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        label = pygame_gui.elements.UILabel(rect(40, 40, 400, 24), _caption_text(0),
                                            manager=manager)
        out["text1.changing"] = measure(manager, lambda n: label.set_text(_caption_text(n)),
                                        background=False)
    if "empty" in cases:
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        out["empty.backdrop"] = measure(manager)
        out["floor.clear+finish"] = _timed_frames(frames, lambda _: screen.fill(fill))
    if "screen" in cases or "surface" in cases:
        out.update(_pygame_gui_screen(pygame, frames))
    pygame.quit()
    return out


def _pygame_gui_screen(pygame, frames: int) -> dict:
    """The settings screen in pygame_gui at 1024x640, case by case."""
    from frame_settings import BACKGROUND, PygameGuiScreen
    from frame_settings import CASES as SCREEN_CASES
    from frame_settings import HEIGHT as SCREEN_H
    from frame_settings import WIDTH as SCREEN_W

    display = pygame.display.set_mode((SCREEN_W, SCREEN_H))
    screen = PygameGuiScreen()
    manager = screen.manager

    def pump(_: int = 0) -> None:
        for event in pygame.event.get():
            manager.process_events(event)
        manager.update(1 / 60)
        display.fill(BACKGROUND)
        manager.draw_ui(display)

    out = {}
    for case in SCREEN_CASES:
        update = screen.prepare(case, pump)

        def frame(number: int, update=update) -> None:
            if update is not None:
                update(number)
            pump()

        out[f"screen.{case}"] = _timed_frames(frames, frame)
    return out


def _version(package: str) -> str:
    from importlib.metadata import version

    return version(package)


# -- the report ---------------------------------------------------------------------------


def _median_runs(runs: list[dict]) -> dict:
    """Each case's numeric entries, median over the runs (other entries from the first)."""
    merged: dict = {}
    for case, value in runs[0].items():
        if not isinstance(value, dict):
            merged[case] = value
            continue
        merged[case] = {key: (statistics.median(run[case][key] for run in runs)
                              if isinstance(entry, float) else entry)
                        for key, entry in value.items()}
    return merged


def _spawn(kind: str, frames: int, cases: list[str], script: str = __file__) -> dict:
    """Run `script` (this bench, or one that shares its worker arguments) as a `kind`
    worker for `cases` and return the JSON it printed last."""
    command = [sys.executable, script, "--worker", kind, "--frames", str(frames),
               "--cases", ",".join(cases)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


_ROWS = (
    ("buttons1000.unchanged", "1,000 buttons, unchanged"),
    ("buttons1000.moved", "1,000 buttons, selection moved"),
    ("buttons1000.unchanged.kept", "1,000 buttons, unchanged, host keeps"),
    ("buttons1000.moved.kept", "1,000 buttons, selection moved, host keeps"),
    ("buttons1000.unchanged.no-cache", "1,000 buttons, unchanged, no layer cache"),
    ("settings30.unchanged", "settings 30 rows, unchanged, host clears"),
    ("settings30.unchanged.kept", "settings 30 rows, unchanged, host keeps"),
    ("settings30.hover", "settings 30 rows, hover moves, host clears"),
    ("settings30.hover.kept", "settings 30 rows, hover moves, host keeps"),
    ("settings30.hover.kept.own", "  the same, preserve_state=False"),
    ("hud12.changing", "HUD 12 labels changing, cleared frame"),
    ("text1.changing", "one 30-char label changing"),
    ("text1.unchanged", "one 30-char label unchanged"),
    ("text1.changing.own", "  changing, preserve_state=False"),
    ("text1.unchanged.own", "  unchanged, preserve_state=False"),
    ("settings40.unchanged", "VBox 40 rows, unchanged, host clears"),
    ("settings40.unchanged.kept", "VBox 40 rows, unchanged, host keeps"),
    ("settings40.moved", "VBox 40 rows, selection moved, host clears"),
    ("settings40.moved.kept", "VBox 40 rows, selection moved, host keeps"),
    ("settings40.caption", "VBox 40 rows, caption changed, host clears"),
    ("settings40.caption.kept", "VBox 40 rows, caption changed, host keeps"),
    ("settings40.moved.kept.own", "  moved, host keeps, preserve_state=False"),
    ("settings40.caption.kept.own", "  caption, host keeps, preserve_state=False"),
    ("screen.unchanged", "settings screen 1024x640, unchanged, host clears"),
    ("screen.slider", "settings screen, slider dragged, host clears"),
    ("screen.label", "settings screen, label changed, host clears"),
    ("screen.hover", "settings screen, hover moving, host clears"),
    ("screen.dialog", "settings screen, dialog open, host clears"),
    ("surface.unchanged", "SurfaceOverlay screen, unchanged"),
    ("surface.slider", "SurfaceOverlay screen, slider dragged"),
    ("surface.label", "SurfaceOverlay screen, label changed"),
    ("surface.hover", "SurfaceOverlay screen, hover moving"),
    ("surface.dialog", "SurfaceOverlay screen, dialog open"),
    ("empty.backdrop", "empty frame, backdrop fill"),
    ("empty.nothing", "empty frame, nothing drawn"),
    ("floor.clear+finish", "floor: glClear + glFinish"),
)


def _peer_key(key: str) -> str:
    if key.startswith("surface."):
        key = "screen." + key.removeprefix("surface.")
    return key.removesuffix(".own").removesuffix(".kept").removesuffix(".no-cache")


def _cell(value: float | None, width: int, digits: int = 3) -> str:
    return f"{value:>{width}.{digits}f}" if value is not None else f"{'-':>{width}}"


def report(ours: dict, peer: dict, rounds: int, frames: int) -> None:
    """Print the table, the ratios and the targets."""
    print(f"guikit against pygame_gui {peer['version']} at {WIDTH}x{HEIGHT}, medians of {frames} "
          f"frames over {rounds} alternating rounds (a shared, noisy machine)")
    if "settings40.layout" in ours:
        print(f"settings40 built with: {ours['settings40.layout']}")
    print("wall: the whole frame; cpu: the main thread's CPU time over it (time.thread_time, "
          "without llvmpipe's rasteriser threads); python: guikit's CPU time until end_frame "
          "returns; ratios against pygame_gui's wall time")
    print(f"{'case':<50}{'wall':>8}{'cpu':>8}{'python':>8}{'calls':>6}{'peer':>8}"
          f"{'p.cpu':>8}{'wall x':>7}{'cpu x':>7}{'UI x':>7}")
    floor = ours.get("floor.clear+finish", {}).get("ms")
    peer_floor = peer.get("floor.clear+finish", {}).get("ms")
    for key, title in _ROWS:
        if key not in ours:
            continue
        row = ours[key]
        other = peer.get(_peer_key(key), {})
        wall = other.get("ms")
        ratio = _cell(row["ms"] / wall, 7, 2) if wall else _cell(None, 7)
        cpu_ratio = _cell(row["cpu_ms"] / wall, 7, 2) if wall and "cpu_ms" in row else \
            _cell(None, 7)
        print(f"{title:<50}{row['ms']:>8.3f}{_cell(row.get('cpu_ms'), 8)}"
              f"{_cell(row.get('python_ms'), 8)}{row.get('draw_calls', '-'):>6}"
              f"{_cell(wall, 8)}{_cell(other.get('cpu_ms'), 8)}{ratio}{cpu_ratio}"
              f"{_over_floor(key, row['ms'], wall, floor, peer_floor)}")
    if floor:
        for key in ("empty.backdrop", "empty.nothing"):
            if key in ours:
                print(f"{key}: {ours[key]['ms'] / floor:.2f}x the glClear + glFinish floor "
                      f"(target <= 1.3x)")
    if "text1.changing" in ours:
        own = ours.get("text1.changing.own")
        print(f"one label's text change + redraw, Python-side: "
              f"{ours['text1.changing']['python_ms']:.3f} ms"
              + (f", {own['python_ms']:.3f} ms with preserve_state=False" if own else "")
              + " (target <= 0.15 ms)")
    _print_targets(ours, peer)
    if "buttons1000.unchanged" in ours:
        print(f"1,000 buttons, Python-side unchanged frame: "
              f"{ours['buttons1000.unchanged']['python_ms']:.3f} ms CPU, "
              f"{ours['buttons1000.unchanged.legacy-python']['python_ms']:.3f} ms as the earlier "
              f"bench measured it (target <= 0.3 ms); "
              f"vertex rebuilds unchanged: {ours['buttons1000.unchanged']['rebuilds']}")


def _over_floor(key: str, ours: float, peer: float | None, floor: float | None,
                peer_floor: float | None) -> str:
    """What guikit adds over its host's floor against what pygame_gui adds over its own:
    only for the 1280x720 GL cases (the floors are measured at that size)."""
    if (not (peer and floor and peer_floor) or key.startswith(("screen.", "surface."))
            or key.startswith(("empty.", "floor.")) or peer <= peer_floor):
        return _cell(None, 7)
    added = ours - (0.0 if ".kept" in key else floor)
    return _cell(max(added, 0.0) / (peer - peer_floor), 7, 2)


_SURFACE_TARGETS = {"surface.unchanged": 0.5, "surface.slider": 1.0, "surface.label": 1.0,
                    "surface.hover": 1.0, "surface.dialog": 0.5}
_GAME_SIZED = ("settings30.unchanged", "settings30.hover", "hud12.changing")


def _print_targets(ours: dict, peer: dict) -> None:
    """Issue 21's targets, as ratios to pygame_gui's frame in this invocation."""
    for key, target in _SURFACE_TARGETS.items():
        other = peer.get(_peer_key(key), {}).get("ms")
        if key in ours and other:
            ratio = ours[key]["ms"] / other
            print(f"{key}: {ratio:.2f}x pygame_gui, cpu {ours[key]['cpu_ms'] / other:.2f}x "
                  f"(target <= {target}x) {'met' if ratio <= target else 'MISSED'}")
    for key in _GAME_SIZED:
        other = peer.get(key, {}).get("ms")
        if key in ours and other:
            wall, cpu = ours[key]["ms"] / other, ours[key]["cpu_ms"] / other
            print(f"{key} (GL, host clears): wall {wall:.2f}x (target <= 1.0x) "
                  f"{'met' if wall <= 1.0 else 'MISSED'}, main-thread cpu {cpu:.2f}x "
                  f"(target <= 0.5x) {'met' if cpu <= 0.5 else 'MISSED'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=150, help="frames measured per case")
    parser.add_argument("--rounds", type=int, default=3,
                        help="alternating runs of each library; figures are medians over them")
    parser.add_argument("--cases", default=",".join(CASES),
                        help=f"comma-separated, from {', '.join(CASES)}")
    parser.add_argument("--worker", choices=["guikit", "surface", "pygame_gui"],
                        help=argparse.SUPPRESS)
    parser.add_argument("--json", help="also write the merged figures to this file")
    args = parser.parse_args()
    cases = [case for case in args.cases.split(",") if case]
    unknown = sorted(set(cases) - set(CASES))
    if unknown:
        raise SystemExit(f"unknown case(s) {unknown}; known: {list(CASES)}")
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.frames, cases)))
        return
    if args.worker == "surface":
        print(json.dumps(run_surface(args.frames, cases)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.frames, cases)))
        return
    # Alternate the two libraries: the machine is shared and its load drifts.
    peers, oursl = [], []
    gl_cases = [case for case in cases if case != "surface"]
    loads = [os.getloadavg()[0]]
    for _ in range(args.rounds):
        peers.append(_spawn("pygame_gui", args.frames, cases))
        ours_round: dict = {}
        if gl_cases:
            ours_round.update(_spawn("guikit", args.frames, gl_cases))
        if "surface" in cases:
            ours_round.update(_spawn("surface", args.frames, cases))
        oursl.append(ours_round)
        loads.append(os.getloadavg()[0])
    ours, peer = _median_runs(oursl), _median_runs(peers)
    report(ours, peer, args.rounds, args.frames)
    print(f"load average (1 min) before and after each round: "
          f"{', '.join(f'{load:.2f}' for load in loads)}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"guikit": ours, "pygame_gui": peer, "rounds": oursl}, handle, indent=1)


if __name__ == "__main__":
    main()
