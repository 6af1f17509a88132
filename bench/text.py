"""Rich text and multi-line editing against pygame_gui's UITextBox and UITextEntryBox.

Four cases, each measured as the Python-side CPU time of the calling thread
(`time.thread_time`: guikit's event handling, layout, drawing and the GL
renderer's end_frame; pygame_gui's process_events, update and draw_ui):

* ``layout``: a 2,000-word page of styled text (bold, italics, colours, links,
  paragraphs) made and shown once: guikit's RichText inside a ScrollView,
  pygame_gui's UITextBox (the same text in its HTML subset) of the same size,
  from the widget's creation to the end of its first frame.
* ``unchanged``: a frame of that page where nothing changed, the host clearing first
  (a GL clear; pygame's ``screen.fill``).
* ``unchanged_kept``: the same where the host did not clear (guikit's
  ``begin_frame(cleared=False)``; pygame_gui's loop without ``screen.fill``).
* ``reveal``: a frame of that page while a typewriter reveal advances (guikit's
  `reveal_speed` on the tree's time; pygame_gui's TEXT_EFFECT_TYPING_APPEAR).
* ``typing``: one typed character, with its frame, in the middle of a
  10,000-line text (TextArea; UITextEntryBox), the caret line kept in view.

guikit and pygame_gui each run in their own process (pygame and pysdl2 each bring
an SDL), in alternating rounds; the figures are the medians over rounds of each
round's median, and the ratio column is the median of each round's ratio (the
load drifts between rounds, much less within one). The load average is printed. The
frame cases are given in the calling thread's wall time too (`time.perf_counter`).

Run:  python bench/text.py [--rounds 3] [--frames 60] [--lines 10000]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
WIDTH, HEIGHT = 800, 600
BOX = (40, 40, 640, 480)
WORDS = 2000
COLOURS = ("#ff7a59", "#4fd8ff", "#9be37a", "#f6bd4a")
VOCABULARY = [
    "orb", "column", "arena", "clock", "glow", "knot", "pedestal", "camera", "floor",
    "sphere", "round", "score", "magenta", "cyan", "points", "corner", "light", "shadow",
    "bounce", "drift", "hover", "chase", "quick", "silent", "bright", "under", "over",
    "across", "between"
]


def page(kind: str) -> str:
    """The same 2,000-word page, as guikit markup ("bbcode") or pygame_gui's HTML."""
    rng = random.Random(7)
    words = []
    for number in range(WORDS):
        word = rng.choice(VOCABULARY)
        style = number % 17
        if style == 3:
            word = f"[b]{word}[/b]" if kind == "bbcode" else f"<b>{word}</b>"
        elif style == 7:
            word = f"[i]{word}[/i]" if kind == "bbcode" else f"<i>{word}</i>"
        elif style == 11:
            colour = COLOURS[number % len(COLOURS)]
            word = f"[color={colour}]{word}[/color]" if kind == "bbcode" else \
                f"<font color={colour}>{word}</font>"
        elif style == 13:
            word = f"[url=w{number}]{word}[/url]" if kind == "bbcode" else \
                f"<a href='w{number}'>{word}</a>"
        words.append(word)
        if number % 100 == 99:
            words.append("\n" if kind == "bbcode" else "<br>")
    return " ".join(words)


def long_text(lines: int) -> str:
    return "\n".join(f"Line {i}: notes about the round, the orbs taken and the route {i * 7}"
                     for i in range(lines))


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000.0


def _with_wall(out: dict, case: str, walls: list[float], measure) -> None:
    """out[case]: the median CPU ms of `measure()`'s frames; out[case + "_wall"]: their
    median wall ms (what the frame function appended to `walls` meanwhile)."""
    walls.clear()
    out[case] = _median_ms(measure())
    out[case + "_wall"] = _median_ms(walls)


# -- guikit ---------------------------------------------------------------------------------


def run_guikit(frames: int, lines: int, renderer_kind: str, typing: bool = True) -> dict:
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    sys.path.insert(0, str(HERE))
    from guikit import Container, RichText, ScrollView, TextArea
    from guikit.input.events import Key, KeyPressed, TextTyped

    x, y, width, height = BOX
    if renderer_kind == "gl":
        from guikit.backends.sdl import SDLWindow

        window = SDLWindow("bench", (WIDTH, HEIGHT), headless=True, vsync=False)
        window.make_current()
        from OpenGL import GL

        from guikit.gl import Framebuffer, Texture2D
        from guikit.render.gl import GLRenderer

        target = Framebuffer(Texture2D(WIDTH, HEIGHT, "rgba8"))
        renderer = GLRenderer()

        def clear() -> None:
            GL.glFinish()
            target.use()
            GL.glClearColor(0.05, 0.06, 0.09, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    else:
        from guikit.render.software import SoftwareRenderer

        renderer = SoftwareRenderer()

        def clear() -> None:
            pass

    def frame(root: Container, before=None, *, kept: bool = False) -> float:
        if not kept:
            clear()
        started = time.perf_counter()
        cpu = time.thread_time()
        if before is not None:
            before()
        if kept and renderer_kind == "gl":
            renderer.begin_frame(WIDTH, HEIGHT, cleared=False)
        else:
            renderer.begin_frame(WIDTH, HEIGHT)
        root.draw(renderer)
        renderer.end_frame()
        walls.append(time.perf_counter() - started)
        return time.thread_time() - cpu

    markup = page("bbcode")
    out: dict = {}
    walls: list[float] = []  # each frame's wall time, for _with_wall
    made = []
    for _ in range(3):
        holder: dict = {}

        def make(holder=holder) -> None:
            root = Container()
            rich = RichText(markup, width=width - 24)
            root.pack(ScrollView(rich, size=(width, height), position=(x, y)))
            holder["root"], holder["rich"] = root, rich

        clear()
        cpu = time.thread_time()
        make()
        frame(holder["root"])
        made.append(time.thread_time() - cpu)
    out["layout"] = _median_ms(made)
    root, rich = holder["root"], holder["rich"]
    for _ in range(5):
        frame(root)
    _with_wall(out, "unchanged", walls, lambda: [frame(root) for _ in range(frames)])
    _with_wall(out, "unchanged_kept", walls,
               lambda: [frame(root, kept=True) for _ in range(frames)])
    rich.reveal_speed = 120.0
    rich.visible_characters = 0
    tree = root.root  # the tree's guikit.gui.Root: its time moves the reveal

    def tick() -> None:
        tree.update(1 / 60)

    for _ in range(5):
        frame(root, tick)
    _with_wall(out, "reveal", walls, lambda: [frame(root, tick) for _ in range(frames)])
    out["reveal_shown"] = rich.visible_characters

    if not typing:
        renderer.release()
        if renderer_kind == "gl":
            target.release()
            window.close()
        return out
    area_root = Container()
    area = area_root.pack(TextArea(long_text(lines), size=(width, height), position=(x, y)))
    area.grab_focus()
    frame(area_root)
    area.caret = len(area.text) // 2
    frame(area_root)
    typed = []
    for number in range(frames):
        char = "abcdefghij"[number % 10]
        if number % 30 == 29:
            frame(area_root, lambda: area_root.handle_event(KeyPressed(Key.RETURN)))
        typed.append(frame(area_root, lambda char=char: area_root.handle_event(
            TextTyped(char))))
    out["typing"] = _median_ms(typed)
    out["laid_out_lines"] = area.view.laid_out
    renderer.release()
    if renderer_kind == "gl":
        target.release()
        window.close()
    return out


# -- pygame_gui -----------------------------------------------------------------------------


def run_pygame_gui(frames: int, lines: int, typing_frames: int, typing: bool = True) -> dict:
    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import pygame
    import pygame_gui

    pygame.init()
    screen = pygame.display.set_mode((WIDTH, HEIGHT))
    rect = pygame.Rect(*BOX)
    out: dict = {}

    walls: list[float] = []

    def frame(manager, before=None, *, kept: bool = False) -> float:
        started = time.perf_counter()
        cpu = time.thread_time()
        if before is not None:
            before()
        for event in pygame.event.get():
            manager.process_events(event)
        manager.update(1 / 60)
        if not kept:
            screen.fill((13, 16, 23))
        manager.draw_ui(screen)
        walls.append(time.perf_counter() - started)
        return time.thread_time() - cpu

    html = page("html")
    made = []
    for _ in range(3):
        manager = pygame_gui.UIManager((WIDTH, HEIGHT))
        cpu = time.thread_time()
        box = pygame_gui.elements.UITextBox(html, rect, manager=manager)
        frame(manager)
        made.append(time.thread_time() - cpu)
    out["layout"] = _median_ms(made)
    for _ in range(5):
        frame(manager)
    _with_wall(out, "unchanged", walls, lambda: [frame(manager) for _ in range(frames)])
    _with_wall(out, "unchanged_kept", walls,
               lambda: [frame(manager, kept=True) for _ in range(frames)])
    box.set_active_effect(pygame_gui.TEXT_EFFECT_TYPING_APPEAR,
                          params={"time_per_letter": 1 / 120})
    for _ in range(5):
        frame(manager)
    _with_wall(out, "reveal", walls, lambda: [frame(manager) for _ in range(frames)])

    if not typing:
        pygame.quit()
        return out
    manager = pygame_gui.UIManager((WIDTH, HEIGHT))
    entry = pygame_gui.elements.UITextEntryBox(rect, long_text(lines), manager=manager)
    frame(manager)
    manager.set_focus_set(entry)
    entry.edit_position = len(entry.get_text()) // 2
    entry.cursor_has_moved_recently = True
    frame(manager)
    typed = []
    for number in range(typing_frames):
        char = "abcdefghij"[number % 10]
        if number % 30 == 29:
            frame(manager, lambda: pygame.event.post(pygame.event.Event(
                pygame.KEYDOWN, key=pygame.K_RETURN, mod=0, unicode="\r", scancode=40)))
        typed.append(frame(manager, lambda char=char: pygame.event.post(
            pygame.event.Event(pygame.TEXTINPUT, text=char))))
    out["typing"] = _median_ms(typed)
    out["typed_into"] = entry.get_text().count("abc")
    pygame.quit()
    return out


# -- the runs -------------------------------------------------------------------------------


CASES = ("layout", "unchanged", "unchanged_kept", "reveal", "typing")


def _spawn(kind: str, args: argparse.Namespace) -> dict:
    command = [sys.executable, __file__, "--worker", kind, "--frames", str(args.frames),
               "--lines", str(args.lines), "--renderer", args.renderer,
               "--peer-typing-frames", str(args.peer_typing_frames)]
    if args.no_typing:
        command.append("--no-typing")
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{kind} worker failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--lines", type=int, default=10_000)
    parser.add_argument("--renderer", choices=["gl", "software"], default="gl",
                        help="guikit's renderer: GL (llvmpipe here) or the software one")
    parser.add_argument("--peer-typing-frames", type=int, default=3,
                        help="typed characters measured in pygame_gui (each takes seconds "
                             "in a 10,000-line UITextEntryBox)")
    parser.add_argument("--no-typing", action="store_true",
                        help="leave out the typing case (a typed character takes pygame_gui "
                             "seconds in a 10,000-line text: most of a round)")
    parser.add_argument("--worker", choices=["guikit", "pygame_gui"], help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.frames, args.lines, args.renderer,
                                    not args.no_typing)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.frames, args.lines, args.peer_typing_frames,
                                        not args.no_typing)))
        return
    ours, peers = [], []
    loads = [os.getloadavg()[0]]
    for _ in range(args.rounds):
        peers.append(_spawn("pygame_gui", args))
        ours.append(_spawn("guikit", args))
        loads.append(os.getloadavg()[0])
    print(f"guikit RichText / TextArea ({args.renderer} renderer) against pygame_gui "
          f"UITextBox / UITextEntryBox, Python-side ms ({args.rounds} alternating rounds of "
          f"{args.frames} frames, {args.peer_typing_frames} typed in pygame_gui; "
          f"{WORDS}-word page, {args.lines}-line text; load average "
          f"{min(loads):.2f}..{max(loads):.2f})")
    print(f"{'case':<16}{'guikit':>10}{'pygame_gui':>12}{'ratio':>8}{'target':>8}")
    for case in CASES:
        if case not in ours[0]:
            continue
        mine = statistics.median(run[case] for run in ours)
        peer = statistics.median(run[case] for run in peers)
        ratio = statistics.median(o[case] / p[case] for o, p in zip(ours, peers, strict=True))
        print(f"{case:<16}{mine:>10.3f}{peer:>12.3f}{ratio:>8.2f}{'<=0.5':>8}")
    print("the calling thread's wall time (guikit's GL work left to llvmpipe's threads "
          "is not in it; nor pygame's display flip):")
    for case in CASES:
        wall = case + "_wall"
        if wall not in ours[0]:
            continue
        mine = statistics.median(run[wall] for run in ours)
        peer = statistics.median(run[wall] for run in peers)
        ratio = statistics.median(o[wall] / p[wall] for o, p in zip(ours, peers, strict=True))
        print(f"{case:<16}{mine:>10.3f}{peer:>12.3f}{ratio:>8.2f}{'<=0.5':>8}")
    typed = (f"guikit laid out {ours[-1]['laid_out_lines']} of {args.lines} lines while "
             f"typing; " if "laid_out_lines" in ours[-1] else "")
    print(f"({typed}the reveal had shown {ours[-1]['reveal_shown']} characters)")


if __name__ == "__main__":
    main()
