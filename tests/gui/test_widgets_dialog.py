"""Dialog: modal (all input, focus kept inside), cancel with Escape/B, on_choice once,
centred and following Resized, used from a State, bad input."""

from __future__ import annotations

import pytest

from guikit import Button, Container, Dialog, Root, StateStack, VBox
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
    Quit,
    Resized,
    TextTyped,
)
from guikit.states import State


def tap(root, key: Key, mods: int = 0) -> tuple[bool, bool]:
    return (root.handle_event(KeyPressed(key, mods)),
            root.handle_event(KeyReleased(key, mods)))


def press_button(root, button: ControllerButton) -> tuple[bool, bool]:
    return (root.handle_event(ControllerButtonPressed(button)),
            root.handle_event(ControllerButtonReleased(button)))


def click(root, x: float, y: float) -> tuple[bool, bool]:
    return root.handle_event(MouseButtonPressed(x, y)), root.handle_event(MouseButtonReleased(x, y))


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def menu_with_dialog(buttons=("Quit", "Cancel"), **options):
    below: list[str] = []
    chosen: list[str] = []
    root = VBox(anchor="center", spacing=10)
    for name in ("Play", "Settings", "Exit"):
        root.pack(Button(name, on_click=lambda name=name: below.append(name)))
    root.handle_event(Resized(800, 600))
    dialog = Dialog("Quit?", "All unsaved progress will be lost.", buttons,
                    on_choice=chosen.append, **options)
    dialog.open(over=root)
    root.layout()
    dialog.layout()
    return root, dialog, below, chosen


def test_focus_starts_on_the_first_button_and_return_chooses_it():
    root, dialog, below, chosen = menu_with_dialog()
    assert dialog.buttons[0].is_selected and dialog.focused is dialog.buttons[0]
    assert tap(root, Key.RETURN) == (True, True)
    assert chosen == ["Quit"] and below == [] and not dialog.is_open


def test_tab_arrows_and_the_dpad_never_leave_the_dialog():
    root, dialog, below, chosen = menu_with_dialog(("Yes", "No", "Maybe"))
    seen = set()
    moves = [(Key.TAB, 0), (Key.TAB, KeyMod.SHIFT), (Key.DOWN, 0), (Key.UP, 0),
             (Key.RIGHT, 0), (Key.LEFT, 0), (Key.HOME, 0), (Key.END, 0), (Key.S, 0)]
    for _ in range(4):
        for key, mods in moves:
            assert tap(root, key, mods) == (True, True)
            assert dialog.focused in dialog.buttons, (key, dialog.focused)
            seen.add(dialog.focused.text)
        for button in (ControllerButton.DPAD_DOWN, ControllerButton.DPAD_RIGHT,
                       ControllerButton.DPAD_LEFT, ControllerButton.DPAD_UP):
            assert press_button(root, button) == (True, True)
            assert dialog.focused in dialog.buttons
    assert seen == {"Yes", "No", "Maybe"}  # Tab and the arrows did move, inside it
    # The menu below never moved or activated.
    assert root.focused is root.children[0] and below == [] and chosen == []


def test_right_then_return_chooses_the_second():
    root, _dialog, _below, chosen = menu_with_dialog()
    tap(root, Key.RIGHT)
    tap(root, Key.RETURN)
    assert chosen == ["Cancel"]


def test_escape_and_b_choose_the_cancel_button():
    root, dialog, _below, chosen = menu_with_dialog(("Save", "Discard", "Back"))
    assert tap(root, Key.ESCAPE) == (True, True)
    assert chosen == ["Back"] and not dialog.is_open
    dialog.open(over=root)
    assert press_button(root, ControllerButton.B) == (True, True)
    assert chosen == ["Back", "Back"]
    other = Dialog("Save?", "", ("Save", "Discard", "Back"), cancel="Discard",
                   on_choice=chosen.append).open(over=root)
    press_button(root, ControllerButton.B)
    assert chosen[-1] == "Discard" and not other.is_open


def test_events_never_reach_the_widgets_below():
    below: list[str] = []
    chosen: list[str] = []
    root = Container()  # a menu down the left edge, clear of the centred dialog
    for row, name in enumerate(("Play", "Settings", "Exit")):
        root.pack(Button(name, position=(10, 10 + 50 * row), size=(150, 40),
                         on_click=lambda name=name: below.append(name)))
    root.handle_event(Resized(800, 600))
    dialog = Dialog("Quit?", "Sure?", ("Quit", "Cancel"), on_choice=chosen.append)
    dialog.open(over=root)
    play, settings, exit_ = root.children
    assert root.handle_event(MouseMoved(*centre(settings))) is True
    assert not settings.hovered and root.focused is play
    for x, y in (centre(play), centre(exit_), (790, 590)):
        assert click(root, x, y) == (True, True)
    assert root.handle_event(TextTyped("q")) is True
    assert root.handle_event(MouseWheel(0, 1)) is True
    assert tap(root, Key.J) == (True, True)
    assert below == [] and chosen == [] and dialog.is_open
    assert root.focused is play and root.pointer_capture is None
    # The window closing is not input: the game still hears it.
    assert root.handle_event(Quit()) is False
    dialog.close()
    click(root, *centre(exit_))
    assert below == ["Exit"]


def test_a_click_on_a_button_chooses_it_once():
    root, dialog, _below, chosen = menu_with_dialog()
    target = centre(dialog.buttons[1])
    root.handle_event(MouseMoved(*target))
    assert dialog.buttons[1].hovered
    assert click(root, *target) == (True, True)
    assert chosen == ["Cancel"] and not dialog.is_open
    click(root, *target)  # now a click on whatever is below
    assert chosen == ["Cancel"]


def test_on_choice_is_called_exactly_once_per_opening():
    root, dialog, _below, chosen = menu_with_dialog()
    dialog.choose("Quit")
    dialog.choose("Cancel")  # closed already: ignored
    tap(root, Key.RETURN)  # reaches the menu now, not the dialog
    assert chosen == ["Quit"] and dialog.choice == "Quit"
    dialog.open(over=root)
    assert dialog.choice is None and dialog.buttons[0].is_selected
    tap(root, Key.ESCAPE)
    assert chosen == ["Quit", "Cancel"]


def test_close_answers_nothing():
    root, dialog, _below, chosen = menu_with_dialog()
    dialog.close()
    assert not dialog.is_open and chosen == []
    tap(root, Key.DOWN)
    assert root.focused is root.children[1]  # the menu has its keys back


def test_centred_in_the_window_and_following_resized():
    root, dialog, _below, _chosen = menu_with_dialog()
    for width, height in ((800, 600), (1280, 720), (500, 900)):
        root.handle_event(Resized(width, height))
        dialog.layout()
        x, y = dialog.position
        w, h = dialog.size
        assert abs(x + w / 2 - width / 2) <= 1 and abs(y + h / 2 - height / 2) <= 1


def test_text_is_wrapped_to_a_sensible_width():
    from guikit.gui.dialog import DialogStyle

    root = VBox()
    text = " ".join(["word"] * 80)
    dialog = Dialog("Title", text).open(over=root)
    theme = dialog.layout_theme
    style = theme.style(DialogStyle)
    lines = dialog.message_lines()
    assert len(lines) > 3
    assert all(style.text_font.measure(line, style.text_size)[0] <= style.text_width
               for line in lines)
    assert " ".join(lines) == text
    assert dialog.preferred_size[0] <= style.text_width + 2 * style.padding[0] + 1
    assert Dialog("T", "one\ntwo").message_lines() == ["one", "two"]


def test_japanese_text_wraps_between_its_characters():
    """Japanese has no spaces: it breaks between characters (never before 。), so a
    sentence wider than the window wraps instead of running off it."""
    root = VBox(anchor="center")
    root.handle_event(Resized(260, 400))
    text = "設定とハイスコアは保存されています。"
    dialog = Dialog("終了しますか", text, ("はい", "いいえ")).open(over=root)
    dialog.layout()
    lines = dialog.message_lines()
    assert len(lines) > 1 and "".join(lines) == text
    assert not any(line.startswith("。") for line in lines)
    assert _inside(dialog.rect, (260, 400), 0)


def _inside(rect, window, margin) -> bool:
    x, y, width, height = rect
    return (x >= margin - 0.5 and y >= margin - 0.5
            and x + width <= window[0] - margin + 0.5 and y + height <= window[1] - margin + 0.5)


def test_a_dialog_fits_a_window_too_small_for_it_and_grows_back():
    from guikit.gui.dialog import DialogStyle

    root = VBox(anchor="center")
    root.handle_event(Resized(800, 600))
    dialog = Dialog("Leave this game for the menu?", "The round in progress will be lost, "
                    "and every orb collected in it.", ("Back to the menu", "Keep playing"))
    dialog.open(over=root)
    dialog.layout()
    margin = dialog.layout_theme.style(DialogStyle).window_margin
    roomy = dialog.rect
    lines = len(dialog.message_lines())
    first, second = dialog.buttons
    assert first.absolute_position[1] == second.absolute_position[1]  # side by side

    root.handle_event(Resized(340, 600))  # narrower than the buttons' row and the text
    dialog.layout()
    assert _inside(dialog.rect, (340, 600), margin)
    assert len(dialog.message_lines()) > lines
    (x1, y1), (x2, y2) = first.absolute_position, second.absolute_position
    assert x1 == x2 and y2 >= y1 + first.size[1]  # stacked, the first on top
    assert first.size[0] == second.size[0]  # each as wide as the dialog
    assert tap(root, Key.DOWN) == (True, True) and dialog.focused is second

    root.handle_event(Resized(340, 200))  # too short even so: the text shrinks
    dialog.layout()
    assert _inside(dialog.rect, (340, 200), margin)
    assert first.text_size is not None and first.text_size < first.style(
        dialog.layout_theme).text_size

    root.handle_event(Resized(800, 600))  # room again: as it was
    dialog.layout()
    assert dialog.rect == roomy and len(dialog.message_lines()) == lines
    assert first.text_size is None
    assert first.absolute_position[1] == second.absolute_position[1]


def test_a_dialog_fits_a_large_theme_in_a_small_window():
    from guikit.theme import Theme

    root = Root(VBox(anchor="center"), theme=Theme.default().scaled(2.0, text_factor=2.0),
                window_size=(640, 360))
    dialog = Dialog("Leave this game?", "The round in progress will be lost.",
                    ("Back to menu", "Keep playing")).open(over=root)
    dialog.layout()
    assert _inside(dialog.rect, (640, 360), 1)
    for widget in (*dialog.buttons, dialog._title_block, dialog._text_block):
        assert _inside((*widget.absolute_position, *widget.size), (640, 360), 1)


def test_a_dialog_is_usable_from_a_state():
    answers: list[str] = []

    class Pause(State):
        def __init__(self, stack, context) -> None:
            super().__init__(stack, context)
            self.gui = VBox(anchor="center")
            self.resume = self.gui.pack(Button("Resume"))
            context.state = self

        def handle_event(self, event) -> bool:
            if isinstance(event, KeyPressed) and event.key == Key.ESCAPE \
                    and not self.gui.popups.has_modal:
                Dialog("Quit?", "Leave the game?", ("Quit", "Stay"),
                       on_choice=self.answered).open(over=self.gui)
                return False
            self.gui.handle_event(event)
            return False

        def answered(self, label: str) -> None:
            answers.append(label)
            if label == "Quit":
                self.request_stack_pop()

    class Context:
        state = None

    context = Context()
    stack = StateStack(context)
    stack.register("pause", Pause)
    stack.push("pause")
    stack.apply_pending_changes()

    def tap_stack(key: Key) -> None:
        stack.handle_event(KeyPressed(key))
        stack.handle_event(KeyReleased(key))

    tap_stack(Key.ESCAPE)  # the press opens it; the dialog ignores that press's release
    assert context.state.gui.popups.has_modal and answers == []
    tap_stack(Key.ESCAPE)
    assert answers == ["Stay"] and not context.state.gui.popups.has_modal
    tap_stack(Key.ESCAPE)
    tap_stack(Key.RETURN)
    stack.apply_pending_changes()
    assert answers == ["Stay", "Quit"] and stack.is_empty


def test_bad_input():
    with pytest.raises(ValueError, match="empty"):
        Dialog("T", "x", ())
    with pytest.raises(TypeError, match="sequence of strings"):
        Dialog("T", "x", "OK")
    with pytest.raises(TypeError, match="strings"):
        Dialog("T", "x", ("OK", 3))
    with pytest.raises(ValueError, match="different labels"):
        Dialog("T", "x", ("OK", "OK"))
    with pytest.raises(ValueError, match="cancel 'No' is not one of the buttons"):
        Dialog("T", "x", ("OK",), cancel="No")
    dialog = Dialog("T", "x")
    with pytest.raises(TypeError, match="open"):
        dialog.open(over="root")
    root = VBox()
    dialog.open(over=root)
    with pytest.raises(ValueError, match="open already"):
        dialog.open(over=root)
    with pytest.raises(ValueError, match="'Nope' is not one of the buttons"):
        dialog.choose("Nope")


def test_a_dialog_shrinks_a_caption_wider_than_a_portrait_window():
    """At 320x480 with the text at twice its size, a stacked "Back to menu" alone was wider
    than the room, and the dialog (tall enough) left the window: width shrinks it too."""
    from guikit.theme import Theme

    root = Root(VBox(anchor="center"), theme=Theme.default().scaled(1.0, text_factor=2.0),
                window_size=(320, 480))
    dialog = Dialog("Leave this game?", "The round in progress will be lost.",
                    ("Back to menu", "Keep playing")).open(over=root)
    dialog.layout()
    assert _inside(dialog.rect, (320, 480), 1)
    for widget in dialog.buttons:
        assert _inside((*widget.absolute_position, *widget.size), (320, 480), 1)
    first = dialog.buttons[0]
    assert first.text_size is not None and first.text_size < first.style(
        dialog.layout_theme).text_size
