"""What motion costs: 200 widgets tweening at once, against pygame_gui 0.6's button transitions.

The case, tween200: 200 buttons of 120x30 in 10 columns at 1280x720, every one
of them moving all the time.

* guikit: each button runs an endless `guikit.anim` loop (0.25 s right by 20
  px, 0.25 s back, out_cubic). Measured per frame: the animator's
  `update(1/60)` alone (the Python side of tweening: 200 eased values written
  through Observable setters, which invalidate their buttons), and that plus
  drawing the frame with the GLRenderer (the Python side only: the CPU time of
  this thread from the update to the return of end_frame).
* pygame_gui: its nearest feature, button state transitions (a theme's
  `state_transitions`, blending a button's colours between states over a
  duration): the 200 buttons are selected and unselected in turn every 15
  frames with 0.25 s transitions, so each one is always in a transition.
  Measured: `manager.update(1/60)` + `draw_ui` (pygame_gui draws with pygame,
  all on this thread).

Each library runs in its own process (pygame and pysdl2 must not share one),
over several alternating rounds; every figure is a median over frames, then
over rounds. The target (issue 24): guikit's update at most 1 ms a frame.

Three more guikit cases count what a frame repaints (the GL renderer's quads, compared
frame to frame, and its `stats.repainted_quads`): a hover's style transition on one
of 40 buttons, and on one of 40 check boxes, must change that widget's quads only,
and a Window dragged over them only quads inside its old and new boxes. pygame_gui
has no retained quads to count (it blits each element's surface every frame), so
these have no peer figure.

Run:  python bench/motion.py [--frames 240] [--rounds 3]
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

import numpy as np

# Measure the guikit of this checkout, not whichever one the environment installed.
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

WIDTH, HEIGHT = 1280, 720
COUNT, COLUMNS = 200, 10
BUTTON_W, BUTTON_H = 120, 30
WARMUP = 30


def _place(index: int) -> tuple[int, int]:
    return 8 + (index % COLUMNS) * (BUTTON_W + 6), 8 + (index // COLUMNS) * (BUTTON_H + 4)


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000.0


# -- guikit -------------------------------------------------------------------------------


def run_guikit(frames: int) -> dict:
    """The guikit figures, measured in this process."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    from guikit import anim
    from guikit.backends.sdl import SDLWindow
    from guikit.gl import Framebuffer, Texture2D
    from guikit.gui.button import Button
    from guikit.gui.container import Container
    from guikit.render.gl import GLRenderer

    window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
    window.make_current()
    from OpenGL import GL

    target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
    renderer = GLRenderer()
    clock = anim.Animator()
    root = Container(size=(WIDTH, HEIGHT))
    for index in range(COUNT):
        x, y = _place(index)
        button = root.pack(Button(f"Button {index}", position=(x, y), size=(BUTTON_W, BUTTON_H)))
        anim.loop(anim.sequence(
            anim.tween(button, "position", (x + 20.0, y), 0.25, animator=clock),
            anim.tween(button, "position", (float(x), float(y)), 0.25)), animator=clock)
        clock.update(index / COUNT / 7)  # spread the buttons over the loop's phase

    updates, frames_py = [], []
    for number in range(WARMUP + frames):
        GL.glFinish()
        cpu = time.thread_time()
        start = time.perf_counter()
        clock.update(1 / 60)
        updated = time.perf_counter()
        target.use()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        renderer.begin_frame(WIDTH, HEIGHT)
        root.draw(renderer)
        renderer.end_frame()
        python = time.thread_time() - cpu
        GL.glFinish()
        if number >= WARMUP:
            updates.append(updated - start)
            frames_py.append(python)
    stats = renderer.stats
    out = {"tween200.update": {"ms": _median_ms(updates)},
           "tween200.frame": {"ms": _median_ms(frames_py), "quads": stats.quads}}
    out["hover"] = _hover_case(renderer, target)
    out["hover_checkbox"] = _hover_case(renderer, target, "checkbox")
    out["window_drag"] = _window_case(renderer, target)
    renderer.release()
    target.release()
    window.close()
    return out


MENU_BUTTONS = 40


def _menu(kind: str = "button"):
    """A Root of MENU_BUTTONS buttons (or check boxes) in a grid, in the default theme."""
    from guikit import Button, Checkbox, Grid, NavigationKeys, Root
    from guikit.theme import Theme

    # The pointer only hovers (no focus follows it), so one widget changes state.
    grid = Grid(8, spacing=(10, 10), anchor="center",
                keys=NavigationKeys.of(hover_focus=False))
    if kind == "checkbox":
        widgets = [grid.pack(Checkbox(f"Item {i}", size=(140, 44)))
                   for i in range(MENU_BUTTONS)]
    else:
        widgets = [grid.pack(Button(f"Item {i}", size=(140, 44))) for i in range(MENU_BUTTONS)]
    return Root(grid, theme=Theme.builtin("default"), window_size=(WIDTH, HEIGHT)), widgets


def _frame(renderer, target, root) -> np.ndarray:
    """Draw one frame; the quads the renderer put on screen (its first flush's)."""
    from OpenGL import GL

    target.use()
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    renderer.begin_frame(WIDTH, HEIGHT)
    root.draw(renderer)
    renderer.end_frame()
    # The frame's quads, read for the damage they make (the renderer keeps them per flush).
    slot = renderer._slots[0]
    return np.array(slot.quads, copy=True)


def _changed_area(old: np.ndarray, new: np.ndarray) -> tuple[float, tuple[float, ...] | None]:
    from guikit.render.damage import changed_boxes

    boxes = changed_boxes(old, new)
    if boxes is None or not len(boxes):
        return 0.0, None
    bound = (boxes[:, 0].min(), boxes[:, 1].min(), boxes[:, 2].max(), boxes[:, 3].max())
    return float(((boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])).sum()), bound


def _hover_case(renderer, target, kind: str = "button") -> dict:
    """A hover's style transition (0.1 s) on one of 40 buttons (or check boxes): what
    each frame repaints."""
    from guikit.input.events import MouseMoved

    root, buttons = _menu(kind)
    renderer.layer_cache = True  # the damage-repaint path, whose repaints are counted
    for _ in range(3):
        root.update(1 / 60)
        previous = _frame(renderer, target, root)
    button = buttons[17]
    x, y = button.absolute_position
    root.handle_event(MouseMoved(x + 20, y + 20))
    repainted, recorded, changed, inside = [], [], [], []
    glow = 12  # the skin's glow reaches past the button
    box = (x - glow, y - glow, x + button.size[0] + glow, y + button.size[1] + glow)
    for _ in range(9):  # 0.1 s at 60 frames a second, and one more
        root.update(1 / 60)
        quads = _frame(renderer, target, root)
        repainted.append(renderer.stats.repainted_quads)
        recorded.append(renderer.stats.recorded)
        _area, bound = _changed_area(previous, quads)
        changed.append(int((previous != quads).any(axis=1).sum())
                       if previous.shape == quads.shape else len(quads))
        inside.append(bound is None or (bound[0] >= box[0] and bound[1] >= box[1]
                                        and bound[2] <= box[2] and bound[3] <= box[3]))
        previous = quads
    return {"frame_quads": float(len(previous)), "repainted_quads": statistics.median(repainted),
            "changed_quads": statistics.median(changed), "recorded": statistics.median(recorded),
            "inside_button": float(all(inside))}


def _window_case(renderer, target) -> dict:
    """A Window dragged 6 px right and 3 down a frame over the 40 buttons."""
    from guikit import Label, VBox, Window

    root, _buttons = _menu()
    renderer.layer_cache = True
    body = VBox(spacing=8)
    for line in ("Orbs: 12", "Time: 01:30", "Best: 4200"):
        body.pack(Label(line))
    window = Window("Stats", body, position=(80, 80), size=(260, 180)).open(over=root)
    previous = _frame(renderer, target, root)
    outside, changed, repainted = [], [], []
    for _ in range(30):
        old = window.rect
        window.move_to(old[0] + 6, old[1] + 3)
        new = window.rect
        quads = _frame(renderer, target, root)
        repainted.append(renderer.stats.repainted_quads)
        _area, bound = _changed_area(previous, quads)
        union = (min(old[0], new[0]), min(old[1], new[1]), max(old[0] + old[2], new[0] + new[2]),
                 max(old[1] + old[3], new[1] + new[3]))
        outside.append(bound is not None and not (
            bound[0] >= union[0] - 1 and bound[1] >= union[1] - 1
            and bound[2] <= union[2] + 1 and bound[3] <= union[3] + 1))
        changed.append(int((previous != quads).any(axis=1).sum())
                       if previous.shape == quads.shape else -1)
        previous = quads
    return {"frame_quads": float(len(previous)), "changed_quads": statistics.median(changed),
            "repainted_quads": statistics.median(repainted),
            "outside_boxes": float(sum(outside))}


# -- pygame_gui ---------------------------------------------------------------------------

_THEME = {"button": {"misc": {"state_transitions": {
    "normal_selected": "0.25", "selected_normal": "0.25"}}}}


def run_pygame_gui(frames: int) -> dict:
    """The pygame_gui figures, measured in this process."""
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    screen = pygame.display.set_mode((WIDTH, HEIGHT))
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as handle:
        json.dump(_THEME, handle)
    manager = pygame_gui.UIManager((WIDTH, HEIGHT), handle.name)
    buttons = [pygame_gui.elements.UIButton(pygame.Rect(*_place(i), BUTTON_W, BUTTON_H),
                                            f"Button {i}", manager=manager)
               for i in range(COUNT)]
    samples = []
    for number in range(WARMUP + frames):
        start = time.perf_counter()
        if number % 15 == 0:
            for button in buttons:
                if button.is_selected:
                    button.unselect()
                else:
                    button.select()
        manager.update(1 / 60)
        screen.fill((13, 16, 23))
        manager.draw_ui(screen)
        if number >= WARMUP:
            samples.append(time.perf_counter() - start)
    pygame.quit()
    os.unlink(handle.name)
    from importlib.metadata import version

    return {"version": version("pygame_gui"), "tween200.frame": {"ms": _median_ms(samples)}}


# -- the report ---------------------------------------------------------------------------


def _spawn(kind: str, frames: int) -> dict:
    command = [sys.executable, __file__, "--worker", kind, "--frames", str(frames)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _median_runs(runs: list[dict]) -> dict:
    merged: dict = {}
    for case, value in runs[0].items():
        if not isinstance(value, dict):
            merged[case] = value
            continue
        merged[case] = {key: statistics.median(run[case][key] for run in runs)
                        for key in value}
    return merged


def report(ours: dict, peer: dict, rounds: int, frames: int) -> None:
    """Print the figures and the ratios."""
    load = os.getloadavg()[0]
    print(f"guikit against pygame_gui {peer['version']}, {COUNT} buttons at {WIDTH}x{HEIGHT}; "
          f"medians of {frames} frames over {rounds} alternating rounds; load {load:.2f}")
    update = ours["tween200.update"]["ms"]
    frame = ours["tween200.frame"]["ms"]
    other = peer["tween200.frame"]["ms"]
    print(f"  guikit: animator update {update:.3f} ms (target <= 1 ms), update + draw "
          f"Python-side {frame:.3f} ms")
    print(f"  pygame_gui: update + draw_ui with 200 button transitions {other:.3f} ms")
    print(f"  ratio guikit update + draw / pygame_gui: {frame / other:.2f}; "
          f"update alone / pygame_gui: {update / other:.2f}")
    hover = ours["hover"]
    print(f"  hover transition on 1 of {MENU_BUTTONS} buttons (GL renderer, per frame): "
          f"{hover['changed_quads']:.0f} of {hover['frame_quads']:.0f} quads change, "
          f"{hover['repainted_quads']:.0f} repainted, {hover['recorded']:.0f} draw list(s) "
          f"recorded; changes inside the button's box in every frame: "
          f"{bool(hover['inside_button'])}")
    hover = ours["hover_checkbox"]
    print(f"  the same over {MENU_BUTTONS} check boxes: {hover['changed_quads']:.0f} of "
          f"{hover['frame_quads']:.0f} quads change, {hover['repainted_quads']:.0f} repainted; "
          f"inside the check box's box in every frame: {bool(hover['inside_button'])}")
    drag = ours["window_drag"]
    print(f"  window drag over {MENU_BUTTONS} buttons (per frame): {drag['changed_quads']:.0f} "
          f"of {drag['frame_quads']:.0f} quads change, {drag['repainted_quads']:.0f} repainted; "
          f"frames with a change outside the old and new boxes: {drag['outside_boxes']:.0f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=240, help="frames measured per run")
    parser.add_argument("--rounds", type=int, default=3, help="alternating runs of each library")
    parser.add_argument("--worker", choices=["guikit", "pygame_gui"], help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.frames < 1 or args.rounds < 1:
        raise SystemExit("--frames and --rounds must be at least 1")
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.frames)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.frames)))
        return
    ours, peers = [], []
    for _ in range(args.rounds):
        peers.append(_spawn("pygame_gui", args.frames))
        ours.append(_spawn("guikit", args.frames))
    report(_median_runs(ours), _median_runs(peers), args.rounds, args.frames)


if __name__ == "__main__":
    main()
