"""Checkbox, Selector, ProgressBar and Image: input through a root, callbacks, bad input.

No GL needed (drawing is in tests/gui/test_widgets_render.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from guikit import Button, Checkbox, Image, ProgressBar, Selector, VBox
from guikit.events import ControllerButton, Key
from guikit.gui.image import placement
from guikit.imageio import save_png
from guikit.resources import Picture, TextureHolder
from guikit.testing import Driver


def column(*widgets) -> tuple[VBox, Driver]:
    root = VBox(spacing=8, position=(10, 10))
    for widget in widgets:
        root.pack(widget)
    root.layout()
    return root, Driver(root)


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


# -- Checkbox ------------------------------------------------------------------------------


def test_return_space_a_and_a_click_toggle_a_checkbox_once_each() -> None:
    seen: list[bool] = []
    box = Checkbox("Vsync", on_change=seen.append)
    root, drive = column(box, Button("Back"))
    box.grab_focus()
    drive.tap(Key.RETURN)
    drive.tap(Key.SPACE)
    drive.tap_button(ControllerButton.A)
    assert seen == [True, False, True] and box.checked
    drive.click(*centre(box))
    assert seen == [True, False, True, False]
    box.checked = False  # unchanged: nothing called
    assert seen == [True, False, True, False]
    # A press that leaves the box before the release does not toggle.
    from guikit.events import MouseButtonPressed, MouseButtonReleased

    x, y = centre(box)
    drive.send(MouseButtonPressed(x, y, 1), MouseButtonReleased(x, y + 300, 1))
    assert not box.checked and len(seen) == 4
    assert root.focused is box


def test_a_disabled_checkbox_ignores_keys_and_clicks() -> None:
    seen: list[bool] = []
    box = Checkbox("Fullscreen", True, on_change=seen.append, enabled=False)
    root, drive = column(Button("Play"), box)
    drive.click(*centre(box))
    drive.tap(Key.DOWN)
    drive.tap(Key.RETURN)
    assert box.checked and seen == [] and root.focused is not box


def test_checkbox_bad_input() -> None:
    with pytest.raises(TypeError, match=r"checked must be True or False, got 'yes'"):
        Checkbox("x", "yes")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"text must be a str, got 3"):
        Checkbox(3)  # type: ignore[arg-type]
    width, height = Checkbox("Vertical sync").preferred_size
    assert width > Checkbox("V").preferred_size[0] and height >= 24


# -- Selector ------------------------------------------------------------------------------


def test_left_right_step_through_options_wrapping() -> None:
    seen: list[str] = []
    selector = Selector(["Low", "Medium", "High"], 1, on_change=seen.append)
    root, drive = column(selector, Button("Back"))
    selector.grab_focus()
    drive.tap(Key.RIGHT)
    drive.tap(Key.RIGHT)  # wraps
    drive.tap(Key.LEFT)
    assert seen == ["High", "Low", "High"] and selector.index == 2
    drive.tap_button(ControllerButton.DPAD_LEFT)
    assert selector.value == "Medium"
    drive.tap(Key.RETURN)  # accept steps on
    assert selector.value == "High"
    drive.tap(Key.DOWN)
    assert root.focused is not selector


def test_without_wrap_the_ends_stop_and_still_keep_left_right() -> None:
    seen: list[str] = []
    selector = Selector(["A", "B"], 0, wrap=False, on_change=seen.append)
    root, drive = column(Button("Left of nothing"), selector)
    selector.grab_focus()
    drive.tap(Key.LEFT)
    assert selector.index == 0 and seen == [] and root.focused is selector
    assert not selector.can_step(-1) and selector.can_step(1)
    drive.tap(Key.RIGHT)
    drive.tap(Key.RIGHT)
    assert selector.index == 1 and seen == ["B"]


def test_clicking_the_arrows_steps_back_and_on() -> None:
    selector = Selector(["Low", "Medium", "High"], 1)
    _, drive = column(selector)
    x, y = selector.absolute_position
    w, h = selector.size
    drive.click(x + 12, y + h / 2)
    assert selector.value == "Low"
    drive.click(x + w - 12, y + h / 2)
    drive.click(x + w - 12, y + h / 2)
    assert selector.value == "High"


def test_options_index_and_value_read_and_set() -> None:
    seen: list[object] = []
    selector = Selector(("Low", "High"), on_change=seen.append)
    selector.value = "High"
    assert selector.index == 1 and seen == ["High"]
    selector.index = 1
    assert seen == ["High"]
    selector.options = ["Off", "Low", "High", "Ultra"]  # keeps High selected
    assert selector.value == "High" and selector.index == 2 and seen == ["High", "High"]
    selector.options = ["Off", "On"]  # High is gone: the first option
    assert selector.value == "Off" and seen[-1] == "Off"
    with pytest.raises(ValueError, match=r"'Ultra' is not one of the options \['Off', 'On'\]"):
        selector.value = "Ultra"


def test_selector_bad_input() -> None:
    with pytest.raises(ValueError, match="at least one option"):
        Selector([])
    with pytest.raises(ValueError, match=r"index 3 is out of range for 2 options"):
        Selector(["a", "b"], 3)
    with pytest.raises(ValueError, match=r"index -1 is out of range"):
        Selector(["a", "b"]).index = -1
    with pytest.raises(TypeError, match=r"index must be an int, got '1'"):
        Selector(["a", "b"], "1")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="options must be a sequence"):
        Selector("abc")
    selector = Selector(["a"])
    with pytest.raises(ValueError):
        selector.options = []
    assert selector.options == ("a",)


def test_a_disabled_selector_ignores_input() -> None:
    selector = Selector(["a", "b"], enabled=False)
    _, drive = column(Button("x"), selector)
    drive.click(*centre(selector))
    drive.tap(Key.RIGHT)
    assert selector.index == 0



def drawn_option(box: VBox, selector: Selector) -> tuple[object, tuple[float, float, float, float]]:
    """The option's text as a ProbeRenderer records it, and the room between the arrows."""
    from guikit.gui.selector import SelectorStyle
    from guikit.screencheck import ProbeRenderer

    probe = ProbeRenderer((800, 200))
    probe.begin_frame(800, 200)
    box.draw(probe)
    probe.end_frame()
    [text] = [d for d in probe.drawn if d.kind == "text"]
    style = probe.theme.style(SelectorStyle)
    x, y = selector.absolute_position
    width, height = selector.size
    side = 2 * style.padding[0] + style.arrow_size
    return text, (x + side, y, width - 2 * side, height)


def test_an_option_too_wide_for_its_box_is_drawn_smaller_inside_it() -> None:
    from guikit.gui.selector import SelectorStyle
    from guikit.theme import Theme

    style = Theme.default().style(SelectorStyle)
    selector = Selector(["SSAO", "Baked (texture)"], 1)
    box, _ = column(selector)
    natural_width = selector.size[0]
    text, _ = drawn_option(box, selector)
    full_height = text.rect[3]
    # A page 7 pixels narrower than the option needs (pseudo's 311 on a 304 page).
    selector.max_size = (natural_width - 7, 10_000)
    box.layout()
    assert selector.size[0] == natural_width - 7
    text, (left, top, room, height) = drawn_option(box, selector)
    x, y, width, text_height = text.rect
    assert left <= x and x + width <= left + room, (text.rect, left, room)
    assert top <= y and y + text_height <= top + height
    assert text.clip is None, "it fits: nothing is cut"
    assert text_height < full_height and style.min_text_size < style.text_size
    selector.index = 0  # an option that fits is drawn at the style's size
    assert drawn_option(box, selector)[0].rect[3] == full_height
    # Far too narrow: the floor, and cut at the arrows rather than smaller still.
    selector.index = 1
    selector.max_size = (natural_width / 3, 10_000)
    box.layout()
    text, room_rect = drawn_option(box, selector)
    assert text.clip == room_rect
    floor = Theme.default().font.metrics(style.min_text_size).box_height
    assert text.rect[3] == pytest.approx(floor, abs=1)

# -- ProgressBar ---------------------------------------------------------------------------


def test_progress_bar_clamps_and_checks() -> None:
    bar = ProgressBar(0.25)
    assert bar.value == 0.25 and bar.percent_text == "25 %"
    bar.value = 3
    assert bar.value == 1.0
    bar.value = -1
    assert bar.value == 0.0
    with pytest.raises(TypeError, match=r"value must be a number, got '0.5'"):
        ProgressBar("0.5")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="finite"):
        bar.value = math.nan
    assert not bar.is_selectable and bar.preferred_size == (240.0, 16.0)


# -- Image ---------------------------------------------------------------------------------


def test_placement_fit_fill_and_stretch() -> None:
    box = (10.0, 20.0, 200.0, 100.0)
    # A 100x100 picture: fit makes it 100x100 centred; fill crops its middle 100x50.
    assert placement("fit", (100, 100), box) == ((60.0, 20.0, 100.0, 100.0),
                                                 (0.0, 0.0, 100.0, 100.0))
    assert placement("fill", (100, 100), box) == (box, (0.0, 25.0, 100.0, 50.0))
    assert placement("stretch", (100, 100), box) == (box, (0.0, 0.0, 100.0, 100.0))


def test_an_image_widget_shows_a_texture_holder_image(tmp_path) -> None:
    pixels = np.zeros((30, 60, 4), np.uint8)
    pixels[...] = (200, 40, 40, 255)
    save_png(tmp_path / "red.png", pixels)
    textures = TextureHolder()
    textures.load("red", tmp_path / "red.png")
    widget = Image(textures.get("red"))
    assert widget.preferred_size == (60.0, 30.0) and not widget.is_selectable
    sized = Image(textures.get("red"), size=(20, 20), scale_mode="stretch")
    assert sized.preferred_size == (20.0, 20.0)
    with pytest.raises(TypeError, match=r"shows a guikit.resources.Picture"):
        Image(pixels)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"unknown scale_mode 'zoom'; known: fit, fill, stretch"):
        Image(textures.get("red"), scale_mode="zoom")
    assert isinstance(widget.image, Picture)


# -- through real SDL events ----------------------------------------------------------------


def test_the_widgets_answer_events_pushed_through_sdl() -> None:
    from guikit import Slider

    slider = Slider(0, 10, 5, step=1)
    box = Checkbox("Vsync")
    selector = Selector(["Low", "High"])
    root = VBox(spacing=8, position=(10, 10))
    for widget in (slider, box, selector):
        root.pack(widget)
    root.layout()
    with Driver(root, through_sdl=True) as drive:
        assert drive.sdl_library == "pysdl2"
        drive.tap("Right")
        drive.tap("Down")
        drive.tap("Space")
        drive.tap("Down")
        drive.tap("Right")
        drive.click(*centre(box))
    assert (slider.value, box.checked, selector.value) == (6, False, "High")
    assert root.focused is box
