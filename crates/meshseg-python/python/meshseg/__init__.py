"""meshseg: marching-plane mesh segmentation (Hong & Kim) on numpy arrays.

The same method, parameters and labels as the ``meshseg`` command line: ``segment`` gives
one ``int32`` label per face, 0 for the body and ``1..n`` for the salient parts, identical
to the ``.seg`` file of ``meshseg segment`` (and ``meshseg batch``) on the same mesh.

Meshes are ``(vertices, faces)`` pairs: an ``(n, 3)`` array of coordinates (any real dtype)
and an ``(m, 3)`` array of vertex indices (any integer dtype), C or Fortran order. Every
function that takes them also takes one mesh object in their place: one with ``.vertices``
and ``.faces`` (a ``trimesh.Trimesh``, a ``meshseg.Mesh``) or ``.vertices`` and
``.triangles`` (an Open3D ``TriangleMesh``). A ``trimesh.Scene`` is taken as its geometry
concatenated (its transforms applied), with a ``UserWarning`` saying so; pass one of its
meshes (``scene.geometry[name]``) to segment it alone.

Errors: a bad array (shape, dtype, a face index out of range, a NaN or infinite
coordinate, no faces) or a bad parameter raises ``ValueError`` with the command line's
message; a file that cannot be read or written raises ``OSError``.

The computing functions release the GIL, so threads segment meshes in parallel.
``batch`` segments many files into one folder as ``meshseg batch`` does;
``meshseg.ray.segment_dataset`` runs a whole dataset as Ray tasks.

>>> import meshseg, trimesh
>>> mesh = trimesh.load("mug.off", process=False)
>>> labels = meshseg.segment(mesh)
>>> int(labels.max()) + 1        # the body and the handle
2
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _meshseg

__version__: str = _meshseg.__version__

PathLike = Union[str, "os.PathLike[str]"]

#: The extensions of the default preset that ``without=`` can switch off (see the Rust
#: docs of ``meshseg::Extension`` for what each does and what it is worth).
EXTENSIONS: Tuple[str, ...] = tuple(_meshseg.extensions())

#: The file extensions a folder given to ``batch`` is searched for (those of every format
#: ``read_mesh`` reads; the list of ``meshseg batch``).
MESH_EXTENSIONS: Tuple[str, ...] = tuple(_meshseg.mesh_extensions())

__all__ = [
    "EXTENSIONS",
    "MESH_EXTENSIONS",
    "FeaturePoints",
    "Mesh",
    "Part",
    "Segmentation",
    "Tree",
    "batch",
    "evaluate",
    "features",
    "geodesic_distance",
    "label_colors",
    "read_mesh",
    "read_seg",
    "segment",
    "segment_file",
    "segmentation",
    "write_seg",
    "write_segments",
]


class Mesh:
    """A mesh with the connectivity ``segment`` builds for it, kept for repeated calls.

    ``Mesh(vertices, faces)`` with arrays as everywhere in this module, or ``Mesh(m)`` with a
    mesh object (trimesh, Open3D). The arrays are checked and the topology built once;
    ``segmentation(mesh, ...)`` and ``segment(mesh, ...)`` then reuse it, and reuse the
    feature points of the mesh's last segmentation while the feature options stay the same
    (another ``without``, ``parts``, the same call again): on the repository's fixtures a
    call on a kept ``Mesh`` takes about 0.6 of the time of one on the arrays
    (``benches/mesh_reuse.py``), with the same labels. A mesh segmented as its sheets
    (non-manifold edges, duplicate faces) or on a proxy (over 100,000 faces) has its feature
    points found again on each call. ``.vertices``
    (``float64 (n, 3)``) and ``.faces`` (``int64 (m, 3)``) give the arrays back, so a ``Mesh``
    is accepted wherever a mesh object is.

    Raises ``ValueError`` for a bad array.
    """

    __slots__ = ("_inner",)

    def __init__(self, vertices: Any, faces: Any = None) -> None:
        v, f = _mesh_args(vertices, faces, "Mesh")
        self._inner = _meshseg._Mesh(v, f)

    @property
    def vertices(self) -> np.ndarray:
        """The vertex positions, ``float64 (n, 3)``."""
        return self._inner.arrays()[0]

    @property
    def faces(self) -> np.ndarray:
        """The triangles, ``int64 (m, 3)``."""
        return self._inner.arrays()[1]

    def __len__(self) -> int:
        return self._inner.num_faces()

    def __repr__(self) -> str:
        return f"meshseg.Mesh({self._inner.num_vertices()} vertices, {self._inner.num_faces()} faces)"


class FeaturePoints(NamedTuple):
    """Prominent feature points (tips of salient parts; paper section 3.1), by descending
    score: ``vertices`` (``int64 (k,)`` vertex ids), ``positions`` (``float64 (k, 3)``),
    ``scores`` (``float64 (k,)``)."""

    vertices: np.ndarray
    positions: np.ndarray
    scores: np.ndarray


@dataclass(frozen=True)
class Part:
    """One segment of the automatic labelling, as a node of the part tree.

    ``label``: its label; ``kind``: the rule that found it (``"body"``, ``"feature"``,
    ``"ring"``, ``"outer"``, ``"handle"``, ``"crease"``, ``"axis"``); ``score``: its salience
    (higher is stronger); ``faces``: its face ids (``int64``), ``area``: its share of the
    mesh's area (with the parts inside it); ``parent``: the label of the part holding it
    (``None`` for a body); ``feature``: the feature point it was marched from (an index of
    ``Segmentation.features``), or ``None``."""

    label: int
    kind: str
    score: float
    faces: np.ndarray
    area: float
    parent: Optional[int]
    feature: Optional[int]


@dataclass(frozen=True)
class Tree:
    """The part tree as columns, one entry per node (``meshseg segment --tree``'s nodes).

    Nodes ``0..auto_parts`` are the automatic labelling's segments (node ``l`` is label
    ``l``); the rest are candidates the label rules dropped. ``parent`` (``int64``, -1 for a
    root), ``kind`` (names), ``score`` (``float64``; the automatic labelling is the nodes
    scoring at least ``threshold``), ``faces`` (``int64``: the region's face count at the
    node's level), ``area`` (its share of the mesh's area), ``level`` (``int64``: the part
    count at which the node first appears, -1 for none), ``reason`` (why the automatic
    labelling leaves it out, ``None`` for its segments), ``label`` (``int64``: its automatic
    label, -1 for a dropped candidate), ``feature`` (``int64``: the feature point it was
    marched from, -1 for none), ``salience`` (``float64``: the node's salience alone, the
    area share weighted by how far it protrudes from its cut, which
    ``Segmentation.labels_with_salience`` thresholds). ``min_parts``..``max_parts``: the
    counts ``labels_with_parts`` cuts exactly."""

    parent: np.ndarray
    kind: List[str]
    score: np.ndarray
    salience: np.ndarray
    faces: np.ndarray
    area: np.ndarray
    level: np.ndarray
    reason: List[Optional[str]]
    label: np.ndarray
    feature: np.ndarray
    min_parts: int
    auto_parts: int
    max_parts: int
    threshold: float


class Segmentation:
    """A whole segmentation (``segmentation()``): the labels and how they were found.

    - ``labels``: one ``int32`` label per face, equal to ``segment()``'s;
    - ``features``: the feature points used (``int64`` vertex ids), ``feature_positions``
      (``float64 (k, 3)``) and ``feature_scores``;
    - ``parts``: the automatic labelling's segments as ``Part`` records, by label;
    - ``tree``: the part tree (``Tree``); ``labels_with_parts(n)``: the labelling with ``n``
      segments cut from it (as ``segment(..., parts=n)``);
    - ``cuts``: the cut contours, one ``float64 (k, 3)`` array of points per cut (as the
      ``contour`` fields of ``meshseg segment --explain``).
    """

    __slots__ = ("_inner", "_tree")

    def __init__(self, inner: Any) -> None:
        self._inner = inner
        self._tree: Optional[Tree] = None

    @property
    def labels(self) -> np.ndarray:
        """One ``int32`` label per face (0 the body), as ``segment()``."""
        return self._inner.labels()

    @property
    def features(self) -> np.ndarray:
        """The feature points' vertex ids, ``int64 (k,)``."""
        return self._inner.features()

    @property
    def feature_positions(self) -> np.ndarray:
        """The feature points' positions, ``float64 (k, 3)``."""
        return self._inner.feature_positions()

    @property
    def feature_scores(self) -> np.ndarray:
        """The feature points' prominence scores, ``float64 (k,)``."""
        return self._inner.feature_scores()

    @property
    def cuts(self) -> List[np.ndarray]:
        """The cut contours, one ``float64 (k, 3)`` array per cut."""
        return self._inner.cuts()

    @property
    def tree(self) -> Tree:
        """The part tree (``Tree``)."""
        if self._tree is None:
            self._tree = Tree(**self._inner.tree())
        return self._tree

    @property
    def parts(self) -> List[Part]:
        """The automatic labelling's segments, by label."""
        t = self.tree
        out = []
        for node in range(t.auto_parts):
            parent = int(t.parent[node])
            feature = int(t.feature[node])
            out.append(
                Part(
                    label=int(t.label[node]),
                    kind=t.kind[node],
                    score=float(t.score[node]),
                    faces=np.flatnonzero(self.labels == node).astype(np.int64),
                    area=float(t.area[node]),
                    parent=None if parent < 0 else parent,
                    feature=None if feature < 0 else feature,
                )
            )
        return out

    def labels_with_parts(self, n: int) -> np.ndarray:
        """The labelling with ``n`` segments cut from the part tree (``int32`` per face): exactly
        ``n`` where the tree holds that many, else the nearest count it holds, with a
        ``UserWarning``. Raises ``ValueError`` below 1."""
        return self._inner.labels_with_parts(_parts(n))

    def labels_with_salience(self, t: float) -> np.ndarray:
        """The labelling cut from the part tree at salience ``t`` (``int32`` per face, as
        ``meshseg segment --salience T``): the roots and every node whose salience is at least
        ``t`` and whose parent is in. Not the automatic labelling, which the label rules decide
        (``labels``). Raises ``ValueError`` for NaN."""
        return self._inner.labels_with_salience(float(t))

    def node_faces(self, node: int) -> np.ndarray:
        """The face ids (``int64``) of tree node ``node``'s region at its level."""
        return self._inner.node_faces(int(node))

    def __repr__(self) -> str:
        return (
            f"meshseg.Segmentation({len(self.labels)} faces, {self.tree.auto_parts} segments, "
            f"{len(self.features)} feature points)"
        )


def segmentation(
    vertices: Any,
    faces: Any = None,
    *,
    preset: str = "default",
    without: Union[str, Iterable[str]] = (),
    threads: Optional[int] = None,
) -> Segmentation:
    """Segment a mesh and keep everything: labels, feature points, parts, tree, cuts.

    ``vertices`` and ``faces`` as for ``segment``, or a ``Mesh`` (its topology reused), or a
    mesh object. ``preset``, ``without`` and ``threads`` as for ``segment``; ``.labels`` is
    ``segment()``'s. Raises ``ValueError`` for a bad array or parameter.
    """
    mesh = vertices if isinstance(vertices, Mesh) and faces is None else Mesh(vertices, faces)
    inner = _meshseg.segmentation(mesh._inner, preset, _without(without), _threads(threads))
    return Segmentation(inner)


def _is_scene(obj: Any) -> bool:
    """Whether ``obj`` is a ``trimesh.Scene`` (without importing trimesh)."""
    return type(obj).__name__ == "Scene" and type(obj).__module__.startswith("trimesh")


def _mesh_args(vertices: Any, faces: Any, fn: str) -> Tuple[Any, Any]:
    """``(vertices, faces)``, taking them from a mesh object when ``faces`` is None: one with
    ``.vertices`` and ``.faces`` (trimesh, ``Mesh``), with ``.vertices`` and ``.triangles``
    (Open3D), or a ``trimesh.Scene`` (its geometry concatenated, with a warning)."""
    if faces is None:
        obj = vertices
        if _is_scene(obj):
            names = sorted(obj.geometry)
            to_geometry = getattr(obj, "to_geometry", None)
            mesh = to_geometry() if to_geometry is not None else obj.dump(concatenate=True)
            if not (hasattr(mesh, "vertices") and hasattr(mesh, "faces")):
                raise TypeError(
                    f"{fn}() got a trimesh.Scene without triangle meshes ({len(names)} "
                    "geometries); pass a trimesh.Trimesh"
                )
            warnings.warn(
                f"{fn}(): a trimesh.Scene of {len(names)} geometries ({', '.join(names[:5])}"
                f"{', ...' if len(names) > 5 else ''}): segmenting their concatenation, "
                "transforms applied (the labels follow its faces: scene.to_geometry()); pass "
                "scene.geometry[name] to segment one mesh alone, or load the file with "
                "trimesh.load(path, force='mesh')",
                UserWarning,
                stacklevel=3,
            )
            return mesh.vertices, mesh.faces
        if hasattr(obj, "vertices") and hasattr(obj, "faces"):
            return obj.vertices, obj.faces
        if hasattr(obj, "vertices") and hasattr(obj, "triangles"):
            # Open3D: Vector3dVector / Vector3iVector, which numpy reads without a copy.
            return np.asarray(obj.vertices), np.asarray(obj.triangles)
        raise TypeError(
            f"{fn}() needs faces, or as its first argument a mesh object: one with .vertices "
            "and .faces (trimesh.Trimesh, meshseg.Mesh), with .vertices and .triangles "
            f"(open3d.geometry.TriangleMesh), or a trimesh.Scene; got {type(obj).__name__}"
        )
    return vertices, faces


def _without(without: Union[str, Iterable[str]]) -> List[str]:
    if isinstance(without, str):
        return [w for w in without.split(",") if w]
    return [str(w) for w in without]


def _threads(threads: Optional[int]) -> Optional[int]:
    if threads is None:
        return None
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
        raise ValueError(f"threads must be a whole number of at least 1, not {threads!r}")
    if threads < 1:
        raise ValueError(f"threads must be at least 1; got {int(threads)}")
    return int(threads)


def _paths(paths: Any) -> List[str]:
    """One path (``str`` or ``os.PathLike``) or an iterable of them, as strings."""
    if isinstance(paths, (str, bytes, os.PathLike)):
        return [os.fsdecode(paths)]
    return [os.fsdecode(p) for p in paths]


def _parts(parts: Optional[int]) -> Optional[int]:
    if parts is None:
        return None
    if isinstance(parts, bool) or not isinstance(parts, (int, np.integer)):
        raise ValueError(f"parts must be a whole number of at least 1, not {parts!r}")
    if parts < 1:
        raise ValueError("parts must be at least 1 (the body alone)")
    return int(parts)


def label_colors(n: int, *, linear: bool = False) -> np.ndarray:
    """The colours of labels ``0..n-1`` as every preview and coloured file of meshseg draws
    them (``write_segments``, ``meshseg render``; label 0 light grey): ``(n, 3)`` ``uint8``
    sRGB, or with ``linear=True`` ``(n, 3)`` ``float64`` linear-light values in ``0..1``, as
    the ``.glb`` materials and Blender's material colours take them."""
    return _meshseg.label_colors(int(n), bool(linear))


def read_mesh(path: PathLike) -> Tuple[np.ndarray, np.ndarray]:
    """Read a mesh file in any format the command line reads (off, obj, ply, stl, gltf, glb).

    Returns ``(vertices, faces)``: ``float64`` of shape ``(n, 3)`` and ``int64`` of shape
    ``(m, 3)`` (polygons fan-triangulated, as the command line reads them).

    Raises ``OSError`` when the file cannot be read or is not a valid mesh (the message
    names the file, and the line or byte).
    """
    return _meshseg.read_mesh(os.fspath(path))


def segment(
    vertices: Any,
    faces: Any = None,
    *,
    preset: str = "default",
    without: Union[str, Iterable[str]] = (),
    threads: Optional[int] = None,
    parts: Optional[int] = None,
) -> np.ndarray:
    """Segment a mesh into its body (label 0) and salient parts (labels 1..n).

    ``vertices`` and ``faces`` are arrays (see the module docs), or ``vertices`` is an
    object with ``.vertices`` and ``.faces`` (a ``trimesh.Trimesh``) and ``faces`` is left
    out. ``preset`` is ``"default"`` (recommended) or ``"paper"``; ``without`` names
    extensions of the default preset to switch off (``EXTENSIONS``), as ``--without``.
    ``threads`` runs the computation on that many threads (at least 1; default: one per
    core); the labels do not depend on it.

    ``parts`` asks for that many segments (the body and ``parts - 1`` parts), cut from the
    part tree as ``meshseg segment --parts``: exactly that many where the tree holds them,
    else the nearest count it holds, with a ``UserWarning``. Every count's segments lie
    inside the segments of the count below it.

    Returns one ``int32`` label per face, identical to ``meshseg segment``'s ``.seg`` (with
    ``parts``, to ``meshseg segment --parts``). The GIL is released while it computes.

    Raises ``ValueError`` for a bad array or parameter (``parts`` or ``threads`` below 1).
    """
    if isinstance(vertices, Mesh) and faces is None:
        return _meshseg.segment_prepared(
            vertices._inner, preset, _without(without), _threads(threads), _parts(parts)
        )
    v, f = _mesh_args(vertices, faces, "segment")
    return _meshseg.segment(v, f, preset, _without(without), _threads(threads), _parts(parts))


def segment_file(
    path: PathLike,
    *,
    preset: str = "default",
    without: Union[str, Iterable[str]] = (),
    threads: Optional[int] = None,
    parts: Optional[int] = None,
) -> np.ndarray:
    """Read and segment a mesh file: ``segment(*read_mesh(path), ...)`` in one call.

    Raises ``OSError`` when the file cannot be read, ``ValueError`` when it cannot be
    segmented (``"segmenting PATH: the mesh has no faces"``) or for a bad parameter.
    """
    return _meshseg.segment_file(
        os.fspath(path), preset, _without(without), _threads(threads), _parts(parts)
    )


def features(vertices: Any, faces: Any = None, *, preset: str = "default") -> FeaturePoints:
    """The prominent feature points (tips of salient parts; paper section 3.1).

    As ``meshseg features --json``, as arrays: ``FeaturePoints(vertices, positions,
    scores)``, by descending score. ``preset`` is ``"default"`` or ``"paper"``. Every mesh
    ``segment`` takes is taken (non-manifold edges, duplicate faces).
    """
    v, f = _mesh_args(vertices, faces, "features")
    points = _meshseg.features(v, f, preset)
    k = len(points)
    return FeaturePoints(
        np.array([p["vertex"] for p in points], dtype=np.int64),
        np.array([p["position"] for p in points], dtype=np.float64).reshape(k, 3),
        np.array([p["score"] for p in points], dtype=np.float64),
    )


def geodesic_distance(
    vertices: Any,
    faces: Any = None,
    sources: Any = None,
    *,
    method: str = "fmm",
) -> np.ndarray:
    """The distance along the surface from every vertex to the nearest source vertex.

    As ``meshseg distance``: ``method="fmm"`` (fast marching, geodesic distance) or
    ``"dijkstra"`` (shortest paths along edges). ``sources`` is a vertex id or a sequence of
    them. Returns ``float64``, one value per vertex, ``inf`` where unreachable. With a mesh
    object: ``geodesic_distance(mesh, sources=[0])`` or ``geodesic_distance(mesh, None, [0])``.
    """
    if sources is None and faces is not None and hasattr(vertices, "faces"):
        # geodesic_distance(mesh, [0]): the second argument is the sources.
        faces, sources = None, faces
    if sources is None:
        raise TypeError("geodesic_distance() needs sources (a vertex id or a list of them)")
    v, f = _mesh_args(vertices, faces, "geodesic_distance")
    return _meshseg.geodesic_distance(v, f, np.atleast_1d(np.asarray(sources)), method)


def evaluate(
    vertices: Any,
    faces: Any,
    labels: Any = None,
    references: Any = None,
    *,
    raw: bool = False,
) -> Dict[str, Any]:
    """Score ``labels`` against reference segmentations with the Princeton Segmentation
    Benchmark's metrics, as ``meshseg eval --json``.

    ``references`` is a sequence whose items are label arrays or paths of ``.seg`` files.
    Returns ``{"per_reference": [scores, ...], "mean": scores, "segments": n}`` where
    ``scores`` maps ``cd, hd, rm, rf, ri, gce, lce, gcef, lcef`` to a float (``None`` where
    undefined) and ``segments`` counts the segments of ``labels`` after the benchmark's
    normalisation (skipped with ``raw=True``, as ``--raw``). With a mesh object:
    ``evaluate(mesh, labels, references)``.
    """
    if references is None and hasattr(vertices, "faces"):
        vertices, faces, labels, references = vertices, None, faces, labels
    if labels is None or references is None:
        raise TypeError("evaluate() needs labels and references")
    v, f = _mesh_args(vertices, faces, "evaluate")
    if isinstance(references, (str, os.PathLike)):
        references = [references]
    num_faces = len(f)
    refs = [
        read_seg(r, num_faces) if isinstance(r, (str, os.PathLike)) else r for r in references
    ]
    return _meshseg.evaluate(v, f, labels, refs, raw)


def write_segments(path: PathLike, vertices: Any, faces: Any = None, labels: Any = None) -> None:
    """Write the mesh coloured by segment, the format chosen by the extension, as
    ``meshseg segment --ply/--glb``: ``.ply`` per-face colours, ``.glb``/``.gltf`` one node
    and material per segment, ``.off`` coloured faces, ``.obj`` one group per segment.

    The file is written atomically (no partial file on error). With a mesh object:
    ``write_segments(path, mesh, labels)``.
    """
    if labels is None and hasattr(vertices, "faces"):
        vertices, faces, labels = vertices, None, faces
    if labels is None:
        raise TypeError("write_segments() needs labels")
    v, f = _mesh_args(vertices, faces, "write_segments")
    _meshseg.write_segments(os.fspath(path), v, f, labels)


def write_seg(path: PathLike, labels: Any) -> None:
    """Write labels as a ``.seg`` file (one label per line, in face order), atomically."""
    _meshseg.write_seg(os.fspath(path), labels)


def read_seg(path: PathLike, num_faces: Optional[int] = None) -> np.ndarray:
    """Read a ``.seg`` file as ``int32`` labels; checked against ``num_faces`` when given."""
    return _meshseg.read_seg(os.fspath(path), num_faces)


#: One mesh of ``batch``: ``{"path", "seg", "skipped", "faces", "segments", "seconds",
#: "error", "exception"}`` (see ``batch``; ``faces``, ``segments`` and ``seconds`` are None
#: for a skipped or failed mesh).
BatchRecord = Dict[str, Any]


def batch(
    paths: Union[PathLike, Iterable[PathLike]],
    out_dir: PathLike,
    *,
    preset: str = "default",
    without: Union[str, Iterable[str]] = (),
    outputs: Sequence[str] = ("seg",),
    skip_existing: bool = False,
    threads: Optional[int] = None,
    progress: Optional[Any] = None,
) -> List[BatchRecord]:
    """Segment mesh files into ``out_dir`` as ``meshseg batch`` does: the same files, bit for
    bit, written by the same library loop.

    - ``paths``: one path (``str`` or ``os.PathLike``) or a list of them: mesh files, or
      folders whose mesh files (``MESH_EXTENSIONS``, not in subfolders) are taken in name
      order. Two meshes with one stem are refused.
    - ``preset``, ``without``: as ``segment``.
    - ``outputs``: ``"seg"`` and any of ``"ply"`` (coloured mesh) and ``"glb"`` (one node per
      segment), written beside it as ``--ply`` and ``--glb`` do; the ``.seg`` last, so that a
      ``.seg`` present means all the mesh's files are.
    - ``skip_existing``: leave out meshes whose ``<stem>.seg`` is in ``out_dir`` (to resume).
    - ``threads``: worker threads, at least 1 (default: one per core); the labels do not
      depend on it.
    - ``progress``: called as ``progress(record, finished, total)`` after each mesh (from the
      worker threads, in the order they finish); an exception it raises is raised again
      when the batch is over.

    Returns one record per mesh, in input order (``BatchRecord``):

    - ``path``, ``seg``: the mesh and its labels file (``str``);
    - ``skipped``: ``True`` where ``skip_existing`` left it out;
    - ``faces``, ``segments`` (``int``), ``seconds`` (``float``, the time to read and segment
      it): for a segmented mesh; **None for a skipped or failed one** (a progress callback
      that formats them checks ``record["error"]`` or ``record["skipped"]`` first);
    - ``error``: None, or the message ``meshseg batch`` prints for that mesh (the others go
      on); ``exception``: None, or the exception ``read_mesh``/``segment_file`` would raise
      for it: ``FileNotFoundError`` for a missing file, another ``OSError`` for a file that
      cannot be read or is not a valid mesh, ``ValueError`` for a mesh that cannot be
      segmented.

    The output folder is created when missing, and removed again if no mesh wrote into it.

    Raises ``ValueError`` before anything is written for a bad parameter (``threads`` below
    1, say), clashing stems, an empty folder or an output that would overwrite an input
    mesh; ``OSError`` for a folder that cannot be listed or created.
    """
    return list(
        _meshseg.batch(
            _paths(paths),
            os.fspath(out_dir),
            preset,
            _without(without),
            list(outputs),
            bool(skip_existing),
            _threads(threads),
            progress,
        )
    )
