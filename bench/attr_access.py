"""What one attribute read or write on a widget costs: plain attributes and properties.

Every widget code path (layout, drawing, focus navigation, event routing) reads and
writes widget attributes, so their price is a floor under all of them. On CPython 3.11
an instance keeps its attributes inline (and the interpreter specialises reads and
writes of them) until something reads its ``__dict__``; this bench shows what a
widget's attributes cost once it has been laid out and drawn, as a game has it.

guikit's figures are a Button and a Label packed in a Container, laid out and recorded
once with the GLRenderer: a plain attribute read (``_position``, ``_dirty``) and write
(``_hovered``), an Observable property read (``text``, ``expand``) and an equal-value
Observable write (``text = <the same text>``, which does nothing). pygame_gui's are its
UIButton and UILabel: the plain ``text`` attribute read and written, and
``set_text(<the same text>)`` (which also compares and does nothing) for the last row.

Each library runs in its own process, in alternating rounds (with ``--baseline DIR``,
the guikit of another checkout too, just before this one in each round); a figure is
the median over rounds of each round's median of the calling thread's CPU time
(`time.thread_time`) per operation, in nanoseconds; ratios are the median of each
round's ratio. The load average is printed. "inline" says whether the widgets still
keep their attributes inline after drawing (CPython 3.11 only; "-" elsewhere).

Run:  python bench/attr_access.py [--loops 20000] [--rounds 5] [--baseline DIR]
"""

from __future__ import annotations

import argparse
import ctypes
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _label_bench import alternate, open_guikit, open_pygame_gui, worker_arguments

CASES = ("plain read", "plain write", "property read", "equal write")
REPEATS = 15
OPS = 10  # operations in each loop body below


def _per_op(loop: Callable[[Any, Any, int], None], first: Any, second: Any,
            loops: int) -> float:
    """The median over REPEATS of one operation's thread CPU time, in ns."""
    loop(first, second, loops // 10)  # warm: let the interpreter specialise the loop
    samples = []
    for _ in range(REPEATS):
        start = time.thread_time()
        loop(first, second, loops)
        samples.append(time.thread_time() - start)
    return statistics.median(samples) / (loops * OPS) * 1e9


def _inline(widget: Any) -> str:
    """Whether CPython 3.11 keeps `widget`'s attributes inline: its values pointer (the
    word four before the object) is set. Reading it does not touch ``__dict__``."""
    if sys.version_info[:2] != (3, 11):
        return "-"
    word = ctypes.sizeof(ctypes.c_void_p)
    return "yes" if ctypes.c_void_p.from_address(id(widget) - 4 * word).value else "no"


# -- guikit loops (the same attribute names for both versions) -------------------------
# One statement a line, ten a loop (OPS): a read is stored to `_` so that it is kept.

def _gk_plain_read(button: Any, label: Any, loops: int) -> None:
    for _ in range(loops):
        _ = button._position
        _ = button._dirty
        _ = label._position
        _ = label._dirty
        _ = button._size
        _ = label._size
        _ = button._position
        _ = label._dirty
        _ = button._dirty
        _ = label._position


def _gk_plain_write(button: Any, label: Any, loops: int) -> None:
    for _ in range(loops):
        button._hovered = False
        label._hovered = False
        button._hovered = False
        label._hovered = False
        button._hovered = False
        label._hovered = False
        button._hovered = False
        label._hovered = False
        button._hovered = False
        label._hovered = False


def _gk_property_read(button: Any, label: Any, loops: int) -> None:
    for _ in range(loops):
        _ = button.text
        _ = label.text
        _ = button.expand
        _ = label.expand
        _ = button.text
        _ = label.text
        _ = button.expand
        _ = label.expand
        _ = button.text
        _ = label.text


def _gk_equal_write(button: Any, label: Any, loops: int) -> None:
    button_text, label_text = button.text, label.text
    for _ in range(loops):
        button.text = button_text
        label.text = label_text
        button.text = button_text
        label.text = label_text
        button.text = button_text
        label.text = label_text
        button.text = button_text
        label.text = label_text
        button.text = button_text
        label.text = label_text


GUIKIT_LOOPS = (_gk_plain_read, _gk_plain_write, _gk_property_read, _gk_equal_write)


def run_guikit(root: Path, loops: int) -> dict:
    """Measure the guikit found at `root` in this process."""
    window, font = open_guikit(root)
    from guikit import Button, Container, Label
    from guikit.render.gl import GLRenderer

    renderer = GLRenderer()
    box = Container()
    button = box.pack(Button("Play", font=font, position=(40, 40)))
    label = box.pack(Label("Score: 00100", font=font, position=(40, 100)))
    renderer.begin_recording()
    box.draw(renderer)
    renderer.end_recording()
    out: dict = {case: _per_op(loop, button, label, loops)
                 for case, loop in zip(CASES, GUIKIT_LOOPS, strict=True)}
    out["inline"] = f"{_inline(button)}/{_inline(label)}"
    renderer.release()
    window.close()
    return out


# -- pygame_gui loops ---------------------------------------------------------------

def _pg_plain_read(button: Any, label: Any, loops: int) -> None:
    for _ in range(loops):
        _ = button.text
        _ = label.text
        _ = button.text
        _ = label.text
        _ = button.text
        _ = label.text
        _ = button.text
        _ = label.text
        _ = button.text
        _ = label.text


def _pg_plain_write(button: Any, label: Any, loops: int) -> None:
    text = label.text
    for _ in range(loops):
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text
        label.text = text


def _pg_equal_write(button: Any, label: Any, loops: int) -> None:
    text = label.text
    for _ in range(loops):
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)
        label.set_text(text)


# pygame_gui's widgets have no properties: its "property read" is the plain one.
PEER_LOOPS = (_pg_plain_read, _pg_plain_write, _pg_plain_read, _pg_equal_write)


def run_pygame_gui(loops: int) -> dict:
    """Measure pygame_gui's UIButton and UILabel in this process."""
    pygame, pygame_gui, _screen = open_pygame_gui()
    manager = pygame_gui.UIManager((640, 360))
    button = pygame_gui.elements.UIButton(pygame.Rect(40, 40, 120, 32), "Play",
                                          manager=manager)
    label = pygame_gui.elements.UILabel(pygame.Rect(40, 100, 200, 28), "Score: 00100",
                                        manager=manager)
    manager.update(0.016)
    manager.draw_ui(_screen)
    out: dict = {case: _per_op(loop, button, label, loops)
                 for case, loop in zip(CASES, PEER_LOOPS, strict=True)}
    pygame.quit()
    return out


def _ratio(ours: list[dict], others: list[dict], case: str) -> float:
    return statistics.median(o[case] / t[case] for o, t in zip(ours, others, strict=True))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loops", type=int, default=20000)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--baseline", type=Path, help="another guikit checkout, measured too")
    worker_arguments(parser)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.root, args.loops)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.loops)))
        return
    ours, peers, bases, loads = alternate(__file__, ["--loops", str(args.loops)],
                                          args.rounds, args.baseline)
    print(f"one widget attribute access, ns of thread CPU: medians of {REPEATS}x"
          f"{args.loops * OPS} operations over {args.rounds} alternating rounds; load "
          f"average {min(loads):.2f}..{max(loads):.2f}; inline: {ours[-1]['inline']}"
          + (f" (before: {bases[-1]['inline']})" if bases else ""))
    header = f"{'case':<15}{'guikit':>8}{'pygame_gui':>12}{'/peer':>7}"
    if bases:
        header += f"{'before':>8}{'/before':>9}"
    print(header)
    for case in CASES:
        mine = statistics.median(run[case] for run in ours)
        peer = statistics.median(run[case] for run in peers)
        row = f"{case:<15}{mine:>8.1f}{peer:>12.1f}{_ratio(ours, peers, case):>7.2f}"
        if bases:
            base = statistics.median(run[case] for run in bases)
            row += f"{base:>8.1f}{_ratio(ours, bases, case):>9.2f}"
        print(row)


if __name__ == "__main__":
    main()
