"""The software renderer against the GL renderer, and GL state hygiene inside a host's context.

The same menu is drawn by both renderers and compared pixel by pixel; the GL
side draws into a framebuffer of a real (offscreen) context. The hygiene
tests set GL state the way a host app might, let guikit draw, and check that
every piece of it is as it was -- and that guikit did draw into the host's
framebuffer.
"""

from __future__ import annotations

import numpy as np
import pytest
from embedding_support import gl_state, read_bound_framebuffer, set_distinctive_gl_state

from guikit import Button, Container, Label
from guikit.render.base import Renderer
from guikit.render.software import SoftwareRenderer
from guikit.resources import Picture

W, H = 480, 360


def amber(pixels: np.ndarray) -> np.ndarray:
    """Where pixels show the default theme's selected-button amber (#f6bd4a to #de8f1f)."""
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > 210) & (g > 130) & (g < 200) & (b < 90)


class Scene:
    """A menu plus the awkward cases: fractional positions, a clip, a stretched image."""

    def __init__(self) -> None:
        self.menu = Container(position=(140, 40))
        self.menu.pack(Label("Main menu", size=28))
        # The latched toggle is its own root's focus, so Play stays selected beside it.
        self.side = Container(position=(140, 40))
        self.buttons = [(self.side if name == "Sound: on" else self.menu).pack(
                            Button(name, position=(0, 50 + 56 * row)))
                        for row, name in enumerate(("Play", "Settings", "Sound: on", "Exit"))]
        self.buttons[2].toggle = True
        self.buttons[2].activate()  # shows the PRESSED skin
        self.menu.pack(Label("v1.0 \u00e9\u00e8", size=14, position=(0.5, 280.25)))
        checker = np.zeros((4, 4, 4), np.uint8)
        checker[::2, ::2] = checker[1::2, 1::2] = (255, 40, 40, 255)
        checker[::2, 1::2] = checker[1::2, ::2] = (40, 40, 255, 160)
        self.image = Picture(checker, name="checker")

    def draw(self, renderer: Renderer) -> None:
        renderer.fill_rect((0, 0, W, H), renderer.theme.background)
        self.menu.draw(renderer)
        self.side.draw(renderer)
        renderer.image(self.image, (20.0, 30.5, 13.2, 41.0))
        renderer.push_clip((20, 200, 70.5, 12))
        renderer.text("clipped text", (20, 196), size=18)
        renderer.pop_clip()
        renderer.fill_rect((30.25, 260.75, 40.5, 5.5), (0.2, 0.9, 0.4, 0.5))


def draw_software(scene: Scene) -> np.ndarray:
    renderer = SoftwareRenderer()
    renderer.begin_frame(W, H)
    scene.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


def draw_gl(scene: Scene) -> np.ndarray:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    with Texture2D(W, H, "rgba8") as target, Framebuffer(target) as framebuffer, \
            GLRenderer() as renderer:
        framebuffer.clear((0.0, 0.0, 0.0, 0.0))
        renderer.begin_frame(W, H)
        scene.draw(renderer)
        renderer.end_frame()
        return framebuffer.read()


def test_software_and_gl_draw_the_same_menu(gl_context, tmp_path) -> None:
    gl_pixels = draw_gl(Scene())
    software = draw_software(Scene())
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    # The menu is really there (the selected button's amber, light text on dark).
    assert amber(software).sum() > 3000
    assert (software[..., :3].max(axis=2) > 200).sum() > 2000
    # Same layout, same glyphs, same blending: rounding is all that differs.
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    assert difference.mean() < 0.05


def test_text_lands_on_the_same_pixels(gl_context) -> None:
    # Ink in one is ink in the other: no glyph moved, even by one pixel.
    gl_pixels = draw_gl(Scene())[..., :3].max(axis=2).astype(int)
    software = draw_software(Scene())[..., :3].max(axis=2).astype(int)
    assert (gl_pixels > 128).sum() > 3000
    assert not np.any((gl_pixels > 128) & (software < 120))
    assert not np.any((software > 128) & (gl_pixels < 120))


def test_an_unchanged_frame_is_not_drawn_again_and_a_change_is() -> None:
    scene = Scene()
    renderer = SoftwareRenderer()
    frames = []
    for _ in range(2):
        renderer.begin_frame(W, H)
        scene.draw(renderer)
        renderer.end_frame()
        frames.append((renderer.version, renderer.stats.skipped, renderer.read_pixels()))
    assert frames[1][:2] == (frames[0][0], 1)
    scene.menu.select_next()
    renderer.begin_frame(W, H)
    scene.draw(renderer)
    renderer.end_frame()
    assert renderer.version == frames[0][0] + 1 and renderer.stats.quads > 0
    assert not np.array_equal(renderer.read_pixels(), frames[0][2])


def test_drawing_over_a_target_array_blends_onto_it() -> None:
    frame = np.zeros((H, W, 4), np.uint8)
    frame[...] = (10, 120, 30, 255)  # the game's own picture
    renderer = SoftwareRenderer()
    renderer.begin_frame(W, H, target=frame)
    Scene().menu.draw(renderer)
    renderer.end_frame()
    assert tuple(frame[5, 5]) == (10, 120, 30, 255)  # untouched outside the menu
    assert amber(frame[100:120, 150:175]).all()  # the Play button, selected
    with pytest.raises(ValueError, match=r"\(360, 480, 4\)"):
        renderer.begin_frame(W, H, target=np.zeros((10, 10, 4), np.uint8))


def test_gl_overlay_leaves_the_hosts_gl_state_as_it_found_it(gl_context) -> None:
    from OpenGL import GL

    from guikit.backends.sdl import GLOverlay

    objects = set_distinctive_gl_state(W, H)
    try:
        before = gl_state()
        scene = Scene()
        overlay = GLOverlay(scene.menu)
        assert gl_state() == before, "making the overlay changed the GL state"
        for frame in range(3):
            if frame == 2:
                scene.menu.select_next()  # a changed frame re-uploads vertices
            overlay.draw((W, H))
            after = gl_state()
            changed = {key: (value, after[key]) for key, value in before.items()
                       if value != after[key]}
            assert not changed, f"frame {frame} changed {changed}"
        pixels = read_bound_framebuffer(W, H)
        overlay.release()
        assert gl_state() == before
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [objects["framebuffer"]])
        GL.glUseProgram(0)
        GL.glDeleteProgram(objects["program"])
    # It drew into the host's framebuffer, at full size despite the host's tiny viewport.
    assert amber(pixels[156:176, 150:175]).all()  # Settings, selected
    assert (pixels[..., :3].max(axis=2) > 150).sum() > 1000
