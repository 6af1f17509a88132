"""TextInput fed by real SDL: TEXTINPUT and TEXTEDITING events, SDL's text input and clipboard.

Events go onto SDL's own queue (SDL_PushEvent, through guikit.testing's
through_sdl Driver) and come back through the Application's event loop, as a
keyboard's and an input method's would. The pygame half runs in a child
process (pygame brings its own SDL).
"""

from __future__ import annotations

import pytest
from embedding_support import run_python

from guikit import Button, TextInput, VBox
from guikit import events as ev
from guikit.events import KeyMod
from guikit.testing import Driver

CTRL = KeyMod.LCTRL


class FormScreen:
    """The whole stack of a test Application: a name field above a button."""

    is_empty = False

    def __init__(self) -> None:
        self.submitted: list[str] = []
        self.box = VBox(spacing=8, padding=16)
        self.field = self.box.pack(TextInput(placeholder="Name",
                                             on_submit=self.submitted.append))
        self.button = self.box.pack(Button("OK"))

    def handle_event(self, event: ev.Event) -> None:
        self.box.handle_event(event)

    def update(self, dt: float) -> None:
        pass

    def draw(self, renderer) -> None:
        width, height = renderer.size
        renderer.fill_rect((0, 0, width, height), renderer.theme.background)
        self.box.draw(renderer)


@pytest.fixture
def app(gl_context):
    from guikit import Application

    screen = FormScreen()
    application = Application("text", (320, 160), headless=True, vsync=False, stack=screen,
                              fixed_step_per_frame=True)
    application.run(frames=1)
    yield application, screen
    application.close()
    gl_context.make_current()


def test_typing_through_sdl_textinput_events(app) -> None:
    application, screen = app
    with Driver(application, through_sdl=True) as drive:
        drive.type_text("Ren\u00e9e \u6f22\U0001f600")
        drive.tap("Backspace")
        drive.tap("Return")
    assert screen.field.text == "Ren\u00e9e \u6f22"
    assert screen.submitted == ["Ren\u00e9e \u6f22"]


def test_an_ime_composition_through_sdl_textediting_events(app) -> None:
    application, screen = app
    field = screen.field
    with Driver(application, through_sdl=True) as drive:
        drive.type_text("id: ")
        drive.send(ev.TextEditing("\u306b", 1, 0))
        drive.send(ev.TextEditing("\u306b\u307b\u3093", 3, 0))
        assert field.composition.text == "\u306b\u307b\u3093"
        assert field.text == "id: "
        drive.send(ev.TextEditing("\u65e5\u672c", 0, 2))  # converted, the clause marked
        assert (field.composition.start, field.composition.length) == (0, 2)
        frame_before = drive.frame_pixels()
        drive.send(ev.TextEditing(""), ev.TextTyped("\u65e5\u672c"))
        assert field.text == "id: \u65e5\u672c" and field.composition is None
        assert (drive.frame_pixels() != frame_before).any()  # the underline went


def test_focus_starts_and_stops_sdl_text_input(app) -> None:
    import sdl2

    application, screen = app
    assert application.text_service.active
    assert sdl2.SDL_IsTextInputActive()
    with Driver(application, through_sdl=True) as drive:
        drive.tap("Tab")
        assert screen.box.focused is screen.button
        assert not sdl2.SDL_IsTextInputActive()
        drive.tap("Up")
        assert screen.box.focused is screen.field
        assert sdl2.SDL_IsTextInputActive()


def test_clipboard_round_trip_through_sdl(app) -> None:
    import sdl2

    application, screen = app
    with Driver(application, through_sdl=True) as drive:
        drive.type_text("copied \u00e9")
        drive.tap("a", CTRL)
        drive.tap("c", CTRL)
        assert sdl2.SDL_GetClipboardText().decode("utf-8") == "copied \u00e9"
        assert sdl2.SDL_SetClipboardText(b"from SDL\nsecond line") == 0
        drive.tap("End")
        drive.tap("v", CTRL)
        assert screen.field.text == "copied \u00e9from SDL"
        drive.tap("a", CTRL)
        drive.tap("x", CTRL)
        assert screen.field.text == ""
        assert sdl2.SDL_GetClipboardText().decode("utf-8") == "copied \u00e9from SDL"


def test_a_field_in_a_pygame_game() -> None:
    result = run_python("""
        import pygame
        from guikit import TextInput, VBox, events as ev
        from guikit.backends.pygame import SurfaceOverlay, to_pygame_event
        from guikit.events import Key, KeyMod

        pygame.init()
        screen = pygame.display.set_mode((320, 120))
        box = VBox(padding=10)
        field = box.pack(TextInput(placeholder="Name"))
        overlay = SurfaceOverlay(box)
        pygame.event.clear()  # the window's own events
        typed = [ev.TextTyped(c) for c in "pyg\\u00e9"]
        keys = [ev.KeyPressed(Key.A, KeyMod.LCTRL), ev.KeyReleased(Key.A, KeyMod.LCTRL),
                ev.KeyPressed(Key.C, KeyMod.LCTRL), ev.KeyReleased(Key.C, KeyMod.LCTRL)]
        for event in [*typed, *keys, ev.TextEditing("\\u00e0", 1, 0)]:
            pygame.event.post(to_pygame_event(event))
        taken = [overlay.handle_event(e) for e in pygame.event.get()]
        composing = field.composition.text if field.composition else None
        overlay.draw(screen)
        copied = pygame.scrap.get_text()
        pygame.scrap.put_text("pasted")
        for event in (ev.TextEditing(""), ev.KeyPressed(Key.V, KeyMod.LCTRL)):
            overlay.handle_event(to_pygame_event(event))
        result = (field.text, composing, copied, sum(taken), len(taken))
    """)
    text, composing, copied, taken, count = result
    assert composing == "\u00e0"
    assert copied == "pyg\u00e9"
    assert text == "pasted"
    assert taken == count  # every key, text and composition event was the field's
