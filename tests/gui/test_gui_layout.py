"""Layout: preferred sizes, VBox/HBox/Grid placement for each align, anchoring, re-layout."""

from __future__ import annotations

import pytest

from guikit import Button, Container, Grid, HBox, Label, VBox
from guikit.events import KeyPressed, MouseMoved, Resized
from guikit.text import default_font
from guikit.theme import Theme


class Counting(VBox):
    """A VBox that counts how often it arranges its children."""

    def __init__(self, **options) -> None:
        self.arranged = 0
        super().__init__(**options)

    def arrange(self) -> None:
        self.arranged += 1
        super().arrange()


def rects(box) -> list[tuple[float, float, float, float]]:
    return [(*child.position, *child.size) for child in box.children]


def test_button_and_label_measure_with_their_fonts_and_the_theme_padding() -> None:
    theme = Theme.default()
    button = Button("Play")
    style = theme.button
    text_width, _ = style.font.measure("Play", style.text_size)
    pad_x, pad_y = style.padding
    line = style.font.metrics(style.text_size).box_height
    assert button.preferred_size == (text_width + 2 * pad_x, line + 2 * pad_y)
    longer = Button("Play a longer game")
    assert longer.preferred_size[0] > button.preferred_size[0]
    assert longer.preferred_size[1] == button.preferred_size[1]
    big = Button("Play", text_size=40)
    assert big.preferred_size[1] > button.preferred_size[1]
    assert Button("x", size=(50, 20)).preferred_size == (50, 20), "a given size is kept"
    label = Label("Hello", size=30)
    assert label.preferred_size == tuple(float(v) for v in default_font().measure("Hello", 30))
    bold = Label("Hello", size=30, font=default_font(bold=True))
    assert bold.preferred_size[0] != label.preferred_size[0]


def test_min_and_max_sizes_clamp_the_preferred_size() -> None:
    button = Button("Play")
    button.min_size = (300, 0)
    assert button.preferred_size[0] == 300
    button.max_size = (100, 30)
    assert button.preferred_size == (300, 30), "min wins over max, as in every toolkit"
    with pytest.raises(ValueError):
        button.min_size = (-1, 0)


@pytest.mark.parametrize(("align", "xs", "widths"), [
    ("start", [5, 5, 5], [40, 80, 60]),
    ("center", [25, 5, 15], [40, 80, 60]),
    ("end", [45, 5, 25], [40, 80, 60]),
    ("stretch", [5, 5, 5], [80, 80, 80]),
])
def test_vbox_places_children_for_each_align(align, xs, widths) -> None:
    box = VBox(spacing=10, padding=5, align=align)
    for width in (40, 80, 60):
        box.pack(Button("b", size=(width, 20)))
    box.layout()
    assert box.size == (90, 5 + 20 * 3 + 10 * 2 + 5)
    assert [r[0] for r in rects(box)] == xs
    assert [r[1] for r in rects(box)] == [5, 35, 65]
    assert [r[2] for r in rects(box)] == widths


@pytest.mark.parametrize(("align", "ys", "heights"), [
    ("start", [0, 0], [10, 30]),
    ("center", [10, 0], [10, 30]),
    ("end", [20, 0], [10, 30]),
    ("stretch", [0, 0], [30, 30]),
])
def test_hbox_places_children_for_each_align(align, ys, heights) -> None:
    box = HBox(spacing=4, align=align)
    box.pack(Button("a", size=(50, 10)))
    box.pack(Button("b", size=(20, 30)))
    box.layout()
    assert box.size == (74, 30)
    assert [r[0] for r in rects(box)] == [0, 54]
    assert [r[1] for r in rects(box)] == ys
    assert [r[3] for r in rects(box)] == heights


def test_a_per_child_align_and_expand_in_a_fixed_box() -> None:
    box = HBox(size=(300, 40), spacing=0, padding=(10, 0))
    a = box.pack(Button("a", size=(50, 20)), align="end")
    b = box.pack(Button("b", size=(50, 20)), expand=1)
    c = box.pack(Button("c", size=(50, 20)), expand=3)
    box.layout()
    # 280 inside, 150 used: 130 spare, b takes a quarter and c three quarters.
    assert a.position == (10, 20) and a.size == (50, 20)
    assert b.position[0] == 60 and b.size[0] == round(50 + 130 / 4)
    assert c.size[0] == round(50 + 130 * 3 / 4)
    c.max_size = (60, 100)
    box.layout()
    assert c.size[0] == 60, "max_size caps the share; the rest goes to the others"
    assert b.size[0] == 50 + 120


@pytest.mark.parametrize(("justify", "first_y"), [("start", 0), ("center", 40), ("end", 80)])
def test_justify_places_the_run_in_a_taller_box(justify, first_y) -> None:
    box = VBox(size=(100, 120), justify=justify)
    box.pack(Button("a", size=(100, 20)))
    box.pack(Button("b", size=(100, 20)))
    box.layout()
    assert box.children[0].position[1] == first_y


def test_grid_columns_rows_and_cell_alignment() -> None:
    grid = Grid(3, spacing=(10, 5), padding=2, align="center")
    sizes = [(40, 20), (60, 20), (20, 20), (40, 30), (20, 10)]
    for size in sizes:
        grid.pack(Button("g", size=size))
    grid.layout()
    # Columns 40, 60, 20 wide; rows 20 and 30 tall.
    assert grid.size == (2 + 40 + 10 + 60 + 10 + 20 + 2, 2 + 20 + 5 + 30 + 2)
    positions = [child.position for child in grid.children]
    assert positions[:3] == [(2, 2), (52, 2), (122, 2)]
    assert positions[3] == (2, 27)
    assert positions[4] == (52 + 20, 27 + 10), "centred in its 60 x 30 cell"
    with pytest.raises(ValueError, match="columns"):
        Grid(0)


def test_overflow_keeps_preferred_sizes_and_never_goes_negative() -> None:
    box = VBox(size=(50, 40), padding=30, align="stretch", justify="center")
    a = box.pack(Button("a", size=(200, 30)))
    b = box.pack(Button("b", size=(200, 30)))
    box.layout()
    assert a.position == (30, 30) and b.position == (30, 60), "runs past the far edge"
    assert a.size == (0, 30), "stretch across a box smaller than its padding gives 0, not < 0"
    assert box.size == (50, 40)


def test_anchored_root_follows_resized() -> None:
    box = VBox(anchor="center")
    box.pack(Button("b", size=(100, 40)))
    box.handle_event(Resized(800, 600))
    box.layout()
    assert box.position == (350, 280)
    box.handle_event(Resized(400, 300))
    assert box.position == (150, 130), "an event runs the pending layout before routing"
    corner = VBox(anchor="bottom_right", anchor_offset=(-10, -10))
    corner.pack(Button("c", size=(50, 20)))
    corner.window_size = (640, 480)
    corner.layout()
    assert corner.position == (640 - 50 - 10, 480 - 20 - 10)
    with pytest.raises(ValueError, match="anchor"):
        corner.anchor = "middle"


def test_children_anchored_in_a_plain_container() -> None:
    screen = Container(size=(400, 300))
    title = screen.pack(Label("Title", size=20))
    title.anchor = "top"
    title.anchor_offset = (0, 10)
    menu = screen.pack(VBox(anchor="center", spacing=5))
    menu.pack(Button("a", size=(100, 30)))
    menu.pack(Button("b", size=(100, 30)))
    hand = screen.pack(Button("hand", position=(7, 9), size=(20, 20)))
    screen.layout()
    width, _ = title.size
    assert title.position == (round((400 - width) / 2), 10)
    assert menu.position == (150, round((300 - 65) / 2)) and menu.size == (100, 65)
    assert hand.position == (7, 9), "a hand-placed child stays where it was put"


def test_a_caption_change_re_lays_its_box_not_the_screen() -> None:
    screen = Counting(spacing=4)
    rows = [screen.pack(Counting(size=(300, 40))) for _ in range(5)]
    labels = [row.pack(Label(f"row {i}")) for i, row in enumerate(rows)]
    screen.layout()
    before = [row.arranged for row in rows]
    screen_before = screen.arranged
    labels[2].text = "row two, longer now"
    screen.layout()
    assert [row.arranged for row in rows] == [n + (i == 2) for i, n in enumerate(before)]
    assert screen.arranged == screen_before, "a fixed-size row's change stops at the row"
    # Nothing changed: layout does nothing at all.
    screen.layout()
    screen.handle_event(MouseMoved(1, 1))
    assert [row.arranged for row in rows] == [n + (i == 2) for i, n in enumerate(before)]
    # An auto-sized box passes its new size up: its parent re-arranges, siblings do not.
    auto = screen.pack(Counting())
    button = auto.pack(Button("x"))
    screen.layout()
    counts = (screen.arranged, auto.arranged, [row.arranged for row in rows])
    button.text = "a much longer caption"
    screen.handle_event(KeyPressed(0))
    assert (screen.arranged, auto.arranged) == (counts[0] + 1, counts[1] + 1)
    assert [row.arranged for row in rows] == counts[2]
    # A caption change inside a button of a given size changes no preferred size: nothing
    # is re-arranged at all, only the button redrawn.
    fixed = rows[0].pack(Button("fixed", size=(100, 30)))
    screen.layout()
    counts = (screen.arranged, rows[0].arranged)
    fixed.text = "another caption"
    screen.layout()
    assert (screen.arranged, rows[0].arranged) == counts and fixed.is_dirty


def test_hidden_children_take_no_room_and_a_hand_placed_container_keeps_working() -> None:
    box = VBox(spacing=10)
    a = box.pack(Button("a", size=(50, 20)))
    b = box.pack(Button("b", size=(50, 20)))
    c = box.pack(Button("c", size=(50, 20)))
    box.layout()
    b.visible = False
    box.layout()
    assert c.position == (0, 30) and box.size == (50, 50)
    assert a.position == (0, 0)
    plain = Container(position=(10, 10))
    hand = plain.pack(Button("hand", position=(5, 6), size=(70, 30)))
    plain.layout()
    assert hand.position == (5, 6) and hand.size == (70, 30)


def test_a_spacer_is_a_fixed_gap_or_takes_the_spare_room() -> None:
    from guikit import Spacer

    box = HBox(size=(200, 20))
    a = box.pack(Button("a", size=(40, 20)))
    box.pack(Spacer(10))
    b = box.pack(Button("b", size=(40, 20)))
    box.pack(Spacer(expand=1))
    c = box.pack(Button("c", size=(40, 20)))
    box.layout()
    assert (a.position[0], b.position[0], c.position[0]) == (0, 50, 160)
    assert not box.children[1].is_selectable


def test_the_roots_theme_is_what_layout_measures_with() -> None:
    from importlib import resources

    text = resources.files("guikit").joinpath("data", "themes", "default.toml").read_text("utf-8")
    roomy = Theme.from_toml(text.replace("padding = [18, 10]", "padding = [40, 30]"))
    box = VBox()
    button = box.pack(Button("Play"))
    box.layout()
    before = button.size
    box.theme = roomy
    box.layout()
    assert button.size == (before[0] + 2 * 22, before[1] + 2 * 20)
    assert box.size == button.size


def test_setting_a_given_size_again_re_lays_the_box() -> None:
    box = VBox()
    button = box.pack(Button("x", size=(50, 20)))
    box.layout()
    button.size = (80, 30)
    box.layout()
    assert box.size == (80, 30) and button.size == (80, 30)
    button.min_size = (90, 0)
    box.layout()
    assert box.size == (90, 30)
    row = HBox(size=(200, 30))
    a = row.pack(Button("a", size=(50, 30)))
    b = row.pack(Button("b", size=(50, 30)))
    row.layout()
    a.expand = 1  # placement only: the row re-arranges although no preferred size changed
    row.layout()
    assert a.size == (150, 30) and b.position == (150, 0)
    b.align_self = "end"
    b.size = (50, 10)
    row.layout()
    assert b.position == (150, 20)


def test_grid_spacing_can_change_later() -> None:
    grid = Grid(2, spacing=4)
    for _ in range(4):
        grid.pack(Button("g", size=(10, 10)))
    grid.layout()
    assert grid.size == (24, 24)
    grid.spacing = (0, 10)
    grid.layout()
    assert grid.size == (20, 30) and grid.children[3].position == (10, 20)
    with pytest.raises(ValueError, match="across, down"):
        grid.spacing = (1, 2, 3)


def test_a_new_given_size_re_measures_though_the_layout_had_stretched_it_to_that() -> None:
    """Issue-14 report on the `size` setter: it compared the new size with the laid-out one."""
    box = VBox(align="stretch")
    small = box.pack(Button("a", size=(50, 20)))
    wide = box.pack(Button("b", size=(120, 20)))
    box.layout()
    assert small.size == (120, 20)  # stretched across the box, still given (50, 20)
    small.size = (120, 20)  # now given the size it happens to be laid out at
    wide.size = (60, 20)
    box.layout()
    assert small.preferred_size == (120, 20)
    assert box.size == (120, 40) and wide.size == (120, 20)


def test_a_stretched_given_size_is_not_taken_as_the_new_preferred_size() -> None:
    box = VBox(align="stretch")
    small = box.pack(Button("a", size=(50, 20)))
    wide = box.pack(Button("b", size=(120, 20)))
    box.layout()
    small.text = "re-measure me"  # a caption change re-reads the preferred size
    wide.size = (60, 20)
    box.layout()
    assert small.preferred_size == (50, 20)
    assert box.size == (60, 40)
