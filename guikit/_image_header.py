"""The pixel size an image file declares, read from its header without decoding it.

`guikit.imageio` checks this size against its limits before any decoder runs,
so a small file that declares 20000 x 20000 pixels (3 GB once decoded) is refused
in microseconds. Formats whose header this does not read give None; their size
is checked after decoding.
"""

from __future__ import annotations

import struct
from pathlib import Path
from typing import BinaryIO

_HEAD = 64
"""Bytes read first: enough for every fixed header below."""

_JPEG_FRAMES = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}
"""The JPEG start-of-frame markers (0xC4, 0xC8 and 0xCC are not frames)."""


def declared_size(path: Path) -> tuple[int, int] | None:
    """(width, height) from the header of the image at `path`, or None when unknown.

    Reads PNG, JPEG, GIF, BMP, WebP, QOI, TIFF, PNM, PCX and (by its extension) TGA.

    Raises:
        OSError: when the file cannot be read.
    """
    with path.open("rb") as stream:
        head = stream.read(_HEAD)
        if head.startswith(b"\xff\xd8"):
            return _jpeg(stream)
        if head[:4] in (b"II*\x00", b"MM\x00*"):
            return _tiff(stream, head)
    if path.suffix.lower() == ".tga" and len(head) >= 18:
        return struct.unpack_from("<HH", head, 12)
    return _fixed_header(head)


def _fixed_header(head: bytes) -> tuple[int, int] | None:
    try:
        if head.startswith(b"\x89PNG\r\n\x1a\n"):
            return struct.unpack_from(">II", head, 16)
        if head[:6] in (b"GIF87a", b"GIF89a"):
            return struct.unpack_from("<HH", head, 6)
        if head.startswith(b"qoif"):
            return struct.unpack_from(">II", head, 4)
        if head.startswith(b"BM"):
            return _bmp(head)
        if head.startswith(b"RIFF") and head[8:12] == b"WEBP":
            return _webp(head)
        if head[:1] == b"P" and head[1:2] in b"123456" and head[2:3].isspace():
            return _pnm(head)
        if head[:1] == b"\x0a" and head[1:2] in b"\x00\x02\x03\x04\x05" \
                and head[2:3] == b"\x01" and len(head) >= 12:
            x_min, y_min, x_max, y_max = struct.unpack_from("<HHHH", head, 4)
            return x_max - x_min + 1, y_max - y_min + 1
    except struct.error:
        return None  # a header cut short: the decoder will say what is wrong
    return None


def _bmp(head: bytes) -> tuple[int, int]:
    (info_size,) = struct.unpack_from("<I", head, 14)
    if info_size == 12:  # the OS/2 header
        return struct.unpack_from("<HH", head, 18)
    width, height = struct.unpack_from("<ii", head, 18)
    return abs(width), abs(height)  # a negative height means top-down rows


def _webp(head: bytes) -> tuple[int, int] | None:
    kind = head[12:16]
    if kind == b"VP8 ":
        width, height = struct.unpack_from("<HH", head, 26)
        return width & 0x3FFF, height & 0x3FFF
    if kind == b"VP8L":
        (bits,) = struct.unpack_from("<I", head, 21)
        return 1 + (bits & 0x3FFF), 1 + ((bits >> 14) & 0x3FFF)
    if kind == b"VP8X":
        width = int.from_bytes(head[24:27], "little") + 1
        height = int.from_bytes(head[27:30], "little") + 1
        return width, height
    return None


def _pnm(head: bytes) -> tuple[int, int] | None:
    tokens: list[bytes] = []
    for line in head[2:].splitlines():
        tokens.extend(line.split(b"#", 1)[0].split())
        if len(tokens) >= 2:
            break
    try:
        return int(tokens[0]), int(tokens[1])
    except (IndexError, ValueError):
        return None


def _jpeg(stream: BinaryIO) -> tuple[int, int] | None:
    stream.seek(2)
    for _ in range(4096):  # segments before the frame header: a bounded walk
        marker = stream.read(2)
        while marker[:1] == b"\xff" and marker[1:2] == b"\xff":  # fill bytes
            marker = marker[1:] + stream.read(1)
        if len(marker) < 2 or marker[0] != 0xFF:
            return None
        code = marker[1]
        if code in (0xD8, 0x01) or 0xD0 <= code <= 0xD7:
            continue  # markers without a length
        length_bytes = stream.read(2)
        if len(length_bytes) < 2:
            return None
        (length,) = struct.unpack(">H", length_bytes)
        if code in _JPEG_FRAMES:
            frame = stream.read(5)
            if len(frame) < 5:
                return None
            height, width = struct.unpack_from(">HH", frame, 1)
            return width, height
        if code == 0xD9 or length < 2:
            return None
        stream.seek(length - 2, 1)
    return None


def _tiff(stream: BinaryIO, head: bytes) -> tuple[int, int] | None:
    order = "<" if head[:2] == b"II" else ">"
    (offset,) = struct.unpack_from(order + "I", head, 4)
    stream.seek(offset)
    count_bytes = stream.read(2)
    if len(count_bytes) < 2:
        return None
    (count,) = struct.unpack(order + "H", count_bytes)
    entries = stream.read(12 * min(count, 512))
    size: dict[int, int] = {}
    for start in range(0, len(entries) - 11, 12):
        tag, kind = struct.unpack_from(order + "HH", entries, start)
        if tag in (256, 257):
            fmt = "H" if kind == 3 else "I"
            (size[tag],) = struct.unpack_from(order + fmt, entries, start + 8)
    if 256 in size and 257 in size:
        return size[256], size[257]
    return None


__all__ = ["declared_size"]
