"""The guikit demo game: Title, Menu, Settings, Game (an SSAO scene) and Pause.

`build_app()` gives the Application ready to run, with its stack holding the
title screen; `python -m demo` plays it.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from guikit.app import Application

WINDOW_TITLE = "guikit demo"
CATALOGS = Path(__file__).resolve().parent / "data" / "locale"
"""The demo's compiled translations (domain "demo"; made with python -m guikit.i18n)."""


def build_context(config_dir: str | os.PathLike[str] | None = None) -> SimpleNamespace:
    """What the demo's states share, before the window exists.

    Args:
        config_dir: where the key bindings are loaded from and saved to (the
            user's configuration directory when None).

    Returns:
        A namespace with `bindings` (loaded, or the defaults), `bindings_path`,
        `preferences` (the Settings screen's values, loaded or the defaults) and
        `preferences_path`, `loadout` (the Loadout screen's perks, saved beside the
        settings), `fonts` ("regular" and "bold") and `textures`.
    """
    from guikit.resources import FontHolder, TextureHolder
    from guikit.text.font import default_font

    from .game import actions, language, perks, settings_apply

    path = actions.bindings_path(config_dir)
    fonts = FontHolder()
    fonts.insert("regular", default_font())
    fonts.insert("bold", default_font(bold=True))
    context = SimpleNamespace(
        bindings=actions.load_bindings(path),
        bindings_path=path,
        fonts=fonts,
        textures=TextureHolder(),
    )
    settings_apply.load_into(context, config_dir)
    context.loadout = perks.load_loadout(context.preferences_path.parent)
    language.load_catalogs(CATALOGS)
    language.apply(context)
    return context


def build_app(
    headless: bool | None = True,
    size: tuple[int, int] | None = None,
    config_dir: str | os.PathLike[str] | None = None,
    *,
    vsync: bool | None = None,
    fps_cap: float | None = None,
) -> Application:
    """The demo's Application, ready to run but not running, showing the title.

    Args:
        headless: True renders offscreen; None does so only when there is no display.
        size: the window size; by default the saved resolution on screen, 1280x720
            offscreen.
        config_dir: where key bindings and settings are kept (see `build_context`).
        vsync: wait for the display's refresh; by default only with a window on
            screen, and only when the saved setting says so.
        fps_cap: the most frames a second when the swap does not wait (0: no cap);
            None: the saved Frame cap setting (by default the display's refresh rate,
            and no cap offscreen).

    Returns:
        The Application; its `.stack` holds the "title" state and its `.context`
        has `bindings`, `bindings_path`, `fonts` and `textures`. An offscreen
        application runs one fixed update per frame, so runs are repeatable.

    Raises:
        guikit.errors.GLUnavailableError: when no window or GL context can be made.
    """
    from guikit.backends.sdl import choose_video_driver

    if choose_video_driver(headless) == "offscreen" and "OpenGL" not in sys.modules:
        # PyOpenGL fixes its platform on import, and Application imports guikit.gl
        # before its window asks for EGL; an offscreen (EGL) context needs it first.
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.app import Application

    from ._layout import states_module
    from .game import settings_apply

    states = states_module()

    context = build_context(config_dir)
    on_screen = choose_video_driver(headless) != "offscreen"
    prefs = context.preferences
    if size is None:
        size = prefs.window_size() if on_screen else (1280, 720)
    wanted_vsync = on_screen if vsync is None else vsync
    app = Application(WINDOW_TITLE, size, headless=headless,
                      vsync=wanted_vsync and prefs.vsync, context=context)
    settings_apply.apply_at_start(app, fps_cap=fps_cap)
    # Offscreen nobody watches the clock: one update per frame makes runs repeatable.
    app.fixed_step_per_frame = app.window.headless
    states.register_states(app.stack)
    app.stack.push(states.TITLE)
    app.stack.apply_pending_changes()
    return app


__all__ = ["WINDOW_TITLE", "build_app", "build_context"]
