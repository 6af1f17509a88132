"""What drawing a flush's quads costs, estimated, to choose how to draw it (no GL here).

A flush can be drawn straight onto the host's framebuffer every frame, or kept
in a layer texture that is repainted where it changed and composited. Which is
cheaper depends on what is on screen and how much of it changes: 1,000 buttons
that sit still are one copy, but 12 HUD labels that change every frame cost
less drawn directly than repainted and composited.

Costs are in "pixels blended by the UI shader", measured on llvmpipe (the
software rasteriser this project runs on, where the choice matters most; a GPU
is fast either way): a quad costs about 400 blended pixels of set-up, a draw
call about 2,000, a layer blended over the window about 1 per pixel (llvmpipe
samples a texture as slowly as it runs the UI shader), a layer copied
(glBlitFramebuffer) about 0.04 per pixel; and what llvmpipe does not overlap --
a blit, or drawing with a layer as a texture -- waits for the rasteriser,
about 20,000.

The estimate only starts the choice: after ten frames each flush's choice
follows the frame times measured with each path (`PathChooser`), which hold what
an estimate cannot know (the rasteriser's threads, a GPU, the host's own frame).
"""

from __future__ import annotations

import statistics
from collections import deque

import numpy as np

from guikit.render.base import Rect
from guikit.render.quads import H, W

# A 2,000-word page of glyph quads (1,090 small quads) measured 1.6x slower drawn
# directly than blended from its layer (wall; 2.7x in main-thread CPU: llvmpipe shades
# and bins each instance on the calling thread); 200 had the estimate draw it directly.
QUAD = 400.0
CALL = 2000.0
# A blit, or a draw that samples a layer texture: llvmpipe finishes the pending rendering
# first, on the calling thread (measured 0.1-0.7 ms).
SYNC = 20000.0
LAYER_BLEND = 1.0
LAYER_COPY = 0.04
# A mode is kept until the other one looks this much cheaper (no flapping).
HYSTERESIS = 0.15
# How fast the change rate follows what happens: the weight of the latest frame.
RATE_WEIGHT = 0.3


def quad_area(quads: np.ndarray) -> float:
    """The quads' areas, summed (overlaps counted twice)."""
    return float(np.dot(quads[:, W], quads[:, H])) if len(quads) else 0.0


def direct_cost(quads: np.ndarray, area: float | None = None) -> float:
    """Drawing `quads` (already culled to the viewport) onto the framebuffer: their areas
    (`area`, when the caller summed them already) plus per-quad set-up."""
    if not len(quads):
        return 0.0
    return (quad_area(quads) if area is None else area) + QUAD * len(quads) + CALL


def composite_cost(rects: list[Rect], *, copy: bool) -> float:
    """Putting a layer's `rects` on the framebuffer, copied or blended."""
    pixels = sum(r[2] * r[3] for r in rects)
    return pixels * (LAYER_COPY if copy else LAYER_BLEND) + CALL * len(rects) + SYNC


def repaint_cost(rects: list[Rect] | None, quads_drawn: int, everything: float) -> float:
    """Repainting damage `rects` of a layer (None: all of it, costing `everything`)."""
    if rects is None:
        return everything + CALL + SYNC
    return sum(r[2] * r[3] for r in rects) + QUAD * quads_drawn + CALL * len(rects) + SYNC


# Measured choice: frames a flush draws before its measured frame times may decide, how
# many frames of the other path a probe takes, and how often one is taken.
# (Ten: the measured choice is made a third of a second after a screen appears at 60
# fps; the estimate's choice was held for half a second before.)
WARMUP_FRAMES = 10
PROBE_FRAMES = 4
PROBE_EVERY = 120
# A change rate past CHANGING makes a flush one that changes every frame, one below STILL
# one that sits still (between the two, it stays what it was: no flapping).
CHANGING = 0.8
STILL = 0.2
# Each path's time is the median of its latest frames (a shared machine's load makes
# single frames jump by several times).
TIME_SAMPLES = 9


class PathChooser:
    """Chooses, flush by flush and frame by frame, between drawing directly and the
    cached layer.

    At first, and whenever measurements are missing, an estimate decides: it follows
    how often the flush's quads change (an exponential average) and what a change cost
    to repaint the last time one was measured; the layer wins when its composite plus
    the expected repaint is cheaper than drawing everything.

    Then measurements decide: the renderer reports the wall time from one frame's
    flush to the next frame's (`measured`), which holds everything the path costs,
    the rasteriser's work it queued included, wherever it runs (a GPU, or llvmpipe's
    threads, which the calling thread waits for at the host's swap or finish). Each
    path's time is the median of its latest frames; now and then (`PROBE_EVERY` frames) the path
    not in use is drawn for `PROBE_FRAMES` frames so that its time stays current, and
    the faster one is kept.
    """

    __slots__ = ("_medians", "change_rate", "changing", "estimating", "frames", "layered",
                 "probe_left", "repaint", "samples", "since_probe")

    def __init__(self) -> None:
        self.change_rate = 0.0
        self.repaint: float | None = None
        self.layered = True
        self.frames = 0
        # The latest seconds per frame with the layer (True) and drawn directly (False).
        self.samples: dict[bool, deque[float]] = {}
        self.since_probe = 0
        self.probe_left = 0
        # Whether the flush changes every frame (the change rate past CHANGING) or sits
        # still (below STILL); and whether the estimate decides again since that flipped.
        self.changing = False
        self.estimating = False
        # Each path's median as last worked out: a frame adds a sample to one path only.
        self._medians: dict[bool, float] = {}

    @property
    def times(self) -> dict[bool, float]:
        """The measured seconds per frame of each path (the median of its latest frames)."""
        medians = self._medians
        for path, values in self.samples.items():
            if values and path not in medians:
                medians[path] = statistics.median(values)
        return dict(medians)

    def observe(self, changed: bool) -> None:
        """Note whether this frame's quads changed.

        A flush that starts changing every frame, or stops (a reveal begins, a drag
        ends), forgets the frame times measured before: they timed other frames. The
        estimate decides again until the next probe measures the path it did not take
        (no probe at once: it would draw the slower path for a few frames at each start
        and stop)."""
        self.change_rate += RATE_WEIGHT * ((1.0 if changed else 0.0) - self.change_rate)
        if self.changing != (self.change_rate > (STILL if self.changing else CHANGING)):
            self.changing = not self.changing
            if self.frames > WARMUP_FRAMES:
                self.samples.clear()
                self._medians.clear()
                self.probe_left = 0
                self.since_probe = 0
                self.estimating = True

    def measured_repaint(self, cost: float) -> None:
        """Note what repainting this frame's damage cost (layer path only)."""
        self.repaint = cost if self.repaint is None else 0.5 * (self.repaint + cost)

    def measured(self, layered: bool, seconds: float) -> None:
        """Note the wall time of a whole frame drawn by the given path."""
        values = self.samples.get(layered)
        if values is None:
            values = self.samples[layered] = deque(maxlen=TIME_SAMPLES)
        values.append(seconds)
        self._medians.pop(layered, None)

    def forget_times(self) -> None:
        """What the flush shows changed beyond comparison (a new size): measure again."""
        self.samples.clear()
        self._medians.clear()
        self.frames = 0
        self.probe_left = 0
        self.since_probe = 0
        self.estimating = False

    def choose(self, direct: float, composite: float) -> bool:
        """True for the layer path, False to draw directly, for this frame."""
        self.frames += 1
        estimated = self._estimate(direct, composite)
        if self.frames <= WARMUP_FRAMES:
            self.layered = estimated
            return estimated
        if self.probe_left:
            self.probe_left -= 1
            return not self.layered
        times = self.times
        if self.estimating and len(times) < 2 and self.since_probe < PROBE_EVERY:
            self.since_probe += 1
            self.layered = estimated
            return estimated
        self.estimating = False
        if len(times) < 2 or self.since_probe >= PROBE_EVERY:
            # Draw the other path a few frames to measure it (again).
            self.since_probe = 0
            self.probe_left = PROBE_FRAMES - 1
            return not self.layered
        self.since_probe += 1
        layer, plain = times[True], times[False]
        if self.layered:
            self.layered = layer <= plain * (1.0 + HYSTERESIS)
        else:
            self.layered = layer * (1.0 + HYSTERESIS) < plain
        return self.layered

    def _estimate(self, direct: float, composite: float) -> bool:
        repaint = direct if self.repaint is None else self.repaint
        layered = composite + self.change_rate * repaint
        if self.layered:
            return layered <= direct * (1.0 + HYSTERESIS)
        return layered * (1.0 + HYSTERESIS) < direct
