"""Reading and writing PNG images as numpy arrays, without Pillow.

Images are uint8 arrays of shape (height, width, 4), RGBA, row 0 at the top.
SDL2_image (shipped by pysdl2-dll) does the work, except inside a process that
already runs pygame and not pysdl2: loading pysdl2's SDL2 there would put two
SDL2 libraries in one process, so PNGs are then written by a small built-in
encoder and read through pygame.

Reading is bounded: before any decoder runs, the size the file's header declares
is checked against `limits` (16384 pixels a side and 2**28 pixels in all by
default, a 1 GiB RGBA array), so a 379 KB PNG that declares 20000 x 20000 pixels
is refused at once with `ImageTooLargeError` naming the file and its size,
instead of taking 3 GB and seconds to decode. The header is read for PNG, JPEG,
GIF, BMP, WebP, QOI, TIFF, PNM, PCX and TGA; other formats SDL2_image reads are
checked once decoded. Assign another `ImageLimits` to `guikit.imageio.limits`,
or pass one to `load_image`, to change them.
"""

from __future__ import annotations

import ctypes
import os
import struct
import sys
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from guikit._image_header import declared_size
from guikit.errors import ImageTooLargeError
from guikit.savefile import replacing


@dataclass(frozen=True)
class ImageLimits:
    """The largest image `load_image` decodes.

    Attributes:
        max_side: the most pixels along either side (16384: what GL 4.5 drivers
            commonly take as one texture's side).
        max_pixels: the most pixels in all (2**28: a 1 GiB RGBA array).
    """

    max_side: int = 16384
    max_pixels: int = 1 << 28

    def __post_init__(self) -> None:
        for name in ("max_side", "max_pixels"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"ImageLimits.{name} must be a positive int, got {value!r}")

    def check(self, source: Path, width: int, height: int) -> None:
        """Raise ImageTooLargeError, naming the file and its size, when it is over a limit."""
        if width <= self.max_side and height <= self.max_side and \
                width * height <= self.max_pixels:
            return
        raise ImageTooLargeError(
            f"{source}: the image is {width}x{height} pixels, over the limit of "
            f"{self.max_side} pixels a side and {self.max_pixels:,} in all "
            f"(guikit.imageio.limits sets it)")


limits = ImageLimits()
"""The limits `load_image` applies when it is given none (replace it to change them)."""


def _use_pygame() -> bool:
    return "pygame" in sys.modules and "sdl2" not in sys.modules


def _as_rgba(image: np.ndarray) -> np.ndarray:
    array = np.asarray(image)
    if array.dtype != np.uint8 or array.ndim != 3 or array.shape[2] not in (3, 4):
        raise ValueError(
            f"an image must be a uint8 array of shape (h, w, 3 or 4), got {array.dtype} "
            f"{array.shape}"
        )
    if array.shape[2] == 3:
        alpha = np.full((*array.shape[:2], 1), 255, np.uint8)
        array = np.concatenate([array, alpha], axis=2)
    return np.ascontiguousarray(array)


def save_png(path: str | os.PathLike[str], image: np.ndarray) -> Path:
    """Write an RGBA (or RGB) uint8 image to `path` as PNG, atomically.

    A replaced file keeps its mode; a new one gets the umask's.

    Args:
        path: where to write; the folder must exist.
        image: uint8 array (height, width, 3 or 4), row 0 at the top.

    Returns:
        The path written.

    Raises:
        ValueError: for an array that is not an image.
        OSError: when the file cannot be written, naming it.
    """
    target = Path(path)
    rgba = _as_rgba(image)
    # The temporary has the mode the picture keeps: the replaced file's, or the umask's.
    with replacing(target, durable=False, make_folders=False) as temp_name:
        if _use_pygame():
            Path(temp_name).write_bytes(encode_png(rgba))
        else:
            _save_with_sdl_image(temp_name, rgba)
    return target


def _module_limits() -> ImageLimits:
    return limits  # the module's, which load_image's argument of the same name hides


def encode_png(rgba: np.ndarray) -> bytes:
    """The bytes of a PNG file holding an RGBA uint8 image (no filtering, zlib level 6)."""
    height, width, _ = rgba.shape
    raw = np.zeros((height, width * 4 + 1), np.uint8)
    raw[:, 1:] = rgba.reshape(height, width * 4)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + chunk(b"IEND", b""))


def _save_with_sdl_image(path: str, rgba: np.ndarray) -> None:
    import guikit.backends  # noqa: F401 - quiets pysdl2's import notice

    # isort: split
    import sdl2
    from sdl2 import sdlimage

    height, width, _ = rgba.shape
    surface = sdl2.SDL_CreateRGBSurfaceWithFormatFrom(
        rgba.ctypes.data_as(ctypes.c_void_p), width, height, 32, width * 4,
        sdl2.SDL_PIXELFORMAT_ABGR8888,  # bytes R, G, B, A in memory on little and big endian
    )
    if not surface:
        raise OSError(f"{path}: SDL could not wrap the image: {sdl2.SDL_GetError().decode()}")
    try:
        if sdlimage.IMG_SavePNG(surface, path.encode()) != 0:
            raise OSError(f"{path}: IMG_SavePNG failed: {sdlimage.IMG_GetError().decode()}")
    finally:
        sdl2.SDL_FreeSurface(surface)


def load_image(path: str | os.PathLike[str], *,
               limits: ImageLimits | None = None) -> np.ndarray:
    """Read an image file (PNG, JPEG, BMP, ...) into an RGBA uint8 array, row 0 at the top.

    Args:
        path: the file.
        limits: the largest image to decode; None: the module's `limits`.

    Raises:
        FileNotFoundError: naming a path that does not exist.
        ImageTooLargeError: (a ValueError) naming the file and its size when it is
            over the limits, before decoding it when its header says so.
        ValueError: naming a file that is not an image SDL2_image can read.
        OSError: when the file cannot be read.
    """
    source = Path(path)
    if not source.is_file():
        raise FileNotFoundError(f"image file not found: {source}")
    bounds = limits if limits is not None else _module_limits()
    declared = declared_size(source)
    if declared is not None:
        bounds.check(source, *declared)
    pixels = _load_with_pygame(source) if _use_pygame() else _load_with_sdl_image(source)
    bounds.check(source, pixels.shape[1], pixels.shape[0])
    return pixels


def _load_with_pygame(source: Path) -> np.ndarray:
    import pygame

    try:
        surface = pygame.image.load(str(source))
    except pygame.error as error:
        raise ValueError(f"{source}: not a readable image ({error})") from None
    data = pygame.image.tobytes(surface, "RGBA")
    width, height = surface.get_size()
    return np.frombuffer(data, np.uint8).reshape(height, width, 4).copy()


def _load_with_sdl_image(source: Path) -> np.ndarray:
    import guikit.backends  # noqa: F401 - quiets pysdl2's import notice

    # isort: split
    import sdl2
    from sdl2 import sdlimage

    loaded = sdlimage.IMG_Load(str(source).encode())
    if not loaded:
        raise ValueError(f"{source}: not a readable image ({sdlimage.IMG_GetError().decode()})")
    try:
        converted = sdl2.SDL_ConvertSurfaceFormat(loaded, sdl2.SDL_PIXELFORMAT_ABGR8888, 0)
    finally:
        sdl2.SDL_FreeSurface(loaded)
    if not converted:
        raise ValueError(f"{source}: SDL could not convert the image: {sdl2.SDL_GetError()!r}")
    try:
        surface = converted.contents
        width, height, pitch = surface.w, surface.h, surface.pitch
        buffer = (ctypes.c_uint8 * (pitch * height)).from_address(surface.pixels)
        rows = np.frombuffer(buffer, np.uint8).reshape(height, pitch)
        return rows[:, : width * 4].reshape(height, width, 4).copy()
    finally:
        sdl2.SDL_FreeSurface(converted)
