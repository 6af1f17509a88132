"""The demo's 3D scene: camera, geometry, SSAO and the other ambient-occlusion renderers.

Importing this package (or any module in it) never touches OpenGL; GL objects
are made only when a renderer is constructed, with a context current.
"""

from __future__ import annotations

from guikit.scene.autoscale import AutoScale
from guikit.scene.camera import FlyCamera

__all__ = ["AutoScale", "FlyCamera"]
