"""guikit.states.Screen: layout on resize only, its own scaled theme, drawing, the Dialog.

Screens here run on a real StateStack and draw with the software renderer (pixels
read back); events are guikit's own event objects, as the backends make them.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from guikit import Button, Dialog, Label
from guikit.events import Key, KeyPressed, KeyReleased, MouseMoved, Resized
from guikit.render.software import SoftwareRenderer
from guikit.states import DEFAULT_WINDOW_SIZE, Screen, StateStack
from guikit.theme import Theme


class CountingLabel(Label):
    """A Label that counts how often it is drawn (recorded) and measured."""

    def __init__(self, text: str) -> None:
        super().__init__(text)
        self.draws = 0

    def draw(self, renderer):
        self.draws += 1
        super().draw(renderer)


class Menu(Screen):
    """A small screen: a heading, two buttons, a question on the second."""

    design_height = 720

    def build(self) -> None:
        self.sizes_seen: list[tuple[int, int]] = []
        self.answers: list[str] = []
        self.heading = self.root.pack(CountingLabel("Menu"))
        self.play = self.root.pack(Button("Play"))
        self.quit = self.root.pack(Button("Quit", on_click=self.ask))

    def layout_for(self, size):
        self.sizes_seen.append(size)
        self.heading.text_size = self.px(40)
        self.root.spacing = self.px(10)

    def ask(self) -> None:
        self.open_dialog(Dialog("Quit?", "Really?", ("Quit", "Stay"),
                                on_choice=self.answers.append), focus="Stay")


def push(kind=Menu, size=(1280, 720), **context):
    stack = StateStack(SimpleNamespace(window_size=size, **context))
    stack.register("menu", kind)
    stack.push("menu")
    stack.apply_pending_changes()
    return stack, stack.top


def draw(stack, renderer, size):
    renderer.begin_frame(*size)
    stack.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def test_the_layout_runs_once_per_resize_and_never_per_event_or_draw():
    stack, menu = push()
    assert menu.layouts == 1 and menu.sizes_seen == [(1280, 720)]
    renderer = SoftwareRenderer()
    for x in range(30):
        stack.handle_event(MouseMoved(float(x * 7), 300.0))
        tap(stack, Key.DOWN)
        stack.update(1 / 60)
        draw(stack, renderer, (1280, 720))
    assert menu.layouts == 1, "events, updates and draws must not lay the screen out"
    stack.handle_event(Resized(640, 360))
    stack.handle_event(Resized(640, 360))  # the same size again: nothing to do
    assert menu.layouts == 2 and menu.sizes_seen[-1] == (640, 360)
    draw(stack, renderer, (640, 360))
    draw(stack, renderer, (640, 360))
    assert menu.layouts == 2
    # The layout it ran is the one drawn: the column is centred in the new window.
    box = menu.root
    assert box.position == ((640 - box.size[0]) // 2, (360 - box.size[1]) // 2)


def test_a_resized_goes_on_to_the_states_below_and_other_events_do_not():
    seen = []

    class Below(Screen):
        def handle_event(self, event):
            seen.append(type(event).__name__)
            return super().handle_event(event)

    stack = StateStack(SimpleNamespace(window_size=(800, 600)))
    stack.register("below", Below)
    stack.register("menu", Menu)
    stack.push("below")
    stack.push("menu")
    stack.apply_pending_changes()
    tap(stack, Key.DOWN)
    stack.handle_event(Resized(400, 300))
    assert seen == ["Resized"]
    below = stack.states[0]
    assert below.window_size == (400, 300) and below.layouts == 2


def test_a_screen_covered_while_the_window_changed_lays_out_when_back_on_top():
    stack, menu = push(size=(800, 600))

    class Swallows(Screen):
        def handle_event(self, event):
            self.route(event)
            return False  # keeps even the Resized to itself

    stack.register("top", Swallows)
    stack.push("top")
    stack.apply_pending_changes()
    stack.context.window_size = (1024, 768)  # what the Application does on Resized
    stack.handle_event(Resized(1024, 768))
    assert menu.layouts == 1
    stack.pop()
    stack.apply_pending_changes()
    assert menu.layouts == 2 and menu.window_size == (1024, 768)


def test_the_theme_is_the_base_scaled_exactly_to_the_window():
    base = Theme.builtin("light")
    stack = StateStack(SimpleNamespace(window_size=(2560, 1440)))
    stack.register("menu", Menu, theme=base)
    stack.push("menu")
    stack.apply_pending_changes()
    menu = stack.top
    assert menu.scale == 2.0 and menu.base_theme is base
    assert menu.theme is base.scaled(2.0)
    assert menu.theme.text_size == 2 * base.text_size
    assert menu.heading.text_size == 80 and menu.root.spacing == 20
    # The tree measures in it: a button is twice its size at 720 pixels high.
    at_720 = Button("Play").measure(base)
    assert menu.play.size == pytest.approx((2 * at_720[0], 2 * at_720[1]), abs=2)
    stack.handle_event(Resized(640, 100))  # tiny: the theme stops shrinking at min_scale
    assert menu.scale == Menu.min_scale
    stack.handle_event(Resized(1000, 725))  # 725 / 720 is rounded to a 1/40 step
    assert menu.scale == 1.0 and menu.theme is base
    stack.handle_event(Resized(1000, 731))
    assert menu.scale == 1.025


def test_without_a_design_height_the_theme_is_the_base_at_any_size():
    class Plain(Screen):
        pass

    _stack, screen = push(Plain, size=(3000, 2000))
    assert screen.scale == 1.0 and screen.theme is Theme.default()
    assert screen.px(10) == 10


def test_a_screen_is_drawn_in_its_theme_and_gives_the_renderer_its_own_back():
    light = Theme.builtin("light")
    stack, menu = push(size=(1440, 1440))  # scale 2 of whatever it is drawn with
    renderer = SoftwareRenderer(light)
    pixels = draw(stack, renderer, (1440, 1440))
    assert renderer.theme is light, "the renderer keeps its own theme"
    assert menu.base_theme is light and menu.theme is light.scaled(2.0)
    assert menu.layouts == 2, "a new drawing theme lays the screen out once"
    # An opaque screen fills the window with its theme's background colour.
    expected = [round(c * 255) for c in light.background[:3]]
    assert list(pixels[3, 3, :3]) == pytest.approx(expected, abs=1)
    # Drawn again, the tree's recordings are replayed: the label is not drawn again.
    drawn = menu.heading.draws
    draw(stack, renderer, (1440, 1440))
    draw(stack, renderer, (1440, 1440))
    assert menu.heading.draws == drawn and menu.layouts == 2


def test_a_new_theme_on_the_renderer_is_followed_once():
    stack, menu = push()
    renderer = SoftwareRenderer()
    draw(stack, renderer, (1280, 720))
    assert menu.layouts == 1  # drawn in the theme it was built with
    renderer.theme = Theme.builtin("light")  # a theme file changed, say
    draw(stack, renderer, (1280, 720))
    draw(stack, renderer, (1280, 720))
    assert menu.layouts == 2 and menu.base_theme is renderer.theme


def test_the_dialog_is_opened_tracked_and_answered():
    stack, menu = push()
    assert menu.dialog is None and not menu.dialog_open
    menu.quit.grab_focus()
    tap(stack, Key.RETURN)
    assert menu.dialog_open and menu.dialog.title == "Quit?"
    assert menu.dialog.buttons[1].is_selected, "the focus starts on the harmless answer"
    with pytest.raises(ValueError, match="still open"):
        menu.open_dialog(Dialog("Again?", "", ("OK",)))
    tap(stack, Key.DOWN)  # modal: the menu's buttons below do not move
    assert menu.quit.is_selected
    tap(stack, Key.RETURN)
    assert menu.answers == ["Stay"] and not menu.dialog_open
    menu.ask()
    menu.close_dialog()
    assert not menu.dialog_open and menu.answers == ["Stay"]
    with pytest.raises(ValueError, match="not one of the buttons"):
        menu.open_dialog(Dialog("Q", "", ("Yes", "No")), focus="Maybe")
    assert not menu.dialog_open


def test_the_dialog_is_drawn_over_the_tree_in_the_screens_theme():
    stack, menu = push(size=(1440, 1440))
    menu.ask()
    renderer = SoftwareRenderer()
    pixels = draw(stack, renderer, (1440, 1440))
    dialog = menu.dialog
    assert dialog.layout_theme is menu.theme
    (x, y), (_w, h) = dialog.position, dialog.size
    inside = pixels[int(y + h / 2), int(x + 4)]
    outside = pixels[5, 5]
    assert tuple(inside) != tuple(outside), "the dialog's panel is drawn"


def test_the_window_is_the_contexts_else_the_applications_default():
    stack = StateStack(SimpleNamespace())
    stack.register("menu", Menu)
    stack.push("menu")
    stack.apply_pending_changes()
    assert stack.top.window_size == DEFAULT_WINDOW_SIZE


def test_a_popped_screen_is_freed_at_once():
    import gc
    import weakref

    gc.disable()
    try:
        stack, menu = push()
        menu.ask()
        ref = weakref.ref(menu)
        del menu
        stack.pop()
        stack.apply_pending_changes()
        assert ref() is None
    finally:
        gc.enable()


def test_the_renderer_keeps_a_cache_key_per_theme():
    dark, light = Theme.default(), Theme.builtin("light")
    renderer = SoftwareRenderer(dark)
    first = renderer.cache_key
    renderer.theme = light
    assert renderer.cache_key is not first
    renderer.theme = dark
    assert renderer.cache_key is first, "what was recorded in a theme stays good in it"
    renderer.invalidate_caches()
    assert renderer.cache_key is not first
    renderer.theme = light
    second = renderer.cache_key
    renderer.theme = dark
    renderer.invalidate_caches()
    renderer.theme = light
    assert renderer.cache_key is not second, "invalidating reaches every theme's drawings"


def test_the_worked_example_in_docs_states_md_runs():
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "docs" / "states.md").read_text("utf-8")
    start = text.index("## A screen")
    (example,) = re.findall(r"```python\n(.*?)```", text[start:text.index("\n## ", start + 1)],
                            re.S)
    names: dict[str, object] = {}
    exec(compile(example, "docs/states.md", "exec"), names)
    stack = StateStack(SimpleNamespace(window_size=(1280, 1440)))
    stack.register("pause", names["PauseScreen"])
    stack.register("menu", Menu)
    stack.push("pause")
    stack.apply_pending_changes()
    pause = stack.top
    assert pause.title.text_size == 128 and pause.scale == 2.0
    pause.leave.grab_focus()
    tap(stack, Key.RETURN)
    assert pause.dialog_open and pause.dialog.buttons[1].is_selected
    tap(stack, Key.LEFT)
    tap(stack, Key.RETURN)
    assert [type(state).__name__ for state in stack.states] == ["Menu"]
    pixels = draw(stack, SoftwareRenderer(), (1280, 1440))
    assert pixels.shape == (1440, 1280, 4)
