"""The popup layer itself: passive popups (tooltips) are only drawn, non-modal ones pass on
what they leave, dismissable ones close on an outside press, popups nest (a dropdown in a
dialog), and the layer draws above the tree at window coordinates (real GL)."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Container, Dialog, Dropdown, Label, VBox
from guikit.events import (
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    Resized,
)
from guikit.gui.popup import PopupLayer


def menu() -> tuple[Container, list[str]]:
    clicked: list[str] = []
    root = Container()
    for row, name in enumerate(("Play", "Quit")):
        root.pack(Button(name, position=(10, 10 + 50 * row), size=(120, 40),
                         on_click=lambda name=name: clicked.append(name)))
    root.handle_event(Resized(400, 300))
    return root, clicked


def bubble(text: str, position=(200, 20)) -> Container:
    content = Container(position=position, size=(150, 30))
    content.pack(Label(text))
    return content


def test_a_passive_popup_is_only_drawn_events_go_to_the_tree():
    root, clicked = menu()
    tip = root.popups.open(bubble("Starts a new game", (15, 15)), modal=False, passive=True)
    assert root.popups.top is None and not root.popups.has_modal
    assert root.handle_event(MouseButtonPressed(30, 30)) is True  # under the bubble: Play
    root.handle_event(MouseButtonReleased(30, 30))
    assert clicked == ["Play"]
    root.handle_event(KeyPressed(Key.DOWN))
    assert root.focused is root.children[1]
    assert tip.is_open
    tip.close()
    assert not tip.is_open and root.popups.popups == []


def test_a_non_modal_popup_takes_the_pointer_over_it_and_passes_on_the_rest():
    root, clicked = menu()
    pressed: list[str] = []
    content = Container(position=(200, 20), size=(120, 40))
    content.pack(Button("Pop", size=(120, 40), on_click=lambda: pressed.append("Pop")))
    root.popups.open(content, modal=False)
    assert root.handle_event(MouseButtonPressed(210, 30)) is True
    root.handle_event(MouseButtonReleased(210, 30))
    assert pressed == ["Pop"] and clicked == []
    root.handle_event(MouseButtonPressed(20, 20))  # outside it: the tree's Play
    root.handle_event(MouseButtonReleased(20, 20))
    assert clicked == ["Play"]
    # Keys go to the popup first (it activates its button); one it leaves goes on.
    root.handle_event(KeyPressed(Key.RETURN))
    root.handle_event(KeyReleased(Key.RETURN))
    assert pressed == ["Pop", "Pop"] and clicked == ["Play"]
    assert root.handle_event(KeyPressed(Key.J)) is False


def test_close_on_outside_reports_a_dismissal_and_consumes_the_press():
    root, clicked = menu()
    closes: list[bool] = []
    popup = root.popups.open(bubble("menu"), modal=False, close_on_outside=True,
                             on_close=closes.append)
    assert root.handle_event(MouseButtonPressed(20, 20)) is True
    assert not popup.is_open and closes == [True]
    root.handle_event(MouseButtonReleased(20, 20))
    assert clicked == []  # the press that dismissed it did not click Play
    other = root.popups.open(bubble("again"), on_close=closes.append)
    root.popups.close(other)
    assert closes == [True, False]


def test_open_checks_its_content():
    root, _clicked = menu()
    with pytest.raises(TypeError, match="Container"):
        root.popups.open(Label("x"))
    holder = Container()
    packed = holder.pack(Container())
    with pytest.raises(ValueError, match="root of its own"):
        root.popups.open(packed)
    content = bubble("x")
    root.popups.open(content)
    with pytest.raises(ValueError, match="open already"):
        root.popups.open(content)
    assert isinstance(root.popups, PopupLayer) and root.children[0].parent.popups is root.popups


def test_a_dropdown_inside_a_dialog_opens_above_it():
    root, clicked = menu()
    dialog = Dialog("Quality", "Pick one.", ("OK", "Cancel"))
    quality = Dropdown(["Low", "High"])
    dialog.pack(quality)
    dialog.open(over=root)
    quality.grab_focus()
    root.handle_event(KeyPressed(Key.RETURN))
    root.handle_event(KeyReleased(Key.RETURN))
    assert quality.is_open and dialog.is_open
    assert dialog.popups.has_modal  # the dialog's own layer holds the list
    for key in (Key.DOWN, Key.RETURN):
        root.handle_event(KeyPressed(key))
        root.handle_event(KeyReleased(key))
    assert quality.value == "High" and not quality.is_open and dialog.is_open
    root.handle_event(KeyPressed(Key.ESCAPE))
    root.handle_event(KeyReleased(Key.ESCAPE))
    assert not dialog.is_open and dialog.choice == "Cancel" and clicked == []


def test_popups_draw_above_the_tree_at_window_coordinates(gl_context):
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    root = VBox(position=(40, 40), size=(100, 100))
    root.pack(Button("Under", size=(100, 100)))
    veil = Container(position=(60, 60), size=(80, 80))

    class Red(Button):
        def draw(self, renderer) -> None:
            renderer.fill_rect((*self.position, *self.size), (1.0, 0.0, 0.0, 1.0))

    veil.pack(Red("", size=(80, 80)))
    root.popups.open(veil, modal=False)
    with Texture2D(200, 200, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        target.clear((0, 0, 0, 1))
        renderer.begin_frame(200, 200)
        root.draw(renderer)
        renderer.end_frame()
        pixels = target.read()
    assert tuple(pixels[100, 100, :3]) == (255, 0, 0)  # over the button: the popup
    assert tuple(pixels[135, 135, :3]) == (255, 0, 0)  # past the root's rectangle too
    assert tuple(pixels[50, 50, :3]) != (255, 0, 0)  # the button, outside the popup
    assert np.all(pixels[150:, 150:, :3] == 0)  # nothing past the popup



def test_tooltips_under_a_modal_popup_follow_the_popup():
    from guikit import TooltipLayer

    root, _clicked = menu()
    play = root.children[0]
    play.tooltip = "Starts a new game"
    tips = TooltipLayer(root, delay=0.5)
    tips.handle_event(MouseMoved(20, 20))
    tips.update(1.0)
    assert tips.text == "Starts a new game"
    dialog = Dialog("Quit?", "Sure?", ("Quit", "Stay"))
    dialog.buttons[1].tooltip = "Back to the menu"
    dialog.open(over=root)
    tips.handle_event(MouseMoved(21, 21))  # over Play, now under the dialog's veil
    tips.update(1.0)
    assert tips.text is None
    stay = dialog.buttons[1]
    x, y = stay.absolute_position
    tips.handle_event(MouseMoved(x + 5, y + 5))
    tips.update(1.0)
    assert tips.text == "Back to the menu"


def test_a_popup_opened_without_a_theme_follows_the_trees_theme():
    """A question open while the window is resized: the screen scales its theme, and the
    question (and a list opened from it) must be measured in the new one, not the one it
    copied when it opened."""
    from guikit.theme import Theme

    base = Theme.default()
    root = VBox(anchor="center")
    root.pack(Button("Quit"))
    root.root.theme = base
    dialog = Dialog("Quit?", "Really?", ("Quit", "Cancel"))
    dialog.open(over=root)
    assert dialog.root.theme is base
    small = base.scaled(0.5)
    root.root.theme = small
    assert dialog.root.theme is small, "the popup kept the theme it copied at open"
    before = dialog.preferred_size
    root.root.theme = base.scaled(2.0)
    assert dialog.preferred_size[1] > before[1] * 1.5
    own = Theme.builtin("light")
    other = Dialog("Own", "theme", ("OK",))
    other.root.theme = own
    other.open(over=root)
    root.root.theme = base
    assert other.root.theme is own, "a popup given its own theme keeps it"
