"""A HUD over a pygame game that draws onto Surfaces (no OpenGL).

The game owns the window, the loop and the clock and draws its own frame with
pygame.draw; guikit's `SurfaceOverlay` draws the HUD of `_hud.py` (labels and a
progress bar anchored to the window's corners) over it with the software
renderer. Only the HUD's changed parts are repainted: the score label when the
score changes, the clock once a second. examples/hud_pysdl2_gl.py is the same
HUD over a pysdl2 game drawn with OpenGL.

    python examples/hud_pygame.py

Left/Right steer the ship; Escape quits. ``--headless --frames 30
--screenshot shot.png`` runs without a display (SDL's dummy driver).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np
from _hud import Game, Hud

SIZE = (800, 480)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", action="store_true", help="no window (SDL dummy driver)")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    if args.headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        os.environ["SDL_AUDIODRIVER"] = "dummy"
    import pygame

    from guikit.backends.pygame import SurfaceOverlay
    from guikit.imageio import save_png

    pygame.init()
    try:
        screen = pygame.display.set_mode(SIZE)
        pygame.display.set_caption("A guikit HUD over a pygame game")
        clock, game, hud = pygame.time.Clock(), Game(SIZE), Hud()
        overlay = SurfaceOverlay(hud.root)
        frames, running = 0, True
        while running and (args.frames is None or frames < args.frames):
            for event in pygame.event.get():
                if event.type == pygame.QUIT or (event.type == pygame.KEYDOWN
                                                 and event.key == pygame.K_ESCAPE):
                    running = False
                elif event.type in (pygame.KEYDOWN, pygame.KEYUP) and event.key in (
                        pygame.K_LEFT, pygame.K_RIGHT):
                    down = event.type == pygame.KEYDOWN
                    game.steer = (0.0 if not down else
                                  (-1.0 if event.key == pygame.K_LEFT else 1.0))
            dt = 1 / 60 if args.frames else clock.tick(60) / 1000.0
            game.update(dt)
            hud.show(game.score, game.health, 60 - game.time)
            screen.fill((18, 22, 34))
            for rect, colour in game.squares():
                pygame.draw.rect(screen, colour, rect, border_radius=4)
            overlay.draw(screen)
            pygame.display.flip()
            frames += 1
        if args.screenshot:
            pixels = np.frombuffer(pygame.image.tobytes(screen, "RGBA"), np.uint8)
            save_png(args.screenshot, pixels.reshape(SIZE[1], SIZE[0], 4))
    finally:
        pygame.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
