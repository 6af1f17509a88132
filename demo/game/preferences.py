"""The demo's settings (graphics, audio, mouse), saved as versioned JSON beside the bindings.

The same guarantees as the key bindings (see guikit.savefile): `save` writes
atomically, and `load` never raises. A missing file gives the defaults. A
corrupt or truncated one gives the defaults, is moved aside to
``settings.json.bad`` and logs one warning. A file from a newer version of the
game is left where it is (a newer game still wants it) and the defaults are
used with one warning. A single bad value (a volume of 7, an unknown AO mode)
falls back to its default alone, and the rest of the file is kept.

Two game instances may run at once, each changing different settings. `save`
writes only the settings this instance changed since it loaded (or last saved)
them: under the file's lock (`guikit.savefile.locked`) it re-reads the file and
keeps every other setting as it is there, so one instance's music volume never
undoes the other's field of view. The other instance's values are not taken
into this one's settings in memory (they were not applied here); the next start
reads them. A file from a newer version met by a save is moved aside to
``settings.json.newer`` first, a corrupt one to ``settings.json.bad`` (both
numbered, never over an earlier copy).
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import savefile
from guikit.errors import shown
from guikit.i18n.catalogs import normal_code
from guikit.input import config_dir

from .actions import APP_NAME

logger = logging.getLogger(__name__)

SETTINGS_FILE = "settings.json"
FORMAT_VERSION = 1

AO_QUALITIES = ("low", "medium", "high")
"""AO quality levels, cheapest first (see `AO_QUALITY_PARAMS`)."""

AO_QUALITY_PARAMS: dict[str, dict[str, float]] = {
    "low": {"sample_count": 8, "gtao_steps": 4, "gtao_slices": 2, "resolution_scale": 0.5},
    "medium": {"sample_count": 14, "gtao_steps": 8, "gtao_slices": 3, "resolution_scale": 0.5},
    "high": {"sample_count": 14, "gtao_steps": 12, "gtao_slices": 4, "resolution_scale": 1.0},
}
"""The AO parameters each quality level sets ("medium" is the scene's default). Every value
lies within its `guikit.scene.params.SPECS` range (sample_count tops out at 14, so "high"
gets its extra cost from a full-resolution AO map instead)."""

RESOLUTIONS = ("640x360", "960x540", "1280x720", "1600x900", "1920x1080", "2560x1440")
"""Window sizes the Graphics tab offers."""

RENDER_SCALES = ("auto", 0.25, 0.5, 0.75, 1.0)
"""What the render-scale setting may be: "auto", or any number in 0.25..1."""

FPS_CAPS = ("auto", 30.0, 60.0, 120.0, 144.0, 0.0)
"""The frame caps the Graphics tab offers ("auto": the display's rate; 0: none)."""


def _choice(options: tuple[Any, ...]) -> Callable[[Any], Any]:
    def check(value: Any) -> Any:
        if value not in options:
            raise ValueError(f"expected one of {', '.join(map(str, options))}")
        return value
    return check


def _number(low: float, high: float) -> Callable[[Any], float]:
    def check(value: Any) -> float:
        # The range test alone also refuses NaN and infinity, and unlike math.isfinite
        # it does not overflow on an integer of hundreds of digits from the file.
        if isinstance(value, bool) or not isinstance(value, int | float) \
                or not low <= value <= high:
            raise ValueError(f"expected a number from {low:g} to {high:g}")
        return float(value)
    return check


def _flag(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError("expected true or false")
    return value


def _render_scale(value: Any) -> float | str:
    if value == "auto":
        return "auto"
    return _number(0.25, 1.0)(value)


def _ao_mode(value: Any) -> str:
    from guikit.scene.params import MODES

    return _choice(MODES)(value)


@dataclass
class Preferences:
    """Every setting of the Graphics and Audio tabs, and the mouse.

    Attributes:
        ao_mode: the AO mode (one of guikit.scene.params.MODES).
        ao_quality: "low", "medium" or "high" (see AO_QUALITY_PARAMS).
        render_scale: "auto" (hold 30 fps) or a fixed 3D scale in 0.25..1.
        vsync: wait for the display's refresh.
        fullscreen: a borderless fullscreen window.
        resolution: the window size "WxH" when not fullscreen.
        fov: vertical field of view in degrees, 30..100 (45, the scene camera's, by default).
        mouse_sensitivity: mouse-look speed, 0.2..3 (1 is the default speed).
        mouse_capture: captured-mouse look (relative mouse mode) instead of dragging.
        show_frame_time: the HUD's frame-time readout (off by default).
        reduce_motion: screens change and widgets ease at once instead of moving
            (`guikit.anim.reduce_motion`; off by default).
        fps_cap: the most frames a second when the swap does not wait for the display
            (vsync off or refused): "auto" (the display's refresh rate, 60 when
            unknown), or a number of frames, 0 for no cap.
        language: the language of every screen ("de"), or "" for the system's (English
            when the game does not have it).
        master_volume: 0..1, scales everything.
        effects_volume: 0..1, sound effects.
        music_volume: 0..1, the background music.
        mute: silence without losing the volumes.
    """

    ao_mode: str = "ssao"
    ao_quality: str = "medium"
    render_scale: float | str = "auto"
    vsync: bool = True
    fullscreen: bool = False
    resolution: str = "1280x720"
    fov: float = 45.0
    mouse_sensitivity: float = 1.0
    mouse_capture: bool = False
    show_frame_time: bool = False
    reduce_motion: bool = False
    master_volume: float = 0.8
    effects_volume: float = 0.8
    music_volume: float = 0.5
    mute: bool = False
    fps_cap: float | str = "auto"
    language: str = ""

    def __post_init__(self) -> None:
        # The values as last loaded or saved: a setting that differs is one this
        # instance changed, the only kind `save` writes over the file's own. Made
        # rather than loaded, every setting counts as changed: saving writes them all.
        self._saved: dict[str, Any] = {}

    def _values(self) -> dict[str, Any]:
        return {name: getattr(self, name) for name in _CHECKS}

    def changed(self) -> tuple[str, ...]:
        """The settings changed here since they were loaded or last saved (all of them for
        settings made rather than loaded)."""
        return tuple(name for name, value in self._values().items()
                     if self._saved.get(name, _UNSET) != value)

    def to_dict(self) -> dict[str, Any]:
        """The file content of these settings alone (what `save` writes to a new file)."""
        return {"version": FORMAT_VERSION, "settings": dataclasses.asdict(self)}

    def set(self, name: str, value: Any) -> None:
        """Set one setting, checked like a loaded one.

        Raises:
            ValueError: naming the setting and the value (unknown names too).
        """
        check = _CHECKS.get(name)
        if check is None:
            raise ValueError(f"unknown setting {name!r}; known: {', '.join(_CHECKS)}")
        try:
            setattr(self, name, check(value))
        except ValueError as error:
            raise ValueError(f"setting {name!r} = {shown(value)}: {error}") from None

    def save(self, path: str | Path) -> bool:
        """Write the settings changed here into the file as it is now; False when it cannot.

        Under the file's lock the file is re-read; the settings this instance
        changed replace theirs, the others keep the file's values (a missing or bad
        one takes this instance's), and the result is written atomically. A
        read-only folder must not stop the game: the settings stay in effect for
        this run and one warning says why they will not come back.
        """
        target = Path(path)
        try:
            with savefile.locked(target):
                table = self._merged_with(self._on_disk(target))
                savefile.write_json_atomically(target, {"version": FORMAT_VERSION,
                                                        "settings": table})
        except OSError as error:
            logger.warning("settings not saved to %s: %s", path, error)
            return False
        self._saved = self._values()
        return True

    def _merged_with(self, on_disk: dict[str, Any]) -> dict[str, Any]:
        changed = set(self.changed())
        return {name: on_disk[name] if name in on_disk and name not in changed else value
                for name, value in self._values().items()}

    @staticmethod
    def _on_disk(target: Path) -> dict[str, Any]:
        """The valid settings the file holds now; a bad or newer file is moved aside.

        Raises:
            OSError: when the file is there but cannot be read (it is not overwritten).
        """
        data, problems = savefile.read_json_object(target)
        if data is None:
            if problems and problems[0].startswith("cannot read it"):
                raise OSError(f"cannot read {target} to keep its other settings "
                              f"({problems[0]})")
            if problems:
                logger.warning("settings file %s is unusable (%s); %s; writing this "
                               "game's settings", target, "; ".join(problems),
                               savefile.move_aside(target))
            return {}
        version = data.get("version")
        if _is_newer(version):
            logger.warning("settings file %s is from a newer version (%s); %s; writing this "
                           "game's settings", target, version,
                           savefile.move_aside(target, ".newer"))
            return {}
        values, _problems = _valid_values(data)
        return values

    @classmethod
    def load(cls, path: str | Path) -> Preferences:
        """The saved settings, or the defaults; never raises (see the module's docstring).

        The defaults given for a missing or unusable file count as loaded: a save
        writes only what changes after this, not defaults over another instance's file.
        """
        prefs = cls._load(Path(path))
        prefs._saved = prefs._values()
        return prefs

    @classmethod
    def _load(cls, target: Path) -> Preferences:
        with savefile.locked_if_possible(target):
            savefile.remove_stale_temporaries(target)
            data, problems = savefile.read_json_object(target)
            if data is None:
                if problems:
                    where = savefile.move_aside(target)
                    logger.warning("settings file %s is unusable (%s); %s; using the defaults",
                                   target, "; ".join(problems), where)
                return cls()
        version = data.get("version")
        if _is_newer(version):
            logger.warning("settings file %s is from a newer version (%s); using the defaults "
                           "and leaving it as it is", target, version)
            return cls()
        prefs, problems = cls._from_data(data)
        if problems:
            logger.warning("settings file %s: %s; those use their defaults", target,
                           "; ".join(problems))
        return prefs

    @classmethod
    def _from_data(cls, data: dict[str, Any]) -> tuple[Preferences, list[str]]:
        prefs = cls()
        values, problems = _valid_values(data)
        for name, value in values.items():
            setattr(prefs, name, value)
        return prefs, problems

    def window_size(self) -> tuple[int, int]:
        """`resolution` as (width, height)."""
        width, height = self.resolution.split("x")
        return int(width), int(height)


def _is_newer(version: Any) -> bool:
    return isinstance(version, int) and not isinstance(version, bool) and version > FORMAT_VERSION


def _valid_values(data: dict[str, Any]) -> tuple[dict[str, Any], list[str]]:
    """The settings of a file's content that pass their checks, and what is wrong."""
    table = data.get("settings")
    if data.get("version") != FORMAT_VERSION or not isinstance(table, dict):
        return {}, [f"expected {{\"version\": {FORMAT_VERSION}, \"settings\": {{...}}}}"]
    values, problems = {}, []
    scratch = Preferences()
    for name, value in table.items():
        try:
            scratch.set(str(name), value)
        except ValueError as error:
            problems.append(str(error))
        else:
            values[str(name)] = getattr(scratch, str(name))
    return values, problems


_UNSET = object()


def _language(value: Any) -> str:
    if value == "":
        return ""
    code = normal_code(value) if isinstance(value, str) else None
    if code is None:
        raise ValueError('expected a language code such as "de", or "" for the system\'s')
    return code


_CHECKS: dict[str, Callable[[Any], Any]] = {
    "language": _language,
    "ao_mode": _ao_mode,
    "ao_quality": _choice(AO_QUALITIES),
    "render_scale": _render_scale,
    "vsync": _flag,
    "fullscreen": _flag,
    "resolution": _choice(RESOLUTIONS),
    "fov": _number(30.0, 100.0),
    "mouse_sensitivity": _number(0.2, 3.0),
    "mouse_capture": _flag,
    "show_frame_time": _flag,
    "reduce_motion": _flag,
    "master_volume": _number(0.0, 1.0),
    "effects_volume": _number(0.0, 1.0),
    "music_volume": _number(0.0, 1.0),
    "mute": _flag,
    "fps_cap": lambda value: "auto" if value == "auto" else _number(0.0, 1000.0)(value),
}


def preferences_path(directory: str | Path | None = None) -> Path:
    """Where the demo keeps its settings: beside the key bindings."""
    return config_dir(APP_NAME, directory) / SETTINGS_FILE


__all__ = ["AO_QUALITIES", "AO_QUALITY_PARAMS", "FORMAT_VERSION", "FPS_CAPS", "RENDER_SCALES",
           "RESOLUTIONS", "SETTINGS_FILE", "Preferences", "preferences_path"]
