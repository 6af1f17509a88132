"""The widget kit: what a widget is made of, public and documented.

A widget is one module: a `Component` subclass (this kit's `Pressable` for one that
acts once per tap), its style (a `guikit.theme.Style` dataclass whose fields read
the theme, with palette roles as colour defaults so it matches every theme), and
its drawing with the helpers here. docs/widgets.md ("Writing a widget") builds a
ToggleSwitch from them.

Behaviour:
    Pressable: press-arms, release-taps, Return / Space / A tap once; `on_tap` is
        what a tap does; never left active by a raising callback.

Drawing:
    draw_box(renderer, rect, fill, border=, border_width=, radius=, fill_bottom=):
        a rounded box in theme colours (drawn once per look, then 9-sliced).
    draw_chevron(renderer, center, size, color, pointing=): a small solid triangle.
    draw_caption(renderer, text, x, (top, height), font, size, color): a caption
        with its capitals centred on a band.
    state_look(widget, style, state, enabled): the skin and colours by state, cross-faded
        over the style's `transition`; settle_look(widget, state, enabled): the state
        shown without drawing (a kept drawing).
    skin_state(widget, pressed=): the skin name a focusable widget shows:
        "pressed", "selected" (focused or hovered) or "normal".
    caption_color(widget, normal, selected, disabled): the caption colour by state.
    split_lines(text, width, measure): text wrapped at words.
    fit_text_size(measure, text, size, floor, room): the largest text size, from
        `size` down to `floor`, at which `text` fits `room` pixels (and its width).

Values:
    FittedObservable: an `Observable` whose value goes through a method of the widget
        first (a slider clamps and snaps into its range).
    real(value, name), whole(value, name): a finite float / an int, or a TypeError or
        ValueError naming `name` and the value.
    checked_text_size(value, name): whole pixels from 1 to MAX_TEXT_SIZE (1024).
    checked_bool(value, name), checked_str(value, name): True/False, a str.
    checked_index(value, count, name), checked_options(values, name),
    checked_labels(values, name): an index into `count` items, a non-empty sequence,
        a non-empty sequence of strings.

Tree:
    action_of(widget, event): the UI action an event means in the widget's tree.
    enabled_in_tree(widget): the widget and every container above it are enabled.
"""

from __future__ import annotations

from guikit.gui.kit.choices import (
    action_of,
    checked_index,
    checked_labels,
    checked_options,
    draw_chevron,
    enabled_in_tree,
    fit_text_size,
    split_lines,
)
from guikit.gui.kit.fade import FadedSkin, Look, SkinFade, blend, settle_look, state_look
from guikit.gui.kit.press import Pressable
from guikit.gui.kit.values import (
    MAX_TEXT_SIZE,
    FittedObservable,
    caption_color,
    checked_bool,
    checked_str,
    checked_text_size,
    draw_box,
    draw_caption,
    real,
    skin_state,
    whole,
)

__all__ = [
    "MAX_TEXT_SIZE",
    "FadedSkin",
    "FittedObservable",
    "Look",
    "Pressable",
    "SkinFade",
    "action_of",
    "blend",
    "caption_color",
    "checked_bool",
    "checked_index",
    "checked_labels",
    "checked_options",
    "checked_str",
    "checked_text_size",
    "draw_box",
    "draw_caption",
    "draw_chevron",
    "enabled_in_tree",
    "fit_text_size",
    "real",
    "settle_look",
    "skin_state",
    "split_lines",
    "state_look",
    "whole",
]
