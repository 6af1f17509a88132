"""Command line baker: ``python -m guikit.bake MESH.obj [--rays N] [--texture SIZE] [--out FILE]``.

It bakes ambient access for an OBJ mesh through the disk cache (so the same
mesh and parameters are baked once): per vertex by default, written as .npy
(V float32 values) or as an OBJ whose vertex colours are the access; or,
with ``--texture SIZE``, into a SIZE x SIZE map over the mesh's UVs, written
as an 8-bit grey PNG (v = 1 on the top row) or .npy (float32, row 0 at
v = 0). On a terminal it draws a progress bar on stderr; otherwise it prints
nothing but errors. Every user error is one line on stderr and exit status
2, checked before any bake, and then nothing is written.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from pathlib import Path
from typing import NoReturn, TextIO

import numpy as np

from guikit.bake._memory import gib, memory_headroom, memory_shortfall
from guikit.bake.ao import bake_vertex_ao, check_bake_parameters, check_seed
from guikit.bake.cache import cached_bake, cached_texture_bake, save_npy_atomic
from guikit.bake.texture import bake_texture_ao, check_texture_size, map_to_image
from guikit.meshio import Mesh, atomic_output, load_obj, save_obj

EXIT_OK = 0
EXIT_ERROR = 2
OUTPUT_SUFFIXES = (".npy", ".obj")
TEXTURE_SUFFIXES = (".png", ".npy")
VERTEX_RAYS = 32
TEXTURE_RAYS = 64
# Peak memory of a vertex bake per triangle (the OBJ's arrays, the checked
# float64 copies, the octree's build and blocks, a batch of rays), measured
# on 10^5 to 10^6 triangles with some room; checked before the bake starts.
BYTES_PER_TRIANGLE = 1000
# Peak memory of reading an OBJ file per byte of it (its lines are parsed one
# at a time into compact arrays, then turned into the mesh's arrays).
OBJ_READ_FACTOR = 3
# Seconds to wait for a --scheduler to answer.
SCHEDULER_TIMEOUT = 10


class UsageError(Exception):
    """A bad command line or input: reported as one line, exit status 2."""


class ProgressBar:
    """A one-line progress bar: triangles (or texels) done, rays per second, time left.

    Args:
        stream: Where to draw (a terminal).
        rays: Rays per triangle, to turn triangles into a ray rate.
        width: Characters of the bar itself.
        clock: Seconds, monotonic (a parameter so tests can drive it).
        unit: What is counted ("triangles", "texels").
    """

    def __init__(self, stream: TextIO, rays: int, width: int = 30, clock=time.perf_counter,
                 unit: str = "triangles") -> None:
        self.stream = stream
        self.rays = rays
        self.unit = unit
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
        return (f"[{'#' * filled}{'.' * (self.width - filled)}] {done}/{total} {self.unit}  "
                f"{rate / 1e6:6.2f} Mrays/s  {eta}")

    def __call__(self, done: int, total: int) -> None:
        self.stream.write("\r" + self.line(done, total))
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


class _Parser(argparse.ArgumentParser):
    """argparse, but a bad command line is one line and exit status 2, like every error."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="python -m guikit.bake",
        description="Bake ambient occlusion of an OBJ mesh by ray casting, per vertex or "
                    "into a texture map.",
    )
    parser.add_argument("mesh", type=Path, help="the .obj mesh to bake")
    parser.add_argument("--rays", type=int, default=None,
                        help=f"rays per triangle or texel (default {VERTEX_RAYS}, "
                             f"{TEXTURE_RAYS} with --texture)")
    parser.add_argument("--max-distance", type=float, default=None,
                        help="hits farther than this do not occlude (default: no limit)")
    parser.add_argument("--texture", type=int, default=None, metavar="SIZE",
                        help="bake a SIZE x SIZE map over the mesh's UVs (OBJ vt)")
    parser.add_argument("--padding", type=int, default=4,
                        help="texels dilated around the UV charts (default 4)")
    parser.add_argument("--out", type=Path, default=None,
                        help="output: .npy (access per vertex) or .obj (access as vertex "
                             "colours), default MESH.ao.npy; with --texture .png (8-bit) or "
                             ".npy (float32), default MESH.ao.png")
    parser.add_argument("--cosine", action="store_true",
                        help="cosine-weighted directions instead of uniform")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--cache-dir", type=Path, default=None,
                        help="bake cache folder (default: the user cache dir, or "
                             "$GUIKIT_BAKE_CACHE)")
    parser.add_argument("--no-cache", action="store_true", help="always bake, store nothing")
    farm = parser.add_mutually_exclusive_group()
    farm.add_argument("--workers", type=int, default=None, metavar="N",
                      help="bake on a local Dask cluster of N worker processes "
                           "(needs guikit[farm])")
    farm.add_argument("--scheduler", default=None, metavar="ADDRESS",
                      help="bake on the Dask cluster whose scheduler is at ADDRESS "
                           "(tcp://host:8786; needs guikit[farm])")
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings (e.g. zero-area triangles skipped) as one plain line, like the errors."""
    print(f"guikit.bake: warning: {message}", file=sys.stderr)


def _fail(message: str) -> int:
    print(f"guikit.bake: error: {message}", file=sys.stderr)
    return EXIT_ERROR


def _output(args: argparse.Namespace) -> Path:
    texture = args.texture is not None
    out = args.out
    if out is None:
        out = args.mesh.with_suffix(".ao.png" if texture else ".ao.npy")
    allowed = TEXTURE_SUFFIXES if texture else OUTPUT_SUFFIXES
    if out.suffix.lower() not in allowed:
        raise UsageError(f"{out}: output must end in {' or '.join(allowed)}")
    if out.is_dir():
        raise UsageError(f"{out}: cannot write: it is a folder")
    return out


def _check_options(args: argparse.Namespace) -> None:
    """Every parameter checked before the mesh is read or memory is allocated."""
    if args.rays is None:
        args.rays = VERTEX_RAYS if args.texture is None else TEXTURE_RAYS
    if args.rays < 1:
        raise UsageError(f"--rays must be at least 1, got {args.rays}")
    if args.max_distance is not None and not args.max_distance > 0:
        raise UsageError(f"--max-distance must be positive, got {args.max_distance}")
    try:
        check_bake_parameters(args.rays, args.max_distance, "uniform")
    except ValueError as exc:
        raise UsageError(f"--rays {args.rays}: {exc}") from None
    try:
        check_seed(args.seed)
    except ValueError as exc:
        raise UsageError(f"--seed {args.seed}: {exc}") from None
    if args.texture is not None:
        try:
            check_texture_size(args.texture)
        except ValueError as exc:
            raise UsageError(f"--texture {args.texture}: {exc}") from None
    if args.padding < 0:
        raise UsageError(f"--padding must be at least 0, got {args.padding}")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be at least 1, got {args.workers}")


def _read_mesh(path: Path, texture: bool) -> Mesh:
    try:
        mesh = load_obj(path)
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UsageError(f"{path}: is a folder, not an OBJ file") from None
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:
        raise UsageError(f"{path}: {exc.strerror or exc}") from None
    if len(mesh.indices) == 0:
        raise UsageError(f"{path}: no triangles (the file is empty or has no 'f' lines)")
    if texture:
        if mesh.uvs is None:
            raise UsageError(f"{path}: has no UVs: a texture bake needs 'vt' texture "
                             "coordinates in its faces")
        line = mesh.missing_uv_line()
        if line is not None:
            raise UsageError(f"{path}:{line}: face has a corner without a texture coordinate "
                             "('vt'), which a texture bake needs")
    return mesh


def _bake(args: argparse.Namespace, mesh: Mesh, progress) -> np.ndarray:
    if args.workers is not None or args.scheduler is not None:
        return _bake_on_cluster(args, mesh, progress)
    options = dict(rays=args.rays, max_distance=args.max_distance, seed=args.seed,
                   weighting="cosine" if args.cosine else "uniform", progress=progress)
    if args.texture is not None:
        options.update(size=args.texture, padding=args.padding, name=str(args.mesh))
        if args.no_cache:
            return bake_texture_ao(mesh.positions, mesh.indices, mesh.uvs, **options)
        return cached_texture_bake(mesh.positions, mesh.indices, mesh.uvs,
                                   cache_dir=args.cache_dir, **options)
    if args.no_cache:
        return bake_vertex_ao(mesh.positions, mesh.indices, **options)
    return cached_bake(mesh.positions, mesh.indices, cache_dir=args.cache_dir, **options)


def _connect(args: argparse.Namespace):
    """The Dask client --workers or --scheduler asks for (one line when it cannot be had)."""
    from guikit.extras import MissingExtraError, require

    try:
        require("distributed", "--workers and --scheduler")
    except MissingExtraError as exc:
        raise UsageError(str(exc)) from None
    from guikit.bake.farm import local_client

    if args.workers is not None:
        return local_client(args.workers)
    from distributed import Client

    try:
        return Client(args.scheduler, timeout=SCHEDULER_TIMEOUT)
    except (OSError, TimeoutError, ValueError) as exc:
        raise UsageError(f"--scheduler {args.scheduler}: cannot connect: {exc}") from None


def _bake_on_cluster(args: argparse.Namespace, mesh: Mesh, progress) -> np.ndarray:
    """The same bake as here, as Dask tasks; through the same cache entry (same result)."""
    from guikit.bake.cache import _load, _store, cache_key, default_cache_dir, texture_cache_key
    from guikit.bake.farm import bake_scene

    weighting = "cosine" if args.cosine else "uniform"
    common = dict(rays=args.rays, max_distance=args.max_distance, seed=args.seed,
                  weighting=weighting)
    texture = args.texture
    path = None
    if not args.no_cache:
        key = (texture_cache_key(mesh.positions, mesh.indices, mesh.uvs, size=texture,
                                 padding=args.padding, name=str(args.mesh), **common)
               if texture is not None else cache_key(mesh.positions, mesh.indices, **common))
        path = Path(args.cache_dir or default_cache_dir()) / f"{key}.npy"
        cached = _load(path, (texture, texture) if texture is not None
                       else (len(mesh.positions),))
        if cached is not None:
            return cached
    part = (mesh.positions, mesh.indices, mesh.uvs) if texture is not None else \
        (mesh.positions, mesh.indices)
    client = _connect(args)
    try:
        tasks = None if progress is None else _TaskBar(progress)
        access = bake_scene([part], texture=texture, padding=args.padding, client=client,
                            progress=tasks, **common)[0]
    finally:
        cluster = getattr(client, "cluster", None) if args.workers is not None else None
        client.close()
        if cluster is not None:
            cluster.close()
    if path is not None:
        _store(path, access)
    return access


class _TaskBar:
    """Tasks done shown on the progress bar (its unit becomes "tasks")."""

    def __init__(self, bar: ProgressBar) -> None:
        self.bar = bar

    def __call__(self, done: int, total: int) -> None:
        from guikit.bake.farm import TASK_RAYS

        self.bar.unit = "tasks"
        self.bar.rays = TASK_RAYS  # about: the rate shown is an estimate
        self.bar(done, total)


def _write(out: Path, access: np.ndarray, mesh: Mesh, texture: bool) -> None:
    if out.suffix.lower() == ".npy":
        save_npy_atomic(out, access)
    elif texture:
        # Encoded here (no SDL in the baker) and written like the .npy: atomically,
        # with the umask's mode, or the mode of the file it replaces.
        from guikit.imageio import encode_png

        grey = map_to_image(access)
        rgba = np.concatenate([grey, np.full((*grey.shape[:2], 1), 255, np.uint8)], axis=2)
        with atomic_output(out) as handle:
            handle.write(encode_png(rgba))
    else:
        save_obj(out, mesh.positions, mesh.indices, colors=access)


def main(argv: list[str] | None = None) -> int:
    """Run the baker; returns the exit status (0, or 2 on any error)."""
    shown = warnings.showwarning
    warnings.showwarning = _show_warning
    try:
        return _run(argv)
    except UsageError as exc:
        return _fail(str(exc))
    finally:
        warnings.showwarning = shown


def _out_of_memory(what: str) -> UsageError:
    """The one line for a MemoryError: what ran out, and the limit it ran into."""
    room = memory_headroom()
    limit = f" ({room.limit}; {gib(room.bytes)} left)" if room is not None else ""
    return UsageError(f"{what}: out of memory{limit}")


def _check_mesh_memory(path: Path, mesh: Mesh, texture: bool) -> None:
    """Refuse, in one line, a mesh whose bake would not fit in what is left."""
    if texture:
        return  # the texture's own check (--texture) bounds a map bake's peak
    shortfall = memory_shortfall(len(mesh.indices) * BYTES_PER_TRIANGLE,
                                 f"{len(mesh.indices):,} triangles")
    if shortfall is not None:
        raise UsageError(f"{path}: {shortfall}")


def _run(argv: list[str] | None) -> int:
    args = build_parser().parse_args(argv)
    out = _output(args)
    _check_options(args)
    texture = args.texture is not None
    shortfall = memory_shortfall(args.mesh.stat().st_size * OBJ_READ_FACTOR,
                                 "reading it") if args.mesh.is_file() else None
    if shortfall is not None:
        raise UsageError(f"{args.mesh}: {shortfall}")
    try:
        mesh = _read_mesh(args.mesh, texture)
    except MemoryError:
        raise _out_of_memory(f"{args.mesh}: reading it") from None
    if not out.parent.is_dir():
        raise UsageError(f"{out}: cannot write: no folder {out.parent}")
    _check_mesh_memory(args.mesh, mesh, texture)
    progress = None
    if sys.stderr.isatty():
        progress = ProgressBar(sys.stderr, args.rays, unit="texels" if texture else "triangles")
    try:
        access = _bake(args, mesh, progress)
    except MemoryError:
        raise _out_of_memory(f"{args.mesh}: baking {len(mesh.indices):,} triangles") from None
    except ValueError as exc:
        message = str(exc)
        raise UsageError(message if message.startswith(str(args.mesh))
                         else f"{args.mesh}: {message}") from None
    try:
        _write(out, access, mesh, texture)
    except OSError as exc:
        raise UsageError(f"{out}: cannot write: {exc.strerror or exc}") from None
    except MemoryError:
        raise _out_of_memory(f"{out}: writing it") from None
    if progress is not None:
        mean = float(np.mean(access)) if access.size else 1.0
        what = f"{args.texture}x{args.texture} map" if texture else f"{len(access)} vertices"
        print(f"{what}, mean access {mean:.3f} -> {out}", file=sys.stderr)
    return EXIT_OK
