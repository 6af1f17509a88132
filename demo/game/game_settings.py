"""What the Game state takes from the player's settings, wherever they are kept.

The Settings screen keeps the player's choices in ``context.preferences`` (a
`demo.game.preferences.Preferences`); a context without one (a test, a tool) may
carry the same names as plain attributes. `setting` reads either, and
`apply_to_game` puts the graphics and mouse settings onto a running game: on
its start and whenever it becomes the top state again (back from Pause, where
Settings may have changed them), so every change applies at once.
"""

from __future__ import annotations

import math
from typing import Any

from .preferences import AO_QUALITY_PARAMS


def setting(context: Any, name: str, default: Any) -> Any:
    """The setting `name`: from ``context.preferences``, else ``context.<name>``, else default."""
    preferences = getattr(context, "preferences", None)
    if preferences is not None and hasattr(preferences, name):
        return getattr(preferences, name)
    return getattr(context, name, default)


def remember(context: Any, name: str, value: Any) -> None:
    """Store a setting the game itself changed (F3's readout) where `setting` reads it."""
    preferences = getattr(context, "preferences", None)
    if preferences is not None and hasattr(preferences, name):
        setattr(preferences, name, value)
    else:
        setattr(context, name, value)


def apply_to_game(game: Any) -> None:
    """Put the AO mode and quality, 3D scale, field of view and readout onto `game`.

    Only what the player set is applied (a context without preferences keeps the
    game's own defaults), so the tuning keys stay in charge of the rest.
    """
    context = game.context
    preferences = getattr(context, "preferences", None)
    view = game.scene_view
    view.readout_visible = bool(setting(context, "show_frame_time", False))
    if preferences is None:
        return
    if view.mode != preferences.ao_mode:
        view.set_mode(preferences.ao_mode)
    for name, value in AO_QUALITY_PARAMS.get(preferences.ao_quality, {}).items():
        if getattr(view.params, name, value) != value:
            view.params.set(name, value)
    view.set_render_scale(preferences.render_scale)
    fov = float(preferences.fov)
    if math.isfinite(fov) and 1.0 < fov < 179.0:
        game.camera.fov_y = math.radians(fov)


__all__ = ["apply_to_game", "remember", "setting"]
