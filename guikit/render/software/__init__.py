"""The software renderer: guikit's widgets drawn with numpy, no GL.

* `guikit.render.software.renderer`: `SoftwareRenderer`, the `Renderer` (the frame,
  retained drawing, damage repaints);
* `guikit.render.software.display`: what the canvas shows, command by command, and
  where a new frame differs;
* `guikit.render.software.raster`: commands rasterised into an 8-bit canvas the way
  the GL renderer's shader and blending do, with the tiles that repeat cached.

`from guikit.render.software import SoftwareRenderer` is the import path.
"""

from guikit.render.software.renderer import SoftwareRenderer, SoftwareStats

__all__ = ["SoftwareRenderer", "SoftwareStats"]
