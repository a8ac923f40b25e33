"""Segment a dataset as Ray tasks: ``meshseg batch`` for clusters.

``segment_dataset`` runs one Ray task per mesh on whatever cluster ``ray.init`` connected
to (``ray.init(address="auto")`` on a cluster node; without a call, a local cluster is
started, as ``ray.init()`` does). Each task reads its mesh, segments it exactly as
``meshseg batch`` does and writes ``<stem>.seg`` (and ``.ply``/``.glb`` when asked) into
``out_dir``; the files are the same bytes as ``meshseg batch``'s. A mesh that fails is
reported in its record and the others go on. The driver shows a progress bar (``tqdm`` when
it is installed, a plain one on stderr otherwise).

Paths may be local (every worker must see them: on a cluster, a shared filesystem) or URIs
that ``pyarrow.fs`` opens (``s3://bucket/meshes/a.off``, ``gs://...``, ``hdfs://...``);
``out_dir`` likewise. Remote inputs are copied to a temporary folder on the worker before
reading, so every format reads as it does from a local file.

Ray runs its workers at nice 15 by default (below its own daemons). On a node shared with
other work, they then get little CPU; start Ray with ``ray.init(_system_config={
"worker_niceness": 0})`` (or ``RAY_worker_niceness=0 ray start ...``) to run them as any
other program.

>>> import ray, meshseg.ray
>>> ray.init(address="auto")                                        # doctest: +SKIP
>>> records = meshseg.ray.segment_dataset(paths, "/shared/labels")  # doctest: +SKIP
>>> [r["path"] for r in records if r["error"]]                      # doctest: +SKIP
"""

from __future__ import annotations

import os
import posixpath
import shutil
import sys
import tempfile
import time
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import meshseg

from . import _meshseg

__all__ = ["segment_dataset", "MESH_EXTENSIONS"]

#: The file extensions a folder given in ``paths`` is searched for (as ``meshseg batch``).
MESH_EXTENSIONS = ("off", "obj", "ply", "stl", "gltf", "glb")

_OUTPUTS = ("seg", "ply", "glb")

Record = Dict[str, Any]


def _is_uri(p: str) -> bool:
    return "://" in p


def _fs(uri: str) -> Tuple[Any, str]:
    import pyarrow.fs

    return pyarrow.fs.FileSystem.from_uri(uri)


def _join(out_dir: str, name: str) -> str:
    if _is_uri(out_dir):
        return out_dir.rstrip("/") + "/" + name
    return os.path.join(out_dir, name)


def _exists(path: str) -> bool:
    if _is_uri(path):
        import pyarrow.fs

        fs, p = _fs(path)
        return fs.get_file_info(p).type == pyarrow.fs.FileType.File
    return os.path.isfile(path)


def _basename(path: str) -> str:
    return posixpath.basename(path.rstrip("/")) if _is_uri(path) else os.path.basename(path)


def _stem(path: str) -> str:
    name = _basename(path)
    stem, dot, _ = name.rpartition(".")
    return stem if dot and stem else name


def _expand(paths: Iterable[Union[str, "os.PathLike[str]"]]) -> List[str]:
    """Files as given; local folders expanded to their mesh files in name order."""
    files: List[str] = []
    for p in paths:
        p = os.fspath(p)
        if not _is_uri(p) and os.path.isdir(p):
            found = sorted(
                os.path.join(p, n)
                for n in os.listdir(p)
                if os.path.isfile(os.path.join(p, n))
                and n.rpartition(".")[2].lower() in MESH_EXTENSIONS
                and "." in n
            )
            if not found:
                raise ValueError(f"folder {p} holds no mesh file")
            files.extend(found)
        else:
            files.append(p)
    return files


def _segment_one(
    path: str,
    out_dir: str,
    stem: str,
    preset: str,
    without: List[str],
    extras: List[str],
    threads: int,
) -> Record:
    """One mesh, as ``meshseg batch`` does it: read, segment, write the extras, the labels
    last (so that a ``.seg`` present means all the mesh's files are)."""
    seg_path = _join(out_dir, stem + ".seg")
    record: Record = {
        "path": path,
        "seg": seg_path,
        "skipped": False,
        "faces": None,
        "segments": None,
        "seconds": None,
        "error": None,
    }
    tmp = None
    try:
        t = time.perf_counter()
        local = path
        if _is_uri(path):
            tmp = tempfile.mkdtemp(prefix="meshseg-")
            local = os.path.join(tmp, _basename(path))
            fs, p = _fs(path)
            with fs.open_input_stream(p) as src, open(local, "wb") as dst:
                shutil.copyfileobj(src, dst)
        try:
            vertices, faces = meshseg.read_mesh(local)
        except OSError as e:
            raise OSError(str(e).replace(local, path)) from None
        try:
            labels = meshseg.segment(
                vertices, faces, preset=preset, without=without, threads=threads
            )
        except ValueError as e:
            raise ValueError(f"segmenting {path}: {e}") from None
        record["seconds"] = time.perf_counter() - t
        if _is_uri(out_dir):
            if tmp is None:
                tmp = tempfile.mkdtemp(prefix="meshseg-")
            written = []
            for ext in extras + ["seg"]:
                lp = os.path.join(tmp, f"out-{stem}.{ext}")
                _write(lp, ext, vertices, faces, labels)
                written.append((lp, _join(out_dir, f"{stem}.{ext}")))
            for lp, dest in written:  # the .seg last
                fs, p = _fs(dest)
                with open(lp, "rb") as src, fs.open_output_stream(p) as dst:
                    shutil.copyfileobj(src, dst)
        else:
            for ext in extras + ["seg"]:
                _write(os.path.join(out_dir, f"{stem}.{ext}"), ext, vertices, faces, labels)
        record["faces"] = int(len(faces))
        record["segments"] = int(labels.max()) + 1 if len(labels) else 0
    except Exception as e:  # reported in the record; the other meshes go on
        record["error"] = str(e)
        record["seconds"] = None
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    return record


def _write(path: str, ext: str, vertices: Any, faces: Any, labels: Any) -> None:
    if ext == "seg":
        meshseg.write_seg(path, labels)
    else:
        meshseg.write_segments(path, vertices, faces, labels)


class _Progress:
    """tqdm when installed, else one line on stderr rewritten in place."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total, self.done, self.failed = total, 0, 0
        self.enabled = enabled
        self.bar = None
        self.t0 = time.perf_counter()
        if not enabled:
            return
        try:
            from tqdm.auto import tqdm
        except ImportError:
            self._plain()
        else:
            self.bar = tqdm(total=total, desc="meshseg", unit="mesh")

    def update(self, record: Record) -> None:
        self.done += 1
        self.failed += record["error"] is not None
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(1)
            if self.failed:
                self.bar.set_postfix(failed=self.failed)
        else:
            self._plain()

    def _plain(self) -> None:
        width = 30
        filled = width * self.done // max(self.total, 1)
        sys.stderr.write(
            f"\rmeshseg [{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total}"
            f" meshes, {self.failed} failed, {time.perf_counter() - self.t0:.1f} s"
        )
        sys.stderr.flush()

    def close(self) -> None:
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.close()
        else:
            sys.stderr.write("\n")


def segment_dataset(
    paths: Iterable[Union[str, "os.PathLike[str]"]],
    out_dir: Union[str, "os.PathLike[str]"],
    *,
    preset: str = "default",
    without: Union[str, Iterable[str]] = (),
    skip_existing: bool = False,
    outputs: Sequence[str] = ("seg",),
    num_cpus: float = 1,
    max_in_flight: Optional[int] = None,
    progress: bool = True,
) -> List[Record]:
    """Segment meshes as Ray tasks, writing ``<stem>.seg`` per mesh into ``out_dir``.

    - ``paths``: mesh files (local paths or ``pyarrow.fs`` URIs), or local folders, whose
      mesh files (``MESH_EXTENSIONS``, not in subfolders) are taken in name order. Two
      meshes with the same stem are refused (they would write the same file).
    - ``preset``, ``without``: as ``meshseg.segment``.
    - ``skip_existing``: leave out meshes whose ``<stem>.seg`` is already in ``out_dir``
      (to resume an interrupted run); they get a record with ``skipped=True``.
    - ``outputs``: ``"seg"`` and any of ``"ply"`` (coloured mesh) and ``"glb"`` (one node
      per segment), written beside it as ``meshseg batch --ply --glb`` does.
    - ``num_cpus``: CPUs per task (Ray's resource; the task segments on that many threads).
    - ``max_in_flight``: tasks submitted at a time (default: four per CPU of the cluster),
      so that the driver holds a bounded number of pending tasks whatever the dataset's size.
    - ``progress``: show the progress bar on the driver.

    Returns one record per mesh, in input order: ``{"path", "seg", "skipped", "faces",
    "segments", "seconds", "error"}``; ``error`` is None or the message ``meshseg batch``
    prints for that mesh, ``seconds`` the time to read and segment it.

    Raises ``ValueError`` before any task starts for a bad parameter or clashing stems.
    """
    import ray

    out_dir = os.fspath(out_dir)
    outputs = list(dict.fromkeys(outputs))
    unknown = [o for o in outputs if o not in _OUTPUTS]
    if unknown or "seg" not in outputs:
        raise ValueError(
            f"outputs must hold 'seg' and any of 'ply', 'glb'; got {tuple(outputs)!r}"
        )
    extras = [o for o in _OUTPUTS if o in outputs and o != "seg"]
    without = meshseg._without(without)
    _meshseg.check_params(preset, without)
    if num_cpus <= 0:
        raise ValueError("num_cpus must be positive")
    threads = max(1, int(num_cpus))

    files = _expand(paths)
    stems: Dict[str, str] = {}
    for f in files:
        s = _stem(f)
        if s in stems:
            raise ValueError(
                f"{stems[s]} and {f} would both write {s}.seg into {out_dir}"
            )
        stems[s] = f
    if not _is_uri(out_dir):
        for ext in extras:
            for s, f in stems.items():
                target = os.path.join(out_dir, f"{s}.{ext}")
                if not _is_uri(f) and os.path.exists(target) and os.path.samefile(target, f):
                    raise ValueError(
                        f"the {ext} output would overwrite the input mesh {f}: choose another "
                        "out_dir"
                    )
        os.makedirs(out_dir, exist_ok=True)

    records: List[Optional[Record]] = [None] * len(files)
    todo: List[int] = []
    for i, f in enumerate(files):
        seg = _join(out_dir, _stem(f) + ".seg")
        if skip_existing and _exists(seg):
            records[i] = {
                "path": f,
                "seg": seg,
                "skipped": True,
                "faces": None,
                "segments": None,
                "seconds": None,
                "error": None,
            }
        else:
            todo.append(i)

    bar = _Progress(len(files), progress)
    for r in records:
        if r is not None:
            bar.update(r)
    if todo:
        if not ray.is_initialized():
            ray.init()
        task = ray.remote(_segment_one).options(num_cpus=num_cpus, max_retries=1)
        if max_in_flight is None:
            max_in_flight = max(4, 4 * int(ray.cluster_resources().get("CPU", 1)))
        pending: Dict[Any, int] = {}
        queue = iter(todo)

        def submit() -> None:
            for i in queue:
                f = files[i]
                ref = task.remote(f, out_dir, _stem(f), preset, without, extras, threads)
                pending[ref] = i
                if len(pending) >= max_in_flight:
                    return

        submit()
        try:
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1)
                for ref in ready:
                    i = pending.pop(ref)
                    try:
                        record = ray.get(ref)
                    except Exception as e:  # the worker died (a crash, out of memory)
                        record = {
                            "path": files[i],
                            "seg": _join(out_dir, _stem(files[i]) + ".seg"),
                            "skipped": False,
                            "faces": None,
                            "segments": None,
                            "seconds": None,
                            "error": f"{files[i]}: the Ray task failed: {e}",
                        }
                    records[i] = record
                    bar.update(record)
                submit()
        finally:
            bar.close()
    else:
        bar.close()
    return [r for r in records if r is not None]
