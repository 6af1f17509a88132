"""The GL-free Renderer interface: a minimal backend, generic recording, quads and damage."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Container, Label
from guikit.render.base import CommandList, Renderer, nine_slice_parts
from guikit.render.damage import damaged_rects, merge_boxes, quads_touching
from guikit.render.quads import QUAD_FLOATS, QuadList, clip_quads, compose_quads, offset_quads


class ListRenderer(Renderer):
    """The smallest real backend: it writes down each primitive it is asked to draw."""

    def __init__(self) -> None:
        super().__init__()
        self.drawn: list[tuple] = []
        self.clips: list[tuple] = []

    @property
    def size(self) -> tuple[int, int]:
        return (640, 480)

    def begin_frame(self, width: int, height: int) -> None:
        self.drawn.clear()

    def end_frame(self) -> None:
        self.flush()

    def flush(self) -> None:
        pass

    def release(self) -> None:
        self.drawn.clear()

    def _draw_fill(self, rect, color) -> None:
        self.drawn.append(("fill", tuple(rect)))

    def _draw_image(self, image, rect, source, tint) -> None:
        self.drawn.append(("image", tuple(rect), source))

    def _draw_text(self, text, position, font, size, color) -> None:
        self.drawn.append(("text", text, tuple(position), size))

    def _push_clip(self, rect) -> None:
        self.clips.append(rect)

    def _pop_clip(self) -> None:
        self.clips.pop()


def test_widgets_draw_through_a_gl_free_backend() -> None:
    renderer = ListRenderer()
    menu = Container(position=(100, 50))
    menu.pack(Label("Title", size=30))
    menu.pack(Button("Play", position=(0, 40), size=(200, 40)))
    menu.draw(renderer)
    kinds = [entry[0] for entry in renderer.drawn]
    assert kinds.count("text") == 2 and kinds.count("image") == 9  # a 9-slice, decomposed
    title = next(e for e in renderer.drawn if e[0] == "text" and e[1] == "Title")
    assert title[2] == (100.0, 50.0) and title[3] == 30
    play = next(e for e in renderer.drawn if e[0] == "text" and e[1] == "Play")
    assert 100 < play[2][0] < 300 and 90 <= play[2][1] < 130, "centred in the button"


def test_unchanged_container_replays_without_redrawing_children() -> None:
    renderer = ListRenderer()
    menu = Container(position=(10, 20))
    button = menu.pack(Button("A", size=(50, 20)))
    calls = []
    original = button.draw
    button.draw = lambda r: (calls.append(1), original(r))  # count real redraws
    menu.draw(renderer)
    first = list(renderer.drawn)
    renderer.drawn.clear()
    menu.draw(renderer)
    assert renderer.drawn == first and len(calls) == 1
    menu.position = (30, 20)
    renderer.drawn.clear()
    menu.draw(renderer)
    assert len(calls) == 1, "moving the container only moves its recorded drawing"
    moved = next(e for e in renderer.drawn if e[0] == "image")[1]
    assert moved[0] == next(e for e in first if e[0] == "image")[1][0] + 20


def test_recording_nests_and_replays_clips() -> None:
    renderer = ListRenderer()
    renderer.begin_recording()
    renderer.push_clip((0, 0, 10, 10))
    renderer.fill_rect((1, 2, 3, 4), (1, 1, 1, 1))
    renderer.pop_clip()
    inner = renderer.end_recording()
    assert isinstance(inner, CommandList) and len(inner) == 3
    renderer.replay(inner, (5, 5))
    assert renderer.drawn == [("fill", (6, 7, 3, 4))] and renderer.clips == []
    with pytest.raises(RuntimeError):
        renderer.end_recording()


def test_nine_slice_parts_keep_corners_and_shrink_when_small() -> None:
    parts = nine_slice_parts((30, 30), (0, 0, 100, 50), (10, 10, 10, 10))
    assert len(parts) == 9
    assert parts[0] == ((0, 0, 10, 10), (0, 0, 10.0, 10.0))
    assert parts[4][1] == (10.0, 10.0, 80.0, 30.0)
    small = nine_slice_parts((30, 30), (0, 0, 10, 10), (10, 10, 10, 10))
    assert all(dst[2] <= 5 and dst[3] <= 5 for _, dst in small)


def quad(x, y, w, h, *, margins=(0, 0, 0, 0), u=(0, 0, 10, 10)) -> np.ndarray:
    row = np.zeros(QUAD_FLOATS, np.float32)
    row[0:4] = (x, y, w, h)
    row[4:8] = u
    row[8:12] = margins
    row[12:16] = 1
    return row


def test_clip_quads_trims_texture_coordinates_and_splits_nine_slices() -> None:
    quads = np.stack([quad(0, 0, 10, 10), quad(50, 50, 5, 5), quad(2, 2, 2, 2)])
    clipped = clip_quads(quads, (5, 0, 20, 20))
    assert len(clipped) == 1
    assert tuple(clipped[0, :8]) == (5, 0, 5, 10, 5, 0, 10, 10)
    sliced = np.stack([quad(0, 0, 40, 40, margins=(4, 4, 4, 4), u=(0, 0, 12, 12))])
    cut = clip_quads(sliced, (0, 0, 20, 40))
    assert (cut[:, 8:12] == 0).all() and (cut[:, 0] + cut[:, 2] <= 20).all()
    assert len(cut) == 6, "left column and the cut middle column, three rows each"


def test_compose_updates_in_place_when_sizes_hold() -> None:
    a = QuadList(np.stack([quad(0, 0, 1, 1)]))
    b = QuadList(np.stack([quad(5, 5, 1, 1), quad(6, 6, 1, 1)]))
    composed = compose_quads([a, b])
    assert len(composed) == 3 and composed.part_offsets == [0, 1, 3]
    b2 = QuadList(np.stack([quad(7, 7, 1, 1), quad(8, 8, 1, 1)]))
    again = compose_quads([a, b2], composed, [1])
    assert again is composed and again.version == 1 and again.quads[1, 0] == 7
    longer = compose_quads([a, QuadList(np.stack([quad(1, 1, 1, 1)] * 3))], composed, [1])
    assert longer is not composed and len(longer) == 4
    assert offset_quads(a.quads, 0, 0) is a.quads
    assert offset_quads(a.quads, 2, 3)[0, 1] == 3


def test_damage_covers_old_and_new_places_and_merges() -> None:
    old = np.stack([quad(0, 0, 10, 10), quad(100, 0, 10, 10), quad(3, 3, 2, 2)])
    new = old.copy()
    assert damaged_rects(old, new) == []
    new[0, 12] = 0.5  # colour change
    new[2, 0] = 6  # a glyph moved inside the first quad
    assert damaged_rects(old, new) == [(0.0, 0.0, 10.0, 10.0)]
    new[1, 1] = 20  # moved down
    rects = sorted(damaged_rects(old, new))
    assert rects == [(0.0, 0.0, 10.0, 10.0), (100.0, 0.0, 10.0, 10.0),
                     (100.0, 20.0, 10.0, 10.0)], "where it was and where it is, apart"
    new[1, 1] = 5  # overlapping its old place: one rectangle
    assert sorted(damaged_rects(old, new))[1] == (100.0, 0.0, 10.0, 15.0)
    grown = np.concatenate([old[:1], [quad(50, 50, 4, 4)], old[1:]])
    assert damaged_rects(old, grown) == [(50.0, 50.0, 4.0, 4.0)], "an inserted quad"
    assert damaged_rects(grown, old) == [(50.0, 50.0, 4.0, 4.0)], "a removed quad"
    assert damaged_rects(old, old[:, :5]) is None
    assert len(merge_boxes([(i, 0, i + 1, 1) for i in range(0, 40, 2)], 8)) == 1
    assert len(quads_touching(old, (95, 0, 10, 10))) == 1


def test_changes_inside_a_hidden_nested_container_show_when_it_reappears() -> None:
    renderer = ListRenderer()
    root = Container()
    inner = root.pack(Container(position=(50, 0)))
    label = inner.pack(Label("before"))
    root.draw(renderer)
    inner.visible = False
    root.draw(renderer)
    label.text = "after"
    root.draw(renderer)
    inner.visible = True
    renderer.drawn.clear()
    root.draw(renderer)
    assert [e[1] for e in renderer.drawn if e[0] == "text"] == ["after"]
