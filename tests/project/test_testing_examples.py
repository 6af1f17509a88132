"""guikit.testing driving the three example apps through their own event loops.

This is how a game's tests would use guikit.testing: build the game, wrap it in
a Driver with ``through_sdl=True`` and ``frame=game.frame``, and play. The events
go onto the SDL queue the game already reads -- pygame's for the pygame
games, pysdl2's for the pysdl2 app -- so the game's own event code runs.
Each game runs in a child process (pygame and pysdl2 must not meet).
"""

from __future__ import annotations

import numpy as np
import pytest
from embedding_support import run_python

_PLAY = r"""
import importlib.util, sys
spec = importlib.util.spec_from_file_location("example", "examples/{example}")
example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(example)
from guikit.testing import Driver

{open_game}
log = {{}}
drive = Driver(game, through_sdl=True, frame=game.frame)
log["library"] = drive.sdl_library

drive.tap("Down")                       # Resume -> Colour
drive.tap("Return")                     # amber -> teal
log["keys"] = (game.colour, game.colour_button.text, game.menu_open)

drive.click(600, 322)                   # Colour again, with the mouse: teal -> rose
log["click"] = game.colour
drive.move_mouse(600, 262)              # hover Resume
drive.click(600, 262)                   # and click it: the menu closes
log["resumed"] = game.menu_open
{in_game}
drive.tap("Escape")                     # the game's own key: the menu comes back
log["escape"] = game.menu_open
drive.screenshot("shot.png")
drive.tap("Up")                         # Resume -> Quit (wraps)
drive.tap("Space")
log["running"] = game.running
log["frames"] = drive.frames
log["sdl2_loaded"] = "sdl2" in sys.modules
from guikit.imageio import load_image
log["shot"] = load_image("shot.png")
result = log
{close}
"""

_PYGAME_OPEN = """
import pygame
pygame.init()
{window}game = example.Game()
"""

_SURFACE_IN_GAME = """
x_before = game.ball.x
drive.hold("Right", 20)                 # the game pushes the ball while Right is held
log["ball_moved"] = game.ball.x != x_before and game.velocity.x > 180
"""

_SPIN_IN_GAME = """
drive.step(10)
log["ball_moved"] = game.angle > 0.0     # the game runs (the triangle spins)
"""

GAMES = {
    "pygame_surface_menu.py": dict(video="dummy", open_game=_PYGAME_OPEN.format(window=""),
                                   in_game=_SURFACE_IN_GAME, close="pygame.quit()"),
    "pygame_opengl_menu.py": dict(video="offscreen",
                                  open_game=_PYGAME_OPEN.format(window="example.open_window()\n"),
                                  in_game=_SPIN_IN_GAME, close="pygame.quit()"),
    "pysdl2_menu.py": dict(video="offscreen",
                           open_game="window, context = example.open_window()\n"
                                     "game = example.App(window)\n",
                           in_game=_SPIN_IN_GAME, close="drive.close()"),
}


def amber(pixels: np.ndarray) -> np.ndarray:
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > 210) & (g > 130) & (g < 200) & (b < 90)


@pytest.mark.parametrize("example", sorted(GAMES))
def test_playing_the_examples_menu_by_keyboard_and_mouse(example: str, tmp_path) -> None:
    game = GAMES[example]
    code = _PLAY.format(example=example, open_game=game["open_game"], in_game=game["in_game"],
                        close=game["close"])
    code = code.replace('"shot.png"', repr(str(tmp_path / "shot.png")))
    log = run_python(code, video_driver=game["video"])
    assert log["library"] == ("pysdl2" if example == "pysdl2_menu.py" else "pygame")
    assert log["keys"] == ("teal", "Colour: teal", True)
    assert log["click"] == "rose"
    assert log["resumed"] is False
    assert log["ball_moved"] is True
    assert log["escape"] is True
    assert log["running"] is False
    assert log["sdl2_loaded"] is (example == "pysdl2_menu.py")
    shot = log["shot"]
    # Back in the menu with Resume selected (hovered last), and the game's colour now rose.
    assert amber(shot[250:270, 505:525]).all()
    rose = np.abs(shot[..., :3].astype(int) - (236, 96, 130)).max(axis=2) < 12
    assert rose.sum() > 2000  # the ball or the triangle, wherever the game moved it
