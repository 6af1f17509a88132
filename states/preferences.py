"""The demo's settings (graphics, audio, mouse), saved as versioned JSON beside the bindings.

The same guarantees as the key bindings (see guikit.savefile): `save` writes
atomically, and `load` never raises. A missing file gives the defaults. A
corrupt or truncated one gives the defaults, is moved aside to
``settings.json.bad`` and logs one warning. A file from a newer version of the
game is left where it is (a newer game still wants it) and the defaults are
used with one warning. A single bad value (a volume of 7, an unknown AO mode)
falls back to its default alone, and the rest of the file is kept.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import savefile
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
        if isinstance(value, bool) or not isinstance(value, int | float) \
                or not math.isfinite(value) or not low <= value <= high:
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
        fps_cap: the most frames a second when the swap does not wait for the display
            (vsync off or refused): "auto" (the display's refresh rate, 60 when
            unknown), or a number of frames, 0 for no cap.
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
    master_volume: float = 0.8
    effects_volume: float = 0.8
    music_volume: float = 0.5
    mute: bool = False
    fps_cap: float | str = "auto"

    def to_dict(self) -> dict[str, Any]:
        """The file content `save` writes."""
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
            raise ValueError(f"setting {name!r} = {value!r}: {error}") from None

    def save(self, path: str | Path) -> bool:
        """Write the settings atomically; False (with one warning) when it cannot be written.

        A read-only folder must not stop the game: the settings stay in effect for
        this run and the warning says why they will not come back.
        """
        try:
            savefile.write_json_atomically(Path(path), self.to_dict())
        except OSError as error:
            logger.warning("settings not saved to %s: %s", path, error)
            return False
        return True

    @classmethod
    def load(cls, path: str | Path) -> Preferences:
        """The saved settings, or the defaults; never raises (see the module's docstring)."""
        target = Path(path)
        savefile.remove_stale_temporaries(target)
        data, problems = savefile.read_json_object(target)
        if data is None:
            if problems:
                where = savefile.move_aside(target)
                logger.warning("settings file %s is unusable (%s); %s; using the defaults",
                               target, "; ".join(problems), where)
            return cls()
        version = data.get("version")
        if isinstance(version, int) and not isinstance(version, bool) \
                and version > FORMAT_VERSION:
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
        table = data.get("settings")
        if data.get("version") != FORMAT_VERSION or not isinstance(table, dict):
            return prefs, [f"expected {{\"version\": {FORMAT_VERSION}, \"settings\": {{...}}}}"]
        problems = []
        for name, value in table.items():
            try:
                prefs.set(str(name), value)
            except ValueError as error:
                problems.append(str(error))
        return prefs, problems

    def window_size(self) -> tuple[int, int]:
        """`resolution` as (width, height)."""
        width, height = self.resolution.split("x")
        return int(width), int(height)


_CHECKS: dict[str, Callable[[Any], Any]] = {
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
