"""Window geometry: edges that grab, moves and resizes that stay on screen and above min_size."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from guikit.gui.window_geometry import (
    EDGES,
    clamp_size,
    edge_at,
    kept_on_screen,
    moved,
    resized,
)

RECT = (100.0, 50.0, 300.0, 200.0)
SCREEN = (800.0, 600.0)
MIN = (120.0, 80.0)


@pytest.mark.parametrize(("point", "edge"), [
    ((101, 150), "left"), ((398, 150), "right"), ((250, 51), "top"), ((250, 248), "bottom"),
    ((101, 51), "top_left"), ((399, 51), "top_right"), ((101, 249), "bottom_left"),
    ((399, 249), "bottom_right"), ((250, 150), None), ((99, 150), None), ((400, 150), None),
])
def test_the_border_grabs_edges_and_corners(point, edge):
    assert edge_at(RECT, *point) == edge


def test_resizing_moves_only_the_dragged_sides():
    assert resized(RECT, "right", 50, 999, MIN, SCREEN) == (100, 50, 350, 200)
    assert resized(RECT, "left", -40, 0, MIN, SCREEN) == (60, 50, 340, 200)
    assert resized(RECT, "bottom_right", 20, 30, MIN, SCREEN) == (100, 50, 320, 230)
    assert resized(RECT, "top_left", 10, 10, MIN, SCREEN) == (110, 60, 290, 190)


def test_a_resize_below_min_size_or_past_the_screen_is_clamped():
    # The left edge dragged far right stops where the window is min_size wide.
    assert resized(RECT, "left", 1000, 0, MIN, SCREEN) == (280, 50, 120, 200)
    assert resized(RECT, "top", 0, 1000, MIN, SCREEN) == (100, 170, 300, 80)
    assert resized(RECT, "right", 5000, 0, MIN, SCREEN) == (100, 50, 700, 200)
    assert resized(RECT, "top_left", -5000, -5000, MIN, SCREEN) == (0, 0, 400, 250)
    with pytest.raises(ValueError, match="unknown edge 'middle'"):
        resized(RECT, "middle", 1, 1, MIN, SCREEN)


def test_a_move_stops_at_the_screen_edges():
    assert moved(RECT, 50, 20, SCREEN) == (150, 70, 300, 200)
    assert moved(RECT, -500, -500, SCREEN) == (0, 0, 300, 200)
    assert moved(RECT, 5000, 5000, SCREEN) == (500, 400, 300, 200)


def test_a_smaller_screen_pushes_the_window_back_and_shrinks_it():
    assert kept_on_screen((600, 500, 300, 200), (800, 600), MIN) == (500, 400, 300, 200)
    assert kept_on_screen((600, 500, 300, 200), (250, 150), MIN) == (0, 0, 250, 150)
    # Smaller than min_size: min_size wins, at the top-left corner.
    assert kept_on_screen((600, 500, 300, 200), (100, 60), MIN) == (0, 0, 120, 80)
    assert clamp_size((50, 5000), MIN, SCREEN) == (120, 600)


@given(x=st.floats(-2000, 2000), y=st.floats(-2000, 2000), w=st.floats(0, 3000),
       h=st.floats(0, 3000), sw=st.floats(130, 3000), sh=st.floats(90, 3000),
       dx=st.floats(-3000, 3000), dy=st.floats(-3000, 3000), edge=st.sampled_from(EDGES))
def test_every_rule_holds_for_any_window_and_screen(x, y, w, h, sw, sh, dx, dy, edge):
    screen = (sw, sh)
    rect = kept_on_screen((x, y, w, h), screen, MIN)
    for r in (rect, moved(rect, dx, dy, screen), resized(rect, edge, dx, dy, MIN, screen)):
        rx, ry, rw, rh = r
        assert rw >= MIN[0] - 1e-6 and rh >= MIN[1] - 1e-6
        assert rx >= 0 and ry >= 0
        assert rx + rw <= sw + 1e-6 and ry + rh <= sh + 1e-6
