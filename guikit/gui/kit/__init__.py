"""The widget kit: what a widget is built from (see docs/gui.md, "Writing a widget")."""

from __future__ import annotations

from guikit.gui.kit.choices import (
    action_of,
    checked_index,
    checked_labels,
    checked_options,
    draw_chevron,
    enabled_in_tree,
    split_lines,
)
from guikit.gui.kit.values import FittedObservable, draw_box, real, skin_state, whole

__all__ = ["FittedObservable", "action_of", "checked_index", "checked_labels",
           "checked_options", "draw_box", "draw_chevron", "enabled_in_tree", "real",
           "skin_state", "split_lines", "whole"]
