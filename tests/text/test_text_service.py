"""Text input, IME compositions and the clipboard through real SDL (pysdl2; pygame in a child)."""

from __future__ import annotations

import ctypes

import pytest
from embedding_support import run_python

from guikit import events as ev
from guikit.backends import text_service
from guikit.backends.text_service import MemoryTextService


def _poll(window) -> list[ev.Event]:
    return [event for event in window.poll_events() if not isinstance(event, ev.Resized)]


def test_a_composition_pushed_into_sdl_comes_back_as_text_editing(gl_context) -> None:
    from guikit.backends.sdl import push_event

    _poll(gl_context)
    sent = [ev.TextEditing("\u306b\u307b\u3093", 2, 1), ev.TextEditing(""),
            ev.TextTyped("\u65e5\u672c")]
    for event in sent:
        push_event(event)
    assert _poll(gl_context) == sent


def test_a_composition_longer_than_sdl_carries_is_refused() -> None:
    from guikit.backends.sdl import to_sdl_event

    with pytest.raises(ValueError, match="31 bytes"):
        to_sdl_event(ev.TextEditing("\u6f22" * 11))


def test_an_extended_composition_is_read_and_its_text_freed(gl_context) -> None:
    import sdl2

    from guikit.backends.sdl import translate

    text = ("\u6f22\u5b57" * 12).encode("utf-8")  # 72 bytes: too long for SDL_TEXTEDITING
    address = sdl2.SDL_malloc(len(text) + 1)
    ctypes.memmove(address, text + b"\0", len(text) + 1)
    event = sdl2.SDL_Event()
    event.type = sdl2.SDL_TEXTEDITING_EXT
    ctypes.c_void_p.from_buffer(event.editExt, sdl2.SDL_TextEditingExtEvent.text.offset).value = (
        address)
    event.editExt.start, event.editExt.length = 3, 2
    assert translate(event) == ev.TextEditing("\u6f22\u5b57" * 12, 3, 2)


def test_sdl_clipboard_round_trip_and_text_input_switch(gl_context) -> None:
    import sdl2

    from guikit.backends.sdl_text import SDLTextService

    service = SDLTextService(gl_context)
    for text in ("copied \u00e9\u6f22\U0001f600", "", "second"):
        service.set_clipboard(text)
        assert service.get_clipboard() == text
        assert sdl2.SDL_GetClipboardText().decode("utf-8") == text  # SDL's own clipboard
    service.stop_text_input()
    assert not service.active and not sdl2.SDL_IsTextInputActive()
    service.start_text_input()
    assert service.active and sdl2.SDL_IsTextInputActive()
    service.set_text_input_rect((10.4, 20.6, 300.0, 0.2))  # SDL keeps it; it has no getter


def test_the_service_installed_last_is_used_and_a_root_can_carry_its_own() -> None:
    from guikit import Container, Label

    first, second, own = MemoryTextService(), MemoryTextService(), MemoryTextService()
    root = Container()
    label = Label("x")
    inner = Container()
    inner.pack(label)
    root.pack(inner)
    before = text_service.active()  # the memory one, or what a test before left installed
    text_service.install(first)
    text_service.install(second)
    try:
        assert text_service.service_for(label) is second
        text_service.uninstall(second)
        assert text_service.service_for(label) is first
        root.text_service = own
        assert text_service.service_for(label) is own
    finally:
        text_service.uninstall(first)
        text_service.uninstall(second)
    assert text_service.active() is before
    with pytest.raises(TypeError, match="not a TextService"):
        text_service.install(object())  # type: ignore[arg-type]


def test_an_application_installs_sdl_text_input_while_it_is_open() -> None:
    from guikit import Application
    from guikit.backends.sdl_text import SDLTextService

    before = text_service.active()
    with Application("text", (64, 48), headless=True, vsync=False) as app:
        assert isinstance(text_service.active(), SDLTextService)
        assert text_service.active() is app.text_service
    assert text_service.active() is before


def test_pygame_compositions_clipboard_and_overlay_service() -> None:
    result = run_python("""
        import pygame
        from guikit import Container, events as ev
        from guikit.backends import text_service
        from guikit.backends.pygame import SurfaceOverlay, to_pygame_event, translate
        from guikit.backends.pygame_text import PygameTextService

        pygame.init()
        pygame.display.set_mode((64, 48))
        overlay = SurfaceOverlay(Container())
        installed = type(text_service.active()).__name__
        pygame.event.clear()
        sent = [ev.TextEditing("\\u306b\\u307b", 1, 1), ev.TextTyped("\\u65e5")]
        for event in sent:
            pygame.event.post(to_pygame_event(event))
        got = [translate(e) for e in pygame.event.get((pygame.TEXTEDITING, pygame.TEXTINPUT))]
        service = overlay.text_service
        service.set_clipboard("pygame \\u00e9 clip")
        clip = service.get_clipboard()
        scrap = pygame.scrap.get_text()
        service.start_text_input()
        service.set_text_input_rect((5, 6, 70, 20))
        service.stop_text_input()
        overlay.release()
        after = type(text_service.active()).__name__
        result = (installed, got == sent, got, clip, scrap, after)
    """)
    installed, same, got, clip, scrap, after = result
    assert installed == "PygameTextService"
    assert same, got
    assert clip == scrap == "pygame \u00e9 clip"
    assert after == "MemoryTextService"


def test_the_pysdl2_overlay_installs_sdl_text_input_until_released(gl_context) -> None:
    from guikit import TextInput, VBox
    from guikit.backends.sdl import GLOverlay
    from guikit.backends.sdl_text import SDLTextService

    box = VBox()
    field = box.pack(TextInput())
    before = text_service.active()
    overlay = GLOverlay(box, scale=(2.0, 2.0))
    try:
        assert isinstance(overlay.text_service, SDLTextService)
        assert text_service.service_for(field) is overlay.text_service
        overlay.text_service.set_clipboard("overlay clip")
        assert overlay.text_service.get_clipboard() == "overlay clip"
    finally:
        overlay.release()
    assert text_service.active() is before
