"""A language switch: one menu in English, German, Arabic and Japanese, the Arabic one mirrored.

Every text on the menu is a `Msg` (or a `PluralMsg`), looked up in the example's own
gettext catalogs (examples/locale, domain ``language_switch``). The Language selector
calls `set_language`: every widget shows its text again in the new language at once,
nothing is rebuilt, and in Arabic the layout mirrors (the captions on the right, the
slider filling from the right, the buttons' row running from the right). Each
language is listed by its own name, so a player who cannot read the current one
still finds theirs.

    python examples/language_switch.py

Up/Down move, Left/Right change the language or the volume, Escape quits.
``--language ar`` chooses a language at start (en, de, ar, ja or pseudo);
``--headless --frames 4 --screenshot shot.png`` runs offscreen. The catalogs are
made with ``python -m guikit.i18n`` (docs/i18n.md):

    python -m guikit.i18n update  --domain language_switch --folder examples/locale
    python -m guikit.i18n compile --domain language_switch --folder examples/locale
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from guikit import Application, Button, Grid, HBox, Label, Panel, Selector, Slider, State, VBox
from guikit.i18n import (
    Msg,
    PluralMsg,
    current_language,
    direction,
    language_name,
    load_catalogs,
    set_language,
)
from guikit.input.events import Event, Key, KeyPressed
from guikit.render.base import Renderer

SIZE = (720, 480)
LOCALE = Path(__file__).resolve().parent / "locale"
LANGUAGES = ("en", "de", "ar", "ja")


class Menu(State):
    """A main menu with a Language row; the selector switches every text live."""

    opaque = True

    def __init__(self, stack: Any, context: Any) -> None:
        super().__init__(stack, context)
        self.root = VBox(anchor="center")
        panel = self.root.pack(Panel(spacing=16, align="stretch"))
        # A Label, not Panel's title: the title is a plain str (it does not follow Msgs).
        panel.pack(Label(Msg("Main Menu"), size=30), align="start")
        buttons = panel.pack(HBox(spacing=10, justify="center"))
        for caption in (Msg("Play"), Msg("Settings"), Msg("Quit")):
            buttons.pack(Button(caption, min_size=(130, 0)))
        grid = panel.pack(Grid(2, spacing=(20, 12), align_x="start", align_y="center"))
        names = {language_name(code): code for code in LANGUAGES}
        self.chooser = Selector(list(names), size=(220, 44),
                                on_change=lambda name: self._switch(names[name]))
        grid.pack(Label(Msg("Language"), size=18))
        grid.pack(self.chooser)
        grid.pack(Label(Msg("Music volume"), size=18))
        grid.pack(Slider(0, 1, 0.7, step=0.05, size=(220, 28)))
        self.orbs = panel.pack(Label(PluralMsg("{n} orb left", "{n} orbs left", 3), size=16))
        self.chooser.grab_focus()

    def choose(self, code: str) -> None:
        """Choose a language as the player would: through the selector (pseudo is not in it)."""
        if code in LANGUAGES:
            self.chooser.value = language_name(code)  # its on_change switches
        else:
            self._switch(code)

    def _switch(self, code: str) -> None:
        set_language(code)  # every widget holding a Msg shows it again, in `code`
        print(f"{current_language()} ({direction()}): {self.orbs.text}")

    def handle_event(self, event: Event) -> bool:
        if isinstance(event, KeyPressed) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        self.root.handle_event(event)
        return False

    def draw(self, renderer: Renderer) -> None:
        self.root.draw(renderer)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--language", choices=(*LANGUAGES, "pseudo"),
                        help="the language to start in")
    parser.add_argument("--headless", action="store_true", help="render offscreen")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame as a PNG")
    args = parser.parse_args(argv)
    load_catalogs(LOCALE, "language_switch")
    with Application("A language switch", SIZE, headless=args.headless or None,
                     fixed_step_per_frame=args.frames is not None) as app:
        app.clear_color = (0.07, 0.08, 0.11, 1.0)
        app.stack.register("menu", Menu)
        app.stack.push("menu")
        app.stack.apply_pending_changes()
        if args.language:
            app.stack.top.choose(args.language)
        app.run(frames=args.frames)
        if args.screenshot and app.is_running:
            app.screenshot(args.screenshot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
