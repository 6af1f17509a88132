"""The camera's sphere against the scene's colliders: it never enters one, slides along walls."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from demo.game.actions import DEFAULT_KEYS
from demo.game.collision import (
    CAMERA_RADIUS,
    Arena,
    BoxCollider,
    CylinderCollider,
    SphereCollider,
    arena_for_scene,
)
from demo.game.game_scene import shared_demo_scene
from guikit import StateStack
from guikit.events import Key, KeyPressed
from guikit.input import KeyBindings
from states import GAME, register_states


def depth_inside(arena: Arena, p: np.ndarray, radius: float = CAMERA_RADIUS) -> float:
    """How far a sphere at `p` reaches into any collider, checked against every one."""
    return max(radius - float(np.linalg.norm(p - c.closest_point(p))) for c in arena.colliders)


@pytest.fixture(scope="module")
def arena() -> Arena:
    return arena_for_scene(shared_demo_scene())


def test_the_demo_scene_gives_every_solid_a_collider(arena):
    kinds = [type(c).__name__ for c in arena.colliders]
    assert kinds.count("CylinderCollider") == 10 and kinds.count("SphereCollider") == 10
    assert kinds.count("BoxCollider") == 2  # the pedestal and the knot's bounding box
    knot = max((c for c in arena.colliders if isinstance(c, BoxCollider)),
               key=lambda c: c.high[1])
    assert knot.low[1] >= 0.99 and knot.high[1] > 1.5  # sits on the pedestal
    assert arena.low == pytest.approx((-10.0, CAMERA_RADIUS, -15.0))
    assert arena.high[0] == pytest.approx(10.0) and arena.high[2] == pytest.approx(15.0)


def test_a_long_random_walk_never_enters_a_collider_or_leaves_the_arena(arena):
    rng = np.random.default_rng(12345)
    position = np.array([0.0, 2.0, -15.0])
    low, high = np.array(arena.low), np.array(arena.high)
    heading = rng.normal(size=3)
    worst = 0.0
    for step in range(6000):
        # Mostly steady flight with turns (so walls are met head on and at glancing
        # angles), sometimes a big jump that would tunnel through a thin collider.
        heading = heading + rng.normal(scale=0.4, size=3)
        heading /= np.linalg.norm(heading)
        length = 1.5 if step % 97 == 0 else rng.uniform(0.0, 0.2)
        position = arena.move(position, heading * length)
        worst = max(worst, depth_inside(arena, position))
        assert np.all(position >= low - 1e-9) and np.all(position <= high + 1e-9), step
    assert worst <= 1e-6


def test_the_walk_visits_the_colliders_surfaces(arena):
    # A walk that never touched anything would pass the test above trivially.
    rng = np.random.default_rng(7)
    position = np.array([0.0, 2.0, -15.0])
    touching = 0
    for _ in range(3000):
        target = np.array([rng.uniform(-6, 6), rng.uniform(0, 5), rng.uniform(-12, 12)])
        position = arena.move(position, (target - position) * 0.05)
        if depth_inside(arena, position, CAMERA_RADIUS + 0.02) > 0:
            touching += 1
    assert touching > 100


def test_flying_into_a_column_slides_around_it_instead_of_stopping():
    column = CylinderCollider(0.0, 0.0, 0.5, 0.0, 3.0)
    arena = Arena([column], (-10, 0.3, -10), (10, 8, 10), radius=0.3)
    start = np.array([0.1, 1.0, -3.0])  # a little right of the column's axis
    end = arena.move(start, (0.0, 0.0, 6.0))
    assert end[2] > 0.8  # got past it (sliding costs some of the way)
    assert abs(end[0]) > 0.5  # by going round
    assert arena.is_clear(end)


def test_a_fast_move_does_not_tunnel_through_a_thin_wall():
    wall = BoxCollider((-5, 0, -0.05), (5, 5, 0.05))
    arena = Arena([wall], (-10, 0.3, -10), (10, 8, 10), radius=0.3)
    end = arena.move((0.0, 1.0, -2.0), (0.0, 0.0, 50.0))
    assert end[2] == pytest.approx(-0.35)


def test_non_finite_moves_are_ignored():
    arena = Arena([SphereCollider((0, 1, 0), 0.5)], (-10, 0.3, -10), (10, 8, 10))
    here = np.array([0.0, 1.0, -3.0])
    assert np.array_equal(arena.move(here, (np.nan, 0, 0)), here)
    assert np.array_equal(arena.move(here, (np.inf, 0, 0)), here)


def test_holding_forward_from_the_start_never_puts_the_camera_in_the_pedestal(tmp_path):
    # The reproduction: W held for 150 frames ended inside the box.
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                              bindings_path=tmp_path / "keys.json", window_size=(320, 180))
    stack = StateStack(context)
    register_states(stack)
    stack.push(GAME)
    stack.apply_pending_changes()
    game = stack.top
    stack.handle_event(KeyPressed(Key.W))
    for _ in range(300):
        stack.update(1 / 60)
        assert game.arena.is_clear(game.camera.position)
    assert game.camera.position[2] < -1.0  # stopped in front of the pedestal, not in it
