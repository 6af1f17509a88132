"""Renderer.effect: what is drawn under it moves and fades, in both renderers, pixels read back."""

from __future__ import annotations

import numpy as np
import pytest
from gallery_support import draw_with_gl, draw_with_software

from guikit import Button
from guikit.render.software import SoftwareRenderer

W, H = 160, 120
RED = (1.0, 0.0, 0.0, 1.0)


class Scene:
    """Something to draw: a callable taking the renderer."""

    def __init__(self, paint) -> None:
        self.paint = paint

    def draw(self, renderer) -> None:
        self.paint(renderer)


def draw_gl(scene: Scene, size=(W, H)) -> np.ndarray:
    return draw_with_gl(None, scene, size, clear=(0, 0, 0, 0))


def draw_software(scene: Scene, size=(W, H)) -> np.ndarray:
    return draw_with_software(None, scene, size)


@pytest.fixture(params=["gl", "software"])
def draw(request):
    if request.param == "gl":
        request.getfixturevalue("gl_context")
        return draw_gl
    return draw_software


def covered(pixels: np.ndarray) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1) of the pixels with any alpha."""
    ys, xs = np.nonzero(pixels[..., 3])
    return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


def test_an_effect_moves_and_fades_a_fill(draw):
    def paint(renderer):
        with renderer.effect(opacity=0.5, offset=(30, 5)):
            renderer.fill_rect((10, 10, 20, 20), RED)

    pixels = draw(Scene(paint))
    assert covered(pixels) == (40, 15, 60, 35)
    assert tuple(pixels[25, 50]) == pytest.approx((128, 0, 0, 128), abs=1)


def test_effects_nest_opacities_multiply_offsets_add(draw):
    def paint(renderer):
        with renderer.effect(opacity=0.5, offset=(0, 10)):
            with renderer.effect(opacity=0.5, offset=(10, 0)):
                renderer.fill_rect((0, 0, 10, 10), RED)
                assert renderer.current_effect == (0.25, (10.0, 10.0))
            renderer.fill_rect((100, 0, 10, 10), RED)
        assert renderer.current_effect == (1.0, (0.0, 0.0))
        renderer.fill_rect((140, 100, 10, 10), RED)

    pixels = draw(Scene(paint))
    assert tuple(pixels[15, 15]) == pytest.approx((64, 0, 0, 64), abs=1)
    assert tuple(pixels[15, 105]) == pytest.approx((128, 0, 0, 128), abs=1)
    assert tuple(pixels[105, 145]) == (255, 0, 0, 255)
    assert pixels[5, 5, 3] == 0


def test_a_list_replayed_under_an_effect_and_one_recorded_under_it(draw):
    def paint(renderer):
        renderer.begin_recording()
        renderer.fill_rect((0, 0, 10, 10), RED)
        plain = renderer.end_recording()
        renderer.begin_recording()
        with renderer.effect(opacity=0.5, offset=(0, 40)):
            renderer.fill_rect((0, 0, 10, 10), RED)
        recorded = renderer.end_recording()
        with renderer.effect(opacity=0.5, offset=(20, 0)):
            renderer.replay(plain, (5, 5))        # faded: a copy, moved
        with renderer.effect(offset=(60, 0)):
            renderer.replay(plain, (5, 5))        # only moved: kept by reference
        renderer.replay(recorded, (100, 0))       # the effect went into the recording

    pixels = draw(Scene(paint))
    assert tuple(pixels[10, 30]) == pytest.approx((128, 0, 0, 128), abs=1)
    assert tuple(pixels[10, 70]) == (255, 0, 0, 255)
    assert tuple(pixels[45, 105]) == pytest.approx((128, 0, 0, 128), abs=1)
    assert pixels[10, 10, 3] == 0


def test_text_and_a_button_fade_and_move_alike_in_both_renderers(gl_context):
    button = Button("Fade", position=(10, 10), size=(100, 40))

    def paint(renderer):
        with renderer.effect(opacity=0.4, offset=(20, 30)):
            button.draw(renderer)

    def plain(renderer):
        button.draw(renderer)

    faded_gl, faded_sw = draw_gl(Scene(paint)), draw_software(Scene(paint))
    whole_gl = draw_gl(Scene(plain))
    assert covered(faded_gl) == tuple(c + d for c, d in zip(covered(whole_gl),
                                                            (20, 30, 20, 30), strict=True))
    # The skin (away from the caption and the corners) is 0.4 of itself, moved. The
    # caption is faded on its own and blends over the faded skin (per-primitive).
    skin = whole_gl[24:28, 14:18].reshape(-1, 4).astype(float).mean(axis=0)
    faded = faded_gl[54:58, 34:38].reshape(-1, 4).astype(float).mean(axis=0)
    assert faded == pytest.approx(0.4 * skin, abs=2)
    assert np.abs(faded_gl.astype(int) - faded_sw.astype(int)).max() <= 3


def test_opacity_zero_draws_nothing(draw):
    def paint(renderer):
        with renderer.effect(opacity=0.0):
            renderer.fill_rect((0, 0, 50, 50), RED)
            renderer.text("hidden", (10, 10))

    assert not draw(Scene(paint))[..., 3].any()


@pytest.mark.parametrize(("opacity", "offset", "message"), [
    (1.5, (0, 0), "opacity"), (-0.1, (0, 0), "opacity"), (float("nan"), (0, 0), "opacity"),
    (1.0, (float("inf"), 0), "offset"), (1.0, (1,), "offset"), (1.0, "ab", "offset"),
])
def test_bad_effects_are_refused(opacity, offset, message):
    renderer = SoftwareRenderer()
    renderer.begin_frame(10, 10)
    with pytest.raises(ValueError, match=message), renderer.effect(opacity=opacity,
                                                                   offset=offset):
        pass
    assert renderer.current_effect == (1.0, (0.0, 0.0))


def test_a_screen_faded_once_is_not_faded_when_drawn_again(gl_context):
    from guikit import Container
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    box = Container()
    box.pack(Button("Play", position=(10, 10), size=(100, 40)))
    frames = []
    for renderer in (GLRenderer(), SoftwareRenderer()):
        with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as target:
            for opacity in (0.2, 1.0):
                target.clear((0, 0, 0, 0))
                renderer.begin_frame(W, H)
                # A transition fades the screen; its container records its children
                # within that frame, and replays them unchanged in the next.
                with renderer.effect(opacity=opacity):
                    box.draw(renderer)
                renderer.end_frame()
                frames.append(target.read() if isinstance(renderer, GLRenderer)
                              else renderer.read_pixels())
        renderer.release()
    faded_gl, whole_gl, faded_sw, whole_sw = frames
    assert whole_gl[30, 14, 3] == 255 and whole_sw[30, 14, 3] == 255
    assert faded_gl[30, 14, 3] == pytest.approx(51, abs=2)
    assert faded_sw[30, 14, 3] == pytest.approx(51, abs=2)
