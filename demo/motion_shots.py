"""Pictures for docs/motion.md: the easings, and (with a renderer) motion caught mid-way.

    PYTHONPATH=. python -m demo.motion_shots docs/images
"""

from __future__ import annotations

import sys
from pathlib import Path

CELL_W, CELL_H = 168, 120
COLUMNS = 8
INK = (0.86, 0.89, 0.95, 1.0)
CURVE = (1.0, 0.74, 0.25, 1.0)
GUIDE = (0.30, 0.34, 0.44, 1.0)
PANEL = (0.09, 0.11, 0.16, 1.0)
BACK = (0.05, 0.06, 0.09, 1.0)


def easing_chart(path: Path) -> Path:
    """Every named easing as a small plot of value (up) against time (right)."""
    from guikit.anim import EASINGS
    from guikit.imageio import save_png
    from guikit.render.software import SoftwareRenderer

    # Two families a row (in, out, in_out, out_in each), linear last.
    names = [*(n for n in EASINGS if n != "linear"), "linear"]
    rows = -(-len(names) // COLUMNS)
    width, height = COLUMNS * CELL_W + 8, rows * CELL_H + 8
    renderer = SoftwareRenderer()
    renderer.begin_frame(width, height)
    renderer.fill_rect((0, 0, width, height), BACK)
    for index, name in enumerate(names):
        x0 = 8 + (index % COLUMNS) * CELL_W
        y0 = 8 + (index // COLUMNS) * CELL_H
        _plot(renderer, EASINGS[name], name, x0, y0)
    renderer.end_frame()
    return save_png(path, renderer.read_pixels())


def _plot(renderer, curve, name: str, x0: float, y0: float) -> None:
    renderer.fill_rect((x0, y0, CELL_W - 8, CELL_H - 8), PANEL)
    left, right = x0 + 10, x0 + CELL_W - 18
    # Value 0 and 1 lines, with room above and below for back's and elastic's overshoot.
    low, high = y0 + CELL_H - 24, y0 + 46
    renderer.fill_rect((left, low, right - left, 1), GUIDE)
    renderer.fill_rect((left, high, right - left, 1), GUIDE)
    steps = 600  # dense enough that the steep parts (circ, elastic) stay a line
    for step in range(steps + 1):
        t = step / steps
        value = curve(t)
        x = left + t * (right - left)
        y = low - value * (low - high)
        renderer.fill_rect((x - 1, y - 1, 2.5, 2.5), CURVE)
    renderer.text(name, (x0 + 8, y0 + 6), size=13, color=INK)


def transition_shots(out: Path, size: tuple[int, int] = (960, 540)) -> list[Path]:
    """The demo caught mid-way through its screen transitions: a slide and a fade."""
    import tempfile

    from guikit.events import Key
    from guikit.testing import Driver

    from . import build_app

    paths = []
    with tempfile.TemporaryDirectory() as config:
        app = build_app(headless=True, size=size, config_dir=config)
        with Driver(app) as drive:
            drive.tap(Key.RETURN)  # title -> menu (a fade)
            drive.step(3)
            paths.append(drive.screenshot(out / "motion-fade-title-menu.png"))
            drive.settle()
            drive.tap(Key.DOWN)
            drive.tap(Key.DOWN)
            drive.tap(Key.RETURN)  # Settings slides in from the right
            drive.step(2)
            paths.append(drive.screenshot(out / "motion-slide-settings.png"))
            drive.settle()
    return paths


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else Path("docs/images")
    out.mkdir(parents=True, exist_ok=True)
    print(easing_chart(out / "motion-easings.png"))
    for path in transition_shots(out):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
