"""What a text field asks of the platform: text input on and off, the IME's place, the clipboard.

A focused `guikit.TextInput` starts the platform's text input (so the input
method may open), tells it where the caret is (so the IME's candidate window
sits next to it) and stops it again when it loses focus; Ctrl+C/X/V go
through the system clipboard. Those calls differ by library, so a field talks
to a `TextService`:

- `guikit.backends.sdl_text.SDLTextService`: SDL_StartTextInput,
  SDL_SetTextInputRect, SDL_GetClipboardText... (the Application and the pysdl2
  overlay install one);
- `guikit.backends.pygame_text.PygameTextService`: pygame.key.start_text_input,
  pygame.scrap (the pygame overlays install one);
- `MemoryTextService`: a clipboard of its own and a record of what was asked,
  the default with no window at all (widgets built and driven in tests, tools).

A field finds its service through `service_for(widget)`: the root of its tree
may carry one (`root.text_service = ...`, for a GUI in a window of its own),
otherwise the one installed last (`install`) is used. This module imports no
library.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

if TYPE_CHECKING:
    from guikit.gui.component import Component

Rect = tuple[float, float, float, float]
"""(x, y, width, height) in drawing pixels, y down."""


@runtime_checkable
class TextService(Protocol):
    """The platform's text input and clipboard, as a text field needs them."""

    def start_text_input(self) -> None:
        """Start text input: TextInput (and IME TextEditing) events arrive from now on."""

    def stop_text_input(self) -> None:
        """Stop text input: the input method closes, keys are only keys again."""

    def set_text_input_rect(self, rect: Rect) -> None:
        """Tell the input method where the text being edited is (drawing pixels)."""

    def get_clipboard(self) -> str:
        """The clipboard's text ("" when it holds none)."""

    def set_clipboard(self, text: str) -> None:
        """Put `text` on the clipboard."""


class MemoryTextService:
    """A clipboard kept in memory, and what the fields asked of the platform.

    Used when no window provides a service, so a field works the same (copying
    and pasting between fields included) in tests and in window-less tools.

    Attributes:
        active: whether text input is started.
        rect: the last rectangle given to `set_text_input_rect`, or None.
        clipboard: the clipboard's text.
    """

    def __init__(self) -> None:
        self.active = False
        self.rect: Rect | None = None
        self.clipboard = ""

    def start_text_input(self) -> None:
        """Note that text input is on."""
        self.active = True

    def stop_text_input(self) -> None:
        """Note that text input is off."""
        self.active = False

    def set_text_input_rect(self, rect: Rect) -> None:
        """Remember the rectangle."""
        x, y, width, height = (float(v) for v in rect)
        self.rect = (x, y, width, height)

    def get_clipboard(self) -> str:
        """The text last put on this clipboard."""
        return self.clipboard

    def set_clipboard(self, text: str) -> None:
        """Keep `text` as the clipboard."""
        self.clipboard = str(text)


_DEFAULT = MemoryTextService()
_installed: list[TextService] = []


def install(service: TextService) -> TextService:
    """Make `service` the one fields use (until it is uninstalled); returns it.

    Raises:
        TypeError: when `service` lacks a TextService's methods.
    """
    if not isinstance(service, TextService):
        raise TypeError(f"{service!r} is not a TextService (it needs start_text_input, "
                        "stop_text_input, set_text_input_rect, get_clipboard, set_clipboard)")
    _installed.append(service)
    return service


def uninstall(service: TextService) -> None:
    """Stop using `service`; the one installed before it (or the memory one) takes over."""
    for index in range(len(_installed) - 1, -1, -1):
        if _installed[index] is service:
            del _installed[index]
            return


def active() -> TextService:
    """The service installed last, or the process's `MemoryTextService`."""
    return _installed[-1] if _installed else _DEFAULT


def default_service() -> MemoryTextService:
    """The memory service used while nothing is installed."""
    return _DEFAULT


def service_for(widget: Component) -> TextService:
    """The service a widget's tree uses: its Root's `text_service`, else `active()`."""
    root = widget.root
    return root.text_service if root is not None else active()
