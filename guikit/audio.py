"""Sound effects and music through SDL2_mixer, with master / effects / music volumes and mute.

`AudioPlayer` loads WAV (or OGG) files by name and plays them; with no audio
device (a headless machine, SDL_AUDIODRIVER naming a driver that is not there)
it plays nothing, logs that once, and every call stays safe. SDL2_mixer
(``sdl2.sdlmixer``, shipped by pysdl2-dll) is imported only when the player is
opened, never by ``import guikit``.

Volumes are numbers in [0, 1]: an effect plays at ``master * effects``, the
music at ``master * music``; `muted` silences both without losing them.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

logger = logging.getLogger(__name__)

MIX_MAX_VOLUME = 128
_told_silent = False


def _check_volume(name: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or \
            not math.isfinite(value) or not 0.0 <= value <= 1.0:
        raise ValueError(f"{name} volume must be a number from 0 to 1, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class Volumes:
    """How loud things play, each in [0, 1]."""

    master: float = 0.8
    effects: float = 1.0
    music: float = 0.5
    muted: bool = False

    def __post_init__(self) -> None:
        for name in ("master", "effects", "music"):
            _check_volume(name, getattr(self, name))

    @property
    def effective_effects(self) -> float:
        """The effects' loudness after master and mute."""
        return 0.0 if self.muted else self.master * self.effects

    @property
    def effective_music(self) -> float:
        """The music's loudness after master and mute."""
        return 0.0 if self.muted else self.master * self.music


_alsa_handler: Any = None


def quiet_alsa() -> bool:
    """Keep ALSA's own error lines ("ALSA lib confmisc.c:855 ... cannot find card '0'") out
    of the terminal; True when ALSA is there and was told so.

    SDL opens the audio device through libasound on Linux, and on a machine without a
    sound card libasound prints nine lines on stderr before SDL reports the failure,
    which the player then sees as one line in the log. libasound lets a program give it
    an error handler; this one drops the lines (SDL's own error says what went wrong).
    The handler stays for the process: ALSA may complain again when the device closes.
    """
    global _alsa_handler
    if _alsa_handler is not None:
        return True
    import ctypes
    import ctypes.util
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        library = ctypes.CDLL(ctypes.util.find_library("asound") or "libasound.so.2")
    except OSError:
        return False  # no ALSA: nothing will print
    # void handler(const char *file, int line, const char *function, int err,
    #              const char *fmt, ...): the variadic rest is never read.
    handler_type = ctypes.CFUNCTYPE(None, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                    ctypes.c_int, ctypes.c_char_p)

    def drop(file: bytes, line: int, function: bytes, err: int, fmt: bytes) -> None:
        logger.debug("ALSA: %s (%s:%d)", (fmt or b"").decode(errors="replace").strip(),
                     (file or b"").decode(errors="replace"), line)

    handler = handler_type(drop)
    set_handler = library.snd_lib_error_set_handler
    set_handler.argtypes = [handler_type]
    if set_handler(handler) != 0:
        return False
    _alsa_handler = (library, handler)  # both must outlive every call ALSA makes
    return True


class AudioPlayer:
    """Named sound effects and one music track, played through SDL2_mixer.

    Args:
        effects: effect name to sound file.
        music: the music file (looped by `play_music`), or None.
        volumes: the starting volumes.
        frequency: the output sample rate asked of the device.

    Attributes:
        available: True once a device is open; False means every call plays nothing.
        reason: why there is no sound, when `available` is False after `open`.
    """

    def __init__(self, effects: Mapping[str, str | Path], music: str | Path | None = None,
                 volumes: Volumes | None = None, frequency: int = 44100) -> None:
        self.effects = {name: Path(path) for name, path in effects.items()}
        self.music_path = Path(music) if music is not None else None
        self._volumes = volumes or Volumes()
        self.frequency = frequency
        self.available = False
        self.reason = "not opened"
        self._mixer: Any = None
        self._chunks: dict[str, Any] = {}
        self._music: Any = None
        self._music_wanted = False
        self._opened_audio = False

    # -- device -------------------------------------------------------------------------------

    def open(self) -> bool:
        """Open the audio device and load the sounds; False (said once in the log) without one."""
        global _told_silent
        if self.available:
            return True
        try:
            self._open_device()
        except (ImportError, OSError, RuntimeError) as error:
            self.reason = str(error)
            self._close_device()
            if not _told_silent:
                _told_silent = True
                logger.warning("no sound (%s): the game plays silently", error)
            else:
                logger.debug("no sound: %s", error)
            return False
        self.available = True
        self.reason = ""
        self._apply_volumes()
        return True

    def _open_device(self) -> None:
        import sdl2
        from sdl2 import sdlmixer

        quiet_alsa()

        if sdl2.SDL_InitSubSystem(sdl2.SDL_INIT_AUDIO) != 0:
            raise RuntimeError(f"SDL audio: {sdl2.SDL_GetError().decode(errors='replace')}")
        self._mixer = sdlmixer
        if sdlmixer.Mix_OpenAudio(self.frequency, sdlmixer.MIX_DEFAULT_FORMAT, 2, 1024) != 0:
            sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_AUDIO)
            self._mixer = None
            raise RuntimeError(f"SDL_mixer: {sdlmixer.Mix_GetError().decode(errors='replace')}")
        self._opened_audio = True
        sdlmixer.Mix_AllocateChannels(16)
        for name, path in self.effects.items():
            chunk = sdlmixer.Mix_LoadWAV(str(path).encode())
            if not chunk:
                raise OSError(f"cannot load sound {name!r} from {path}: "
                              f"{sdlmixer.Mix_GetError().decode(errors='replace')}")
            self._chunks[name] = chunk
        if self.music_path is not None:
            music = sdlmixer.Mix_LoadMUS(str(self.music_path).encode())
            if not music:
                raise OSError(f"cannot load music from {self.music_path}: "
                              f"{sdlmixer.Mix_GetError().decode(errors='replace')}")
            self._music = music

    def close(self) -> None:
        """Stop everything and close the device; safe to call twice."""
        self._close_device()
        self.available = False
        self.reason = "closed"

    def _close_device(self) -> None:
        mixer = self._mixer
        if mixer is None:
            return
        import sdl2

        if self._opened_audio:
            mixer.Mix_HaltChannel(-1)
            mixer.Mix_HaltMusic()
        for chunk in self._chunks.values():
            mixer.Mix_FreeChunk(chunk)
        self._chunks.clear()
        if self._music is not None:
            mixer.Mix_FreeMusic(self._music)
            self._music = None
        if self._opened_audio:
            mixer.Mix_CloseAudio()
            self._opened_audio = False
            sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_AUDIO)
        self._mixer = None

    # -- playing ------------------------------------------------------------------------------

    def play(self, name: str) -> bool:
        """Play effect `name` once; False when nothing played (no device, muted).

        Raises:
            KeyError: naming an effect this player does not have.
        """
        if name not in self.effects:
            raise KeyError(f"no sound effect named {name!r}; known: {', '.join(self.effects)}")
        if not self.available or self._volumes.effective_effects <= 0.0:
            return False
        return self._mixer.Mix_PlayChannel(-1, self._chunks[name], 0) != -1

    def play_music(self) -> bool:
        """Start the music, looped; False when it cannot play."""
        self._music_wanted = True
        if not self.available or self._music is None:
            return False
        if self._mixer.Mix_PlayingMusic():
            return True
        return self._mixer.Mix_PlayMusic(self._music, -1) == 0

    def stop_music(self) -> None:
        """Stop the music."""
        self._music_wanted = False
        if self.available:
            self._mixer.Mix_HaltMusic()

    def pause_music(self) -> None:
        """Hold the music where it is (a paused game)."""
        if self.available:
            self._mixer.Mix_PauseMusic()

    def resume_music(self) -> None:
        """Go on with held music."""
        if self.available:
            self._mixer.Mix_ResumeMusic()

    @property
    def music_paused(self) -> bool:
        """True while the music is held by `pause_music`."""
        return bool(self.available and self._mixer.Mix_PausedMusic())

    @property
    def music_playing(self) -> bool:
        """True while the music plays."""
        return bool(self.available and self._mixer.Mix_PlayingMusic())

    # -- volumes ------------------------------------------------------------------------------

    @property
    def volumes(self) -> Volumes:
        """The volumes now; assign a Volumes to change them all at once."""
        return self._volumes

    @volumes.setter
    def volumes(self, value: Volumes) -> None:
        if not isinstance(value, Volumes):
            raise TypeError(f"volumes must be a Volumes, got {value!r}")
        self._volumes = value
        self._apply_volumes()

    def set_volume(self, which: str, value: float) -> None:
        """Set one volume ("master", "effects" or "music") in [0, 1].

        Raises:
            ValueError: for an unknown name or a value outside [0, 1].
        """
        if which not in ("master", "effects", "music"):
            raise ValueError(f"unknown volume {which!r}; choose master, effects or music")
        changed: dict[str, Any] = {which: _check_volume(which, value)}
        self.volumes = replace(self._volumes, **changed)

    def set_muted(self, muted: bool) -> None:
        """Silence (or un-silence) everything, keeping the volumes."""
        self.volumes = replace(self._volumes, muted=bool(muted))

    def _apply_volumes(self) -> None:
        if not self.available:
            return
        self._mixer.Mix_Volume(-1, round(MIX_MAX_VOLUME * self._volumes.effective_effects))
        self._mixer.Mix_VolumeMusic(round(MIX_MAX_VOLUME * self._volumes.effective_music))


__all__ = ["AudioPlayer", "Volumes"]
