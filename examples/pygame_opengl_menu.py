"""A pygame game that draws with OpenGL, with a guikit pause menu drawn by guikit's GL renderer.

The game opens its window with ``pygame.OPENGL`` and draws a spinning
triangle with its own shader. It binds its program and vertex array once, at
start-up, and never again: guikit's `GLOverlay` puts back every piece of GL
state it touches, so the game's next frame still finds them bound.

    python examples/pygame_opengl_menu.py

Escape opens and closes the menu. In the menu: Up/Down (or W/S) and
Return/Space, or the mouse. ``--headless --frames 30 --screenshot shot.png``
runs without a display (SDL's offscreen driver, OpenGL through EGL).
"""

from __future__ import annotations

import argparse
import ctypes
import math
import os
import sys
from pathlib import Path

import numpy as np
import pygame

from guikit import Button, Container, Label
from guikit.imageio import save_png

SIZE = (800, 600)
COLOURS = {"amber": (0.96, 0.74, 0.29), "teal": (0.25, 0.78, 0.75), "rose": (0.93, 0.38, 0.51)}

VERTEX_SHADER = """#version 330 core
layout(location = 0) in vec2 position;
uniform float angle;
void main() {
    mat2 turn = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    gl_Position = vec4(turn * position * vec2(0.45, 0.6) + vec2(-0.45, 0.0), 0.0, 1.0);
}"""
FRAGMENT_SHADER = """#version 330 core
uniform vec3 colour;
out vec4 frag;
void main() { frag = vec4(colour, 1.0); }"""


def open_window() -> None:
    """A window with an OpenGL 3.3 core context (what guikit's GL renderer needs)."""
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, 3)
    pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK,
                                    pygame.GL_CONTEXT_PROFILE_CORE)
    pygame.display.set_mode(SIZE, pygame.OPENGL | pygame.DOUBLEBUF)
    pygame.display.set_caption("pygame + guikit (OpenGL)")


class Game:
    """A spinning triangle, and a pause menu: Resume, Colour, Quit."""

    def __init__(self) -> None:
        from OpenGL import GL
        from OpenGL.GL import shaders

        from guikit.backends.pygame import GLOverlay

        self.gl = GL
        self.clock = pygame.time.Clock()
        self.running = True
        self.menu_open = True
        self.colour = "amber"
        self.angle = 0.0
        # The game's own GL set-up, bound once for the whole run.
        self.program = shaders.compileProgram(
            shaders.compileShader(VERTEX_SHADER, GL.GL_VERTEX_SHADER),
            shaders.compileShader(FRAGMENT_SHADER, GL.GL_FRAGMENT_SHADER))
        self.vao = GL.glGenVertexArrays(1)
        GL.glBindVertexArray(self.vao)
        buffer = GL.glGenBuffers(1)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer)
        corners = np.array([0.0, 0.8, -0.7, -0.5, 0.7, -0.5], np.float32)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, corners.nbytes, corners, GL.GL_STATIC_DRAW)
        GL.glEnableVertexAttribArray(0)
        GL.glVertexAttribPointer(0, 2, GL.GL_FLOAT, GL.GL_FALSE, 0, ctypes.c_void_p(0))
        GL.glUseProgram(self.program)
        GL.glClearColor(0.09, 0.12, 0.17, 1.0)
        self.angle_at = GL.glGetUniformLocation(self.program, "angle")
        self.colour_at = GL.glGetUniformLocation(self.program, "colour")

        self.menu = Container(position=(500, 170))
        title = self.menu.pack(Label("Paused", size=34))
        title.position = ((200 - title.size[0]) / 2, 0)
        self.menu.pack(Button("Resume", position=(0, 70), on_click=self.resume))
        self.colour_button = self.menu.pack(
            Button("Colour: amber", position=(0, 130), on_click=self.next_colour))
        self.menu.pack(Button("Quit", position=(0, 190), on_click=self.quit))
        self.overlay = GLOverlay(self.menu)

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
        """Handle events, spin, draw; False once the game should end."""
        for event in pygame.event.get():
            if event.type == pygame.QUIT:
                self.running = False
            elif event.type == pygame.KEYDOWN and event.key == pygame.K_ESCAPE:
                self.menu_open = not self.menu_open
            elif self.menu_open:
                self.overlay.handle_event(event)
        dt = self.clock.tick(60) / 1000.0
        if not self.menu_open:
            self.angle = (self.angle + 1.5 * dt) % math.tau
        self.draw()
        pygame.display.flip()
        return self.running

    def draw(self) -> None:
        GL = self.gl  # noqa: N806 - the usual name for the GL module
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        # No glUseProgram / glBindVertexArray here: guikit left them as they were.
        GL.glUniform1f(self.angle_at, self.angle)
        GL.glUniform3f(self.colour_at, *COLOURS[self.colour])
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        if self.menu_open:
            self.overlay.draw()

    def screenshot(self, path: str | Path) -> Path:
        """Draw the frame again and save what the back buffer holds."""
        GL = self.gl  # noqa: N806
        self.draw()
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, SIZE[0], SIZE[1], GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        pixels = np.frombuffer(data, np.uint8).reshape(SIZE[1], SIZE[0], 4)
        return save_png(path, np.flipud(pixels))  # GL's rows start at the bottom


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", action="store_true",
                        help="no window (SDL offscreen driver, OpenGL through EGL)")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    if args.headless:
        os.environ["SDL_VIDEODRIVER"] = "offscreen"
        os.environ["SDL_AUDIODRIVER"] = "dummy"
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")  # before OpenGL is imported
    pygame.init()
    try:
        open_window()
        game = Game()
        frames = 0
        while game.frame() and (args.frames is None or frames + 1 < args.frames):
            frames += 1
        if args.screenshot:
            game.screenshot(args.screenshot)
        game.overlay.release()
    finally:
        pygame.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
