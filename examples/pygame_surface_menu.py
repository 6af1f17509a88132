"""A pygame game that draws with Surfaces (no OpenGL), with a guikit pause menu in its loop.

The game owns the window, the loop and the clock; guikit only gets the events
(`overlay.handle_event`) and draws the menu over the game's frame
(`overlay.draw(screen)`) with its software renderer.

    python examples/pygame_surface_menu.py

Escape opens and closes the menu. In the menu: Up/Down (or W/S) and
Return/Space, or the mouse. With the menu closed the arrow keys push the ball.
``--headless --frames 30 --screenshot shot.png`` runs without a display.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np
import pygame

from guikit import Button, Container, Label
from guikit.backends.pygame import SurfaceOverlay
from guikit.imageio import save_png

SIZE = (800, 600)
COLOURS = {"amber": (246, 189, 74), "teal": (64, 200, 190), "rose": (236, 96, 130)}


class Game:
    """A bouncing ball, and a pause menu: Resume, Colour, Quit."""

    def __init__(self) -> None:
        self.screen = pygame.display.set_mode(SIZE)
        pygame.display.set_caption("pygame + guikit (Surface)")
        self.clock = pygame.time.Clock()
        self.running = True
        self.menu_open = True
        self.colour = "amber"
        self.ball = pygame.Vector2(200, 300)
        self.velocity = pygame.Vector2(180, 120)
        self.held: set[int] = set()  # keys down, from the events (so synthetic input works too)
        self.menu = Container(position=(500, 170))
        title = self.menu.pack(Label("Paused", size=34))
        title.position = ((200 - title.size[0]) / 2, 0)  # centred over the buttons
        self.menu.pack(Button("Resume", position=(0, 70), on_click=self.resume))
        self.colour_button = self.menu.pack(
            Button("Colour: amber", position=(0, 130), on_click=self.next_colour))
        self.menu.pack(Button("Quit", position=(0, 190), on_click=self.quit))
        self.overlay = SurfaceOverlay(self.menu)

    # -- what the menu's buttons do ----------------------------------------------------------

    def resume(self) -> None:
        self.menu_open = False

    def next_colour(self) -> None:
        names = list(COLOURS)
        self.colour = names[(names.index(self.colour) + 1) % len(names)]
        self.colour_button.text = f"Colour: {self.colour}"

    def quit(self) -> None:
        self.running = False

    # -- the game's own loop -----------------------------------------------------------------

    def frame(self) -> bool:
        """Handle events, move the ball, draw; False once the game should end."""
        for event in pygame.event.get():
            if event.type == pygame.QUIT:
                self.running = False
            elif event.type == pygame.KEYDOWN and event.key == pygame.K_ESCAPE:
                self.menu_open = not self.menu_open
            elif self.menu_open:
                self.overlay.handle_event(event)
            if event.type == pygame.KEYDOWN:
                self.held.add(event.key)
            elif event.type == pygame.KEYUP:
                self.held.discard(event.key)
        dt = self.clock.tick(60) / 1000.0
        if not self.menu_open:
            self.update(dt)
        self.draw()
        pygame.display.flip()
        return self.running

    def update(self, dt: float) -> None:
        def down(key: int) -> int:
            return int(key in self.held)

        push = pygame.Vector2(down(pygame.K_RIGHT) - down(pygame.K_LEFT),
                              down(pygame.K_DOWN) - down(pygame.K_UP))
        self.velocity += push * 600 * dt
        self.ball += self.velocity * dt
        for axis in (0, 1):
            if not 30 <= self.ball[axis] <= SIZE[axis] - 30:
                self.velocity[axis] = -self.velocity[axis]
                self.ball[axis] = min(max(self.ball[axis], 30), SIZE[axis] - 30)

    def draw(self) -> None:
        self.screen.fill((24, 30, 44))
        for x in range(0, SIZE[0], 40):
            pygame.draw.line(self.screen, (34, 42, 60), (x, 0), (x, SIZE[1]))
        pygame.draw.circle(self.screen, COLOURS[self.colour], self.ball, 30)
        if self.menu_open:
            self.overlay.draw(self.screen)

    def screenshot(self, path: str | Path) -> Path:
        pixels = np.frombuffer(pygame.image.tobytes(self.screen, "RGBA"), np.uint8)
        return save_png(path, pixels.reshape(SIZE[1], SIZE[0], 4))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", action="store_true", help="no window (SDL dummy driver)")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    if args.headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        os.environ["SDL_AUDIODRIVER"] = "dummy"
    pygame.init()
    try:
        game = Game()
        frames = 0
        while game.frame() and (args.frames is None or frames + 1 < args.frames):
            frames += 1
        if args.screenshot:
            game.screenshot(args.screenshot)
    finally:
        pygame.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
