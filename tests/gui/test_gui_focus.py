"""Focus across nested containers: directional and Tab navigation, hover, routing, capture."""

from __future__ import annotations

import threading

import pytest

from guikit import Button, Container, Grid, HBox, Label, NavigationKeys, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    TextTyped,
)


def press(root: Container, key: Key, mods: int = 0) -> bool:
    return root.handle_event(KeyPressed(key, mods))


def tap(root: Container, key: Key, mods: int = 0) -> tuple[bool, bool]:
    return (root.handle_event(KeyPressed(key, mods)),
            root.handle_event(KeyReleased(key, mods)))


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    w, h = widget.size
    return x + w / 2, y + h / 2


def grid_of(rows: int, columns: int) -> tuple[Grid, list[list[Button]]]:
    grid = Grid(columns, spacing=6, padding=4)
    cells = [[grid.pack(Button(f"{r}{c}", size=(60, 30))) for c in range(columns)]
             for r in range(rows)]
    grid.layout()
    return grid, cells


# -- directional moves ------------------------------------------------------------------------


def test_arrows_move_through_a_grid_by_geometry_and_wrap() -> None:
    grid, cells = grid_of(3, 3)
    assert grid.focused is cells[0][0]
    press(grid, Key.RIGHT)
    assert grid.focused is cells[0][1]
    press(grid, Key.DOWN)
    assert grid.focused is cells[1][1]
    press(grid, Key.S)  # S means down too
    assert grid.focused is cells[2][1]
    press(grid, Key.DOWN)  # wraps to the top of the same column
    assert grid.focused is cells[0][1]
    press(grid, Key.LEFT)
    press(grid, Key.LEFT)  # wraps to the end of the same row
    assert grid.focused is cells[0][2]
    press(grid, Key.UP)
    assert grid.focused is cells[2][2]
    selected = [b for row in cells for b in row if b.is_selected]
    assert selected == [cells[2][2]]


def test_gamepad_dpad_moves_and_a_activates_on_its_release() -> None:
    clicks: list[str] = []
    grid = Grid(2, spacing=4)
    buttons = [grid.pack(Button(n, size=(50, 20), on_click=lambda n=n: clicks.append(n)))
               for n in "abcd"]
    assert grid.handle_event(ControllerButtonPressed(ControllerButton.DPAD_RIGHT)) is True
    assert grid.handle_event(ControllerButtonPressed(ControllerButton.DPAD_DOWN, repeat=True))
    assert grid.focused is buttons[3]
    assert grid.handle_event(ControllerButtonPressed(ControllerButton.A)) is True
    assert grid.handle_event(ControllerButtonPressed(ControllerButton.A, repeat=True)) is True
    assert clicks == [], "a press waits for its release"
    assert grid.handle_event(ControllerButtonReleased(ControllerButton.A)) is True
    assert clicks == ["d"], "one activation per tap, repeats ignored"
    # The controller's DPAD_LEFT (13) is not Key.RETURN (13): kinds never mix.
    grid.handle_event(ControllerButtonPressed(ControllerButton.DPAD_LEFT))
    grid.handle_event(ControllerButtonReleased(ControllerButton.DPAD_LEFT))
    assert clicks == ["d"] and grid.focused is buttons[2]


def test_navigation_reaches_every_button_of_nested_vbox_hbox_grid() -> None:
    # A column of two buttons, beside a grid, under a row: all reachable by arrows.
    root = VBox(spacing=10)
    top = root.pack(HBox(spacing=10))
    left = top.pack(VBox(spacing=8))
    play = left.pack(Button("Play", size=(100, 30)))
    quit_ = left.pack(Button("Quit", size=(100, 30)))
    grid = top.pack(Grid(2, spacing=8))
    g = [grid.pack(Button(f"g{i}", size=(40, 30))) for i in range(4)]
    bottom = root.pack(Button("Back", size=(300, 30)))
    root.layout()
    assert root.focused is play
    press(root, Key.RIGHT)
    assert root.focused is g[0] and top.selected is grid and root.selected is top
    assert not play.is_selected and left.selected is None
    press(root, Key.DOWN)
    assert root.focused is g[2]
    press(root, Key.DOWN)  # out of the grid, out of the row, to the wide button below
    assert root.focused is bottom and root.selected is bottom and top.selected is None
    press(root, Key.UP)  # everything above overlaps: the nearest centre wins
    assert root.focused is g[2]
    press(root, Key.LEFT)  # out of the grid into the column beside it, same row
    assert root.focused is quit_ and top.selected is left
    press(root, Key.LEFT)  # nothing further left: wraps to the far end of the row
    assert root.focused is g[3]
    press(root, Key.RIGHT)
    press(root, Key.UP)
    assert root.focused is play
    visited = {b for b in [play, quit_, *g, bottom] if b.is_selected}
    assert visited == {play}, "exactly one widget is selected in the whole tree"


def test_plain_containers_step_in_pack_order_into_and_out_of_nested_ones() -> None:
    root = Container()
    a = root.pack(Button("A"))
    inner = root.pack(Container())
    b = inner.pack(Button("B"))
    inner.pack(Label("between"))
    c = inner.pack(Button("C"))
    d = root.pack(Button("D"))
    order = []
    for _ in range(5):
        order.append(root.focused)
        tap(root, Key.DOWN)
    assert order == [a, b, c, d, a] and root.focused is b
    tap(root, Key.UP)
    assert root.focused is a
    tap(root, Key.UP)
    assert root.focused is d
    tap(root, Key.UP)
    assert root.focused is c and inner.selected is c and root.selected is inner


def test_tab_walks_depth_first_in_pack_order_and_wraps() -> None:
    root = HBox(spacing=5)
    first = root.pack(VBox())
    a = first.pack(Button("a"))
    b = first.pack(Button("b"))
    second = root.pack(Grid(2))
    c = second.pack(Button("c"))
    disabled = second.pack(Button("x"))
    disabled.enabled = False
    d = second.pack(Button("d"))
    seen = []
    for _ in range(5):
        seen.append(root.focused)
        assert tap(root, Key.TAB) == (True, True)
    assert seen == [a, b, c, d, a] and root.focused is b
    tap(root, Key.TAB, KeyMod.LSHIFT)
    assert root.focused is a
    tap(root, Key.TAB, KeyMod.LSHIFT)
    assert root.focused is d


def test_explicit_neighbours_win_and_a_cycle_of_unfocusable_ones_cannot_hang() -> None:
    box = VBox()
    a, b, c = (box.pack(Button(n)) for n in "abc")
    a.focus_neighbors = {"down": c}
    press(box, Key.DOWN)
    assert box.focused is c
    # b and c point at each other, both disabled: the move falls back to geometry.
    c.focus_neighbors = {"up": b}
    b.focus_neighbors = {"up": c}
    a.focus_neighbors = {"up": b}
    b.enabled = False
    c.enabled = False
    assert box.focused is a
    done = threading.Event()

    def move() -> None:
        press(box, Key.UP)
        done.set()

    worker = threading.Thread(target=move, daemon=True)
    worker.start()
    worker.join(5)
    assert done.is_set(), "navigation hung on a neighbour cycle"
    assert box.focused is a
    with pytest.raises(ValueError, match="sideways"):
        a.focus_neighbors = {"sideways": b}
    with pytest.raises(TypeError):
        a.focus_neighbors = {"down": "b"}


def test_explicit_neighbours_are_weak() -> None:
    box = VBox()
    a = box.pack(Button("a"))
    other = Button("gone")
    a.focus_neighbors = {"down": other}
    del other
    assert a.focus_neighbors == {}


# -- hover and focus --------------------------------------------------------------------------


def menu_column() -> tuple[VBox, list[Button]]:
    box = VBox(spacing=10, position=(50, 50))
    buttons = [box.pack(Button(n, size=(120, 30))) for n in ("Play", "Options", "Quit")]
    box.layout()
    return box, buttons


def test_a_resting_pointer_does_not_steal_the_keyboard_selection() -> None:
    box, (play, options, quit_) = menu_column()
    assert box.handle_event(MouseMoved(*centre(options)))
    assert box.focused is options and options.hovered
    tap(box, Key.DOWN)
    assert box.focused is quit_
    assert not options.hovered, "keyboard navigation clears the hover highlight"
    # The window system repeats the pointer's position (focus-in, a new screen): no motion.
    resting = centre(options)
    box.handle_event(MouseMoved(*resting))
    assert box.focused is quit_
    # Layout slides another button under the resting pointer: still no change.
    box.spacing = 40
    box.layout()
    assert box.hit(*resting) is not options
    box.handle_event(MouseMoved(*resting))
    assert box.focused is quit_
    # A real motion takes it.
    x, y = centre(play)
    box.handle_event(MouseMoved(x, y))
    assert box.focused is play


def test_with_hover_focus_off_hover_only_highlights_and_a_click_focuses() -> None:
    clicks: list[str] = []
    box = VBox(keys=NavigationKeys(hover_focus=False), spacing=4)
    play = box.pack(Button("Play", size=(100, 30), on_click=lambda: clicks.append("p")))
    quit_ = box.pack(Button("Quit", size=(100, 30), on_click=lambda: clicks.append("q")))
    box.layout()
    assert box.handle_event(MouseMoved(*centre(quit_))) is True
    assert quit_.hovered and box.focused is play and play.is_selected
    assert box.hovered_widget is quit_
    tap(box, Key.RETURN)
    assert clicks == ["p"], "the keyboard still activates its own selection"
    box.handle_event(MouseButtonPressed(*centre(quit_)))
    assert box.focused is quit_
    box.handle_event(MouseButtonReleased(*centre(quit_)))
    assert clicks == ["p", "q"]


# -- routing ----------------------------------------------------------------------------------


class Recorder(Button):
    """A button that keeps the events offered to it, consuming the ones it is told to."""

    def __init__(self, text: str, takes: tuple[type, ...] = ()) -> None:
        super().__init__(text, size=(80, 30))
        self.takes = takes
        self.seen: list[object] = []

    def handle_event(self, event) -> bool:
        self.seen.append(event)
        if isinstance(event, self.takes):
            return True
        return super().handle_event(event)


class Scroller(VBox):
    """A box that scrolls: it takes the wheel events its children leave."""

    def __init__(self) -> None:
        super().__init__()
        self.scrolled = 0.0

    def on_event(self, event) -> bool:
        if isinstance(event, MouseWheel):
            self.scrolled += event.dy
            return True
        return super().on_event(event)


def test_events_go_to_the_focused_widget_first_and_bubble_up() -> None:
    root = VBox()
    scroller = root.pack(Scroller())
    slider = scroller.pack(Recorder("slider", takes=(KeyPressed, TextTyped)))
    plain = scroller.pack(Recorder("plain"))
    root.layout()
    # The focused widget takes Left itself: no navigation happens.
    assert press(root, Key.LEFT) is True
    assert slider.seen[-1] == KeyPressed(Key.LEFT)
    assert root.handle_event(TextTyped("é")) is True and slider.seen[-1] == TextTyped("é")
    plain.grab_focus()
    # Down is offered to the focused widget, which leaves it, so its box moves the focus.
    assert press(root, Key.UP) is True
    assert plain.seen[-1] == KeyPressed(Key.UP) and root.focused is slider
    # The wheel goes to the widget under the pointer, then to the box that scrolls.
    root.handle_event(MouseMoved(*centre(plain)))
    assert root.handle_event(MouseWheel(0, -2)) is True
    assert plain.seen[-1] == MouseWheel(0, -2) and scroller.scrolled == -2
    assert root.handle_event(TextTyped("x")) is False, "nobody takes text: not consumed"


def test_the_pressed_widget_captures_the_pointer_until_release() -> None:
    box, (play, options, _) = menu_column()
    clicks: list[str] = []
    play.on_click = lambda: clicks.append("play")
    dragged: list[object] = []

    class Drag(Button):
        def handle_event(self, event) -> bool:
            if isinstance(event, MouseMoved):
                dragged.append((event.x, event.y))
            return super().handle_event(event)

    drag = box.pack(Drag("drag", size=(120, 30)))
    box.layout()
    box.handle_event(MouseButtonPressed(*centre(drag)))
    assert box.pointer_capture is drag
    # Dragged off the widget, over Options and far outside: the drag still gets it all.
    assert box.handle_event(MouseMoved(*centre(options))) is True
    assert box.handle_event(MouseMoved(900, 900)) is True
    assert dragged[-2:] == [centre(options), (900, 900)]
    assert box.focused is drag, "hovering during a capture does not move the focus"
    assert box.handle_event(MouseButtonReleased(900, 900)) is True
    assert box.pointer_capture is None
    # Pressed on Play, released on Options: no click on either.
    box.handle_event(MouseButtonPressed(*centre(play)))
    box.handle_event(MouseButtonReleased(*centre(options)))
    assert clicks == []
    box.handle_event(MouseButtonPressed(*centre(play)))
    box.handle_event(MouseButtonReleased(*centre(play)))
    assert clicks == ["play"]


def test_explicit_capture_and_release() -> None:
    box, (play, options, _) = menu_column()
    recorder = box.pack(Recorder("r"))
    box.layout()
    recorder.capture_pointer()
    box.handle_event(MouseMoved(*centre(options)))
    assert recorder.seen[-1] == MouseMoved(*centre(options))
    box.release_pointer()
    box.handle_event(MouseMoved(*centre(play)))
    assert box.focused is play


def test_press_and_release_of_a_key_the_gui_acted_on_are_both_consumed() -> None:
    box, (_, options, _) = menu_column()
    assert tap(box, Key.DOWN) == (True, True)
    assert tap(box, Key.SPACE) == (True, True)
    # A key the GUI does nothing with is left to the game, both halves.
    assert tap(box, Key.F5) == (False, False)
    # A release whose press came before this screen: neither acted on nor consumed.
    clicks: list[str] = []
    options.on_click = lambda: clicks.append("options")
    assert box.handle_event(KeyReleased(Key.RETURN)) is False
    assert clicks == []
    assert box.focused is options


def test_the_books_release_timing_consumes_both_halves_too() -> None:
    box = VBox(keys=NavigationKeys(on_release=True))
    a, b = box.pack(Button("a")), box.pack(Button("b"))
    assert press(box, Key.DOWN) is True and box.focused is a
    assert box.handle_event(KeyReleased(Key.DOWN)) is True and box.focused is b
    assert box.handle_event(KeyReleased(Key.UP)) is True and box.focused is a


def test_focused_is_the_deepest_selected_widget_or_none() -> None:
    root = Container()
    assert root.focused is None
    inner = root.pack(VBox())
    assert root.focused is None
    button = inner.pack(Button("x"))
    assert root.focused is button and root.selected is inner
    button.visible = False
    assert root.focused is None and root.selected is None
    button.visible = True
    assert root.focused is button


def test_home_and_end_jump_to_the_first_and_last_widget() -> None:
    root = VBox()
    first = root.pack(Button("first"))
    row = root.pack(HBox())
    row.pack(Button("middle"))
    last = row.pack(Button("last"))
    assert tap(root, Key.END) == (True, True)
    assert root.focused is last
    tap(root, Key.HOME)
    assert root.focused is first


def test_the_roots_action_map_rebinds_navigation_for_the_whole_tree() -> None:
    from guikit.actions import DEFAULT_KEYS, UIAction, UIActions

    keys = dict(DEFAULT_KEYS)
    keys[UIAction.DOWN] = (Key.J,)
    root = VBox(actions=UIActions(keys=keys))
    inner = root.pack(VBox())
    a, b = inner.pack(Button("a")), inner.pack(Button("b"))
    assert a.actions is root.actions
    assert tap(root, Key.DOWN) == (False, False), "Down is no longer a UI key here"
    assert root.focused is a
    assert tap(root, Key.J) == (True, True)
    assert root.focused is b


def test_an_active_widget_that_lets_go_passes_the_event_on() -> None:
    class Field(Button):
        """Edits while active; a click elsewhere ends the edit and goes to its target."""

        def handle_event(self, event) -> bool:
            if self.is_active and isinstance(event, MouseButtonPressed) \
                    and not self.contains_point(event.x, event.y):
                self.deactivate()
                return False
            if self.is_active and isinstance(event, KeyPressed):
                return True  # typing
            return super().handle_event(event)

    box, (_, options, _) = menu_column()
    field = box.pack(Field("field", toggle=True, size=(120, 30)))
    box.layout()
    field.grab_focus()
    tap(box, Key.RETURN)
    assert field.is_active
    assert tap(box, Key.DOWN) == (True, True) and box.focused is field, "typing, not moving"
    assert box.handle_event(MouseButtonPressed(*centre(options))) is True
    assert not field.is_active and box.focused is options, "the click went on to Options"


# -- the one-walk directional choice -------------------------------------------------------


def _reference_move(container: Container, current, direction: str, wrap: bool):
    """The choice as focus.py made it before the one walk: the candidate list, then
    spatial_target and wrap_target over it (both kept public and unchanged)."""
    from guikit.gui import focus

    candidates = container.focus_candidates()
    if not candidates:
        return None, False, None
    found = any(widget is current for widget, _ in candidates)
    if current is None or not found:
        return candidates[0][0], found, None
    x, y = current.absolute_position
    rect = (x, y, *current.size)
    target = focus.spatial_target(candidates, current, rect, direction)
    if target is None and wrap:
        target = focus.wrap_target(candidates, current, rect, direction)
    return candidates[0][0], found, target


def _random_tree(rng, depth: int = 0) -> Container:
    """Hand-placed and laid-out containers, overlapping buttons on a coarse lattice (ties),
    labels, hidden and disabled widgets and containers."""
    kind = rng.choice(("plain", "vbox", "hbox", "grid")) if depth else "plain"
    box = {"plain": Container, "vbox": lambda: VBox(spacing=rng.choice((0, 4))),
           "hbox": lambda: HBox(spacing=rng.choice((0, 4))),
           "grid": lambda: Grid(rng.choice((2, 3)), spacing=2)}[kind]()
    if kind == "plain":
        box.position = (rng.choice((0, 10, 15.5)), rng.choice((0, 20)))
    for _ in range(rng.randint(2, 7)):
        roll = rng.random()
        if roll < 0.2 and depth < 3:
            child = _random_tree(rng, depth + 1)
        elif roll < 0.3:
            child = Label("l")
        else:
            child = Button("b", size=(rng.choice((10, 20, 30, 12.5)), rng.choice((10, 20))))
            if kind == "plain":
                child.position = (rng.randrange(0, 100, 10), rng.randrange(0, 100, 10))
        if rng.random() < 0.1:
            child.visible = False
        elif rng.random() < 0.1:
            child.enabled = False
        box.pack(child)
    return box


def test_the_one_walk_makes_the_candidate_lists_choice_on_nested_and_grid_layouts() -> None:
    import random

    rng = random.Random(21)
    checked = 0
    for _ in range(20):
        top = _random_tree(rng)
        top.layout()
        containers, stack = [], [top]
        while stack:
            node = stack.pop()
            if node.is_container:
                containers.append(node)
                stack.extend(node.children)
        leaves = [widget for widget, _ in top.focus_candidates()]
        outsider = Button("elsewhere", size=(10, 10))
        for box in containers:
            for current in (*leaves, None, outsider):
                for direction in ("up", "down", "left", "right"):
                    for wrap in (False, True):
                        assert box.directional_target(current, direction, wrap=wrap) \
                            == _reference_move(box, current, direction, wrap)
                        checked += 1
    assert checked > 2000, checked
