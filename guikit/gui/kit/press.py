"""`Pressable`: a widget that acts once per tap, from the pointer, the keyboard or a gamepad.

The behaviour Button, Checkbox, Dropdown and ToggleSwitch share, written once:

- a left press over the widget *arms* it (`armed`: draw a pressed look), and the
  release over it taps it; a release anywhere else only disarms it (the tree's
  Root keeps the pointer for the pressed widget, so the release arrives wherever
  it happens);
- the container's activate inputs (Return, Space, the gamepad's A; the UI action
  `ui_accept`) tap it on their release, once per tap: their press and a held
  key's repeats do nothing;
- a tap runs `on_tap()` while the widget is active, and the widget is inactive
  again afterwards, even when `on_tap` raises (the exception propagates), unless
  `stays_active` says it latches (a toggle button);
- removed from its tree, the widget forgets a press that armed it.

A widget lists it before Component: ``class ToggleSwitch(Pressable, Component)``,
and writes `on_tap`. See docs/widgets.md, "Writing a widget".
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from guikit.gui.component import Component, StyleT
from guikit.gui.kit.choices import enabled_in_tree
from guikit.input.events import MouseButton, MouseButtonPressed, MouseButtonReleased

if TYPE_CHECKING:
    from guikit.input.events import Event


class Pressable(Component[StyleT]):
    """Press-arms, release-taps; accept taps once; `on_tap` is what a tap does.

    Class attributes:
        redraw_on_arm: redraw when the pointer arms or disarms it (True for a widget
            that draws a pressed look while held).
    """

    redraw_on_arm: ClassVar[bool] = False
    _armed: bool = False

    @property
    def armed(self) -> bool:
        """True while a left press that began over the widget is held."""
        return self._armed

    @property
    def stays_active(self) -> bool:
        """Whether a tap leaves the widget active (a latching toggle); False by default."""
        return False

    def on_tap(self) -> None:
        """What a tap does (a click, or Return / Space / A). Runs while the widget is active."""

    def activate(self) -> None:
        """Tap: focus the widget (a packed one must be able to take focus), run `on_tap`,
        then deactivate unless `stays_active`, also when `on_tap` raises."""
        super().activate()
        if not self._is_active:
            return  # refused: a packed widget that cannot take focus
        try:
            self.on_tap()
        finally:
            # A widget left active would take every event of its tree.
            if not self.stays_active:
                self.deactivate()

    def click(self) -> None:
        """A completed pointer tap (press and release over the widget): `activate()`."""
        if self.can_be_selected:
            self.activate()

    def handle_event(self, event: Event) -> bool:
        """A left press over the widget arms it; the release over it clicks.

        Returns:
            True for a press over it, and for the release of a press that armed it.
        """
        if not isinstance(event, MouseButtonPressed | MouseButtonReleased):
            return False
        if event.button != MouseButton.LEFT or not enabled_in_tree(self):
            return False
        inside = self.contains_point(event.x, event.y)
        if isinstance(event, MouseButtonPressed):
            self._set_armed(inside)
            return inside
        armed = self._armed
        self._set_armed(False)
        if armed and inside:
            self.click()
        return armed

    def on_removed(self) -> None:
        """A press that armed the widget ends with its tree."""
        self._set_armed(False)
        super().on_removed()

    def _set_armed(self, value: bool) -> None:
        if value != self._armed:
            self._armed = value
            if self.redraw_on_arm:
                self.invalidate()


__all__ = ["Pressable"]
