"""Screenshots of the Settings screen (every tab) and the Pause screen's question.

At 1280x720 and 320x180, offscreen, with the focus on each page's first widget:
    PYTHONPATH=. python -m demo.settings_shots docs/images
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

SIZES = ((1280, 720), (320, 180))


def take(out_dir: Path) -> list[Path]:
    """Save demo-settings-<tab>-<W>x<H>.png and demo-pause-confirm-<W>x<H>.png."""
    from guikit.events import Key
    from guikit.testing import Driver

    from . import build_app

    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for width, height in SIZES:
        with tempfile.TemporaryDirectory() as config:
            app = build_app(headless=True, size=(width, height), config_dir=config)
            with Driver(app) as driver:
                driver.tap(Key.RETURN)  # title -> menu
                driver.tap(Key.DOWN)
                driver.tap(Key.RETURN)  # Settings
                settings = app.stack.top
                for index, title in enumerate(settings.tabs.titles):
                    settings.tabs.selected_index = index
                    if index:
                        next(iter(settings.page.controls.values())).grab_focus()
                    driver.step(2)
                    paths.append(driver.screenshot(
                        out_dir / f"demo-settings-{title.lower()}-{width}x{height}.png"))
                driver.tap(Key.ESCAPE)
                driver.tap(Key.UP)
                driver.tap(Key.RETURN)  # Play
                driver.tap(Key.ESCAPE)  # pause
                driver.tap(Key.END)  # Back to menu
                driver.tap(Key.RETURN)  # the question
                driver.step(2)
                paths.append(driver.screenshot(
                    out_dir / f"demo-pause-confirm-{width}x{height}.png"))
    return paths


if __name__ == "__main__":
    for path in take(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")):
        print(path)
