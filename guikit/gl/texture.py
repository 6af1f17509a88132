"""2D textures in the handful of formats guikit's renderers need."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from OpenGL import GL

from guikit.gl.context import require_context
from guikit.gl.resource import GLObject
from guikit.gl.state import DefaultUnpacking


@dataclass(frozen=True)
class TextureFormat:
    """How one of guikit's format names maps onto GL."""

    internal: int
    pixel_format: int
    pixel_type: int
    components: int
    dtype: type


FORMATS: dict[str, TextureFormat] = {
    "rgba8": TextureFormat(GL.GL_RGBA8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, 4, np.uint8),
    "rgb8": TextureFormat(GL.GL_RGB8, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, 3, np.uint8),
    "r8": TextureFormat(GL.GL_R8, GL.GL_RED, GL.GL_UNSIGNED_BYTE, 1, np.uint8),
    "r16": TextureFormat(GL.GL_R16, GL.GL_RED, GL.GL_UNSIGNED_SHORT, 1, np.uint16),
    "r16f": TextureFormat(GL.GL_R16F, GL.GL_RED, GL.GL_FLOAT, 1, np.float32),
    "r32f": TextureFormat(GL.GL_R32F, GL.GL_RED, GL.GL_FLOAT, 1, np.float32),
    "rg16f": TextureFormat(GL.GL_RG16F, GL.GL_RG, GL.GL_FLOAT, 2, np.float32),
    "rgba16f": TextureFormat(GL.GL_RGBA16F, GL.GL_RGBA, GL.GL_FLOAT, 4, np.float32),
    "rgba32f": TextureFormat(GL.GL_RGBA32F, GL.GL_RGBA, GL.GL_FLOAT, 4, np.float32),
    "depth24": TextureFormat(
        GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, 1, np.float32
    ),
    "depth32f": TextureFormat(
        GL.GL_DEPTH_COMPONENT32F, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, 1, np.float32
    ),
}
"""The texture formats by name: GL internal format, pixel format and type, components, dtype."""

_FILTERS = {"linear": GL.GL_LINEAR, "nearest": GL.GL_NEAREST}
_WRAPS = {"clamp": GL.GL_CLAMP_TO_EDGE, "repeat": GL.GL_REPEAT, "border": GL.GL_CLAMP_TO_BORDER}


def _choice(table: dict[str, int], value: str, what: str) -> int:
    try:
        return table[value]
    except KeyError:
        raise ValueError(f"unknown {what} {value!r}; choose one of {sorted(table)}") from None


class Texture2D(GLObject):
    """A 2D texture with immutable-size-per-allocation storage.

    Row 0 of the data is GL's row 0, the bottom of the image; `read()` returns
    rows in the same order. Use ``np.flipud`` to go to and from image order.

    Args:
        width: width in texels.
        height: height in texels.
        fmt: one of `FORMATS` ("rgba8", "r8", "r16f", "rgba16f", "depth24", ...).
        data: optional initial contents, shape (height, width[, components]).
        filter: "linear" or "nearest", for both minification and magnification.
        wrap: "clamp", "repeat" or "border".
        border_color: RGBA used by the "border" wrap.
    """

    def __init__(
        self,
        width: int,
        height: int,
        fmt: str = "rgba8",
        data: np.ndarray | None = None,
        *,
        filter: str = "linear",
        wrap: str = "clamp",
        border_color: tuple[float, float, float, float] | None = None,
    ):
        require_context("Texture2D")
        super().__init__()
        if fmt not in FORMATS:
            raise ValueError(f"unknown texture format {fmt!r}; choose one of {sorted(FORMATS)}")
        self.format_name = fmt
        self._format = FORMATS[fmt]
        self._id = int(GL.glGenTextures(1))
        self.width, self.height = 0, 0
        self.use()
        self.set_sampling(filter=filter, wrap=wrap, border_color=border_color)
        self.resize(width, height)
        if data is not None:
            self.write(data)

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in texels."""
        return self.width, self.height

    @property
    def components(self) -> int:
        """Channels per texel."""
        return self._format.components

    def use(self, unit: int = 0) -> None:
        """Bind to texture unit `unit`."""
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.id)

    def set_sampling(
        self,
        *,
        filter: str = "linear",
        wrap: str = "clamp",
        border_color: tuple[float, float, float, float] | None = None,
    ) -> None:
        """Set the filter and wrap modes (binds the texture to unit 0)."""
        gl_filter = _choice(_FILTERS, filter, "texture filter")
        gl_wrap = _choice(_WRAPS, wrap, "texture wrap")
        self.use()
        for pname in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, gl_filter)
        for pname in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, gl_wrap)
        if border_color is not None:
            GL.glTexParameterfv(
                GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, np.asarray(border_color, np.float32)
            )

    def resize(self, width: int, height: int) -> None:
        """Reallocate storage at a new size; the contents become undefined.

        Raises:
            ValueError: for a size that is not positive, naming it.
        """
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"texture size must be positive, got {width}x{height}")
        if (width, height) == self.size:
            return
        fmt = self._format
        self.use()
        with DefaultUnpacking():  # a host's pixel-unpack buffer would be read from
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, fmt.internal, width, height, 0,
                            fmt.pixel_format, fmt.pixel_type, None)
        self.width, self.height = width, height

    def write(self, data: np.ndarray, x: int = 0, y: int = 0) -> None:
        """Upload `data` (shape (h, w[, c])) with its first row at texel row `y`, whatever
        pixel-unpack state the context had (it is put back afterwards).

        Raises:
            ValueError: when the data's channel count or extent does not fit.
        """
        fmt = self._format
        array: np.ndarray = np.ascontiguousarray(data, dtype=fmt.dtype)
        if array.ndim == 2:
            array = array[:, :, None]
        h, w, c = array.shape
        if c != fmt.components:
            raise ValueError(
                f"{self.format_name} texture takes {fmt.components} channels, data has {c}"
            )
        if x < 0 or y < 0 or x + w > self.width or y + h > self.height:
            raise ValueError(
                f"{w}x{h} data at ({x}, {y}) does not fit a {self.width}x{self.height} texture"
            )
        self.use()
        with DefaultUnpacking():
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, x, y, w, h, fmt.pixel_format,
                               fmt.pixel_type, array)

    def read(self) -> np.ndarray:
        """The whole texture as an array of shape (height, width, components), GL row order."""
        fmt = self._format
        self.use()
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        out: np.ndarray = np.empty((self.height, self.width, fmt.components), dtype=fmt.dtype)
        GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, fmt.pixel_format, fmt.pixel_type, out)
        return out

    def _release(self) -> None:
        GL.glDeleteTextures([self._id])
