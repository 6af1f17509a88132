"""Screenshots of the Settings screen (every tab) and the Pause screen's question, for the docs.

At 1280x720 and 320x180, offscreen, with the focus where each screen puts it:
    PYTHONPATH=. python -m demo.settings_shots docs/images

(`python -m demo --shots DIR` saves and checks every screen at every size instead.)
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

SIZES = ((1280, 720), (320, 180))
SHOTS = (("settings-controls", "demo-settings-controls"),
         ("settings-graphics", "demo-settings-graphics"),
         ("settings-audio", "demo-settings-audio"),
         ("pause-question", "demo-pause-confirm"))
"""(screen of demo.screens, file name stem) pairs."""


def take(out_dir: Path) -> list[Path]:
    """Save demo-settings-<tab>-<W>x<H>.png and demo-pause-confirm-<W>x<H>.png."""
    from guikit.imageio import save_png

    from . import build_app, screens

    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    with tempfile.TemporaryDirectory() as config:
        app = build_app(headless=True, size=screens.largest(SIZES), config_dir=config)
        with app:
            for width, height in SIZES:
                screens.resize(app, (width, height))
                for screen, stem in SHOTS:
                    screens.show(app, screen)
                    _as_played(app)
                    image = screens.frame(app)
                    image[:, :, 3] = 255
                    paths.append(save_png(out_dir / f"{stem}-{width}x{height}.png", image))
    return paths


def _as_played(app) -> None:
    """The game under the pause as a player has it (the checks' screen shows it at its
    fullest: readout, debug inset and a "+250")."""
    game = app.stack.states[0]
    view = getattr(game, "scene_view", None)
    if view is not None:
        view.debug_step = 0
        view.readout_visible = False
        game.hud.flash("")


if __name__ == "__main__":
    for path in take(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")):
        print(path)
