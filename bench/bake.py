"""Benchmark: guikit.bake's octree `intersects` against embreex's OCCLUDED query.

The scene is the issue's: 20 icospheres of subdivision 4 (radii 0.3 to 1,
centres in a 6-unit cube, seed 0; 102,400 triangles) with 32 rays per
triangle from the centroids lifted 0.001 along the normals, uniform over the
hemisphere, as the bake casts them (3,276,800 rays). Both ray casters get the
same float32 rays and tfar = inf in the same run; the script prints the
octree's build time, the first call's compile time (zero when numba's disk
cache is warm), median rays per second of each over several repeats, and
the ratio. guikit uses every core numba is given; embreex's loop is one
thread.

With --texture (or --texture-only) it also bakes the demo scene's floor
into a SIZE x SIZE AO map (default 1024, 64 rays per texel, rays 0.5 long,
the rest of the scene as occluders) and reports the whole bake's time and its
rate in texel rays per second, against Embree casting the same texel rays
(`guikit.bake.texture.texture_rays`) in the same run, alternating.

With --farm (or --farm-only) it bakes a scene of 8 icospheres (20,480
triangles each, 64 unbounded rays per triangle) with `guikit.bake.bake_scene`
on a Dask LocalCluster of one worker process and on one of two, alternating,
and prints the speed-up (the target is 1.8x) and whether the results are
bit-identical.

Usage: python bench/bake.py [--repeats N] [--threads N] [--texture | --texture-only]
                            [--size SIZE] [--max-distance D] [--farm | --farm-only]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numba
import numpy as np

from guikit.bake import ORIGIN_OFFSET, Octree, hemisphere_directions
from guikit.bake.octree import triangle_normals
from guikit.bake.shapes import sphere_scene

RAYS_PER_TRIANGLE = 32


def bake_rays(positions: np.ndarray, indices: np.ndarray, seed: int = 0):
    """The bake's rays: RAYS_PER_TRIANGLE per triangle, float32 origins and directions."""
    normals, _ = triangle_normals(positions, indices.astype(np.int64))
    origins = positions[indices].mean(axis=1) + ORIGIN_OFFSET * normals
    directions = hemisphere_directions(normals, RAYS_PER_TRIANGLE, np.random.default_rng(seed))
    return (
        np.repeat(origins, RAYS_PER_TRIANGLE, axis=0).astype(np.float32),
        directions.reshape(-1, 3).astype(np.float32),
    )


def timed(fn, repeats: int) -> tuple[list[float], object]:
    times, result = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - started)
    return times, result


def per_core(ours, theirs, n: int, repeats: int) -> tuple[float, float, float]:
    """Rays per second of CPU time, guikit on one numba thread against Embree's one, alternating.

    On a shared machine a second thread or process may get no more of the CPU
    (measured here: two spinning processes did 1.1x the work of one at load
    9 on 2 cores), so wall-clock ratios of 2 threads against 1 say more about
    the load than the code; CPU time per ray does not.

    Returns:
        (guikit rays/s, Embree rays/s, median of per-round ratios).
    """
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        ours_cpu, theirs_cpu = [], []
        for _ in range(repeats):
            started = time.process_time()
            ours()
            ours_cpu.append(time.process_time() - started)
            started = time.process_time()
            theirs()
            theirs_cpu.append(time.process_time() - started)
    finally:
        numba.set_num_threads(threads)
    ratios = [e / o for o, e in zip(ours_cpu, theirs_cpu, strict=True)]
    return (n / statistics.median(ours_cpu), n / statistics.median(theirs_cpu),
            statistics.median(ratios))


def floor_and_occluders():
    """The demo scene's floor (with its UVs) and every other object as one occluder mesh."""
    from guikit.scene.geometry import merge
    from guikit.scene.scene import demo_scene

    scene = demo_scene()
    floor = scene.objects[0].mesh
    rest = merge([o.mesh for o in scene.objects[1:]])[0]
    return floor, (rest.positions, rest.indices.astype(np.int64))


def embree_texel_access(scene, samples, rays: int, limit: float, chunk: int = 32768):
    """Embree's access per texel on the bake's own rays, made and cast a chunk at a time.

    Returns:
        (access per texel, seconds Embree spent casting, not making the rays).
    """
    from guikit.bake.texture import texture_rays

    access = np.empty(len(samples))
    seconds = 0.0
    for first in range(0, len(samples), chunk):
        part = samples.subset(slice(first, first + chunk))
        origins, directions = texture_rays(part, rays)
        tfar = np.full(len(origins), limit, np.float32)
        started = time.perf_counter()
        result = scene.run(origins, directions, dists=tfar, query="OCCLUDED")
        seconds += time.perf_counter() - started
        access[first:first + len(part)] = 1.0 - (result == 0).reshape(-1, rays).mean(axis=1)
    return access, seconds


def texture_bench(args) -> None:
    """The floor's AO map: whole bake time, and the texel rays against Embree's."""
    from embreex import rtcore_scene
    from embreex.mesh_construction import TriangleMesh

    from guikit.bake import bake_texture_ao
    from guikit.bake.texture import TexelSamples, sample_access, texture_rays

    floor, occluders = floor_and_occluders()
    size, rays, limit = args.size, 64, args.max_distance
    faces = floor.indices.astype(np.int64)
    bake_texture_ao(floor.positions, faces, floor.uvs, size=8, rays=1, occluders=occluders)
    bake_times = []
    for _ in range(args.repeats):
        started = time.perf_counter()
        bake_texture_ao(floor.positions, faces, floor.uvs, size=size, rays=rays,
                        max_distance=limit, occluders=occluders)
        bake_times.append(time.perf_counter() - started)
    samples = TexelSamples(floor.positions, faces, floor.uvs, size)
    n = len(samples) * rays
    bake = statistics.median(bake_times)
    print(f"texture bake: floor {size}x{size}, {len(samples):,} covered texels, {rays} rays, "
          f"max distance {limit}: {n:,} texel rays")
    print(f"whole bake_texture_ao (raster, octree, rays, dilation): median {bake:.2f} s over "
          f"{args.repeats} ({', '.join(f'{t:.2f}' for t in bake_times)}), "
          f"{n / bake / 1e6:.2f} M texel rays/s")

    points = np.vstack([floor.positions, occluders[0]])
    tris = np.vstack([faces, occluders[1] + len(floor.positions)])
    tree = Octree(points, tris)
    scene = rtcore_scene.EmbreeScene()
    TriangleMesh(scene, points.astype(np.float32), tris.astype(np.int32))
    ours_times, embree_times = [], []
    for _ in range(args.repeats):
        started = time.perf_counter()
        ours = sample_access(samples, tree, rays=rays, limit=limit, seed=0,
                             weighting="uniform")
        ours_times.append(time.perf_counter() - started)
        theirs, seconds = embree_texel_access(scene, samples, rays, limit)
        embree_times.append(seconds)
    same = float(np.mean(np.abs(ours - theirs) < 1e-6))
    ours_rate, embree_rate = n / statistics.median(ours_times), n / statistics.median(embree_times)
    ratios = [e / o for o, e in zip(ours_times, embree_times, strict=True)]
    print(f"texels with the same access as Embree's on the same rays: {same * 100:.3f}%")
    print(f"guikit texel rays (made and cast in the kernel): median {ours_rate / 1e6:.2f} M/s "
          f"({', '.join(f'{n / t / 1e6:.2f}' for t in ours_times)})")
    print(f"embreex OCCLUDED on the same rays, 1 thread:     median {embree_rate / 1e6:.2f} M/s "
          f"({', '.join(f'{n / t / 1e6:.2f}' for t in embree_times)})")
    print(f"ratio guikit / embree: {ours_rate / embree_rate:.2f}x (median of per-run ratios "
          f"{statistics.median(ratios):.2f}x); whole bake / embree's cast: "
          f"{(n / bake) / embree_rate:.2f}x")

    def cast_all() -> None:
        for first in range(0, len(samples), 32768):
            origins, directions = texture_rays(samples.subset(slice(first, first + 32768)), rays)
            tfar = np.full(len(origins), limit, np.float32)
            scene.run(origins, directions, dists=tfar, query="OCCLUDED")

    ours_core, theirs_core, core_ratio = per_core(
        lambda: sample_access(samples, tree, rays=rays, limit=limit, seed=0,
                              weighting="uniform"), cast_all, n, args.repeats)
    print(f"per core (CPU time, one thread each; Embree's includes making its rays): guikit "
          f"{ours_core / 1e6:.2f} M/s, embree {theirs_core / 1e6:.2f} M/s: "
          f"{ours_core / theirs_core:.2f}x (median of per-round ratios {core_ratio:.2f}x)")
    print(f"load average after: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")


def farm_bench(args) -> None:
    """A scene of 8 meshes baked on a LocalCluster of 1 worker process and of 2, alternating."""
    from distributed import Client, LocalCluster

    from guikit.bake import bake_scene
    from guikit.bake.shapes import icosphere

    rng = np.random.default_rng(1)
    meshes = []
    for _ in range(8):
        positions, indices = icosphere(args.farm_subdivisions, radius=rng.uniform(0.4, 1.0),
                                       center=rng.uniform(-3.0, 3.0, 3))
        meshes.append((positions, indices))
    triangles = sum(len(m[1]) for m in meshes)
    rays = 64
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"\nscene bake on Dask: 8 meshes, {triangles:,} triangles, {rays} rays each "
          f"({triangles * rays:,} rays), unbounded; workers: 1 process vs 2, one thread each; "
          f"load average before: {load}")
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=":0", env={"NUMBA_NUM_THREADS": "1"})
    client = Client(cluster)
    try:
        bake_scene(meshes, rays=1, client=client)  # numba loads in both workers
        times: dict[int, list[float]] = {1: [], 2: []}
        results = {}
        for _ in range(args.repeats):
            for n in (1, 2):
                cluster.scale(n)
                client.wait_for_workers(n, timeout=120)
                while len(client.scheduler_info()["workers"]) != n:
                    time.sleep(0.1)  # scaling down: until the second worker has gone
                if n == 2:
                    bake_scene(meshes, rays=1, client=client)  # the new worker loads numba
                started = time.perf_counter()
                results[n] = bake_scene(meshes, rays=rays, client=client)
                times[n].append(time.perf_counter() - started)
        same = all(np.array_equal(a, b) for a, b in zip(results[1], results[2], strict=True))
        one, two = statistics.median(times[1]), statistics.median(times[2])
        ratios = [a / b for a, b in zip(times[1], times[2], strict=True)]
        print(f"1 worker:  median {one:.2f} s ({', '.join(f'{t:.2f}' for t in times[1])}), "
              f"{triangles * rays / one / 1e6:.2f} Mrays/s")
        print(f"2 workers: median {two:.2f} s ({', '.join(f'{t:.2f}' for t in times[2])}), "
              f"{triangles * rays / two / 1e6:.2f} Mrays/s")
        print(f"speed-up 2 workers / 1: {one / two:.2f}x (median of per-round ratios "
              f"{statistics.median(ratios):.2f}x; target >= 1.8x); results bit-identical: {same}")
        load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
        print(f"load average after: {load}")
    finally:
        client.close()
        cluster.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads", type=int, default=None, help="numba threads (default all)")
    parser.add_argument("--texture", action="store_true", help="also bench the texture bake")
    parser.add_argument("--texture-only", action="store_true", help="only the texture bake")
    parser.add_argument("--size", type=int, default=1024, help="texture size (default 1024)")
    parser.add_argument("--max-distance", type=float, default=0.5,
                        help="texture rays' length (default 0.5, the scene's AO radius)")
    parser.add_argument("--farm", action="store_true",
                        help="also bench a scene bake on 1 and 2 Dask worker processes")
    parser.add_argument("--farm-only", action="store_true", help="only the Dask scene bake")
    parser.add_argument("--farm-subdivisions", type=int, default=5,
                        help="icosphere subdivisions of the 8 meshes (default 5: 20,480 "
                             "triangles each)")
    args = parser.parse_args()
    if args.farm_only:
        farm_bench(args)
        return
    if args.threads:
        numba.set_num_threads(args.threads)
    if args.texture_only:
        texture_bench(args)
        return

    positions, indices = sphere_scene(count=20, subdivisions=4, seed=0)
    origins, directions = bake_rays(positions, indices)
    n = len(origins)
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"scene: {len(indices):,} triangles, {n:,} rays, numba threads: "
          f"{numba.get_num_threads()}, cpus: {os.cpu_count()}, load average before: {load}")

    started = time.perf_counter()
    Octree(positions[:3], np.array([[0, 1, 2]]))  # loads or compiles the build kernels
    build_compile = time.perf_counter() - started
    tree = Octree(positions, indices)
    s = tree.stats
    print(f"octree build: {s.build_seconds * 1e3:.0f} ms ({s.node_count:,} nodes, depth "
          f"{s.depth}, {s.leaf_count:,} leaves, {s.mean_triangles_per_leaf:.1f} triangles per "
          f"leaf on average, max {s.max_triangles_per_leaf})")
    started = time.perf_counter()
    tree.intersects(origins[:1], directions[:1])
    compile_s = time.perf_counter() - started
    print(f"first call (numba load or compile): build {build_compile:.2f} s, "
          f"intersects {compile_s:.2f} s")

    from embreex import rtcore_scene
    from embreex.mesh_construction import TriangleMesh

    started = time.perf_counter()
    scene = rtcore_scene.EmbreeScene()
    TriangleMesh(scene, positions.astype(np.float32), indices.astype(np.int32))
    tfar = np.full(n, np.inf, np.float32)
    scene.run(origins[:1], directions[:1], dists=tfar[:1], query="OCCLUDED")  # commits the BVH
    embree_build = time.perf_counter() - started

    # Alternate the two, so a change in the machine's load hits both alike.
    ours_times, embree_times = [], []
    for _ in range(args.repeats):
        times, ours = timed(lambda: tree.intersects(origins, directions), 1)
        ours_times += times
        times, embree = timed(
            lambda: scene.run(origins, directions, dists=tfar, query="OCCLUDED"), 1
        )
        embree_times += times

    agree = float(np.mean(ours == (embree == 0)))
    ours_rate = n / statistics.median(ours_times)
    embree_rate = n / statistics.median(embree_times)
    print(f"occluded fraction: guikit {ours.mean():.4f}, embree {(embree == 0).mean():.4f}, "
          f"agreement {agree * 100:.3f}%")
    print(f"embree build (scene commit): {embree_build * 1e3:.0f} ms")
    print(f"guikit intersects: median {ours_rate / 1e6:.2f} Mrays/s over {args.repeats} runs "
          f"({', '.join(f'{n / t / 1e6:.2f}' for t in ours_times)})")
    print(f"embreex OCCLUDED:  median {embree_rate / 1e6:.2f} Mrays/s over {args.repeats} runs "
          f"({', '.join(f'{n / t / 1e6:.2f}' for t in embree_times)})")
    pair_ratios = [e / o for o, e in zip(ours_times, embree_times, strict=True)]
    print(f"ratio guikit / embree: {ours_rate / embree_rate:.2f}x (median of per-run ratios "
          f"{statistics.median(pair_ratios):.2f}x)")
    ours_core, theirs_core, core_ratio = per_core(
        lambda: tree.intersects(origins, directions),
        lambda: scene.run(origins, directions, dists=tfar, query="OCCLUDED"), n, args.repeats)
    print(f"per core (CPU time, one thread each): guikit {ours_core / 1e6:.2f} Mrays/s, embree "
          f"{theirs_core / 1e6:.2f} Mrays/s: {ours_core / theirs_core:.2f}x (median of "
          f"per-round ratios {core_ratio:.2f}x; the moonshot is 1.0x)")
    print(f"load average after: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    if args.texture:
        texture_bench(args)
    if args.farm:
        farm_bench(args)


if __name__ == "__main__":
    main()
