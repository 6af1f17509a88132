"""Rendering: the GL-free Renderer interface (base), quad draw lists, and GLRenderer (gl).

Importing this package does not import OpenGL; `guikit.render.gl` does.
"""

from __future__ import annotations

from guikit.render.base import CommandList, DrawList, Rect, Renderer, nine_slice_parts

__all__ = ["CommandList", "DrawList", "Rect", "Renderer", "nine_slice_parts"]
