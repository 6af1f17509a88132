"""Glyph / skin atlas packing in numpy: no overlaps, growth, new pages."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit.text import Atlas


def overlaps(a, b, pad: int) -> bool:
    return not (a.x + a.width + pad <= b.x or b.x + b.width + pad <= a.x
                or a.y + a.height + pad <= b.y or b.y + b.height + pad <= a.y)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(1, 40), st.integers(1, 40)), min_size=1, max_size=80))
def test_regions_never_overlap_and_keep_their_pixels(sizes: list[tuple[int, int]]) -> None:
    atlas = Atlas(initial_size=64, max_size=128)
    regions = []
    for index, (w, h) in enumerate(sizes):
        image = np.full((h, w), index % 250 + 1, dtype=np.uint8)
        regions.append((atlas.add(index, image), index % 250 + 1))
    for i, (a, _) in enumerate(regions):
        page = atlas.pages[a.page]
        assert a.x + a.width <= page.width and a.y + a.height <= page.height
        for b, _ in regions[i + 1:]:
            if a.page == b.page:
                assert not overlaps(a, b, atlas.padding)
    for region, value in regions:
        page = atlas.pages[region.page].pixels
        assert (page[region.y:region.y + region.height,
                     region.x:region.x + region.width] == value).all()


def test_pages_grow_then_multiply() -> None:
    atlas = Atlas(initial_size=32, max_size=64)
    atlas.add("a", np.ones((20, 20), np.uint8))
    assert atlas.pages[0].width == 32 and atlas.pages[0].generation == 0
    for index in range(5):
        atlas.add(index, np.ones((20, 20), np.uint8))
    assert atlas.pages[0].width == 64 and atlas.pages[0].generation >= 1
    for index in range(5, 30):
        atlas.add(index, np.ones((20, 20), np.uint8))
    assert len(atlas.pages) >= 2


def test_same_key_packs_once_and_dirty_rect_tracks_changes() -> None:
    atlas = Atlas(channels=4, initial_size=64, white_texel=True)
    assert atlas.white is not None
    page = atlas.pages[0]
    page.take_dirty()
    first = atlas.add("skin", np.full((8, 8, 4), 9, np.uint8))
    assert atlas.add("skin", np.zeros((8, 8, 4), np.uint8)) is first
    x0, y0, x1, y1 = page.take_dirty()
    assert (x0, y0, x1, y1) == (first.x, first.y, first.x + 8, first.y + 8)
    assert page.take_dirty() is None
    white = atlas.white
    assert (page.pixels[white.y:white.y + 4, white.x:white.x + 4] == 255).all()


def test_wrong_images_are_rejected() -> None:
    atlas = Atlas(initial_size=32, max_size=64)
    with pytest.raises(ValueError, match="larger"):
        atlas.add("big", np.zeros((100, 10), np.uint8))
    with pytest.raises(ValueError, match="channel"):
        atlas.add("rgba", np.zeros((4, 4, 4), np.uint8))
