"""SDL's event queue, through pysdl2 or through pygame, as `guikit.testing` uses it.

Each queue takes guikit events, puts them on the library's real queue as that
library's own events (SDL_PushEvent, pygame.event.post), and hands back what
the queue then gives, translated by guikit's backend for that library, so the
translation code runs on synthetic input exactly as on real input. Neither
library is imported until a queue is made.
"""

from __future__ import annotations

from guikit import events as ev


class SdlQueue:
    """SDL's event queue through pysdl2: push guikit events, take translated ones back."""

    def __init__(self, scale: tuple[float, float] = (1.0, 1.0)) -> None:
        import sdl2

        if sdl2.SDL_InitSubSystem(sdl2.SDL_INIT_EVENTS) != 0:
            raise RuntimeError(f"SDL's event queue could not start: {sdl2.SDL_GetError()!r}")
        self._open = True
        self.scale = scale

    def push(self, event: ev.Event) -> None:
        from guikit.backends.sdl import push_event

        push_event(event, scale=self.scale)

    def drain(self) -> list[ev.Event]:
        import ctypes

        import sdl2

        from guikit.backends.sdl import translate

        out: list[ev.Event] = []
        event = sdl2.SDL_Event()
        while sdl2.SDL_PollEvent(ctypes.byref(event)):
            translated = translate(event, scale=self.scale)
            if translated is not None:
                out.append(translated)
        return out

    def close(self) -> None:
        if self._open:
            import sdl2

            self._open = False
            sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_EVENTS)


class PygameQueue:
    """pygame's event queue (SDL's, inside pygame): post guikit events, get translated ones."""

    def __init__(self, scale: tuple[float, float] = (1.0, 1.0)) -> None:
        import pygame

        # Posting needs pygame's event system, which comes with its display module.
        if not pygame.display.get_init():
            pygame.display.init()
        self.scale = scale
        self._keys_down: set[int] = set()  # pygame marks no repeats: held keys tell them

    def push(self, event: ev.Event) -> None:
        import pygame

        from guikit.backends.pygame import to_pygame_event

        if not pygame.event.post(to_pygame_event(event, scale=self.scale)):
            raise RuntimeError(f"pygame's event queue refused {event!r} (it is blocked)")

    def drain(self) -> list[ev.Event]:
        import pygame

        from guikit.backends.pygame import translate_all

        return translate_all(pygame.event.get(), scale=self.scale, keys_down=self._keys_down)

    def close(self) -> None:
        pass


__all__ = ["PygameQueue", "SdlQueue"]
