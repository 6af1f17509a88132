"""Style transitions beyond Button: every widget with state skins eases between them over
its style's `transition` (guikit.gui.kit.state_look), sampled mid-way against the easing."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import (
    Button,
    Checkbox,
    Dropdown,
    Root,
    Selector,
    Slider,
    TextInput,
    ToggleSwitch,
    VBox,
    anim,
)
from guikit.gui.checkbox import CheckboxStyle
from guikit.gui.dropdown import DropdownStyle
from guikit.gui.selector import SelectorStyle
from guikit.gui.slider import SliderStyle
from guikit.gui.text_input import TextInputStyle
from guikit.gui.toggle_switch import ToggleSwitchStyle
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

W, H = 360, 420
STYLES = {Checkbox: CheckboxStyle, ToggleSwitch: ToggleSwitchStyle, Dropdown: DropdownStyle,
          Selector: SelectorStyle, Slider: SliderStyle, TextInput: TextInputStyle}


def frame(root, renderer) -> np.ndarray:
    renderer.begin_frame(W, H)
    renderer.fill_rect((0, 0, W, H), (0, 0, 0, 1))
    root.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()[..., :3].astype(float)


@pytest.fixture
def scene():
    anim.reduce_motion = False
    top = VBox(anchor="center", spacing=12)
    widgets = [top.pack(Button("Start", size=(160, 40))),
               top.pack(Checkbox("Vertical sync")),
               top.pack(ToggleSwitch("Music", True)),
               top.pack(Dropdown(["Low", "High"])),
               top.pack(Selector(["Easy", "Hard"])),
               top.pack(Slider(0, 10, 4)),
               top.pack(TextInput("name"))]
    root = Root(top, theme=Theme.builtin("default"), window_size=(W, H))
    root.update(1 / 60)  # the tree's time runs
    root.layout()
    yield root, widgets
    anim.reduce_motion = False


def box_of(widget) -> tuple[slice, slice]:
    x, y = widget.absolute_position
    w, h = widget.size
    return slice(int(y), int(y + h)), slice(int(x), int(x + w))


def test_bundled_themes_give_every_stateful_widget_about_a_tenth_of_a_second():
    for name in ("default", "light"):
        theme = Theme.builtin(name)
        for kind, style in STYLES.items():
            assert 0.08 <= theme.style(style).transition <= 0.12, (name, kind.__name__)


@pytest.mark.parametrize("index", [1, 2, 3, 4, 5, 6],
                         ids=["checkbox", "toggle_switch", "dropdown", "selector", "slider",
                              "text_input"])
def test_a_focus_change_eases_and_is_sampled_mid_way(scene, index):
    root, widgets = scene
    widget = widgets[index]
    renderer = SoftwareRenderer()
    rows, cols = box_of(widget)
    normal = frame(root, renderer)[rows, cols]
    widget.grab_focus()
    start = frame(root, renderer)[rows, cols]
    same = np.abs(start - normal).max(axis=2) <= 1
    if widget is not widgets[6]:  # a field's caret and selection show at once, not eased
        assert same.all(), "the change starts from the old look"
    seconds = root.layout_theme.style(STYLES[type(widget)]).transition
    root.update(seconds / 2)
    midway = frame(root, renderer)[rows, cols]
    root.update(seconds / 2)
    focused = frame(root, renderer)[rows, cols]
    change = np.abs(focused - normal).max(axis=2)
    assert change.max() > 40, "the two looks differ"
    share = anim.EASINGS["out_quad"](0.5)
    expected = normal + (focused - normal) * share
    # Where the look changes most (fills, rings, captions), and was the old one at first.
    strong = (change > 40) & same
    error = np.abs(midway - expected).max(axis=2)[strong]
    # Opaque parts blend exactly; a skin's translucent glow over itself, a little less.
    assert np.median(error) <= 2 and np.percentile(error, 90) <= 6, \
        (np.median(error), np.percentile(error, 90))
    # Neither end: mid-way is visibly between the two.
    assert np.abs(midway - normal).max(axis=2)[strong].mean() > 10
    assert np.abs(midway - focused).max(axis=2)[strong].mean() > 10


def test_a_disabled_checkbox_fades_its_skin_and_caption(scene):
    root, widgets = scene
    box = widgets[1]
    renderer = SoftwareRenderer()
    rows, cols = box_of(box)
    enabled = frame(root, renderer)[rows, cols]
    box.enabled = False
    seconds = root.layout_theme.style(CheckboxStyle).transition
    frame(root, renderer)
    root.update(seconds / 2)
    midway = frame(root, renderer)[rows, cols]
    root.update(seconds)
    disabled = frame(root, renderer)[rows, cols]
    strong = np.abs(disabled - enabled).max(axis=2) > 30
    assert strong.any()
    expected = enabled + (disabled - enabled) * anim.EASINGS["out_quad"](0.5)
    assert np.median(np.abs(midway - expected).max(axis=2)[strong]) <= 2


def test_reduce_motion_snaps_every_widget(scene):
    root, widgets = scene
    renderer = SoftwareRenderer()
    frame(root, renderer)
    anim.reduce_motion = True
    for widget in widgets[1:4]:
        rows, cols = box_of(widget)
        widget.grab_focus()
        snapped = frame(root, renderer)[rows, cols]
        root.update(1.0)
        assert np.abs(frame(root, renderer)[rows, cols] - snapped).max() <= 1, widget


def test_only_the_fading_widget_is_redrawn(scene):
    root, widgets = scene
    renderer = SoftwareRenderer()
    frame(root, renderer)
    draws: list[str] = []
    for widget in widgets:
        widget.draw = (lambda w, original: lambda r: (draws.append(type(w).__name__),
                                                      original(r)))(widget, widget.draw)
    widgets[2].grab_focus()  # the ToggleSwitch takes the focus from the Button
    frame(root, renderer)
    draws.clear()
    for _ in range(8):
        root.update(1 / 60)
        frame(root, renderer)
    # The two whose state changed fade (one in, one out); nothing else is redrawn.
    assert set(draws) == {"Button", "ToggleSwitch"}, draws
    assert draws.count("ToggleSwitch") >= 5
    draws.clear()
    for _ in range(3):  # the fade is over: nothing redraws
        root.update(1 / 60)
        frame(root, renderer)
    assert draws == []
