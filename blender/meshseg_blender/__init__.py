"""meshseg for Blender: "Segment into parts" on the active mesh object.

The operator (``Object > Segment into parts``, ``bpy.ops.object.meshseg_segment``) segments
the active object's mesh with the ``meshseg`` Python module (marching-plane segmentation, the
labels of the ``meshseg`` command line) and writes the result onto the mesh:

- an integer face attribute ``meshseg_part``: 0 the body, 1.. the parts;
- one material slot per part (materials ``meshseg part N``, coloured as the command line's
  previews, PLY and GLB files: ``meshseg.label_colors``);
- optionally one object per part, parented to an empty ``<object> parts``, and the feature
  points (the tips the parts were marched from) as empties parented to the object.

Any polygons are taken: the mesh is triangulated on the side (each polygon fanned from its
first corner, as the command line reads an OFF or OBJ polygon), the triangles segmented and
each polygon given the label most of its triangles have (the lower label on a tie). The
coordinates are the mesh's own (object space, modifiers not applied).

The operator panel (F9, or the panel after the run) sets the preset and the part count
(0 for the automatic labelling). The whole segmentation of the last meshes is kept: a new
part count, or the same mesh again, is cut from its part tree (``labels_with_parts``) without
segmenting again. A mesh ``meshseg`` refuses (no area, degenerate) is reported as Blender's
error, with the library's message.

Installation: see the repository's README (section "Blender").
"""

from __future__ import annotations

import hashlib
import time
import warnings
from collections import OrderedDict

import bpy
import numpy as np

bl_info = {
    "name": "meshseg: segment into parts",
    "author": "meshseg developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Object > Segment into parts",
    "description": "Segment a mesh into its body and salient parts (marching-plane method)",
    "category": "Mesh",
}

#: The attribute the labels are written to.
ATTRIBUTE = "meshseg_part"

#: Counters the tests read: ``segmentations`` counts the calls into ``meshseg.segmentation``
#: (a re-cut does not add one).
STATS = {"segmentations": 0}

# The whole segmentation of the last few meshes, by (geometry hash, preset): the re-cut of a
# new part count takes its labels from the stored part tree.
_CACHE: "OrderedDict[tuple, _Stored]" = OrderedDict()
_CACHE_SIZE = 4


class _Stored:
    __slots__ = ("segmentation", "tri_polygon", "num_polygons")

    def __init__(self, segmentation, tri_polygon, num_polygons):
        self.segmentation = segmentation
        self.tri_polygon = tri_polygon
        self.num_polygons = num_polygons


def _meshseg():
    """The ``meshseg`` module, or a message saying how to install it."""
    try:
        import meshseg  # noqa: PLC0415 (imported when used, so that the add-on registers)
    except ImportError as e:
        raise RuntimeError(
            "the meshseg Python module is not installed where Blender finds it "
            f"({e}); see the README's Blender section: pip install --target "
            "<Blender's scripts>/addons/modules meshseg-*.whl"
        ) from e
    return meshseg


def triangles_of(mesh):
    """The mesh's vertices ``(n, 3)`` float64, its polygons fanned into triangles ``(m, 3)``
    int64 and each triangle's polygon ``(m,)`` int64."""
    n = len(mesh.vertices)
    co = np.empty(n * 3, dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    p = len(mesh.polygons)
    start = np.empty(p, dtype=np.int64)
    total = np.empty(p, dtype=np.int64)
    mesh.polygons.foreach_get("loop_start", start)
    mesh.polygons.foreach_get("loop_total", total)
    corners = np.empty(len(mesh.loops), dtype=np.int64)
    mesh.loops.foreach_get("vertex_index", corners)
    # Polygon k with c corners gives c - 2 triangles (first, i, i + 1), i = 1 .. c - 2.
    per = np.maximum(total - 2, 0)
    tri_polygon = np.repeat(np.arange(p, dtype=np.int64), per)
    first = np.repeat(start, per)
    offsets = np.cumsum(per) - per
    i = np.arange(len(tri_polygon), dtype=np.int64) - np.repeat(offsets, per) + 1
    faces = np.stack([corners[first], corners[first + i], corners[first + i + 1]], axis=1)
    return co.reshape(n, 3), faces, tri_polygon


def polygon_labels(tri_labels, tri_polygon, num_polygons):
    """Each polygon's label: the one most of its triangles have, the lowest on a tie (-1 for
    a polygon without triangles)."""
    out = np.full(num_polygons, -1, dtype=np.int32)
    if len(tri_labels) == 0:
        return out
    width = int(tri_labels.max()) + 1
    key, count = np.unique(tri_polygon * width + tri_labels, return_counts=True)
    poly, label = key // width, key % width
    # By polygon, then by count (highest first), then by label (lowest first).
    order = np.lexsort((label, -count, poly))
    poly, label = poly[order], label[order]
    first = np.ones(len(poly), dtype=bool)
    first[1:] = poly[1:] != poly[:-1]
    out[poly[first]] = label[first]
    return out


def _geometry_key(vertices, faces, preset, without):
    h = hashlib.blake2b(digest_size=16)
    h.update(np.ascontiguousarray(vertices).tobytes())
    h.update(np.ascontiguousarray(faces).tobytes())
    return (h.hexdigest(), preset, without)


def stored_segmentation(mesh, preset, without=""):
    """The whole segmentation of ``mesh`` (a ``bpy.types.Mesh``) and each triangle's polygon,
    from the store or computed (then stored). Returns ``(_Stored, computed)``."""
    meshseg = _meshseg()
    vertices, faces, tri_polygon = triangles_of(mesh)
    key = _geometry_key(vertices, faces, preset, without)
    stored = _CACHE.get(key)
    if stored is not None:
        _CACHE.move_to_end(key)
        return stored, False
    if len(faces) == 0:
        raise ValueError("the mesh has no faces")
    seg = meshseg.segmentation(vertices, faces, preset=preset, without=without)
    STATS["segmentations"] += 1
    stored = _Stored(seg, tri_polygon, len(mesh.polygons))
    _CACHE[key] = stored
    while len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return stored, True


def part_material(label, color):
    """The material ``meshseg part <label>`` (made once), coloured ``color`` (linear RGB)."""
    name = f"meshseg part {label}"
    mat = bpy.data.materials.get(name)
    if mat is None:
        mat = bpy.data.materials.new(name)
        mat["meshseg_part"] = label
    rgba = (float(color[0]), float(color[1]), float(color[2]), 1.0)
    mat.diffuse_color = rgba
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = rgba
    return mat


def write_labels(obj, labels):
    """The labels onto ``obj``'s mesh: the face attribute and one material slot per label
    (the slots of an earlier run replaced)."""
    meshseg = _meshseg()
    mesh = obj.data
    old = mesh.attributes.get(ATTRIBUTE)
    if old is not None:
        mesh.attributes.remove(old)
    attr = mesh.attributes.new(ATTRIBUTE, "INT", "FACE")
    attr.data.foreach_set("value", labels)
    # Drop the part materials of an earlier run (from the end, so the indices hold).
    for i in reversed(range(len(mesh.materials))):
        m = mesh.materials[i]
        if m is not None and "meshseg_part" in m:
            mesh.materials.pop(index=i)
    first = len(mesh.materials)
    count = int(labels.max()) + 1 if len(labels) else 0
    for label, color in enumerate(meshseg.label_colors(count, linear=True)):
        mesh.materials.append(part_material(label, color))
    index = np.where(labels >= 0, labels + first, 0).astype(np.int32)
    mesh.polygons.foreach_set("material_index", index)
    mesh.update()
    return count


def split_parts(context, obj, labels, count):
    """One object per label (its polygons of ``obj``'s mesh), parented to a new empty placed
    as ``obj``. Returns the empty."""
    import bmesh  # noqa: PLC0415

    empty = bpy.data.objects.new(f"{obj.name} parts", None)
    empty.matrix_world = obj.matrix_world.copy()
    collection = obj.users_collection[0] if obj.users_collection else context.collection
    collection.objects.link(empty)
    for label in range(count):
        bm = bmesh.new()
        bm.from_mesh(obj.data)
        bm.faces.ensure_lookup_table()
        drop = [f for f, keep in zip(bm.faces, labels == label) if not keep]
        bmesh.ops.delete(bm, geom=drop, context="FACES")
        loose = [v for v in bm.verts if not v.link_faces]
        bmesh.ops.delete(bm, geom=loose, context="VERTS")
        data = bpy.data.meshes.new(f"{obj.name} part {label}")
        bm.to_mesh(data)
        bm.free()
        for m in obj.data.materials:  # the same slots, so that the faces' indices hold
            data.materials.append(m)
        part = bpy.data.objects.new(f"{obj.name} part {label}", data)
        part["meshseg_part"] = label
        collection.objects.link(part)
        part.parent = empty
    return empty


def feature_empties(context, obj, positions):
    """The feature points as sphere empties parented to ``obj`` (object space)."""
    dims = max(obj.dimensions) if max(obj.dimensions) > 0 else 1.0
    scale = max(obj.scale) if max(obj.scale) > 0 else 1.0
    collection = obj.users_collection[0] if obj.users_collection else context.collection
    made = []
    for i, p in enumerate(positions):
        e = bpy.data.objects.new(f"{obj.name} feature {i}", None)
        e.empty_display_type = "SPHERE"
        e.empty_display_size = 0.02 * dims / scale
        e.parent = obj
        e.location = (float(p[0]), float(p[1]), float(p[2]))
        e["meshseg_feature"] = i
        collection.objects.link(e)
        made.append(e)
    return made


class OBJECT_OT_meshseg_segment(bpy.types.Operator):
    """Segment the active mesh into its body and salient parts (meshseg)"""

    bl_idname = "object.meshseg_segment"
    bl_label = "Segment into parts"
    bl_options = {"REGISTER", "UNDO"}

    preset: bpy.props.EnumProperty(
        name="Preset",
        items=[
            ("default", "Default", "The recommended parameters"),
            ("paper", "Paper", "The paper's parameters (Hong & Kim)"),
        ],
        default="default",
    )
    parts: bpy.props.IntProperty(
        name="Parts",
        description="Segments to cut from the part tree (the body and parts - 1 parts); "
        "0 for the automatic labelling",
        default=0,
        min=0,
        soft_max=64,
        # A count is the mesh's: each new run starts from the automatic labelling.
        options={"SKIP_SAVE"},
    )
    split: bpy.props.BoolProperty(
        name="One object per part",
        description="Also make one object per part, parented to an empty",
        default=False,
    )
    features: bpy.props.BoolProperty(
        name="Feature points",
        description="Also add the feature points the parts were marched from, as empties",
        default=False,
    )

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH" and context.mode == "OBJECT"

    def execute(self, context):
        obj = context.active_object
        wm = context.window_manager
        wm.progress_begin(0, 100)
        started = time.perf_counter()
        try:
            wm.progress_update(5)
            stored, computed = stored_segmentation(obj.data, self.preset)
            wm.progress_update(70)
            seg = stored.segmentation
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                tri = seg.labels if self.parts == 0 else seg.labels_with_parts(self.parts)
            labels = polygon_labels(tri, stored.tri_polygon, stored.num_polygons)
            count = write_labels(obj, labels)
            wm.progress_update(85)
            if self.split:
                split_parts(context, obj, labels, count)
            if self.features:
                feature_empties(context, obj, seg.feature_positions)
            wm.progress_update(100)
        except (ValueError, OSError, RuntimeError) as e:
            self.report({"ERROR"}, f"meshseg: {e}")
            return {"CANCELLED"}
        finally:
            wm.progress_end()
        for w in caught:
            self.report({"WARNING"}, f"meshseg: {w.message}")
        how = "segmented" if computed else "re-cut from the stored part tree"
        self.report(
            {"INFO"},
            f"meshseg: {len(labels)} polygons into {count} segments "
            f"({how}, {time.perf_counter() - started:.2f} s)",
        )
        return {"FINISHED"}


def _menu(self, context):
    self.layout.separator()
    self.layout.operator(OBJECT_OT_meshseg_segment.bl_idname)


def register():
    bpy.utils.register_class(OBJECT_OT_meshseg_segment)
    bpy.types.VIEW3D_MT_object.append(_menu)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(_menu)
    bpy.utils.unregister_class(OBJECT_OT_meshseg_segment)
    _CACHE.clear()
