"""Every text/background pair of a guikit theme file, with its WCAG contrast ratio.

`TEXT_ON` says which text colour of a theme is drawn over which fill (a button's
caption over its face, a dropdown row's text over the list, a label over a
translucent panel over the page). `contrast_report(path)` reads a theme file and
gives each pair's ratio, against the minimum it needs: 4.5 for text (WCAG 2.2 AA),
3 for the marks that are parts of controls (a check box's tick). `unlisted_text_keys`
names the text colours of a file that `TEXT_ON` does not cover, so a colour added
to a theme later cannot slip past the check.

Disabled text is exempt (WCAG's exception for inactive components). A background
given as several keys is blended bottom up: ("panel.background", "theme.background")
is the panel's translucent card over the page.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit.accessibility.colour import AA_LARGE_TEXT, AA_TEXT, contrast_ratio, over, rgba

PAGE = "theme.background"
CARD = ("panel.background", PAGE)
SCENE = "*scene*"
"""A background that is a 3D view: anything; a pair over it is checked over black and
over white, and the worse counts."""
_MENU = ("demo.background_top", "demo.background_bottom")
_STATES = ("normal", "selected", "pressed")


def _skin_pairs(section: str,
                minimum: float = AA_TEXT) -> list[tuple[str, tuple[str, ...], float]]:
    pairs: list[tuple[str, tuple[str, ...], float]] = []
    for state in _STATES:
        for fill in ("fill", "fill_bottom"):
            pairs.append((f"{section}.{state}.text", (f"{section}.{state}.{fill}",), minimum))
    return pairs


TEXT_ON: tuple[tuple[str, tuple[str, ...], float], ...] = (
    # The palette, as every widget without a section of its own uses it.
    ("theme.text", (PAGE,), AA_TEXT),
    ("theme.text_bright", (PAGE,), AA_TEXT),
    ("theme.text", ("theme.panel", PAGE), AA_TEXT),
    ("theme.text", ("theme.field",), AA_TEXT),
    ("theme.text", ("theme.base",), AA_TEXT),
    ("theme.accent_text", ("theme.accent",), AA_TEXT),
    ("theme.surface_text", ("theme.surface",), AA_TEXT),
    ("theme.inverse_text", ("theme.inverse",), AA_TEXT),
    # Text on the page, and on a Panel's card.
    ("label.color", (PAGE,), AA_TEXT),
    ("label.color", CARD, AA_TEXT),
    ("title.color", (PAGE,), AA_TEXT),
    ("title.color", CARD, AA_TEXT),
    ("panel.title_color", CARD, AA_TEXT),
    ("checkbox.text", (PAGE,), AA_TEXT),
    ("checkbox.text", CARD, AA_TEXT),
    ("checkbox.text_selected", (PAGE,), AA_TEXT),
    ("checkbox.text_selected", CARD, AA_TEXT),
    # Controls: a caption over each face it is drawn on.
    *_skin_pairs("button"),
    *_skin_pairs("checkbox", AA_LARGE_TEXT),  # the tick mark: a part of a control
    ("dropdown.row_text", ("dropdown.list_fill",), AA_TEXT),
    ("dropdown.row_highlight_text", ("dropdown.row_highlight",), AA_TEXT),
    ("dialog.title_color", ("dialog.fill",), AA_TEXT),
    ("dialog.text_color", ("dialog.fill",), AA_TEXT),
    *[(f"tabs.{state}.text", (f"tabs.{state}.fill",), AA_TEXT)
      for state in ("normal", "selected", "pressed", "active", "focused")],
    ("progress_bar.text", ("progress_bar.fill",), AA_TEXT),
    ("progress_bar.text_track", ("progress_bar.track",), AA_TEXT),
    ("list_view.selected_color", ("list_view.selected_fill",), AA_TEXT),
    ("label.color", ("list_view.background",), AA_TEXT),
    ("text_input.normal.text", ("text_input.normal.fill",), AA_TEXT),
    ("text_input.normal.text", ("text_input.normal.fill_bottom",), AA_TEXT),
    ("text_input.focused.text", ("text_input.focused.fill",), AA_TEXT),
    ("text_input.focused.text", ("text_input.focused.fill_bottom",), AA_TEXT),
    ("text_input.placeholder", ("text_input.normal.fill",), AA_TEXT),
    ("tooltip.text", ("tooltip.fill",), AA_TEXT),
    # Rich text on the page and on a card; its accent block and the focused link's fill.
    *[(f"rich_text.{text}", ground, AA_TEXT)
      for text in ("color", "text_bright", "accent", "link", "link_hover")
      for ground in ((PAGE,), CARD)],
    ("rich_text.accent_text", ("rich_text.accent",), AA_TEXT),
    ("rich_text.link_focus_text", ("rich_text.link_focus_fill",), AA_TEXT),
    ("text_area.placeholder", ("text_input.normal.fill",), AA_TEXT),
    # The demo's own colours ([demo]): text on the menus' gradient, on a Settings page,
    # and the HUD's over its panels over the 3D view.
    *[(text, (ground,), AA_TEXT) for text in ("demo.heading", "demo.accent", "demo.subtle")
      for ground in _MENU],
    *[(text, ("demo.page", "demo.background_bottom"), AA_TEXT)
      for text in ("demo.accent", "demo.subtle", "demo.key", "demo.gamepad")],
    *[(text, ("demo.hud_panel", SCENE), AA_TEXT)
      for text in ("demo.hud_text", "demo.hud_accent", "demo.hud_subtle", "demo.low_time")],
)
"""(text key, background keys bottom last, minimum ratio) for every pair guikit draws."""


@dataclass(frozen=True)
class Pair:
    """One text colour over one background, and how it fares."""

    text: str
    background: tuple[str, ...]
    ratio: float
    minimum: float

    @property
    def passes(self) -> bool:
        """Whether the ratio reaches the minimum."""
        return self.ratio >= self.minimum

    def __str__(self) -> str:
        ground = " over ".join(self.background)
        return f"{self.text} on {ground}: {self.ratio:.2f}:1 (needs {self.minimum:g}:1)"


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in table.items():
        if isinstance(value, Mapping):
            flat.update(_flatten(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def _colour(value: Any, flat: Mapping[str, Any], where: str) -> tuple[float, float, float, float]:
    if isinstance(value, str) and value.startswith("@"):
        role, _, fade = value[1:].partition("/")
        base = flat.get(f"theme.{role}")
        if base is None:
            raise ValueError(f"{where}: {value!r} names the palette role {role!r}, which the "
                             "theme's [theme] table does not give")
        r, g, b, a = _colour(base, flat, f"theme.{role}")
        return r, g, b, a * (float(fade) if fade else 1.0)
    if isinstance(value, str) and len(value) == 4 and value.startswith("#"):
        value = "#" + "".join(c * 2 for c in value[1:])
    if isinstance(value, list | tuple):
        value = [channel / 255.0 for channel in value]
    try:
        return rgba(value)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{where}: {error}") from None


def load(path: str | Path) -> dict[str, Any]:
    """A theme file's values by dotted key ("button.normal.text")."""
    with open(path, "rb") as handle:
        return _flatten(tomllib.load(handle))


def contrast_report(theme: str | Path | Mapping[str, Any], *,
                    strict: bool = True) -> list[Pair]:
    """Every pair of `TEXT_ON` in a theme (a file, or `load`'s dict).

    Args:
        theme: the theme.
        strict: a key of `TEXT_ON` the theme lacks is a ValueError naming it (a theme
            meant to pass the check must give every colour); False skips such pairs.
    """
    flat = load(theme) if isinstance(theme, str | Path) else dict(theme)
    pairs = []
    for text_key, background_keys, minimum in TEXT_ON:
        keys = (text_key, *(key for key in background_keys if key != SCENE))
        missing = [key for key in keys if key not in flat]
        if missing:
            if strict:
                raise ValueError(f"the theme lacks {', '.join(missing)} (for {text_key})")
            continue
        text = _colour(flat[text_key], flat, text_key)
        bottoms = ([(0.0, 0.0, 0.0, 1.0), (1.0, 1.0, 1.0, 1.0)]
                   if background_keys[-1] == SCENE
                   else [_colour(flat[background_keys[-1]], flat, background_keys[-1])])
        ratios = []
        for ground in bottoms:
            for key in reversed(background_keys[:-1]):
                ground = (*over(_colour(flat[key], flat, key), ground), 1.0)
            ratios.append(contrast_ratio(text, ground))
        pairs.append(Pair(text_key, background_keys, min(ratios), minimum))
    return pairs


def unlisted_text_keys(theme: str | Path | Mapping[str, Any]) -> list[str]:
    """The text colours of a theme that `TEXT_ON` pairs with nothing (disabled ones
    aside): each is a colour a check would not look at."""
    flat = load(theme) if isinstance(theme, str | Path) else dict(theme)
    listed = {text for text, _ground, _minimum in TEXT_ON}
    return sorted(key for key, value in flat.items()
                  if _is_colour(value) and _is_text_colour(key) and key not in listed)


def _is_colour(value: Any) -> bool:
    if isinstance(value, str):
        return value.startswith(("#", "@"))
    return isinstance(value, list | tuple) and len(value) in (3, 4)


def _is_text_colour(key: str) -> bool:
    name = key.rsplit(".", 1)[-1]
    if "disabled" in key:
        return False
    return (name in ("text", "color", "placeholder") or name.endswith(("_text", "_color"))
            or name.startswith("text_"))


def failures(pairs: Iterable[Pair]) -> list[Pair]:
    """The pairs below their minimum."""
    return [pair for pair in pairs if not pair.passes]


__all__ = ["TEXT_ON", "Pair", "contrast_report", "failures", "load", "unlisted_text_keys"]
