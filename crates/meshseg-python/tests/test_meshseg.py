"""meshseg's Python functions against the command line, on the repository's fixtures."""

import json
import math
import threading
import time

import numpy as np
import pytest

import meshseg
from conftest import MALFORMED, MESHES, run_cli

# A small closed mesh (a tetrahedron) for the argument checks.
TETRA_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int64)


def cli_seg(batch, mesh_name):
    out, _ = batch
    return (out / (mesh_name.rsplit(".", 1)[0] + ".seg")).read_bytes()


def labels_bytes(labels):
    return "".join(f"{l}\n" for l in labels.tolist()).encode()


@pytest.mark.parametrize("mesh", MESHES, ids=[m.stem for m in MESHES])
def test_labels_identical_to_the_cli(mesh, batch, tmp_path):
    v, f = meshseg.read_mesh(mesh)
    assert v.dtype == np.float64 and v.shape[1] == 3
    assert f.dtype == np.int64 and f.shape[1] == 3
    labels = meshseg.segment(v, f)
    assert labels.dtype == np.int32 and labels.shape == (len(f),)
    expected = cli_seg(batch, mesh.name)
    assert labels_bytes(labels) == expected
    # segment_file and write_seg give the same, byte for byte.
    assert np.array_equal(meshseg.segment_file(mesh), labels)
    meshseg.write_seg(tmp_path / "x.seg", labels)
    assert (tmp_path / "x.seg").read_bytes() == expected


def test_labels_do_not_depend_on_the_thread_count():
    v, f = meshseg.read_mesh(MESHES[0])
    assert np.array_equal(meshseg.segment(v, f, threads=1), meshseg.segment(v, f, threads=2))


def test_trimesh_input(batch):
    trimesh = pytest.importorskip("trimesh")
    mesh_path = next(m for m in MESHES if m.stem == "stick")
    # process=False: trimesh keeps the file's vertices and faces as they are.
    mesh = trimesh.load(mesh_path, process=False)
    labels = meshseg.segment(mesh)
    assert labels_bytes(labels) == cli_seg(batch, mesh_path.name)


def test_any_integer_dtype_and_memory_order(batch):
    mesh_path = next(m for m in MESHES if m.stem == "plier")
    v, f = meshseg.read_mesh(mesh_path)
    expected = cli_seg(batch, mesh_path.name)
    variants = [
        (np.asfortranarray(v), np.asfortranarray(f)),
        (v, f.astype(np.int32)),
        (v, f.astype(np.uint16)),
        (v, f.astype(np.uint64)),
        (v, f.astype(">i8")),  # big-endian
        (v.T.copy().T, f.T.copy().T),  # Fortran order by transposition
        (v.tolist(), f.tolist()),  # nested lists
    ]
    for vv, ff in variants:
        assert labels_bytes(meshseg.segment(vv, ff)) == expected


def cli_error(path):
    p = run_cli("segment", path, check=False)
    assert p.returncode != 0
    return p.stderr.strip().splitlines()[-1]


def off_arrays(path):
    """Vertices and faces of a small OFF file, parsed here without any check."""
    lines = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    nv, nf = int(lines[1][0]), int(lines[1][1])
    v = np.array([[float(x) for x in l[:3]] for l in lines[2 : 2 + nv]])
    f = np.array([[int(x) for x in l[1:4]] for l in lines[2 + nv : 2 + nv + nf]])
    return v, f


@pytest.mark.parametrize("name", ["out_of_range.off", "nan.off"])
def test_bad_arrays_have_the_cli_message(name):
    v, f = off_arrays(MALFORMED / name)
    with pytest.raises(ValueError) as e:
        meshseg.segment(v, f)
    # The CLI's message names the file and line, then the same words.
    assert cli_error(MALFORMED / name).endswith(": " + str(e.value))


def test_no_faces_has_the_cli_message(tmp_path):
    p = tmp_path / "empty.off"
    p.write_text("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
    with pytest.raises(ValueError) as e:
        meshseg.segment(TETRA_V, np.zeros((0, 3), dtype=np.int64))
    assert str(e.value) == "the mesh has no faces"
    assert cli_error(p) == f"error: segmenting {p}: the mesh has no faces"
    with pytest.raises(ValueError) as e:
        meshseg.segment_file(p)
    assert str(e.value) == f"segmenting {p}: the mesh has no faces"


@pytest.mark.parametrize(
    "vertices, faces, message",
    [
        (TETRA_V[:, :2], TETRA_F, "vertices must be an (n, 3) array of floats; got shape (4, 2)"),
        (TETRA_V.ravel(), TETRA_F, "vertices must be an (n, 3) array of floats; got shape (12,)"),
        (TETRA_V, TETRA_F[:, :2], "faces must be an (m, 3) array of integers; got shape (4, 2)"),
        (TETRA_V, np.zeros((1, 4), int), "faces must be an (m, 3) array of integers; got shape (1, 4)"),
        (TETRA_V, TETRA_F.astype(float), "faces must be an (m, 3) array of integers; got dtype float64"),
        (TETRA_V, TETRA_F.astype(bool), "faces must be an (m, 3) array of integers; got dtype bool"),
        (TETRA_V > 0, TETRA_F, "vertices must be an (n, 3) array of floats; got dtype bool"),
        (TETRA_V.astype(complex), TETRA_F, "vertices must be an (n, 3) array of floats; got dtype complex128"),
        (TETRA_V.astype(str), TETRA_F, "vertices must be an (n, 3) array of floats; got dtype <U32"),
        (TETRA_V, TETRA_F - 1, "face 0: vertex index -1 is out of range (the mesh has 4 vertices)"),
        (TETRA_V, TETRA_F + 1, "face 1: vertex index 4 is out of range (the mesh has 4 vertices)"),
        (
            TETRA_V,
            np.array([[0, 1, 2], [0, 1, 2**63 - 1]], dtype=np.int64),
            "face 1: vertex index 9223372036854775807 is out of range (the mesh has 4 vertices)",
        ),
        (
            TETRA_V,
            np.array([[0, 1, 9], [0, 1, 2**64 - 1]], dtype=np.uint64),
            "face 0: vertex index 9 is out of range (the mesh has 4 vertices)",
        ),
        (
            TETRA_V,
            np.array([[0, 1, 2**32], [0, 1, 9]], dtype=np.int64),
            "face 0: vertex index 4294967296 is out of range (the mesh has 4 vertices)",
        ),
        (np.full((4, 3), np.inf), TETRA_F, "vertex 0 has a non-finite coordinate"),
        (
            np.where(np.arange(12).reshape(4, 3) == 7, np.nan, TETRA_V),
            TETRA_F,
            "vertex 2 has a non-finite coordinate",
        ),
        # A non-finite coordinate is found before a bad index, as the library does.
        (np.full((4, 3), np.nan), TETRA_F - 1, "vertex 0 has a non-finite coordinate"),
        (TETRA_V, np.zeros((0, 3), dtype=np.uint8), "the mesh has no faces"),
        (np.zeros((0, 3)), np.zeros((0, 3), dtype=int), "the mesh has no faces"),
    ],
)
def test_bad_arrays_raise_value_error(vertices, faces, message):
    with pytest.raises(ValueError) as e:
        meshseg.segment(vertices, faces)
    assert str(e.value) == message


def test_bad_parameters_raise_value_error():
    with pytest.raises(ValueError, match="unknown preset"):
        meshseg.segment(TETRA_V, TETRA_F, preset="fast")
    with pytest.raises(ValueError, match="unknown extension `nope`"):
        meshseg.segment(TETRA_V, TETRA_F, without=["nope"])
    with pytest.raises(ValueError, match="the paper preset has none"):
        meshseg.segment(TETRA_V, TETRA_F, preset="paper", without=["refine"])
    with pytest.raises(ValueError, match="threads must be at least 1"):
        meshseg.segment(TETRA_V, TETRA_F, threads=0)
    with pytest.raises(TypeError, match="needs faces"):
        meshseg.segment(TETRA_V)


def test_without_and_paper_as_the_cli(tmp_path):
    mesh = next(m for m in MESHES if m.stem == "starfish")
    for args, kwargs in [
        (["--preset", "paper"], {"preset": "paper"}),
        (["--without", "refine,tilt"], {"without": ["refine", "tilt"]}),
        (["--without", "growth"], {"without": "growth"}),
    ]:
        out = tmp_path / "x.seg"
        run_cli("segment", mesh, "-o", out, *args)
        assert labels_bytes(meshseg.segment_file(mesh, **kwargs)) == out.read_bytes()
    assert "refine" in meshseg.EXTENSIONS


def test_unreadable_files_raise_os_error(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        meshseg.read_mesh(tmp_path / "missing.off")
    assert "missing.off" in str(e.value)
    with pytest.raises(OSError):
        meshseg.read_mesh(tmp_path)  # a folder
    for name in ["garbage.off", "truncated.off", "bad_json.gltf", "truncated_binary.ply"]:
        with pytest.raises(OSError) as e:
            meshseg.segment_file(MALFORMED / name)
        assert cli_error(MALFORMED / name) == "error: " + str(e.value)
    with pytest.raises(OSError):
        meshseg.read_mesh(tmp_path / "mesh.unknown")


def test_every_format_the_cli_reads(tmp_path):
    v, f = meshseg.read_mesh(next(m for m in MESHES if m.stem == "mug"))
    labels = meshseg.segment(v, f)
    for ext in ["obj", "ply", "stl", "glb", "gltf"]:
        p = tmp_path / f"mug.{ext}"
        run_cli("convert", MESHES[0].parent / "mug.off", p)
        vv, ff = meshseg.read_mesh(p)
        out = tmp_path / f"{ext}.seg"
        run_cli("segment", p, "-o", out)
        assert labels_bytes(meshseg.segment(vv, ff)) == out.read_bytes(), ext
    assert len(labels) == len(f)


def test_write_segments_as_the_cli(batch, tmp_path):
    out, _ = batch
    mesh = next(m for m in MESHES if m.stem == "mug")
    v, f = meshseg.read_mesh(mesh)
    labels = meshseg.segment(v, f)
    for ext in ["ply", "glb"]:
        p = tmp_path / f"mug.{ext}"
        meshseg.write_segments(p, v, f, labels)
        assert p.read_bytes() == (out / f"mug.{ext}").read_bytes()
    with pytest.raises(ValueError, match="labels has 3 labels but the mesh has"):
        meshseg.write_segments(tmp_path / "x.ply", v, f, labels[:3])
    with pytest.raises(ValueError, match="unknown mesh format"):
        meshseg.write_segments(tmp_path / "x.xyz", v, f, labels)
    with pytest.raises(OSError):
        meshseg.write_segments(tmp_path / "no" / "such" / "x.ply", v, f, labels)
    assert not (tmp_path / "x.ply").exists()


def test_features_as_the_cli():
    mesh = next(m for m in MESHES if m.stem == "starfish")
    expected = json.loads(run_cli("features", mesh, "--json").stdout)["features"]
    got = meshseg.features(*meshseg.read_mesh(mesh))
    assert got.vertices.dtype == np.int64 and got.positions.shape == (len(expected), 3)
    assert got.vertices.tolist() == [p["vertex"] for p in expected]
    assert got.positions.tolist() == [p["position"] for p in expected]
    assert got.scores.tolist() == [p["score"] for p in expected]
    assert len(got.vertices) >= 5  # five arm tips


def test_geodesic_distance_as_the_cli():
    mesh = next(m for m in MESHES if m.stem == "mug")
    v, f = meshseg.read_mesh(mesh)
    for method in ["fmm", "dijkstra"]:
        out = run_cli("distance", mesh, "--source", "0", "--source", "17", "--method", method)
        expected = np.array([float(x) for x in out.stdout.split()])
        got = meshseg.geodesic_distance(v, f, [0, 17], method=method)
        assert got.dtype == np.float64 and np.array_equal(got, expected)
    assert meshseg.geodesic_distance(v, f, 0)[0] == 0.0
    with pytest.raises(ValueError, match="source vertex 99999 is out of range"):
        meshseg.geodesic_distance(v, f, [99999])
    with pytest.raises(ValueError, match="source vertex -1 is out of range"):
        meshseg.geodesic_distance(v, f, [-1])


def test_evaluate_as_the_cli(tmp_path):
    mesh = next(m for m in MESHES if m.stem == "stick")
    v, f = meshseg.read_mesh(mesh)
    labels = meshseg.segment(v, f)
    seg = tmp_path / "stick.seg"
    meshseg.write_seg(seg, labels)
    reference = mesh.with_suffix(".seg")
    expected = json.loads(run_cli("eval", mesh, seg, reference, "--json").stdout)
    got = meshseg.evaluate(v, f, labels, [reference])
    assert got["mean"] == expected["mean"]
    per = dict(expected["per_reference"][0])
    del per["reference"]
    assert got["per_reference"] == [per]
    # A reference given as an array scores the same.
    assert meshseg.evaluate(v, f, labels, [meshseg.read_seg(reference)])["mean"] == got["mean"]
    assert 0 <= got["mean"]["ri"] < 0.2  # a good segmentation of the stick figure
    with pytest.raises(ValueError, match="references\\[0\\] has 3 labels"):
        meshseg.evaluate(v, f, labels, [labels[:3]])


def test_the_gil_is_released_while_segmenting():
    """Another Python thread keeps running while `segment` computes.

    Timing two threads against one is unreliable on a shared machine. Instead a ticker
    thread records the time of each pass of a short pure-Python loop while the main thread
    segments. If `segment` held the GIL, the ticker would stand still for the whole call,
    so the longest gap between its ticks inside the call would be (nearly) the call's
    duration. Released, the gaps are the interpreter's switch interval (5 ms) plus what the
    operating system's scheduler adds; the test asks for the longest gap to be under half
    the call and for ticks spread over the call.
    """
    v, f = meshseg.read_mesh(next(m for m in MESHES if m.stem == "stick-fine"))
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            sum(range(200))

    t = threading.Thread(target=ticker)
    t.start()
    try:
        time.sleep(0.05)
        start = time.perf_counter()
        meshseg.segment(v, f, threads=1)
        end = time.perf_counter()
    finally:
        stop.set()
        t.join()
    inside = [x for x in ticks if start <= x <= end]
    duration = end - start
    assert duration > 0.05, "the mesh segments too fast for this test"
    gaps = np.diff([start, *inside, end])
    assert gaps.max() < 0.5 * duration, (gaps.max(), duration)
    assert len(inside) > 10


def test_two_threads_segment_at_once():
    """Two threads segmenting at the same time each get the labels of a call alone."""
    meshes = [meshseg.read_mesh(m) for m in MESHES if m.stem in ("mug", "plier")]
    expected = [meshseg.segment(v, f) for v, f in meshes]
    results = [None, None]

    def work(i):
        results[i] = meshseg.segment(*meshes[i], threads=1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(r, e) for r, e in zip(results, expected))


@pytest.mark.parametrize("name", ["starfish", "plier", "mug"])
def test_parts_as_the_cli(name, tmp_path):
    """`segment(..., parts=N)` equals `meshseg segment --parts N`; each count nests in the
    one below it."""
    mesh = next(m for m in MESHES if m.stem == name)
    v, f = meshseg.read_mesh(mesh)
    tree = tmp_path / "tree.json"
    run_cli("segment", mesh, "-o", tmp_path / "auto.seg", "--tree", tree)
    report = json.loads(tree.read_text())
    lo, hi = report["min_parts"], report["max_parts"]
    previous = None
    for n in range(lo, hi + 1):
        out = tmp_path / f"{n}.seg"
        run_cli("segment", mesh, "-o", out, "--parts", n)
        labels = meshseg.segment(v, f, parts=n)
        assert labels_bytes(labels) == out.read_bytes()
        assert len(np.unique(labels)) == n
        if previous is not None:
            # Every segment of the finer labelling lies inside one of the coarser.
            pairs = set(zip(labels.tolist(), previous.tolist()))
            assert len(pairs) == len(np.unique(labels))
        previous = labels
    auto = meshseg.segment(v, f)
    assert np.array_equal(meshseg.segment(v, f, parts=report["auto_parts"]), auto)
    with pytest.warns(UserWarning, match="part tree holds"):
        many = meshseg.segment_file(mesh, parts=hi + 5)
    assert len(np.unique(many)) == hi


@pytest.mark.parametrize("bad", [0, -1, 2.5, "3", True])
def test_bad_parts_refused(bad):
    with pytest.raises(ValueError, match="parts"):
        meshseg.segment(TETRA_V, TETRA_F, parts=bad)


def test_segmentation_object_as_the_cli(tmp_path):
    """`segmentation()`: labels, feature points, tree and cuts equal to the command line's
    `.seg`, `--explain` and `--tree` files; a `Mesh` keeps its topology between calls."""
    path = next(m for m in MESHES if m.stem == "arm")
    out, ex, tree = tmp_path / "a.seg", tmp_path / "a.json", tmp_path / "t.json"
    run_cli("segment", path, "-o", out, "--explain", ex, "--tree", tree)
    mesh = meshseg.Mesh(*meshseg.read_mesh(path))
    assert len(mesh) == mesh.faces.shape[0] and mesh.vertices.dtype == np.float64
    seg = meshseg.segmentation(mesh)
    assert labels_bytes(seg.labels) == out.read_bytes()
    assert np.array_equal(meshseg.segment(mesh), seg.labels)
    explain = json.loads(ex.read_text())
    assert seg.features.dtype == np.int64
    assert seg.features.tolist() == [f["vertex"] for f in explain["features"]]
    assert seg.feature_positions.tolist() == [f["position"] for f in explain["features"]]
    contours = [p["contour"] for p in explain["paths"] if p["contour"]]
    contours += [c for h in explain["handles"] for c in h["contours"] if c]
    assert [c.tolist() for c in seg.cuts] == contours
    assert all(c.shape[1] == 3 for c in seg.cuts)
    report = json.loads(tree.read_text())
    t = seg.tree
    assert (t.min_parts, t.auto_parts, t.max_parts) == (
        report["min_parts"], report["auto_parts"], report["max_parts"])
    assert t.kind == [n["kind"] for n in report["nodes"]]
    assert t.parent.tolist() == [-1 if n["parent"] is None else n["parent"] for n in report["nodes"]]
    assert t.score.tolist() == [n["score"] for n in report["nodes"]]
    assert t.reason == [n["reason"] for n in report["nodes"]]
    parts = seg.parts
    assert [p.label for p in parts] == list(range(t.auto_parts))
    assert sum(len(p.faces) for p in parts) == len(seg.labels)
    assert parts[0].parent is None and all(p.parent is not None for p in parts[1:])
    for n in range(t.min_parts, t.max_parts + 1):
        assert np.array_equal(seg.labels_with_parts(n), meshseg.segment(mesh, parts=n))
    # The salience cut, as `meshseg segment --salience T` writes it.
    assert t.salience.tolist() == [n["salience"] for n in report["nodes"]]
    thresholds = sorted(set(t.salience.tolist()))
    for thr in [0.0, thresholds[len(thresholds) // 2], 1.0]:
        cut = tmp_path / f"s{thr}.seg"
        run_cli("segment", path, "-o", cut, "--salience", str(thr))
        assert labels_bytes(seg.labels_with_salience(thr)) == cut.read_bytes()
    assert len(set(seg.labels_with_salience(1.0).tolist())) == t.min_parts
    with pytest.raises(ValueError):
        seg.labels_with_salience(float("nan"))
    # Another preset on the same Mesh.
    paper = run_cli("segment", path, "-o", tmp_path / "p.seg", "--preset", "paper")
    assert labels_bytes(meshseg.segmentation(mesh, preset="paper").labels) == (
        tmp_path / "p.seg").read_bytes()
    assert len(seg.node_faces(0)) == len(seg.labels)


def test_features_of_a_mesh_with_a_non_manifold_edge():
    """Two tetrahedra glued along one edge (four faces on it): `segment` takes it, and so does
    `features`."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0], [0, 0, -1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3],
                  [0, 1, 4], [0, 5, 1], [0, 4, 5], [1, 5, 4]])
    labels = meshseg.segment(v, f)
    assert len(labels) == len(f)
    pts = meshseg.features(v, f)
    assert pts.vertices.dtype == np.int64 and pts.positions.shape[1] == 3
    assert len(pts.vertices) == len(pts.scores)


def test_help_lists_only_public_names():
    import pydoc

    text = pydoc.render_doc(meshseg, renderer=pydoc.plaintext)
    for name in meshseg.__all__:
        assert name in text
    assert "_mesh_args" not in text and "_without" not in text
