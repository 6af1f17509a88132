"""SDL's text input, IME composition and clipboard for guikit's text fields (imports pysdl2).

`SDLTextService` is the `guikit.backends.text_service.TextService` of an SDL
window: SDL_StartTextInput / SDL_StopTextInput, SDL_SetTextInputRect for the
input method's candidate window, SDL_GetClipboardText / SDL_SetClipboardText.
`translate_editing` and `editing_to_sdl` carry IME compositions
(SDL_TEXTEDITING, and SDL_TEXTEDITING_EXT for long ones) to and from
`guikit.events.TextEditing` for `guikit.backends.sdl`.
"""

from __future__ import annotations

import ctypes
import logging
from collections.abc import Callable
from typing import Any, cast

import sdl2

from guikit import events as ev

log = logging.getLogger(__name__)

EDITING_EVENT_TYPES = frozenset(
    kind for kind in (sdl2.SDL_TEXTEDITING, getattr(sdl2, "SDL_TEXTEDITING_EXT", None))
    if kind is not None
)
"""The SDL event types `translate_editing` reads."""

_TEXT_BYTES = 31  # SDL_TEXTEDITINGEVENT_TEXT_SIZE less the terminating NUL


def translate_editing(event: sdl2.SDL_Event) -> ev.TextEditing:
    """The guikit TextEditing of an SDL_TEXTEDITING (or _EXT) event."""
    if event.type == sdl2.SDL_TEXTEDITING:
        edit = event.edit
        raw = bytes(edit.text).split(b"\0", 1)[0]
        return ev.TextEditing(raw.decode("utf-8", "replace"), int(edit.start), int(edit.length))
    # SDL_TEXTEDITING_EXT: SDL hands over a heap string that the receiver frees.
    ext = event.editExt
    field = sdl2.SDL_TextEditingExtEvent.text
    address = ctypes.c_void_p.from_buffer(ext, field.offset).value
    text = ctypes.string_at(address).decode("utf-8", "replace") if address else ""
    if address:
        sdl2.SDL_free(address)
    return ev.TextEditing(text, int(ext.start), int(ext.length))


def editing_to_sdl(event: ev.TextEditing, out: sdl2.SDL_Event, window_id: int = 0) -> None:
    """Fill `out` with the SDL_TEXTEDITING event that `translate_editing` reads as `event`.

    Raises:
        ValueError: when the composition takes more than the 31 bytes SDL carries.
    """
    encoded = event.text.encode("utf-8")
    if len(encoded) > _TEXT_BYTES:
        raise ValueError(f"SDL carries at most {_TEXT_BYTES} bytes of composition per "
                         f"event, got {event.text!r}")
    out.type = sdl2.SDL_TEXTEDITING
    out.edit.windowID = window_id
    out.edit.text = encoded
    out.edit.start = int(event.start)
    out.edit.length = int(event.length)


def _get_clipboard_function() -> Callable[[], int | None]:
    # pysdl2 declares SDL_GetClipboardText as returning c_char_p, which copies the
    # text and leaks SDL's allocation; a void* prototype lets us SDL_free it.
    prototype = ctypes.CFUNCTYPE(ctypes.c_void_p)
    return prototype(("SDL_GetClipboardText", sdl2.dll.dll._dll))


class SDLTextService:
    """Text input and clipboard through pysdl2's SDL.

    Args:
        window: an object with `pixel_scale()` (an SDLWindow), asked on every
            call so a move between screens of different density is followed.
        scale: drawing pixels per window unit when no window is given.
    """

    def __init__(self, window: object | None = None,
                 scale: tuple[float, float] = (1.0, 1.0)) -> None:
        self._window = window
        self._scale = (float(scale[0]) or 1.0, float(scale[1]) or 1.0)
        self._get_clipboard = _get_clipboard_function()

    def _pixel_scale(self) -> tuple[float, float]:
        window = self._window
        if window is not None and getattr(window, "is_open", True):
            sx, sy = cast(Any, window).pixel_scale()  # an SDLWindow (the Args say so)
            return (sx or 1.0, sy or 1.0)
        return self._scale

    @property
    def active(self) -> bool:
        """Whether SDL's text input is on (SDL_IsTextInputActive)."""
        return bool(sdl2.SDL_IsTextInputActive())

    def start_text_input(self) -> None:
        """SDL_StartTextInput."""
        sdl2.SDL_StartTextInput()

    def stop_text_input(self) -> None:
        """SDL_StopTextInput."""
        sdl2.SDL_StopTextInput()

    def set_text_input_rect(self, rect: tuple[float, float, float, float]) -> None:
        """SDL_SetTextInputRect, with drawing pixels turned into window units."""
        sx, sy = self._pixel_scale()
        x, y, w, h = rect
        sdl_rect = sdl2.SDL_Rect(round(x / sx), round(y / sy), max(1, round(w / sx)),
                                 max(1, round(h / sy)))
        sdl2.SDL_SetTextInputRect(ctypes.byref(sdl_rect))

    def get_clipboard(self) -> str:
        """SDL_GetClipboardText ("" when empty or unavailable)."""
        address = self._get_clipboard()
        if not address:
            return ""
        try:
            return ctypes.string_at(address).decode("utf-8", "replace")
        finally:
            sdl2.SDL_free(address)

    def set_clipboard(self, text: str) -> None:
        """SDL_SetClipboardText; a refusal is logged, not raised (copying is best effort)."""
        if sdl2.SDL_SetClipboardText(str(text).encode("utf-8")) != 0:
            error = sdl2.SDL_GetError().decode("utf-8", "replace")
            log.warning("SDL could not set the clipboard: %s", error or "unknown error")
