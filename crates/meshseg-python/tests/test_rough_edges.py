"""The rough edges of issue 35: batch's one path and missing files, threads, the numbers and
label range of messages, Open3D meshes, trimesh scenes, the records of failed meshes, and
the palette."""

import os
import pathlib
import re
import shutil
import warnings

import numpy as np
import pytest

import meshseg
from conftest import FIXTURES, MALFORMED, MESHES, files_of, run_cli

MUG = FIXTURES / "mug.off"


def test_batch_takes_one_path_as_well_as_a_list(dataset, tmp_path):
    listed = meshseg.batch([dataset], tmp_path / "listed", threads=2)
    for one in (str(dataset), dataset, pathlib.PurePath(dataset)):
        out = tmp_path / f"one-{type(one).__name__}"
        records = meshseg.batch(one, out, threads=2)
        # Every mesh of the folder once, not one record per character of the string.
        assert [r["path"] for r in records] == [r["path"] for r in listed]
        assert files_of(out) == files_of(tmp_path / "listed")
    single = meshseg.batch(str(MUG), tmp_path / "single")
    assert [r["path"] for r in single] == [str(MUG)] and single[0]["error"] is None
    assert (tmp_path / "single" / "mug.seg").is_file()


@pytest.mark.parametrize("name", ["nonexistent", "nonexistent.off"])
def test_a_missing_path_is_file_not_found_and_leaves_no_folder(tmp_path, name):
    missing = tmp_path / name
    out = tmp_path / "out"
    [r] = meshseg.batch([missing], out)
    assert isinstance(r["exception"], FileNotFoundError), r
    assert "No such file or directory" in r["error"], r["error"]
    assert str(r["exception"]) == r["error"]
    assert r["error"].startswith(str(missing) + ": ")
    assert (r["faces"], r["segments"], r["seconds"], r["skipped"]) == (None, None, None, False)
    assert not out.exists()  # nothing was written: no empty folder left behind
    # The command line reports the same error for it.
    p = run_cli("batch", missing, "--out-dir", tmp_path / "cli", "--json", check=False)
    assert p.returncode == 1 and "No such file or directory" in p.stderr, p.stderr
    # With a mesh that works, the folder holds its labels; an existing folder is kept.
    records = meshseg.batch([missing, MUG], out)
    assert [r["error"] is None for r in records] == [False, True]
    assert records[1]["exception"] is None
    assert sorted(os.listdir(out)) == ["mug.seg"]
    (out / "mug.seg").unlink()
    meshseg.batch(missing, out)
    assert out.is_dir()


def test_failed_records_say_which_exception(tmp_path):
    d = tmp_path / "in"
    d.mkdir()
    shutil.copy(MALFORMED / "garbage.off", d / "garbage.off")
    shutil.copy(MALFORMED / "no_area.off", d / "no_area.off")
    records = {pathlib.Path(r["path"]).name: r for r in meshseg.batch(d, tmp_path / "out")}
    # As read_mesh and segment_file raise them.
    with pytest.raises(OSError) as read:
        meshseg.read_mesh(d / "garbage.off")
    assert type(records["garbage.off"]["exception"]) is type(read.value)
    with pytest.raises(ValueError):
        meshseg.segment_file(d / "no_area.off")
    assert type(records["no_area.off"]["exception"]) is ValueError
    for r in records.values():
        assert (r["faces"], r["segments"], r["seconds"]) == (None, None, None)
        assert str(r["exception"]) == r["error"]


@pytest.mark.parametrize("bad", [-1, 0, 1.5, True, "2", -(2**70)])
def test_threads_are_validated_as_documented(bad, tmp_path):
    v, f = meshseg.read_mesh(MUG)
    calls = [
        lambda: meshseg.segment(v, f, threads=bad),
        lambda: meshseg.segment_file(MUG, threads=bad),
        lambda: meshseg.segmentation(v, f, threads=bad),
        lambda: meshseg.batch(MUG, tmp_path / "out", threads=bad),
    ]
    for call in calls:
        with pytest.raises(ValueError, match="threads must be"):
            call()
    assert not (tmp_path / "out").exists()
    # The compiled module says the same, not OverflowError.
    with pytest.raises(ValueError, match="threads must be at least 1; got -1"):
        meshseg._meshseg.segment(v, f, "default", [], -1)


def test_numbers_in_messages_as_people_write_them():
    with pytest.raises(ValueError) as e:
        meshseg.segment_file(MALFORMED / "no_area.off")
    msg = str(e.value)
    assert "is 3.0 across" in msg, msg
    assert "infinitely many marching steps of 0.0" in msg, msg
    assert "the mesh's area 0.0)" in msg, msg
    assert not re.search(r"\d+e0\b|\binf\b", msg), msg
    # The command line prints the same message.
    p = run_cli("segment", MALFORMED / "no_area.off", check=False)
    assert msg in p.stderr, p.stderr


def test_the_label_range_is_the_outputs_type(tmp_path):
    for bad in (-1, 2**31, 2**32):
        with pytest.raises(ValueError, match=r"labels are 0 to 2147483647 \(int32"):
            meshseg.write_seg(tmp_path / "x.seg", [0, bad])
        assert not (tmp_path / "x.seg").exists()
    top = np.iinfo(np.int32).max
    meshseg.write_seg(tmp_path / "x.seg", np.array([0, top], dtype=np.int64))
    back = meshseg.read_seg(tmp_path / "x.seg")
    assert back.dtype == np.int32 and back.tolist() == [0, top]


class Vector3Like:
    """An Open3D ``Vector3dVector``/``Vector3iVector`` stand-in: a sequence numpy reads through
    ``__array__``, not an ndarray."""

    def __init__(self, a):
        self._a = a

    def __array__(self, dtype=None, copy=None):
        return self._a if dtype is None else self._a.astype(dtype)

    def __len__(self):
        return len(self._a)


class Open3DLike:
    """The shape of ``open3d.geometry.TriangleMesh``: ``.vertices`` and ``.triangles``, no
    ``.faces``."""

    def __init__(self, v, f):
        self.vertices = Vector3Like(np.asarray(v, dtype=np.float64))
        self.triangles = Vector3Like(np.asarray(f, dtype=np.int32))


def test_open3d_style_meshes_are_accepted():
    v, f = meshseg.read_mesh(MUG)
    expected = meshseg.segment(v, f)
    o3 = Open3DLike(v, f)
    assert np.array_equal(meshseg.segment(o3), expected)
    assert np.array_equal(meshseg.segmentation(o3).labels, expected)
    assert np.array_equal(meshseg.segment(meshseg.Mesh(o3)), expected)
    assert np.array_equal(meshseg.features(o3).vertices, meshseg.features(v, f).vertices)
    with pytest.raises(TypeError, match=r"\.vertices and \.triangles"):
        meshseg.segment(object())


def test_open3d_itself():
    o3d = pytest.importorskip("open3d")
    v, f = meshseg.read_mesh(MUG)
    mesh = o3d.geometry.TriangleMesh(
        o3d.utility.Vector3dVector(v), o3d.utility.Vector3iVector(f.astype(np.int32))
    )
    assert np.array_equal(meshseg.segment(mesh), meshseg.segment(v, f))


def test_a_trimesh_scene_is_segmented_as_its_concatenation_with_a_warning():
    trimesh = pytest.importorskip("trimesh")
    mug = trimesh.load(MUG, process=False)
    other = trimesh.load(next(m for m in MESHES if m.stem != "mug"), process=False)
    scene = trimesh.Scene()
    scene.add_geometry(mug, geom_name="mug")
    scene.add_geometry(other, geom_name="other", transform=trimesh.transformations.translation_matrix([5, 0, 0]))
    with pytest.warns(UserWarning, match=r"trimesh.Scene of 2 geometries \(mug, other\)"):
        labels = meshseg.segment(scene)
    whole = scene.to_geometry() if hasattr(scene, "to_geometry") else scene.dump(concatenate=True)
    assert len(labels) == len(mug.faces) + len(other.faces)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.array_equal(labels, meshseg.segment(whole))
    with pytest.warns(UserWarning, match=r"scene.geometry\[name\]"):
        meshseg.Mesh(scene)


def test_label_colors_are_the_files_colours(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    v, f = meshseg.read_mesh(next(m for m in MESHES if m.stem == "starfish"))
    labels = meshseg.segment(v, f)
    n = int(labels.max()) + 1
    assert n >= 3
    meshseg.write_segments(tmp_path / "s.ply", v, f, labels)
    ply = trimesh.load(tmp_path / "s.ply", process=False)
    srgb = meshseg.label_colors(n)
    assert srgb.dtype == np.uint8 and srgb.shape == (n, 3)
    assert np.array_equal(ply.visual.face_colors[:, :3], srgb[labels])
    lin = meshseg.label_colors(n, linear=True)
    assert lin.dtype == np.float64 and lin.shape == (n, 3)
    # The sRGB transfer function, to within the bytes' rounding.
    back = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055) * 255
    assert np.abs(back - srgb).max() < 0.51
    with pytest.raises(ValueError):
        meshseg.label_colors(-1)


def non_manifold_mesh():
    """Two tetrahedra sharing an edge (a non-manifold edge: segmented as its sheets)."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0], [0, 0, -1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3],
                  [0, 1, 4], [0, 5, 1], [0, 4, 5], [1, 5, 4]])
    return v, f


@pytest.mark.parametrize("name", ["mug", "starfish", "plier", "two-starfish", "non-manifold"])
def test_a_kept_mesh_gives_the_labels_of_segment_under_every_parameter(name):
    if name == "non-manifold":
        v, f = non_manifold_mesh()
    else:
        v, f = meshseg.read_mesh(FIXTURES / f"{name}.off")
    mesh = meshseg.Mesh(v, f)
    # Again and again, other parameters in between: the feature points of the last call are
    # reused where the feature options match, recomputed where they do not.
    for kwargs in [{}, {}, {"without": "refine"}, {"preset": "paper"}, {"without": "growth"},
                   {"parts": 2}, {}]:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # parts=2 where the tree holds another count
            expected = meshseg.segment(v, f, **kwargs)
            assert np.array_equal(meshseg.segment(mesh, **kwargs), expected), (name, kwargs)
        if "parts" not in kwargs:
            seg = meshseg.segmentation(mesh, **kwargs)
            assert np.array_equal(seg.labels, expected), (name, kwargs)
