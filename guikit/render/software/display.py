"""What the software renderer's canvas shows, command by command, and what a new frame
changes there (no GL, no pygame here).

A frame is a list of items: draw lists replayed at the top level (kept by
reference, with their version and offset, so an unchanged menu costs one identity
check) and commands drawn straight into the frame. The display keeps, per item,
a `Run`: the commands it drew (a copy: draw lists change in place), where each
one lands on the canvas (a box, cut to its clip) and the clip in force before it.

A new frame is compared run by run. A draw list patched in place (a caption, a
hover, a slider's thumb) says which of its commands it rewrote
(`DrawList.rows_changed_since`), and only those are compared; a list that grew or
shrank is compared from both ends. The boxes of the commands that differ, where
they were and where they are now, are the damage: the renderer repaints only
there.
"""

from __future__ import annotations

import itertools
import operator
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from guikit.render.software.raster import Rasteriser, Span, clip_span, cut

if TYPE_CHECKING:
    from guikit.render.base import CommandList

_CLIPS = ("clip", "unclip")
_EMPTY_BOX = (0, 0, 0, 0)


class Replay:
    """A draw list replayed at the top of a frame: kept by reference, with its version."""

    __slots__ = ("drawing", "dx", "dy", "version")

    def __init__(self, drawing: CommandList, dx: float, dy: float) -> None:
        self.drawing = drawing
        self.version = drawing.version
        self.dx = dx
        self.dy = dy


def shift_command(command: tuple[Any, ...], dx: float, dy: float) -> tuple[Any, ...]:
    """A command moved by (dx, dy)."""
    if not (dx or dy):
        return command
    kind = command[0]
    if kind == "fill" or kind == "clip":
        x, y, w, h = command[1]
        return (kind, (x + dx, y + dy, w, h), *command[2:])
    if kind == "image" or kind == "nine":
        x, y, w, h = command[2]
        return (kind, command[1], (x + dx, y + dy, w, h), *command[3:])
    if kind == "text":
        x, y = command[2]
        return (kind, command[1], (x + dx, y + dy), *command[3:])
    return command


class Run:
    """One item of the frame as the canvas shows it.

    Attributes:
        source: the replayed draw list, or None for commands drawn into the frame.
        version: the source's version when it was shown.
        raw: the commands as queued (unshifted), a copy.
        commands: the commands moved to where they are drawn (`raw` itself when the
            offset is zero).
        boxes: (n, 4) int64 canvas boxes (x0, y0, x1, y1) each command may touch, cut to
            its clip and the canvas; all zero for none (and for clip commands).
        clips: n + 1 clip spans (or None): the clip in force before each command, and
            after the last.
        stack_in: the clips pushed before the run (an earlier item may push a clip
            that this one pops); stack_out: those in force after it.
    """

    __slots__ = ("boxes", "clips", "commands", "dx", "dy", "raw", "source", "stack_in",
                 "stack_out", "version")

    def __init__(self, source: CommandList | None, raw: list[tuple[Any, ...]], dx: float,
                 dy: float, version: int) -> None:
        self.source = source
        self.version = version
        self.dx = dx
        self.dy = dy
        self.raw = raw
        self.commands = raw if not (dx or dy) else [shift_command(c, dx, dy) for c in raw]
        self.boxes = np.zeros((0, 4), np.int64)
        self.clips: list[Span | None] = [None]
        self.stack_in: tuple[Span, ...] = ()
        self.stack_out: tuple[Span, ...] = ()

    def same_place(self, item: Replay | list[tuple[Any, ...]]) -> bool:
        """Whether `item` is of the same kind and drawn at the same offset, so that its
        commands can be compared with this run's one by one."""
        if isinstance(item, Replay):
            return self.source is not None and item.dx == self.dx and item.dy == self.dy
        return self.source is None


class Display:
    """The runs the canvas shows, and the damage a new frame makes.

    Args:
        raster: finds where commands land (the tiles of texts and 9-slices).
    """

    def __init__(self, raster: Rasteriser) -> None:
        self.raster = raster
        self.runs: list[Run] = []
        self.size = (0, 0)
        self.valid = False

    def forget(self) -> None:
        """The canvas no longer shows the runs (resized, released)."""
        self.runs = []
        self.valid = False

    def update(self, items: Sequence[Replay | tuple[Any, ...]], size: tuple[int, int]
               ) -> np.ndarray | None:
        """Take a new frame's items; returns the damaged (x0, y0, x1, y1) boxes, or None
        when nothing is known of what the canvas shows (repaint all of it)."""
        groups = _group(items)
        if not self.valid or size != self.size:
            self.size = size
            self.runs = self._build_all(groups)
            self.valid = True
            return None
        damage: list[np.ndarray] = []
        if len(groups) != len(self.runs):
            damage.extend(run.boxes for run in self.runs)
            self.runs = self._build_all(groups)
            damage.extend(run.boxes for run in self.runs)
            return _non_empty(damage)
        stack: tuple[Span, ...] = ()
        for index, (run, group) in enumerate(zip(self.runs, groups, strict=True)):
            if not run.same_place(group) or run.stack_in != stack:
                damage.append(run.boxes)
                self.runs[index] = run = self._build(group, stack)
                damage.append(run.boxes)
                stack = run.stack_out
                continue
            hint: list[tuple[int, int]] | None = None
            if isinstance(group, Replay):
                same_list = group.drawing is run.source
                if same_list and group.version == run.version:
                    stack = run.stack_out
                    continue
                # Another list (a container recomposed) is compared command by command.
                hint = group.drawing.rows_changed_since(run.version) if same_list else None
                new_raw = list(group.drawing.commands)
            else:
                new_raw = group
                if new_raw == run.raw:
                    stack = run.stack_out
                    continue
            replacement = self._update_run(run, new_raw, hint, damage)
            if replacement is not None:
                self.runs[index] = run = replacement
            if isinstance(group, Replay):
                run.source, run.version = group.drawing, group.version
            stack = run.stack_out
        return _non_empty(damage)

    # -- building and patching runs ---------------------------------------------------------

    def _build_all(self, groups: list[Replay | list[tuple[Any, ...]]]) -> list[Run]:
        runs = []
        stack: tuple[Span, ...] = ()
        for group in groups:
            runs.append(self._build(group, stack))
            stack = runs[-1].stack_out
        return runs

    def _build(self, group: Replay | list[tuple[Any, ...]], stack: tuple[Span, ...]) -> Run:
        if isinstance(group, Replay):
            run = Run(group.drawing, list(group.drawing.commands), group.dx, group.dy,
                      group.version)
        else:
            run = Run(None, group, 0.0, 0.0, 0)
        self._measure(run, stack)
        return run

    def _measure(self, run: Run, stack: tuple[Span, ...]) -> None:
        """Work out every box and clip of `run`, the clips `stack` pushed before it."""
        run.stack_in = stack
        run.boxes, run.clips, run.stack_out = self._boxes(run.commands, stack)

    def _boxes(self, commands: Sequence[tuple[Any, ...]], stack_in: tuple[Span, ...]
               ) -> tuple[np.ndarray, list[Span | None], tuple[Span, ...]]:
        """Boxes and clips-before of `commands`, and the clips pushed after them."""
        stack: list[Span] = list(stack_in)
        clips: list[Span | None] = []
        boxes = []
        box = self._box
        for command in commands:
            current = stack[-1] if stack else None
            clips.append(current)
            kind = command[0]
            if kind == "clip":
                span = clip_span(command[1])
                if current is not None:
                    span = (max(span[0], current[0]), min(span[1], current[1]),
                            max(span[2], current[2]), min(span[3], current[3]))
                stack.append(span)
                boxes.append(_EMPTY_BOX)
            elif kind == "unclip":
                if stack:
                    stack.pop()
                boxes.append(_EMPTY_BOX)
            else:
                boxes.append(box(command, current))
        clips.append(stack[-1] if stack else None)
        array = np.array(boxes, np.int64).reshape(-1, 4)
        return array, clips, tuple(stack)

    def _box(self, command: tuple[Any, ...], clip: Span | None) -> tuple[int, int, int, int]:
        extent = self.raster.extent(command)
        if extent is None:
            return _EMPTY_BOX
        span = cut(*extent, clip, self.size)
        if span is None:
            return _EMPTY_BOX
        c0, c1, r0, r1 = span
        return (c0, r0, c1, r1)

    def _update_run(self, run: Run, new_raw: list[tuple[Any, ...]],
                    hint: list[tuple[int, int]] | None, damage: list[np.ndarray]) -> Run | None:
        """Bring `run` to `new_raw`, adding the damage; returns a replacement run, or None
        when `run` was patched in place."""
        old_raw = run.raw
        if len(old_raw) == len(new_raw):
            ranges = hint if hint is not None else [(0, len(new_raw))]
            changed = sorted({i for a, b in ranges for i in itertools.compress(
                range(a, b), map(operator.ne, old_raw[a:b], new_raw[a:b]))})
            if not changed:
                run.raw = new_raw
                if not (run.dx or run.dy):
                    run.commands = new_raw
                return None
            if any(old_raw[i][0] in _CLIPS or new_raw[i][0] in _CLIPS for i in changed):
                return self._rebuild_from(run, new_raw, changed[0], len(old_raw) - changed[0],
                                          damage)
            shifted = run.commands if (run.dx or run.dy) else new_raw
            rows = np.array(changed, np.int64)
            damage.append(run.boxes[rows])
            for i in changed:
                command = new_raw[i] if not (run.dx or run.dy) else \
                    shift_command(new_raw[i], run.dx, run.dy)
                shifted[i] = command
                run.boxes[i] = self._box(command, run.clips[i])
            damage.append(run.boxes[rows])
            run.raw = new_raw
            run.commands = shifted
            return None
        head, tail = _common_ends(old_raw, new_raw)
        middle_old = old_raw[head:len(old_raw) - tail]
        middle_new = new_raw[head:len(new_raw) - tail]
        if any(c[0] in _CLIPS for c in itertools.chain(middle_old, middle_new)):
            return self._rebuild_from(run, new_raw, head, len(old_raw) - head, damage)
        moved = [shift_command(c, run.dx, run.dy) for c in middle_new] if (run.dx or run.dy) \
            else middle_new
        clip = run.clips[head]
        boxes, _, _ = self._boxes(moved, () if clip is None else (clip,))
        damage.append(run.boxes[head:len(old_raw) - tail])
        damage.append(boxes)
        replacement = Run(run.source, new_raw, 0.0, 0.0, run.version)
        replacement.dx, replacement.dy = run.dx, run.dy
        if run.dx or run.dy:
            replacement.commands = run.commands[:head] + moved + \
                run.commands[len(old_raw) - tail:]
        replacement.boxes = np.concatenate([run.boxes[:head], boxes,
                                            run.boxes[len(old_raw) - tail:]])
        replacement.clips = run.clips[:head] + [clip] * len(moved) + \
            run.clips[len(old_raw) - tail:]
        replacement.stack_in, replacement.stack_out = run.stack_in, run.stack_out
        return replacement

    def _rebuild_from(self, run: Run, new_raw: list[tuple[Any, ...]], head: int, old_rest: int,
                      damage: list[np.ndarray]) -> Run:
        """A clip changed: every box from `head` on may have moved; rebuild the run."""
        damage.append(run.boxes[head:head + old_rest])
        replacement = Run(run.source, new_raw, run.dx, run.dy, run.version)
        self._measure(replacement, run.stack_in)
        damage.append(replacement.boxes[head:])
        return replacement

    # -- what the canvas covers -------------------------------------------------------------

    def all_boxes(self) -> np.ndarray:
        """Every command's box (empty ones left out), as one (n, 4) array."""
        if not self.runs:
            return np.zeros((0, 4), np.int64)
        return _non_empty([run.boxes for run in self.runs])


def _group(items: Sequence[Replay | tuple[Any, ...]]) -> list[Replay | list[tuple[Any, ...]]]:
    """Replays as they are; runs of commands drawn into the frame joined into lists."""
    groups: list[Replay | list[tuple[Any, ...]]] = []
    for item in items:
        if isinstance(item, Replay):
            groups.append(item)
        elif groups and isinstance(groups[-1], list):
            groups[-1].append(item)
        else:
            groups.append([item])
    return groups


def _common_ends(old: list[Any], new: list[Any]) -> tuple[int, int]:
    """How many commands the two lists share at the start, and then at the end."""
    shortest = min(len(old), len(new))
    head = next(itertools.compress(itertools.count(), map(operator.ne, old, new)), shortest)
    head = min(head, shortest)
    tail = next(itertools.compress(itertools.count(), map(operator.ne, reversed(old),
                                                           reversed(new))), shortest)
    return head, min(tail, shortest - head)


def _non_empty(parts: list[np.ndarray]) -> np.ndarray:
    boxes = np.concatenate(parts) if parts else np.zeros((0, 4), np.int64)
    return boxes[(boxes[:, 2] > boxes[:, 0]) & (boxes[:, 3] > boxes[:, 1])]
