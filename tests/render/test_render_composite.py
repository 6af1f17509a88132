"""How a cached layer goes on a cleared host: only where the UI is, repainted only where it
changed, in an order llvmpipe does not make wait. Real GL, pixels read back; the GL calls
are recorded on their way to the driver where their order is what is tested."""

from __future__ import annotations

from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from OpenGL import GL

from guikit import Button, Container, Label
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.gl import Framebuffer, Texture2D
from guikit.render.damage import covering, grown_cover
from guikit.render.gl import GLRenderer
from guikit.render.quads import QUAD_FLOATS

W, H = 320, 240
BACKDROP = (0.05, 0.06, 0.09, 1.0)


class Host:
    """The host's framebuffer and its colour texture (a 3D host draws its picture there)."""

    def __init__(self) -> None:
        self.texture = Texture2D(W, H, "rgba8")
        self.framebuffer = Framebuffer(self.texture)

    def use(self) -> None:
        self.framebuffer.use()

    def read(self) -> np.ndarray:
        return self.framebuffer.read()


@pytest.fixture
def target(gl_context):
    host = Host()
    yield host
    host.framebuffer.release()
    host.texture.release()


def host_picture() -> np.ndarray:
    """What a 3D host drew before the UI: every pixel different (GL row order)."""
    ys, xs = np.mgrid[0:H, 0:W]
    picture = np.stack([xs * 255 // W, ys * 255 // H, (xs + ys) % 256, np.full_like(xs, 255)],
                       axis=-1)
    return picture.astype(np.uint8)


def screen() -> tuple[Container, list[Button]]:
    root = Container(position=(60, 30))
    buttons = []
    for row in range(6):
        root.pack(Label(f"Option {row}", size=12, position=(0, 26 * row + 4)))
        buttons.append(root.pack(Button(f"Value {row}", position=(90, 26 * row),
                                        size=(80, 22), text_size=12)))
    return root, buttons


def step_down(root: Container) -> None:
    root.handle_event(KeyPressed(Key.DOWN))
    root.handle_event(KeyReleased(Key.DOWN))


def frame(renderer: GLRenderer, target: Host, root: Container, *,
          backdrop: bool) -> np.ndarray:
    """One frame over a host that drew `host_picture` (or cleared, under a backdrop)."""
    target.use()
    if backdrop:
        target.framebuffer.clear((1.0, 0.0, 1.0, 1.0))
    else:
        target.texture.write(host_picture())
    renderer.begin_frame(W, H)
    if backdrop:
        renderer.fill_rect((0, 0, W, H), BACKDROP)
    root.draw(renderer)
    renderer.end_frame()
    return target.read().astype(int)


class Recorder:
    """The renderer's GL calls, recorded in order and passed on to the driver."""

    def __init__(self, renderer: GLRenderer) -> None:
        self.log: list[tuple[str, tuple[Any, ...]]] = []
        real = renderer.calls
        self.namespace = SimpleNamespace(**{
            name: self._wrap(name, value) if callable(value) else value
            for name, value in vars(real).items()})
        holders = [renderer, renderer.painter, renderer.compositor]
        for slot in renderer._slots:
            holders += [slot.buffer, slot.patch_buffer]
        for holder in holders:
            holder.calls = self.namespace

    def _wrap(self, name: str, function: Callable[..., Any]) -> Callable[..., Any]:
        def call(*args: Any) -> Any:
            self.log.append((name, args))
            return function(*args)
        return call


# -- the cover --------------------------------------------------------------------------------


def test_the_cover_is_shrunk_to_the_quads_inside_its_tiles() -> None:
    rng = np.random.default_rng(7)
    quads = np.zeros((200, QUAD_FLOATS), np.float32)
    # Four clusters (a HUD's corners and a menu), one of them past the window's edge.
    for index, (x, y) in enumerate([(-20, -10), (1100, 20), (500, 300), (1150, 650)]):
        rows = slice(50 * index, 50 * index + 50)
        quads[rows, 0] = rng.uniform(x, x + 150, 50)
        quads[rows, 1] = rng.uniform(y, y + 90, 50)
        quads[rows, 2:4] = rng.uniform(2, 30, (50, 2))
    tiles, tight = covering(quads, (1280, 720))
    assert len(tiles) == len(tight) > 1
    for (tx, ty, tw, th), (x, y, w, h) in zip(tiles, tight, strict=True):
        assert tx <= x and ty <= y and x + w <= tx + tw and y + h <= ty + th
    assert sum(w * h for *_, w, h in tight) < sum(w * h for *_, w, h in tiles)
    mask = np.zeros((720, 1280), bool)
    for x, y, w, h in tight:
        assert not mask[y:y + h, x:x + w].any(), "rectangles do not overlap"
        mask[y:y + h, x:x + w] = True
    for x, y, w, h in quads[:, :4].tolist():
        x0, y0 = max(0, int(np.floor(x))), max(0, int(np.floor(y)))
        x1, y1 = min(1280, int(np.ceil(x + w))), min(720, int(np.ceil(y + h)))
        if x1 > x0 and y1 > y0:  # (some lie wholly outside the window)
            assert mask[y0:y1, x0:x1].all(), "every quad's pixels are covered"
    # Tight: each rectangle's four edges touch a quad.
    boxes = np.stack([np.floor(quads[:, 0]), np.floor(quads[:, 1]),
                      np.ceil(quads[:, 0] + quads[:, 2]), np.ceil(quads[:, 1] + quads[:, 3])], 1)
    for x, y, w, h in tight:
        inside = ((boxes[:, 0] < x + w) & (boxes[:, 2] > x)
                  & (boxes[:, 1] < y + h) & (boxes[:, 3] > y))
        part = boxes[inside]
        assert max(x, part[:, 0].min()) == x and min(x + w, part[:, 2].max()) == x + w
        assert max(y, part[:, 1].min()) == y and min(y + h, part[:, 3].max()) == y + h


def test_a_kept_cover_grows_inside_its_tiles_and_gives_up_outside_them() -> None:
    tiles = [(0, 0, 64, 32), (128, 0, 32, 64)]
    tight = [(10, 4, 40, 20), (130, 10, 20, 40)]
    assert grown_cover(tiles, tight, []) == tight
    assert grown_cover(tiles, tight, [(5, 2, 10, 10.5)]) == [(5, 2, 45, 22), tight[1]]
    assert grown_cover(tiles, tight, [(129, 0, 4, 4), (20, 8, 4, 4)]) == [
        tight[0], (129, 0, 21, 50)]
    assert grown_cover(tiles, tight, [(60, 0, 10, 10)]) is None, "across two tiles"
    assert grown_cover(tiles, tight, [(0, 40, 10, 10)]) is None, "outside every tile"


@pytest.mark.parametrize("backdrop", [True, False], ids=["opaque-copy", "see-through-blend"])
def test_a_tight_cover_composites_exactly_what_a_whole_window_composite_does(
        gl_context, target, backdrop) -> None:
    root, _ = screen()
    shown = {}
    for whole in (False, True):
        with GLRenderer(layer_cache=True) as renderer:
            frame(renderer, target, root, backdrop=backdrop)
            slot = renderer._slots[0]
            assert slot.cover() and sum(w * h for *_, w, h in slot.cover()) < 0.4 * W * H
            if whole:  # the same layer put on the host whole
                slot._cover = ([(0, 0, W, H)], [(0, 0, W, H)])
            shown[whole] = frame(renderer, target, root, backdrop=backdrop)
            stats = renderer.stats
            assert stats.vertex_rebuilds == 0 and stats.repainted_quads == 0
            assert (stats.composited_pixels == W * H) == whole
        root._cache_key = None
    assert np.array_equal(shown[False], shown[True])
    with GLRenderer(layer_cache=False) as direct:
        expected = frame(direct, target, root, backdrop=backdrop)
    assert np.abs(shown[False] - expected).max() <= 2


# -- repainting the damage --------------------------------------------------------------------


@pytest.mark.parametrize("backdrop", [True, False], ids=["opaque", "see-through"])
def test_repainting_the_damage_leaves_every_other_pixel_of_the_layer_as_it_was(
        gl_context, target, backdrop) -> None:
    root, buttons = screen()
    with GLRenderer(layer_cache=True) as renderer:
        frame(renderer, target, root, backdrop=backdrop)
        slot = renderer._slots[0]
        painted: list[list[tuple[float, float, float, float]]] = []
        drawer = renderer._drawer
        paint = drawer._paint_rects

        def recorded(slot_, framebuffer, rects, **kwargs):
            painted.append(list(rects))
            return paint(slot_, framebuffer, rects, **kwargs)

        drawer._paint_rects = recorded
        for _ in range(3):
            before = slot.own_layer.framebuffer.read().astype(int)
            step_down(root)
            shown = frame(renderer, target, root, backdrop=backdrop)
            after = slot.own_layer.framebuffer.read().astype(int)
            assert renderer.stats.repainted_quads < renderer.stats.quads / 3
            outside = np.ones((H, W), bool)
            for x, y, w, h in painted[-1]:
                outside[int(y):int(y + h), int(x):int(x + w)] = False
            assert outside.mean() > 0.8
            assert np.array_equal(before[outside], after[outside])
            assert not np.array_equal(before[~outside], after[~outside])
        assert buttons[3].is_selected
    root._cache_key = None
    with GLRenderer(layer_cache=False) as direct:
        expected = frame(direct, target, root, backdrop=backdrop)
    assert np.abs(shown - expected).max() <= 2


def test_the_backdrop_is_cleared_on_the_host_before_the_layer_is_repainted(
        gl_context, target) -> None:
    root, _ = screen()
    with GLRenderer(layer_cache=True) as renderer:
        frame(renderer, target, root, backdrop=True)
        frame(renderer, target, root, backdrop=True)
        slot = renderer._slots[0]
        assert slot.cover() and sum(w * h for *_, w, h in slot.cover()) < 0.5 * W * H
        recorder = Recorder(renderer)
        step_down(root)
        shown = frame(renderer, target, root, backdrop=True)
        assert 0 < renderer.stats.repainted_quads < renderer.stats.quads / 3
        layer_framebuffer = slot.own_layer.framebuffer.id
        bound, order = None, []
        for name, args in recorder.log:
            if name == "glBindFramebuffer" and args[0] in (GL.GL_DRAW_FRAMEBUFFER,
                                                           GL.GL_FRAMEBUFFER):
                bound = "layer" if args[1] == layer_framebuffer else "host"
            elif name in ("glClear", "glDrawArraysInstanced",
                          "glDrawArraysInstancedBaseInstance", "glBlitFramebuffer"):
                order.append((name, bound))
        assert ("glClear", "host") in order
        first_on_layer = next(i for i, (_, where) in enumerate(order) if where == "layer")
        assert all(where != "host" or name != "glClear"
                   for name, where in order[first_on_layer:]), order
        assert order[-1] == ("glBlitFramebuffer", "host")
    root._cache_key = None
    with GLRenderer(layer_cache=False) as direct:
        expected = frame(direct, target, root, backdrop=True)
    assert np.abs(shown - expected).max() <= 2


# -- the copy a blend samples -----------------------------------------------------------------


def test_a_see_through_layer_is_blended_from_a_copy_that_is_never_drawn_into(
        gl_context, target) -> None:
    """On llvmpipe a draw sampling a texture it once rendered into waits for the host's
    clear; the copy is only ever the target of copies, and shows the same pixels."""
    root, buttons = screen()
    shown: dict[bool, list[np.ndarray]] = {}
    for sample_copy in (True, False):
        with GLRenderer(layer_cache=True) as renderer:
            renderer.sample_copy = sample_copy
            frames = [frame(renderer, target, root, backdrop=False)]
            slot = renderer._slots[0]
            recorder = Recorder(renderer)
            for change in range(4):
                if change == 1:
                    buttons[2].text = "Other 2"  # the same length: patched in place
                elif change == 2:
                    step_down(root)
                frames.append(frame(renderer, target, root, backdrop=False))
                assert renderer.stats.direct_flushes == 0
            assert slot.layer_valid
            if sample_copy:
                check_never_drawn_into(recorder.log, slot)
            shown[sample_copy] = frames
            root._cache_key = None
            for button in buttons:
                button._cache_key = None
        buttons[2].text = "Value 2"
        root.handle_event(KeyPressed(Key.UP))
        root.handle_event(KeyReleased(Key.UP))
    for copied, sampled in zip(shown[True], shown[False], strict=True):
        assert np.array_equal(copied, sampled)
    first, unchanged, renamed, moved, still = shown[True]
    assert np.array_equal(first, unchanged) and np.array_equal(moved, still)
    assert not np.array_equal(unchanged, renamed) and not np.array_equal(renamed, moved)


def check_never_drawn_into(log: list[tuple[str, tuple[Any, ...]]], slot: Any) -> None:
    copy, layer = slot.sampled, slot.own_layer
    assert copy is not None, "the blends sampled a copy"
    bound, copies = None, 0
    for name, args in log:
        if name == "glBindFramebuffer" and args[0] in (GL.GL_DRAW_FRAMEBUFFER,
                                                       GL.GL_FRAMEBUFFER):
            bound = args[1]
        elif name == "glBindTexture":
            assert args[1] != layer.texture.id, "the layer itself is never sampled"
        elif bound == copy.framebuffer.id:
            assert name in ("glBlitFramebuffer", "glBindFramebuffer"), name
            copies += name == "glBlitFramebuffer"
    assert copies >= 2, "the repainted rectangles were copied over"


def test_one_blended_draw_of_many_rectangles_draws_each_pixel_once(gl_context, target) -> None:
    """More rectangles than one draw takes (`BLEND_RECTS`), edge to edge: each pixel inside
    is blended exactly once, as by one rectangle around them all, and none outside."""
    from guikit.render.gl.compositor import BLEND_RECTS

    with GLRenderer() as renderer:
        layer = Texture2D(W, H, "rgba8", filter="nearest")
        rng = np.random.default_rng(3)
        alpha = rng.integers(0, 256, (H, W, 1))
        colour = (rng.integers(0, 256, (H, W, 3)) * alpha // 255)  # premultiplied
        layer.write(np.concatenate([colour, alpha], axis=-1).astype(np.uint8))
        strips = [(20 + 13 * i, 30, 13, 150) for i in range(BLEND_RECTS + 4)]
        around = [(20, 30, 13 * len(strips), 150)]
        shown = []
        for rects in (strips, around):
            target.use()
            target.texture.write(host_picture())
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA)
            renderer.compositor.blend(layer.id, target.framebuffer.id, rects, (W, H), 0)
            GL.glDisable(GL.GL_BLEND)
            shown.append(target.read().astype(int))
        layer.release()
    assert np.array_equal(shown[0], shown[1])
    untouched = np.flipud(host_picture()).astype(int)  # read() is top row first
    inside = np.zeros((H, W), bool)
    inside[30:180, 20:20 + 13 * len(strips)] = True
    assert np.array_equal(shown[0][~inside], untouched[~inside])
    assert (shown[0][inside] != untouched[inside]).any(axis=-1).mean() > 0.9
