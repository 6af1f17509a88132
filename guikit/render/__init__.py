"""Rendering: the GL-free Renderer interface (base), quad draw lists (quads), damage and
cost bookkeeping (damage, cost, textquads), the software renderer, and the GL renderer
(the `gl` subpackage: renderer, atlas, painter, layer and compositor).

Importing this package does not import OpenGL; `guikit.render.gl` does.
"""

from __future__ import annotations

from guikit.render.base import CommandList, DrawList, Rect, Renderer, nine_slice_parts

__all__ = ["CommandList", "DrawList", "Rect", "Renderer", "nine_slice_parts"]
