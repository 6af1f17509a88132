"""RichText: layout (wrap points, alignment, inline images, real bold and italic faces),
links by keyboard, mouse and a virtual controller, the reveal and its skip, errors that
never raise at draw, visible-only drawing in a ScrollView, and both renderers agreeing."""

from __future__ import annotations

import numpy as np
import pytest
from gallery_support import draw_with_gl, draw_with_software
from hypothesis import given, settings
from hypothesis import strategies as st
from text_gallery import Gallery, focus_first_link, orb_image

from guikit import Button, NavigationKeys, RichText, ScrollView, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

LOREM = ("Orbs glow among the columns of the arena and the clock runs down while you fly "
         "from one to the next, sliding along the walls, the knot and the pedestal.")


def tap(root, key: Key) -> bool:
    consumed = root.handle_event(KeyPressed(key))
    root.handle_event(KeyReleased(key))
    return consumed


def click(root, x: float, y: float) -> None:
    root.handle_event(MouseMoved(x, y))
    root.handle_event(MouseButtonPressed(x, y))
    root.handle_event(MouseButtonReleased(x, y))


def laid(rich: RichText):
    return rich._layout().block


class CountingRenderer(SoftwareRenderer):
    """The software renderer, counting the text calls widgets make."""

    def __init__(self, theme=None) -> None:
        super().__init__(theme)
        self.texts: list[str] = []

    def text(self, text, position, **options) -> None:  # type: ignore[override]
        self.texts.append(text)
        super().text(text, position, **options)


# -- markup and layout ----------------------------------------------------------------------


def test_markup_and_plain_text() -> None:
    rich = RichText("[b]Hi[/b] [lb]there[rb]")
    assert rich.markup == "[b]Hi[/b] [lb]there[rb]"
    assert rich.plain_text == "Hi [there]"
    rich.markup = "[i]new[/i]"
    assert rich.plain_text == "new" and rich.parse_errors == ()


def test_bold_and_italic_come_from_the_real_font_files() -> None:
    rich = RichText("r [b]b[/b] [i]i[/i] [b][i]bi[/i][/b]")
    fonts = {laid(rich).text[line.offset + piece.start:line.offset + piece.end].strip():
             piece.font.name for line in laid(rich).lines for piece in line.pieces
             if piece.font is not None}
    assert fonts["b"] == "DejaVuSans-Bold.ttf"
    assert fonts["i"] == "DejaVuSans-Oblique.ttf"
    assert fonts["bi"] == "DejaVuSans-BoldOblique.ttf"
    assert fonts["r"] == "DejaVuSans.ttf"
    # [font=default-bold] with [i] still finds the real bold oblique file.
    rich.markup = "[font=default-bold][i]x[/i][/font]"
    assert laid(rich).lines[0].pieces[0].font.name == "DejaVuSans-BoldOblique.ttf"


def test_wrapping_breaks_after_spaces_within_the_width() -> None:
    rich = RichText(f"{LOREM} [b]{LOREM}[/b]", width=220)
    block = laid(rich)
    assert len(block.lines) >= 6
    assert rich.preferred_size == (220, pytest.approx(block.height, abs=1))
    for line in block.lines:
        assert line.width <= 220 + 0.5
    for line in block.lines[1:]:
        assert block.text[line.start - 1] == " "  # a break after a space, never in a word
    rich.width = 400
    assert len(laid(rich).lines) < len(block.lines)


def test_paragraph_alignment_centres_and_right_aligns_within_the_width() -> None:
    rich = RichText("left\n[center]middle[/center][right]end[/right]", width=300)
    left, middle, end = laid(rich).lines
    assert left.x == 0
    assert middle.x == pytest.approx((300 - middle.width) / 2)
    assert end.x == pytest.approx(300 - end.width)


def test_without_a_width_it_wraps_at_the_width_a_layout_gives_it() -> None:
    box = VBox(size=(240, 400), align="stretch")
    rich = box.pack(RichText(LOREM))
    below = box.pack(Button("Below"))
    drawn_text(box)  # the first frame lays out at 240 and asks for the new height
    box.layout()
    assert rich.size[0] == 240
    block = laid(rich)
    assert len(block.lines) > 2 and all(line.width <= 240.5 for line in block.lines)
    assert rich.size[1] == pytest.approx(block.height, abs=1)
    assert below.position[1] >= rich.size[1]
    alone = RichText(LOREM)
    assert len(laid(alone).lines) == 1
    # A max_size wraps from the first layout on.
    capped = RichText(LOREM)
    capped.max_size = (200, 1000)
    assert capped.preferred_size[0] == 200
    assert capped.preferred_size[1] == pytest.approx(laid(capped).height, abs=1)
    assert len(laid(capped).lines) > 2


def test_inline_images_are_sized_to_the_line_or_as_asked() -> None:
    orb = orb_image()  # 32 x 32
    rich = RichText("a [img=orb] b [img=orb width=48] c [img=orb height=10]",
                    images={"orb": orb})
    boxes = laid(rich).boxes
    metrics = rich._style().font.metrics(rich._style().text_size)
    assert [(b.box.width, b.box.height) for b in boxes] == [
        (metrics.box_height, metrics.box_height), (48, 48), (10, 10)]
    line = laid(rich).lines[0]
    assert line.height >= 48  # the tall image makes its line taller
    for placed in boxes:  # each stands on the line, inside its box
        assert line.y <= placed.y and placed.y + placed.box.height <= line.y + line.height + 0.5
    drawn = CountingRenderer()
    drawn.begin_frame(400, 120)
    rich.draw(drawn)
    drawn.end_frame()
    pixels = drawn.read_pixels()
    first = boxes[0]
    centre = pixels[round(first.y + first.box.height / 2), round(first.x + first.box.width / 2)]
    assert centre[0] > 200 and centre[1] < 150, "the orb's magenta is drawn there"


def test_missing_fonts_and_images_are_listed_and_drawn_as_boxes() -> None:
    rich = RichText("x [font=nope]y[/font] [img=ghost] z")
    problems = rich.parse_errors
    assert [(p.offset, "nope" in p.message or "ghost" in p.message) for p in problems] == \
        [(2, True), (22, True)]
    renderer = SoftwareRenderer()
    renderer.begin_frame(200, 60)
    rich.draw(renderer)  # never raises
    renderer.end_frame()
    with pytest.raises(ValueError, match="ghost"):
        RichText("[img=ghost]", strict=True)


def test_strict_markup_raises_naming_the_tag_and_offset() -> None:
    with pytest.raises(ValueError, match=r"\[blink\] at offset 4"):
        RichText("abc [blink]x[/blink]", strict=True)
    rich = RichText("[b]ok[/b]", strict=True)
    with pytest.raises(ValueError, match=r"\[/i\] at offset 2"):
        rich.markup = "a [/i]"
    assert rich.plain_text == "ok"  # a refused markup leaves the old one


_MARKUP = st.lists(st.sampled_from(["[b]", "[/b]", "[i]", "[url=x]", "[/url]", "[center]",
                                    "[/center]", "[color=red]", "[/color]", "[", "]", "\n",
                                    "word ", "[img=q]", "[size=40]", "[/size]", "[zz]",
                                    "[wave]", "[/wave]", "[shake]", "[fade]", "[/fade]",
                                    "\u0634\u0643\u0631\u0627 ", "\u65e5\u672c\u8a9e"]),
                   max_size=24).map("".join)


@settings(max_examples=60, deadline=None)
@given(_MARKUP, st.integers(-1, 40), st.sampled_from([None, 90.0, 300.0]))
def test_any_markup_draws_without_raising(markup: str, shown: int, width: float | None) -> None:
    rich = RichText(markup, width=width, visible_characters=shown)
    box = VBox(padding=4)
    box.pack(rich)
    renderer = SoftwareRenderer()
    renderer.begin_frame(320, 200)
    box.draw(renderer)
    renderer.end_frame()
    for error in rich.parse_errors:
        assert error.offset < max(1, len(markup))


# -- links ----------------------------------------------------------------------------------


def link_screen(followed: list[str]) -> tuple[VBox, Button, RichText, Button]:
    root = VBox(spacing=10, padding=10)
    above = root.pack(Button("Above"))
    rich = root.pack(RichText("Read [url=rules]the rules[/url], then\n[url=play]play[/url].",
                              width=300, on_link=followed.append))
    below = root.pack(Button("Below"))
    root.layout()
    above.grab_focus()
    return root, above, rich, below


def test_links_are_reached_by_tab_and_the_arrows_and_followed_by_return() -> None:
    followed: list[str] = []
    root, above, rich, below = link_screen(followed)
    first, second = rich.children[1], rich.children[2]
    tap(root, Key.TAB)
    assert root.focused is first
    tap(root, Key.RETURN)
    assert followed == ["rules"]
    tap(root, Key.TAB)
    assert root.focused is second
    tap(root, Key.TAB)
    assert root.focused is below
    tap(root, Key.UP)
    assert root.focused is second
    tap(root, Key.UP)
    assert root.focused is first
    tap(root, Key.UP)
    assert root.focused is above
    tap(root, Key.DOWN)
    tap(root, Key.DOWN)
    tap(root, Key.RETURN)
    assert followed == ["rules", "play"]


def test_the_mouse_hovers_and_clicks_links_on_their_text_only() -> None:
    followed: list[str] = []
    root, _above, rich, _below = link_screen(followed)
    first = rich.children[1]
    ox, oy = rich.absolute_position
    rx, ry, rw, rh = first.rects[0]
    root.handle_event(MouseMoved(ox + rx + rw / 2, oy + ry + rh / 2))
    assert first.hovered
    click(root, ox + rx + rw / 2, oy + ry + rh / 2)
    assert followed == ["rules"]
    click(root, ox + 2, oy + ry + rh / 2)  # "Read": not the link
    assert followed == ["rules"]
    root.handle_event(MouseMoved(ox + 2, oy + ry + rh / 2))
    assert not first.hovered


def test_a_link_wrapped_over_two_lines_is_hit_on_both_and_nowhere_between() -> None:
    followed: list[str] = []
    root = VBox(padding=10)
    rich = root.pack(RichText("Some words first and then [url=long]a long link that wraps "
                              "onto the next line[/url] after it", width=260,
                              on_link=followed.append))
    root.layout()
    link = rich.children[1]
    assert len(link.rects) >= 2
    ox, oy = rich.absolute_position
    for rx, ry, _rw, rh in link.rects:
        click(root, ox + rx + 3, oy + ry + rh / 2)
    assert followed == ["long"] * len(link.rects)
    first = link.rects[0]
    click(root, ox + 2, oy + first[1] + first[3] / 2)  # "Some": inside the box, not the link
    last = link.rects[-1]
    click(root, ox + last[0] + last[2] + 20, oy + last[1] + last[3] / 2)  # "after it"
    assert followed == ["long"] * len(link.rects)


def test_a_wrapped_link_s_fragments_are_its_text_on_each_line() -> None:
    root = VBox(padding=10)
    rich = root.pack(RichText("Some words first and then [url=long]a long link that wraps "
                              "onto the next line[/url] after it", width=260))
    root.layout()
    link = rich.children[1]
    x, y = link.position
    width, height = link.size
    assert len(link.fragments) == len(link.rects) >= 2
    for (fx, fy, fw, fh), (rx, ry, rw, rh) in zip(link.fragments, link.rects, strict=True):
        assert (fx + x, fy + y, fw, fh) == (rx, ry, rw, rh)
        assert fx >= 0 and fx + fw <= width + 0.5
        assert fy >= 0 and fy + fh <= height + 0.5
    covered = sum(fw * fh for _fx, _fy, fw, fh in link.fragments)
    assert covered < 0.8 * width * height  # not the union box: the words between are not it
    assert rich.fragments == ((0.0, 0.0, *rich.size),)  # a widget covers all of its box


def test_a_virtual_controller_reaches_and_follows_links() -> None:
    from guikit.backends.sdl import SDLWindow
    from guikit.testing import VirtualController

    followed: list[str] = []
    root, _above, rich, _below = link_screen(followed)
    window = SDLWindow("links", (64, 64), headless=True, vsync=False)
    kinds = (ControllerButtonPressed, ControllerButtonReleased)
    try:
        window.poll_events()
        with VirtualController("pysdl2") as pad:
            window.poll_events()
            for button in (ControllerButton.DPAD_DOWN, ControllerButton.DPAD_DOWN,
                           ControllerButton.A):
                for change in (pad.press, pad.release):  # SDL reads a virtual pad's state
                    change(button)
                    for event in window.poll_events():
                        if isinstance(event, kinds):
                            root.handle_event(event)
            assert root.focused is rich.children[2]
    finally:
        window.close()
    assert followed == ["play"]


def test_the_focused_and_hovered_links_look_different() -> None:
    theme = Theme.builtin("default")
    followed: list[str] = []
    root, _above, rich, _below = link_screen(followed)
    first = rich.children[1]
    x, y = (round(v) for v in rich.absolute_position)
    rx, ry, rw, rh = (round(v) for v in first.rects[0])
    size = (400, 200)

    def cell() -> np.ndarray:
        pixels = draw_with_software(theme, root, size)
        return pixels[y + ry:y + ry + rh, x + rx:x + rx + rw, :3].astype(int)

    normal = cell()
    root.keys = NavigationKeys(hover_focus=False)  # hover only highlights
    root.handle_event(MouseMoved(x + rx + rw / 2, y + ry + rh / 2))
    assert first.hovered and not first.is_selected
    hovered = cell()
    first.grab_focus()
    focused = cell()
    fill = np.array([246, 189, 74])  # the default theme's link_focus_fill
    assert (np.abs(focused - fill).max(axis=2) < 10).mean() > 0.5
    assert (np.abs(normal - fill).max(axis=2) < 10).mean() < 0.2
    hover = np.array([255, 226, 163])  # link_hover: the text turns light
    assert (np.abs(hovered - hover).max(axis=2) < 30).sum() > \
        2 * (np.abs(normal - hover).max(axis=2) < 30).sum()


# -- reveal ---------------------------------------------------------------------------------


def drawn_text(widget, size=(400, 200)) -> str:
    renderer = CountingRenderer()
    renderer.begin_frame(*size)
    widget.draw(renderer)
    renderer.end_frame()
    return "".join(renderer.texts)


def test_visible_characters_limits_what_is_drawn() -> None:
    root = VBox()
    rich = root.pack(RichText("Hello [b]brave[/b] world", visible_characters=8))
    assert rich.visible_characters == 8 and rich.revealing
    shown = drawn_text(root)
    assert "Hello " in shown and "world" not in shown
    rich.visible_characters = -1
    assert rich.visible_characters == -1 and not rich.revealing
    assert "world" in drawn_text(root)


def test_a_click_or_return_skips_the_reveal_and_follows_no_link() -> None:
    followed: list[str] = []
    done: list[bool] = []
    root = VBox(padding=10)
    rich = root.pack(RichText("[url=x]link[/url] and a long line to reveal", width=300,
                              visible_characters=6, on_link=followed.append,
                              on_revealed=lambda: done.append(True)))
    root.layout()
    # While it reveals, the text itself takes the focus (so Return and A reach it).
    assert root.focused is rich.children[0]
    tap(root, Key.RETURN)
    assert not rich.revealing and done == [True] and followed == []
    rich.visible_characters = 6
    link = rich.children[1]
    link.grab_focus()
    tap(root, Key.RETURN)  # on a revealed link, Return still skips first
    assert not rich.revealing and followed == []
    tap(root, Key.RETURN)
    assert followed == ["x"]
    rich.visible_characters = 3
    ox, oy = rich.absolute_position
    click(root, ox + 200, oy + 5)
    assert not rich.revealing and done == [True, True, True]


def test_the_reveal_advances_on_the_roots_time_and_only_while_it_reveals() -> None:
    done: list[bool] = []
    box = VBox()
    rich = box.pack(RichText("Hello brave world", reveal_speed=10,
                             on_revealed=lambda: done.append(True)))
    assert rich.visible_characters == 0 and rich.revealing
    box.root.update(0.5)
    assert rich.visible_characters == 5
    assert "Hello" in drawn_text(box) and "brave" not in drawn_text(box)
    box.root.update(0.6)
    assert rich.visible_characters == 11
    box.root.update(10.0)
    assert not rich.revealing and done == [True]
    # Done: it asks for no more time, and new markup reveals from its start again.
    assert not box.root._tickers
    rich.markup = "Again"
    assert rich.visible_characters == 0
    box.root.update(0.2)
    assert rich.visible_characters == 2


def test_a_text_moved_to_another_tree_takes_that_trees_time() -> None:
    first, second = VBox(), VBox()
    rich = first.pack(RichText("Hello brave world", reveal_speed=10))
    first.root.update(0.3)
    assert rich.visible_characters == 3
    first.remove(rich)
    second.pack(rich)
    drawn_text(second)  # drawn in its new tree: it asks that tree for time
    first.root.update(1.0)
    assert rich.visible_characters == 3
    second.root.update(0.4)
    assert rich.visible_characters == 7


def test_unrevealed_links_cannot_take_the_focus() -> None:
    root = VBox()
    rich = root.pack(RichText("ab [url=x]cd[/url]", visible_characters=2))
    link = rich.children[1]
    assert not link.can_be_selected
    rich.visible_characters = 4
    assert link.can_be_selected


# -- long texts -----------------------------------------------------------------------------


def credits(lines: int = 2000) -> str:
    return "\n".join(f"[center]Person number {i}[/center]" if i % 3 else
                     f"[b]Department {i // 3}[/b]" for i in range(lines))


def test_a_long_text_in_a_scroll_view_draws_only_the_lines_near_the_view() -> None:
    rich = RichText(credits(), width=300)
    view = ScrollView(rich, size=(320, 240))
    root = VBox()
    root.pack(view)
    root.layout()
    assert len(laid(rich).lines) == 2000
    renderer = CountingRenderer()

    def frame() -> str:
        renderer.texts.clear()
        renderer.begin_frame(400, 300)
        root.draw(renderer)
        renderer.end_frame()
        return "".join(renderer.texts)

    first = frame()
    pitch = laid(rich).lines[1].y - laid(rich).lines[0].y
    shown = 240 / pitch
    assert "Person number 1" in first and "Department 100" not in first
    # The view and a view's height each way: a few dozen lines of 2,000.
    assert len(first.split("Person")) < 4 * shown
    assert frame() == ""  # retained: nothing changed, nothing is drawn again
    view.scroll_by(pitch * 3)  # within what was drawn: replayed, not drawn again
    assert frame() == ""
    view.scroll_offset = pitch * 1500
    far = frame()
    assert "Person number 1501" in far and "Department 0" not in far
    assert len(far.split("Person")) < 4 * shown


# -- pixels ---------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["default", "light"])
def test_gl_and_software_draw_the_gallery_within_two_levels(gl_context, name: str) -> None:
    theme = Theme.builtin(name)
    gallery = Gallery()
    focus_first_link(gallery)
    size = (600, 470)
    gl_pixels = draw_with_gl(theme, gallery, size)
    software = draw_with_software(theme, gallery, size)
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    # Text was drawn: the rich text's panel holds many text-coloured pixels.
    background = np.round(np.array(theme.background[:3]) * 255)
    ink = np.abs(gl_pixels[60:250, 30:570, :3] - background).max(axis=2) > 60
    assert ink.mean() > 0.05


def test_screen_readers_get_the_text_and_each_link() -> None:
    from guikit.accessibility.describe import describe

    followed: list[str] = []
    _root, _above, rich, _below = link_screen(followed)
    info = describe(rich)
    assert info.role == "LABEL" and info.value == rich.plain_text
    links = [describe(child) for child in info.children]
    assert [(link.role, link.name, link.description) for link in links] == \
        [("LINK", "the rules", "rules"), ("LINK", "play", "play")]


@pytest.mark.parametrize("shown", [0, 3, 8, 11, 17, 24, 30])
def test_the_gl_reveal_draws_the_shown_clusters_where_the_whole_text_has_them(
        gl_context, shown: int) -> None:
    # The line being typed is recorded whole once and cut per frame: what it shows must
    # be exactly the whole text's pixels left of the reveal, and nothing right of it.
    theme = Theme.default()
    markup = "Hello [b]brave[/b] [color=#ff4040]new[/color] world of typed text"
    whole = draw_with_gl(theme, RichText(markup, width=180), (200, 80))
    rich = RichText(markup, width=180, visible_characters=shown)
    part = draw_with_gl(theme, rich, (200, 80))
    block = laid(rich)
    for line in block.lines:
        top, bottom = int(line.y), int(line.y + line.height)
        if line.end <= shown:
            assert np.array_equal(part[top:bottom], whole[top:bottom])
            continue
        edge = min((c[0] for c in line.clusters() if c[2] >= shown), default=line.x)
        left = max(0, int(edge) - 1)
        assert np.array_equal(part[top:bottom, :left], whole[top:bottom, :left])
        right = part[top:bottom, int(edge) + 2:]
        assert (right == part[0, -1]).all(), "nothing past the reveal is drawn"


@pytest.mark.parametrize("markup", ["مرحبا [b]بالعالم[/b] الجميل hello 123",
                                    "日本語のテキスト [i]と[/i] English mixed"])
def test_a_partly_revealed_arabic_or_japanese_line_shows_the_whole_lines_glyphs(
        gl_context, markup: str) -> None:
    # The typed line is cut from the whole line's quads: a half-typed Arabic word keeps
    # its joined forms and places (re-shaping the typed part, before, changed 50-340 of
    # its pixels); only the few pixels a hidden neighbour's glyph overlaps may differ.
    theme = Theme.default()
    whole = draw_with_gl(theme, RichText(markup, width=280), (300, 100))
    for shown in (2, 5, 9, 12, 19):
        part = draw_with_gl(theme, RichText(markup, width=280, visible_characters=shown),
                            (300, 100))
        drawn = (part != part[0, -1]).any(axis=2)
        assert drawn.sum() > 30
        assert ((part != whole).any(axis=2) & drawn).sum() <= 8
