"""Widget arguments checked where they are given, huge ranges and counts (issue 19 items 5, 6,
8, 16, 17, 19, 22): each bad value is refused at once with its name, or handled."""

from __future__ import annotations

import math
import time

import pytest

from guikit import Button, Container, Dropdown, Grid, Label, ListView, Panel, Slider, Spacer, VBox
from guikit.events import Key, KeyMod, KeyPressed, KeyReleased, MouseWheel, Resized
from guikit.gui import dropdown as dropdown_module
from guikit.gui.list_view import MAX_ROW_WIDGETS
from guikit.gui.tabs import Tabs
from guikit.render.software import SoftwareRenderer
from guikit.text.font import Font


def tap(root: Container, key: Key, mods: KeyMod = KeyMod.NONE) -> None:
    root.handle_event(KeyPressed(key, mods))
    root.handle_event(KeyReleased(key, mods))


def focused_root(widget) -> Container:
    root = VBox()
    root.pack(widget)
    root.handle_event(Resized(800, 600))
    widget.grab_focus()
    return root


# -- item 5 and 22: Slider ranges ---------------------------------------------------------------


@pytest.mark.parametrize(("make", "message"), [
    (lambda: Slider(-1e308, 1e308), r"the range -1e\+308 to 1e\+308 is wider than a float holds"),
    (lambda: Slider(0, 10 ** 400), r"maximum must be a finite number, got \(an integer of about "
                                   r"401 digits\)"),
    (lambda: Slider(-10 ** 400, 0), r"minimum must be a finite number, got -\(an integer"),
    (lambda: Slider(0, 1, step=10 ** 400), r"step must be a finite number"),
    (lambda: Slider(0, 1, 10 ** 400), r"value must be a finite number"),
])
def test_slider_ranges_a_float_cannot_hold_are_refused_naming_them(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_slider_setters_and_set_range_refuse_an_overflowing_range_and_keep_the_old_one():
    slider = Slider(-1e308, 0)
    with pytest.raises(ValueError, match="wider than a float holds"):
        slider.maximum = 1e308
    with pytest.raises(ValueError, match="wider than a float holds"):
        slider.set_range(-1e308, 1e308)
    assert (slider.minimum, slider.maximum) == (-1e308, 0)
    slider.set_range(1e307, 1e308)  # on the way there the range spans 2e308: not refused
    assert (slider.minimum, slider.maximum) == (1e307, 1e308)


def test_a_slider_near_the_largest_float_steps_to_its_ends_without_raising():
    # Right, PageUp and the wheel raised "value must be a finite number, got inf".
    slider = Slider(0, 1.7e308, 1.6e308)
    root = focused_root(slider)
    tap(root, Key.RIGHT)
    tap(root, Key.RIGHT, KeyMod.LSHIFT)
    assert slider.value == 1.7e308
    slider.value = 1.6e308
    tap(root, Key.PAGEUP)
    assert slider.value == 1.7e308
    slider.handle_event(MouseWheel(0, 1e300))
    assert slider.value == 1.7e308
    slider.handle_event(MouseWheel(0, -math.inf))
    assert slider.value == 0.0
    slider.handle_event(MouseWheel(0, math.nan))
    assert slider.value == 0.0


# -- item 6: Tabs ---------------------------------------------------------------------------------


def test_removing_the_tabs_page_or_bar_is_refused_and_the_tabs_keep_working():
    first, second = VBox(), VBox()
    first.pack(Button("One"))
    second.pack(Button("Two"))
    tabs = Tabs([("Video", first), ("Audio", second)])
    root = focused_root(tabs)
    with pytest.raises(ValueError, match=r"is the page of tab 'Video'"):
        tabs.remove(tabs.page)
    with pytest.raises(ValueError, match=r"tab bar .* cannot be removed"):
        tabs.remove(tabs.bar)
    with pytest.raises(ValueError):
        tabs.clear()
    tap(root, Key.E)  # raised "is not a child of <Tabs>" after the removal was accepted
    assert tabs.selected_index == 1 and tabs.page is second and second.parent is tabs
    tap(root, Key.Q)
    assert tabs.selected_index == 0 and first.parent is tabs and second.parent is None


# -- item 8: sizes, positions, padding, offsets checked where they are given --------------------


@pytest.mark.parametrize(("make", "message"), [
    (lambda: Label("x", size=1025), r"text size must be from 1 to 1024 pixels, got 1025"),
    (lambda: Label("x", size=10 ** 20), r"text size must be from 1 to 1024 pixels, got "
                                        r"\(an integer of about 21 digits\)"),
    (lambda: Label("x", size=0), r"got 0"),
    (lambda: Button("x", text_size=1025), r"text_size must be from 1 to 1024 pixels, got 1025"),
    (lambda: Button("x", position=(math.inf, 0)), r"position must be two finite numbers, "
                                                  r"got \(inf, 0\)"),
    (lambda: Label("x", position=(0, math.nan)), r"position must be two finite numbers"),
    (lambda: Button("x", position=(10 ** 400, 0)), r"position must be two finite numbers"),
    (lambda: Button("x", size=(math.inf, 40)), r"size must be two finite numbers"),
    (lambda: VBox(padding=math.inf), r"padding .* each finite and none negative; got inf"),
    (lambda: VBox(padding=(4, math.nan)), r"padding .*; got \(4, nan\)"),
    (lambda: Panel("P", padding=math.inf), r"padding .*; got inf"),
    (lambda: VBox(spacing=math.inf), r"spacing must be a finite number >= 0, got inf"),
    (lambda: Grid(2, spacing=(1, math.inf)), r"spacing must be a finite number >= 0, got inf"),
    (lambda: VBox(anchor="center", anchor_offset=(math.nan, 0)),
     r"anchor_offset must be two finite numbers, got \(nan, 0\)"),
    (lambda: Spacer(math.inf), r"Spacer width must be a finite number, got inf"),
    (lambda: Spacer(0, math.nan), r"Spacer height must be a finite number, got nan"),
    (lambda: Spacer(-3), r"Spacer width must not be negative, got -3"),
])
def test_bad_sizes_and_positions_are_refused_at_construction_naming_the_value(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_setters_refuse_the_same_values_and_keep_the_old_ones():
    label, button, box = Label("x", position=(3, 4)), Button("b"), VBox(padding=2)
    cases = [
        (lambda: setattr(label, "text_size", 1025), lambda: label.text_size == 16),
        (lambda: setattr(button, "text_size", 2000), lambda: button.text_size is None),
        (lambda: setattr(label, "position", (math.nan, 1)), lambda: label.position == (3, 4)),
        (lambda: setattr(button, "position", (0, -math.inf)),
         lambda: button.position == (0, 0)),
        (lambda: setattr(button, "size", (10, math.inf)), lambda: button.size == (200, 44)),
        (lambda: setattr(button, "min_size", (math.inf, 0)), lambda: button.min_size == (0, 0)),
        (lambda: setattr(box, "padding", math.inf), lambda: box.padding == (2, 2, 2, 2)),
        (lambda: setattr(box, "spacing", math.nan), lambda: box.spacing == 0),
        (lambda: setattr(box, "anchor_offset", (0, math.nan)),
         lambda: box.anchor_offset == (0, 0)),
    ]
    for assign, unchanged in cases:
        with pytest.raises(ValueError):
            assign()
        assert unchanged()
    button.max_size = (math.inf, 80)  # "no limit" is what max_size's infinity means
    assert button.max_size == (math.inf, 80)


# -- item 16: ListView row heights ------------------------------------------------------------


@pytest.mark.parametrize("height", [0.01, 0.001, 1e-5, 0.999, 1e308, 10 ** 400])
def test_list_rows_below_a_pixel_or_beyond_a_window_are_refused(height):
    # 0.001 made a row widget for each of 100,000 items; 1e-5 ran out of memory.
    with pytest.raises(ValueError, match=r"row_height must be from 1 to 16384 pixels, got"):
        ListView(range(100_000), row_height=height)


def _built(items: int) -> tuple[ListView, float]:
    """A list of `items` rows 1 px tall in a 50,000 px view, and its CPU time to build."""
    started = time.thread_time()
    view = ListView(range(items), row_height=1, size=(320, 50_000))
    return view, time.thread_time() - started


def test_a_list_taller_than_any_window_keeps_a_window_of_row_widgets():
    view, cost = _built(100_000)
    assert len(view.children) == MAX_ROW_WIDGETS
    # Its cost is its row widgets', not its items': against a list of just as many items
    # as row widgets (CPU time, so a loaded machine slows both alike; a wall-clock bound
    # failed CI at load 16).
    _, rows_only = _built(MAX_ROW_WIDGETS)
    assert cost < 2.0 * rows_only + 0.25
    view.scroll_by(50_000)
    assert len(view.children) == MAX_ROW_WIDGETS and view.children[0].text == "50000"
    assert len(ListView(range(100_000), row_height=1, size=(320, 500)).children) == 498


# -- item 17: Grid column counts --------------------------------------------------------------


def test_a_grid_of_a_billion_columns_lays_out_the_columns_it_uses():
    grid = Grid(10 ** 9, spacing=6)
    child = grid.pack(Spacer(30, 20))
    started = time.thread_time()  # CPU: a loaded machine stretches wall time
    grid.layout()
    assert time.thread_time() - started < 0.5
    assert grid.preferred_size == (30, 20) and child.position == (0, 0)
    second = grid.pack(Spacer(10, 40))
    grid.layout()
    assert grid.preferred_size == (46, 40) and second.position == (36, 0)  # one row
    with pytest.raises(ValueError, match=r"a Grid needs columns >= 1, got True"):
        Grid(True)


# -- item 19: a Dropdown of 100,000 options ---------------------------------------------------


class CountingRenderer(SoftwareRenderer):
    def __init__(self) -> None:
        super().__init__()
        self.texts: list[str] = []

    def text(self, text, *args, **kwargs) -> None:
        self.texts.append(text)
        super().text(text, *args, **kwargs)


def test_a_dropdown_of_100000_options_measures_and_draws_only_a_few(monkeypatch):
    # Each opening took about 2 s (and the first layout 2-4 s): every option was measured.
    measured = []
    original = Font.measure

    def counting(font, text, *args, **kwargs):
        measured.append(text)
        return original(font, text, *args, **kwargs)

    monkeypatch.setattr(Font, "measure", counting)
    options = [f"Item {i}" for i in range(100_000)] + ["The one very long option at the end"]
    root = Container()
    dropdown = root.pack(Dropdown(options, position=(10, 10)))
    root.handle_event(Resized(800, 600))
    started = time.thread_time()  # CPU: a loaded machine stretches wall time
    root.layout()
    for _ in range(3):
        assert dropdown.open()
        assert dropdown.list_rect is not None
        dropdown.close()
    assert time.thread_time() - started < 2.0
    assert len(measured) <= dropdown_module.MEASURED_LONGEST + 10
    assert "The one very long option at the end" in measured
    long_width = original(dropdown.layout_theme.style_for(dropdown).font,
                          "The one very long option at the end",
                          dropdown.layout_theme.style_for(dropdown).text_size)[0]
    assert dropdown.preferred_size[0] > long_width  # the widest option still fits the button
    dropdown.open()
    renderer = CountingRenderer()
    renderer.begin_frame(800, 600)
    root.draw(renderer)
    renderer.end_frame()
    shown_rows = dropdown._popup.content.children[0].rows
    assert 1 <= shown_rows <= dropdown.layout_theme.style_for(dropdown).max_rows
    rows_drawn = [text for text in renderer.texts if text.startswith("Item")]
    assert len(set(rows_drawn)) == shown_rows  # (a text may be drawn in more than one pass)


def test_typing_a_letter_in_a_long_list_jumps_to_the_next_option_with_it():
    options = [f"{'ab'[i % 2]}{i}" for i in range(100_000)] + ["Zed", "zoo", "\u00dfe"]
    dropdown = Dropdown(options)
    assert dropdown.next_starting_with("b", 0) == 1
    assert dropdown.next_starting_with("A", 99_998) == 0  # wraps round
    assert dropdown.next_starting_with("z", 0) == 100_000
    assert dropdown.next_starting_with("Z", 100_000) == 100_001
    assert dropdown.next_starting_with("q", 5) is None
    assert dropdown.next_starting_with("\u00df", 0) == 100_002  # folds to "ss"
    dropdown.options = ["one", "two"]
    assert dropdown.next_starting_with("t", 0) == 1  # the index follows new options
