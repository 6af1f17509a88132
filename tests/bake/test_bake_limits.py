"""The baker under the process's own memory limits, bad seeds and odd arguments.

Issue 19's bake items: the memory checks read RLIMIT_AS and the cgroup's
limit, not the machine's free memory (11); seeds outside 64 bits and
negative seeds get one clear line naming the value, for vertex and texture
bakes alike (12, 22); a one-element `occluders` and infinite normals are
named (22); outputs respect the umask (23). The memory tests run the real
command line in a child process under a real RLIMIT_AS.
"""

from __future__ import annotations

import os
import resource
import stat
import subprocess
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from guikit.bake import bake_texture_ao, bake_vertex_ao, shapes
from guikit.bake._memory import memory_headroom
from guikit.meshio import load_obj, save_obj

FLOOR = shapes.uv_grid(cells=2)


def write_obj_fast(path: Path, positions: np.ndarray, indices: np.ndarray) -> None:
    """An OBJ file written with numpy's formatting (save_obj is slower on big meshes)."""
    with open(path, "w", encoding="ascii") as handle:
        np.savetxt(handle, positions, fmt="v %.6f %.6f %.6f")
        np.savetxt(handle, indices + 1, fmt="f %d %d %d")


def baseline_vm_bytes() -> int:
    """The virtual size of a Python that has imported the baker's command line."""
    code = ("import guikit.bake.cli, guikit.bake.octree\n"
            "print(open('/proc/self/status').read().split('VmSize:')[1].split()[0])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=120)
    return int(out.stdout) * 1024


def run_limited(limit: int, *args: str | Path, cache: Path) -> subprocess.CompletedProcess[str]:
    """`python -m guikit.bake ARGS` under an address-space limit of `limit` bytes."""
    def limit_memory() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    env = {**os.environ, "GUIKIT_BAKE_CACHE": str(cache), "NUMBA_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "guikit.bake", *map(str, args)],
                          capture_output=True, text=True, env=env, timeout=300,
                          preexec_fn=limit_memory)


def assert_one_line(result: subprocess.CompletedProcess[str], *parts: str) -> None:
    assert result.returncode == 2, result.stderr[-2000:]
    assert "Traceback" not in result.stderr and "MemoryError" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    for part in parts:
        assert part in result.stderr, result.stderr


@pytest.fixture
def uv_obj(tmp_path: Path) -> Path:
    path = tmp_path / "floor.obj"
    save_obj(path, *FLOOR[:2], uvs=FLOOR[2])
    return path


def test_the_headroom_is_the_address_space_limit_when_it_is_tightest() -> None:
    code = ("import resource; resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))\n"
            "from guikit.bake._memory import memory_headroom\n"
            "room = memory_headroom(); print(room.bytes, '|', room.limit)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60).stdout
    room, limit = out.split("|")
    assert "RLIMIT_AS" in limit and "1.0 GiB" in limit
    assert 0 < int(room) < 1 << 30
    unlimited = memory_headroom()
    assert unlimited is not None and "RLIMIT_AS" not in unlimited.limit


@pytest.mark.parametrize(("size", "limit_gib"), [(8192, 1.5), (16384, 2.5)])
def test_a_texture_too_large_for_the_address_space_limit_is_one_line(
    uv_obj: Path, tmp_path: Path, size: int, limit_gib: float
) -> None:
    # 8192 needs 2 GiB: below the machine's free memory (the old check passed
    # it and the bake died in a MemoryError traceback), above what 1.5 GiB of
    # address space leaves.
    result = run_limited(int(limit_gib * 2**30), uv_obj, "--texture", str(size), "--no-cache",
                         cache=tmp_path / "cache")
    assert_one_line(result, f"--texture {size}: size {size} needs", "RLIMIT_AS")
    assert not (tmp_path / "floor.ao.png").exists()


def test_a_mesh_too_large_for_the_address_space_limit_is_one_line(tmp_path: Path) -> None:
    # 80,000 triangles (about 80 MB to bake) with 40 MB of address space to spare.
    positions, indices = shapes.sphere_scene(count=16, subdivisions=3, seed=2)
    positions, indices = shapes.merge(*[(positions + 20.0 * k, indices) for k in range(5)])
    path = tmp_path / "big.obj"
    write_obj_fast(path, positions, indices)
    limit = baseline_vm_bytes() + (40 << 20)
    result = run_limited(limit, path, "--no-cache", cache=tmp_path / "cache")
    assert_one_line(result, "big.obj: 102,400 triangles needs", "RLIMIT_AS")


def test_reading_an_obj_holds_compact_arrays_not_python_tuples(tmp_path: Path) -> None:
    # A 10-million-triangle OBJ (344 MB) ran out of 4 GB inside the reader:
    # it held about 700 bytes per triangle in Python tuples at its peak.
    positions, indices = shapes.sphere_scene(count=4, subdivisions=3, seed=1)  # 5,120
    path = tmp_path / "spheres.obj"
    write_obj_fast(path, positions, indices)
    tracemalloc.start()
    try:
        mesh = load_obj(path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert np.array_equal(mesh.indices, indices)
    assert peak / len(indices) < 300, f"{peak / len(indices):.0f} bytes per triangle"


@pytest.mark.parametrize("seed", [2**70, -1, 2**64, 1.5, True])
def test_out_of_range_seeds_name_the_value_for_both_bakes(seed) -> None:
    shown = repr(seed) if not isinstance(seed, int) or isinstance(seed, bool) else str(seed)
    message = rf"seed must be an integer from 0 to 2\*\*64 - 1, got {shown}"
    with pytest.raises(ValueError, match=message.replace(".", r"\.")):
        bake_vertex_ao(*shapes.box(), rays=4, seed=seed)
    with pytest.raises(ValueError, match=message.replace(".", r"\.")):
        bake_texture_ao(*FLOOR, size=8, rays=4, seed=seed)


def test_the_largest_seed_works_for_both_bakes() -> None:
    assert bake_vertex_ao(*shapes.box(), rays=4, seed=2**64 - 1).shape == (8,)
    assert bake_texture_ao(*FLOOR, size=8, rays=4, seed=2**64 - 1).shape == (8, 8)


@pytest.mark.parametrize("seed", ["1180591620717411303424", "-1"])
@pytest.mark.parametrize("texture", [False, True])
def test_the_cli_names_a_bad_seed_in_one_line(uv_obj: Path, tmp_path: Path, seed: str,
                                             texture: bool) -> None:
    args = [str(uv_obj), "--seed", seed, "--cache-dir", str(tmp_path / "cache")]
    if texture:
        args += ["--texture", "8"]
    result = subprocess.run([sys.executable, "-m", "guikit.bake", *args], capture_output=True,
                            text=True, timeout=120)
    assert_one_line(result, f"--seed {seed}: seed must be an integer from 0 to 2**64 - 1, "
                            f"got {seed}")


def test_a_one_element_occluders_is_named() -> None:
    with pytest.raises(ValueError, match=r"occluders must be a \(positions, indices\) pair, "
                                         r"got a tuple of 1"):
        bake_texture_ao(*FLOOR, size=8, rays=4, occluders=(shapes.box()[0],))
    with pytest.raises(ValueError, match=r"occluders: indices\[0, 0\] = 9 is out of range"):
        bake_texture_ao(*FLOOR, size=8, rays=4, occluders=(shapes.box()[0], [[9, 0, 1]]))


def test_infinite_normals_are_named_not_called_zero() -> None:
    normals = np.tile([0.0, 1.0, 0.0], (len(FLOOR[0]), 1))
    normals[3, 1] = np.inf
    with pytest.raises(ValueError, match=r"mesh: normals\[3, 1\] is inf: every value must be "
                                         r"finite"):
        bake_texture_ao(*FLOOR, size=8, rays=4, normals=normals)
    normals[3, 1] = 0.0
    normals[3, 0] = 0.0
    with pytest.raises(ValueError, match="normals are zero or cancel out"):
        bake_texture_ao(*FLOOR, size=8, rays=4, normals=normals * 0.0)


@pytest.mark.parametrize("out_name", ["ao.npy", "ao.obj", "map.npy", "map.png"])
def test_outputs_respect_the_umask_and_keep_a_replaced_files_mode(
    uv_obj: Path, tmp_path: Path, out_name: str
) -> None:
    texture = out_name.startswith("map")
    out = tmp_path / out_name
    args = [sys.executable, "-m", "guikit.bake", str(uv_obj), "--rays", "4", "--no-cache",
            "--out", str(out)] + (["--texture", "8"] if texture else [])

    def umask_022() -> None:
        os.umask(0o022)

    subprocess.run(args, check=True, timeout=120, preexec_fn=umask_022)
    assert stat.S_IMODE(out.stat().st_mode) == 0o644
    out.chmod(0o640)
    subprocess.run(args, check=True, timeout=120, preexec_fn=umask_022)
    assert stat.S_IMODE(out.stat().st_mode) == 0o640
