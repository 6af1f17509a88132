"""Where the Settings screen's values go: the window, the 3D scene, the mouse and the sound.

The `Preferences` (states.preferences) live in the context as
``context.preferences``; `change(context, name, value)` sets one, saves the file
at once (atomically, beside the key bindings) and applies it live:

- vsync, fullscreen and resolution to the Application's window (``context.app``);
- AO mode, AO quality, render scale, field of view and the frame-time readout to
  every running game scene (a Game state registers its scene and camera with
  `attach_game` when it starts, so a game started later picks them up too);
- mouse sensitivity and captured-mouse look as plain context attributes
  (``context.mouse_sensitivity``, ``context.mouse_capture``,
  ``context.show_frame_time``), which the Game state reads each step;
- the volumes and mute to ``context.audio`` when a player exists
  (``set_volume`` / ``set_muted``), and to ``context.volumes`` for the one
  made later.
"""

from __future__ import annotations

import logging
import math
import weakref
from pathlib import Path
from typing import Any

from .preferences import AO_QUALITY_PARAMS, Preferences, preferences_path

logger = logging.getLogger(__name__)

WINDOW_SETTINGS = ("vsync", "fullscreen", "resolution")
SCENE_SETTINGS = ("ao_mode", "ao_quality", "render_scale", "fov", "show_frame_time")
AUDIO_SETTINGS = ("master_volume", "effects_volume", "music_volume", "mute")
MIRRORED = ("mouse_sensitivity", "mouse_capture", "show_frame_time")
"""Settings the game reads straight from the context, under the same names."""


def load_into(context: Any, config_dir: str | Path | None = None) -> Preferences:
    """Load the saved settings (or the defaults) into `context` and mirror them there.

    Sets ``context.preferences`` and ``context.preferences_path``; never raises
    (a bad file is handled by `Preferences.load`).
    """
    path = preferences_path(config_dir)
    context.preferences = Preferences.load(path)
    context.preferences_path = path
    mirror(context)
    return context.preferences


def preferences(context: Any) -> Preferences:
    """The context's settings, made (defaults, not saved anywhere) when it has none."""
    prefs = getattr(context, "preferences", None)
    if not isinstance(prefs, Preferences):
        prefs = Preferences()
        context.preferences = prefs
        mirror(context)
    return prefs


def mirror(context: Any) -> None:
    """Copy the settings the game and the sound read from the context onto it."""
    prefs = context.preferences
    for name in MIRRORED:
        setattr(context, name, getattr(prefs, name))
    volumes = _volumes(prefs)
    if volumes is not None:
        context.volumes = volumes


def change(context: Any, name: str, value: Any) -> bool:
    """Set one setting, apply it now and save the file; False when it could not be saved.

    Raises:
        ValueError: naming the setting and the value when it is not a valid one.
    """
    prefs = preferences(context)
    if getattr(prefs, name, None) == value:
        return True
    prefs.set(name, value)
    apply(context, name)
    path = getattr(context, "preferences_path", None)
    return True if path is None else prefs.save(path)


def apply(context: Any, name: str) -> None:
    """Put setting `name`'s current value into effect wherever it belongs."""
    mirror(context)
    prefs = context.preferences
    if name in WINDOW_SETTINGS:
        apply_window(context, prefs, (name,))
    if name in SCENE_SETTINGS:
        for view, camera in _games(context):
            apply_scene(view, camera, prefs)
    if name in AUDIO_SETTINGS:
        apply_audio(context, prefs)


# -- the window ------------------------------------------------------------------------------


def apply_window(context: Any, prefs: Preferences,
                 names: tuple[str, ...] = WINDOW_SETTINGS) -> None:
    """Vsync, fullscreen and the windowed resolution onto ``context.app.window``."""
    window = getattr(getattr(context, "app", None), "window", None)
    if window is None:
        return
    if "vsync" in names and callable(getattr(window, "set_vsync", None)):
        window.set_vsync(prefs.vsync)
    if "fullscreen" in names and callable(getattr(window, "set_fullscreen", None)):
        window.set_fullscreen(prefs.fullscreen)
        if not prefs.fullscreen:
            names = (*names, "resolution")  # back in a window: at the chosen size
    if "resolution" in names and not prefs.fullscreen \
            and callable(getattr(window, "resize", None)):
        window.resize(*prefs.window_size())


def apply_at_start(app: Any) -> None:
    """A window on screen goes fullscreen when the setting says so.

    The rest comes in through `demo.build_app`: the window opens at the saved
    resolution and with the saved vsync (offscreen, the size it is given wins).
    """
    prefs = preferences(app.context)
    if prefs.fullscreen and not getattr(app.window, "headless", False):
        apply_window(app.context, prefs, ("fullscreen",))


# -- the game scene --------------------------------------------------------------------------


def attach_game(context: Any, view: Any, camera: Any) -> None:
    """A Game state's scene and camera: apply the settings now and on every change."""
    prefs = preferences(context)
    games = getattr(context, "_settings_games", None)
    if games is None:
        games = weakref.WeakKeyDictionary()
        context._settings_games = games
    games[view] = weakref.ref(camera)
    apply_scene(view, camera, prefs)


def _games(context: Any) -> list[tuple[Any, Any]]:
    games = getattr(context, "_settings_games", None) or {}
    return [(view, ref()) for view, ref in list(games.items())]


def apply_scene(view: Any, camera: Any, prefs: Preferences) -> None:
    """AO mode and quality, render scale, field of view and the readout onto a game."""
    if view is not None:
        if getattr(view, "mode", None) != prefs.ao_mode and callable(
                getattr(view, "set_mode", None)):
            view.set_mode(prefs.ao_mode)
        params = getattr(view, "params", None)
        if params is not None:
            for param, value in AO_QUALITY_PARAMS[prefs.ao_quality].items():
                params.set(param, value)
        if callable(getattr(view, "set_render_scale", None)):
            view.set_render_scale(prefs.render_scale)
        view.readout_visible = prefs.show_frame_time
    if camera is not None:
        camera.fov_y = math.radians(prefs.fov)


# -- sound -----------------------------------------------------------------------------------


def _volumes(prefs: Preferences) -> Any:
    """The settings as a guikit.audio.Volumes (None before guikit has audio)."""
    try:
        from guikit.audio import Volumes
    except ImportError:
        return None
    return Volumes(master=prefs.master_volume, effects=prefs.effects_volume,
                   music=prefs.music_volume, muted=prefs.mute)


def apply_audio(context: Any, prefs: Preferences) -> None:
    """The volumes and mute onto the context's audio player, when there is one."""
    player = getattr(context, "audio", None)
    if player is None:
        return
    set_volume = getattr(player, "set_volume", None)
    if callable(set_volume):
        set_volume("master", prefs.master_volume)
        set_volume("effects", prefs.effects_volume)
        set_volume("music", prefs.music_volume)
    set_muted = getattr(player, "set_muted", None)
    if callable(set_muted):
        set_muted(prefs.mute)


__all__ = ["AUDIO_SETTINGS", "MIRRORED", "SCENE_SETTINGS", "WINDOW_SETTINGS", "apply",
           "apply_at_start", "apply_audio", "apply_scene", "apply_window", "attach_game",
           "change", "load_into", "mirror", "preferences"]
