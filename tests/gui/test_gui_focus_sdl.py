"""Focus, hover and capture driven by real SDL events (SDL_PushEvent through guikit.testing)."""

from __future__ import annotations

import numpy as np

from guikit import Button, Grid, NavigationKeys, VBox
from guikit.testing import Driver


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    w, h = widget.size
    return x + w / 2, y + h / 2


def screen() -> tuple[VBox, Grid, list[Button], Button, list[str]]:
    clicks: list[str] = []
    root = VBox(position=(20, 20), spacing=10)
    grid = root.pack(Grid(2, spacing=6))
    cells = [grid.pack(Button(f"c{i}", size=(80, 30), on_click=lambda i=i: clicks.append(i)))
             for i in range(4)]
    back = root.pack(Button("Back", size=(166, 30), on_click=lambda: clicks.append("back")))
    root.layout()
    return root, grid, cells, back, clicks


def test_sdl_keys_move_through_a_grid_and_out_of_it() -> None:
    root, _, cells, back, clicks = screen()
    with Driver(root, through_sdl=True, sdl="pysdl2") as drive:
        drive.tap("Right")
        drive.tap("Down")
        assert root.focused is cells[3]
        drive.tap("Down")
        assert root.focused is back
        drive.press("Down")  # wraps to the top row (both cells lie above the wide button)
        assert root.focused is cells[0]
        drive.release("Down")
        assert root.focused is cells[0], "the release does not move"
        drive.tap("Tab")
        assert root.focused is cells[1]
        drive.tap("Return")
    assert clicks == [1]


def test_sdl_mouse_hover_then_keys_then_a_drag_off_the_button() -> None:
    root, _, cells, back, clicks = screen()
    with Driver(root, through_sdl=True, sdl="pysdl2") as drive:
        drive.move_mouse(*centre(cells[3]))
        assert root.focused is cells[3] and cells[3].hovered
        drive.tap("Up")
        assert root.focused is cells[1] and not cells[3].hovered
        drive.move_mouse(*centre(cells[3]))  # the same position again: not a motion
        assert root.focused is cells[1]
        drive.move_mouse(*centre(back))
        drive.send()
    assert root.focused is back and clicks == []


def test_hover_without_focus_is_drawn_like_selected(gl_context) -> None:
    from guikit.events import Key, KeyPressed, MouseMoved
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    root = VBox(keys=NavigationKeys(hover_focus=False), position=(10, 10), spacing=10)
    a = root.pack(Button("a", size=(80, 30)))
    b = root.pack(Button("b", size=(80, 30)))
    c = root.pack(Button("c", size=(80, 30)))
    root.layout()

    def amber(button, pixels) -> bool:
        x, y = (int(v) for v in button.absolute_position)
        r, _, bl = pixels[y + 6, x + 6, :3].astype(int)
        return r > 200 and bl < 120

    texture = Texture2D(120, 140, "rgba8")
    target = Framebuffer(texture)
    try:
        with GLRenderer() as renderer:
            def frame() -> np.ndarray:
                target.clear((0, 0, 0, 1))
                renderer.begin_frame(120, 140)
                root.draw(renderer)
                renderer.end_frame()
                return target.read()

            assert [amber(w, frame()) for w in (a, b, c)] == [True, False, False]
            root.handle_event(MouseMoved(*centre(c)))
            pixels = frame()
            assert [amber(w, pixels) for w in (a, b, c)] == [True, False, True]
            assert root.focused is a, "hover highlights but does not take the focus"
            root.handle_event(KeyPressed(Key.DOWN))
            pixels = frame()
            assert [amber(w, pixels) for w in (a, b, c)] == [False, True, False]
    finally:
        target.release()
        texture.release()
