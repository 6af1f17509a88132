"""The "howtoplay" state: how a round goes and the controls, as rich text with the keys bound now.

The page is markup (`guikit.RichText`): headings in bold, the orbs in their
colours, and every key and button name filled in from the player's current
bindings, in the theme's accent colour, so a rebound key shows as it is. It
scrolls when the window is short (the wheel, the arrows, Page Up / Down), its
links open Settings and the High Scores, and Back (or Escape, or B) returns to
the menu.
"""

from __future__ import annotations

from typing import Any

from guikit import RichText, ScrollView, VBox
from guikit.actions import UIAction, is_press
from guikit.events import Event
from guikit.i18n import Msg, markup_messages, tr
from guikit.text.markup import escape

from . import look
from .base import ColumnScreen
from .common import weak_callback
from .logic import actions, objective, sound

Action = actions.Action
ROUND_SECONDS = objective.ROUND_SECONDS

TEXT_SIZE = 21
PAGE_SIZE = (760, 420)
"""The page's view at 720 pixels high (the text wraps to its width and scrolls in it)."""


def _hex(color: tuple[float, float, float, float]) -> str:
    return "#" + "".join(f"{round(max(0.0, min(1.0, c)) * 255):02x}" for c in color[:3])


ORB_COLOURS = {"dark": ("#4fd8ff", "#ff5bd6"), "light": ("#00709a", "#b01f8c")}
"""The orbs' cyan and magenta as text on a dark page and on a light one (each reads at a
contrast of 3 or more against its theme's background)."""


def page_kind(colors: Any) -> str:
    """"light" or "dark": the screens' background in the theme (which orb colours read)."""
    top = colors.background_top
    return "light" if 0.2126 * top[0] + 0.7152 * top[1] + 0.0722 * top[2] > 0.5 else "dark"


def page_markup(bindings: Any, accent: tuple[float, float, float, float],
                page: str = "dark", heading_size: int = TEXT_SIZE + 5) -> str:
    """The page's markup in the current language (`page_messages`, joined, as markup)."""
    with markup_messages():
        return "".join(str(piece)
                       for piece in page_messages(bindings, accent, page, heading_size))


def page_messages(bindings: Any, accent: tuple[float, float, float, float],
                  page: str = "dark", heading_size: int = TEXT_SIZE + 5) -> list[str | Msg]:
    """The page as markup messages (a RichText shows them in every language), the keys
    and buttons of `bindings` in the `accent` colour.

    Args:
        bindings: the player's KeyBindings.
        accent: the colour of key and button names.
        page: "dark" or "light": which orb colours read on the page.
        heading_size: the headings' text size in pixels.
    """
    colour = _hex(accent)
    cyan, magenta = ORB_COLOURS[page]

    def key(action: Action) -> str:
        bound = bindings.key_for(action)
        return f"[color={colour}][b]{escape(bound.display_name if bound else '?')}[/b][/color]"

    def button(action: Action) -> str:
        bound = bindings.button_for(action)
        name = bound.display_name if bound is not None else tr("no button")
        return f"[color={colour}][b]{escape(name)}[/b][/color]"

    def accent_text(text: str) -> str:
        return f"[color={colour}][b]{text}[/b][/color]"

    moves = ", ".join(key(action) for action in (Action.MOVE_FORWARD, Action.MOVE_LEFT,
                                                 Action.MOVE_BACK, Action.MOVE_RIGHT))
    parts: list[str | Msg] = [
        Msg("Glowing orbs float among the columns of the arena: fly into them before the "
            "clock runs out ([b]{seconds} seconds[/b]). [color={cyan}][b]Cyan orbs[/b][/color]"
            " are worth 100 points; the three [color={magenta}][b]magenta[/b][/color] ones "
            "are harder to reach and worth 250. Taking every orb ends the round early, with "
            "10 points for each second left.",
            seconds=round(ROUND_SECONDS), cyan=cyan, magenta=magenta),
        "",
        Msg("[b][size={size}]Flying[/size][/b]", size=heading_size),
        Msg("{moves} fly forward, left, back and right; {up} and {down} go up and down. "
            "Drag with a mouse button held to look around (or turn on captured-mouse look "
            "in [url=settings]Settings[/url]). You slide along the columns, the spheres and "
            "the knot instead of passing through.",
            moves=moves, up=key(Action.MOVE_UP), down=key(Action.MOVE_DOWN)),
        "",
        Msg("[b][size={size}]During a round[/size][/b]", size=heading_size),
        Msg("{escape} pauses. {ao} changes the ambient occlusion, {debug} the debug view, "
            "{lights} stops the lights and {panel} opens the tuning panel; {f3} shows the "
            "frame time.",
            escape=accent_text("Escape"), ao=key(Action.NEXT_AO_MODE),
            debug=key(Action.DEBUG_VIEW), lights=key(Action.PAUSE_LIGHTS),
            panel=key(Action.TOGGLE_PANEL), f3=accent_text("F3")),
        "",
        Msg("[b][size={size}]With a controller[/size][/b]", size=heading_size),
        Msg("The left stick (or {forward} {left} {back} {right}) flies, the right stick "
            "looks, {up} and {down} go up and down, {start} pauses; {a} and {b} choose and "
            "go back in the menus.",
            forward=button(Action.MOVE_FORWARD), left=button(Action.MOVE_LEFT),
            back=button(Action.MOVE_BACK), right=button(Action.MOVE_RIGHT),
            up=button(Action.MOVE_UP), down=button(Action.MOVE_DOWN),
            start=accent_text("Start"), a=accent_text("A"), b=accent_text("B")),
        "",
        Msg("Every key and button can be rebound in [url=settings]Settings[/url]. The best "
            "ten rounds go into the [url=highscores]High Scores[/url], with your notes."),
    ]
    joined: list[str | Msg] = []
    for index, part in enumerate(parts):
        if index:
            joined.append("\n")
        joined.append(part)
    return joined


class HowToPlayState(ColumnScreen):
    """The rules and controls page.

    Attributes:
        page: the RichText.
        view: the ScrollView around it.
        back_button: pops the state.
    """

    def build(self) -> None:
        """The heading, the page in its scrolling view, and Back."""
        self.heading = self.add_heading("How to Play", 48)
        self.add_gap(20)
        self.page = RichText("", on_link=self._follow)  # held weakly
        self._sheet = VBox()  # the page with room around it inside the view
        self._sheet.pack(self.page)
        self.view = self.root.pack(ScrollView(self._sheet, size=PAGE_SIZE))
        self.add_gap(20)
        self.container = self.add_buttons([("Back", weak_callback(self._back))])
        self.back_button = self.buttons["Back"]
        self.back_button.grab_focus()

    def _markup(self, height: int) -> list[str | Msg]:
        colors = self.colors
        return page_messages(self.context.bindings, colors.accent, page_kind(colors),
                           look.scaled_text(TEXT_SIZE + 5, height))

    def _follow(self, target: str) -> None:
        sound.play(self.context, "accept")
        self.request_stack_push(target)

    def _back(self) -> None:
        sound.play(self.context, "back")
        self.request_stack_pop()

    def on_activate(self) -> None:
        """Back on top (after Settings): the keys may have been rebound."""
        super().on_activate()
        self.relayout()

    def handle_event(self, event: Event) -> bool:
        """Escape or B goes back; the page's links, its scrolling and Back take the rest."""
        if self.gui.actions.action_for(event) is UIAction.CANCEL and is_press(event):
            self._back()
            return False
        return super().handle_event(event)

    def fit_parts(self, size: tuple[int, int]) -> None:
        """The page: its text, and a view as large as the window leaves it."""
        width, height = size
        self.page.text_size = look.scaled_text(TEXT_SIZE, height)
        self.page.markup = self._markup(height)
        bar = look.scaled(24, height)
        pad = look.scaled(14, height)
        # A window narrower than its margins still gets a page a few words wide (cut off
        # at the window's edge) rather than a negative size.
        view_width = max(bar + pad + 40, min(look.scaled(PAGE_SIZE[0], height),
                                             width - 2 * look.edge_margin(height)))
        view_height = max(look.scaled(120, height),
                          min(look.scaled(PAGE_SIZE[1], height), height - look.scaled(240, height)))
        self._sheet.padding = (pad, pad // 2, 0, pad // 2)
        self.page.width = max(40, view_width - bar - pad)
        # No line cut in half at the bottom of the page as it opens.
        view_height = self.page.whole_lines_height(view_height - pad // 2) + pad // 2
        self.view.size = (view_width, view_height)


__all__ = ["ORB_COLOURS", "HowToPlayState", "page_kind", "page_markup", "page_messages"]
