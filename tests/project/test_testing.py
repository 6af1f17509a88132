"""guikit.testing, used the way an app's own tests use it.

A small "game" is built here the way an app builds one -- a main menu
Container, a StateStack with a title screen, a game state that moves a player
while a key is held, a name-entry state -- and the tests drive it with
`guikit.testing` and check what the game did.
"""

from __future__ import annotations

import ctypes
from types import SimpleNamespace

import pytest
import sdl2

from guikit import Button, Container, Label, State, StateStack, testing
from guikit import events as ev
from guikit.testing import Driver

# -- the app under test ------------------------------------------------------------------------


def build_main_menu() -> tuple[Container, list[str]]:
    """A main menu whose buttons record what they were asked to do."""
    chosen: list[str] = []
    menu = Container(position=(100, 50))
    menu.pack(Label("Main menu", position=(0, 0)))
    for row, name in enumerate(("Play", "Settings", "Exit")):
        menu.pack(Button(name, position=(0, 40 + 60 * row), size=(200, 44),
                         on_click=lambda name=name: chosen.append(name)))
    return menu, chosen


class TitleState(State):
    """Any key release goes on to the menu (the book's title screen)."""

    def handle_event(self, event: ev.Event) -> bool:
        if isinstance(event, ev.KeyReleased):
            self.request_stack_pop()
            self.request_stack_push("menu")
        return True


class MenuState(State):
    def __init__(self, stack: StateStack, context: SimpleNamespace) -> None:
        super().__init__(stack, context)
        self.menu, self.chosen = build_main_menu()
        context.menu = self

    def handle_event(self, event: ev.Event) -> bool:
        self.menu.handle_event(event)
        if self.chosen and self.chosen[-1] == "Play":
            self.chosen.clear()
            self.request_stack_pop()
            self.request_stack_push("game")
        return False


class GameState(State):
    """Right held moves the player 120 pixels a second."""

    SPEED = 120.0

    def __init__(self, stack: StateStack, context: SimpleNamespace) -> None:
        super().__init__(stack, context)
        self.player_x = 0.0
        self.moving = False
        context.game = self

    def handle_event(self, event: ev.Event) -> bool:
        if isinstance(event, ev.KeyPressed | ev.KeyReleased) and event.key == ev.Key.RIGHT:
            self.moving = isinstance(event, ev.KeyPressed)
        return True

    def update(self, dt: float) -> bool:
        if self.moving:
            self.player_x += self.SPEED * dt
        return True


class NameEntryState(State):
    def __init__(self, stack: StateStack, context: SimpleNamespace) -> None:
        super().__init__(stack, context)
        self.name = ""
        context.entry = self

    def handle_event(self, event: ev.Event) -> bool:
        if isinstance(event, ev.TextTyped):
            self.name += event.text
        elif isinstance(event, ev.KeyReleased) and event.key == ev.Key.BACKSPACE:
            self.name = self.name[:-1]
        return False


def build_game(first: str = "title") -> tuple[StateStack, SimpleNamespace]:
    context = SimpleNamespace()
    stack = StateStack(context)
    for state_id, factory in (("title", TitleState), ("menu", MenuState), ("game", GameState),
                              ("name", NameEntryState)):
        stack.register(state_id, factory)
    stack.push(first)
    stack.apply_pending_changes()
    return stack, context


class Recorder:
    """A target that keeps what it is handed, to see what the translation made of it."""

    def __init__(self) -> None:
        self.events: list[ev.Event] = []

    def handle_event(self, event: ev.Event) -> bool:
        self.events.append(event)
        return True


# -- a bare Container --------------------------------------------------------------------------


def test_keyboard_down_then_return_activates_the_second_button() -> None:
    menu, chosen = build_main_menu()
    drive = Driver(menu)
    drive.tap("Down")
    drive.tap(ev.Key.RETURN)
    assert chosen == ["Settings"]


def test_up_wraps_to_the_last_button() -> None:
    menu, chosen = build_main_menu()
    drive = Driver(menu)
    drive.tap("up")
    drive.tap("space")
    assert chosen == ["Exit"]


def test_a_press_navigates_and_its_release_does_not() -> None:
    # Navigation moves on the press (issue 10; the book's release timing is
    # NavigationKeys(on_release=True)), so the release of the same key changes nothing.
    menu, _chosen = build_main_menu()
    drive = Driver(menu)
    drive.press("Down")
    assert menu.selected.text == "Settings"
    drive.release("Down")
    assert menu.selected.text == "Settings"


def test_clicking_a_button_runs_it_and_hovering_selects() -> None:
    menu, chosen = build_main_menu()
    drive = Driver(menu)
    drive.move_mouse(150, 50 + 40 + 60 * 2 + 10)  # over Exit
    assert menu.selected.text == "Exit"
    drive.click(150, 50 + 40 + 60 + 20)  # on Settings
    assert chosen == ["Settings"]
    drive.click(20, 20)  # outside every button
    assert chosen == ["Settings"]


def test_module_level_conveniences() -> None:
    menu, chosen = build_main_menu()
    testing.tap(menu, "Down")
    testing.tap(menu, "Down")
    testing.press(menu, "Return")
    testing.release(menu, "Return")
    assert chosen == ["Exit"]
    testing.click(menu, 150, 50 + 40 + 20)
    assert chosen == ["Exit", "Play"]


def test_keys_by_code_name_and_bad_names() -> None:
    menu, chosen = build_main_menu()
    drive = Driver(menu)
    drive.tap(int(ev.Key.S))  # an SDL keycode
    drive.tap("Enter")
    assert chosen == ["Settings"]
    with pytest.raises(ValueError, match="Jump"):
        drive.tap("Jump")
    with pytest.raises(ValueError, match="12345"):
        drive.tap(12345)


def test_a_target_without_handle_event_is_refused_clearly() -> None:
    with pytest.raises(TypeError, match="handle_event"):
        Driver(object())
    with pytest.raises(ValueError, match="negative"):
        Driver(Recorder()).step(-1)


# -- a StateStack ------------------------------------------------------------------------------


def test_title_then_menu_then_play_reaches_the_game() -> None:
    stack, _context = build_game()
    drive = Driver(stack)
    drive.tap("A")  # any key
    assert isinstance(stack.top, MenuState)
    drive.tap("Return")  # Play is selected first
    assert isinstance(stack.top, GameState)


def test_holding_right_moves_the_player_for_exactly_the_held_frames() -> None:
    stack, context = build_game("game")
    drive = Driver(stack)
    drive.hold("Right", frames=30)
    assert context.game.player_x == pytest.approx(GameState.SPEED * 30 / 60)
    drive.step(30)  # released: no more movement
    assert context.game.player_x == pytest.approx(GameState.SPEED * 30 / 60)
    assert drive.frames == 60


def test_typing_a_name() -> None:
    stack, context = build_game("name")
    drive = Driver(stack)
    drive.type_text("Ad\u00e4m")
    drive.tap("Backspace")
    drive.type_text("m!")
    assert context.entry.name == "Ad\u00e4m!"


# -- through SDL's real queue (pysdl2 in this process) -----------------------------------------


def test_through_sdl_the_events_are_sdls_translation() -> None:
    recorder = Recorder()
    with Driver(recorder, through_sdl=True) as drive:
        # SDL's queue is the process's: an earlier test's virtual controller may have
        # left its removal there.
        sdl2.SDL_PumpEvents()
        sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
        drive.tap("Down")
        drive.type_text("h\u00e9")
        drive.click(10, 20, button=ev.MouseButton.RIGHT)
        drive.scroll(dy=-1)
        drive.resize(800, 600)
        drive.quit()
    # SDL fills in the scancode for the key, which a direct hand-over leaves at 0.
    assert recorder.events == [
        ev.KeyPressed(ev.Key.DOWN, 0, False, sdl2.SDL_SCANCODE_DOWN),
        ev.KeyReleased(ev.Key.DOWN, 0, sdl2.SDL_SCANCODE_DOWN),
        ev.TextTyped("h"), ev.TextTyped("\u00e9"),
        ev.MouseMoved(10.0, 20.0),
        ev.MouseButtonPressed(10.0, 20.0, 3), ev.MouseButtonReleased(10.0, 20.0, 3),
        ev.MouseWheel(0.0, -1.0),
        ev.Resized(800, 600),
        ev.Quit(),
    ]


def test_direct_hand_over_gives_the_events_as_made() -> None:
    recorder = Recorder()
    Driver(recorder).tap("Down")
    assert recorder.events == [ev.KeyPressed(ev.Key.DOWN), ev.KeyReleased(ev.Key.DOWN)]


def test_through_sdl_drives_the_menu_the_same_way() -> None:
    stack, context = build_game()
    with Driver(stack, through_sdl=True) as drive:
        drive.tap("Space")
        drive.tap("Down")
        drive.tap("Return")
    assert context.menu.chosen == ["Settings"]


class OwnLoopGame:
    """An app with its own pysdl2 loop: it polls SDL itself and counts frames."""

    def __init__(self) -> None:
        self.menu, self.chosen = build_main_menu()
        self.frames = 0

    def frame(self) -> None:
        from guikit.backends.sdl import translate

        event = sdl2.SDL_Event()
        while sdl2.SDL_PollEvent(ctypes.byref(event)):
            translated = translate(event)
            if translated is not None:
                self.menu.handle_event(translated)
        self.frames += 1


def test_own_loop_reads_the_pushed_events_in_its_next_frame() -> None:
    game = OwnLoopGame()
    with Driver(game, through_sdl=True, frame=game.frame) as drive:
        drive.tap("Down")
        assert game.frames == 1 and game.menu.selected.text == "Settings"
        drive.click(150, 50 + 40 + 60 * 2 + 20)
        drive.step(3)
    assert game.chosen == ["Exit"]
    assert game.frames == 5


# -- screenshots of a bare Container (software renderer, no GL needed) ---------------------------


def amber(pixels) -> object:
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > 210) & (g > 130) & (g < 200) & (b < 90)


def test_screenshot_of_a_bare_menu_shows_the_selection_moving(tmp_path) -> None:
    from guikit.imageio import load_image

    menu, _ = build_main_menu()
    drive = Driver(menu, size=(400, 300))
    first = load_image(drive.screenshot(tmp_path / "first.png"))
    drive.tap("Down")
    second = load_image(testing.screenshot(drive, tmp_path / "second.png"))
    assert first.shape == (300, 400, 4) and (first[..., 3] == 255).all()
    play, settings = (slice(95, 125), slice(110, 130)), (slice(155, 185), slice(110, 130))
    assert amber(first[play]).mean() > 0.5 and not amber(first[settings]).any()
    assert amber(second[settings]).mean() > 0.5 and not amber(second[play]).any()


def test_screenshot_of_a_state_stack_draws_its_states(tmp_path) -> None:
    from guikit.imageio import load_image

    stack, _ = build_game("title")
    stack.register("menu", DrawnMenuState)
    drive = Driver(stack, size=(400, 300))
    drive.tap("Return")  # the title goes on to the (drawn) menu
    shot = load_image(drive.screenshot(tmp_path / "stack.png"))
    assert amber(shot[95:125, 110:130]).mean() > 0.5  # Play, selected


# -- an Application (real offscreen GL window) ---------------------------------------------------


class DrawnMenuState(MenuState):
    opaque = True

    def draw(self, renderer) -> None:
        width, height = renderer.size
        renderer.fill_rect((0, 0, width, height), renderer.theme.background)
        self.menu.draw(renderer)


@pytest.fixture
def app(gl_context):
    from guikit import Application

    application = Application("driven", (400, 300), headless=True, vsync=False,
                              fixed_step_per_frame=True)
    context = application.context
    for state_id, factory in (("title", TitleState), ("menu", DrawnMenuState),
                              ("game", GameState)):
        application.stack.register(state_id, factory)
    application.stack.push("title")
    application.stack.apply_pending_changes()
    yield application, context
    application.close()
    gl_context.make_current()


@pytest.mark.parametrize("through_sdl", [False, True])
def test_playing_an_application_from_title_to_settings(app, through_sdl, tmp_path) -> None:
    from guikit.imageio import load_image

    application, context = app
    with Driver(application, through_sdl=through_sdl) as drive:
        drive.tap("Space")
        assert isinstance(application.stack.top, DrawnMenuState)
        drive.move_mouse(150, 50 + 40 + 60 + 20)  # hover Settings
        shot = load_image(drive.screenshot(tmp_path / "menu.png"))
        drive.tap("Return")
        assert context.menu.chosen == ["Settings"]
        assert drive.frames == 3 and application.frames == 3
    assert amber(shot[155:185, 110:130]).mean() > 0.5  # Settings, selected, drawn by GL
    assert not amber(shot[95:125, 110:130]).any()


@pytest.mark.parametrize("through_sdl", [False, True])
def test_holding_a_key_in_an_application_moves_for_the_held_frames(app, through_sdl) -> None:
    application, context = app
    application.stack.clear()
    application.stack.push("game")
    application.stack.apply_pending_changes()
    with Driver(application, through_sdl=through_sdl) as drive:
        drive.hold("Right", 30)
        drive.step(10)
    assert context.game.player_x == pytest.approx(GameState.SPEED * 30 / 60)


def test_an_application_that_quit_says_so(app) -> None:
    application, _ = app
    drive = Driver(application)
    drive.quit()
    assert not drive.is_running
    with pytest.raises(RuntimeError, match="closed"):
        drive.tap("Down")


def test_settle_runs_frames_until_a_state_transition_ends():
    from guikit.states import State, StateStack

    class Screen(State):
        opaque = True

    stack = StateStack()
    stack.register("a", Screen)
    stack.register("b", Screen)
    stack.push("a")
    stack.apply_pending_changes()
    drive = Driver(stack)
    assert drive.settle() == 0
    stack.push("b", transition="fade", duration=0.25)
    stack.apply_pending_changes()
    assert drive.settle() == 15 and stack.transition is None
    stack.push("a", transition="fade", duration=100.0)
    stack.apply_pending_changes()
    with pytest.raises(RuntimeError, match="still runs after 10 frames"):
        drive.settle(max_frames=10)
