"""guikit.meshio: OBJ reading (every index form, errors by line) and atomic writing."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from guikit.meshio import Mesh, load_obj, save_obj


def write(tmp_path: Path, text: str, name: str = "mesh.obj") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


SQUARE = """\
# a unit square as one quad, with normals and texture coordinates
mtllib square.mtl
o square
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl grey
s off
f 1/1/1 2/2/1 3/3/1 4/4/1
"""


def test_reads_a_quad_as_two_triangles(tmp_path: Path) -> None:
    mesh = load_obj(write(tmp_path, SQUARE))
    assert isinstance(mesh, Mesh)
    assert mesh.positions.dtype == np.float32 and mesh.positions.shape == (4, 3)
    assert mesh.indices.dtype == np.int32
    assert mesh.indices.tolist() == [[0, 1, 2], [0, 2, 3]]
    assert np.allclose(mesh.normals, [[0, 0, 1]] * 4)
    assert mesh.colors is None


@pytest.mark.parametrize("face", ["f 1 2 3", "f 1/1 2/2 3/3", "f 1//1 2//1 3//1",
                                  "f 1/1/1 2/2/1 3/3/1", "f -3/-3/-1 -2/-2/-1 -1/-1/-1"])
def test_every_index_form_gives_the_same_triangle(tmp_path: Path, face: str) -> None:
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n" + face + "\n"
    mesh = load_obj(write(tmp_path, text))
    assert mesh.indices.tolist() == [[0, 1, 2]]


def test_negative_indices_count_back_from_the_latest_vertex(tmp_path: Path) -> None:
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n"
    assert load_obj(write(tmp_path, text)).indices.tolist() == [[0, 1, 2], [1, 3, 2]]


def test_polygons_become_triangle_fans(tmp_path: Path) -> None:
    angles = np.linspace(0, 2 * np.pi, 6, endpoint=False)
    lines = [f"v {np.cos(a):.6f} {np.sin(a):.6f} 0" for a in angles]
    mesh = load_obj(write(tmp_path, "\n".join([*lines, "f 1 2 3 4 5 6"]) + "\n"))
    assert mesh.indices.tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]


def test_normals_come_from_the_file_or_from_the_faces(tmp_path: Path) -> None:
    # Vertex 0..2 get the file's (tilted) normal; 3..5 have none: the face's is used.
    text = ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 5\nv 0 1 5\nv 0 0 6\nvn 0 1 1\n"
            "f 1//1 2//1 3//1\nf 4 5 6\n")
    mesh = load_obj(write(tmp_path, text))
    assert np.allclose(mesh.normals[:3], [0, 2**-0.5, 2**-0.5])
    assert np.allclose(np.abs(mesh.normals[3:]), [1, 0, 0])


def test_vertex_colours_are_read(tmp_path: Path) -> None:
    mesh = load_obj(write(tmp_path, "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n"))
    assert np.array_equal(mesh.colors, np.eye(3, dtype=np.float32))


def test_comments_blank_lines_and_unknown_statements_are_skipped(tmp_path: Path) -> None:
    text = "\n# comment\nv 0 0 0 # trailing\nv 1 0 0\nv 0 1 0\n\ng group\nl 1 2\nfoo bar\nf 1 2 3\n"
    assert load_obj(write(tmp_path, text)).indices.shape == (1, 3)


def test_an_empty_file_is_an_empty_mesh(tmp_path: Path) -> None:
    mesh = load_obj(write(tmp_path, ""))
    assert mesh.positions.shape == (0, 3) and mesh.indices.shape == (0, 3)
    assert mesh.uvs is None and mesh.face_lines.shape == (0,)


def test_texture_coordinates_are_kept_per_triangle_corner(tmp_path: Path) -> None:
    mesh = load_obj(write(tmp_path, SQUARE))
    assert mesh.uvs is not None and mesh.uvs.dtype == np.float32
    assert mesh.uvs.tolist() == [[[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 1], [0, 1]]]
    assert mesh.face_lines.tolist() == [15, 15]  # both triangles come from the one quad
    assert mesh.missing_uv_line() is None


def test_a_vertex_can_have_different_uvs_in_different_faces(tmp_path: Path) -> None:
    # A seam: vertex 2 is at u = 1 in the first face and u = 0 in the second;
    # vt with one value has v = 0, negative vt indices count back.
    text = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 1 0\nvt 0.25 0.5\nvt 1\nvt 0 0.75\n"
            "f 1/1 2/2 3/3\nf 2/-1 4/-3 3/-2\n")
    mesh = load_obj(write(tmp_path, text))
    assert mesh.indices.tolist() == [[0, 1, 2], [1, 3, 2]]
    assert mesh.uvs.tolist() == [[[0.25, 0.5], [1, 0], [0, 0.75]],
                                 [[0, 0.75], [0.25, 0.5], [1, 0]]]


def test_faces_without_texcoords_are_nan_and_named_by_line(tmp_path: Path) -> None:
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\n\nf 2 4 3\n"
    mesh = load_obj(write(tmp_path, text))
    assert not np.isnan(mesh.uvs[0]).any() and np.isnan(mesh.uvs[1]).all()
    assert mesh.missing_uv_line() == 8
    assert load_obj(write(tmp_path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).uvs is None


def test_a_byte_order_mark_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "bom.obj"
    path.write_bytes(b"\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert load_obj(path).indices.tolist() == [[0, 1, 2]]


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ("v 0 0 0\nf 1 1 1\n".encode("utf-16"), r": is UTF-16 text; an OBJ file must be"),
        ("v 0 0 0\n".encode("utf-16-be"), r": is a binary file \(it holds NUL bytes\)"),
        (bytes(range(256)), r": is a binary file"),
        (b"v 0 0 0\n# \xff\xfe\n", r":2: is not UTF-8 text \(byte 0xff\)"),
    ],
)
def test_files_that_are_not_utf8_text_are_named(tmp_path: Path, data: bytes,
                                                message: str) -> None:
    path = tmp_path / "odd.obj"
    path.write_bytes(data)
    with pytest.raises(ValueError, match=rf"^{re.escape(str(path))}{message}"):
        load_obj(path)


def test_line_numbers_count_newlines_only(tmp_path: Path) -> None:
    # A form feed in a comment is not a line break (str.splitlines would say it is).
    path = write(tmp_path, "# page\x0cbreak\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(ValueError, match=r":5: face position index 9"):
        load_obj(path)


@pytest.mark.parametrize(
    ("text", "line", "what"),
    [
        ("v 0 0 0\nv 1 0\n", 2, "'v' needs 3 or 4 or 6 or 7 numbers, got 2"),
        ("v 0 0 0\nv 1 zero 0\n", 2, "not a number"),
        ("v 0 0 nan\n", 1, "not finite"),
        ("vn 0 0\n", 1, "'vn' needs 3 numbers"),
        ("v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "at least 3 vertices"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n", 5, "position index 4 is out of range"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "index 0 is invalid"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", 4, "position index -4 is out of range"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", 4, "'x' is not an integer"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2 3\n", 4, "texcoord index 1 is out of range"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2 3\n", 4, "normal index 2 is out of range"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", 4, "is not v, v/vt, v//vn or v/vt/vn"),
        ("v 1e39 0 0\n", 1, "'v' value 1e39 overflows float32 (largest 3.403e+38)"),
        ("vn 0 -4e38 0\n", 1, "'vn' value -4e38 overflows float32"),
        ("vt 0.5 1e300\n", 1, "'vt' value 1e300 overflows float32"),
        ("vt\n", 1, "'vt' needs 1 or 2 or 3 numbers, got 0"),
        ("vt 0 0 0 0\n", 1, "'vt' needs 1 or 2 or 3 numbers, got 4"),
        ("vt 0 inf\n", 1, "'vt' has a value that is not finite"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n# c\nf 1/1 2/2 3/3\n", 7,
         "face texcoord index 3 is out of range: 2 texcoords defined so far"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/-2 3/1\n", 5,
         "face texcoord index -2 is out of range: 1 texcoords defined so far"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/0 3/1\n", 5,
         "face texcoord index 0 is invalid"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1.5 3/1\n", 5,
         "face texcoord index '1.5' is not an integer"),
        ("v 0 0 0\nf 1/1 1 1\nvt 0 0\n", 2, "texcoord index 1 is out of range: 0 texcoords"),
    ],
)
def test_errors_name_the_file_and_line(tmp_path: Path, text: str, line: int, what: str) -> None:
    path = write(tmp_path, text, "broken.obj")
    with pytest.raises(ValueError, match=r"broken\.obj:(\d+): ") as caught:
        load_obj(path)
    assert str(caught.value).startswith(f"{path}:{line}: ")
    assert what in str(caught.value)


def test_a_missing_file_raises_file_not_found(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        load_obj(tmp_path / "nope.obj")


def test_save_and_load_round_trip_with_colours(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    positions = rng.normal(size=(30, 3)).astype(np.float32)
    indices = rng.integers(0, 30, (40, 3)).astype(np.int32)
    access = rng.random(30).astype(np.float32)
    path = tmp_path / "out.obj"
    save_obj(path, positions, indices, colors=access)
    mesh = load_obj(path)
    assert np.array_equal(mesh.positions, positions)  # %.9g keeps float32 exactly
    assert np.array_equal(mesh.indices, indices)
    assert np.allclose(mesh.colors, np.repeat(access[:, None], 3, axis=1), atol=1e-6)
    save_obj(path, positions, indices)
    assert load_obj(path).colors is None
    assert [p.name for p in tmp_path.iterdir()] == ["out.obj"]  # no temporary left


@pytest.mark.parametrize("per_corner", [False, True], ids=["per vertex", "per corner"])
def test_uvs_round_trip(tmp_path: Path, per_corner: bool) -> None:
    rng = np.random.default_rng(1)
    positions = rng.normal(size=(12, 3)).astype(np.float32)
    indices = rng.integers(0, 12, (9, 3)).astype(np.int32)
    uvs = rng.random((12, 2)).astype(np.float32)
    given = uvs[indices] if per_corner else uvs
    save_obj(tmp_path / "uv.obj", positions, indices, uvs=given)
    mesh = load_obj(tmp_path / "uv.obj")
    assert np.array_equal(mesh.indices, indices)
    assert np.array_equal(mesh.uvs, uvs[indices])
    with pytest.raises(ValueError, match=r"uvs must have shape \(12, 2\) or \(9, 3, 2\)"):
        save_obj(tmp_path / "uv.obj", positions, indices, uvs=uvs[:5])


def test_save_refuses_bad_arrays(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"indices must lie in 0 \.\. 2"):
        save_obj(tmp_path / "x.obj", np.zeros((3, 3)), [[0, 1, 3]])
    with pytest.raises(ValueError, match="colors must have shape"):
        save_obj(tmp_path / "x.obj", np.zeros((3, 3)), [[0, 1, 2]], colors=[1, 1])
    with pytest.raises(ValueError, match=r"positions must have shape \(V, 3\)"):
        save_obj(tmp_path / "x.obj", np.zeros((3, 2)), [[0, 1, 2]])
    assert not (tmp_path / "x.obj").exists()


def test_a_failed_save_leaves_no_temporary_file(tmp_path: Path) -> None:
    # The target is a folder that is not empty, so the final os.replace fails.
    target = tmp_path / "taken.obj"
    target.mkdir()
    (target / "inside").write_text("keep")
    with pytest.raises(OSError):
        save_obj(target, np.zeros((3, 3)), [[0, 1, 2]])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken.obj"]
    assert (target / "inside").read_text() == "keep"
