"""The three embedding examples, run as their users run them: offscreen, for a few frames.

Each example runs in its own process with ``--headless --frames N
--screenshot PATH``; the test checks the exit code and looks for the game's
picture and the menu in the screenshot. The menu's keyboard and mouse are
driven by tests/project/test_testing_examples.py.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from embedding_support import REPO, child_env

from guikit.imageio import load_image

EXAMPLES = ["pygame_surface_menu.py", "pygame_opengl_menu.py", "pysdl2_menu.py"]


def amber(pixels: np.ndarray) -> np.ndarray:
    """Where pixels show the default theme's selected-button amber."""
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > 210) & (g > 130) & (g < 200) & (b < 90)


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_runs_offscreen_and_shows_its_menu(example: str, tmp_path) -> None:
    shot = tmp_path / "shot.png"
    done = subprocess.run(
        [sys.executable, str(REPO / "examples" / example), "--headless", "--frames", "8",
         "--screenshot", str(shot)],
        env=child_env("offscreen"), cwd=tmp_path, capture_output=True, text=True, timeout=60,
        check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    pixels = load_image(shot)
    assert pixels.shape == (600, 800, 4)
    # The menu: the selected Resume button's amber, its light title, its dark buttons.
    assert amber(pixels[250:270, 505:525]).all()
    assert (pixels[175:205, 540:660, :3].min(axis=2) > 180).sum() > 100  # "Paused"
    colour_button = pixels[305:340, 505:515, :3].astype(int)
    assert (colour_button.max(axis=2) < 90).all()  # dark: not selected
    # The game's own picture under it, still drawn frame after frame.
    assert amber(pixels[290:310, 190:210]).all()  # the ball or the triangle
    assert tuple(pixels[20, 20, :3]) != (0, 0, 0)  # the game's background colour
