"""Command line baker: ``python -m guikit.bake MESH.obj --rays 32 [--out FILE]``.

It bakes per-vertex ambient access for an OBJ mesh (through the disk cache,
so the same mesh and parameters are baked once) and writes it as .npy (V
float32 values) or as an OBJ whose vertex colours are the access. On a
terminal it draws a progress bar on stderr; otherwise it prints nothing but
errors. Errors are one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from pathlib import Path
from typing import TextIO

import numpy as np

from guikit.bake.ao import bake_vertex_ao
from guikit.bake.cache import cached_bake, save_npy_atomic
from guikit.meshio import load_obj, save_obj

EXIT_OK = 0
EXIT_ERROR = 2
OUTPUT_SUFFIXES = (".npy", ".obj")


class ProgressBar:
    """A one-line progress bar: triangles done, rays per second and time left.

    Args:
        stream: Where to draw (a terminal).
        rays: Rays per triangle, to turn triangles into a ray rate.
        width: Characters of the bar itself.
        clock: Seconds, monotonic (a parameter so tests can drive it).
    """

    def __init__(self, stream: TextIO, rays: int, width: int = 30, clock=time.perf_counter
                 ) -> None:
        self.stream = stream
        self.rays = rays
        self.width = width
        self.clock = clock
        self.started = clock()

    def line(self, done: int, total: int) -> str:
        """The bar's text for `done` of `total` triangles."""
        elapsed = max(self.clock() - self.started, 1e-9)
        fraction = done / total if total else 1.0
        filled = int(self.width * fraction)
        rate = done * self.rays / elapsed
        left = elapsed * (total - done) / done if done else math.inf
        eta = f"{left:5.1f} s left" if math.isfinite(left) else "  ? s left"
        return (f"[{'#' * filled}{'.' * (self.width - filled)}] {done}/{total} triangles  "
                f"{rate / 1e6:6.2f} Mrays/s  {eta}")

    def __call__(self, done: int, total: int) -> None:
        self.stream.write("\r" + self.line(done, total))
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m guikit.bake",
        description="Bake per-vertex ambient occlusion of an OBJ mesh by ray casting.",
    )
    parser.add_argument("mesh", type=Path, help="the .obj mesh to bake")
    parser.add_argument("--rays", type=int, default=32, help="rays per triangle (default 32)")
    parser.add_argument("--max-distance", type=float, default=None,
                        help="hits farther than this do not occlude (default: no limit)")
    parser.add_argument("--out", type=Path, default=None,
                        help="output .npy (access per vertex) or .obj (access as vertex "
                             "colours); default MESH.ao.npy")
    parser.add_argument("--cosine", action="store_true",
                        help="cosine-weighted directions instead of uniform")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--cache-dir", type=Path, default=None,
                        help="bake cache folder (default: the user cache dir, or "
                             "$GUIKIT_BAKE_CACHE)")
    parser.add_argument("--no-cache", action="store_true", help="always bake, store nothing")
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings (e.g. zero-area triangles skipped) as one plain line, like the errors."""
    print(f"guikit.bake: warning: {message}", file=sys.stderr)


def _fail(message: str) -> int:
    print(f"guikit.bake: error: {message}", file=sys.stderr)
    return EXIT_ERROR


def main(argv: list[str] | None = None) -> int:
    """Run the baker; returns the exit status (0, or 2 on any error)."""
    args = build_parser().parse_args(argv)
    warnings.showwarning = _show_warning
    out = args.out if args.out is not None else args.mesh.with_suffix(".ao.npy")
    if out.suffix.lower() not in OUTPUT_SUFFIXES:
        return _fail(f"{out}: output must end in .npy or .obj")
    if args.rays < 1:
        return _fail(f"--rays must be at least 1, got {args.rays}")
    if args.max_distance is not None and not args.max_distance > 0:
        return _fail(f"--max-distance must be positive, got {args.max_distance}")
    try:
        mesh = load_obj(args.mesh)
    except FileNotFoundError:
        return _fail(f"{args.mesh}: no such file")
    except (OSError, ValueError) as exc:
        return _fail(str(exc) if isinstance(exc, ValueError) else f"{args.mesh}: {exc}")
    progress = ProgressBar(sys.stderr, args.rays) if sys.stderr.isatty() else None
    options = dict(rays=args.rays, max_distance=args.max_distance, seed=args.seed,
                   weighting="cosine" if args.cosine else "uniform", progress=progress)
    try:
        if args.no_cache:
            access = bake_vertex_ao(mesh.positions, mesh.indices, **options)
        else:
            access = cached_bake(mesh.positions, mesh.indices, cache_dir=args.cache_dir,
                                 **options)
    except ValueError as exc:
        return _fail(f"{args.mesh}: {exc}")
    try:
        if out.suffix.lower() == ".npy":
            save_npy_atomic(out, access)
        else:
            save_obj(out, mesh.positions, mesh.indices, colors=access)
    except OSError as exc:
        return _fail(f"{out}: cannot write: {exc.strerror or exc}")
    if progress is not None:
        mean = float(np.mean(access)) if len(access) else 1.0
        print(f"{len(access)} vertices, mean access {mean:.3f} -> {out}", file=sys.stderr)
    return EXIT_OK
