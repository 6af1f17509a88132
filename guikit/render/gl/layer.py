"""One flush of UI quads on screen: drawn directly, or kept in a layer and composited.

Each flush of a frame has a `FlushSlot` that remembers what it showed last
frame. A frame's quads are compared with them (`guikit.render.damage`), and
the slot takes the cheapest way to put the new ones on screen
(`guikit.render.cost`):

* direct: every quad drawn onto the host's framebuffer (a HUD whose text
  changes every frame, a few labels over a 3D view);
* layered: the quads kept in a layer texture, repainted only where they
  changed, and the layer put on screen over only the tiles the UI covers:
  copied (glBlitFramebuffer) when the UI is opaque, blended otherwise;
* kept: the host said it did not clear (`begin_frame(cleared=False)`) and the
  UI covers the window, so the framebuffer still shows last frame's UI: an
  unchanged frame draws nothing, a changed one repaints only the damage there.

A backdrop -- leading opaque solid fills that cover the viewport, one
rectangle or full-width bands -- is never blended: `guikit.render.gl.compositor`
puts it on screen as clears.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from OpenGL import GL

from guikit.gl.state import current_draw_framebuffer
from guikit.render.base import Rect
from guikit.render.cost import (
    PathChooser,
    composite_cost,
    direct_cost,
    quad_area,
    repaint_cost,
)
from guikit.render.damage import (
    Box,
    area,
    covering,
    damaged_rects,
    grown_cover,
    pixel_box_list,
    pixel_boxes,
    quads_touching,
    rects_of,
)
from guikit.render.gl.compositor import Band, ClearAndBlitState, Layer, scissored
from guikit.render.gl.painter import QuadBuffer
from guikit.render.quads import (
    PAGE,
    QUAD_FLOATS,
    U0,
    U1,
    V0,
    V1,
    A,
    B,
    G,
    H,
    R,
    W,
    X,
    Y,
    offset_quads,
)

if TYPE_CHECKING:
    from guikit.render.gl.renderer import GLRenderer

# Damage over more than this share of the viewport repaints the whole layer.
REPAINT_ALL_SHARE = 0.5
# An opaque layer whose UI covers this share of the viewport is copied whole.
WHOLE_COPY_SHARE = 0.5
# More rewritten row ranges than this in one flush are rebuilt, not patched.
_PATCH_RANGES = 4
# Up to this many patched rows' damage boxes are worked out in plain Python (numpy's calls
# cost more than the work for a widget or two).
_FEW_ROWS = 64
# Only the first quads can make a backdrop: a long list of quads is not scanned.
_BACKDROP_SCAN = 64

def backdrop_bands(data: np.ndarray, size: tuple[int, int], white_uv: tuple[float, float]
                   ) -> tuple[list[Band], int]:
    """The leading opaque solid fills that cover the viewport, as bands of whole rows:
    one backdrop rectangle, or full-width bands stacked top to bottom (a gradient).

    Returns:
        The bands and how many leading quads they came from; ([], 0) when the quads
        do not start with such a cover.
    """
    width, height = size
    u, v = white_uv
    covered = 0.0
    bands: list[Band] = []
    if not len(data) or data[0, X] > 0 or data[0, A] < 1.0:
        return [], 0  # the common case, a UI without a backdrop, decided at once
    for count in range(1, min(len(data), _BACKDROP_SCAN) + 1):
        quad = data[count - 1].tolist()
        solid = (quad[A] >= 1.0 and quad[U0] == u and quad[V0] == v
                 and quad[U1] == u and quad[V1] == v)
        full_width = quad[X] <= 0 and quad[X] + quad[W] >= width
        if not (solid and full_width) or quad[Y] > covered:
            return [], 0
        # A pixel row belongs to a quad when its centre lies inside (GL's rule).
        top = min(height, max(0, math.ceil(quad[Y] - 0.5)))
        bottom = min(height, max(0, math.ceil(quad[Y] + quad[H] - 0.5)))
        if bottom > top:
            bands.append((top, bottom, (quad[R], quad[G], quad[B], quad[A])))
        covered = max(covered, quad[Y] + quad[H])
        if covered >= height:
            return bands, count
    return [], 0


def same_items(old: Sequence[Any], new: Sequence[Any]) -> bool:
    """Whether a flush queues exactly what it queued last frame (lists by identity and
    version, arrays by value)."""
    if len(old) != len(new):
        return False
    for a, b in zip(old, new, strict=True):
        if isinstance(b, tuple):
            if not isinstance(a, tuple) or a[0] is not b[0] or a[1:] != b[1:]:
                return False
        elif isinstance(a, tuple) or not (a is b or same_array(a, b)):
            return False
    return True


def same_array(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two quad arrays hold the same values: their bytes compared, not
    `np.array_equal` (a backdrop's fill is a new one-row array every frame, and numpy's
    comparison set-up cost 5 us of each changed frame, twice)."""
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def cull(data: np.ndarray, dx: float, dy: float, size: tuple[int, int]) -> np.ndarray:
    """The quads that will be inside the viewport once moved by (dx, dy); the rest of a
    long scrolled list costs nothing."""
    width, height = size
    x, y = data[:, X], data[:, Y]
    visible = ((x < width - dx) & (y < height - dy)
               & (x + data[:, W] > -dx) & (y + data[:, H] > -dy))
    return data if visible.all() else data[visible]


class FlushSlot:
    """What one flush of the frame showed last time, and how it is put on screen.

    Args:
        calls: the GL entry points.
        base_instance: whether draws may start at any instance (GL 4.2).
    """

    def __init__(self, calls: Any, base_instance: bool) -> None:
        self.buffer = QuadBuffer(calls, base_instance)
        # Damage repaints draw from their own buffer, so `buffer` keeps every quad and a
        # change re-uploads only the rows it rewrote.
        self.patch_buffer = QuadBuffer(calls, base_instance)
        self.items: list[Any] = []
        # Per item: (first row in data, rows) when all its quads are in data, else None.
        self.spans: list[tuple[int, int] | None] = []
        # The rows a build patched in place, as (their old values, first row, row past the
        # last) (None: it did not patch: diff old and new data), and `patch_boxes` once
        # worked out from them (only a damage repaint needs them: a direct draw does not).
        self._patched: list[tuple[np.ndarray, int, int]] | None = None
        self._patch_boxes: np.ndarray | list[Box] | None = None
        # Rows of data the buffer does not hold yet (the buffer holds the rest).
        self.stale_rows: list[tuple[int, int]] = []
        self.data: np.ndarray | None = None
        self.size = (0, 0)
        self.bands: list[Band] = []
        self.content = 0
        self.direct = 0.0
        self.chooser = PathChooser()
        # (frame number, perf_counter, layered, same path as the frame before) of the last
        # timed draw.
        self.timed: tuple[int, float, bool, bool] | None = None
        self.layer: Layer | None = None
        self.layer_valid = False
        # The layer's read-only copy a blend samples (`GLRenderer.sample_copy`), and the
        # rectangles of the layer repainted since it was last brought up to date (None:
        # all of it).
        self.sampled: Layer | None = None
        self.unsynced: list[Rect] | None = None
        self.buffer_holds_data = False
        # The framebuffer this slot's image was last put on (-1: none or unknown).
        self.shown_on = -1
        # (tiles, tight) of `covering`: what a composite touches is `tight`.
        self._cover: tuple[list[Rect], list[Rect]] | None = None
        self._previous_cover: tuple[list[Rect], list[Rect]] | None = None
        # (cover rectangles, copy, cost) and (cover rectangles, pixels) last worked out.
        self._estimate: tuple[list[Rect], bool, float] | None = None
        self._cover_pixels: tuple[list[Rect], int] | None = None
        self._area = 0.0

    @property
    def quads(self) -> np.ndarray:
        """`data` once the slot is built (every draw runs after `show` built it)."""
        data = self.data
        if data is None:
            raise RuntimeError("this flush slot has no quads yet: show() builds them")
        return data

    @property
    def own_layer(self) -> Layer:
        """`layer` once `ensure_layer` made it (the layered path runs after it)."""
        layer = self.layer
        if layer is None:
            raise RuntimeError("this flush slot has no layer yet: ensure_layer() makes it")
        return layer

    @property
    def patch_boxes(self) -> np.ndarray | list[Box] | None:
        """Whole-pixel (x0, y0, x1, y1) boxes of the quads the last build patched in place,
        old and new (a list when they are few); None when it did not patch (it rebuilt,
        or nothing changed)."""
        patched = self._patched
        if patched is None:
            return None
        if self._patch_boxes is None:
            data = self.quads
            if sum(len(held) for held, _, _ in patched) <= _FEW_ROWS:
                # A widget or two (a hover: 15 rows) in plain Python: numpy's calls cost
                # more than the work.
                rects = []
                for held, start, stop in patched:
                    for was, now in zip(held.tolist(), data[start:stop].tolist(), strict=True):
                        if was != now:
                            rects += [was[:4], now[:4]]
                self._patch_boxes = pixel_box_list(rects)
            else:
                held = np.concatenate([rows for rows, _, _ in patched])
                fresh = np.concatenate([data[start:stop] for _, start, stop in patched])
                differ = (held != fresh).any(axis=1)
                self._patch_boxes = pixel_boxes(np.concatenate([held[differ, :4],
                                                                fresh[differ, :4]]))
        return self._patch_boxes

    @property
    def opaque(self) -> bool:
        """Whether the quads start with a backdrop that covers the viewport."""
        return bool(self.bands)

    # -- building -----------------------------------------------------------------------

    def build(self, items: list[Any], size: tuple[int, int]) -> np.ndarray | None:
        """The flush's quads, or None when they are what the slot already shows."""
        self._patched = self._patch_boxes = None
        if self.data is not None and self.size == size:
            if same_items(self.items, items):
                return None
            patched = self._patch(items)
            if patched is not None:
                return self.data if patched else None
        arrays = []
        spans: list[tuple[int, int] | None] = []
        row = 0
        for item in items:
            if isinstance(item, tuple):
                drawing, _, dx, dy = item
                visible = cull(drawing.quads, dx, dy, size)
                arrays.append(offset_quads(visible, dx, dy))
                spans.append((row, len(visible)) if len(visible) == len(drawing) else None)
            else:
                arrays.append(cull(item, 0.0, 0.0, size))
                spans.append(None)
            row += len(arrays[-1])
        self.spans = spans
        self.stale_rows = []
        if len(arrays) > 1:
            data = np.concatenate(arrays)
        else:
            # A copy: the slot keeps it to diff against, and a container updates its
            # own list in place when the selection moves.
            data = np.array(arrays[0], dtype=np.float32, copy=True)
        self.items = items
        return data

    def show(self, data: np.ndarray, size: tuple[int, int],
             white_uv: tuple[float, float]) -> None:
        """Take `data` as what the slot shows from now on (the same array, patched in
        place by `build`, keeps what the buffer holds but the patched rows)."""
        if data is not self.data:
            self.buffer_holds_data = False
        if size != self.size:
            self.chooser.forget_times()
        self.data = data
        self.size = size
        content_before = self.content
        self.bands, self.content = backdrop_bands(data, size, white_uv)
        content = data[self.content:]
        self._area = quad_area(content)
        self.direct = direct_cost(content, self._area)
        self._previous_cover = self._cover if content_before == self.content else None
        self._cover = None

    def _patch(self, items: list[Any]) -> bool | None:
        """Rewrite in place the rows of `data` that changed, when the only changes are
        lists that were rewritten in place (a selection moved, a caption kept its length).

        Returns:
            True when rows changed (`patch_boxes` gives their old and new boxes), False
            when the items show exactly what the slot does, None when the items changed
            in another way (the caller builds `data` again).
        """
        old_items = self.items
        if len(old_items) != len(items):
            return None
        updates: list[tuple[int, int, int, Any, float, float]] = []
        for old, new, span in zip(old_items, items, self.spans, strict=True):
            if not isinstance(new, tuple):
                if isinstance(old, tuple) or not (old is new or same_array(old, new)):
                    return None
                continue
            if not isinstance(old, tuple) or old[0] is not new[0] or old[2:] != new[2:]:
                return None
            if old[1] == new[1]:
                continue
            drawing = new[0]
            rows = drawing.rows_changed_since(old[1])
            if rows is None or span is None or span[1] != len(drawing):
                return None
            updates.extend((span[0], a, b, drawing, new[2], new[3]) for a, b in rows)
        if len(updates) > _PATCH_RANGES:
            return None  # many small changes (a HUD): one rebuild costs less
        data = self.data
        if data is None:
            return None  # nothing built yet to patch
        patched = []
        for first, a, b, drawing, dx, dy in updates:
            fresh = offset_quads(drawing.quads[a:b], dx, dy)
            held = data[first + a:first + b]
            # Bytes compared (a few numpy calls fewer than the values); the old rows are
            # kept for `patch_boxes`.
            if held.tobytes() != fresh.tobytes():
                patched.append((held.copy(), first + a, first + b))
                held[:] = fresh
                self.stale_rows.append((first + a, first + b))
        self.items = items
        if not patched:
            return False
        self._patched = patched
        return True

    def upload(self) -> None:
        """Make the buffer hold `data`: all of it, or only the rows patched since (one
        span of rows when they are many: each upload is a call)."""
        stale = self.stale_rows
        if not self.buffer_holds_data:
            self.buffer.upload(self.quads)
            self.buffer_holds_data = True
        elif len(stale) > 2:
            self.buffer.upload_rows(self.quads, min(a for a, _ in stale),
                                    max(b for _, b in stale))
        else:
            for start, stop in stale:
                self.buffer.upload_rows(self.quads, start, stop)
        self.stale_rows = []

    def keep_cover(self, damage: list[Rect]) -> None:
        """Keep the last cover, grown where needed, when everything that changed lies
        inside its tiles (a selection moved): the cover is not worked out again."""
        previous = self._previous_cover
        if previous is not None:
            tight = grown_cover(previous[0], previous[1], damage)
            if tight is not None:
                self._cover = (previous[0], tight)

    def cover(self) -> list[Rect]:
        """Rectangles holding every non-backdrop quad: what a composite has to touch."""
        if self._cover is None:
            self._cover = covering(self.quads[self.content:], self.size)
        return self._cover[1]

    def cover_pixels(self) -> int:
        """The pixels of `cover()` (worked out once per cover: a still layer composites
        the same one every frame)."""
        rects = self.cover()
        known = self._cover_pixels
        if known is None or known[0] is not rects:
            known = self._cover_pixels = (rects, int(sum(r[2] * r[3] for r in rects)))
        return known[1]

    def composite_estimate(self, copy: bool) -> float:
        """What a composite costs: exact once the cover is known, else from the quads' area."""
        if self._cover is not None:
            rects = self._cover[1]
            known = self._estimate
            if known is None or known[0] is not rects or known[1] != copy:
                known = self._estimate = (rects, copy, composite_cost(rects, copy=copy))
            return known[2]
        # Until the cover is worked out: the quads' own area, at most the viewport.
        return composite_cost([(0, 0, min(self._area, self.size[0] * self.size[1]), 1)],
                              copy=copy)

    # -- drawing ------------------------------------------------------------------------

    def ensure_layer(self, size: tuple[int, int]) -> bool:
        """Make the layer `size`; True when it is new (its contents are undefined)."""
        if self.layer is not None and self.layer.size == size:
            return False
        if self.layer is None:
            self.layer = Layer(size)
        else:
            self.layer.resize(size)
        self.layer_valid = False
        self.unsynced = None
        return True

    def sampled_copy(self, size: tuple[int, int]) -> tuple[Layer, bool]:
        """The layer's read-only copy at `size`, and whether it was just made (which
        binds its texture)."""
        sampled = self.sampled
        if sampled is not None and sampled.size == size:
            return sampled, False
        if sampled is None:
            self.sampled = sampled = Layer(size)
        else:
            sampled.resize(size)
        self.unsynced = None
        return sampled, True

    def release(self) -> None:
        """Delete the slot's buffers and layer."""
        self.buffer.release()
        self.patch_buffer.release()
        if self.layer is not None:
            self.layer.release()
        if self.sampled is not None:
            self.sampled.release()


class FlushDrawer:
    """Puts one flush on screen by the cheapest path; `GLRenderer.flush` calls it."""

    def __init__(self, renderer: GLRenderer) -> None:
        self.renderer = renderer

    def draw(self, slot: FlushSlot, old: np.ndarray | None, changed: bool, host: int,
             keep_host: bool, layered: bool | None = None) -> None:
        """Draw `slot.data` (which replaced `old` when `changed`) onto framebuffer `host`,
        layered or not as `layered` says (None: as `choose` decides now)."""
        renderer = self.renderer
        stats = renderer.stats
        data = slot.quads
        stats.quads += len(data)
        if keep_host and slot.opaque and slot.shown_on == host and old is not None:
            self._draw_kept(slot, old if changed else None, host)
        else:
            copy = self.copies(slot)
            if self.choose(slot, copy) if layered is None else layered:
                self._draw_layered(slot, old if changed else None, host, copy)
            else:
                self._draw_direct(slot, host)
        slot.shown_on = host

    def save_scissor_and_clear(self) -> None:
        """Before a path first sets the scissor box or the clear colour: have the flush's
        snapshot save them (it leaves them out until then: a direct draw or a blend sets
        neither). A no-op outside the full snapshot (`ClearAndBlitState` saves them)."""
        state = self.renderer.snapshot
        if state is not None:
            state.save_scissor_and_clear()

    def copies(self, slot: FlushSlot) -> bool:
        """Whether the slot's layer goes on the host by copies (opaque, single-sampled)."""
        return slot.opaque and self.renderer.host_sample_buffers() == 0

    def choose(self, slot: FlushSlot, copy: bool) -> bool:
        """Whether this frame draws the slot layered (once per frame: it is timed)."""
        mode = self.renderer.layer_cache
        if isinstance(mode, bool):
            return mode
        layered = slot.chooser.choose(slot.direct, slot.composite_estimate(copy))
        self._time(slot, layered)
        return layered

    def put_unchanged(self, slot: FlushSlot) -> bool | None:
        """Put an unchanged slot's valid layer on the host by the composite alone, under a
        snapshot of just what it touches instead of the full one: an opaque layer by its
        clears and copies (`ClearAndBlitState`), a see-through one by its blended draw
        (`BlendState`). A still menu or page over a frame the host cleared is the common
        case, and most of its cost was the full snapshot. Returns True when done, else
        whether the slot is to be drawn layered (None: not decided yet), for `draw`."""
        renderer = self.renderer
        layer = slot.layer
        if layer is None or not slot.layer_valid or layer.size != renderer.size:
            return None
        copy = self.copies(slot)
        texture = None if copy else self._blend_source(slot)
        if not copy and texture is None:
            return None
        if not self.choose(slot, copy):
            return False
        renderer.stats.quads += len(slot.quads)
        if copy:
            with ClearAndBlitState(renderer.calls, renderer.preserve_state,
                                   scissored=scissored(slot.bands, renderer.size)):
                host = (current_draw_framebuffer() if renderer.preserve_state
                        else renderer.frame_framebuffer())
                # The read framebuffer is put back by the ClearAndBlitState.
                self._composite(slot, host, True, keep_read=False)
        else:
            host = self._blend_alone(slot, cast(int, texture))
        slot.shown_on = host
        return True

    def _blend_source(self, slot: FlushSlot) -> int | None:
        """The texture an unchanged see-through layer is blended from when that blend can
        be made alone (`BlendState`): the host's state is kept, there is no backdrop to
        clear (an opaque layer over a multisampled host), the layer's sampled copy
        (`GLRenderer.sample_copy`) is up to date and the atlas has nothing to upload;
        else None (the full path does what is missing)."""
        renderer = self.renderer
        if not renderer.preserve_state or slot.bands or renderer.atlas_textures.dirty():
            return None
        if not renderer.sample_copy:
            return slot.own_layer.texture.id
        sampled = slot.sampled
        if sampled is None or sampled.size != renderer.size or slot.unsynced != []:
            return None
        return sampled.texture.id

    def _blend_alone(self, slot: FlushSlot, texture: int) -> int:
        """Blend the slot's unchanged layer from `texture` (`_blend_source`) over the bound
        framebuffer; returns that framebuffer."""
        renderer = self.renderer
        stats = renderer.stats
        started = time.perf_counter()
        rects = slot.cover()
        host = renderer.compositor.blend_alone(texture, rects, renderer.size)
        renderer.painter.forget_texture()  # unit 0 holds the host's texture again
        stats.draw_calls += len(rects)
        stats.composited_pixels += slot.cover_pixels()
        stats.composite_ms += (time.perf_counter() - started) * 1000.0
        return host

    def _time(self, slot: FlushSlot, layered: bool) -> None:
        """Give the chooser the wall time since this slot's flush in the frame before (all
        that frame cost, whatever ran it), and start timing this one."""
        now = time.perf_counter()
        frame = self.renderer.frame_number
        timed = slot.timed
        if timed is not None and timed[0] == frame - 1 and timed[3]:
            slot.chooser.measured(timed[2], now - timed[1])
        # The first frame after a switch is not measured: the layer had to be repainted
        # whole, which a steady frame on that path never does.
        steady = timed is not None and timed[0] == frame - 1 and timed[2] == layered
        slot.timed = (frame, now, layered, steady)

    def _draw_kept(self, slot: FlushSlot, old: np.ndarray | None, host: int) -> None:
        stats = self.renderer.stats
        stats.kept_flushes += 1
        if old is None:
            return
        slot.layer_valid = False
        rects = self._damage(slot, old)
        if rects is None:
            self._draw_direct(slot, host)
            return
        if rects:
            slot.keep_cover(rects)
            self._paint_rects(slot, host, rects, clear=False)

    def _draw_direct(self, slot: FlushSlot, host: int) -> None:
        renderer = self.renderer
        stats = renderer.stats
        calls = renderer.calls
        stats.direct_flushes += 1
        slot.layer_valid = False
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host)
        slot.upload()
        if slot.bands:
            self.save_scissor_and_clear()
            stats.cleared_pixels += renderer.compositor.clear_bands(slot.bands, renderer.size)
        content = slot.quads[slot.content:]
        if len(content):
            renderer.painter.paint(slot.buffer, content, slot.content, stats)

    def _draw_layered(self, slot: FlushSlot, old: np.ndarray | None, host: int,
                      copy: bool) -> None:
        renderer = self.renderer
        size = renderer.size
        repaint_all = slot.ensure_layer(size)
        if repaint_all:
            renderer.painter.forget_texture()  # making the layer's texture bound it
        repaint_all = repaint_all or not slot.layer_valid
        rects: list[Rect] | None = []
        if not repaint_all and old is not None:
            rects = self._damage(slot, old)
            if rects is None:
                repaint_all = True
            elif rects:
                slot.keep_cover(rects)
        # The backdrop's clears go on the host before the layer is drawn: right after the
        # host's own clear they are folded into it (llvmpipe only changes the clear
        # colour of the frame it has not started yet); after the layer's framebuffer was
        # bound, that frame is gone to the rasteriser and each clear is a fill of its own
        # (the 30-row hover frame cleared 921,600 pixels twice).
        cover = self._cover_plan(slot, host, copy)
        if repaint_all:
            self._repaint_all(slot)
        elif rects:
            drawn = self._paint_rects(slot, slot.own_layer.framebuffer.id, rects, clear=True)
            slot.chooser.measured_repaint(repaint_cost(rects, drawn, slot.direct))
            if slot.unsynced is not None:
                slot.unsynced += rects
        self._put_layer(slot, host, copy, cover)

    def _damage(self, slot: FlushSlot, old: np.ndarray) -> list[Rect] | None:
        """Rectangles to repaint, or None to repaint everything: from the rows the build
        patched when it patched, else from comparing `old` with the new data."""
        width, height = self.renderer.size
        rects: list[Rect] | None
        if slot.patch_boxes is not None:
            rects = rects_of(slot.patch_boxes)
        elif slot.data is None:
            return None  # nothing built: everything is damaged
        else:
            rects = damaged_rects(old, slot.data)
        if rects is not None and area(rects) > REPAINT_ALL_SHARE * width * height:
            return None
        return rects

    def _repaint_all(self, slot: FlushSlot) -> None:
        renderer = self.renderer
        calls = renderer.calls
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, slot.own_layer.framebuffer.id)
        self.save_scissor_and_clear()
        if slot.bands:
            # The backdrop as clears, not a window-sized quad through the UI shader (on
            # llvmpipe that quad alone costs tens of milliseconds).
            renderer.compositor.clear_bands(slot.bands, renderer.size)
        else:
            calls.glClearColor(0.0, 0.0, 0.0, 0.0)
            calls.glClear(GL.GL_COLOR_BUFFER_BIT)
        content = slot.quads[slot.content:]
        if len(content):
            slot.upload()
            renderer.painter.paint(slot.buffer, content, slot.content, renderer.stats)
        slot.layer_valid = True
        slot.unsynced = None
        slot.chooser.measured_repaint(repaint_cost(None, 0, slot.direct))

    def _paint_rects(self, slot: FlushSlot, framebuffer: int, rects: list[Rect], *,
                     clear: bool) -> int:
        """Repaint `rects` of `framebuffer` from the quads touching each, scissored to it
        (cleared to transparent first when `clear`); returns the quads drawn.

        Under a one-colour backdrop each rectangle starts with a quad of that colour
        the rectangle's size, drawn in the same call as the rest: not the backdrop's
        window-sized quad (a window's worth of set-up for a button's worth of pixels),
        nor a scissored clear (which Mesa makes a draw of its own, with its own
        shaders and state to validate on the calling thread, and the UI's again after
        it)."""
        renderer = self.renderer
        calls = renderer.calls
        data = slot.quads
        height = renderer.size[1]
        bands = slot.bands
        if len(bands) == 1 and bands[0][0] == 0 and bands[0][1] == height:
            under = self._backdrop_quads(rects, bands[0][2])
            data = data[slot.content:]
            patches = [np.concatenate([under[i:i + 1], quads_touching(data, rect)])
                       for i, rect in enumerate(rects)]
            clear = False
        else:
            patches = [quads_touching(data, rect) for rect in rects]
        joined = np.concatenate(patches) if patches else np.zeros((0, QUAD_FLOATS), np.float32)
        slot.patch_buffer.upload(joined)
        self.save_scissor_and_clear()
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, framebuffer)
        if clear:
            calls.glClearColor(0.0, 0.0, 0.0, 0.0)
        calls.glEnable(GL.GL_SCISSOR_TEST)
        first = 0
        for rect, patch in zip(rects, patches, strict=True):
            x, y, w, h = (int(v) for v in rect)
            calls.glScissor(x, height - (y + h), w, h)
            if clear:
                calls.glClear(GL.GL_COLOR_BUFFER_BIT)
            if len(patch):
                renderer.painter.paint(slot.patch_buffer, patch, first, renderer.stats)
            first += len(patch)
        calls.glDisable(GL.GL_SCISSOR_TEST)
        return first

    def _backdrop_quads(self, rects: list[Rect], colour: tuple[float, float, float, float]
                        ) -> np.ndarray:
        """Solid quads of the backdrop's (opaque, premultiplied) colour over `rects`."""
        textures = self.renderer.atlas_textures
        u, v = textures.white_uv
        quads = np.zeros((len(rects), QUAD_FLOATS), np.float32)
        quads[:, X:H + 1] = rects
        quads[:, U0], quads[:, V0], quads[:, U1], quads[:, V1] = u, v, u, v
        quads[:, R:A + 1] = colour
        quads[:, PAGE] = textures.white_page
        return quads

    def _composite(self, slot: FlushSlot, host: int, copy: bool, *,
                   keep_read: bool = True) -> None:
        self._put_layer(slot, host, copy, self._cover_plan(slot, host, copy),
                        keep_read=keep_read)

    def _cover_plan(self, slot: FlushSlot, host: int, copy: bool) -> list[Rect]:
        """The rectangles of the layer to put on the host; the backdrop's bands are
        cleared onto the host here when the layer goes on only where the UI is."""
        renderer = self.renderer
        size = renderer.size
        started = time.perf_counter()
        rects = slot.cover()
        width, height = size
        if copy and sum(r[2] * r[3] for r in rects) >= WHOLE_COPY_SHARE * width * height:
            # Most of the window is UI: one copy of the whole layer, backdrop included. A
            # clear first would only make the copy wait for it.
            rects = [(0, 0, width, height)]
        elif slot.bands:
            self.save_scissor_and_clear()
            renderer.calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host)
            renderer.stats.cleared_pixels += renderer.compositor.clear_bands(slot.bands, size)
        renderer.stats.composite_ms += (time.perf_counter() - started) * 1000.0
        return rects

    def _put_layer(self, slot: FlushSlot, host: int, copy: bool, rects: list[Rect], *,
                   keep_read: bool = True) -> None:
        """Copy or blend `rects` of the slot's layer onto the host."""
        renderer = self.renderer
        stats = renderer.stats
        size = renderer.size
        started = time.perf_counter()
        renderer.calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host)
        if rects:
            if copy:
                renderer.compositor.copy(slot.own_layer, host, rects, size,
                                         keep_read and renderer.preserve_state)
            else:
                renderer.compositor.blend(self._sampled_texture(slot, host), host, rects,
                                          size, renderer.painter.program.id)
                renderer.painter.forget_texture()
            stats.draw_calls += len(rects)
            stats.composited_pixels += int(sum(r[2] * r[3] for r in rects))
        stats.composite_ms += (time.perf_counter() - started) * 1000.0

    def _sampled_texture(self, slot: FlushSlot, host: int) -> int:
        """The texture a blend of the slot's layer samples: the layer itself, or, with
        `GLRenderer.sample_copy`, its read-only copy brought up to date by copies of what
        was repainted since (leaves `host` bound for drawing)."""
        renderer = self.renderer
        layer = slot.own_layer
        if not renderer.sample_copy:
            return layer.texture.id
        sampled, made = slot.sampled_copy(layer.size)
        if made:
            renderer.painter.forget_texture()  # making its texture bound it
        stale = slot.unsynced
        if stale != []:
            # Inside the viewport: a copy reaching past it would be drawn, not copied, and
            # so make the copy a texture llvmpipe rendered into.
            rects = ([(0, 0, *layer.size)] if stale is None
                     else _clipped(stale, layer.size))
            renderer.compositor.copy_rects(layer.framebuffer.id, sampled.framebuffer.id,
                                           rects, layer.size, renderer.preserve_state)
            renderer.calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host)
            slot.unsynced = []
        return sampled.texture.id


def _clipped(rects: list[Rect], size: tuple[int, int]) -> list[Rect]:
    """The whole-pixel parts of `rects` inside a viewport of `size`, empty ones dropped."""
    width, height = size
    clipped: list[Rect] = []
    for x, y, w, h in rects:
        x0, y0 = max(0, math.floor(x)), max(0, math.floor(y))
        x1, y1 = min(width, math.ceil(x + w)), min(height, math.ceil(y + h))
        if x1 > x0 and y1 > y0:
            clipped.append((x0, y0, x1 - x0, y1 - y0))
    return clipped
