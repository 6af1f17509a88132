"""Right-to-left layouts: HBox, VBox, Grid, anchors, Slider, ProgressBar, Tabs and navigation
mirror under an RTL language or layout_direction="rtl" (issue 23 item 5)."""

from __future__ import annotations

import numpy as np
import pytest
from gallery_support import draw_with_gl
from i18n_support import game_catalogs

from guikit import (
    Button,
    Container,
    Grid,
    HBox,
    Label,
    ProgressBar,
    Slider,
    Spacer,
    Tabs,
    VBox,
    i18n,
)
from guikit.events import Key, KeyPressed, MouseButton, MouseButtonPressed
from guikit.gui.progress_bar import ProgressBarStyle
from guikit.gui.slider import SliderStyle
from guikit.theme import Theme


@pytest.fixture(autouse=True)
def _catalogs(tmp_path):
    i18n.reset()
    i18n.load_catalogs(game_catalogs(tmp_path), "game")
    yield
    i18n.reset()


def _boxes(count=3, width=40.0):
    return [Spacer(width + 10 * index, 20) for index in range(count)]


def _xs(children):
    return [child.position[0] for child in children]


def test_an_rtl_hbox_runs_from_the_right_and_start_means_right():
    row = HBox(size=(400, 40), spacing=5, layout_direction="rtl")
    children = [row.pack(box) for box in _boxes()]
    row.layout()
    # 40, 50 and 60 wide, 5 apart, from the right edge leftwards.
    assert [(c.position[0], c.size[0]) for c in children] == [(360, 40), (305, 50), (240, 60)]
    row.layout_direction = "ltr"
    row.layout()
    assert _xs(children) == [0, 45, 100]


def test_an_rtl_vbox_aligns_start_to_the_right_and_keeps_its_padding_on_the_start_side():
    column = VBox(size=(300, 200), padding=(10, 0, 0, 0), layout_direction="rtl")
    children = [column.pack(box) for box in _boxes(2)]
    column.layout()
    assert [(c.position[0] + c.size[0]) for c in children] == [290, 290]


def test_an_rtl_grid_puts_the_first_column_on_the_right():
    grid = Grid(2, spacing=(10, 0), layout_direction="rtl")
    name, control = grid.pack(Spacer(100, 20)), grid.pack(Spacer(50, 20))
    grid.layout()
    assert grid.size[0] == 160
    assert (name.position[0], control.position[0]) == (60, 0)


def test_the_language_mirrors_every_tree_that_inherits_and_ltr_keeps_a_container_as_it_is():
    screen = VBox(anchor="top_left", size=(400, 300))
    row = screen.pack(HBox(spacing=5))
    cells = [row.pack(box) for box in _boxes()]
    numbers = screen.pack(HBox(spacing=5, layout_direction="ltr"))
    digits = [numbers.pack(box) for box in _boxes(2)]
    screen.window_size = (400, 300)
    screen.layout()
    english = _xs(cells)
    assert english == [0, 45, 100] and _xs(digits) == [0, 45]
    i18n.set_language("ar")
    assert screen.is_layout_rtl and row.is_layout_rtl and cells[0].is_layout_rtl
    assert not numbers.is_layout_rtl and not digits[0].is_layout_rtl
    screen.layout()
    assert cells[0].absolute_position[0] > cells[1].absolute_position[0] > \
        cells[2].absolute_position[0]
    assert numbers.position[0] + numbers.size[0] == 400  # the row sits on the right...
    assert _xs(digits) == [0, 45]  # ...but runs left to right inside
    i18n.set_language("de")
    screen.layout()
    assert _xs(cells) == english


def test_anchored_children_swap_sides_and_hand_placed_ones_stay():
    hud = Container(size=(640, 360), layout_direction="rtl")
    score = hud.pack(Label("1234"))
    score.anchor, score.anchor_offset = "top_left", (12, 12)
    pointer = hud.pack(Spacer(10, 10))
    pointer.position = (100, 100)
    hud.layout()
    assert score.position[0] + score.size[0] == 640 - 12 and score.position[1] == 12
    assert pointer.position == (100, 100)


def test_left_and_right_move_the_focus_as_the_screen_shows():
    row = HBox(spacing=5, layout_direction="rtl")
    first, second, third = (row.pack(Button(text)) for text in ("One", "Two", "Three"))
    row.layout()
    first.grab_focus()
    assert first.absolute_position[0] > second.absolute_position[0]
    row.handle_event(KeyPressed(Key.LEFT))
    assert second.is_selected  # the one on the left of "One" is "Two"
    row.handle_event(KeyPressed(Key.LEFT))
    assert third.is_selected
    row.handle_event(KeyPressed(Key.RIGHT))
    assert second.is_selected


def test_an_rtl_slider_grows_leftwards_by_key_and_pointer():
    box = HBox(layout_direction="rtl")
    slider = box.pack(Slider(0, 10, 5, step=1))
    box.layout()
    slider.handle_event(KeyPressed(Key.LEFT))
    assert slider.value == 6
    slider.handle_event(KeyPressed(Key.RIGHT))
    slider.handle_event(KeyPressed(Key.RIGHT))
    assert slider.value == 4
    x, y = slider.absolute_position
    width, height = slider.size
    slider.handle_event(MouseButtonPressed(x + width - 1, y + height / 2, MouseButton.LEFT))
    assert slider.value == 0  # the minimum is at the right end


def _color_share(image, color, columns):
    wanted = np.array(color[:3]) * 255
    region = image[:, columns, :3].astype(float)
    return float(np.mean(np.all(np.abs(region - wanted) < 40, axis=-1)))


@pytest.mark.parametrize("direction", ["ltr", "rtl"])
def test_slider_and_progress_bar_fill_from_their_start_side(gl_context, direction):
    theme = Theme.default()
    screen = VBox(size=(200, 80), spacing=10, align="stretch", layout_direction=direction)
    slider = screen.pack(Slider(0, 1, 0.2))
    slider.min_size = (200, 0)
    bar = screen.pack(ProgressBar(0.25))
    bar.min_size = (200, 0)
    screen.layout()
    image = draw_with_gl(theme, screen, (200, 80))
    slider_fill = theme.style(SliderStyle).value_fill
    bar_fill = theme.style(ProgressBarStyle).fill
    # The fills are the only pixels in these colours: compare the two ends' columns.
    left, right = slice(0, 60), slice(140, 200)
    near, far = (left, right) if direction == "ltr" else (right, left)
    assert _color_share(image, slider_fill, near) > 0.0
    assert _color_share(image, slider_fill, far) == 0.0
    assert _color_share(image, bar_fill, near) > 0.0
    assert _color_share(image, bar_fill, far) == 0.0


def test_rtl_tabs_run_from_the_right_and_left_goes_to_the_next():
    tabs = Tabs([("One", VBox()), ("Two", VBox()), ("Three", VBox())], size=(500, 200),
                layout_direction="rtl")
    tabs.layout()
    rects = tabs.bar.tab_rects(tabs.layout_theme)
    assert rects[0][0] > rects[1][0] > rects[2][0]
    assert rects[0][0] + rects[0][2] == pytest.approx(tabs.bar.size[0])
    tabs.bar.grab_focus()
    tabs.bar.handle_event(KeyPressed(Key.LEFT))
    assert tabs.selected_index == 1


def test_a_bad_direction_is_named():
    with pytest.raises(ValueError, match="layout_direction must be one of inherit, ltr, rtl, "
                                         "got 'right'"):
        HBox(layout_direction="right")


def test_a_text_field_in_an_rtl_layout_starts_on_the_right(gl_context):
    from guikit import TextInput
    from guikit.gui.text_input import TextInputStyle

    theme = Theme.default()
    row = HBox(layout_direction="rtl")
    field = row.pack(TextInput(placeholder="...."))
    plain = TextInput()
    row.layout()
    assert field.paragraph_direction == "rtl" and plain.paragraph_direction == "auto"
    field.text = "hello"  # a Latin word is still a left-to-right paragraph
    assert field.paragraph_direction == "ltr"
    field.text = "مرحبا"
    assert field.paragraph_direction == "rtl"
    field.text = "2024"  # digits alone: the layout decides
    assert field.paragraph_direction == "rtl"
    field.direction = "ltr"
    assert field.paragraph_direction == "ltr"
    field.direction = "auto"
    field.text = ""
    image = draw_with_gl(theme, row, (int(field.size[0]), int(field.size[1])))
    hint = theme.style(TextInputStyle).placeholder
    half = int(field.size[0]) // 2
    assert _color_share(image, hint, slice(half, None)) > 0.0  # the placeholder is on the right
    assert _color_share(image, hint, slice(0, half)) == 0.0


@pytest.mark.parametrize("direction", ["ltr", "rtl"])
def test_a_checkbox_puts_its_box_on_its_start_side(gl_context, direction):
    from guikit import Checkbox
    from guikit.gui.checkbox import CheckboxStyle

    theme = Theme.default()
    row = HBox(layout_direction=direction)
    box = row.pack(Checkbox("Fullscreen", True))
    row.layout()
    width, height = (int(side) for side in box.size)
    image = draw_with_gl(theme, row, (width, height))
    fill = np.abs(image[..., :3].astype(int) - [255, 0, 255]).sum(axis=-1) > 60
    box_side = theme.style(CheckboxStyle).box_size
    start, end = slice(0, box_side), slice(width - box_side, width)
    near, far = (start, end) if direction == "ltr" else (end, start)
    # The box is a filled square the full box height; the caption's letters are not.
    assert fill[:, near].mean() > fill[:, far].mean()


@pytest.mark.parametrize("direction", ["ltr", "rtl"])
def test_a_toggle_switch_puts_its_track_on_its_start_side_and_its_caption_after(
        gl_context, direction):
    from guikit import ToggleSwitch
    from guikit.gui.toggle_switch import ToggleSwitchStyle

    theme = Theme.default()
    style = theme.style(ToggleSwitchStyle)
    row = HBox(layout_direction=direction)
    switch = row.pack(ToggleSwitch("Vertical sync", True))
    row.layout()
    width, height = (int(side) for side in switch.size)
    image = draw_with_gl(theme, row, (width, height))
    track = style.track_width + style.focus_gap + style.focus_ring_width
    start, end = slice(0, track), slice(width - track, width)
    near, far = (start, end) if direction == "ltr" else (end, start)
    # The track is on (the accent) on the start side; the caption's text is on the other.
    assert _color_share(image, style.track_on, near) > 0.2
    assert _color_share(image, style.track_on, far) == 0.0
    ink = np.abs(image[..., :3].astype(int) - [255, 0, 255]).sum(axis=-1) > 60
    assert ink[:, far].mean() > 0.05


@pytest.mark.parametrize("direction", ["ltr", "rtl"])
def test_a_form_row_stacks_its_name_above_its_controls_when_narrow(direction):
    from guikit.gui.layout import FormRow

    column = VBox(layout_direction=direction, size=(200, 200))
    row = column.pack(FormRow(spacing=10, line_gap=3))
    name = row.pack(Label("Render scale", size=16))
    controls = [row.pack(Spacer(60, 20)) for _ in range(2)]
    side_by_side = row.side_by_side_width()
    assert side_by_side == name.size[0] + 2 * 60 + 2 * 10
    assert not row.fit_width(side_by_side) and row.fit_width(side_by_side - 1)
    column.layout()
    assert row.size == (max(name.size[0], 130), name.size[1] + 3 + 20)
    assert controls[0].position[1] == name.position[1] + name.size[1] + 3
    start = (lambda w: w.position[0]) if direction == "ltr" else \
        (lambda w: -(w.position[0] + w.size[0]))
    assert start(name) == start(controls[0])  # both lines from the start side
    assert abs(controls[1].position[0] - controls[0].position[0]) == 70


def test_a_tab_bar_squeezes_its_padding_then_wraps_to_its_max_width():
    theme = Theme.default()
    tabs = Tabs([(title, VBox()) for title in ("Controls", "Graphics", "Audio",
                                               "Accessibility")])
    bar = tabs.bar
    natural = bar.measure(theme)[0]
    bar.max_size = (natural - 20, 10_000)
    squeezed = bar.tab_rects(theme)
    assert max(x + w for x, _y, w, _h in squeezed) <= natural - 20
    assert {y for _x, y, _w, _h in squeezed} == {0.0}  # still one row
    bar.max_size = (natural / 2, 10_000)
    wrapped = bar.tab_rects(theme)
    assert max(x + w for x, _y, w, _h in wrapped) <= natural / 2
    assert len({y for _x, y, _w, _h in wrapped}) >= 2
    assert bar.measure(theme)[1] > wrapped[0][3] * 2
