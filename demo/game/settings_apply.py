"""Where the Settings screen's values go: the window, the game and the sound.

The `Preferences` (demo.game.preferences) live in the context as
``context.preferences``; `change(context, name, value)` sets one, saves the file
at once (atomically, beside the key bindings) and applies it:

- vsync, fullscreen and resolution to the Application's window (``context.app``);
- the volumes and mute to the context's audio player (`demo.game.sound.apply_volumes`);
- reduce motion to `guikit.anim.reduce_motion` (`apply_motion`), the high-contrast
  theme to the renderer, and the UI and text scales to the screens
  (`demo.game.assist`, the Accessibility tab's settings);
- AO mode and quality, render scale, field of view, mouse sensitivity,
  captured-mouse look and the frame-time readout are read by the Game state
  from ``context.preferences`` (`demo.game.game_settings`): when a game starts, and
  when it is the top state again after Pause, where Settings may have changed them.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from . import language
from .preferences import Preferences, preferences_path

logger = logging.getLogger(__name__)

WINDOW_SETTINGS = ("vsync", "fullscreen", "resolution")
LOOP_SETTINGS = ("fps_cap",)
MOTION_SETTINGS = ("reduce_motion",)
AUDIO_SETTINGS = ("master_volume", "effects_volume", "music_volume", "mute")
THEME_SETTINGS = ("high_contrast",)
SCALE_SETTINGS = ("ui_scale", "text_scale")
LANGUAGE_SETTINGS = ("language",)


def load_into(context: Any, config_dir: str | Path | None = None) -> Preferences:
    """Load the saved settings (or the defaults) into `context`.

    Sets ``context.preferences`` and ``context.preferences_path``; never raises
    (a bad file is handled by `Preferences.load`).
    """
    path = preferences_path(config_dir)
    context.preferences = Preferences.load(path)
    context.preferences_path = path
    from . import assist

    assist.remember_scales(context)
    return context.preferences


def preferences(context: Any) -> Preferences:
    """The context's settings, made (defaults, not saved anywhere) when it has none."""
    prefs = getattr(context, "preferences", None)
    if not isinstance(prefs, Preferences):
        prefs = Preferences()
        context.preferences = prefs
    return prefs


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
    """Put setting `name`'s current value into effect where the game does not read it."""
    prefs = context.preferences
    if name in WINDOW_SETTINGS:
        apply_window(context, prefs, (name,))
    if name in AUDIO_SETTINGS:
        apply_audio(context)
    if name in LOOP_SETTINGS:
        apply_fps_cap(context, prefs)
    if name in MOTION_SETTINGS:
        apply_motion(prefs)
    if name in THEME_SETTINGS or name in SCALE_SETTINGS:
        from . import assist

        assist.remember_scales(context)
        if name in THEME_SETTINGS:
            assist.apply_theme(context)
    if name in LANGUAGE_SETTINGS:
        language.apply(context)  # every screen shows the new language at once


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


def apply_at_start(app: Any, *, fps_cap: float | None = None) -> None:
    """A window on screen goes fullscreen when the setting says so; the frame cap is set.

    The rest comes in through `demo.build_app`: the window opens at the saved
    resolution and with the saved vsync (offscreen, the size it is given wins).

    Args:
        app: the demo's Application.
        fps_cap: a cap given on the command line, which wins over the saved one.
    """
    prefs = preferences(app.context)
    apply_motion(prefs)
    from . import assist

    assist.remember_scales(app.context)
    assist.apply_theme(app.context)
    if prefs.fullscreen and not getattr(app.window, "headless", False):
        apply_window(app.context, prefs, ("fullscreen",))
    if fps_cap is not None:
        app.fps_cap = fps_cap
    else:
        apply_fps_cap(app.context, prefs)


def apply_fps_cap(context: Any, prefs: Preferences) -> None:
    """The frame cap onto ``context.app`` ("auto": the display's refresh rate)."""
    app = getattr(context, "app", None)
    if app is not None and hasattr(app, "fps_cap"):
        app.fps_cap = None if prefs.fps_cap == "auto" else float(prefs.fps_cap)


def apply_motion(prefs: Preferences) -> None:
    """The reduce-motion setting onto `guikit.anim.reduce_motion` (the whole process's)."""
    from guikit import anim

    anim.reduce_motion = bool(prefs.reduce_motion)


# -- sound -----------------------------------------------------------------------------------


def apply_audio(context: Any) -> None:
    """The volumes and mute onto the context's audio player, when there is one."""
    from . import sound

    sound.apply_volumes(context)


__all__ = ["AUDIO_SETTINGS", "LOOP_SETTINGS", "MOTION_SETTINGS", "SCALE_SETTINGS",
           "THEME_SETTINGS", "WINDOW_SETTINGS", "apply", "apply_at_start", "apply_audio",
           "apply_fps_cap", "apply_motion", "apply_window", "change",
           "load_into", "preferences"]
