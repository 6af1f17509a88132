"""A frame-rate cap for when the swap does not wait for the display.

With vsync on, `SwapBuffers` blocks until the display's refresh, so a menu
draws 60 frames a second and the CPU rests in between. When the driver refuses
a swap interval (llvmpipe under Xvfb, some remote desktops), or the player
turned vsync off, nothing waits: an idle menu redraws as fast as it can and
burns a core. `FrameCap` sleeps out the rest of each frame's period instead.

It keeps a deadline that advances by one period per frame (so a frame that ran
long does not make the next ones short), and only sleeps when there is time
left; a frame slower than the period is not slowed further.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

DEFAULT_FPS = 60.0
"""The cap when the display's refresh rate is unknown."""

_SWAP_WAITS = 0.5
"""A vsync that works makes frames last about one period; frames shorter than this
fraction of it (on average) mean the swap did not wait, and the cap steps in."""


def checked_fps(value: float | None, what: str = "fps_cap") -> float | None:
    """A cap in frames per second: None (automatic), 0 (no cap) or a positive number.

    Raises:
        ValueError: naming `what` and the value, for a negative, non-finite or
            non-numeric one.
    """
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) or \
            not math.isfinite(value) or value < 0:
        raise ValueError(f"{what} must be 0 (no cap) or a positive number of frames per "
                         f"second, got {value!r}")
    return float(value)


class FrameCap:
    """Sleeps so that frames come no faster than `fps` a second.

    Args:
        fps: the most frames per second; 0 for no cap.
        clock: seconds, monotonic (`time.perf_counter`).
        sleep: sleeps for the given seconds (`time.sleep`).

    Attributes:
        slept: the seconds slept in all (for tests and figures).
    """

    def __init__(self, fps: float = DEFAULT_FPS, *, clock: Callable[[], float] = time.perf_counter,
                 sleep: Callable[[float], None] = time.sleep) -> None:
        self.fps = fps
        self._clock = clock
        self._sleep = sleep
        self._deadline: float | None = None
        self._short = 0.0  # a moving average of the frames' length, in periods
        self.slept = 0.0

    @property
    def fps(self) -> float:
        """The cap (0: none)."""
        return self._fps

    @fps.setter
    def fps(self, value: float) -> None:
        checked = checked_fps(value, "fps")
        self._fps = 0.0 if checked is None else checked
        self._deadline = None

    @property
    def period(self) -> float:
        """Seconds per frame at the cap (0 without one)."""
        return 1.0 / self._fps if self._fps > 0 else 0.0

    def swap_waits(self, frame_seconds: float) -> bool:
        """Whether frames of this length (with vsync asked for) show that the swap waits.

        Averaged over the last frames, so one quick frame does not switch the cap on.
        """
        period = self.period
        if period <= 0:
            return True
        share = min(4.0, max(0.0, frame_seconds / period))
        # From "it does not wait" (the cap on): a waiting swap shows within a few frames,
        # and until then the cap costs it nothing (its frames already last a period).
        self._short = 0.8 * self._short + 0.2 * share
        return self._short >= _SWAP_WAITS

    def wait(self) -> float:
        """Sleep until this frame's period is over; the seconds slept (0 without a cap)."""
        period = self.period
        if period <= 0:
            return 0.0
        now = self._clock()
        if self._deadline is None or now - self._deadline > period:
            # The first frame, or far behind (a stall, a breakpoint): start over from now.
            self._deadline = now + period
            return 0.0
        left = self._deadline - now
        self._deadline += period
        if left <= 0:
            return 0.0
        self._sleep(left)
        self.slept += left
        return left


__all__ = ["DEFAULT_FPS", "FrameCap", "checked_fps"]
