"""Drawing a widget gallery with either renderer, for the galleries' pictures and tests.

The galleries (widget_gallery, overlay_gallery, scroll_list_gallery) differ in what
they show; how a scene becomes pixels is the same for all of them, so it lives here.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def draw_with_gl(theme: Any, drawn: Any, size: tuple[int, int],
                 clear: tuple[float, float, float, float] = (1, 0, 1, 1)) -> np.ndarray:
    """`drawn.draw(renderer)` by the GL renderer into a target of `size` cleared to `clear`
    (magenta: what no widget draws).

    A GL context must be current.
    """
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    width, height = size
    with Texture2D(width, height, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer(theme) as renderer:
        target.clear(clear)
        renderer.begin_frame(width, height)
        drawn.draw(renderer)
        renderer.end_frame()
        return target.read()


def draw_with_software(theme: Any, drawn: Any, size: tuple[int, int]) -> np.ndarray:
    """`drawn.draw(renderer)` by the software renderer at `size`."""
    from guikit.render.software import SoftwareRenderer

    renderer = SoftwareRenderer(theme)
    renderer.begin_frame(*size)
    drawn.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()
