"""How the demo's screens look: colours, the background, text, and their layout columns.

Screens are designed at 720 pixels high and scale with the window's height,
so the menus keep their proportions at any size.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import weakref
from collections.abc import Callable, Iterable, Sequence
from typing import Any

from guikit import Button, Dialog, Label, VBox, i18n
from guikit.gui.weak import weak_ref_callable
from guikit.i18n import Msg
from guikit.theme import Color, fields
from guikit.theme.style import Style

logger = logging.getLogger(__name__)

DESIGN_HEIGHT = 720
MAX_SCALE = 8.0
"""The most the screens grow (a 5760-pixel-high window): text designed at up to
128 pixels then stays within the 1..1024 pixels a font can rasterise, however
tall the window."""
MAX_TEXT_SIZE = 1024
DEFAULT_SIZE = (1280, 720)
MENU_BUTTON = (300, 52)

FORWARD = "slide_left"
BACK = "slide_right"
SLIDE_SECONDS = 0.22
FADE_SECONDS = 0.25
"""The screens' transitions (guikit.transitions): a screen further in slides in from the
right and slides back out to the right; the game and its pause fade."""

TITLE_COLOR: Color = (1.0, 1.0, 1.0, 1.0)
ACCENT_COLOR: Color = (0.98, 0.76, 0.35, 1.0)
SUBTLE_COLOR: Color = (0.66, 0.71, 0.80, 1.0)
PANEL_COLOR: Color = (0.02, 0.03, 0.06, 0.45)
BACKGROUND_TOP: Color = (0.05, 0.07, 0.12, 1.0)
BACKGROUND_BOTTOM: Color = (0.16, 0.13, 0.24, 1.0)
GRADIENT_BANDS = 90
"""The colours above are the built-in ones: a theme's [demo] section replaces them
(`DemoStyle`); a theme without one is drawn with these, said once in the log."""


@dataclasses.dataclass(frozen=True, eq=False)
class DemoStyle(Style):
    """Every colour the demo draws itself, read from a theme's [demo] section.

    Both bundled themes carry one (and list it in [theme] app_sections, so a program
    without the demo still loads them). What a theme leaves out is the built-in
    dark look. Colours are straight-alpha, as everywhere in a theme.
    """

    section = "demo"

    background_top: Color = fields.color(BACKGROUND_TOP)
    """The screens' gradient, at the top."""
    background_bottom: Color = fields.color(BACKGROUND_BOTTOM)
    """... and at the bottom."""
    heading: Color = fields.color(TITLE_COLOR)
    """Headings, scores, the names in the table."""
    accent: Color = fields.color(ACCENT_COLOR)
    """The title's prompt, scores, readouts, notices, the row just added."""
    subtle: Color = fields.color(SUBTLE_COLOR)
    """Subtitles, setting names, hint lines, details."""
    page: Color = fields.color(PANEL_COLOR)
    """Behind a Settings page."""
    overlay: Color = fields.color((0.0, 0.0, 0.0, 150 / 255))
    """The veil of the pause screen over the frozen game (the book's black at alpha 150)."""
    key: Color = fields.color(ACCENT_COLOR)
    """A key in the Controls list."""
    gamepad: Color = fields.color(SUBTLE_COLOR)
    """A gamepad button in the Controls list."""
    hud_panel: Color = fields.color((0.02, 0.03, 0.06, 0.55))
    """The HUD's panels over the 3D view (translucent: the view shows through)."""
    hud_text: Color = fields.color(TITLE_COLOR)
    """The score and the time."""
    hud_accent: Color = fields.color(ACCENT_COLOR)
    """The orb count, the "+100" flash, the readout's first line."""
    hud_subtle: Color = fields.color(SUBTLE_COLOR)
    """The hint line."""
    low_time: Color = fields.color((1.0, 0.42, 0.30, 1.0))
    """The time in its last ten seconds."""
    crosshair: Color = fields.color((1.0, 1.0, 1.0, 0.9))
    """The crosshair's bars."""
    crosshair_outline: Color = fields.color((0.0, 0.0, 0.0, 0.55))
    """The dark edge that keeps the crosshair visible against the bright sky."""
    pointer: Color = fields.color((0.35, 0.95, 1.0, 0.95))
    """The arrow at the window's edge toward the nearest orb."""


_told_missing: set[str] = set()
_bad: dict[int, DemoStyle] = {}
_builtin: list[DemoStyle] = []


def builtin_colors() -> DemoStyle:
    """The demo's built-in colours (what a theme without a [demo] section gets)."""
    if not _builtin:
        from guikit.theme import Theme

        _builtin.append(Theme.from_tables({}, file="<built-in>").style(DemoStyle))
    return _builtin[0]


def style_of(theme: Any) -> DemoStyle:
    """The demo's colours in `theme`: its [demo] section, else the built-in ones.

    A theme with no [demo] section (or a bad one) is said once in the log, by file.
    """
    from guikit.theme import ThemeError

    if id(theme) in _bad:
        return _bad[id(theme)]
    source = str(getattr(theme, "source", "?"))
    if "demo" not in getattr(theme, "tables", {}) and source not in _told_missing:
        _told_missing.add(source)
        logger.warning("theme %s has no [demo] section; the demo draws its built-in colours "
                       "(see docs/themes.md)", source)
    try:
        return theme.style(DemoStyle)
    except (ThemeError, ValueError, KeyError) as error:
        if source not in _told_missing:
            _told_missing.add(source)
            logger.warning("theme %s: bad [demo] section (%s); the demo draws its built-in "
                           "colours", source, " ".join(str(error).split()))
        _bad[id(theme)] = builtin_colors()
        return _bad[id(theme)]


def theme(context: Any) -> Any:
    """The theme the game is drawn with: the application's, else guikit's default.

    `--theme` and a watched theme file set the application renderer's theme; a
    context without an application may carry its own ``context.theme``.
    """
    app = getattr(context, "app", None)
    current = getattr(getattr(app, "renderer", None), "theme", None) or \
        getattr(context, "theme", None)
    if current is None:
        from guikit.theme import Theme

        return Theme.default()
    return current


def colors(context: Any) -> DemoStyle:
    """The demo's colours in the theme drawn now (`style_of` of `theme`)."""
    return style_of(theme(context))


_roles: weakref.WeakKeyDictionary[Any, str] = weakref.WeakKeyDictionary()


def paint(style: DemoStyle, *roots: Any) -> DemoStyle:
    """Give every label made by `heading` (or `role`) under `roots` its colour in `style`."""
    stack = list(roots)
    while stack:
        node = stack.pop()
        role = _roles.get(node)
        if role is not None:
            node.color = getattr(style, role)
        stack.extend(getattr(node, "children", ()) or ())
    return style


def role(label: Any, name: str) -> Any:
    """Mark `label` to be drawn in the theme's `name` colour (see `DemoStyle`); returns it."""
    if name not in _COLOR_NAMES:
        raise ValueError(f"no demo colour {name!r} (known: {', '.join(sorted(_COLOR_NAMES))})")
    _roles[label] = name
    return label


_COLOR_NAMES = frozenset(f.name for f in dataclasses.fields(DemoStyle))


def screen_size(context: Any) -> tuple[int, int]:
    """The framebuffer size the Application keeps in the context, or 1280 x 720."""
    width, height = getattr(context, "window_size", None) or DEFAULT_SIZE
    return max(1, int(width)), max(1, int(height))


def scaled(value: float, height: int) -> int:
    """`value` designed at 720 pixels high, for a screen `height` pixels high.

    Every screen's sizes come through here, so this is where they are bounded:
    the scale stops growing at `MAX_SCALE`, and the result is at least 1. The player's
    UI scale (the Accessibility tab's) multiplies it.
    """
    scale = min(max(height, 1) / DESIGN_HEIGHT, MAX_SCALE) * size_growth(height)
    return max(1, round(value * scale))


def text_size(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled like `scaled` and by the player's
    text size (large text only up to `LARGE_TEXT`), within 1..1024."""
    scale = min(max(height, 1) / DESIGN_HEIGHT, MAX_SCALE)
    return min(max(1, round(value * scale * text_growth(value, height))),
               MAX_TEXT_SIZE)


MIN_SCALE = 0.5
"""The least the theme and a Screen's sizes shrink: the theme's 18-pixel text then meets
`MIN_TEXT_SIZE`, and boxes, paddings and tracks keep their proportions to that text."""

LARGE_TEXT = 40
"""Text designed at this size or more (headings, the title) grows with the player's UI
scale and text size only up to this size: it is large already, and grown further a
heading would leave the window."""


def user_scales() -> tuple[float, float]:
    """(UI scale, text scale) the player chose in the Accessibility tab (1, 1 by default)."""
    from .logic import assist

    return assist.scales()


def _natural(height: int) -> float:
    return min(max(height, 1) / DESIGN_HEIGHT, MAX_SCALE)


def _floored(factor: float) -> float:
    return round(max(MIN_SCALE, factor) * 40) / 40


def theme_scale(height: int) -> float:
    """The factor a screen `height` pixels high draws its theme at (1 at 720, times the
    player's UI scale), in steps of 1/40, at least `MIN_SCALE`.

    The UI scale multiplies the window's own factor before the legibility floor: a tiny
    window, already drawn larger than its height asks, grows only by what the floor leaves.
    """
    return _floored(_natural(height) * user_scales()[0])


def size_growth(height: int) -> float:
    """How much the player's UI scale grows the sizes at a window `height` high (1: none)."""
    return theme_scale(height) / _floored(_natural(height))


def text_factor(height: int) -> float:
    """What the player's text size multiplies the theme's text by at a window `height`
    high, on top of `theme_scale` (the floor absorbs it in a tiny window, as it does the
    UI scale)."""
    ui, text = user_scales()
    return round(max(_natural(height) * ui * text, MIN_SCALE) / theme_scale(height), 2)


def theme_text_factor(height: int, body: float) -> float:
    """`text_factor` for the theme's text, whose body text (`body` px, the theme's [font]
    size) grows with the player's scales only up to `LARGE_TEXT`, as the demo's own text
    does (`text_growth`): at UI and text 200% the tabs, buttons and dialogs were drawn at
    four times their size (72 px at 720), nearly twice the screens' headings, and a
    Settings page then had room for one row. Never less than 1 for a text size above
    100%: the cap stops the growth, it does not undo the UI scale's."""
    factor = text_factor(height)
    return min(factor, round(max(1.0, text_growth(body, height) / size_growth(height)), 2))


def text_growth(value: float, height: int) -> float:
    """How much the player's scales grow text designed at `value` px (see `LARGE_TEXT`)."""
    total = size_growth(height) * text_factor(height)
    return min(total, max(1.0, LARGE_TEXT / max(value, 1e-9)))


def theme_text(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled as a screen's theme is (floored at
    `MIN_SCALE`, the player's text size too), within `MIN_TEXT_SIZE`..`MAX_TEXT_SIZE`."""
    size = round(value * _floored(_natural(height)) * text_growth(value, height))
    return min(max(MIN_TEXT_SIZE, size), MAX_TEXT_SIZE)


def scaled_size(size: tuple[float, float], height: int) -> tuple[int, int]:
    """A (width, height) designed at 720 pixels high, scaled like `scaled`."""
    return scaled(size[0], height), scaled(size[1], height)


def draw_background(renderer: Any, width: int, height: int,
                    style: DemoStyle | None = None) -> None:
    """The theme's vertical gradient (the built-in one: navy at the top to plum at the bottom).

    Its bands are recorded once per renderer, size and colours and replayed each frame:
    ninety fills a frame were most of an idle menu's Python time.
    """
    if style is None:
        style = style_of(renderer.theme) if getattr(renderer, "theme", None) is not None \
            else builtin_colors()
    key = (renderer.cache_key, width, height, style.background_top, style.background_bottom)
    cached = _gradients.get(renderer)
    if cached is None or cached[0] != key:
        renderer.begin_recording()
        try:
            _gradient(renderer, width, height, style)
        finally:
            cached = (key, renderer.end_recording())
        _gradients[renderer] = cached
    renderer.replay(cached[1])


_gradients: weakref.WeakKeyDictionary[Any, tuple[Any, Any]] = weakref.WeakKeyDictionary()


def _gradient(renderer: Any, width: int, height: int, style: DemoStyle) -> None:
    top, bottom = style.background_top, style.background_bottom
    for band in range(GRADIENT_BANDS):
        t = band / (GRADIENT_BANDS - 1)
        color = tuple(a + (b - a) * t for a, b in zip(top, bottom, strict=True))
        y0 = round(band * height / GRADIENT_BANDS)
        y1 = round((band + 1) * height / GRADIENT_BANDS)
        renderer.fill_rect((0, y0, width, y1 - y0), color)


def font(context: Any, bold: bool = False) -> Any:
    """The demo's "regular" or "bold" font from `context.fonts`, else guikit's default."""
    name = "bold" if bold else "regular"
    fonts = getattr(context, "fonts", None)
    if fonts is not None and name in fonts:
        return fonts.get(name)
    from guikit.text.font import default_font

    return default_font(bold=bold)


MIN_TEXT_SIZE = 9
"""Text never gets smaller than this, however small the window (320 x 180 stays legible)."""


def scaled_text(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled like `text_size`, within
    MIN_TEXT_SIZE..MAX_TEXT_SIZE."""
    return min(max(MIN_TEXT_SIZE, text_size(value, height)), MAX_TEXT_SIZE)


def heading(context: Any, text: str | Msg, *, color: str = "heading", bold: bool = True) -> Label:
    """A heading label in the demo's font, in the theme's `color` (a `DemoStyle` colour name).

    Its colour follows the theme: `paint` sets it (a DemoScreen paints at every layout)."""
    label = Label(text, font=font(context, bold=bold), color=getattr(builtin_colors(), color))
    return role(label, color)


def edge_margin(height: int) -> int:
    """The room a screen keeps from the window's edges: 12 design pixels, at least 3."""
    return max(3, scaled(12, height))


def edge_gap(height: int) -> int:
    """The least room anything keeps from the window's edges, whatever the player's UI
    scale: half of `edge_margin` at a UI scale of 100% (what the HUD's hint line keeps),
    at least 2. A small UI does not make the window's edge cut less: a panel hugging it
    reads as cut off at any scale (`guikit.screencheck.default_margin`)."""
    return max(2, round(12 * _natural(height)) // 2)


_wrapped: weakref.WeakKeyDictionary[Any, tuple[Any, str]] = weakref.WeakKeyDictionary()
"""Label -> (the text it was given, the lines `fit_width` broke it into)."""


def fit_width(labels: Iterable[Any], room: float) -> None:
    """Shrink each label's text (down to MIN_TEXT_SIZE) until it is at most `room` pixels
    wide: a longer language (German, pseudo) keeps its words on screen where English had
    room to spare. A line still too wide at the smallest size is broken into lines at its
    spaces; the label keeps its message: the next fit (after a language switch, which
    lays the screen out again) starts from the message again. A window dragged smaller
    than its margins leaves no room: a pixel, not a negative one."""
    room = max(1.0, room)
    for label in labels:
        _unwrap(label)
        while label.preferred_size[0] > room and label.text_size > MIN_TEXT_SIZE:
            label.text_size -= 1
        if label.preferred_size[0] > room and " " in label.text:
            _wrap(label, room)


def _unwrap(label: Any) -> None:
    given, lines = _wrapped.pop(label, (None, ""))
    if given is not None and label.text == lines:  # not given other text since
        label.text = given


def _wrap(label: Any, room: float) -> None:
    given = i18n.live.message_of(label, "text") or label.text
    text, width = label.text, label.preferred_size[0]
    # Lines of about even width (not a full line and a stray word): aim at the share of
    # the width each of the lines needed would take, else at the room.
    count = math.ceil(width / room)
    aim = width / count + 1
    lines = _greedy_lines(label, text, aim)
    while len(lines) > count and aim < room:
        aim = min(room, aim + 8)
        lines = _greedy_lines(label, text, aim)
    label.text = "\n".join(lines)
    _wrapped[label] = (given, label.text)


def _greedy_lines(label: Any, text: str, width: float) -> list[str]:
    """`text` broken at spaces into lines as full as `width` allows (measured in `label`)."""
    words, lines = text.split(" "), []
    line = words.pop(0)
    for word in words:
        label.text = f"{line} {word}"
        if label.preferred_size[0] > width:
            lines.append(line)
            line = word
        else:
            line = label.text
    lines.append(line)
    return lines


def fit_column(screen: VBox, size: tuple[int, int], *, gaps: Iterable[Any] = (),
               boxes: Iterable[VBox] = (),
               area: tuple[float, float, float, float] | None = None) -> None:
    """Lay out a centred screen column so that it fits the window with `edge_margin`.

    A column designed at 720 pixels keeps its proportions down to the height where
    its text stops shrinking (`MIN_TEXT_SIZE`); below that it would run off the
    window, so it gives up, in order: its offset from the centre, the empty gaps
    between its parts (`gaps`: Spacers) and the spacing of its button columns
    (`boxes`) by one factor, the buttons' extra height over what their captions need,
    and last the size of its larger texts (headings, a score) down to MIN_TEXT_SIZE.

    `area` (x, y, width, height), when given, is the room instead of the window less its
    margins: the column is centred in it (vertically; it stays centred across the window)
    and shrinks to its height, as the pause menu fits between the game's HUD panels.
    """
    _width, height = size
    if area is None:
        margin = edge_margin(height)
        room, shift = float(height - 2 * margin), 0.0
    else:
        room, shift = float(area[3]), area[1] + area[3] / 2 - height / 2
    offset = screen.anchor_offset
    screen.anchor_offset = (offset[0], offset[1] + shift)
    screen.window_size = size
    screen.layout()
    if screen.size[1] <= room - 2 * abs(offset[1]):
        return
    screen.anchor_offset = (offset[0], shift)
    gaps, boxes = list(gaps), list(boxes)
    for shrink in (_shrink_gaps_and_spacing, _shrink_spacing, _shrink_buttons):
        screen.layout()
        excess = screen.size[1] - room
        if excess <= 0:
            return
        shrink(gaps, boxes, excess)
    _shrink_texts(screen, room)


def _shrink_texts(screen: VBox, room: float) -> None:
    """The column's largest text a pixel smaller at a time, until the column fits."""
    labels = [child for child in screen.children if isinstance(child, Label)]
    while True:
        screen.layout()
        if screen.size[1] <= room:
            return
        shown = [label for label in labels if label.visible and label.text_size > MIN_TEXT_SIZE]
        if not shown:
            return
        max(shown, key=lambda label: label.text_size).text_size -= 1


def _shrink_gaps_and_spacing(gaps: list[Any], boxes: list[VBox], excess: float) -> None:
    """The gaps and the button columns' spacing by one factor, so that the column keeps
    its rhythm: given up one after the other, a heading would sit on its first button
    while the buttons still stood far apart."""
    spaced = [(box, max(0, len(box.children) - 1)) for box in boxes]
    total = sum(gap.size[1] for gap in gaps) + sum(box.spacing * n for box, n in spaced)
    if total <= 0:
        return
    keep = max(0.0, 1.0 - excess / total)
    for gap in gaps:
        gap.size = (gap.size[0], math.floor(gap.size[1] * keep))
    for box, _count in spaced:
        box.spacing = max(1, math.floor(box.spacing * keep))


def _shrink_spacing(gaps: list[Any], boxes: list[VBox], excess: float) -> None:
    for box in boxes:
        count = max(1, len(box.children) - 1)
        box.spacing = max(1, box.spacing - math.ceil(excess / count / max(1, len(boxes))))


def _shrink_buttons(gaps: list[Any], boxes: list[VBox], excess: float) -> None:
    for box in boxes:
        buttons = [b for b in box.children if isinstance(b, Button)]
        if not buttons:
            continue
        cut = math.ceil(excess / len(buttons) / len(boxes))
        for button in buttons:
            need_height = button.measure(button.layout_theme)[1]
            button.size = (button.size[0], max(need_height, button.size[1] - cut))


def question(title: str, text: str, answers: Sequence[str], *,
             on_choice: Callable[[str], object]) -> Dialog:
    """A Dialog asking `title` with `text`, every part a translated message.

    Args:
        title, text, answers: msgids (marked with N_ where they are defined).
        on_choice: called with the chosen answer's msgid (its English caption), whatever
            the language shown, so callers compare with their constants.
    """
    messages = tuple(Msg(answer) for answer in answers)
    english = dict(zip(messages, answers, strict=True))
    chosen = weak_ref_callable(on_choice)

    def answered(choice: Any) -> None:
        callback = chosen()
        if callback is not None:
            callback(english.get(choice, str(choice)))

    return Dialog(Msg(title), Msg(text), messages, on_choice=answered)


def menu_buttons(context: Any, entries: Iterable[tuple[str | Msg, Any]]) -> VBox:
    """A column of equally wide menu buttons, one per (caption, callback): a str caption is
    a msgid, shown translated."""
    box = VBox(align="stretch")
    for text, callback in entries:
        box.pack(Button(Msg(text) if isinstance(text, str) else text, on_click=callback))
    return box


def fit_menu_buttons(box: VBox, height: int, drawn_with: Any = None, *,
                     room: float | None = None) -> None:
    """Size a `menu_buttons` column for a screen `height` pixels high.

    `drawn_with` is the theme the buttons are drawn with (`theme(context)`), when it is
    not the one their tree measures with: a caption must fit the padding it is drawn
    with (German and Japanese captions need all of the button, English rarely does).
    `room`, when given, is the width the column has (a portrait window is narrower than
    the design's button): the buttons keep within it, a caption wider than it drawn a
    pixel smaller at a time (down to MIN_TEXT_SIZE), as `fit_width` shrinks a label.
    """
    box.spacing = scaled(16, height)
    width, button_height = scaled_size(MENU_BUTTON, height)
    if room is not None:
        width = min(width, max(1, math.floor(room)))
    for button in box.children:
        button.text_size = scaled_text(21, height)
        theme = drawn_with or button.layout_theme
        # The design size, or what the caption needs when the window is tiny.
        need_width, need_height = button.measure(theme)
        while room is not None and need_width > room and button.text_size > MIN_TEXT_SIZE:
            button.text_size -= 1
            need_width, need_height = button.measure(theme)
        button.size = (max(width, need_width), max(button_height, need_height))


__all__ = [
    "ACCENT_COLOR",
    "DEFAULT_SIZE",
    "DESIGN_HEIGHT",
    "LARGE_TEXT",
    "MAX_SCALE",
    "MAX_TEXT_SIZE",
    "MENU_BUTTON",
    "MIN_SCALE",
    "MIN_TEXT_SIZE",
    "PANEL_COLOR",
    "SUBTLE_COLOR",
    "TITLE_COLOR",
    "DemoStyle",
    "builtin_colors",
    "colors",
    "draw_background",
    "edge_gap",
    "edge_margin",
    "fit_column",
    "fit_menu_buttons",
    "fit_width",
    "font",
    "heading",
    "menu_buttons",
    "paint",
    "question",
    "role",
    "scaled",
    "scaled_size",
    "scaled_text",
    "screen_size",
    "size_growth",
    "style_of",
    "text_factor",
    "text_growth",
    "text_size",
    "theme",
    "theme_scale",
    "theme_text",
    "theme_text_factor",
    "user_scales",
]
