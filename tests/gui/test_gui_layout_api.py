"""Layout API: Grid aligns each axis on its own, a ListView tells custom rows their
selection, and default rows form columns."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Container, Grid, Label, ListView, VBox
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.gui.component import Component
from guikit.gui.properties import Observable
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme


def tap(root, key: Key) -> None:
    root.handle_event(KeyPressed(key))
    root.handle_event(KeyReleased(key))


# -- Grid: align per axis -------------------------------------------------------------------


def test_grid_cells_align_across_and_down_independently():
    grid = Grid(2, spacing=8, align_x="start", align_y="center")
    label = grid.pack(Label("Music"))
    tall = grid.pack(Button("Tall", size=(100, 60)))
    wide = grid.pack(Label("A longer label"))
    corner = grid.pack(Button("x", size=(40, 20)), align=("end", "start"))
    grid.layout()
    column_one = tall.position[0]
    assert label.position[0] == 0, "left-aligned"
    assert label.position[1] == round((60 - label.size[1]) / 2), "and vertically centred"
    row_two = wide.position[1]
    assert corner.position == (column_one + 100 - 40, row_two), "a child's own (x, y)"
    grid.align_y = "end"
    grid.layout()
    assert label.position[1] == 60 - label.size[1]
    grid.align_x = None
    grid.align = "center"
    grid.layout()
    assert label.position[0] == round((wide.size[0] - label.size[0]) / 2), "None: align"
    with pytest.raises(ValueError, match="unknown align"):
        Grid(2, align_y="middle")
    with pytest.raises(ValueError, match=r"\(x, y\)"):
        grid.pack(Label("bad"), align=("start", "center", "end"))


def test_a_stack_uses_the_cross_axis_half_of_a_pair():
    column = VBox(align="start", size=(200, 100))
    label = column.pack(Label("Right"), align=("end", "start"))
    column.layout()
    assert label.position[0] == 200 - label.size[0]


# -- ListView: custom rows told their state --------------------------------------------------


class ScoreRow(Component):
    """A custom row that asks for its state."""

    selected = Observable(False, convert=bool)
    tone = Observable("normal", convert=str)

    def __init__(self, item: object) -> None:
        super().__init__()
        self.item = item
        self.selected = False
        self.tone = "normal"

    @property
    def is_selectable(self) -> bool:
        return False

    def draw(self, renderer) -> None:
        return None


def test_custom_rows_are_told_they_are_selected_and_their_tone():
    root = VBox()
    other = root.pack(Button("Back"))
    rows: dict[int, ScoreRow] = {}

    def make_row(item: int) -> ScoreRow:
        rows[item] = ScoreRow(item)
        return rows[item]

    view = root.pack(ListView(range(100), row_height=20, size=(200, 100), make_row=make_row))
    root.layout()
    view.selected_index = 2
    assert rows[2].selected and not rows[1].selected
    assert rows[2].tone == "normal", "the list has no focus: no strong selection fill"
    view.grab_focus()
    assert rows[2].tone == "selected" and rows[1].tone == "normal"
    tap(root, Key.DOWN)
    assert rows[3].selected and rows[3].tone == "selected"
    assert not rows[2].selected and rows[2].tone == "normal"
    view.selected_index = 60  # scrolled: a row made now knows at once
    assert rows[60].selected and rows[60].tone == "selected"
    other.grab_focus()
    assert rows[60].tone == "normal" and rows[60].selected
    view.enabled = False
    assert rows[60].tone == "disabled"


# -- ListView: columns ----------------------------------------------------------------------


def ink_columns(pixels: np.ndarray, background: np.ndarray, y0: int, y1: int) -> np.ndarray:
    band = pixels[y0:y1, :, :3].astype(int)
    return np.nonzero((np.abs(band - background).max(axis=2) > 80).any(axis=0))[0]


def test_default_rows_draw_one_cell_per_column_each_aligned_and_cut():
    theme = Theme.default()
    root = Container()
    items = [("1.", "Ada", "12000"), "2.\tGrace\t900", ("3.", "A name far too long to fit", "5")]
    view = root.pack(ListView(items, row_height=30, size=(400, 100),
                              columns=(40, 200, (0, "end"))))
    view.position = (0, 0)
    assert view.columns == ((40.0, "start"), (200.0, "start"), (0.0, "end"))
    assert view.children[1].cells == ("2.", "Grace", "900")
    renderer = SoftwareRenderer(theme)
    renderer.begin_frame(400, 100)
    renderer.fill_rect((0, 0, 400, 100), theme.background)
    root.draw(renderer)
    renderer.end_frame()
    pixels = renderer.read_pixels()
    background = np.round(np.array(theme.style("list_view").background[:3]) * 255)
    padding = theme.style("list_view").padding
    first = ink_columns(pixels, background, 2, 28)
    name_ink = first[(first >= 40) & (first < 240)]
    score_ink = first[first >= 240]
    assert name_ink.min() >= 40 + padding - 1, "the name starts in its own column"
    assert score_ink.max() >= 400 - 1 - padding - 12, "the score sits at the row's right end"
    assert score_ink.min() > 300, "right-aligned, not at the column's start"
    third = ink_columns(pixels, background, 62, 88)
    long_name = third[(third >= 40) & (third < 300)]
    assert long_name.max() < 240 - padding + 1, "a cell too long for its column is cut there"
    with pytest.raises(ValueError, match="align"):
        ListView([], row_height=20, columns=[(10, "left")])
    with pytest.raises(ValueError, match="width"):
        ListView([], row_height=20, columns=[-5])
    with pytest.raises(TypeError, match="columns"):
        ListView([], row_height=20, columns="wide")


# -- min_size / max_size in every constructor ---------------------------------------------------


def test_every_catalog_widget_takes_min_size_and_max_size_in_its_constructor():
    import inspect

    from guikit.gui import CATALOG

    for name, entry in CATALOG.items():
        parameters = inspect.signature(entry.kind).parameters
        has_options = any(p.kind is p.VAR_KEYWORD for p in parameters.values())
        for option in ("min_size", "max_size"):
            assert option in parameters or has_options, f"{name} takes no {option}="
    column = VBox(align="stretch", size=(300, 400))
    label = column.pack(Label("Hi", min_size=(0, 50)))
    button = column.pack(Button("Wide", max_size=(120, 1000)))
    grid = column.pack(Grid(2, min_size=(250, 0)))
    column.layout()
    assert label.size[1] == 50 and button.size[0] == 120 and grid.size[0] >= 250
    assert Button("x", min_size=(10, 20)).min_size == (10.0, 20.0)
    with pytest.raises(ValueError, match="size"):
        Label("x", max_size=(-1, 5))
