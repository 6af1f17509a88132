"""The theme scaled to the window, for screens built from guikit's value widgets.

The demo's screens are designed at 720 pixels high (see `states.look`). Buttons
and labels take a text size each, but sliders, check boxes, selectors, tabs,
drop-downs and dialogs read every size from the theme; so a screen made of them
draws with a copy of the theme whose sizes (text, padding, boxes, widths) follow
the window's height. Text never goes below `look.MIN_TEXT_SIZE` pixels, so a
320 x 180 window stays legible.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

from . import look

logger = logging.getLogger(__name__)

_SIZE_SUFFIXES = ("_size", "_width", "_radius", "_gap", "_padding", "_spacing", "_height")
_SIZE_KEYS = {"size", "padding", "spacing", "width", "height", "min_width", "text_width"}
_TEXT_KEYS = {"size", "text_size", "title_size"}
_KEEP_ONE = ("border_width", "line_width", "list_border_width", "track_border")
"""Sizes that stay at least 1 pixel when they were (hairlines must not vanish)."""

_cache: dict[tuple[int, float], Any] = {}
_bases: dict[int, Any] = {}


MIN_SCALE = 0.5
"""The least the widgets shrink: the theme's 18-pixel text then meets `look.MIN_TEXT_SIZE`,
and boxes, paddings and tracks keep their proportions to that text."""


def scale_for(height: int) -> float:
    """The factor a screen `height` pixels high draws at (1 at 720), in steps of 1/40."""
    factor = min(max(height, 1) / look.DESIGN_HEIGHT, look.MAX_SCALE)
    return round(max(MIN_SCALE, factor) * 40) / 40


def scaled(value: float, height: int) -> int:
    """A size designed at 720 pixels high, scaled as the theme is (`scale_for`); at least 1."""
    return max(1, round(value * scale_for(height)))


def scaled_text(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled as the theme's, within
    `look.MIN_TEXT_SIZE`..`look.MAX_TEXT_SIZE`."""
    return min(max(look.MIN_TEXT_SIZE, scaled(value, height)), look.MAX_TEXT_SIZE)


def base_theme(context: Any = None) -> Any:
    """The theme the demo's screens scale: the one the game is drawn with (`look.theme`).

    `--theme light` or a watched theme file set it on the application's renderer;
    without an application, guikit's default one.
    """
    return look.theme(context)


def unscaled(theme: Any) -> Any:
    """The theme a scaled copy was made from (`theme` itself when it is no copy)."""
    return _bases.get(id(theme), theme)


def scaled_theme(base: Any, height: int) -> Any:
    """`base` with its sizes scaled for a window `height` pixels high (`base` itself at 720).

    Built once per theme and scale (a window being resized makes a few).
    """
    base = _bases.get(id(base), base)
    factor = scale_for(height)
    if factor == 1.0:
        return base
    key = (id(base), factor)
    theme = _cache.get(key)
    if theme is None:
        from guikit.theme import Theme

        tables = {name: _scale_table(table, factor) if isinstance(table, Mapping) else table
                  for name, table in base.tables.items()}
        try:
            theme = Theme.from_tables(tables, file=base.source, folder=base.folder)
        except ValueError as error:  # a theme whose sizes cannot shrink this far: as it is
            logger.warning("theme %s cannot be scaled by %s (%s); drawn at its own size",
                           base.name, factor, error)
            theme = base
        if len(_cache) > 16:
            _cache.clear()
        _cache[key] = theme
        _bases[id(theme)] = base
    return theme


def _scale_table(table: Mapping[str, Any], factor: float) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in table.items():
        if isinstance(value, Mapping):
            out[key] = _scale_table(value, factor)
        elif _is_size(key):
            out[key] = _scale_value(key, value, factor)
        else:
            out[key] = value
    return out


def _is_size(key: str) -> bool:
    return key in _SIZE_KEYS or key.endswith(_SIZE_SUFFIXES)


def _scale_value(key: str, value: Any, factor: float) -> Any:
    if isinstance(value, bool):
        return value
    if isinstance(value, int | float):
        scaled = max(0, round(value * factor))
        if key in _TEXT_KEYS:
            return min(max(look.MIN_TEXT_SIZE, scaled), look.MAX_TEXT_SIZE)
        if value >= 1 and (key in _KEEP_ONE or key.endswith("_width")):
            return max(1, scaled)
        return scaled if value == 0 or scaled else 1
    if isinstance(value, list | tuple) and all(isinstance(v, int | float) for v in value):
        return [_scale_value(key, v, factor) for v in value]
    return value


class ThemeSwap:
    """Draws a screen with the scaled theme, and puts the renderer's own back afterwards.

    `use(renderer, height)` switches the renderer to the scaled copy of whatever
    theme it had (a theme changed meanwhile, by a file watcher, becomes the new
    base); `restore()` switches back. The switch redraws every container once, so it
    is made only when the theme or the height changes, never every frame.
    """

    def __init__(self) -> None:
        self._renderer: Any = None
        self._original: Any = None

    def use(self, renderer: Any, height: int) -> None:
        """Draw with the theme scaled for `height` from now on."""
        current = renderer.theme
        if self._renderer is not renderer or _bases.get(id(current), current) is not \
                _bases.get(id(self._original), self._original):
            self._renderer, self._original = renderer, _bases.get(id(current), current)
        wanted = scaled_theme(self._original, height)
        if current is not wanted:
            renderer.theme = wanted

    def restore(self) -> None:
        """Give the renderer its own theme back (nothing when `use` was never called)."""
        renderer, original = self._renderer, self._original
        self._renderer = self._original = None
        if renderer is not None and renderer.theme is not original:
            renderer.theme = original


__all__ = [
    "MIN_SCALE",
    "ThemeSwap",
    "base_theme",
    "scale_for",
    "scaled",
    "scaled_text",
    "scaled_theme",
    "unscaled",
]
