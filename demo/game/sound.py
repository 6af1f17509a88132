"""The demo's sounds: which files, one player per application, and a safe `play`.

The WAV files in ``guikit/data/sounds`` (package data, with the fonts and the
knot mesh, so the wheel carries them) are made by ``python -m demo.make_sounds``.
The player (a `guikit.audio.AudioPlayer`) is opened on the first sound the
game asks for and kept in the context as ``context.audio``; the Settings screen
changes its volumes through ``context.audio.set_volume("music", 0.3)`` and
``context.audio.set_muted(True)``. The application closes it on exit. Without
an audio device every call is silent (said once in the log).
"""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import Any

import guikit

logger = logging.getLogger(__name__)

SOUND_DIR = Path(guikit.__file__).resolve().parent / "data" / "sounds"
EFFECTS = ("move", "accept", "back", "pickup", "warning", "results")
"""The effects a state may `play`: menu move, accept, back, orb pickup, the time
running out, the results jingle."""

MUSIC = "music"


def sound_files() -> dict[str, Path]:
    """Effect name to its WAV file."""
    return {name: SOUND_DIR / f"{name}.wav" for name in EFFECTS}


def audio(context: Any) -> Any:
    """The context's AudioPlayer, made on first use (None without a context).

    The device is opened only for a context that belongs to an application
    (``context.app``), which closes it on exit; states on a bare StateStack
    (tests, tools) get a player that stays silent. An offscreen application
    (no display: a server, CI, the tour) opens none either, unless
    SDL_AUDIODRIVER names a driver (the tests use "disk" and "dummy"): nobody
    listens there, and the sound libraries would only print their complaints.
    """
    if context is None:
        return None
    player = getattr(context, "audio", None)
    if player is None:
        from guikit.audio import AudioPlayer

        player = AudioPlayer(sound_files(), SOUND_DIR / f"{MUSIC}.wav", volumes_for(context))
        context.audio = player
        app = getattr(context, "app", None)
        if app is not None and callable(getattr(app, "on_close", None)):
            app.on_close(player.close)
            if _offscreen(app) and not os.environ.get("SDL_AUDIODRIVER"):
                _say_offscreen_is_silent()
            else:
                player.open()
    return player


_told_offscreen = False


def _offscreen(app: Any) -> bool:
    return bool(getattr(getattr(app, "window", None), "headless", False))


def _say_offscreen_is_silent() -> None:
    global _told_offscreen
    if not _told_offscreen:
        _told_offscreen = True
        logger.info("offscreen: the game plays without sound (set SDL_AUDIODRIVER to open "
                    "an audio device anyway)")


def volumes_for(context: Any) -> Any:
    """The volumes the player chose: ``context.preferences``, else ``context.volumes``."""
    from guikit.audio import Volumes

    prefs = getattr(context, "preferences", None)
    if prefs is not None:
        try:
            return Volumes(master=prefs.master_volume, effects=prefs.effects_volume,
                           music=prefs.music_volume, muted=bool(prefs.mute))
        except (AttributeError, TypeError, ValueError):
            pass  # a preferences object from elsewhere: the defaults
    volumes = getattr(context, "volumes", None)
    return volumes if isinstance(volumes, Volumes) else Volumes()


def apply_volumes(context: Any) -> None:
    """Give the context's player the volumes the settings hold now (when there are any:
    volumes set straight on ``context.audio`` stay as they are)."""
    player = getattr(context, "audio", None)
    has_settings = getattr(context, "preferences", None) is not None or \
        getattr(context, "volumes", None) is not None
    if player is not None and has_settings:
        player.volumes = volumes_for(context)


def play(context: Any, name: str) -> bool:
    """Play effect `name` (one of EFFECTS); False when nothing could play."""
    player = audio(context)
    return bool(player is not None and player.play(name))


def start_music(context: Any) -> None:
    """Start the background music, if there is sound."""
    player = audio(context)
    if player is not None:
        player.play_music()


def hold_music(context: Any, held: bool) -> None:
    """Pause the music (True) or go on with it (False)."""
    player = getattr(context, "audio", None)
    if player is not None:
        if held:
            player.pause_music()
        else:
            player.resume_music()


__all__ = ["EFFECTS", "MUSIC", "SOUND_DIR", "apply_volumes", "audio", "hold_music", "play",
           "sound_files", "start_music", "volumes_for"]
