"""The README's "Embedding" snippets run as written, and their Quit buttons work.

Each snippet is taken from docs/embedding.md (the block the README carries)
and run in its own process with a small harness put in front of it. The
harness wraps the snippet's buffer swap: on the second frame it saves what the
window shows, and on the third it presses Down then Return, as a player would.
That selects Quit and activates it. The snippet must then leave its loop and
exit cleanly. A snippet that never quits is stopped at frame 30 and fails.
"""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pytest
from embedding_support import REPO, child_env

DOC = REPO / "docs" / "embedding.md"

_PYGAME_HARNESS = r'''
import os, pygame, numpy as _np
_frames = 0
_flip = pygame.display.flip

def _shot():
    surface = pygame.display.get_surface()
    w, h = surface.get_size()
    if surface.get_flags() & pygame.OPENGL:
        from OpenGL import GL
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        pixels = _np.flipud(_np.frombuffer(raw, _np.uint8).reshape(h, w, 4))
    else:
        pixels = _np.frombuffer(pygame.image.tobytes(surface, "RGBA"), _np.uint8).reshape(h, w, 4)
    _np.save(os.environ["SNIPPET_SHOT"], pixels)

def _watched_flip():
    global _frames
    _frames += 1
    if _frames == 2:
        _shot()
    if _frames == 3:
        for key in (pygame.K_DOWN, pygame.K_RETURN):
            pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=key, mod=0))
            pygame.event.post(pygame.event.Event(pygame.KEYUP, key=key, mod=0))
    if _frames > 30:
        raise SystemExit("the snippet did not quit after Quit was pressed")
    _flip()

pygame.display.flip = _watched_flip
'''

_SDL_HARNESS = r'''
import os, sdl2, numpy as _np
_frames = 0
_swap = sdl2.SDL_GL_SwapWindow

def _watched_swap(window):
    global _frames
    from guikit.backends.sdl import push_event
    from guikit.events import Key, KeyPressed, KeyReleased
    _frames += 1
    if _frames == 2:
        from OpenGL import GL
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        raw = GL.glReadPixels(0, 0, 800, 600, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        _np.save(os.environ["SNIPPET_SHOT"], _np.flipud(_np.frombuffer(raw, _np.uint8)
                                                         .reshape(600, 800, 4)))
    if _frames == 3:
        for key in (Key.DOWN, Key.RETURN):
            push_event(KeyPressed(key))
            push_event(KeyReleased(key))
    if _frames > 30:
        raise SystemExit("the snippet did not quit after Quit was pressed")
    _swap(window)

sdl2.SDL_GL_SwapWindow = _watched_swap
'''


def readme_snippets() -> list[str]:
    text = DOC.read_text(encoding="utf-8")
    block = text.split("<!-- The lead pastes this block into README.md. -->", 1)[1]
    block = block.split("<!-- End of the README block. -->", 1)[0]
    return re.findall(r"```python\n(.*?)```", block, flags=re.S)


SNIPPETS = {"pygame Surface": (0, "dummy", _PYGAME_HARNESS),
            "pygame OPENGL": (1, "offscreen", _PYGAME_HARNESS),
            "pysdl2": (2, "offscreen", _SDL_HARNESS)}


def test_the_readme_block_has_the_three_snippets() -> None:
    snippets = readme_snippets()
    assert len(snippets) == 3
    assert "SurfaceOverlay" in snippets[0] and "pygame.OPENGL" in snippets[1]
    assert "sdl2.SDL_CreateWindow" in snippets[2]


@pytest.mark.parametrize("name", sorted(SNIPPETS))
def test_readme_snippet_shows_a_menu_and_its_quit_button_quits(name: str, tmp_path) -> None:
    index, video, harness = SNIPPETS[name]
    env = child_env(video)
    env["SNIPPET_SHOT"] = str(tmp_path / "shot.npy")
    env["SDL_AUDIODRIVER"] = "dummy"
    done = subprocess.run([sys.executable, "-c", harness + readme_snippets()[index]], env=env,
                          cwd=tmp_path, capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    pixels = np.load(tmp_path / "shot.npy")
    r, g, b = (pixels[206:238, 306:320, i].astype(int) for i in range(3))
    assert ((r > 210) & (g > 130) & (g < 200) & (b < 90)).all()  # Play, selected
    assert (pixels[266:298, 306:320, :3].max(axis=2) < 90).all()  # Quit, not selected

