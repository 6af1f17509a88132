"""Rasterising new glyphs at the sizes of a 4K window at 200%, against pygame.freetype.

The first frame of a screen at a new size rasterises every glyph it shows (each glyph
and size once). Three ways, in one process, in alternating rounds, each round with
fresh fonts (nothing cached):

* ``guikit``: `Font.glyph_bitmap` for each character, as the renderers ask for it;
* ``guikit_list``: the same with the bitmap copied through freetype-py's `buffer`
  (a Python list of every byte), the code before the numpy view;
* ``pygame``: pygame.freetype's `Font.render_raw` for each character (the rasteriser
  pygame_gui's text goes through), the same font file and pixel size.

The figures are the medians over rounds; the ratio column is the median of each
round's guikit / pygame ratio. The load average is printed.

Run:  python bench/glyph_raster.py [--rounds 7]
"""

from __future__ import annotations

import argparse
import os
import statistics
import string
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
FONT = ROOT / "guikit" / "data" / "fonts" / "DejaVuSans.ttf"
TEXT = string.ascii_letters + string.digits + string.punctuation + "ÀÉÖÜàéöüçñß"
SIZES = (72, 96, 144)
"""Text sizes of the demo at 4K with UI and text at 200% (18-36 px designed, times 4)."""


def _list_pixels(source: Any) -> Any:
    """The bitmap copy before the numpy view: through freetype-py's list of bytes."""
    import freetype
    import numpy as np

    rows, width, pitch = source.rows, source.width, source.pitch
    flat = np.frombuffer(bytes(source.buffer), dtype=np.uint8)
    if source.pixel_mode == freetype.FT_PIXEL_MODE_BGRA:
        return flat.reshape(rows, abs(pitch) // 4, 4)[:, :width, [2, 1, 0, 3]].copy()
    return flat.reshape(rows, abs(pitch))[:, :width].copy()


def guikit_round(copy: Any = None) -> float:
    """Seconds to rasterise TEXT at SIZES with a fresh guikit Font (`copy`: the bitmap
    copy to use, None for guikit's own)."""
    from guikit.text import Font
    from guikit.text import font as font_module

    own = font_module._bitmap_pixels
    if copy is not None:
        font_module._bitmap_pixels = copy
    try:
        font = Font(FONT.read_bytes())
        glyphs = [font.glyph_index(character) for character in TEXT]
        start = time.perf_counter()
        for size in SIZES:
            for glyph in glyphs:
                font.glyph_bitmap(glyph, size)
        return time.perf_counter() - start
    finally:
        font_module._bitmap_pixels = own


def pygame_round() -> float:
    """Seconds to rasterise TEXT at SIZES with a fresh pygame.freetype Font."""
    import pygame.freetype

    font = pygame.freetype.Font(str(FONT), SIZES[0])
    start = time.perf_counter()
    for size in SIZES:
        for character in TEXT:
            font.render_raw(character, size=size)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    """Run the rounds and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame.freetype

    pygame.freetype.init()
    times: dict[str, list[float]] = {"guikit": [], "guikit_list": [], "pygame": []}
    ratios = []
    guikit_round()  # imports and FreeType's first face outside the rounds
    pygame_round()
    for index in range(args.rounds):
        order = ("guikit", "pygame", "guikit_list") if index % 2 == 0 else \
            ("guikit_list", "pygame", "guikit")
        seen = {}
        for name in order:
            seen[name] = {"guikit": guikit_round, "pygame": pygame_round,
                          "guikit_list": lambda: guikit_round(_list_pixels)}[name]()
            times[name].append(seen[name])
        ratios.append(seen["guikit"] / seen["pygame"])
    count = len(TEXT) * len(SIZES)
    print(f"{count} new glyphs ({len(TEXT)} characters at {', '.join(map(str, SIZES))} px), "
          f"median of {args.rounds} rounds; load average {os.getloadavg()[0]:.2f}")
    for name, samples in times.items():
        print(f"  {name:12} {statistics.median(samples) * 1000:8.1f} ms")
    print(f"  guikit / pygame: {statistics.median(ratios):.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
