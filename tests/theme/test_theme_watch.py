"""Live theme reload: a changed file applies at run time, a broken edit keeps the last theme."""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np
import pytest

from guikit import Button, Container
from guikit.theme import Theme, ThemeError, ThemeWatcher

W, H = 160, 90
GREEN, BLUE = "#20c040", "#2040e0"


class ThemeFile:
    """A theme file whose every save gets a new modification time."""

    def __init__(self, folder: Path) -> None:
        self.path = folder / "live.toml"
        self._stamp = 1_700_000_000_000_000_000

    def save(self, text: str) -> None:
        self.path.write_text(text, encoding="utf-8")
        self._stamp += 1_000_000_000
        os.utime(self.path, ns=(self._stamp, self._stamp))

    def save_fill(self, colour: str) -> None:
        self.save(f'[button.selected]\nfill = "{colour}"\nglow = "#00000000"\n')


def screen() -> Container:
    menu = Container()
    menu.pack(Button("", position=(10, 10), size=(W - 20, H - 20)))
    menu.select(0)
    return menu


def centre_rgb(pixels: np.ndarray) -> tuple[int, int, int]:
    return tuple(int(c) for c in pixels[H // 2, W // 2, :3])


def test_poll_loads_on_change_only_and_keeps_the_last_good_theme(tmp_path: Path, caplog) -> None:
    live = ThemeFile(tmp_path)
    live.save_fill(GREEN)
    applied: list[Theme] = []
    watcher = Theme.watch(live.path, applied.append, interval=0.0)
    first = watcher.poll()
    assert first is not None and applied == [first]
    assert watcher.poll() is None, "an unchanged file is not read again"
    live.save_fill(BLUE)
    second = watcher.poll()
    assert second is not None and applied == [first, second]
    assert second.button.skins.selected is not first.button.skins.selected
    with caplog.at_level(logging.WARNING, logger="guikit.theme.watch"):
        live.save('[button.selected]\nfill = "#12345"\n')
        assert watcher.poll() is None and watcher.theme is second
        assert watcher.poll() is None and watcher.poll() is None
        assert isinstance(watcher.error, ThemeError)
        warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
        assert len(warnings) == 1, "one broken save, one warning"
        assert "live.toml" in warnings[0].getMessage()
        assert "button.selected.fill" in warnings[0].getMessage()
        live.save("this is [ not toml")
        assert watcher.poll() is None
        assert len([r for r in caplog.records if r.levelno == logging.WARNING]) == 2
    live.save_fill(GREEN)
    third = watcher.poll()
    assert third is not None and watcher.error is None and applied[-1] is third


def test_a_deleted_file_keeps_the_theme_and_comes_back(tmp_path: Path) -> None:
    live = ThemeFile(tmp_path)
    live.save_fill(GREEN)
    watcher = ThemeWatcher(live.path, interval=0.0)
    theme = watcher.poll()
    live.path.unlink()
    assert watcher.poll() is None and watcher.theme is theme
    assert isinstance(watcher.error, FileNotFoundError)
    live.save_fill(BLUE)
    assert watcher.poll() is not None


def test_the_interval_spares_the_disk_between_looks(tmp_path: Path) -> None:
    live = ThemeFile(tmp_path)
    live.save_fill(GREEN)
    watcher = Theme.watch(live.path, interval=3600.0)
    assert watcher.poll() is not None, "the first poll always looks"
    live.save_fill(BLUE)
    assert watcher.poll() is None, "within the interval nothing is read"


def test_reload_applies_a_new_colour_to_gl_drawing_and_survives_a_broken_file(
        gl_context, tmp_path: Path) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    live = ThemeFile(tmp_path)
    live.save_fill(GREEN)
    menu = screen()
    with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        watcher = Theme.watch(live.path, lambda theme: setattr(renderer, "theme", theme),
                              interval=0.0)

        def frame() -> tuple[int, int, int]:
            watcher.poll()
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(W, H)
            menu.draw(renderer)
            renderer.end_frame()
            return centre_rgb(target.read())

        assert frame() == (0x20, 0xC0, 0x40)
        live.save_fill(BLUE)
        assert frame() == (0x20, 0x40, 0xE0), "the edit shows on the next frame"
        live.save('[button.selected]\nfill = "#2040e0"\npadding = [true, false]\n')
        assert frame() == (0x20, 0x40, 0xE0), "a broken edit keeps the last good look"
        live.save('[button]\nborder_width = 1\n[button.selected]\nfill = "#ff0000"\n')
        assert frame() == (0xFF, 0x00, 0x00)


class OneScreen:
    """The smallest state stack: it draws one menu."""

    is_empty = False

    def __init__(self) -> None:
        self.menu = screen()

    def handle_event(self, event) -> None:
        pass

    def update(self, dt: float) -> None:
        pass

    def draw(self, renderer) -> None:
        self.menu.draw(renderer)


def test_application_watch_theme_reloads_between_frames(tmp_path: Path, caplog) -> None:
    from guikit.app import Application

    live = ThemeFile(tmp_path)
    live.save_fill(GREEN)
    with Application("theme", (W, H), headless=True, vsync=False, stack=OneScreen(),
                     fixed_step_per_frame=True) as app:
        watcher = app.watch_theme(live.path, interval=0.0)
        assert app.renderer.theme is watcher.theme
        app.run(frames=1)
        assert centre_rgb(app.read_frame()) == (0x20, 0xC0, 0x40)
        live.save_fill(BLUE)
        app.run(frames=1)
        assert centre_rgb(app.read_frame()) == (0x20, 0x40, 0xE0)
        with caplog.at_level(logging.WARNING, logger="guikit.theme.watch"):
            live.save("[button.selected]\nfill = 3\n")
            app.run(frames=3)
        assert centre_rgb(app.read_frame()) == (0x20, 0x40, 0xE0)
        assert sum("button.selected.fill = 3" in r.getMessage() for r in caplog.records) == 1


def test_application_watch_theme_of_a_broken_file_keeps_the_default(tmp_path: Path) -> None:
    from guikit.app import Application

    live = ThemeFile(tmp_path)
    live.save("[button]\ncorner_radius = 1e9\n")
    with Application("theme", (W, H), headless=True, vsync=False, stack=OneScreen(),
                     fixed_step_per_frame=True) as app:
        watcher = app.watch_theme(live.path)
        assert isinstance(watcher.error, ThemeError)
        assert app.renderer.theme is Theme.default()
        app.run(frames=1)


@pytest.fixture(autouse=True)
def _current_context(gl_context):
    """Applications close their context; later GL tests need the shared one current."""
    yield
    gl_context.make_current()
