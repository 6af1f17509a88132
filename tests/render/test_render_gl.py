"""GLRenderer against a real offscreen GL context: pixels drawn and read back, and stats."""

from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL

from guikit import Button, Container, Label
from guikit.events import Key, KeyPressed
from guikit.gl import Framebuffer, Texture2D
from guikit.render.gl import GLRenderer
from guikit.resources import Picture
from guikit.text import default_font
from guikit.theme import Theme

W, H = 320, 240
MISSING = "\U0010fffd"  # the last private-use code point: in no font this machine has


@pytest.fixture
def target(gl_context):
    texture = Texture2D(W, H, "rgba8")
    framebuffer = Framebuffer(texture)
    yield framebuffer
    framebuffer.release()
    texture.release()


@pytest.fixture(params=[True, False], ids=["layer-cache", "direct"])
def renderer(request, gl_context):
    with GLRenderer(layer_cache=request.param) as made:
        yield made


def draw(renderer: GLRenderer, target: Framebuffer, *roots, background=(0, 0, 0, 1)) -> np.ndarray:
    target.clear(background)
    renderer.begin_frame(W, H)
    for root in roots:
        root.draw(renderer)
    renderer.end_frame()
    return target.read()


def menu_of(count: int, *, columns: int = 1, size: tuple[int, int] = (80, 32),
            step: tuple[int, int] = (90, 40), text_size: int | None = None
            ) -> tuple[Container, list[Button]]:
    menu = Container(position=(10, 10))
    buttons = [menu.pack(Button(f"B{i}", position=(step[0] * (i % columns),
                                                   step[1] * (i // columns)), size=size,
                                text_size=text_size))
               for i in range(count)]
    return menu, buttons


def test_selected_button_differs_and_glyphs_sit_inside(renderer, target) -> None:
    menu, (first, second) = menu_of(2)
    first.text = "Play"
    second.text = "Quit"
    pixels = draw(renderer, target, menu).astype(int)
    # Left edge strip of each button, away from text and the rounded corners.
    selected = pixels[10 + 14:10 + 18, 10 + 4:10 + 8].reshape(-1, 4).mean(axis=0)
    normal = pixels[50 + 14:50 + 18, 10 + 4:10 + 8].reshape(-1, 4).mean(axis=0)
    assert np.abs(selected - normal)[:3].sum() > 150, (selected, normal)
    for top, skin in ((10, selected), (50, normal)):
        inside = pixels[top + 6:top + 26, 10 + 20:10 + 60]
        distance = np.abs(inside[..., :3] - skin[:3]).sum(axis=2)
        assert (distance > 120).sum() > 20, "caption glyphs are drawn inside the button"
    outside = pixels[120:200, 150:300]
    assert (outside[..., :3] == 0).all(), "nothing is drawn outside the widgets"


def test_cyrillic_glyph_matches_its_bitmap(renderer, target) -> None:
    label = Label("Ж", size=48, color=(1, 1, 1, 1), position=(20, 20))
    pixels = draw(renderer, target, label)
    (glyph,) = default_font().layout("Ж", 48).glyphs
    coverage = glyph.bitmap().pixels
    drawn = pixels[20 + glyph.y:20 + glyph.y + glyph.height,
                   20 + glyph.x:20 + glyph.x + glyph.width, 0]
    assert np.abs(drawn.astype(int) - coverage.astype(int)).max() <= 2
    assert (pixels[..., 0] > 128).sum() == (coverage > 128).sum()


def test_missing_glyph_is_drawn_as_a_box(renderer, target) -> None:
    label = Label(MISSING, size=40, color=(1, 1, 1, 1), position=(30, 30))
    pixels = draw(renderer, target, label)[..., 0]
    lit = np.argwhere(pixels > 128)
    assert len(lit), "something is drawn for the missing character"
    (y0, x0), (y1, x1) = lit.min(axis=0), lit.max(axis=0)
    assert x1 - x0 > 10 and y1 - y0 > 15
    assert (pixels[y0, x0:x1 + 1] > 128).all() and (pixels[y0:y1 + 1, x0] > 128).all()
    assert pixels[(y0 + y1) // 2, (x0 + x1) // 2] == 0, "a hollow box, not a blob"


def test_a_hundred_buttons_take_at_most_three_draw_calls(renderer, target) -> None:
    menu, _ = menu_of(100, columns=5, size=(58, 10), step=(60, 11), text_size=8)
    draw(renderer, target, menu)
    assert renderer.stats.recorded == 100
    assert 1 <= renderer.stats.draw_calls <= 3
    assert renderer.stats.quads >= 100 * 3, "every button's skin and glyphs are on screen"


def test_unchanged_frame_rebuilds_nothing_and_a_move_rebuilds_two(renderer, target) -> None:
    menu, buttons = menu_of(12, columns=3)
    first = draw(renderer, target, menu)
    second = draw(renderer, target, menu)
    assert renderer.stats.vertex_rebuilds == 0
    assert renderer.stats.recorded == 0
    assert np.array_equal(first, second)
    menu.handle_event(KeyPressed(Key.DOWN))
    moved = draw(renderer, target, menu)
    assert renderer.stats.recorded == 2, "only the two buttons that changed are re-recorded"
    assert renderer.stats.vertex_rebuilds == 1
    assert buttons[1].is_selected and not np.array_equal(first, moved)


def test_partial_repaint_matches_a_fresh_full_drawing(gl_context, target) -> None:
    menu, _ = menu_of(20, columns=4)
    # The layer path on purpose ("auto" may draw a menu this small directly).
    with GLRenderer(layer_cache=True) as cached, GLRenderer(layer_cache=False) as fresh:
        draw(cached, target, menu)
        for _ in range(3):
            menu.handle_event(KeyPressed(Key.DOWN))
            repainted = draw(cached, target, menu).astype(int)
            assert cached.stats.repainted_quads < cached.stats.quads / 3
            menu._cache_key = None  # let the second renderer record from scratch
            reference = draw(fresh, target, menu).astype(int)
            menu._cache_key = None
            assert np.abs(repainted - reference).max() <= 1


def test_premultiplied_blending(renderer, target) -> None:
    target.clear((0, 0, 1, 1))
    renderer.begin_frame(W, H)
    renderer.fill_rect((0, 0, 50, 50), (1, 0, 0, 0.5))
    renderer.end_frame()
    pixel = target.read()[25, 25].astype(int)
    assert np.abs(pixel - [128, 0, 128, 255]).max() <= 2


def test_flush_lets_other_gl_drawing_come_between_layers(renderer, target) -> None:
    target.clear((0, 0, 0, 1))
    renderer.begin_frame(W, H)
    renderer.fill_rect((0, 0, 100, 100), (1, 0, 0, 1))
    renderer.flush()
    # "3D" drawing in between: green over part of the red.
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(0, H - 100, 50, 100)
    GL.glClearColor(0, 1, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    renderer.fill_rect((25, 25, 50, 50), (0, 0, 1, 1))
    renderer.end_frame()
    pixels = target.read()
    assert tuple(pixels[10, 10, :3]) == (0, 255, 0)
    assert tuple(pixels[10, 80, :3]) == (255, 0, 0)
    assert tuple(pixels[50, 40, :3]) == (0, 0, 255), "the second layer is on top"
    assert renderer.stats.flushes == 2


def test_clip_rect_cuts_fills_and_nine_slices(renderer, target) -> None:
    skin = Theme.default().button.skins.normal
    target.clear((0, 0, 0, 1))
    renderer.begin_frame(W, H)
    renderer.push_clip((20, 20, 40, 40))
    renderer.fill_rect((0, 0, 200, 200), (1, 1, 1, 1))
    renderer.push_clip((100, 0, 50, 50))  # outside the first: nothing survives
    renderer.fill_rect((0, 0, 200, 200), (1, 0, 0, 1))
    renderer.pop_clip()
    renderer.pop_clip()
    renderer.push_clip((100, 100, 30, 30))
    renderer.nine_slice(skin.image, (100, 100, 120, 60), skin.margins)
    renderer.pop_clip()
    renderer.end_frame()
    pixels = target.read()
    white = (pixels[..., :3] == 255).all(axis=2)
    assert white[20:60, 20:60].all() and white.sum() == 40 * 40
    assert (pixels[..., 0] > 200).sum() == white.sum(), "the red fill was clipped away"
    skin_area = pixels[90:140, 90:230, :3].sum(axis=2) > 0
    assert skin_area[10:40, 10:40].any() and not skin_area[:, 40:].any()
    assert not skin_area[40:, :].any()


def test_theme_change_redraws_every_container(renderer, target) -> None:
    menu, _ = menu_of(3)
    before = draw(renderer, target, menu)
    light = Theme.from_toml('[button.selected]\nfill = "#20c040"\n[button.normal]\n'
                            'fill = "#ffffff"\n[button.pressed]\nfill = "#000000"\n')
    renderer.theme = light
    after = draw(renderer, target, menu)
    assert renderer.stats.recorded == 3
    assert not np.array_equal(before, after)
    assert after[10 + 16, 10 + 40, 1] > 150, "the selected button is green now"


def test_images_and_atlas_pages(renderer, target) -> None:
    rng = np.random.default_rng(1)
    big = [Picture(rng.integers(0, 255, (1500, 1500, 4), dtype=np.uint8)) for _ in range(2)]
    small = Picture(np.full((4, 4, 4), (255, 128, 0, 255), np.uint8))
    target.clear((0, 0, 0, 1))
    renderer.begin_frame(W, H)
    renderer.image(small, (0, 0, 40, 40))
    renderer.image(big[0], (50, 0, 50, 50), source=(0, 0, 50, 50))
    renderer.image(big[1], (110, 0, 50, 50), source=(0, 0, 50, 50))
    renderer.image(small, (0, 60, 40, 40), tint=(1, 1, 1, 0.5))
    renderer.end_frame()
    pixels = target.read().astype(int)
    assert len(renderer._atlas.pages) == 2, "the second large image started a new page"
    assert tuple(pixels[20, 20, :3]) == (255, 128, 0)
    assert np.abs(pixels[80, 20, :3] - [128, 64, 0]).max() <= 2
    for index, x in ((0, 50), (1, 110)):
        expected = big[index].premultiplied()[:50, :50].astype(int)
        drawn = pixels[0:50, x:x + 50]
        # Over opaque black, premultiplied colour is what lands.
        assert np.abs(drawn[..., :3] - expected[..., :3]).max() <= 2


def test_gl_state_is_restored(gl_context, target) -> None:
    menu, _ = menu_of(3)
    target.use()
    GL.glViewport(3, 4, 50, 60)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(1, 2, 3, 4)
    GL.glDisable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE)
    GL.glClearColor(0.25, 0.5, 0.75, 1.0)
    GL.glUseProgram(0)
    GL.glActiveTexture(GL.GL_TEXTURE3)

    def state() -> tuple:
        return (tuple(GL.glGetIntegerv(GL.GL_VIEWPORT)), bool(GL.glIsEnabled(GL.GL_DEPTH_TEST)),
                bool(GL.glIsEnabled(GL.GL_SCISSOR_TEST)),
                tuple(GL.glGetIntegerv(GL.GL_SCISSOR_BOX)),
                bool(GL.glIsEnabled(GL.GL_BLEND)), int(GL.glGetIntegerv(GL.GL_BLEND_SRC_RGB)),
                tuple(np.round(GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE), 3)),
                int(GL.glGetIntegerv(GL.GL_CURRENT_PROGRAM)),
                int(GL.glGetIntegerv(GL.GL_ACTIVE_TEXTURE)),
                int(GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)),
                int(GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT)))

    before = state()
    with GLRenderer() as renderer:
        for _ in range(2):
            renderer.begin_frame(W, H)
            menu.draw(renderer)
            renderer.end_frame()
            assert state() == before
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glActiveTexture(GL.GL_TEXTURE0)


def test_release_is_idempotent_and_final(gl_context) -> None:
    renderer = GLRenderer()
    renderer.release()
    renderer.release()
    assert renderer.released
    with pytest.raises(RuntimeError, match="released"):
        renderer.begin_frame(W, H)


def test_recording_errors_are_clear(renderer) -> None:
    with pytest.raises(RuntimeError, match="begin_recording"):
        renderer.end_recording()
    with pytest.raises(ValueError, match="positive"):
        renderer.begin_frame(0, 10)
    renderer.fill_rect((0, 0, 5, 5), (1, 1, 1, 1))
    with pytest.raises(RuntimeError, match="begin_frame"):
        renderer.flush()


def test_opaque_backdrop_layer_is_copied_and_stays_exact(gl_context, target) -> None:
    menu, _ = menu_of(20, columns=4)
    label = menu.pack(Label("status", position=(0, 200)))
    backdrop = (0.05, 0.06, 0.09, 1.0)

    def frame(renderer: GLRenderer) -> np.ndarray:
        target.clear((1, 0, 1, 1))  # whatever the host had must not show
        renderer.begin_frame(W, H)
        renderer.fill_rect((0, 0, W, H), backdrop)
        menu.draw(renderer)
        renderer.end_frame()
        return target.read().astype(int)

    with GLRenderer(layer_cache=True) as cached, GLRenderer(layer_cache=False) as fresh:
        frame(cached)
        for step in range(4):
            if step == 2:
                label.text = "a longer status line"  # more quads: matched head and tail
            elif step:
                menu.handle_event(KeyPressed(Key.DOWN))
            shown = frame(cached)
            if step:
                assert cached.stats.repainted_quads < cached.stats.quads / 2
            assert cached._slots[0].opaque
            menu._cache_key = None
            reference = frame(fresh)
            menu._cache_key = None
            assert np.abs(shown - reference).max() <= 1, step
            assert not (shown[..., 0] == 255).all(axis=-1).any(), "no host magenta shows"


def test_hiding_showing_and_retexting_redraw(renderer, target) -> None:
    menu, (first, second) = menu_of(2)
    label = menu.pack(Label("short", position=(0, 100), color=(1, 1, 1, 1)))
    shown = draw(renderer, target, menu)
    second.visible = False
    hidden = draw(renderer, target, menu)
    assert hidden[50 + 16, 10 + 40, :3].sum() == 0 and shown[50 + 16, 10 + 40, :3].sum() > 0
    second.visible = True
    assert np.array_equal(draw(renderer, target, menu), shown)
    label.text = "a much longer label"
    longer = draw(renderer, target, menu)
    if renderer.layer_cache:
        assert renderer.stats.repainted_quads < renderer.stats.quads, "only the label repaints"
    lit = np.flatnonzero((longer[110:126, :, 0] > 128).any(axis=0))
    assert lit.max() - lit.min() > 120
    assert first.is_selected


def test_textured_button_skins_draw_their_images(renderer, target) -> None:
    from guikit.theme import ButtonSkins

    def solid(rgb) -> Picture:
        return Picture(np.full((12, 12, 4), (*rgb, 255), np.uint8))

    skins = ButtonSkins.from_images(solid((200, 0, 0)), solid((0, 200, 0)), solid((0, 0, 200)),
                                    4, text_color=(1, 1, 1, 1))
    menu = Container(position=(10, 10))
    one = menu.pack(Button("", size=(60, 30), skins=skins))
    menu.pack(Button("", position=(0, 40), size=(60, 30), skins=skins))
    pixels = draw(renderer, target, menu)
    assert tuple(pixels[25, 40, :3]) == (0, 200, 0), "selected image"
    assert tuple(pixels[65, 40, :3]) == (200, 0, 0), "normal image"
    one.toggle = True
    one.activate()
    assert tuple(draw(renderer, target, menu)[25, 40, :3]) == (0, 0, 200), "pressed image"


def test_a_caption_too_long_is_cut_at_the_padding(renderer, target) -> None:
    menu = Container(position=(10, 10))
    menu.pack(Button("An extremely long caption indeed", size=(120, 40)))
    pixels = draw(renderer, target, menu)
    pad = renderer.theme.button.padding[0]
    inner = pixels[10 + 8:10 + 32, 10 + 4:10 + 116, :3].astype(int).sum(axis=2)
    columns = np.flatnonzero((inner < 250).any(axis=0)) + 10 + 4  # dark caption on amber
    assert len(columns) > 20
    assert columns.min() >= 10 + pad and columns.max() < 10 + 120 - pad
    glow = renderer.theme.button.skins.selected.outset
    assert (pixels[:, 10 + 120 + glow:, :3] == 0).all(), "nothing spills past the button"


def test_a_root_at_the_origin_repaints_when_its_list_changes_in_place(renderer, target) -> None:
    # A root at (0, 0) whose whole drawing is visible is queued without a copy; its list
    # is then updated in place when the selection moves. The cached layer must notice.
    menu = Container()
    for row in range(3):
        menu.pack(Button(f"B{row}", position=(10, 10 + 40 * row), size=(80, 32)))
    before = draw(renderer, target, menu)
    menu.handle_event(KeyPressed(Key.DOWN))
    after = draw(renderer, target, menu)
    assert not np.array_equal(before[20:40, 14:18], after[20:40, 14:18]), "first deselected"
    assert not np.array_equal(before[60:80, 14:18], after[60:80, 14:18]), "second selected"


def test_gl_3_3_path_without_base_instance_draws_the_same(gl_context, target) -> None:
    # GL 3.3 lacks glDrawArraysInstancedBaseInstance: draws starting mid-buffer re-point
    # the attributes instead. Force that path and compare with the default one.
    menu, _ = menu_of(12, columns=3)
    shots = []
    for base_instance in (True, False):
        with GLRenderer(layer_cache=True) as renderer:
            renderer._base_instance = base_instance
            menu.select(0)
            frames = [draw(renderer, target, menu)]
            for _ in range(3):
                menu.handle_event(KeyPressed(Key.DOWN))
                frames.append(draw(renderer, target, menu))
            assert renderer.stats.repainted_quads < renderer.stats.quads
            shots.append(frames)
            menu._cache_key = None
    for with_base, without in zip(*shots, strict=True):
        assert np.array_equal(with_base, without)


def test_recorded_text_survives_the_atlas_growing(renderer, target) -> None:
    label = Label("Grow é ß Ж →", size=20, color=(1, 1, 1, 1), position=(10, 10))
    menu = Container()
    menu.pack(label)
    before = draw(renderer, target, menu)
    generation = renderer._atlas.pages[0].generation
    # Lots of big glyphs, drawn once, make the first page double in size.
    renderer.begin_frame(W, H)
    for size in range(60, 130, 7):
        renderer.text("WMQ@#&%", (0, 100), size=size)
    renderer.end_frame()
    assert renderer._atlas.pages[0].generation > generation
    after = draw(renderer, target, menu)
    assert renderer.stats.recorded == 0, "the label's recorded quads were kept"
    assert np.array_equal(before, after)


def test_a_gradient_of_opaque_bands_counts_as_an_opaque_backdrop(gl_context, target) -> None:
    with GLRenderer() as renderer:
        for bands, opaque in ((6, True), (1, True), (0, False)):
            target.clear((1, 0, 1, 1))
            renderer.begin_frame(W, H)
            for band in range(bands):
                y0, y1 = round(band * H / bands), round((band + 1) * H / bands)
                renderer.fill_rect((0, y0, W, y1 - y0), (0.1, 0.1, 0.2 + band / 20, 1.0))
            renderer.fill_rect((0, 0, W / 2, H), (0.5, 0.5, 0.5, 0.5))
            renderer.end_frame()
            assert renderer._slots[0].opaque is opaque
            pixels = target.read().astype(int)
            if bands:
                assert not (pixels[..., 0] == 255).any(), "the host's magenta is covered"
                assert np.abs(pixels[5, W - 5, :3] - [26, 26, 51]).max() <= 1
                assert np.abs(pixels[5, 5, :3] - [77, 77, 89]).max() <= 1, "grey over the band"
            else:
                assert tuple(pixels[5, W - 5, :3]) == (255, 0, 255)


def test_uniforms_kept_between_flushes_draw_as_a_fresh_renderer_at_each_size(
        gl_context) -> None:
    """The UI and blend programs' uniforms are set only when their values change: a
    renderer going 320x240 -> 200x120 -> 320x240 (layered and direct, opaque and
    see-through) must draw what a new renderer draws at each size."""
    menu, _ = menu_of(3, columns=3)
    textures = {size: Texture2D(*size, "rgba8") for size in ((W, H), (200, 120))}
    targets = {size: Framebuffer(texture) for size, texture in textures.items()}

    def frame(renderer: GLRenderer, size: tuple[int, int], backdrop: bool) -> np.ndarray:
        targets[size].clear((0.1, 0.2, 0.3, 1))
        renderer.begin_frame(*size)
        if backdrop:
            renderer.fill_rect((0, 0, *size), (0.05, 0.06, 0.09, 1.0))
        menu.draw(renderer)
        renderer.end_frame()
        return targets[size].read()

    try:
        for layer_cache in (True, False):
            for backdrop in (True, False):
                with GLRenderer(layer_cache=layer_cache) as kept:
                    for size in ((W, H), (200, 120), (W, H), (200, 120)):
                        shown = frame(kept, size, backdrop)
                        with GLRenderer(layer_cache=layer_cache) as fresh:
                            expected = frame(fresh, size, backdrop)
                        assert np.array_equal(shown, expected), (layer_cache, backdrop, size)
                        assert shown.std() > 0  # the menu is there, not a blank frame
    finally:
        for framebuffer in targets.values():
            framebuffer.release()
        for texture in textures.values():
            texture.release()
