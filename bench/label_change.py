"""What one Label text change costs in Python: from `label.text = ...` to its quads ready.

No GL frame: guikit's figure is setting the text of a Label (a HUD readout of
about 30 characters, its number changing) and recording its Container into a
draw list with the GLRenderer (layout, shaping, text quads, the container's
re-recording), `begin_recording` ... `end_recording`, no flush. pygame_gui's is
`UILabel.set_text`, which renders the label's new image at once. The text is a
new string every time (a counter), in Latin, Arabic and Japanese (issue 23
asks for all three).

Each library runs in its own process, in alternating rounds (with ``--baseline
DIR``, the guikit of another checkout too, just before this one in each round);
the figures are medians over rounds of each round's median of the calling
thread's CPU time (`time.thread_time`) and of the wall time
(`time.perf_counter`); ratios are the median of each round's ratio. The load
average is printed.

Run:  python bench/label_change.py [--changes 2000] [--rounds 5] [--baseline DIR]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _label_bench import (  # (the helper next to this script)
    alternate,
    open_guikit,
    open_pygame_gui,
    pygame_gui_label,
    text,
    worker_arguments,
)

SCRIPTS = ("latin", "arabic", "japanese")
WARM = 300


def _medians(cpu: list[float], wall: list[float]) -> dict:
    return {"cpu": statistics.median(cpu) * 1000.0, "wall": statistics.median(wall) * 1000.0}


def run_guikit(root: Path, changes: int) -> dict:
    """Measure the guikit found at `root` in this process."""
    window, font = open_guikit(root)
    from guikit import Container, Label
    from guikit.render.gl import GLRenderer

    renderer = GLRenderer()
    out: dict = {}
    for script in SCRIPTS:
        box = Container()
        label = box.pack(Label(text(script, 0), font=font, size=18, position=(40, 40)))
        cpu, wall = [], []
        for number in range(1, WARM + changes):
            new = text(script, number)
            start, started = time.thread_time(), time.perf_counter()
            label.text = new
            renderer.begin_recording()
            box.draw(renderer)
            renderer.end_recording()
            if number >= WARM:
                cpu.append(time.thread_time() - start)
                wall.append(time.perf_counter() - started)
        out[script] = _medians(cpu, wall)
    renderer.release()
    window.close()
    return out


def run_pygame_gui(changes: int) -> dict:
    """Measure pygame_gui's UILabel.set_text in this process."""
    pygame, pygame_gui, _screen = open_pygame_gui()
    out: dict = {}
    for script in SCRIPTS:
        _manager, label = pygame_gui_label(pygame, pygame_gui, script)
        cpu, wall = [], []
        for number in range(1, WARM + changes):
            new = text(script, number)
            start, started = time.thread_time(), time.perf_counter()
            label.set_text(new)
            if number >= WARM:
                cpu.append(time.thread_time() - start)
                wall.append(time.perf_counter() - started)
        out[script] = _medians(cpu, wall)
    pygame.quit()
    return out


def _ratio(ours: list[dict], others: list[dict], script: str, clock: str) -> float:
    return statistics.median(o[script][clock] / t[script][clock]
                             for o, t in zip(ours, others, strict=True))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--changes", type=int, default=2000)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--baseline", type=Path, help="another guikit checkout, measured too")
    worker_arguments(parser)
    args = parser.parse_args()
    if args.worker == "guikit":
        print(json.dumps(run_guikit(args.root, args.changes)))
        return
    if args.worker == "pygame_gui":
        print(json.dumps(run_pygame_gui(args.changes)))
        return
    ours, peers, bases, loads = alternate(__file__, ["--changes", str(args.changes)],
                                          args.rounds, args.baseline)
    print(f"one Label text change to its quads ready (no GL frame), ms: medians of "
          f"{args.changes} changes over {args.rounds} alternating rounds; load average "
          f"{min(loads):.2f}..{max(loads):.2f}")
    header = f"{'script':<10}{'clock':<6}{'guikit':>8}{'pygame_gui':>12}{'/peer':>7}"
    if bases:
        header += f"{'before':>8}{'/before':>9}"
    print(header)
    for script in SCRIPTS:
        for clock in ("cpu", "wall"):
            mine = statistics.median(run[script][clock] for run in ours)
            peer = statistics.median(run[script][clock] for run in peers)
            row = (f"{script:<10}{clock:<6}{mine:>8.3f}{peer:>12.3f}"
                   f"{_ratio(ours, peers, script, clock):>7.2f}")
            if bases:
                base = statistics.median(run[script][clock] for run in bases)
                row += f"{base:>8.3f}{_ratio(ours, bases, script, clock):>9.2f}"
            print(row)


if __name__ == "__main__":
    main()
