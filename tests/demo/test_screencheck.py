"""guikit.screencheck: each rule finds the defect it is for, and a tidy screen passes.

The screens here are small real widget trees, drawn through the probe renderer
(and, for the pixel rules, through the GL renderer), each with one defect of the
kind a player sees: a button flush against the edge, two buttons over each
other, a caption cut by its button, a menu over the HUD, text over text, a text
as pale as what is behind it.
"""

from __future__ import annotations

import pytest

from guikit import Button, Container, Dialog, Label, Panel, ScrollView, VBox
from guikit.screencheck import (
    ProbeRenderer,
    contrast_ratio,
    default_margin,
    edge_problems,
    find_problems,
    layers_of,
    legibility_problems,
)

SIZE = (320, 180)


def look(*roots, size=SIZE, modal=False, below=()):
    """Draw `roots` (one layer, over the `below` layers) and check them."""
    probe = ProbeRenderer(size)
    probe.begin_frame(*size)
    layers = []
    for index, root in enumerate((*below, *roots)):
        root.window_size = size
        probe.layer = "below" if index < len(below) else "screen"
        root.draw(probe)
    for root in below:
        layers += layers_of("below", [root])
    layers += layers_of("screen", list(roots), modal=modal)
    probe.end_frame()
    return find_problems(layers, size, drawn=probe.drawn)


def placed(widget, position, size=None):
    widget.position = position
    if size is not None:
        widget.size = size
    return widget


def test_a_tidy_screen_has_no_problem():
    column = VBox(anchor="center", spacing=8)
    column.pack(Label("Main Menu", size=20))
    column.pack(Button("Play", size=(120, 32)))
    column.pack(Button("Exit", size=(120, 32)))
    assert look(column) == []


def test_a_button_flush_against_the_bottom_edge_reads_as_cut_off():
    root = Container()
    root.pack(placed(Button("Back", size=(100, 30)), (110, SIZE[1] - 30)))
    problems = look(root)
    assert len(problems) == 1
    assert "Button 'Back'" in problems[0]
    assert f"within {default_margin(SIZE)} px of the window's edge" in problems[0]


def test_a_widget_past_the_window_leaves_it():
    root = Container()
    root.pack(placed(Button("Exit", size=(100, 30)), (110, SIZE[1] - 20)))
    assert any("Button 'Exit'" in p and "leaves the window" in p for p in look(root))


def test_two_buttons_over_each_other_overlap():
    root = Container()
    root.pack(placed(Button("A", size=(100, 40)), (20, 20)))
    root.pack(placed(Button("B", size=(100, 40)), (60, 40)))
    problems = look(root)
    assert any("interactive widgets Button 'A'" in p and "Button 'B'" in p for p in problems)


def test_a_wrapped_link_overlaps_only_through_its_text_on_each_line():
    from guikit import RichText
    from guikit.screencheck import overlap_area

    root = VBox(anchor="top_left", padding=10)
    rich = root.pack(RichText("Read [url=a]this[/url], then [url=b]the long link that "
                              "wraps[/url] below", width=200))
    root.window_size = SIZE
    root.layout()
    first, wrapped = rich.children[1:3]
    assert len(first.rects) == 1 and len(wrapped.rects) == 2

    def box(link):
        return (*link.absolute_position, *link.size)

    assert overlap_area(box(first), box(wrapped)) > 1.0  # the union box covers "this"
    assert look(root) == []
    x, y = rich.absolute_position
    lx, ly, lw, lh = wrapped.rects[1]  # over its second line, a button does overlap it
    covered = Container()
    covered.pack(root)
    covered.pack(placed(Button("X", size=(lw, lh)), (x + lx, y + ly)))
    assert any("interactive widgets" in p and "Button 'X'" in p for p in look(covered))


def test_a_caption_wider_than_its_button_is_cut():
    root = Container()
    root.pack(placed(Button("Reset everything to defaults", size=(80, 32)), (20, 20)))
    assert any("text 'Reset everything to defaults'" in p and "cut by its clip" in p
               for p in look(root))


def test_a_label_sticking_out_of_its_panel():
    panel = placed(Panel(padding=2, size=(60, 30)), (20, 20))
    label = panel.pack(Label("much too long for the panel", size=14))
    root = Container()
    root.pack(panel)
    root.layout()
    assert label.size[0] > 60
    assert any("sticks out of its panel" in p for p in look(root))


def test_text_drawn_over_text():
    root = Container()
    root.pack(placed(Label("Score 100", size=16), (20, 20)))
    root.pack(placed(Label("+250", size=16), (40, 24)))
    problems = look(root)
    assert any("text '+250'" in p and "drawn over text 'Score 100'" in p for p in problems)


def test_a_menu_over_the_hud_covers_it_unless_it_is_modal():
    hud = Container()
    hud.pack(placed(Panel(size=(80, 30)), (10, 10)))
    menu = Container()
    menu.pack(placed(Label("Game Paused", size=18), (30, 20)))
    assert any("covers below's Panel" in p for p in look(menu, below=(hud,)))
    assert not any("covers" in p for p in look(menu, below=(hud,), modal=True))


def test_a_heading_beside_a_debug_inset_in_the_view_is_crowded_into_it():
    """A layer may cover the 3D view, but not put its text over or right beside a scene
    rectangle (the pause heading ran into the debug view's inset)."""

    def check(inset):
        game, menu = Container(), Container()
        game.pack(placed(Panel(size=(60, 24)), (8, 8)))
        menu.pack(placed(Label("Game Paused", size=18), (90, 60)))
        probe = ProbeRenderer(SIZE)
        probe.begin_frame(*SIZE)
        for name, root in (("game", game), ("pause", menu)):
            root.window_size = SIZE
            probe.layer = name
            root.draw(probe)
        probe.end_frame()
        layers = [*layers_of("game", [game], scene={"debug view inset": inset}),
                  *layers_of("pause", [menu])]
        return find_problems(layers, SIZE, drawn=probe.drawn)

    probe = ProbeRenderer(SIZE)
    probe.begin_frame(*SIZE)
    placed(Label("Game Paused", size=18), (90, 60)).draw(probe)
    ink_x, _, ink_width, _ = probe.drawn[0].ink
    right = ink_x + ink_width  # where its last letter ends
    over = check((right - 12, 40, 100, 56))
    assert len(over) == 1 and "pause: text 'Game Paused'" in over[0]
    assert "of game's debug view inset" in over[0]
    gap = default_margin(SIZE)
    assert len(check((right + gap - 1, 40, 60, 34))) == 1, "beside it: crowding it"
    assert check((right + gap + 1, 40, 60, 34)) == []
    assert check((10, 120, 60, 34)) == []  # below the heading, clear of it


def test_a_dialog_over_the_screen_is_a_modal_layer_checked_on_its_own():
    screen = VBox(anchor="center")
    screen.pack(Button("Exit", size=(120, 32)))
    screen.window_size = SIZE
    Dialog("Quit the game?", "Your settings are saved.", ("Quit", "Cancel")).open(over=screen)
    layers = layers_of("menu", [screen])
    assert [(layer.name, layer.modal) for layer in layers] == [("menu", False),
                                                                ("menu/popup 1", True)]
    assert {box.name for box in layers[1].boxes} >= {"Button 'Quit'", "Button 'Cancel'"}


def test_rows_scrolled_out_of_a_view_are_not_problems_but_a_row_too_wide_is():
    content = VBox()
    for index in range(20):
        content.pack(Label(f"row {index}", size=14))
    view = placed(ScrollView(content, size=(200, 80)), (40, 40))
    root = Container()
    root.pack(view)
    assert look(root) == []
    content.pack(Label("a row far too wide for the view that shows it", size=14))
    view.scroll_offset = view.max_scroll
    assert any("cut by its clip" in p or "sticks out" in p for p in look(root))


# -- pixels ---------------------------------------------------------------------------------


def _draw(gl_context, root, size=SIZE, background=(0.1, 0.1, 0.15, 1.0)):
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    width, height = size
    probe = ProbeRenderer(size)
    probe.begin_frame(*size)
    root.window_size = size
    root.draw(probe)
    with Texture2D(width, height, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        target.clear(background)
        renderer.begin_frame(width, height)
        root.draw(renderer)
        renderer.end_frame()
        frame = target.read()
        target.clear(background)
        reference = target.read()
    return frame, reference, probe.drawn


def test_pixels_in_the_edge_band_are_found(gl_context):
    root = Container()
    root.pack(placed(Button("Back", size=(100, 30)), (110, SIZE[1] - 31)))
    frame, reference, _ = _draw(gl_context, root)
    problems = edge_problems(frame, reference, default_margin(SIZE))
    assert len(problems) == 1 and "bottom edge" in problems[0]
    root.children[0].position = (110, 100)
    frame, reference, _ = _draw(gl_context, root)
    assert edge_problems(frame, reference, default_margin(SIZE)) == []


def test_pale_text_on_a_pale_background_does_not_read(gl_context):
    root = Container()
    root.pack(placed(Label("faint", size=20, color=(0.85, 0.85, 0.88, 1.0)), (20, 20)))
    frame, _, drawn = _draw(gl_context, root, background=(0.93, 0.94, 0.96, 1.0))
    problems = legibility_problems(frame, drawn)
    assert len(problems) == 1 and "contrast" in problems[0]
    frame, _, drawn = _draw(gl_context, root, background=(0.05, 0.05, 0.08, 1.0))
    assert legibility_problems(frame, drawn) == []


def test_text_hidden_under_a_panel_drawn_later_is_not_seen(gl_context):
    root = Container()
    root.pack(placed(Label("hidden", size=20, color=(1.0, 1.0, 1.0, 1.0)), (20, 20)))
    root.pack(placed(Panel(size=(120, 60)), (10, 10)))
    frame, _, drawn = _draw(gl_context, root)
    assert any("not seen in its colour" in p for p in legibility_problems(frame, drawn))


def test_a_line_a_view_shows_only_the_room_above_its_letters_of_is_not_judged(gl_context):
    # A scroll view's bottom edge can leave a strip of a line's box showing, above its
    # glyphs (Noto Sans CJK's ascender has room over the kanji): no ink to look for there.
    content = VBox()
    for _ in range(8):
        content.pack(Label("飛行する", size=16, color=(1.0, 1.0, 1.0, 1.0)))
    view = placed(ScrollView(content, size=(200, 80)), (40, 40))
    root = Container()
    root.pack(view)
    _, _, drawn = _draw(gl_context, root)
    cut = next(item for item in drawn if item.kind == "text" and item.rect[1] > 120)
    assert cut.ink is not None and cut.ink[1] - cut.rect[1] >= 2  # room above the ink
    view.scroll_offset = cut.rect[1] - 118  # two rows of its box show at the bottom
    frame, _, drawn = _draw(gl_context, root)
    shown = [item for item in drawn if item.kind == "text" and item.clip is not None
             and 118 <= item.rect[1] < 120]
    assert len(shown) == 1 and shown[0].rect[1] + 2 == shown[0].clip[1] + shown[0].clip[3]
    assert legibility_problems(frame, drawn) == []
    view.scroll_offset = 0.0  # a line whose glyphs show is still judged: covered, it is found
    root.pack(placed(Panel(size=(200, 30)), (40, 40)))
    frame, _, drawn = _draw(gl_context, root)
    assert any("not seen in its colour" in p for p in legibility_problems(frame, drawn))


@pytest.mark.parametrize(("a", "b", "ratio"), [((0, 0, 0), (255, 255, 255), 21.0),
                                               ((255, 255, 255), (255, 255, 255), 1.0)])
def test_contrast_ratio_is_wcag_s(a, b, ratio):
    assert contrast_ratio(a, b) == pytest.approx(ratio, abs=0.01)
