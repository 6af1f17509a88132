"""bench/gui_frame.py for two versions of guikit and pygame_gui, alternating in one run.

    python bench/gui_frame_ab.py --base main [--frames 150] [--rounds 3] [--cases a,b]

The "before" guikit is `--base` (any git revision), exported with `git archive` into a
temporary folder; the "after" one is this checkout. Each round runs pygame_gui, then
the base, then this checkout, every case of bench/gui_frame.py (the GL cases in a
pysdl2 process, the Surface cases in a pygame one), always with this checkout's bench
scripts, so both versions are measured the same way under the same load. Prints, per
case, both versions' wall and main-thread CPU medians, pygame_gui's, and the ratios;
the load average is printed with them. This is how docs/rendering.md's cost table is made.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import gui_frame  # noqa: E402  (the bench next to this script)

GL_CASES = "buttons1000,settings30,hud12,text1,settings40,screen,empty,floor"


def _export(revision: str, folder: Path) -> Path:
    """The checkout's `revision`, with this checkout's bench scripts, in `folder`."""
    archive = subprocess.run(["git", "-C", str(HERE.parent), "archive", revision],
                             capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    for script in ("gui_frame.py", "frame_settings.py"):
        shutil.copy(HERE / script, folder / "bench" / script)
    return folder / "bench" / "gui_frame.py"


def _worker(script: Path, kind: str, cases: str, frames: int) -> dict:
    command = [sys.executable, str(script), "--worker", kind, "--frames", str(frames),
               "--cases", cases]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{script} {kind} failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _cell(value: float | None, width: int, digits: int = 3) -> str:
    return f"{value:>{width}.{digits}f}" if value is not None else f"{'-':>{width}}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", required=True, help="the git revision measured as 'before'")
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", help="also write every round's figures to this file")
    parser.add_argument("--cases", default=GL_CASES + ",surface",
                        help="comma-separated cases of bench/gui_frame.py (all by default)")
    args = parser.parse_args()
    chosen = [case for case in args.cases.split(",") if case]
    unknown = sorted(set(chosen) - set(gui_frame.CASES))
    if unknown:
        raise SystemExit(f"unknown case(s) {unknown}; known: {list(gui_frame.CASES)}")
    gl_cases = ",".join(case for case in chosen if case != "surface")
    mine = HERE / "gui_frame.py"
    runs: dict[str, list[dict]] = {"before": [], "after": [], "peer": []}
    loads = []
    with tempfile.TemporaryDirectory(prefix="guikit-base-") as folder:
        base = _export(args.base, Path(folder))
        for _ in range(args.rounds):
            loads.append(os.getloadavg()[0])
            runs["peer"].append(_worker(mine, "pygame_gui", ",".join(chosen), args.frames))
            for name, script in (("before", base), ("after", mine)):
                figures = _worker(script, "guikit", gl_cases, args.frames) if gl_cases else {}
                if "surface" in chosen:
                    figures.update(_worker(script, "surface", "surface", args.frames))
                runs[name].append(figures)
        loads.append(os.getloadavg()[0])
    before, after, peer = (gui_frame._median_runs(runs[name])
                           for name in ("before", "after", "peer"))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"runs": runs, "loads": loads, "before": before, "after": after,
                       "peer": peer}, handle, indent=1)
    print(f"before: {args.base}; after: this checkout; {args.rounds} alternating rounds of "
          f"{args.frames} frames; load average (1 min) {min(loads):.1f} to {max(loads):.1f} "
          f"({', '.join(f'{load:.1f}' for load in loads)})")
    print(f"{'case':<50}{'before':>8}{'b.cpu':>7}{'after':>8}{'a.cpu':>7}{'peer':>8}"
          f"{'p.cpu':>7}{'b x':>6}{'a x':>6}{'a cpu x':>8}")
    for key, title in gui_frame._ROWS:
        old, new = before.get(key), after.get(key)
        if new is None:
            continue
        other = peer.get(gui_frame._peer_key(key), {})
        wall = other.get("ms")
        print(f"{title:<50}{_cell(old and old['ms'], 8)}{_cell(old and old.get('cpu_ms'), 7)}"
              f"{_cell(new['ms'], 8)}{_cell(new.get('cpu_ms'), 7)}{_cell(wall, 8)}"
              f"{_cell(other.get('cpu_ms'), 7)}"
              f"{_cell(old['ms'] / wall if old and wall else None, 6, 2)}"
              f"{_cell(new['ms'] / wall if wall else None, 6, 2)}"
              f"{_cell(new['cpu_ms'] / wall if wall and 'cpu_ms' in new else None, 8, 2)}")


if __name__ == "__main__":
    main()
