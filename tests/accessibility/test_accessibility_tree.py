"""The accessible tree built from widget trees: roles, names, states, incremental updates,
and the action requests performed on them (no bus here:
tests/accessibility/test_accessibility_atspi.py reads the same tree through AT-SPI)."""

from __future__ import annotations

import logging
import threading

import accesskit
import numpy as np
import pytest

from guikit import (
    Button,
    Checkbox,
    Dialog,
    Dropdown,
    HBox,
    Image,
    Label,
    ListView,
    Panel,
    ProgressBar,
    Selector,
    Slider,
    Spacer,
    Tabs,
    TextInput,
    VBox,
)
from guikit.accessibility import describe, role_name
from guikit.accessibility.adapter import PlatformAdapter
from guikit.accessibility.bridge import _behind_modal
from guikit.accessibility.describe import focus_key
from guikit.accessibility.info import Info, Part
from guikit.accessibility.mirror import WINDOW_ID, Mirror
from guikit.accessibility.nodes import NodeBuilder
from guikit.accessibility.requests import perform
from guikit.accessibility.source import is_container, open_popups
from guikit.resources import Picture

WINDOW = Info(role="WINDOW", name="test")


def _menu():
    root = VBox(anchor="center", spacing=4)
    buttons = [root.pack(Button(text)) for text in ("Play", "Options", "Quit")]
    root.window_size = (800, 600)
    root.layout()
    return root, buttons


def _clean(top):
    """What a draw does to the change notification: everything drawn is clean."""
    stack = [top]
    while stack:
        node = stack.pop()
        node._dirty = False
        if is_container(node):
            node._stale = set()
            stack.extend(node.children)
    for content, _modal in open_popups(top):
        _clean(content)


def _by_role(mirror_changes):
    return {(info.role, info.name or info.value): (node_id, info)
            for node_id, info, _children in mirror_changes}


def test_each_widget_gets_its_role_name_value_and_states():
    root = VBox()
    root.pack(Label("Volume"))
    slider = root.pack(Slider(0, 10, 3, step=1, tooltip="How loud"))
    check = root.pack(Checkbox("Subtitles", checked=True))
    selector = root.pack(Selector(["Easy", "Hard"], 1))
    dropdown = root.pack(Dropdown(["Low", "High"]))
    bar = root.pack(ProgressBar())
    bar.value = 0.25
    field = root.pack(TextInput(placeholder="Your name"))
    toggle = root.pack(Button("Mute", toggle=True))
    off = root.pack(Button("Later"))
    off.enabled = False
    root.window_size = (800, 600)
    root.layout()

    info = describe(slider)
    assert (info.role, info.name, info.description) == ("SLIDER", "Volume", "How loud")
    assert info.numeric == (3.0, 0.0, 10.0, 1.0)
    assert {"INCREMENT", "DECREMENT", "SET_VALUE", "FOCUS"} <= set(info.actions)
    assert (describe(check).role, describe(check).toggled) == ("CHECK_BOX", True)
    chosen = describe(selector)
    assert (chosen.role, chosen.value, chosen.position_in_set, chosen.size_of_set) == (
        "SPIN_BUTTON", "Hard", 2, 2)
    assert (describe(dropdown).role, describe(dropdown).expanded) == ("COMBO_BOX", False)
    assert "EXPAND" in describe(dropdown).actions
    assert describe(bar).numeric == (25.0, 0.0, 100.0, 1.0)
    text = describe(field)
    assert (text.role, text.name, text.placeholder) == ("TEXT_INPUT", "Your name", "Your name")
    assert describe(toggle).toggled is False
    toggle.activate()
    assert describe(toggle).toggled is True
    disabled = describe(off)
    assert disabled.disabled and disabled.actions == ()
    x0, y0, x1, _y1 = describe(slider).bounds
    assert (x0, y0) == slider.absolute_position and x1 - x0 == slider.size[0] > 0


def test_layout_boxes_spacers_hidden_widgets_and_unnamed_images_are_not_read():
    root = VBox()
    row = root.pack(HBox())
    row.pack(Spacer())
    hidden = row.pack(Button("Secret"))
    hidden.visible = False
    pixels = Picture(np.zeros((4, 4, 4), dtype=np.uint8))
    picture = row.pack(Image(pixels, size=(8, 8)))
    logo = row.pack(Image(pixels, size=(8, 8)))
    logo.accessible_name = "guikit logo"
    assert describe(row).role == "GENERIC_CONTAINER"  # screen readers step over it
    assert describe(row.children[0]) is None
    assert hidden not in describe(row).children
    assert describe(picture).hidden and not describe(logo).hidden
    assert describe(logo).name == "guikit logo"
    assert describe(Panel(title="Sound")).role == "GROUP"


def test_overrides_replace_what_the_widget_says_and_mark_it_changed():
    root, (play, *_rest) = _menu()
    _clean(root)
    play.accessible_name = "Start a new game"
    play.accessible_description = "Ninety seconds to collect the orbs"
    play.accessible_role = "link"
    assert play.is_dirty and root.is_dirty  # the next pass sends it
    info = describe(play)
    assert (info.role, info.name, info.description) == (
        "LINK", "Start a new game", "Ninety seconds to collect the orbs")
    play.accessible_role = None
    assert describe(play).role == "BUTTON"
    with pytest.raises(ValueError, match="unknown accessible role 'clicky'"):
        play.accessible_role = "clicky"
    with pytest.raises(TypeError, match="must be a str"):
        play.accessible_name = 3
    assert role_name(accesskit.Role.CHECK_BOX) == "CHECK_BOX"
    assert role_name("tab list") == "TAB_LIST"


def test_tabs_are_a_tab_list_and_a_panel_and_focus_lands_on_the_selected_tab():
    root = VBox()
    tabs = root.pack(Tabs([("Video", Label("v")), ("Audio", Label("a"))], selected_index=1))
    root.window_size = (800, 600)
    root.layout()
    assert describe(tabs.bar).role == "TAB_LIST"
    first, second = describe(tabs.bar).children
    assert (describe(first).name, describe(first).selected) == ("Video", False)
    assert (describe(second).name, describe(second).selected) == ("Audio", True)
    # A tab is chosen by focus: no click action (AT-SPI's SelectChild would call it under
    # accesskit_unix's tree lock).
    assert describe(first).actions == ("FOCUS",)
    panel = describe(Part(tabs, "panel", 1))
    assert (panel.role, panel.name, panel.children) == ("TAB_PANEL", "Audio", (tabs.page,))
    tabs.bar.grab_focus()
    assert focus_key(tabs.bar) == Part(tabs.bar, "tab", 1)
    assert perform(first, "FOCUS", None) and tabs.selected_index == 0


def test_a_list_view_shows_its_visible_rows_and_the_selected_one_is_focused():
    root = VBox()
    view = root.pack(ListView([f"item {i}" for i in range(1000)], row_height=20,
                              size=(200, 100)))
    root.window_size = (800, 600)
    root.layout()
    info = describe(view)
    assert (info.role, info.size_of_set) == ("LIST", 1000)
    assert len(info.children) <= view.visible_rows + 1
    row = describe(info.children[2])
    assert (row.role, row.name, row.position_in_set) == ("LIST_ITEM", "item 2", 3)
    assert perform(Part(view, "row", 500), "FOCUS", None)
    assert view.selected_index == 500 and view.first_visible_index > 0
    assert focus_key(view) == Part(view, "row", 500)


def test_the_first_pass_sends_everything_and_an_unchanged_one_nothing():
    root, buttons = _menu()
    mirror = Mirror()
    first = mirror.changes(WINDOW, [root], full=True)
    ids = [node_id for node_id, _info, _children in first]
    assert WINDOW_ID in ids and len(ids) == len(set(ids)) == 5
    _clean(root)
    assert mirror.changes(WINDOW, [root]) == []
    assert [mirror.id_of(button) for button in buttons] == sorted(
        mirror.id_of(button) for button in buttons)


def test_a_change_sends_only_the_widgets_that_changed():
    root, (_play, options, quit_button) = _menu()
    mirror = Mirror()
    mirror.changes(WINDOW, [root], full=True)
    _clean(root)
    options.text = "Settings"
    changed = mirror.changes(WINDOW, [root])
    assert [info.name for _id, info, _children in changed] == ["Settings"]
    assert changed[0][0] == mirror.id_of(options)
    _clean(root)
    # A focus move redraws two buttons; neither's node differs (focus travels in the
    # update's focus field), so nothing is sent.
    quit_button.grab_focus()
    assert mirror.changes(WINDOW, [root]) == []


def test_removed_widgets_are_forgotten_and_new_ones_get_new_ids():
    root, (_play, options, _quit_button) = _menu()
    mirror = Mirror()
    mirror.changes(WINDOW, [root], full=True)
    old_id = mirror.id_of(options)
    _clean(root)
    root.remove(options)
    changed = mirror.changes(WINDOW, [root])
    parent = [children for node_id, _info, children in changed if node_id == mirror.id_of(root)]
    assert parent and old_id not in parent[0]
    assert mirror.id_of(options) is None and mirror.key_of(old_id) is None
    _clean(root)
    root.pack(options)
    mirror.changes(WINDOW, [root])
    assert mirror.id_of(options) not in (None, old_id)


def test_a_container_that_moves_takes_its_childrens_bounds_with_it():
    root, buttons = _menu()
    mirror = Mirror()
    mirror.changes(WINDOW, [root], full=True)
    _clean(root)
    root.window_size = (1000, 700)  # the anchored column moves; its buttons are not redrawn
    root.layout()
    changed = {node_id: info for node_id, info, _children in mirror.changes(WINDOW, [root])}
    for button in buttons:
        assert changed[mirror.id_of(button)].bounds[:2] == button.absolute_position


def test_disabling_a_container_disables_what_is_inside_it():
    root, buttons = _menu()
    mirror = Mirror()
    mirror.changes(WINDOW, [root], full=True)
    _clean(root)
    root.enabled = False
    changed = {node_id: info for node_id, info, _children in mirror.changes(WINDOW, [root])}
    assert all(changed[mirror.id_of(button)].disabled for button in buttons)


def test_a_dialog_is_modal_and_requests_behind_it_are_refused():
    root, (play, *_rest) = _menu()
    dialog = Dialog("Quit?", "Sure?", ("Quit", "Cancel")).open(over=root)
    (content, modal), = open_popups(root)
    assert content is dialog and modal
    info = describe(dialog)
    assert (info.role, info.name, info.description, info.modal) == ("DIALOG", "Quit?",
                                                                   "Sure?", True)
    assert info.children == dialog.buttons
    assert _behind_modal(play) and not _behind_modal(dialog.buttons[0])
    mirror = Mirror()
    sent = mirror.changes(WINDOW, [root, dialog], full=True)
    assert _by_role(sent)[("DIALOG", "Quit?")]


def test_requests_act_as_the_user_would():
    root = VBox()
    button_clicks = []
    button = root.pack(Button("Go", on_click=lambda: button_clicks.append(1)))
    slider = root.pack(Slider(0, 10, 5, step=1))
    selector = root.pack(Selector(["a", "b", "c"]))
    dropdown = root.pack(Dropdown(["x", "y"]))
    field = root.pack(TextInput())
    root.window_size = (800, 600)
    root.layout()
    assert perform(button, "CLICK", None) and button_clicks == [1]
    assert perform(slider, "INCREMENT", None) and slider.value == 6
    assert perform(slider, "DECREMENT", None) and slider.value == 5
    assert perform(slider, "SET_VALUE", (accesskit.ActionDataKind.NUMERIC_VALUE, 8.0))
    assert slider.value == 8
    assert perform(selector, "INCREMENT", None) and selector.value == "b"
    assert perform(selector, "SET_VALUE", (accesskit.ActionDataKind.VALUE, "c"))
    assert selector.value == "c"
    assert perform(field, "SET_VALUE", (accesskit.ActionDataKind.VALUE, "Ada"))
    assert field.text == "Ada"
    assert perform(dropdown, "EXPAND", None) and dropdown.is_open
    options = open_popups(root)[-1][0].children[0]
    assert describe(options).role == "LIST"
    assert perform(Part(options, "option", 1), "CLICK", None)
    assert dropdown.value == "y" and not dropdown.is_open
    assert perform(field, "FOCUS", None) and root.focused is field
    button.enabled = False
    assert not perform(button, "CLICK", None) and button_clicks == [1]
    assert not perform(slider, "EXPAND", None)  # not something a slider does


def test_nodes_carry_what_the_info_says():
    builder = NodeBuilder(accesskit)
    node = builder.node(Info(role="SLIDER", name="Volume", numeric=(3.0, 0.0, 10.0, 1.0),
                             bounds=(1, 2, 30, 40), disabled=True, actions=("FOCUS",)),
                        (7, 8))
    assert node.role == accesskit.Role.SLIDER and node.label == "Volume"
    assert (node.numeric_value, node.min_numeric_value, node.max_numeric_value) == (3, 0, 10)
    assert node.is_disabled and node.children == [7, 8]
    assert node.supports_action(accesskit.Action.FOCUS)
    assert not node.supports_action(accesskit.Action.CLICK)
    label = builder.node(Info(role="LABEL", value="Score 100"), ())
    assert label.value == "Score 100"  # a label's text is its value in AccessKit
    update = builder.update([(1, WINDOW, ())], 1, full=True)
    assert update.tree.root == 1 and update.tree.toolkit_name == "guikit"


def test_a_flood_of_requests_is_bounded_and_the_drops_are_logged_once(caplog):
    adapter = PlatformAdapter(accesskit, limit=64)
    try:
        def flood() -> None:  # AccessKit's thread calls the handler; so does this one
            for target in range(10_000):
                adapter._on_action(target)
        thread = threading.Thread(target=flood)
        thread.start()
        thread.join(timeout=10)
        assert not thread.is_alive()
        with caplog.at_level(logging.WARNING, logger="guikit.accessibility"):
            taken = adapter.take_requests()
            assert adapter.take_requests() == []
        assert taken == list(range(64))
        assert adapter.dropped == 10_000 - 64
        assert [r.getMessage() for r in caplog.records] == [
            "dropped 9936 accessibility action requests: more than 64 were waiting for the "
            "next frame"]
        adapter._on_action(object())  # a handler never raises, whatever it is given
        adapter._on_deactivate()
        assert not adapter.active
    finally:
        adapter.close()
        adapter.close()


def test_a_settings_row_names_its_control_by_its_label():
    root = VBox()
    row = root.pack(HBox())
    row.pack(Label("Fullscreen"))
    box = row.pack(Checkbox("Off", tooltip="Fill the screen"))
    name_row = root.pack(HBox())
    name_row.pack(Label("Your name"))
    field = name_row.pack(TextInput())
    field.text = "Ada"
    alone = root.pack(Checkbox("Subtitles"))
    # A caption names its box (the Label before it names only a control without one).
    assert (describe(box).name, describe(box).description) == ("Off", "Fill the screen")
    assert describe(alone).name == "Subtitles"
    chooser = name_row.pack(Selector(["Low", "High"], tooltip="Shadow detail"))
    assert describe(chooser).description == "Low. Shadow detail"
    text = describe(field)
    assert (text.name, text.value) == ("Your name", "Ada")  # the text is never the name


def test_a_custom_list_row_is_named_by_what_it_shows():
    from guikit import Component

    class Row(Component):
        def __init__(self, texts):
            super().__init__(size=(100, 20))
            self.texts = texts

        @property
        def is_selectable(self):
            return False

        def draw(self, renderer):
            pass

    root = VBox()
    view = root.pack(ListView(range(3), row_height=20, size=(100, 60),
                              make_row=lambda i: Row(("#1", "Ada", "", "900"))))
    root.window_size = (800, 600)
    root.layout()
    assert describe(describe(view).children[0]).name == "#1, Ada, 900"


def test_a_state_exposes_its_roots_and_those_its_helpers_hold():
    from types import SimpleNamespace

    from guikit.accessibility.source import trees_of_state

    screen = VBox()
    screen.window_size = (800, 600)
    hud = SimpleNamespace(root=VBox())
    hud.root.window_size = (800, 600)
    page = VBox()  # a page not shown: never laid out in the window
    closed = Dialog("Quit?", "Sure?")
    closed.window_size = (800, 600)
    state = SimpleNamespace(screen=screen, hud=hud, page=page, dialog=closed, context=None)
    assert trees_of_state(state) == [screen, hud.root]
    state.accessible_trees = lambda: [page]
    assert trees_of_state(state) == [page]


def test_a_text_changed_while_drawing_and_a_tooltip_change_still_reach_the_reader():
    root = VBox()
    score = root.pack(Label("Score 0"))
    slider = root.pack(Slider(0, 1, 0.5, tooltip="Loud"))
    root.window_size = (800, 600)
    root.layout()
    mirror = Mirror()
    mirror.changes(WINDOW, [root], full=True)
    _clean(root)
    score.text = "Score 100"  # a HUD's draw sets the text, then the same draw cleans it
    _clean(root)
    slider.tooltip = "Quiet"  # a tooltip never redraws
    changed = [info for _id, info, _children in mirror.changes(WINDOW, [root])]
    assert any(info.role == "LABEL" and info.value == "Score 100" for info in changed)
    assert any(info.role == "SLIDER" and info.description == "Quiet" for info in changed)
    _clean(root)
    assert mirror.changes(WINDOW, [root]) == []


def test_a_gone_screen_sends_no_orphan_node_even_when_it_changed_last():
    hud = VBox()
    score = hud.pack(Label("Score 0"))
    hud.window_size = (800, 600)
    menu, _buttons = _menu()
    mirror = Mirror()
    mirror.changes(WINDOW, [hud], full=True)
    _clean(hud)
    score.text = "Score 100"  # the HUD's last frame, then its screen is replaced
    changed = mirror.changes(WINDOW, [menu])
    held = {child for _id, _info, children in changed for child in children}
    # Every node sent hangs from a node sent with it (AccessKit panics on an orphan).
    assert {node_id for node_id, _info, _children in changed} - {WINDOW_ID} <= held
    assert all(info.value != "Score 100" for _id, info, _children in changed)
    assert mirror.id_of(score) is None


def test_an_empty_label_has_no_node():
    assert describe(Label("")) is None
    assert describe(Label("Score 0")).value == "Score 0"


def test_a_high_dpi_window_scales_its_bounds_down_to_screen_units():
    builder = NodeBuilder(accesskit)
    window = builder.node(Info(role="WINDOW", bounds=(0, 0, 2560, 1440),
                               pixel_scale=(2.0, 2.0)), ())
    assert window.transform.coeffs == [0.5, 0.0, 0.0, 0.5, 0.0, 0.0]
    assert builder.node(Info(role="WINDOW"), ()).transform is None


def test_a_row_names_a_control_by_the_label_before_it_and_describes_it_by_those_after():
    from guikit import Grid

    page = VBox()
    row = page.pack(HBox())
    row.pack(Label("Master volume"))
    volume = row.pack(Slider(0, 1, 0.8, tooltip="Every sound"))
    row.pack(Label("80%"))
    binding = page.pack(HBox())
    forward = binding.pack(Button("Move Forward"))
    binding.pack(Label("W"))
    binding.pack(Label("D-pad Up"))
    grid = page.pack(Grid(3))
    grid.pack(Label("Effects"))
    effects = grid.pack(Slider())
    grid.pack(Label("50%"))
    grid.pack(Label("Music"))  # the next row: neither a readout nor a name of Effects
    music = grid.pack(Slider())
    info = describe(volume)
    assert (info.name, info.description) == ("Master volume", "80%. Every sound")
    assert describe(forward).description == "W, D-pad Up"
    assert (describe(effects).name, describe(effects).description) == ("Effects", "50%")
    assert (describe(music).name, describe(music).description) == ("Music", "")
    assert describe(page.pack(Button("Back"))).description == ""  # a column: nothing after
