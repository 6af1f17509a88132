"""Tooltips: the hover delay, hiding, keyboard focus, staying in the window, drawn on top."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Label, Slider, TooltipLayer, VBox
from guikit.events import Key
from guikit.gui.tooltip import bubble_position
from guikit.render.software import SoftwareRenderer
from guikit.testing import FRAME_SECONDS, Driver
from guikit.theme import Theme

W, H = 400, 300


def layer(**options) -> tuple[TooltipLayer, list, Driver]:
    root = VBox(spacing=10, position=(20, 20))
    play = root.pack(Button("Play"))
    play.tooltip = "Starts a new game"  # any component takes the attribute
    volume = root.pack(Slider(0, 1, 0.5, tooltip="Music volume"))
    plain = root.pack(Label("no tooltip here"))
    root.layout()
    tips = TooltipLayer(root, **options)
    return tips, [play, volume, plain], Driver(tips)


def over(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + 5, y + widget.size[1] / 2


def frames(seconds: float) -> int:
    return round(seconds / FRAME_SECONDS)


def test_a_tooltip_shows_after_the_hover_delay_and_follows_the_pointer() -> None:
    tips, (play, volume, plain), drive = layer()
    drive.move_mouse(*over(play))
    drive.step(frames(0.4))
    assert tips.text is None and tips.target is play
    drive.step(frames(0.15))
    assert tips.text == "Starts a new game"
    drive.move_mouse(*over(volume))  # another widget: the delay starts again
    assert tips.text is None
    drive.step(frames(0.55))
    assert tips.text == "Music volume"
    volume.visible = False  # a hidden (or removed) widget's bubble goes with it
    assert tips.text is None
    volume.visible = True
    drive.move_mouse(*over(plain))
    drive.step(frames(1.0))
    assert tips.text is None and tips.target is None


def test_a_click_or_a_key_hides_it_until_the_pointer_moves_to_another_widget() -> None:
    tips, (play, volume, _), drive = layer(delay=0.2)
    drive.move_mouse(*over(volume))
    drive.step(frames(0.3))
    assert tips.text == "Music volume"
    drive.click(*over(volume))
    drive.step(frames(1.0))
    assert tips.text is None
    drive.move_mouse(over(volume)[0] + 3, over(volume)[1])  # still on it: stays hidden
    drive.step(frames(1.0))
    assert tips.text is None
    drive.move_mouse(*over(play))
    drive.step(frames(0.3))
    assert tips.text == "Starts a new game"
    drive.tap(Key.DOWN)
    assert tips.text is None


def test_keyboard_focus_shows_the_tooltip_when_asked() -> None:
    tips, (play, volume, _), drive = layer(show_on_focus=True)
    assert tips.root.focused is play
    drive.tap(Key.DOWN)
    assert tips.root.focused is volume and tips.text is None
    drive.step(frames(0.6))
    assert tips.text == "Music volume"
    x, y, _, _ = tips.bubble_rect(Theme.default(), (W, H))
    vx, vy = volume.absolute_position
    assert y >= vy + volume.size[1] and x == vx, "placed below the focused widget"
    quiet, _, quiet_drive = layer()
    quiet_drive.tap(Key.DOWN)
    quiet_drive.step(frames(1.0))
    assert quiet.text is None
    assert quiet.show() and quiet.text == "Music volume", "show() shows the focused one now"


def test_the_bubble_stays_inside_the_window() -> None:
    tips, (play, _, _), drive = layer(delay=0.0)
    play.tooltip = "A rather long tooltip that would run off the right edge"
    drive.move_mouse(*over(play))
    drive.step(1)
    for window in ((W, H), (180, 60), (120, 40)):
        x, y, w, h = tips.bubble_rect(Theme.default(), window)
        assert x >= 0 and y >= 0
        if w <= window[0]:
            assert x + w <= window[0]
        if h <= window[1]:
            assert y + h <= window[1]
    # At the bottom-right corner the bubble flips above the pointer and moves left.
    x, y = bubble_position((100, 30), (390, 290, 0, 0), (W, H), gap=20, margin=4)
    assert (x, y) == (296, 240)


def test_a_long_tooltip_wraps_to_fit_a_small_window() -> None:
    tips, (play, _, _), drive = layer(delay=0.0)
    play.tooltip = "A rather long tooltip that would run off the right edge"
    drive.move_mouse(*over(play))
    drive.step(1)
    theme = Theme.default()
    *_, wide_h = tips.bubble_rect(theme, (2000, H))  # room for one line
    for window in ((320, 180), (180, 120)):
        x, _y, w, h = tips.bubble_rect(theme, window)
        assert x >= 0 and x + w <= window[0], (window, x, w)
        assert h > wide_h  # wrapped onto more lines, not cut off
        shown = tips.bubble.shown_text(theme.style_for(tips.bubble))
        assert shown.replace("\n", " ") == play.tooltip


def test_the_bubble_is_drawn_above_the_widgets() -> None:
    tips, (play, _, _), drive = layer(delay=0.0)
    drive.move_mouse(*over(play))
    drive.step(1)
    renderer = SoftwareRenderer()
    renderer.begin_frame(W, H)
    tips.draw(renderer)
    renderer.end_frame()
    pixels = renderer.read_pixels()
    x, y, _, h = tips.bubble_rect(renderer.theme, (W, H))
    inside = pixels[int(y + h / 2), int(x) + 3, :3]
    fill = np.round(np.array(renderer.theme.style("tooltip").fill[:3]) * 255)
    assert np.abs(inside.astype(int) - fill).max() <= 2
    assert y < play.absolute_position[1] + 60 + play.size[1], "over the widgets below Play"


def test_tooltip_layer_bad_input() -> None:
    with pytest.raises(TypeError, match="handle_event and draw"):
        TooltipLayer(3)
    with pytest.raises(ValueError, match=r"delay must not be negative, got -1"):
        TooltipLayer(VBox(), delay=-1)
    with pytest.raises(TypeError, match=r"delay must be a number"):
        TooltipLayer(VBox(), delay="soon")  # type: ignore[arg-type]
