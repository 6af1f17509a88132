"""A custom widget: a star rating, with its own theme section, in a guikit window.

`StarRating` is the whole recipe for a widget of your own (docs/writing-a-widget.md
walks through it): a `Component` subclass, an `Observable` value that redraws and
calls `on_change`, input through the tree's UI actions (so keys, the D-pad and
rebinding all work), a click that picks a star, and a `Style` whose section,
`[star_rating]`, any theme file may set. Nothing in guikit is edited to add it.

    python examples/custom_widget.py

Up/Down move between the three ratings, Left/Right change one (or click a star);
Escape quits. ``--headless --frames 30 --screenshot shot.png`` runs offscreen.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import Application, Label, State, VBox
from guikit.gui.component import Component
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import UIAction, is_press
from guikit.input.events import Event, Key, KeyPressed, MouseButtonPressed
from guikit.render.base import Renderer
from guikit.theme import Color, Style, Theme, fields

SIZE = (640, 360)


@dataclass(frozen=True, eq=False)
class StarRatingStyle(Style):
    """How star ratings look: the theme's [star_rating] section (every key optional).

    Attributes:
        star: the size of one star's square, in pixels.
        gap: pixels between two stars.
        filled: the colour of a given star.
        empty: the colour of a star not given.
        focus: the frame drawn while the rating has the focus.
    """

    section = "star_rating"

    star: int = fields.integer(28, 8, 256)
    gap: int = fields.integer(6, 0, 64)
    filled: Color = fields.color("#f6bd4a")
    empty: Color = fields.color("#3a4150")
    focus: Color = fields.color("#f6bd4a80")


def _stars(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"a rating is a whole number of stars, got {value!r}")
    return value


class StarRating(Component):
    """From 0 to `count` stars; Left/Right (or a click) change it.

    Args:
        value: the stars given at first.
        count: how many stars there are.
        on_change: called with the new value whenever it changes.
    """

    style_section = "star_rating"
    on_change = CallbackSlot()
    value = Observable(0, convert=_stars, notify="on_change")

    def __init__(self, value: int = 0, count: int = 5, *, on_change: Any = None) -> None:
        super().__init__()
        self.count = count
        self.value = max(0, min(count, value))
        self.on_change = on_change

    @property
    def is_selectable(self) -> bool:
        """Focusable by keyboard, gamepad and click."""
        return True

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The stars in a row, a 4-pixel frame around them."""
        style = theme.style_for(self, StarRatingStyle)
        return (self.count * (style.star + style.gap) - style.gap + 8.0, style.star + 8.0)

    def handle_event(self, event: Event) -> bool:
        """Left/Right change the rating, a click picks a star; True when it was used."""
        action = self.actions.action_for(event)
        if is_press(event) and action in (UIAction.LEFT, UIAction.RIGHT):
            step = 1 if action is UIAction.RIGHT else -1
            self.value = max(0, min(self.count, self.value + step))
            return True
        if isinstance(event, MouseButtonPressed):
            left = self.absolute_position[0] + 4.0
            star = int((event.x - left) // (self.size[0] / self.count)) + 1
            self.value = max(1, min(self.count, star))
            return True
        return False

    def draw(self, renderer: Renderer) -> None:
        """The stars as squares (filled up to the value), framed while focused."""
        style = renderer.theme.style_for(self, StarRatingStyle)
        x, y = self.position
        if self.is_selected:
            renderer.border_rect((x, y, *self.size), style.focus, 2)
        for star in range(self.count):
            colour = style.filled if star < self.value else style.empty
            left = x + 4.0 + star * (style.star + style.gap)
            renderer.fill_rect((left, y + 4.0, float(style.star), float(style.star)), colour)


class RatingsScreen(State):
    """Three ratings under their labels, and a line that sums them up."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center", spacing=10, align="center")
        self.root.pack(Label("Rate the level", size=30))
        self.summary = Label("", size=18)
        self.ratings = {}
        for name, start in (("Music", 4), ("Puzzles", 3), ("Boss fight", 5)):
            self.root.pack(Label(name, size=18))
            self.ratings[name] = self.root.pack(StarRating(start, on_change=self._changed))
        self.root.pack(self.summary)
        self._changed(0)

    def _changed(self, _value: int) -> None:
        total = sum(rating.value for rating in self.ratings.values())
        self.summary.text = f"{total} of {5 * len(self.ratings)} stars"

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    with Application("A custom widget", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.08, 0.09, 0.12, 1.0)
        app.stack.register("ratings", RatingsScreen)
        app.stack.push("ratings")
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
