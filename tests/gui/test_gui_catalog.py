"""guikit.gui.CATALOG holds every exported widget (so the galleries, the fuzz and the render
tests see a new one), and ToggleSwitch, written from the public kit alone, behaves once per
tap and matches both bundled themes with no section in either theme file."""

from __future__ import annotations

import importlib
import inspect
import sys
from pathlib import Path

import numpy as np
import pytest

from guikit import Container, ToggleSwitch, VBox
from guikit.actions import UIAction
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
)
from guikit.gui import CATALOG, EXPORTS
from guikit.gui.component import Component
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

FAMILIES = {"value", "overlay", "scroll", "text", "layout", "widget"}


def exported_widgets() -> set[str]:
    found = set()
    for name, module in EXPORTS.items():
        value = getattr(importlib.import_module(module), name)
        if isinstance(value, type) and issubclass(value, Component) \
                and not inspect.isabstract(value):
            found.add(name)
    return found


def test_every_exported_widget_is_in_the_catalog_with_a_fresh_typical_instance():
    assert set(CATALOG) == exported_widgets(), "an exported widget missing from CATALOG"
    for name, entry in CATALOG.items():
        first, second = entry.make(), entry.make()
        assert type(first) is entry.kind, f"{name}.example() makes a {type(first).__name__}"
        assert first is not second and first.parent is None
        assert entry.family in FAMILIES, f"{name}: unknown family {entry.family!r}"
        # A typical instance can be packed, laid out and drawn.
        root = Container()
        root.pack(first)
        renderer = SoftwareRenderer()
        renderer.begin_frame(320, 240)
        root.draw(renderer)
        renderer.end_frame()


def test_the_galleries_cover_their_families_of_the_catalog():
    import overlay_gallery
    import scroll_list_gallery
    import widget_gallery

    assert list(widget_gallery.ROWS) == [e.name for e in CATALOG.family("value")]
    assert {e.name.lower() for e in CATALOG.family("overlay")} == set(overlay_gallery.SCENES)
    gallery = scroll_list_gallery.Gallery()
    drawn = {name for name, _column in gallery.cells}
    assert drawn == {e.name for e in CATALOG.family("scroll")}


# -- ToggleSwitch ---------------------------------------------------------------------------


def tap(root, key: Key) -> None:
    root.handle_event(KeyPressed(key))
    root.handle_event(KeyReleased(key))


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def test_a_switch_flips_once_per_tap_from_the_pointer_keys_and_gamepad():
    changes: list[bool] = []
    root = VBox()
    switch = root.pack(ToggleSwitch("Fullscreen", on_change=changes.append))
    root.layout()
    root.handle_event(KeyPressed(Key.RETURN))
    root.handle_event(KeyPressed(Key.RETURN, repeat=True))
    assert changes == [], "the press (and its repeats) do nothing"
    root.handle_event(KeyReleased(Key.RETURN))
    assert changes == [True] and switch.on and not switch.is_active
    root.handle_event(ControllerButtonPressed(ControllerButton.A))
    root.handle_event(ControllerButtonReleased(ControllerButton.A))
    assert changes == [True, False]
    root.handle_event(MouseButtonPressed(*centre(switch)))
    assert switch.armed
    root.handle_event(MouseButtonReleased(*centre(switch)))
    assert changes == [True, False, True] and not switch.armed
    root.handle_event(MouseButtonPressed(*centre(switch)))
    root.handle_event(MouseButtonReleased(500, 500))  # released elsewhere: no tap
    assert changes == [True, False, True]
    switch.on = True
    assert changes == [True, False, True], "setting the same value calls nothing"
    assert root.actions.action_for(KeyPressed(Key.RETURN)) is UIAction.ACCEPT


def test_a_disabled_switch_ignores_input_and_a_raising_callback_leaves_it_usable():
    def fail(_on: bool) -> None:
        raise RuntimeError("on_change failed")

    root = VBox()
    switch = root.pack(ToggleSwitch("Sound", on_change=fail))
    other = root.pack(ToggleSwitch("Music"))
    root.layout()
    root.handle_event(KeyPressed(Key.RETURN))
    with pytest.raises(RuntimeError, match="on_change failed"):
        root.handle_event(KeyReleased(Key.RETURN))
    assert switch.on and not switch.is_active
    tap(root, Key.DOWN)
    assert root.focused is other
    other.enabled = False
    root.handle_event(MouseButtonPressed(*centre(other)))
    root.handle_event(MouseButtonReleased(*centre(other)))
    assert not other.on
    with pytest.raises(TypeError, match="True or False"):
        ToggleSwitch(on=1)  # type: ignore[arg-type]


def test_removing_a_pressed_switch_disarms_it():
    root = Container()
    switch = root.pack(ToggleSwitch("x"))
    switch.size = switch.preferred_size
    root.handle_event(MouseButtonPressed(*centre(switch)))
    assert switch.armed and root.pointer_capture is switch
    root.remove(switch)
    assert not switch.armed and root.pointer_capture is None


def draw_switch(theme: Theme, on: bool) -> tuple[np.ndarray, ToggleSwitch]:
    root = Container()
    switch = root.pack(ToggleSwitch("Fullscreen", on))
    switch.position = (10, 10)
    switch.size = switch.preferred_size
    switch.deselect()
    renderer = SoftwareRenderer(theme)
    renderer.begin_frame(260, 60)
    renderer.fill_rect((0, 0, 260, 60), theme.background)
    root.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()[..., :3].astype(int), switch


@pytest.mark.parametrize("name", ["default", "light"])
def test_a_switch_matches_each_theme_with_no_section_in_its_file(name: str):
    assert "toggle_switch" not in (ROOT / "guikit" / "data" / "themes" / f"{name}.toml").read_text()
    theme = Theme.builtin(name)
    style = theme.style("toggle_switch")
    palette = theme.palette

    def rgb(color) -> np.ndarray:
        return np.round(np.array(color[:3]) * 255).astype(int)

    for on, role in ((True, "accent"), (False, "field")):
        pixels, switch = draw_switch(theme, on)
        x, y = (int(v) for v in switch.absolute_position)
        ring = style.focus_gap + style.focus_ring_width
        left = x + style.inset[0] + ring
        top = round(y + (switch.size[1] - style.track_height) / 2)
        # The track's far end from the knob shows the state's palette colour.
        far = left + (4 if on else style.track_width - 5)
        sample = pixels[top + style.track_height // 2, far]
        assert np.abs(sample - rgb(palette[role])).max() <= 3, (on, sample, palette[role])
        # The caption is drawn in the theme's text colour, readable on its background.
        caption = pixels[top:top + style.track_height, left + style.track_width + style.gap:]
        ink = np.abs(caption - rgb(theme.background)).max(axis=2) > 60
        assert ink.sum() > 80
        darkest_gap = np.abs(caption[ink] - rgb(palette["text"])).min()
        assert darkest_gap <= 12, "caption pixels reach the palette's text colour"
