"""The add-on's tests, in a real Blender:

    blender -b --factory-startup --python-exit-code 1 --python blender/tests/run.py

The add-on is enabled as Blender enables an installed one (``addon_utils.enable``): from the
user scripts folder where the README's installation puts it (``$BLENDER_USER_SCRIPTS`` in
CI), else from this checkout's ``blender/`` folder. The ``meshseg`` module must be
importable (the README: the wheel installed with ``pip install --target
<scripts>/addons/modules``; or a folder named by ``$MESHSEG_SITE``). The command line's
labels come from ``$MESHSEG_BIN``, else ``target/release/meshseg``.

Each ``test_*`` function runs on a fresh scene; a failure is printed with its traceback and
the run ends with an exception (so Blender exits 1) after all have run.
"""

import os
import pathlib
import subprocess
import sys
import tempfile
import traceback

import addon_utils
import bpy
import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = REPO / "fixtures"
MALFORMED = FIXTURES / "malformed"

if os.environ.get("MESHSEG_SITE"):
    sys.path.insert(0, os.environ["MESHSEG_SITE"])

import meshseg  # noqa: E402


def enable_addon():
    """Enables the add-on; returns its module and where it was found."""
    mod = addon_utils.enable("meshseg_blender", default_set=True, handle_error=None)
    if mod is None:
        sys.path.insert(0, str(REPO / "blender"))
        import meshseg_blender  # noqa: PLC0415

        meshseg_blender.register()
        return meshseg_blender, "this checkout (not installed)"
    return mod, "installed add-on"


ADDON, WHERE = enable_addon()


def cli():
    env = os.environ.get("MESHSEG_BIN")
    if env:
        return env
    p = REPO / "target" / "release" / "meshseg"
    if not p.is_file():
        raise RuntimeError("no meshseg binary: set MESHSEG_BIN or cargo build --release")
    return str(p)


def cli_labels(mesh_path, *args):
    """The command line's labels of a mesh file (``meshseg segment ... -o``)."""
    with tempfile.TemporaryDirectory() as d:
        out = pathlib.Path(d) / "x.seg"
        subprocess.run([cli(), "segment", str(mesh_path), "-o", str(out), *args], check=True,
                       capture_output=True)
        return np.array(out.read_text().split(), dtype=np.int64)


def write_off(path, obj):
    """``obj``'s mesh as Blender holds it (its float32 coordinates, written exactly; its
    polygons in order) as an OFF file: the file the command line's labels are compared on."""
    me = obj.data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    polygons = [list(p.vertices) for p in me.polygons]
    path.write_text(off_text(co.reshape(-1, 3).astype(np.float64), polygons))


def cli_labels_of(obj, *args):
    """The command line's labels of ``obj``'s mesh as Blender holds it."""
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / f"{obj.name}.off"
        write_off(path, obj)
        return cli_labels(path, *args)


def reset():
    """An empty scene, an empty store of segmentations."""
    for collection in (bpy.data.objects, bpy.data.meshes, bpy.data.materials):
        for item in list(collection):
            collection.remove(item)
    ADDON._CACHE.clear()


def add_object(name, vertices, polygons):
    """A mesh object from vertices and polygons (lists of corner indices), in that order,
    made active and selected."""
    me = bpy.data.meshes.new(name)
    me.from_pydata([tuple(map(float, p)) for p in vertices], [], [list(map(int, f)) for f in polygons])
    me.update()
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    return obj


def blender_arrays(obj):
    """The vertices (float32 as Blender holds them, as float64) and triangles of a
    triangulated object."""
    me = obj.data
    co = np.empty(len(me.vertices) * 3, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    faces = np.array([list(p.vertices) for p in me.polygons], dtype=np.int64)
    return co.reshape(-1, 3).astype(np.float64), faces


def fixture_object(path):
    v, f = meshseg.read_mesh(path)
    obj = add_object(path.stem, v, f)
    assert len(obj.data.polygons) == len(f), (len(obj.data.polygons), len(f))
    return obj, v, f


def attribute(obj):
    a = obj.data.attributes["meshseg_part"]
    assert a.domain == "FACE" and a.data_type == "INT", (a.domain, a.data_type)
    out = np.empty(len(obj.data.polygons), dtype=np.int32)
    a.data.foreach_get("value", out)
    return out


def segment(**props):
    result = bpy.ops.object.meshseg_segment(**props)
    assert result == {"FINISHED"}, result


def off_text(vertices, polygons):
    lines = ["OFF", f"{len(vertices)} {len(polygons)} 0"]
    lines += [" ".join(repr(float(c)) for c in p) for p in vertices]
    lines += [" ".join(str(x) for x in [len(f), *f]) for f in polygons]
    return "\n".join(lines) + "\n"


# ---- the tests ----------------------------------------------------------------------------


def test_the_attribute_equals_the_command_lines_labels_on_every_fixture():
    """Blender holds coordinates as float32: the command line's labels are those of the
    fixture as Blender holds it (written back to an OFF file)."""
    meshes = sorted(FIXTURES.glob("*.off"))
    assert len(meshes) >= 20, meshes
    with tempfile.TemporaryDirectory() as d:
        d = pathlib.Path(d)
        (d / "in").mkdir()
        for path in meshes:
            reset()
            obj, _, _ = fixture_object(path)
            write_off(d / "in" / path.name, obj)
        subprocess.run([cli(), "batch", str(d / "in"), "--out-dir", str(d / "out"), "-j", "2"],
                       check=True, capture_output=True)
        for path in meshes:
            reset()
            obj, v, f = fixture_object(path)
            segment()
            expected = np.array((d / "out" / f"{path.stem}.seg").read_text().split(),
                                dtype=np.int64)
            got = attribute(obj)
            assert np.array_equal(got, expected), f"{path.name}: {np.flatnonzero(got != expected)[:10]}"
            # One material slot per segment, coloured as the previews; each face on its own.
            n = int(expected.max()) + 1
            mats = obj.data.materials
            assert len(mats) == n, (path.name, len(mats), n)
            colors = meshseg.label_colors(n, linear=True)
            for label, m in enumerate(mats):
                assert m.name == f"meshseg part {label}", m.name
                assert np.allclose(m.diffuse_color[:3], colors[label], atol=1e-6), m.name
            index = np.empty(len(f), dtype=np.int32)
            obj.data.polygons.foreach_get("material_index", index)
            assert np.array_equal(index, expected), path.name


def test_a_new_part_count_is_cut_from_the_stored_tree_without_segmenting_again():
    for name in ["starfish.off", "plier.off", "mug.off"]:
        reset()
        obj, v, f = fixture_object(FIXTURES / name)
        before = ADDON.STATS["segmentations"]
        segment()
        assert ADDON.STATS["segmentations"] == before + 1
        seg = meshseg.segmentation(*blender_arrays(obj))
        tree = seg.tree
        assert tree.max_parts >= 2, (name, tree.max_parts)
        for n in list(range(1, tree.max_parts + 1)) + [0]:
            segment(parts=n)
            expected = seg.labels if n == 0 else seg.labels_with_parts(n)
            assert np.array_equal(attribute(obj), expected), (name, n)
            assert len(obj.data.materials) == int(expected.max()) + 1, (name, n)
        # As the command line's --parts.
        assert np.array_equal(attribute(obj), cli_labels_of(obj))
        segment(parts=2)
        assert np.array_equal(attribute(obj), cli_labels_of(obj, "--parts", "2"))
        assert ADDON.STATS["segmentations"] == before + 1, "a re-cut segmented again"
        # Another preset is another segmentation; a new run starts at the automatic count.
        segment(preset="paper")
        assert ADDON.STATS["segmentations"] == before + 2
        assert np.array_equal(attribute(obj), cli_labels_of(obj, "--preset", "paper"))
        segment(preset="default")


def test_one_object_per_part_and_the_feature_points():
    reset()
    obj, v, f = fixture_object(FIXTURES / "starfish.off")
    segment(split=True, features=True)
    labels = attribute(obj)
    n = int(labels.max()) + 1
    assert n >= 3, n
    empty = bpy.data.objects[f"{obj.name} parts"]
    assert empty.type == "EMPTY"
    parts = sorted(empty.children, key=lambda o: o["meshseg_part"])
    assert [p["meshseg_part"] for p in parts] == list(range(n))
    # The parts' faces add up to the mesh's, each part holding its label's faces.
    assert sum(len(p.data.polygons) for p in parts) == len(obj.data.polygons)
    area = np.empty(len(obj.data.polygons))
    obj.data.polygons.foreach_get("area", area)
    for p in parts:
        label = p["meshseg_part"]
        assert len(p.data.polygons) == int((labels == label).sum()), label
        own = np.empty(len(p.data.polygons))
        p.data.polygons.foreach_get("area", own)
        assert abs(own.sum() - area[labels == label].sum()) < 1e-9 * area.sum(), label
        part_labels = np.empty(len(p.data.polygons), dtype=np.int32)
        p.data.attributes["meshseg_part"].data.foreach_get("value", part_labels)
        assert (part_labels == label).all(), label
    # The feature points, parented to the object, at the library's positions.
    seg = meshseg.segmentation(*blender_arrays(obj))
    feats = sorted((o for o in obj.children if "meshseg_feature" in o),
                   key=lambda o: o["meshseg_feature"])
    assert len(feats) == len(seg.feature_positions) > 0
    for e, p in zip(feats, seg.feature_positions):
        assert np.allclose(tuple(e.location), p), (tuple(e.location), p)


def starfish_of_quads(nu=48, nv=24):
    """A sphere of quads with five arms (a starfish), closed at the poles by one 48-gon each:
    vertices and polygons, in order."""
    verts = []
    for j in range(1, nv):  # rings, poles excluded
        theta = np.pi * j / nv
        for i in range(nu):
            phi = 2 * np.pi * i / nu
            arm = max(0.0, np.cos(5 * phi)) ** 8 * np.sin(theta) ** 8
            r = 1.0 + 1.8 * arm
            verts.append((r * np.sin(theta) * np.cos(phi), r * np.sin(theta) * np.sin(phi),
                          0.6 * np.cos(theta)))
    polys = []
    for j in range(nv - 2):
        for i in range(nu):
            a, b = j * nu + i, j * nu + (i + 1) % nu
            polys.append([a, b, b + nu, a + nu])
    polys.append(list(reversed(range(nu))))  # the top cap, facing out
    last = (nv - 2) * nu
    polys.append([last + i for i in range(nu)])
    return np.array(verts), polys


def test_a_quad_mesh_maps_back_to_its_polygons():
    reset()
    v, polys = starfish_of_quads()
    obj = add_object("quads", v, polys)
    assert {len(p.vertices) for p in obj.data.polygons} == {4, 48}
    segment()
    got = attribute(obj)
    assert int(got.max()) >= 2, got.max()  # arms found
    # The command line reads the same polygons fanned into triangles, in order.
    tri = cli_labels_of(obj)
    per = [len(p) - 2 for p in polys]
    assert len(tri) == sum(per)
    start = np.cumsum([0] + per[:-1])
    disagree = 0
    for k, (s, c) in enumerate(zip(start, per)):
        own = tri[s:s + c]
        values, counts = np.unique(own, return_counts=True)
        if len(values) == 1:
            assert got[k] == values[0], (k, got[k], own)
        else:
            disagree += 1
            # The label most of its triangles have, the lowest on a tie.
            assert got[k] == values[np.argmax(counts)], (k, got[k], own)
    assert disagree < len(polys) // 10, disagree


def test_a_refused_mesh_is_an_operator_error_not_a_traceback():
    reset()
    v, f = meshseg.read_mesh(MALFORMED / "no_area.off")
    obj = add_object("no_area", v, f)
    try:
        bpy.ops.object.meshseg_segment()
    except RuntimeError as e:
        msg = str(e)
    else:
        raise AssertionError("the operator did not report an error")
    assert msg.startswith("Error: meshseg: degenerate geometry"), msg
    assert "infinitely many marching steps" in msg, msg
    assert "Traceback" not in msg, msg
    assert "meshseg_part" not in obj.data.attributes
    assert len(obj.data.materials) == 0


def test_the_operator_needs_an_active_mesh_object():
    reset()
    assert not bpy.ops.object.meshseg_segment.poll()
    empty = bpy.data.objects.new("empty", None)
    bpy.context.scene.collection.objects.link(empty)
    bpy.context.view_layer.objects.active = empty
    assert not bpy.ops.object.meshseg_segment.poll()
    add_object("tri", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [[0, 1, 2]])
    assert bpy.ops.object.meshseg_segment.poll()


def main():
    print(f"meshseg {meshseg.__version__} from {meshseg.__file__}")
    print(f"add-on from {ADDON.__file__} ({WHERE}); Blender {bpy.app.version_string}")
    tests = [(k, t) for k, t in sorted(globals().items()) if k.startswith("test_")]
    failed = []
    for name, test in tests:
        try:
            test()
        except Exception:
            failed.append(name)
            print(f"FAIL {name}\n{traceback.format_exc()}")
        else:
            print(f"ok   {name}")
    print(f"{len(tests) - len(failed)} passed, {len(failed)} failed")
    if failed:
        # An exception, so that --python-exit-code makes Blender exit with it.
        raise AssertionError(f"failed: {', '.join(failed)}")


main()
