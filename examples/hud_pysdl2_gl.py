"""The same HUD over a pysdl2 game that owns its window and draws with OpenGL.

The game makes its SDL window and GL context and draws its frame with GL calls
of its own (scissored clears, to stay short); guikit's `GLOverlay` draws the
HUD of `_hud.py` into the game's context with the GL renderer, putting back
every piece of GL state it touches. examples/hud_pygame.py is the same HUD over
a pygame Surface game.

    python examples/hud_pysdl2_gl.py

Left/Right steer the ship; Escape quits. ``--headless --frames 30
--screenshot shot.png`` runs without a display (SDL's offscreen driver, OpenGL
through EGL).
"""

from __future__ import annotations

import argparse
import ctypes
import os
import sys
from pathlib import Path

import numpy as np
from _hud import Game, Hud

SIZE = (800, 480)


def open_window(sdl2):  # type: ignore[no-untyped-def]
    """An SDL window with a current OpenGL 3.3 core context, as a game makes one."""
    sdl2.SDL_Init(sdl2.SDL_INIT_VIDEO)
    for attribute, value in ((sdl2.SDL_GL_CONTEXT_MAJOR_VERSION, 3),
                             (sdl2.SDL_GL_CONTEXT_MINOR_VERSION, 3),
                             (sdl2.SDL_GL_CONTEXT_PROFILE_MASK,
                              sdl2.SDL_GL_CONTEXT_PROFILE_CORE)):
        sdl2.SDL_GL_SetAttribute(attribute, value)
    window = sdl2.SDL_CreateWindow(b"A guikit HUD over a pysdl2 GL game", 100, 100, *SIZE,
                                   sdl2.SDL_WINDOW_OPENGL)
    return window, sdl2.SDL_GL_CreateContext(window)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", action="store_true",
                        help="no window (SDL offscreen driver, OpenGL through EGL)")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    if args.headless:
        os.environ["SDL_VIDEODRIVER"] = "offscreen"
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")  # before OpenGL is imported
    import sdl2
    from OpenGL import GL

    from guikit.backends.sdl import GLOverlay
    from guikit.imageio import save_png

    window, context = open_window(sdl2)
    try:
        game, hud = Game(SIZE), Hud()
        overlay = GLOverlay(hud.root)
        event, frames, running = sdl2.SDL_Event(), 0, True
        while running and (args.frames is None or frames < args.frames):
            while sdl2.SDL_PollEvent(ctypes.byref(event)):
                key = event.key.keysym.sym
                if event.type == sdl2.SDL_QUIT or (event.type == sdl2.SDL_KEYDOWN
                                                   and key == sdl2.SDLK_ESCAPE):
                    running = False
                elif event.type in (sdl2.SDL_KEYDOWN, sdl2.SDL_KEYUP) and key in (
                        sdl2.SDLK_LEFT, sdl2.SDLK_RIGHT):
                    down = event.type == sdl2.SDL_KEYDOWN
                    game.steer = 0.0 if not down else (-1.0 if key == sdl2.SDLK_LEFT else 1.0)
                else:
                    overlay.handle_event(event)
            game.update(1 / 60)
            hud.show(game.score, game.health, 60 - game.time)
            GL.glClearColor(18 / 255, 22 / 255, 34 / 255, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glEnable(GL.GL_SCISSOR_TEST)
            for (x, y, w, h), colour in game.squares():
                GL.glScissor(int(x), int(SIZE[1] - y - h), int(w), int(h))  # GL's y is up
                GL.glClearColor(*(c / 255 for c in colour), 1.0)
                GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glDisable(GL.GL_SCISSOR_TEST)
            overlay.draw()
            if args.screenshot and frames + 1 == args.frames:
                GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
                raw = GL.glReadPixels(0, 0, *SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
                pixels = np.flipud(np.frombuffer(raw, np.uint8).reshape(SIZE[1], SIZE[0], 4))
                save_png(args.screenshot, pixels)
            sdl2.SDL_GL_SwapWindow(window)
            frames += 1
        overlay.release()
    finally:
        sdl2.SDL_GL_DeleteContext(context)
        sdl2.SDL_DestroyWindow(window)
        sdl2.SDL_Quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
