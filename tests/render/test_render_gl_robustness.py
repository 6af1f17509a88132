"""What a host or a game can throw at the GL renderer (issue 19, items 3, 4, 7, 9, 13, 15).

The host-state cases run here in a pysdl2 context and, in tests/backends/test_embed_pygame.py,
in a pygame OPENGL window.
"""

from __future__ import annotations

import gc

import numpy as np
import pytest
from embedding_support import (
    HOSTILE_STATES,
    MULTISAMPLED_HOSTILE_STATES,
    clear_hostile_state,
    draw_menu_under_each_hostile_state,
    gl_state,
    hostile_state_value,
    read_bound_framebuffer,
    set_distinctive_gl_state,
    set_hostile_state,
)
from OpenGL import GL

from guikit import Container
from guikit.gl import Framebuffer, Texture2D
from guikit.render.gl import GLRenderer
from guikit.render.gl.atlas import PAGE_SIZE
from guikit.render.software import SoftwareRenderer
from guikit.resources import Picture

W, H = 320, 240


@pytest.fixture
def target(gl_context):
    with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as framebuffer:
        yield framebuffer


def _gradient(width: int, height: int) -> Picture:
    ys, xs = np.mgrid[0:height, 0:width]
    pixels = np.stack([xs * 255 // max(1, width - 1), ys * 255 // max(1, height - 1),
                       np.full_like(xs, 90), np.full_like(xs, 255)], axis=2)
    return Picture(pixels.astype(np.uint8), name=f"gradient {width}x{height}")


def _picture(seed: int, size: int = 40) -> Picture:
    rng = np.random.default_rng(seed)
    pixels = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
    pixels[..., 3] = 255
    return Picture(pixels, name=f"picture {seed}")


def _frame(renderer: GLRenderer, target: Framebuffer, draw) -> np.ndarray:
    target.clear((0.0, 0.0, 0.0, 1.0))
    renderer.begin_frame(W, H)
    draw(renderer)
    renderer.end_frame()
    return target.read()


def test_a_picture_larger_than_an_atlas_page_is_drawn_from_its_own_texture(target) -> None:
    shown = [_gradient(PAGE_SIZE + 52, 1200)]
    with GLRenderer() as renderer:
        pixels = _frame(renderer, target, lambda r: r.image(shown[0], (0, 0, W, H)))
        assert renderer.atlas_textures.own_textures == 1
        # Left is dark red, right bright red: the whole picture, scaled into the frame.
        row = pixels[H // 2]
        assert row[5, 0] < 20 and row[W - 5, 0] > 235 and abs(int(row[W // 2, 0]) - 128) < 6
        # A part of it by its source rectangle, and a 9-slice of it.
        part = _frame(renderer, target, lambda r: r.image(shown[0], (0, 0, W, H),
                                                          source=(2000, 0, 100, 1200)))
        assert part[H // 2, 5, 0] > 230
        sliced = _frame(renderer, target,
                        lambda r: r.nine_slice(shown[0], (0, 0, W, H), (8, 8, 8, 8)))
        assert sliced[H // 2, W - 3, 0] > 235 and sliced[H // 2, 3, 0] < 20
        shown.clear()
        gc.collect()
        _frame(renderer, target, lambda r: r.fill_rect((0, 0, 4, 4), (1, 1, 1, 1)))
        assert renderer.atlas_textures.own_textures == 0  # freed with the picture


def test_a_picture_with_no_pixels_draws_nothing(target) -> None:
    empty = Picture(np.zeros((0, 0, 4), np.uint8), name="empty")
    tall = Picture(np.zeros((5, 0, 4), np.uint8), name="no width")
    with GLRenderer() as renderer:
        pixels = _frame(renderer, target, lambda r: (r.image(empty, (10, 10, 50, 50)),
                                                     r.nine_slice(tall, (10, 10, 50, 50),
                                                                  (2, 2, 2, 2))))
    assert (pixels[..., :3] == 0).all()
    software = SoftwareRenderer()
    software.begin_frame(W, H)
    software.image(empty, (10, 10, 50, 50))
    software.nine_slice(tall, (10, 10, 50, 50), (2, 2, 2, 2))
    software.end_frame()
    assert not software.read_pixels().any()


def test_the_atlas_space_of_pictures_that_come_and_go_is_reused(target) -> None:
    with GLRenderer() as renderer:
        textures = renderer.atlas_textures
        sides = []
        for seed in range(80):  # 80 pictures of 120x120, each shown for one frame
            _frame(renderer, target, lambda r, s=seed: r.image(_picture(s, 120), (0, 0, 40, 40)))
            sides.append(sum(page.width for page in textures.atlas.pages))
        _frame(renderer, target, lambda r: r.fill_rect((0, 0, 4, 4), (1, 1, 1, 1)))
        # Kept, they would grow the first page to 2048 pixels; reused, it stays as it began.
        assert max(sides) == 512
        assert textures.pictures == 0


def test_pictures_with_the_same_pixels_share_one_region(target) -> None:
    from states.hud import orb_icon

    with GLRenderer() as renderer:
        icons = [orb_icon(), orb_icon()]  # two Game starts make two HUDs
        _frame(renderer, target, lambda r: (r.image(icons[0], (0, 0, 16, 16)),
                                            r.image(icons[1], (20, 0, 16, 16))))
        assert renderer.atlas_textures.image_region(icons[0]) == \
            renderer.atlas_textures.image_region(icons[1])
        assert renderer.atlas_textures.pictures == 1
        del icons[0]
        gc.collect()
        _frame(renderer, target, lambda r: r.image(icons[0], (20, 0, 16, 16)))
        assert renderer.atlas_textures.pictures == 1  # still shown by the second HUD
        icons.clear()
        gc.collect()
        _frame(renderer, target, lambda r: r.fill_rect((0, 0, 4, 4), (1, 1, 1, 1)))
        assert renderer.atlas_textures.pictures == 0


def test_a_frame_with_no_area_is_skipped(gl_context) -> None:
    from guikit.backends.sdl import GLOverlay

    overlay = GLOverlay(Container())
    before = gl_state()
    overlay.draw((640, 0))
    overlay.draw((0, 480))
    assert gl_state() == before
    overlay.release()


@pytest.fixture(scope="module")
def hostile(_gl_window) -> dict:
    """The menu drawn by pysdl2's GLOverlay under each hostile host state (once)."""
    from conftest import _reset_gl_state

    from guikit.backends.sdl import GLOverlay

    _gl_window.make_current()
    _reset_gl_state()
    return draw_menu_under_each_hostile_state(GLOverlay, W, H)


@pytest.fixture(scope="module")
def hostile_multisampled(_gl_window) -> dict:
    """The same into a host framebuffer of 4 samples, under the states only it obeys."""
    from conftest import _reset_gl_state

    from guikit.backends.sdl import GLOverlay

    _gl_window.make_current()
    _reset_gl_state()
    return draw_menu_under_each_hostile_state(GLOverlay, W, H, samples=4)


@pytest.mark.parametrize("state", HOSTILE_STATES + MULTISAMPLED_HOSTILE_STATES)
def test_host_state_that_would_change_the_drawing_is_set_and_put_back(
        request, state: str) -> None:
    fixture = "hostile_multisampled" if state in MULTISAMPLED_HOSTILE_STATES else "hostile"
    hostile = request.getfixturevalue(fixture)
    reference = hostile["reference"]
    assert (reference[..., :3].max(axis=2) > 200).sum() > 500  # the menu is there
    assert f"{state}.error" not in hostile, hostile.get(f"{state}.error")
    assert hostile[f"{state}.after"] == hostile[f"{state}.before"]
    difference = np.abs(hostile[f"{state}.pixels"].astype(int) - reference.astype(int))
    assert difference.max() == 0, f"{int((difference.max(axis=2) > 0).sum())} pixels differ"


def test_an_upload_reads_no_host_pixel_buffer_and_puts_it_back(gl_context) -> None:
    buffer = int(GL.glGenBuffers(1))
    GL.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, buffer)
    GL.glBufferData(GL.GL_PIXEL_UNPACK_BUFFER, 16, None, GL.GL_STREAM_DRAW)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 7)
    try:
        with Texture2D(8, 8, "rgba8", np.full((8, 8, 4), 200, np.uint8)) as texture:
            read = texture.read()
        assert (read == 200).all()
        assert int(GL.glGetIntegerv(GL.GL_PIXEL_UNPACK_BUFFER_BINDING)) == buffer
        assert int(GL.glGetIntegerv(GL.GL_UNPACK_ROW_LENGTH)) == 7
    finally:
        GL.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, 0)
        GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
        GL.glDeleteBuffers(1, [buffer])


# -- the blend of an unchanged see-through layer, under its own narrow snapshot --------------

_ODD_STATES = ("sampler", "polygon_line", "rasterizer_discard", "logic_op_xor",
               "sample_coverage", "sample_alpha_to_coverage", "sample_mask")


def _page() -> Container:
    """A see-through UI (no backdrop): text and a button over whatever the host drew."""
    from guikit import Button, Label

    root = Container(position=(12, 10))
    for row in range(4):
        root.pack(Label(f"Line {row}: the orbs, the route", size=16, position=(0, 26 * row)))
    for column, caption in enumerate(("Back", "Next")):
        root.pack(Button(caption, position=(130 * column, 120), size=(120, 34)))
    return root


def _odd_extras() -> dict[str, object]:
    """The hostile states' values and the sRGB switch, read back from GL."""
    values: dict[str, object] = {name: hostile_state_value(name) for name in _ODD_STATES}
    values["framebuffer_srgb"] = bool(GL.glIsEnabled(GL.GL_FRAMEBUFFER_SRGB))
    return values


def test_an_unchanged_see_through_layer_blended_alone_puts_back_the_hosts_state(
        gl_context, target, monkeypatch) -> None:
    """The blend's narrow snapshot (`BlendState`): under a host's odd state everywhere
    (its own program, vertex array, textures on eight units, framebuffer, tiny viewport,
    colour mask, blending, depth, cull, scissor, stencil, sRGB, a sampler, line polygons,
    rasterizer discard, a logic op, sample coverage), the unchanged frame draws what it
    drew on a clean state, and every piece of that state reads back as it was."""
    from guikit.gl.state import GLStateSnapshot

    full_captures: list[int] = []
    capture = GLStateSnapshot.capture

    def counted(self: GLStateSnapshot) -> None:
        full_captures.append(1)
        capture(self)

    monkeypatch.setattr(GLStateSnapshot, "capture", counted)
    root = _page()
    with GLRenderer(layer_cache=True) as renderer:

        def frame() -> None:
            renderer.begin_frame(W, H)
            root.draw(renderer)
            renderer.end_frame()

        target.clear((0.0, 0.0, 0.0, 0.0))
        frame()  # paints the layer and blends it under the full snapshot
        painted = target.read()
        assert full_captures, "a painting frame takes the full snapshot"
        target.clear((0.0, 0.0, 0.0, 0.0))
        full_captures.clear()
        frame()  # unchanged: the blend alone
        assert not full_captures and renderer.stats.composited_pixels > 0
        assert np.array_equal(target.read(), painted)
        assert (painted[..., 3] > 200).sum() > 500  # the page is there

        objects = set_distinctive_gl_state(W, H)  # a framebuffer of its own, cleared
        made = {name: set_hostile_state(name) for name in _ODD_STATES}
        GL.glEnable(GL.GL_FRAMEBUFFER_SRGB)
        try:
            before = {**gl_state(), **_odd_extras()}
            frame()
            after = {**gl_state(), **_odd_extras()}
            assert not full_captures and renderer.stats.composited_pixels > 0
        finally:
            GL.glDisable(GL.GL_FRAMEBUFFER_SRGB)
            for name, objects_made in made.items():
                clear_hostile_state(name, objects_made)
            GL.glColorMask(True, True, True, True)
            shown = read_bound_framebuffer(W, H)
            _free_distinctive_state(objects)
    changed = {key: (value, after[key]) for key, value in before.items() if value != after[key]}
    assert not changed, changed
    assert np.array_equal(shown, painted), "the host's odd state changed what was blended"


def test_the_blend_alone_into_a_multisampled_host_ignores_its_sample_coverage(
        gl_context, monkeypatch) -> None:
    """On a host framebuffer of 4 samples, where sample coverage, alpha to coverage and a
    sample mask would thin the UI out, the unchanged layer's blend draws what it drew on
    a clean state and leaves the three as the host set them."""
    from guikit.gl.state import GLStateSnapshot

    full_captures: list[int] = []
    capture = GLStateSnapshot.capture
    monkeypatch.setattr(GLStateSnapshot, "capture",
                        lambda self: (full_captures.append(1), capture(self))[1])
    names = MULTISAMPLED_HOSTILE_STATES
    with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as resolved:
        samples = int(GL.glGenRenderbuffers(1))
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, samples)
        GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, 4, GL.GL_RGBA8, W, H)
        host = int(GL.glGenFramebuffers(1))
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, host)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                     GL.GL_RENDERBUFFER, samples)

        def frame(renderer: GLRenderer) -> np.ndarray:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, host)
            GL.glViewport(0, 0, W, H)
            GL.glClearColor(0.0, 0.0, 0.0, 0.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            made = {name: set_hostile_state(name) for name in names} if odd else {}
            before = [hostile_state_value(name) for name in names]
            renderer.begin_frame(W, H)
            root.draw(renderer)
            renderer.end_frame()
            assert [hostile_state_value(name) for name in names] == before
            for name, objects_made in made.items():
                clear_hostile_state(name, objects_made)
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, host)
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, resolved.id)
            GL.glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
            return resolved.read()

        root = _page()
        try:
            with GLRenderer(layer_cache=True) as renderer:
                odd = False
                frame(renderer)  # paints the layer
                full_captures.clear()
                reference = frame(renderer)
                odd = True
                shown = frame(renderer)
                assert not full_captures, "both unchanged frames were the blend alone"
        finally:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glDeleteFramebuffers(1, [host])
            GL.glDeleteRenderbuffers(1, [samples])
    assert (reference[..., 3] > 200).sum() > 500  # the page is there
    assert np.array_equal(shown, reference), "the host's sample coverage thinned the UI out"


def _free_distinctive_state(objects: dict[str, int]) -> None:
    """Undo `set_distinctive_gl_state` (what the suite's own reset does not put back)."""
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glDeleteFramebuffers(1, [objects["framebuffer"]])
    GL.glUseProgram(0)
    GL.glDeleteProgram(objects["program"])
    GL.glBindVertexArray(0)
    GL.glDeleteVertexArrays(1, [objects["vao"]])
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glDeleteBuffers(2, [objects["array"], objects["elements"]])
    textures = [value for key, value in objects.items() if key.startswith("texture")]
    for unit in range(8):
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glDeleteTextures(textures)
    GL.glCullFace(GL.GL_BACK)
    GL.glFrontFace(GL.GL_CCW)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    GL.glBlendEquation(GL.GL_FUNC_ADD)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)


def _scissor_and_clear() -> tuple[object, ...]:
    return (tuple(int(v) for v in GL.glGetIntegerv(GL.GL_SCISSOR_BOX)),
            tuple(round(float(v), 4) for v in GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)))


@pytest.mark.parametrize("layer_cache", [True, False], ids=["layered", "direct"])
@pytest.mark.parametrize("backdrop", [True, False], ids=["bands", "see-through"])
def test_every_path_puts_back_the_hosts_scissor_box_and_clear_colour(
        target, layer_cache, backdrop) -> None:
    """The flush's snapshot saves the scissor box and the clear colour only on the paths
    that set them (`FlushDrawer.save_scissor_and_clear`): each path, under a host that
    left both odd, puts them back (a backdrop of two bands is two scissored clears; the
    layer's first paint clears it; a changed frame repaints scissored rectangles, in the
    layer or, when the host kept its frame, on the host)."""
    root = _page()
    host = ((5, 6, 7, 8), (0.25, 0.5, 0.75, 1.0))
    steps = (("cleared", None), ("cleared", None), ("cleared", "select"), ("kept", "select"),
             ("kept", None), ("cleared", None))
    with GLRenderer(layer_cache=layer_cache) as renderer:
        for kept, change in steps:
            if change:
                root.select_next()
            target.use()
            if kept == "cleared":
                GL.glClearColor(0.0, 0.0, 0.0, 1.0)
                GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            GL.glScissor(*host[0])
            GL.glClearColor(*host[1])
            renderer.begin_frame(W, H, cleared=kept == "cleared")
            if backdrop:
                renderer.fill_rect((0, 0, W, H / 2), (0.1, 0.1, 0.2, 1.0))
                renderer.fill_rect((0, H / 2, W, H / 2), (0.2, 0.1, 0.1, 1.0))
            root.draw(renderer)
            renderer.end_frame()
            assert _scissor_and_clear() == host, (kept, change, renderer.stats)
    assert renderer.stats.flushes == 1
