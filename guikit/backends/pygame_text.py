"""pygame's text input and clipboard for guikit's text fields (imports pygame).

`PygameTextService` is the `guikit.backends.text_service.TextService` of a
pygame game: pygame.key.start_text_input / stop_text_input /
set_text_input_rect, and the clipboard through pygame.scrap's get_text /
put_text (pygame-ce 2.2 and later: SDL's clipboard, no scrap.init needed).
"""

from __future__ import annotations

import logging

import pygame

log = logging.getLogger(__name__)


class PygameTextService:
    """Text input and clipboard through pygame's SDL.

    Args:
        scale: drawing pixels per window unit (a GL overlay on a high-DPI window).
    """

    def __init__(self, scale: tuple[float, float] = (1.0, 1.0)) -> None:
        self.scale = (float(scale[0]) or 1.0, float(scale[1]) or 1.0)

    def start_text_input(self) -> None:
        """pygame.key.start_text_input."""
        pygame.key.start_text_input()

    def stop_text_input(self) -> None:
        """pygame.key.stop_text_input."""
        pygame.key.stop_text_input()

    def set_text_input_rect(self, rect: tuple[float, float, float, float]) -> None:
        """pygame.key.set_text_input_rect, in window units."""
        sx, sy = self.scale
        x, y, w, h = rect
        pygame.key.set_text_input_rect(pygame.Rect(round(x / sx), round(y / sy),
                                                   max(1, round(w / sx)), max(1, round(h / sy))))

    def get_clipboard(self) -> str:
        """pygame.scrap.get_text ("" when empty, or when the clipboard cannot be read)."""
        try:
            return pygame.scrap.get_text() or ""
        except pygame.error as error:
            log.warning("pygame could not read the clipboard: %s", error)
            return ""

    def set_clipboard(self, text: str) -> None:
        """pygame.scrap.put_text; a refusal is logged, not raised."""
        try:
            pygame.scrap.put_text(str(text))
        except pygame.error as error:
            log.warning("pygame could not set the clipboard: %s", error)
