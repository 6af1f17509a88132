"""Dynamic resolution: pick the 3D render scale from measured frame times.

Pure Python (no GL): feed `AutoScale.update` each frame's duration and give
the scale it returns to `SceneRenderer.render_scale`. The scene passes are
raster-bound on a software rasterizer, so their cost goes roughly with the
scale squared; the controller uses that to size its steps down and to decide
whether a step up would still hold the target.

Hysteresis, so the scale does not flicker:

- it judges the median of a window of frames, never one frame, and drops the
  first frames after a change (the new targets are allocated then);
- it steps down when the median misses the target by a quarter, or misses
  it at all in two windows running, as far as the square law says is needed
  (at least one step), but steps up one step at a time and only when the
  square law predicts the frame would still have `headroom` to spare at the
  higher scale;
- a step up needs `up_votes` windows in a row that predict it holds;
- a scale it had to leave because it was too slow is not tried again for
  `retry_windows` windows, twice as long each time it fails again (on a
  noisy machine a scale at the edge would otherwise be retried every few
  seconds).
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field

MIN_SCALE = 0.25
MAX_SCALE = 1.0
MODE_MIN_SCALE = {"ssao": 0.5}
"""Per-mode floors: below 0.5 Luna's 14-sample noise is blurred over fewer AO
texels than a column base spans."""


@dataclass
class AutoScale:
    """Holds a target frame rate by adjusting the render scale.

    Args:
        target_fps: frames per second to hold (default 30).
        scale: the scale to start from.
        low / high: the range the scale stays in (within 0.25 .. 1).
        quantum: the scale moves in multiples of this (so the targets are
            resized rarely and to a few sizes only).
        window: frames per judgement (their median is compared to the target).
        settle: frames ignored after a change.
        headroom: a step up needs the predicted frame time below this fraction
            of the target.
        up_votes: windows in a row that must predict a step up holds.
        retry_windows: windows before a scale left for being too slow is tried
            again (doubling with each failure of that scale).

    Raises:
        ValueError: a target that is not a positive finite number, or a bad range.
    """

    target_fps: float = 30.0
    scale: float = 1.0
    low: float = MIN_SCALE
    high: float = MAX_SCALE
    quantum: float = 0.05
    window: int = 10
    settle: int = 2
    headroom: float = 0.9
    up_votes: int = 2
    retry_windows: int = 20
    changes: int = 0
    _samples: list[float] = field(default_factory=list, repr=False)
    _skip: int = field(default=0, repr=False)
    _blocked: dict[float, int] = field(default_factory=dict, repr=False)
    _failures: dict[float, int] = field(default_factory=dict, repr=False)
    _votes: int = field(default=0, repr=False)
    _slow: int = field(default=0, repr=False)
    _mode: str | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.set_target_fps(self.target_fps)
        if not MIN_SCALE <= self.low <= self.high <= MAX_SCALE:
            raise ValueError(f"need {MIN_SCALE} <= low <= high <= {MAX_SCALE}, "
                             f"got low={self.low!r} high={self.high!r}")
        if self.window < 1 or self.settle < 0 or not 0.0 < self.quantum <= 0.25:
            raise ValueError(f"bad AutoScale settings: window={self.window!r}, "
                             f"settle={self.settle!r}, quantum={self.quantum!r}")
        self.scale = self._clamp(self.scale, None)

    def set_target_fps(self, fps: float) -> None:
        """Change the frame rate to hold (ValueError unless a positive finite number)."""
        if isinstance(fps, bool) or not isinstance(fps, int | float) or \
                not math.isfinite(fps) or fps <= 0:
            raise ValueError(f"target_fps must be a positive number, got {fps!r}")
        self.target_fps = float(fps)
        self._samples.clear()

    def floor(self, mode: str | None) -> float:
        """The lowest scale allowed for an AO mode (0.5 for "ssao", else `low`)."""
        return max(self.low, MODE_MIN_SCALE.get(mode or "", self.low))

    def update(self, frame_seconds: float, mode: str | None = None) -> float:
        """Take one frame's duration (seconds) and return the scale to render at next.

        Frame times that are not finite or not positive are ignored (a clock
        jump or a paused game says nothing about the renderer).
        """
        if mode != self._mode:
            self._mode = mode
            self._set(self._clamp(self.scale, mode))
        if not math.isfinite(frame_seconds) or frame_seconds <= 0.0:
            return self.scale
        if self._skip > 0:
            self._skip -= 1
            return self.scale
        self._samples.append(frame_seconds)
        if len(self._samples) >= self.window:
            self._judge(statistics.median(self._samples), mode)
            self._samples.clear()
        return self.scale

    def _judge(self, median: float, mode: str | None) -> None:
        self._blocked = {s: n - 1 for s, n in self._blocked.items() if n > 1}
        target = 1.0 / self.target_fps
        scale = self.scale
        self._slow = self._slow + 1 if median > target else 0
        if median > 1.25 * target or self._slow >= 2:
            # Square law, aiming a little under the target; at least one step.
            wanted = scale * math.sqrt(self.headroom * target / median)
            lower = min(self._quantise(wanted), self._quantise(scale - self.quantum))
            lower = self._clamp(lower, mode)
            self._slow = 0
            if lower < scale:
                key = round(scale, 6)
                self._failures[key] = self._failures.get(key, 0) + 1
                self._blocked[key] = self.retry_windows * 2 ** min(self._failures[key] - 1, 8)
                self._set(lower)
            return
        if median > target:
            return  # one slow window: wait for the next before acting
        higher = self._clamp(self._quantise(scale + self.quantum), mode)
        predicted = median * (higher / scale) ** 2
        if higher > scale and predicted < self.headroom * target and \
                round(higher, 6) not in self._blocked:
            self._votes += 1
            if self._votes >= self.up_votes:
                self._set(higher)
        else:
            self._votes = 0

    def _quantise(self, value: float) -> float:
        return round(math.floor(value / self.quantum + 1e-6) * self.quantum, 6)

    def _clamp(self, value: float, mode: str | None) -> float:
        return min(self.high, max(self.floor(mode), value))

    def _set(self, scale: float) -> None:
        self._votes = 0
        if scale != self.scale:
            self.scale = scale
            self.changes += 1
            self._skip = self.settle
        self._samples.clear()


__all__ = ["MAX_SCALE", "MIN_SCALE", "MODE_MIN_SCALE", "AutoScale"]
