"""The drawing interface widgets use, small and free of GL.

Widgets call a handful of primitives -- filled and bordered rectangles,
textured and 9-slice quads, text, clip rectangles -- in pixel coordinates with
the origin at the top-left corner of the framebuffer. A renderer turns them
into pixels: `guikit.render.gl.GLRenderer` batches them into GL draw calls; a
software renderer can draw them into a numpy array or a pygame Surface.

One interface for every renderer: a frame is `begin_frame(width, height)`,
drawing, `end_frame()`; `flush()` draws what is queued so far; `release()`
frees what the renderer holds (also on leaving a `with` block).

Retained mode: a container records its children's commands once
(`begin_recording` ... `end_recording`) into a `DrawList`, keeps it, and
`replay`s it every frame at its position. `compose` joins the children's lists
into one. The base class implements recording generically (a list of
commands replayed through the primitives), so a new backend only has to
implement the `_draw_*` primitives, `size`, the frame methods and `release`;
the GL renderer overrides recording with vertex arrays.

Effects: ``with renderer.effect(opacity=0.5, offset=(12, 0)):`` draws what
follows (primitives, and replayed lists) moved by the offset and with every
colour's alpha multiplied by the opacity; effects nest (opacities multiply,
offsets add). An effect is applied to each primitive, as Godot's `modulate` is,
not to the group as a whole: where two faded quads overlap, the lower one shows
through. Each recording starts with no effect: an effect opened inside it is
part of the list (a container that records a moved or faded child replays it
moved and faded, so damage tracking sees only that child's quads change),
while one opened outside applies when the list is replayed there (a screen
faded by a transition does not bake the fade into its widgets' cached lists).

Rectangles are (x, y, width, height); colours are straight-alpha RGBA floats
in [0, 1] (see guikit.theme.Color); images are guikit.resources.Picture.
"""

from __future__ import annotations

import math
import weakref
from abc import ABC, abstractmethod
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from types import TracebackType
from typing import TYPE_CHECKING, Any, Self

from guikit.text.bidi import directed
from guikit.theme import WHITE, Color, Theme

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.font import Font

Rect = tuple[float, float, float, float]
"""(x, y, width, height) in pixels, y down from the top."""


# How many in-place changes a list remembers (a renderer that skipped frames asks for
# the changes of several versions at once).
_PATCH_HISTORY = 8

RowRange = tuple[int, int]
"""Entries [start, stop) of a draw list."""


class DrawList:
    """A recorded sequence of drawing commands, replayable at any offset.

    Renderers subclass it with their own storage; widgets only keep it and hand
    it back to the renderer that made it. `version` changes whenever the
    contents change in place, and the list remembers which entries its last
    changes rewrote, so a renderer compares only those.

    Attributes:
        version: bumped on every in-place change.
    """

    __slots__ = ("patches", "version")

    def __init__(self) -> None:
        self.version = 0
        # (version, entry ranges rewritten to make it) for the last in-place changes.
        self.patches: list[tuple[int, list[RowRange]]] | None = None

    def __len__(self) -> int:
        return 0

    def note_patch(self, rows: list[RowRange]) -> None:
        """Bump the version for an in-place change of the entries `rows` (the length
        stays the same)."""
        self.version += 1
        if self.patches is None:
            self.patches = []
        self.patches.append((self.version, rows))
        if len(self.patches) > _PATCH_HISTORY:
            del self.patches[0]

    def rows_changed_since(self, version: int) -> list[RowRange] | None:
        """The entry ranges rewritten in place since `version`; None when the list does not
        remember all of those changes (then anything may have changed)."""
        if version == self.version:
            return []
        patches = self.patches
        if not patches or patches[0][0] > version + 1 or version > self.version:
            return None
        return [rows for changed, ranges in patches if changed > version for rows in ranges]


class CommandList(DrawList):
    """The generic draw list: the primitive calls, in order, with their arguments.

    Attributes:
        commands: the calls, as tuples.
        part_offsets: for a composed list, where each part starts (n_parts + 1 entries).
    """

    __slots__ = ("commands", "part_offsets")

    def __init__(self, commands: list[tuple[Any, ...]] | None = None,
                 part_offsets: list[int] | None = None) -> None:
        super().__init__()
        self.commands: list[tuple[Any, ...]] = commands or []
        self.part_offsets = part_offsets

    def __len__(self) -> int:
        return len(self.commands)


def _shift(rect: Rect, dx: float, dy: float) -> Rect:
    return (rect[0] + dx, rect[1] + dy, rect[2], rect[3])


Effect = tuple[float, float, float]
"""(opacity, dx, dy) in force: what `Renderer.effect` blocks add up to."""


def _faded(color: Color, opacity: float) -> Color:
    return (color[0], color[1], color[2], color[3] * opacity)


def effected_command(command: tuple[Any, ...], effect: Effect) -> tuple[Any, ...]:
    """A recorded command moved and faded by `effect` (see `Renderer.effect`)."""
    opacity, dx, dy = effect
    kind = command[0]
    if kind == "fill":
        return ("fill", _shift(command[1], dx, dy), _faded(command[2], opacity))
    if kind == "image":
        return ("image", command[1], _shift(command[2], dx, dy), command[3],
                _faded(command[4], opacity))
    if kind == "nine":
        return ("nine", command[1], _shift(command[2], dx, dy), command[3],
                _faded(command[4], opacity))
    if kind == "text":
        x, y = command[2]
        return ("text", command[1], (x + dx, y + dy), *command[3:5],
                _faded(command[5], opacity))
    if kind == "clip":
        return ("clip", _shift(command[1], dx, dy))
    return command


def checked_effect(opacity: float, offset: tuple[float, float]) -> tuple[float, float, float]:
    """(opacity, dx, dy) from `effect()`'s arguments.

    Raises:
        ValueError: for an opacity outside [0, 1] or NaN, or an offset that is not two
            finite numbers.
    """
    alpha = float(opacity)
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"opacity must be a number from 0 to 1, got {opacity!r}")
    try:
        dx, dy = (float(offset[0]), float(offset[1]))
    except (TypeError, ValueError, IndexError):
        raise ValueError(f"offset must be two numbers (dx, dy), got {offset!r}") from None
    if not (math.isfinite(dx) and math.isfinite(dy)):
        raise ValueError(f"offset must be two finite numbers, got {offset!r}")
    return alpha, dx, dy


class Renderer(ABC):
    """What widgets draw through.

    Args:
        theme: the theme widgets take their looks from (the default theme if None).
    """

    def __init__(self, theme: Theme | None = None) -> None:
        self._theme = theme if theme is not None else Theme.default()
        # Containers compare this object by identity: a new one means every cached
        # drawing is stale, one check per container per frame. There is one per theme:
        # a drawing recorded in a theme stays good while that theme is drawn with again,
        # so a screen drawn in its own theme (guikit.states.Screen) between frames in
        # another re-records nothing.
        self._theme_keys: weakref.WeakKeyDictionary[Theme, object] = \
            weakref.WeakKeyDictionary()
        self._cache_key = self._theme_keys.setdefault(self._theme, object())
        self._recordings: list[CommandList] = []
        self._effects: list[Effect | None] = []
        # The effect in force (the top of `_effects`), None for none: one check per
        # primitive.
        self._effect: Effect | None = None
        # The effects open outside each recording in progress, put back at its end.
        self._outer_effects: list[tuple[list[Effect | None], Effect | None]] = []

    # -- theme and cache ------------------------------------------------------------------

    @property
    def theme(self) -> Theme:
        """The theme widgets use; setting one not drawn with before redraws every container."""
        return self._theme

    @theme.setter
    def theme(self, theme: Theme) -> None:
        if theme is not self._theme:
            self._theme = theme
            self._cache_key = self._theme_keys.setdefault(theme, object())

    @property
    def cache_key(self) -> object:
        """An object whose identity changes whenever recorded draw lists become stale."""
        return self._cache_key

    def invalidate_caches(self) -> None:
        """Make every container re-record its children on its next draw (in any theme)."""
        self._theme_keys.clear()
        self._cache_key = self._theme_keys.setdefault(self._theme, object())

    @property
    @abstractmethod
    def size(self) -> tuple[int, int]:
        """(width, height) of the viewport being drawn, in pixels."""

    # -- primitives -----------------------------------------------------------------------

    def fill_rect(self, rect: Rect, color: Color) -> None:
        """Fill a rectangle with a colour."""
        effect = self._effect
        if effect is not None:
            rect, color = _shift(rect, effect[1], effect[2]), _faded(color, effect[0])
        if self._recordings:
            self._recordings[-1].commands.append(("fill", rect, color))
        else:
            self._draw_fill(rect, color)

    def image(
        self, image: Picture, rect: Rect, *, source: Rect | None = None, tint: Color = WHITE
    ) -> None:
        """Draw (part of) an image stretched over a rectangle.

        Args:
            image: the picture.
            rect: where it goes.
            source: the part of the image to draw, in image pixels (all of it if None).
            tint: multiplies the image's colours and alpha.
        """
        effect = self._effect
        if effect is not None:
            rect, tint = _shift(rect, effect[1], effect[2]), _faded(tint, effect[0])
        if self._recordings:
            self._recordings[-1].commands.append(("image", image, rect, source, tint))
        else:
            self._draw_image(image, rect, source, tint)

    def text(
        self,
        text: str,
        position: tuple[float, float],
        *,
        font: Font | None = None,
        size: int | None = None,
        color: Color | None = None,
        direction: str = "auto",
    ) -> None:
        """Draw text with the top-left corner of its first line box at `position`.

        Args:
            text: the text; newlines start new lines.
            position: (x, y) of the top-left corner.
            font: the font (the theme's if None).
            size: text size in pixels (the theme's if None).
            color: the colour (white if None: widgets pass their style's colour).
            direction: the paragraphs' base direction, "auto" (from the first strong
                character), "ltr" or "rtl" (guikit.text.bidi).
        """
        if direction != "auto":
            text = directed(text, direction)
        font = font or self._theme.font
        size = size or self._theme.text_size
        color = color or WHITE
        effect = self._effect
        if effect is not None:
            position = (position[0] + effect[1], position[1] + effect[2])
            color = _faded(color, effect[0])
        if self._recordings:
            self._recordings[-1].commands.append(("text", text, position, font, size, color))
        else:
            self._draw_text(text, position, font, size, color)

    def push_clip(self, rect: Rect) -> None:
        """Clip what follows to `rect` (intersected with the clip already in force)."""
        effect = self._effect
        if effect is not None:
            rect = _shift(rect, effect[1], effect[2])
        if self._recordings:
            self._recordings[-1].commands.append(("clip", rect))
        else:
            self._push_clip(rect)

    def pop_clip(self) -> None:
        """Undo the last `push_clip`."""
        if self._recordings:
            self._recordings[-1].commands.append(("unclip",))
        else:
            self._pop_clip()

    def border_rect(
        self, rect: Rect, border: Color, width: float = 1.0, *, fill: Color | None = None
    ) -> None:
        """A rectangle outline `width` pixels thick inside `rect`, optionally filled."""
        x, y, w, h = rect
        t = min(width, w / 2, h / 2)
        if fill is not None:
            self.fill_rect((x + t, y + t, w - 2 * t, h - 2 * t), fill)
        self.fill_rect((x, y, w, t), border)
        self.fill_rect((x, y + h - t, w, t), border)
        self.fill_rect((x, y + t, t, h - 2 * t), border)
        self.fill_rect((x + w - t, y + t, t, h - 2 * t), border)

    def nine_slice(
        self,
        image: Picture,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """Stretch an image over `rect` keeping its corners: the 9-slice (or 9-patch) quad.

        Args:
            image: the picture.
            rect: where it goes.
            margins: (left, top, right, bottom) image pixels that keep their size.
            tint: multiplies the image's colours and alpha.
        """
        for src, dst in nine_slice_parts(image.size, rect, margins):
            self.image(image, dst, source=src, tint=tint)

    # -- effects --------------------------------------------------------------------------

    @contextmanager
    def effect(self, *, opacity: float = 1.0,
               offset: tuple[float, float] = (0.0, 0.0)) -> Iterator[None]:
        """Draw the block moved by `offset` and faded by `opacity` (see the module doc).

        Args:
            opacity: 0 (invisible) to 1 (unchanged); multiplies every colour's alpha.
            offset: (dx, dy) pixels added to every position.

        Raises:
            ValueError: for an opacity outside [0, 1] or an offset that is not finite.
        """
        alpha, dx, dy = checked_effect(opacity, offset)
        outer = self._effect
        if outer is not None:
            alpha, dx, dy = outer[0] * alpha, outer[1] + dx, outer[2] + dy
        inner = None if (alpha == 1.0 and dx == 0.0 and dy == 0.0) else (alpha, dx, dy)
        self._effects.append(inner)
        self._effect = inner
        try:
            yield
        finally:
            self._effects.pop()
            self._effect = self._effects[-1] if self._effects else None

    @property
    def current_effect(self) -> tuple[float, tuple[float, float]]:
        """(opacity, (dx, dy)) in force now ((1.0, (0.0, 0.0)) outside any effect)."""
        effect = self._effect
        return (1.0, (0.0, 0.0)) if effect is None else (effect[0], (effect[1], effect[2]))

    def measure(
        self, text: str, font: Font | None = None, size: int | None = None
    ) -> tuple[float, float]:
        """(width, height) `text` takes: its advance width and its line boxes' height."""
        return (font or self._theme.font).measure(text, size or self._theme.text_size)

    # -- retained mode --------------------------------------------------------------------

    def begin_recording(self) -> None:
        """Send the commands that follow into a new draw list instead of the frame."""
        self._recordings.append(CommandList())
        self._enter_recording_effects()

    def end_recording(self) -> DrawList:
        """Finish the innermost recording and return its draw list.

        Raises:
            RuntimeError: when no recording is in progress.
        """
        if not self._recordings:
            raise RuntimeError("end_recording() without begin_recording()")
        self._leave_recording_effects()
        return self._recordings.pop()

    def _enter_recording_effects(self) -> None:
        """A recording starts with no effect (see the module docstring)."""
        self._outer_effects.append((self._effects, self._effect))
        self._effects, self._effect = [], None

    def _leave_recording_effects(self) -> None:
        if self._outer_effects:
            self._effects, self._effect = self._outer_effects.pop()

    def replay(self, drawing: DrawList | None, offset: tuple[float, float] = (0.0, 0.0)) -> None:
        """Draw a recorded list again, moved by `offset` (into a recording, if one is open)."""
        if drawing is None:
            return
        if not isinstance(drawing, CommandList):
            raise TypeError(f"{type(self).__name__} cannot replay a {type(drawing).__name__}")
        dx, dy = offset
        for command in drawing.commands:
            self._replay_command(command, dx, dy)

    def _replay_command(self, command: tuple[Any, ...], dx: float, dy: float) -> None:
        kind = command[0]
        if kind == "fill":
            self.fill_rect(_shift(command[1], dx, dy), command[2])
        elif kind == "image":
            self.image(command[1], _shift(command[2], dx, dy), source=command[3], tint=command[4])
        elif kind == "text":
            x, y = command[2]
            self.text(command[1], (x + dx, y + dy), font=command[3], size=command[4],
                      color=command[5])
        elif kind == "clip":
            self.push_clip(_shift(command[1], dx, dy))
        elif kind == "unclip":
            self.pop_clip()

    def compose(
        self,
        parts: Sequence[DrawList | None],
        previous: DrawList | None = None,
        changed: Sequence[int] | None = None,
    ) -> DrawList:
        """Join draw lists into one, in order (a container's children).

        Args:
            parts: the lists (None entries are skipped).
            previous: what an earlier compose of the same parts returned; it is updated
                in place (a new version that remembers which entries changed) when the
                changed parts kept their lengths, else a new list is built.
            changed: indices of the parts that changed since `previous` (None: all).
        """
        offsets = previous.part_offsets if isinstance(previous, CommandList) else None
        if (isinstance(previous, CommandList) and offsets is not None and changed is not None
                and len(offsets) == len(parts) + 1
                and all(len(parts[i] or ()) == offsets[i + 1] - offsets[i] for i in changed)):
            rows = []
            for i in changed:
                part = parts[i]
                if isinstance(part, CommandList) and len(part):
                    previous.commands[offsets[i]:offsets[i + 1]] = part.commands
                    rows.append((offsets[i], offsets[i + 1]))
            if rows:
                previous.note_patch(rows)
            return previous
        commands: list[tuple[Any, ...]] = []
        offsets = [0]
        for part in parts:
            if isinstance(part, CommandList):  # what this renderer records
                commands.extend(part.commands)
            offsets.append(len(commands))
        return CommandList(commands, offsets)

    # -- frame and lifetime ---------------------------------------------------------------

    @abstractmethod
    def begin_frame(self, width: int, height: int) -> None:
        """Start a frame of `width` x `height` pixels (a backend may take keyword options).

        Raises:
            ValueError: for a size that is not positive.
        """

    @abstractmethod
    def end_frame(self) -> None:
        """Draw what the frame still has queued; the frame is complete afterwards.

        Raises:
            RuntimeError: when a recording is still open.
        """

    @abstractmethod
    def flush(self) -> None:
        """Draw everything queued so far, so other code may draw directly in between."""

    @abstractmethod
    def release(self) -> None:
        """Free what the renderer holds (GL objects, canvases); safe to call twice."""

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.release()

    # -- what a backend implements --------------------------------------------------------

    @abstractmethod
    def _draw_fill(self, rect: Rect, color: Color) -> None:
        """Fill a rectangle (not recording)."""

    @abstractmethod
    def _draw_image(self, image: Picture, rect: Rect, source: Rect | None, tint: Color) -> None:
        """Draw an image over a rectangle (not recording)."""

    @abstractmethod
    def _draw_text(
        self, text: str, position: tuple[float, float], font: Font, size: int, color: Color
    ) -> None:
        """Draw text; lay it out with `font.layout` and draw `glyph.bitmap()` coverage."""

    @abstractmethod
    def _push_clip(self, rect: Rect) -> None:
        """Start clipping to a rectangle (intersected with the current clip)."""

    @abstractmethod
    def _pop_clip(self) -> None:
        """Stop the last clip."""


def nine_slice_parts(
    image_size: tuple[float, float], rect: Rect, margins: tuple[int, int, int, int]
) -> list[tuple[Rect, Rect]]:
    """The (source, destination) rectangles of a 9-slice, empty parts left out.

    Margins shrink proportionally when the destination is smaller than they are,
    so a small button never shows overlapping corners.
    """
    width, height = image_size
    x, y, w, h = rect
    left, top, right, bottom = margins
    scale_x = min(1.0, w / (left + right)) if left + right else 1.0
    scale_y = min(1.0, h / (top + bottom)) if top + bottom else 1.0
    dst_cols = (x, x + left * scale_x, x + w - right * scale_x, x + w)
    dst_rows = (y, y + top * scale_y, y + h - bottom * scale_y, y + h)
    src_cols = (0, left, width - right, width)
    src_rows = (0, top, height - bottom, height)
    parts: list[tuple[Rect, Rect]] = []
    for row in range(3):
        for col in range(3):
            sw = src_cols[col + 1] - src_cols[col]
            sh = src_rows[row + 1] - src_rows[row]
            dw = dst_cols[col + 1] - dst_cols[col]
            dh = dst_rows[row + 1] - dst_rows[row]
            if sw <= 0 or sh <= 0 or dw <= 0 or dh <= 0:
                continue
            parts.append(((src_cols[col], src_rows[row], sw, sh),
                          (dst_cols[col], dst_rows[row], dw, dh)))
    return parts
