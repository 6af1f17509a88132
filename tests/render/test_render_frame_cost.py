"""What a GL frame costs follows what is on screen and what changed: real GL, pixels
read back, and the renderer's own counts of what it drew, cleared and composited."""

from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL

from guikit import Button, Container, Label
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.gl import Framebuffer, Texture2D
from guikit.gl.calls import gl_calls
from guikit.render.base import Renderer
from guikit.render.damage import cover_rects, damaged_rects, merge_boxes
from guikit.render.gl import GLRenderer
from guikit.render.quads import QUAD_FLOATS
from guikit.render.software import SoftwareRenderer

W, H = 320, 240
BACKDROP = (0.05, 0.06, 0.09, 1.0)
HOST = (1.0, 0.0, 1.0, 1.0)  # a host colour that must never show under an opaque UI


@pytest.fixture
def target(gl_context):
    texture = Texture2D(W, H, "rgba8")
    framebuffer = Framebuffer(texture)
    yield framebuffer
    framebuffer.release()
    texture.release()


def settings_screen(rows: int = 6) -> tuple[Container, list[Button]]:
    screen = Container(position=(80, 40))
    buttons = []
    for row in range(rows):
        screen.pack(Label(f"Option {row}", size=12, position=(0, 26 * row + 4)))
        buttons.append(screen.pack(Button(f"Value {row}", position=(80, 26 * row),
                                          size=(80, 22), text_size=12)))
    return screen, buttons


def step_down(root: Container) -> None:
    """A Down key tap (navigation happens on the press or on the release)."""
    root.handle_event(KeyPressed(Key.DOWN))
    root.handle_event(KeyReleased(Key.DOWN))


def frame(renderer: GLRenderer, target: Framebuffer, *roots, backdrop: bool = True,
          clear: bool = True, host=HOST) -> np.ndarray:
    target.use()
    if clear:
        target.clear(host)
    renderer.begin_frame(W, H, cleared=clear)
    if backdrop:
        renderer.fill_rect((0, 0, W, H), BACKDROP)
    for root in roots:
        root.draw(renderer)
    renderer.end_frame()
    return target.read().astype(int)


def reference(target: Framebuffer, *roots, backdrop: bool = True) -> np.ndarray:
    """The same roots drawn from scratch, every quad, by a renderer of their own."""
    with GLRenderer(layer_cache=False) as fresh:
        for root in roots:
            root._cache_key = None
        shown = frame(fresh, target, *roots, backdrop=backdrop, host=(0, 0, 0, 1))
        for root in roots:
            root._cache_key = None
    return shown


def test_both_renderers_implement_one_interface() -> None:
    for method in ("begin_frame", "end_frame", "flush", "release"):
        assert method in Renderer.__abstractmethods__
    assert issubclass(GLRenderer, Renderer) and issubclass(SoftwareRenderer, Renderer)

    class Incomplete(Renderer):
        size = (1, 1)

    with pytest.raises(TypeError, match="release"):
        Incomplete()  # type: ignore[abstract]
    with SoftwareRenderer() as software:
        software.begin_frame(8, 8)
        software.fill_rect((0, 0, 4, 4), (1, 1, 1, 1))
        software.end_frame()
        assert software.read_pixels()[1, 1, 3] == 255


def test_a_backdrop_alone_is_a_clear_not_a_full_window_blend(gl_context, target) -> None:
    with GLRenderer() as renderer:
        for _ in range(2):
            pixels = frame(renderer, target)
            assert renderer.stats.draw_calls == 0, "no quad is drawn for the backdrop"
            assert renderer.stats.cleared_pixels == W * H
            assert renderer.stats.composited_pixels == 0
            expected = np.round(np.array(BACKDROP) * 255)
            assert np.abs(pixels - expected).max() <= 1


def test_an_unchanged_opaque_screen_composites_only_the_tiles_it_covers(gl_context,
                                                                      target) -> None:
    screen, _ = settings_screen()
    with GLRenderer(layer_cache=True) as renderer:
        frame(renderer, target, screen)
        shown = frame(renderer, target, screen)
        stats = renderer.stats
        assert stats.vertex_rebuilds == 0 and stats.repainted_quads == 0
        assert 0 < stats.composited_pixels <= 0.5 * W * H, "not the whole window"
        assert stats.cleared_pixels == W * H, "the backdrop is a clear"
        assert renderer._slots[0].opaque
    assert not (shown[..., :3] == (255, 0, 255)).all(axis=-1).any(), "no host colour shows"
    assert np.abs(shown - reference(target, screen)).max() <= 1


def test_a_kept_framebuffer_costs_nothing_unchanged_and_the_damage_when_changed(
        gl_context, target) -> None:
    screen, buttons = settings_screen()
    with GLRenderer() as renderer:
        first = frame(renderer, target, screen)
        kept = frame(renderer, target, screen, clear=False)
        assert renderer.stats.kept_flushes == 1
        assert renderer.stats.draw_calls == 0 and renderer.stats.cleared_pixels == 0
        assert renderer.stats.composited_pixels == 0
        assert np.array_equal(first, kept)
        for _ in range(3):
            step_down(screen)
            moved = frame(renderer, target, screen, clear=False)
            stats = renderer.stats
            assert stats.kept_flushes == 1 and stats.vertex_rebuilds == 1
            assert 0 < stats.repainted_quads < stats.quads / 3, "only the two buttons"
            assert stats.composited_pixels == 0 and stats.cleared_pixels == 0
            assert np.abs(moved - reference(target, screen)).max() <= 1
        assert buttons[3].is_selected
        # The host cleared after all: everything is drawn again.
        again = frame(renderer, target, screen)
        assert renderer.stats.kept_flushes == 0
        assert np.abs(again - moved).max() <= 1


def test_a_kept_framebuffer_is_not_trusted_after_a_frame_of_two_flushes(gl_context,
                                                                       target) -> None:
    screen, _ = settings_screen()
    with GLRenderer() as renderer:
        frame(renderer, target, screen)
        target.use()
        renderer.begin_frame(W, H, cleared=False)
        renderer.fill_rect((0, 0, W, H), BACKDROP)
        screen.draw(renderer)
        renderer.flush()
        renderer.fill_rect((0, 0, 20, 20), (1, 0, 0, 1))  # a second layer on top
        renderer.end_frame()
        pixels = frame(renderer, target, screen, clear=False)
        assert renderer.stats.kept_flushes == 0, "the framebuffer held two layers"
        assert tuple(pixels[5, 5, :3]) != (255, 0, 0), "the second layer's square is gone"


def test_a_kept_framebuffer_keeps_an_unchanged_ui_without_a_backdrop(gl_context,
                                                                     target) -> None:
    label = Label("HUD", size=16, color=(1, 1, 1, 1), position=(10, 10))
    with GLRenderer() as renderer:
        first = frame(renderer, target, label, backdrop=False)
        kept = frame(renderer, target, label, backdrop=False, clear=False)
        stats = renderer.stats
        assert stats.kept_flushes == 1 and stats.draw_calls == 0
        assert stats.repainted_quads == 0 and stats.composited_pixels == 0
        # Drawn again, the glyphs' soft edges would have been blended a second time.
        assert np.array_equal(first, kept)
        label.text = "HUE"
        frame(renderer, target, label, backdrop=False, clear=False)
        assert renderer.stats.kept_flushes == 0 and renderer.stats.repainted_quads > 0


def test_auto_draws_a_hud_that_changes_every_frame_directly(gl_context, target) -> None:
    hud = Container()
    labels = [hud.pack(Label("0", size=14, color=(1, 1, 1, 1), position=(10 + 150 * (i % 2),
                                                                         10 + 100 * (i // 2))))
              for i in range(4)]
    with GLRenderer() as renderer:
        for step in range(8):
            for index, label in enumerate(labels):
                label.text = f"Score {step * 1000 + index:06d}"
            shown = frame(renderer, target, hud, backdrop=False, host=(0, 0, 0, 1))
        stats = renderer.stats
        assert stats.direct_flushes == 1 and stats.composited_pixels == 0
        assert stats.repainted_quads == stats.quads
        assert not renderer._slots[0].layer_valid
    assert np.abs(shown[..., :3] - reference(target, hud, backdrop=False)[..., :3]).max() <= 1


def test_auto_keeps_a_large_still_menu_in_its_layer(gl_context, target) -> None:
    menu = Container(position=(4, 4))
    for index in range(120):
        menu.pack(Button(f"B{index}", position=(26 * (index % 12), 19 * (index // 12)),
                         size=(24, 17), text_size=9))
    with GLRenderer() as renderer:
        for _ in range(3):
            frame(renderer, target, menu)
        assert renderer.stats.direct_flushes == 0 and renderer.stats.repainted_quads == 0
        assert renderer.stats.composited_pixels > 0


def test_a_changing_number_uploads_no_glyph_the_atlas_holds(gl_context, target) -> None:
    label = Label("Score 0123456789", size=18, color=(1, 1, 1, 1), position=(10, 10))
    root = Container()
    root.pack(label)
    with GLRenderer() as renderer:
        before = frame(renderer, target, root, backdrop=False)
        packed, rows = len(renderer._atlas), renderer._text.rows_built
        for number in (9876543210, 1111111111, 5050505050):
            label.text = f"Score {number}"
            after = frame(renderer, target, root, backdrop=False)
            assert renderer.stats.texture_uploads == 0, "no glyph is uploaded again"
            assert renderer.stats.recorded == 1, "only the label is recorded again"
        assert len(renderer._atlas) == packed and renderer._text.rows_built == rows
    assert not np.array_equal(before, after)


def test_gl_calls_are_checked_in_debug_mode_only(gl_context) -> None:
    from OpenGL.error import GLError

    with pytest.raises(GLError):
        gl_calls(True).glBindFramebuffer(GL.GL_FRAMEBUFFER, 987654)
    gl_calls(False).glBindFramebuffer(GL.GL_FRAMEBUFFER, 987654)  # no check: no raise
    assert GL.glGetError() != GL.GL_NO_ERROR
    assert GL.glGetError() == GL.GL_NO_ERROR


def test_checked_calls_refuse_what_the_unchecked_ones_cannot_pass(gl_context) -> None:
    # The suite runs with the checks on; unchecked, an untyped call raises ArgumentError
    # at a numpy integer (and would pass a float as a double). The checked call must
    # fail at such a call site too, naming the call, or the suite could never see it.
    import ctypes

    from OpenGL.raw.GL.VERSION import GL_1_0

    checked, unchecked = gl_calls(True), gl_calls(False)
    with pytest.raises(TypeError, match=r"glBindFramebuffer argument 1: int64"):
        checked.glBindFramebuffer(GL.GL_FRAMEBUFFER, np.int64(0))
    with pytest.raises(ctypes.ArgumentError):
        unchecked.glBindFramebuffer(GL.GL_FRAMEBUFFER, np.int64(0))
    with pytest.raises(TypeError, match=r"glViewport argument 2: float"):
        checked.glViewport(0, 0, 64.0, 64)
    checked.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)  # PyOpenGL's constants and ints pass
    value = (ctypes.c_int * 4)()
    checked.glGetIntegerv(GL.GL_VIEWPORT, value)
    assert value[2] > 0
    assert checked.glClearColor is GL_1_0.glClearColor  # typed: PyOpenGL's own


def test_unchecked_frames_leave_no_gl_error(gl_context, target) -> None:
    screen, _ = settings_screen()
    with GLRenderer(debug=False) as renderer:
        assert not renderer.calls.debug
        for step in range(4):
            if step:
                step_down(screen)
            frame(renderer, target, screen, clear=step % 2 == 0)
            frame(renderer, target, screen, backdrop=False)
            assert GL.glGetError() == GL.GL_NO_ERROR


def test_merging_ten_thousand_boxes_is_bounded(monkeypatch) -> None:
    from guikit.render import damage

    kept_sizes: list[int] = []  # how many kept rectangles each box was merged against
    grown_into = damage._grown_into

    def counted(result, *box):
        kept_sizes.append(len(result))
        return grown_into(result, *box)

    monkeypatch.setattr(damage, "_grown_into", counted)
    rng = np.random.default_rng(3)
    corners = rng.uniform(0, 1200, (10_000, 2))
    boxes = np.concatenate([corners, corners + rng.uniform(1, 20, (10_000, 2))], axis=1)
    merged = merge_boxes(boxes, 8)
    assert merged == [(*boxes[:, :2].min(axis=0), *boxes[:, 2:].max(axis=0))]
    assert not kept_sizes, "past the box limit: one bounding box, no pairwise tests"
    some = boxes[:400]
    merged = merge_boxes(some, 8)
    assert 1 <= len(merged) <= 8
    # Each box is merged at most once, against at most the kept rectangles (<= 9).
    assert len(kept_sizes) <= 400 and max(kept_sizes) <= 9, (len(kept_sizes), max(kept_sizes))
    for x0, y0, x1, y1 in some.tolist():
        assert any(m[0] <= x0 and m[1] <= y0 and x1 <= m[2] and y1 <= m[3] for m in merged)


def test_merging_a_few_boxes_by_the_plain_loop_matches_the_numpy_path(monkeypatch) -> None:
    """Up to 64 boxes (a hover's old and new skins and glyphs) skip numpy's containment
    step; the rectangles must be the same either way."""
    from guikit.render import damage

    rng = np.random.default_rng(5)
    cases = []
    for count in (2, 9, 28, 64) * 25:
        corners = rng.integers(0, 600, (count, 2)).astype(np.float64)
        cases.append(np.concatenate([corners, corners + rng.integers(1, 80, (count, 2))],
                                    axis=1))
    plain = [merge_boxes(boxes, 8, slack=4.0) for boxes in cases]
    monkeypatch.setattr(damage, "_FEW_BOXES", 0)
    assert plain == [merge_boxes(boxes, 8, slack=4.0) for boxes in cases]


def test_the_plain_pixel_boxes_and_the_patch_boxes_match_numpys(
        gl_context, target, monkeypatch) -> None:
    """A few changed rows' boxes are worked out in plain Python (`pixel_box_list`, and a
    patched flush's `patch_boxes` up to 64 rows): the same boxes as the numpy path."""
    from guikit.render import damage
    from guikit.render.gl import layer

    rng = np.random.default_rng(11)
    rects = np.concatenate([rng.uniform(-20, 600, (200, 2)), rng.uniform(0, 40, (200, 2))],
                           axis=1).astype(np.float32)
    rects[::7, 2] = 0.0  # empty ones are dropped
    rects[::5, :2] = np.round(rects[::5, :2])  # whole pixels stay where they are
    expected = [tuple(box) for box in damage.pixel_boxes(rects).tolist()]
    assert damage.pixel_box_list(rects.tolist()) == expected
    screen, _ = settings_screen()
    with GLRenderer(layer_cache=True) as renderer:
        frame(renderer, target, screen)
        step_down(screen)
        frame(renderer, target, screen)
        slot = renderer._slots[0]
        boxes = {}
        for few_rows in (64, 0):
            monkeypatch.setattr(layer, "_FEW_ROWS", few_rows)
            slot._patch_boxes = None  # worked out again, the other way
            patched = slot.patch_boxes
            assert patched is not None and len(patched) > 4
            assert isinstance(patched, list) == (few_rows == 64)
            boxes[few_rows] = sorted(tuple(box) for box in np.asarray(patched).tolist())
    assert boxes[64] == boxes[0]


def test_damage_of_many_changed_quads_is_one_bounded_rectangle() -> None:
    old = np.zeros((20_000, QUAD_FLOATS), np.float32)
    old[:, 0] = np.arange(20_000) % 1000
    old[:, 1] = np.arange(20_000) // 1000 * 30
    old[:, 2:4] = 8
    new = old.copy()
    new[:, 12] = 1  # every quad changes colour
    assert damaged_rects(old, new) == [(0.0, 0.0, 1007.0, 578.0)]


def test_cover_rects_follow_a_hud_not_the_window() -> None:
    quads = np.zeros((4, QUAD_FLOATS), np.float32)
    quads[:, :4] = [(10, 10, 100, 16), (1100, 10, 150, 16), (10, 690, 90, 16),
                    (1150, 690, 100, 20)]
    rects = cover_rects(quads, (1280, 720))
    assert sum(r[2] * r[3] for r in rects) < 0.05 * 1280 * 720
    for x, y, w, h in quads[:, :4].tolist():
        assert any(r[0] <= x and r[1] <= y and x + w <= r[0] + r[2] and y + h <= r[1] + r[3]
                   for r in rects)
    assert cover_rects(quads[:0], (1280, 720)) == []


def test_every_path_leaves_the_hosts_gl_state_as_it_was(gl_context, target) -> None:
    other = Framebuffer(Texture2D(16, 16, "rgba8"))
    screen, _ = settings_screen()
    hud = Label("12345", size=14, color=(1, 1, 1, 1), position=(4, 4))

    def state() -> tuple:
        return tuple(int(GL.glGetIntegerv(name)) for name in (
            GL.GL_DRAW_FRAMEBUFFER_BINDING, GL.GL_READ_FRAMEBUFFER_BINDING,
            GL.GL_UNPACK_ALIGNMENT, GL.GL_PACK_ALIGNMENT, GL.GL_DEPTH_FUNC,
            GL.GL_CURRENT_PROGRAM, GL.GL_ACTIVE_TEXTURE, GL.GL_BLEND_SRC_RGB,
            GL.GL_DEPTH_WRITEMASK)) + tuple(bool(GL.glIsEnabled(cap)) for cap in (
                GL.GL_BLEND, GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE))

    try:
        with GLRenderer() as renderer:
            for step in range(6):
                target.use()
                GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, other.id)
                GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 2)
                GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 8)
                GL.glDepthFunc(GL.GL_GREATER)
                GL.glDepthMask(False)
                GL.glEnable(GL.GL_DEPTH_TEST if step % 2 else GL.GL_CULL_FACE)
                before = state()
                renderer.begin_frame(W, H, cleared=step < 3)
                renderer.fill_rect((0, 0, W, H), BACKDROP)
                if step == 4:
                    step_down(screen)
                screen.draw(renderer)
                renderer.flush()
                hud.text = str(step)
                hud.draw(renderer)
                renderer.end_frame()
                assert state() == before, step
                GL.glDisable(GL.GL_DEPTH_TEST)
                GL.glDisable(GL.GL_CULL_FACE)
    finally:
        GL.glDepthMask(True)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        other.release()


_QUERIES = ("glGetIntegerv", "glGetBooleanv", "glGetFloatv", "glIsEnabled")


def count_state_queries(monkeypatch) -> list[str]:
    """Every GL state query made from now on, by name (the calls still reach the driver)."""
    from guikit.gl import calls as gl_calls_module

    made: list[str] = []
    namespaces = [gl_calls(True), gl_calls(False), gl_calls_module.default_calls()]
    for namespace in {id(n): n for n in namespaces}.values():
        for name in _QUERIES:
            real = getattr(namespace, name)

            def counted(*args, _real=real, _name=name):
                made.append(_name)
                return _real(*args)

            monkeypatch.setattr(namespace, name, counted)
    return made


@pytest.mark.parametrize("cleared", [True, False])
def test_a_host_that_sets_its_own_state_gets_flushes_without_state_queries(
        gl_context, target, monkeypatch, cleared) -> None:
    screen, _ = settings_screen()
    hud = Label("Score 0", size=12, position=(4, 4))
    with GLRenderer(preserve_state=False) as renderer:
        for _ in range(2):  # warm: the layer and the atlas pages exist
            frame(renderer, target, screen)
            frame(renderer, target, hud, backdrop=False)
        made = count_state_queries(monkeypatch)
        for step in range(3):
            step_down(screen)
            hud.text = f"Score {step}"
            target.use()
            if cleared:
                target.clear(HOST)
            renderer.begin_frame(W, H, cleared=cleared)
            begin_queries = len(made)
            renderer.fill_rect((0, 0, W, H), BACKDROP)
            screen.draw(renderer)
            renderer.flush()
            hud.draw(renderer)
            renderer.end_frame()
            assert len(made) == begin_queries, f"flushes queried {made[begin_queries:]}"
            assert renderer.stats.flushes == 2 and renderer.stats.draw_calls > 0
            assert GL.glGetError() == GL.GL_NO_ERROR
        assert set(made) <= {"glGetIntegerv"} and len(made) <= 2 * 3, "begin_frame only"
        shown = target.read().astype(int)
    expected = reference(target, screen, hud)
    assert np.abs(shown - expected).max() <= 1


def test_the_state_snapshot_is_taken_when_preserving_state(gl_context, target,
                                                           monkeypatch) -> None:
    screen, _ = settings_screen()
    with GLRenderer() as renderer:
        frame(renderer, target, screen)
        made = count_state_queries(monkeypatch)
        step_down(screen)
        frame(renderer, target, screen)
        assert len(made) > 10, "the host's state is saved around the flush"


@pytest.mark.parametrize("clear", [True, False])
def test_a_caption_change_reuploads_only_that_widgets_rows(gl_context, target, clear) -> None:
    screen, buttons = settings_screen(rows=8)
    with GLRenderer(layer_cache=False) as renderer:
        frame(renderer, target, screen, clear=clear)
        frame(renderer, target, screen, clear=clear)
        slot = renderer._slots[0]
        total = len(slot.data)
        uploaded = slot.buffer.rows_uploaded
        for step in range(3):
            buttons[5].text = f"Value {1 + step}"  # same length, glyphs in the atlas
            shown = frame(renderer, target, screen, clear=clear)
            stats = renderer.stats
            assert stats.vertex_rebuilds == 1 and stats.recorded == 1
            assert slot.patch_boxes is not None, "patched in place, not rebuilt"
            sent = slot.buffer.rows_uploaded - uploaded
            uploaded = slot.buffer.rows_uploaded
            if clear:  # drawn directly from the buffer: only the button's rows were sent
                assert 0 < sent <= len(buttons[5].text) + 2 < total / 4
            else:  # the kept framebuffer repaints the damage from its own small buffer
                assert sent == 0
                assert 0 < stats.repainted_quads < total / 4
        frame(renderer, target, screen, clear=clear)
        assert renderer.stats.vertex_rebuilds == 0
        assert slot.buffer.rows_uploaded == uploaded, "an unchanged frame uploads nothing"
    # (The reference draw re-records everything, so it comes once, at the end.)
    assert np.abs(shown - reference(target, screen)).max() <= 1


def test_a_patched_list_remembers_what_changed_since_a_version() -> None:
    from guikit.render.quads import QuadList, compose_quads

    def part(value: float, rows: int = 2) -> QuadList:
        return QuadList(np.full((rows, QUAD_FLOATS), value, np.float32))

    parts = [part(1.0), part(2.0), part(3.0)]
    composed = compose_quads(parts)
    start = composed.version
    assert composed.rows_changed_since(start) == []
    parts[1] = part(5.0)
    assert compose_quads(parts, composed, [1]) is composed
    parts[2] = part(6.0)
    compose_quads(parts, composed, [2])
    assert composed.rows_changed_since(start) == [(2, 4), (4, 6)]
    assert composed.rows_changed_since(start + 1) == [(4, 6)]
    for _ in range(10):
        compose_quads(parts, composed, [0])
    assert composed.rows_changed_since(start) is None, "forgotten: anything may have changed"
    parts[0] = part(7.0, rows=3)  # a part changed length: a new list
    assert compose_quads(parts, composed, [0]) is not composed


def read_quads(buffer, count: int) -> np.ndarray:
    """The first `count` quads a QuadBuffer holds, read back from GL."""
    import ctypes

    out = np.empty((count, QUAD_FLOATS), np.float32)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer.buffer.id)
    GL.glGetBufferSubData(GL.GL_ARRAY_BUFFER, 0, out.nbytes, out.ctypes.data_as(ctypes.c_void_p))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    return out


@pytest.mark.parametrize("clear", [True, False])
def test_a_damage_repaint_clears_a_one_colour_backdrop_instead_of_drawing_it(
        gl_context, target, clear) -> None:
    screen, buttons = settings_screen()
    with GLRenderer(layer_cache=True) as renderer:
        frame(renderer, target, screen, clear=clear)
        frame(renderer, target, screen, clear=clear)
        step_down(screen)
        shown = frame(renderer, target, screen, clear=clear)
        stats = renderer.stats
        assert stats.vertex_rebuilds == 1 and 0 < stats.repainted_quads < stats.quads / 3
        slot = renderer._slots[0]
        assert slot.opaque and slot.content == 1
        repainted = read_quads(slot.patch_buffer, stats.repainted_quads)
        window_sized = (repainted[:, 2] >= W) & (repainted[:, 3] >= H)
        assert not window_sized.any(), "the backdrop was drawn as a quad"
        assert buttons[1].is_selected
    assert not (shown[..., :3] == (255, 0, 255)).all(axis=-1).any(), "no host colour shows"
    assert np.abs(shown - reference(target, screen)).max() <= 1


def test_the_path_follows_the_frame_times_measured_with_each() -> None:
    from guikit.render.cost import PROBE_EVERY, PROBE_FRAMES, WARMUP_FRAMES, PathChooser

    chooser = PathChooser()
    cost = {True: 0.004, False: 0.001}  # seconds a frame takes with the layer / directly

    def run(frames: int) -> list[bool]:
        paths = []
        for _ in range(frames):
            layered = chooser.choose(direct=1e6, composite=1.0)  # the estimate: the layer
            chooser.measured(layered, cost[layered])
            paths.append(layered)
        return paths

    assert all(run(WARMUP_FRAMES))  # the estimate decides while nothing is measured
    paths = run(PROBE_EVERY)
    assert paths[:PROBE_FRAMES] == [False] * PROBE_FRAMES  # the other path measured...
    assert not any(paths[PROBE_FRAMES:])  # ...and kept: it is four times faster
    cost[True], cost[False] = 0.0005, 0.003  # the host's frame changed: now the layer wins
    paths = run(2 * PROBE_EVERY)
    assert paths[-PROBE_EVERY // 2:] == [True] * (PROBE_EVERY // 2)
    chooser.forget_times()
    assert chooser.times == {} and chooser.choose(direct=1e6, composite=1.0)
    assert not chooser.samples


def test_a_flush_that_starts_changing_every_frame_is_estimated_again() -> None:
    """Times measured while a page sat still say nothing about its frames once a reveal
    changes it every frame: the estimate decides again, with no probe of the slower
    path at once, and the next regular probe measures both paths anew."""
    from guikit.render.cost import PROBE_EVERY, WARMUP_FRAMES, PathChooser

    chooser = PathChooser()
    cost = {True: 0.001, False: 0.004}  # still: the layer is four times faster

    def run(frames: int, changed: bool, direct: float) -> list[bool]:
        paths = []
        for _ in range(frames):
            chooser.observe(changed)
            layered = chooser.choose(direct=direct, composite=1e5)
            chooser.measured(layered, cost[layered])
            paths.append(layered)
        return paths

    run(WARMUP_FRAMES + PROBE_EVERY // 2, False, direct=1e6)
    assert chooser.layered and set(chooser.times) == {True, False}
    # A reveal: each frame's repaint costs as much as drawing everything, so the estimate
    # prefers drawing directly, which the old times (the layer four times faster) did not.
    cost[True], cost[False] = 0.004, 0.001
    chooser.measured_repaint(2e5)
    paths = run(PROBE_EVERY - 10, True, direct=5e4)
    # The rate passes CHANGING on the fifth changed frame.
    assert chooser.changing and not any(paths[5:]), "the estimate, not the old times"
    assert set(chooser.times) == {False}, "the old times were forgotten, nothing probed"
    paths = run(20, True, direct=5e4)
    assert True in paths and set(chooser.times) == {True, False}, "the regular probe"
    assert not chooser.layered


def test_a_label_text_change_lays_out_and_builds_only_that_text_once(gl_context, target,
                                                                     monkeypatch) -> None:
    """The Python side of a changing score: one new layout, one new set of quads, one
    widget re-recorded, its rows patched in place; the quads placed and coloured from
    the shared template (whose colour columns stay 0, so one addition does both)."""
    from guikit.render.quads import A, R, X, Y

    screen, _ = settings_screen(rows=6)
    score = screen.pack(Label("Score 0000000", size=12, position=(0, 164)))
    color = (1.0, 0.5, 0.25, 0.5)
    score.color = color
    with GLRenderer(layer_cache=False) as renderer:
        frame(renderer, target, screen)
        frame(renderer, target, screen)
        font = renderer.theme.style_for(score).font
        # The font's caches are shared and bounded (full after a long test run): count
        # the layouts made, not the entries kept.
        laid_out: list[str] = []
        import guikit.text.font as font_module

        line = font_module.layout_line  # what Font.layout (and block) lay one line out with

        def counted_line(text, *args, **kwargs):
            laid_out.append(text)
            return line(text, *args, **kwargs)

        monkeypatch.setattr(font_module, "layout_line", counted_line)
        templates = renderer._text.cached_texts
        for step in range(1, 4):
            score.text = f"Score {step * 7919:07d}"
            frame(renderer, target, screen)
            stats = renderer.stats
            assert stats.recorded == 1 and stats.vertex_rebuilds == 1
            assert renderer._slots[0].patch_boxes is not None, "patched, not rebuilt"
            assert laid_out == [score.text], "laid out once"
            laid_out.clear()
            assert renderer._text.cached_texts == templates + step, "quads built once"
        template = renderer._text.template(score.text, font, 12)
        assert not template[:, R:A + 1].any()
        rows = screen._drawing.quads[-len(template):]  # the score is the last child
    np.testing.assert_allclose(rows[:, X], template[:, X] + score.position[0])
    np.testing.assert_allclose(rows[:, Y], template[:, Y] + score.position[1])
    premultiplied = (color[0] * color[3], color[1] * color[3], color[2] * color[3], color[3])
    np.testing.assert_allclose(rows[:, R:A + 1], np.tile(premultiplied, (len(rows), 1)))


def test_an_unchanged_copied_layer_saves_only_what_clears_and_blits_obey(
        gl_context, target, monkeypatch) -> None:
    """A still, opaque screen over a frame the host cleared is clears and copies of its
    layer: only the clear/blit state is saved (not the full snapshot), and all of the
    host's state is as it was afterwards, scissor box and clear colour included."""
    other = Framebuffer(Texture2D(16, 16, "rgba8"))
    screen, _ = settings_screen()

    def state() -> tuple:
        ints = tuple(int(GL.glGetIntegerv(name)) for name in (
            GL.GL_DRAW_FRAMEBUFFER_BINDING, GL.GL_READ_FRAMEBUFFER_BINDING,
            GL.GL_CURRENT_PROGRAM, GL.GL_BLEND_SRC_RGB))
        return ints + tuple(int(v) for v in GL.glGetIntegerv(GL.GL_SCISSOR_BOX)) + tuple(
            round(float(v), 3) for v in GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)) + tuple(
            bool(GL.glIsEnabled(cap)) for cap in (GL.GL_SCISSOR_TEST, GL.GL_BLEND))

    try:
        with GLRenderer(layer_cache=True) as renderer:
            frame(renderer, target, screen)
            frame(renderer, target, screen)
            made = count_state_queries(monkeypatch)
            target.clear(HOST)
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, other.id)
            GL.glClearColor(0.25, 0.5, 0.75, 1.0)
            GL.glScissor(3, 5, 7, 9)
            GL.glEnable(GL.GL_SCISSOR_TEST)
            before = state()
            renderer.begin_frame(W, H)
            renderer.fill_rect((0, 0, W, H), BACKDROP)
            screen.draw(renderer)
            renderer.end_frame()
            queries = len(made)
            after = state()
            GL.glDisable(GL.GL_SCISSOR_TEST)
            stats = renderer.stats
            assert stats.composited_pixels > 0 and stats.repainted_quads == 0
            assert after == before
            assert 0 < queries <= 8, f"the full snapshot makes more than 10: {made}"
            shown = target.read().astype(int)
    finally:
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        other.release()
    assert np.abs(shown - reference(target, screen)).max() <= 1


def test_a_kept_fill_is_drawn_in_the_colour_and_place_asked_for(gl_context, target) -> None:
    """fill_rect keeps its quads by rectangle and colour: the same rectangle in another
    colour, or the same colour elsewhere, is its own fill, and a kept one drawn again
    inside a recording that is patched in place draws as before."""
    red, blue = (1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)
    with GLRenderer() as renderer:
        for step, (x, colour) in enumerate(((10, red), (10, blue), (50, red))):
            target.clear((0.0, 0.0, 0.0, 1.0))
            renderer.begin_frame(W, H)
            renderer.begin_recording()
            renderer.fill_rect((x, 10, 20, 20), colour)
            recorded = renderer.end_recording()
            renderer.replay(renderer.compose([recorded]))
            renderer.end_frame()
            pixels = target.read()
            inside = pixels[20, x + 10, :3].astype(int)
            assert np.abs(inside - np.array(colour[:3]) * 255).max() <= 1, (step, inside)
            other = 60 - x
            assert pixels[20, other + 10, :3].max() == 0, "nothing drawn elsewhere"
