"""Images over a pixel limit are refused before decoding (issue 19 item 14)."""

from __future__ import annotations

import ctypes
import os
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

import numpy as np
import pytest

from guikit import imageio
from guikit._image_header import declared_size
from guikit.errors import ImageTooLargeError
from guikit.imageio import ImageLimits, encode_png, load_image
from guikit.resources import Picture, TextureHolder

ROOT = Path(__file__).resolve().parents[2]


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def png_declaring(width: int, height: int) -> bytes:
    """A small PNG whose header declares width x height RGBA pixels (four rows of data)."""
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    rows = zlib.compress(bytes((width * 4 + 1) * 4), 9)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header) + png_chunk(b"IDAT", rows)
            + png_chunk(b"IEND", b""))


def test_a_png_declaring_20000_pixels_a_side_is_refused_before_decoding(tmp_path):
    path = tmp_path / "bomb.png"
    path.write_bytes(png_declaring(20000, 20000))
    assert path.stat().st_size < 2000
    for load in (load_image, Picture.load, lambda p: TextureHolder().load("bomb", p)):
        started = time.perf_counter()
        with pytest.raises(ImageTooLargeError, match=r"bomb\.png: the image is 20000x20000 "
                                                      r"pixels, over the limit of 16384"):
            load(path)
        assert time.perf_counter() - started < 0.05  # the header alone was read


BOMB_UNDER_PYGAME = """
import sys, time
import pygame
from guikit.errors import ImageTooLargeError
from guikit.imageio import load_image

def peak_kib():  # VmHWM starts anew at exec (ru_maxrss keeps the forking parent's)
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmHWM"))

before = peak_kib()
started = time.perf_counter()
try:
    load_image(sys.argv[1])
except ImageTooLargeError as error:
    print(error)
print(time.perf_counter() - started, peak_kib() - before)
"""


def test_the_pygame_path_refuses_it_too_without_the_memory(tmp_path):
    # Through pygame (a pygame host's process) the file used to cost 3-5 s and 1.5 GB.
    path = tmp_path / "bomb.png"
    path.write_bytes(png_declaring(20000, 20000))
    result = subprocess.run([sys.executable, "-c", BOMB_UNDER_PYGAME, str(path)],
                            env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True,
                            text=True, timeout=60, check=True)
    message, figures = result.stdout.strip().splitlines()[-2:]
    seconds, grown_kib = figures.split()
    assert "20000x20000 pixels" in message and str(path) in message
    assert float(seconds) < 0.5 and int(grown_kib) < 50_000


def write_png(path: Path, width: int, height: int) -> Path:
    path.write_bytes(encode_png(np.zeros((height, width, 4), np.uint8)))
    return path


def test_the_limits_are_configurable_per_call_and_for_the_process(tmp_path, monkeypatch):
    small = ImageLimits(max_side=50, max_pixels=1200)
    assert load_image(write_png(tmp_path / "ok.png", 40, 30), limits=small).shape == (30, 40, 4)
    with pytest.raises(ImageTooLargeError, match=r"wide\.png: the image is 60x10 pixels"):
        load_image(write_png(tmp_path / "wide.png", 60, 10), limits=small)
    with pytest.raises(ImageTooLargeError, match=r"40x40 pixels, over the limit of 50 "
                                                  r"pixels a side and 1,200 in all"):
        load_image(write_png(tmp_path / "square.png", 40, 40), limits=small)
    monkeypatch.setattr(imageio, "limits", small)
    with pytest.raises(ImageTooLargeError):
        Picture.load(tmp_path / "square.png")
    assert Picture.load(tmp_path / "square.png", limits=ImageLimits()).size == (40, 40)
    with pytest.raises(ValueError, match="max_pixels must be a positive int, got 0"):
        ImageLimits(max_pixels=0)


def test_a_format_without_a_header_size_is_checked_once_decoded(tmp_path):
    path = tmp_path / "dots.xpm"
    path.write_text('/* XPM */\nstatic char * x[] = {\n"3 2 1 1",\n"a c #FF0000",\n'
                    '"aaa",\n"aaa"};\n')
    assert declared_size(path) is None
    assert load_image(path).shape == (2, 3, 4)
    with pytest.raises(ImageTooLargeError, match=r"dots\.xpm: the image is 3x2 pixels"):
        load_image(path, limits=ImageLimits(max_pixels=5))


def sdl_saved(tmp_path: Path, name: str) -> Path:
    import sdl2
    from sdl2 import sdlimage

    pixels = np.zeros((7, 9, 4), np.uint8)
    surface = sdl2.SDL_CreateRGBSurfaceWithFormatFrom(
        pixels.ctypes.data_as(ctypes.c_void_p), 9, 7, 32, 36, sdl2.SDL_PIXELFORMAT_ABGR8888)
    path = tmp_path / name
    try:
        if name.endswith(".jpg"):
            assert sdlimage.IMG_SaveJPG(surface, str(path).encode(), 90) == 0
        else:
            assert sdl2.SDL_SaveBMP(surface, str(path).encode()) == 0
    finally:
        sdl2.SDL_FreeSurface(surface)
    return path


def test_each_header_gives_the_size_the_decoder_finds(tmp_path):
    files = [write_png(tmp_path / "a.png", 9, 7), sdl_saved(tmp_path, "a.jpg"),
             sdl_saved(tmp_path, "a.bmp")]
    ppm = tmp_path / "a.ppm"
    ppm.write_bytes(b"P6\n# a comment\n9 7\n255\n" + bytes(9 * 7 * 3))
    tga = tmp_path / "a.tga"
    tga.write_bytes(struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 9, 7, 32, 8)
                    + bytes(9 * 7 * 4))
    for path in (*files, ppm, tga):
        assert declared_size(path) == (9, 7), path.name
        assert load_image(path).shape == (7, 9, 4), path.name


@pytest.mark.parametrize(("head", "size"), [
    (b"GIF89a" + struct.pack("<HH", 20000, 300), (20000, 300)),
    (b"qoif" + struct.pack(">II", 30000, 2), (30000, 2)),
    (b"RIFF\0\0\0\0WEBPVP8X\0\0\0\0\0\0\0\0" + (29999).to_bytes(3, "little")
     + (9).to_bytes(3, "little"), (30000, 10)),
    (b"RIFF\0\0\0\0WEBPVP8L\0\0\0\0\x2f" + struct.pack("<I", 99 | (49 << 14)), (100, 50)),
    (b"II*\0" + struct.pack("<IH", 8, 2) + struct.pack("<HHII", 256, 4, 1, 40000)
     + struct.pack("<HHIHH", 257, 3, 1, 20000, 0), (40000, 20000)),
    (b"\x0a\x05\x01\x08" + struct.pack("<HHHH", 0, 0, 19999, 9) + bytes(60), (20000, 10)),
    (b"BM" + bytes(12) + struct.pack("<Iii", 40, 20000, -300), (20000, 300)),
    (b"\xff\xd8\xff\xe0" + struct.pack(">H", 4) + b"JF" + b"\xff\xc2"
     + struct.pack(">HBHH", 11, 8, 300, 20000), (20000, 300)),
    (b"not an image at all", None),
])
def test_headers_are_read_for_the_formats_sdl_image_decodes(tmp_path, head, size):
    path = tmp_path / "picture"
    path.write_bytes(head)
    assert declared_size(path) == size
