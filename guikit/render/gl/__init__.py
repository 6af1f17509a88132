"""The OpenGL renderer, one concern per module.

* `guikit.render.gl.renderer`: `GLRenderer`, the `Renderer` (primitives,
  recording, the frame);
* `guikit.render.gl.atlas`: the RGBA atlas and its page textures, kept in step;
* `guikit.render.gl.painter`: quad arrays drawn with the UI shader;
* `guikit.render.gl.layer`: each flush put on screen, directly or through a
  cached layer repainted where it changed;
* `guikit.render.gl.compositor`: layers and backdrops put on the framebuffer.

`from guikit.render.gl import GLRenderer` (the path since the first release)
keeps working. Importing this package imports PyOpenGL; `guikit.render` does not.
"""

from guikit.render.gl.renderer import GLRenderer
from guikit.render.stats import RenderStats

__all__ = ["GLRenderer", "RenderStats"]
