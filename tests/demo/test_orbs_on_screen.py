"""Orbs found on screen: what the camera can see is what the frame shows, at every scale.

From the start position, at render scales 0.25, 0.5, 0.75 and 1 and with Auto once
it has settled, the orbs in view and in front of the scene (from their positions
and the 3D passes' depth buffer) must each brighten the frame at their centre,
and the orbs behind a column must not. The orb pass once read the depth buffer
at window coordinates although it is smaller below scale 1: no orb was drawn
at any scale but 1, while pickups still counted.
"""

from __future__ import annotations

import pytest

from demo import build_app
from demo.orbs_seen import count_orbs
from guikit.scene.autoscale import AutoScale
from states import GAME

SIZE = (480, 270)


@pytest.fixture(scope="module")
def game_app(tmp_path_factory):
    app = build_app(headless=True, size=SIZE, config_dir=tmp_path_factory.mktemp("config"))
    app.stack.clear()
    app.stack.push(GAME)
    app.stack.apply_pending_changes()
    yield app, app.stack.top
    app.close()


def _assert_orbs_shown(count, at):
    assert len(count.expected) >= 3, f"{at}: the start position should see several orbs"
    assert count.shown == count.expected, f"{at}: orbs in view but not on screen: " \
        f"{sorted(set(count.expected) - set(count.shown))}"
    assert count.hidden_shown == (), f"{at}: orbs behind the scene drawn over it"


@pytest.mark.parametrize("scale", [0.25, 0.5, 0.75, 1.0])
def test_orbs_in_view_are_on_screen_at_every_render_scale(game_app, scale):
    app, game = game_app
    game.scene_view.set_render_scale(scale)
    app.run(frames=1)
    count = count_orbs(app, game)
    assert count.scale == scale
    _assert_orbs_shown(count, f"render scale {scale}")


def test_orbs_are_on_screen_once_auto_has_lowered_the_scale(game_app):
    app, game = game_app
    view = game.scene_view
    view.set_render_scale("auto")
    # A target no machine meets: Auto steps down (to its floor for the mode) and stays.
    view.auto_scale = AutoScale(target_fps=10_000.0, scale=1.0)
    steady, last = 0, view.render_scale
    for _ in range(120):
        app.run(frames=1)
        steady = steady + 1 if view.render_scale == last else 0
        last = view.render_scale
        if view.auto_scale.changes and steady >= 2 * view.auto_scale.window:
            break
    assert view.auto_scale.changes >= 1 and last < 1.0, "Auto should have lowered the scale"
    count = count_orbs(app, game)
    assert count.scale == last
    _assert_orbs_shown(count, f"Auto, settled at {last}")
