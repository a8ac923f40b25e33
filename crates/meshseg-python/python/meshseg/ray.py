"""Segment a dataset as Ray tasks: ``meshseg batch`` for clusters.

``segment_dataset`` runs one Ray task per mesh on whatever cluster ``ray.init`` connected
to (``ray.init(address="auto")`` on a cluster node; without a call, a local cluster is
started, as ``ray.init()`` does). This module only distributes the paths: the folders, the
output names and their checks are ``meshseg.batch``'s (the library loop of ``meshseg
batch``), and each task calls ``meshseg.batch`` on its one mesh, which reads it, segments it
and writes ``<stem>.seg`` (and ``.ply``/``.glb`` when asked) into ``out_dir``; the files are
the same bytes as ``meshseg batch``'s. A mesh that fails is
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

#: The file extensions a folder given in ``paths`` is searched for (``meshseg.batch``'s).
MESH_EXTENSIONS = meshseg.MESH_EXTENSIONS

Record = Dict[str, Any]


def _is_uri(p: str) -> bool:
    return "://" in p


def _fs(uri: str) -> Tuple[Any, str]:
    import pyarrow.fs

    return pyarrow.fs.FileSystem.from_uri(uri)


def _exists(path: str) -> bool:
    import pyarrow.fs

    fs, p = _fs(path)
    return fs.get_file_info(p).type == pyarrow.fs.FileType.File


def _basename(path: str) -> str:
    return posixpath.basename(path.rstrip("/")) if _is_uri(path) else os.path.basename(path)


def _record(
    path: str,
    seg: str,
    *,
    skipped: bool = False,
    error: Optional[str] = None,
    exception: Optional[BaseException] = None,
) -> Record:
    """The record of a mesh not segmented (skipped, or failed with ``error`` and the exception
    that says why)."""
    if error is not None and exception is None:
        exception = OSError(error)
    return {
        "path": path,
        "seg": seg,
        "skipped": skipped,
        "faces": None,
        "segments": None,
        "seconds": None,
        "error": error,
        "exception": exception,
    }


def _segment_one(
    path: str,
    seg: str,
    out_dir: str,
    preset: str,
    without: List[str],
    outputs: List[str],
    skip_existing: bool,
    threads: int,
) -> Record:
    """One mesh: ``meshseg.batch`` on it, through a temporary folder for ``pyarrow.fs`` URIs
    (the input copied in, the outputs copied out with the ``.seg`` last)."""
    if not _is_uri(path) and not _is_uri(out_dir):
        return meshseg.batch(
            [path],
            out_dir,
            preset=preset,
            without=without,
            outputs=outputs,
            skip_existing=skip_existing,
            threads=threads,
        )[0]
    if skip_existing and (_exists(seg) if _is_uri(seg) else os.path.isfile(seg)):
        return _record(path, seg, skipped=True)
    tmp = tempfile.mkdtemp(prefix="meshseg-")
    try:
        local = path
        if _is_uri(path):
            local = os.path.join(tmp, "in", _basename(path))
            os.makedirs(os.path.dirname(local))
            fs, p = _fs(path)
            try:
                with fs.open_input_stream(p) as src, open(local, "wb") as dst:
                    shutil.copyfileobj(src, dst)
            except Exception as e:
                return _record(path, seg, error=f"{path}: {e}", exception=e)
        local_out = os.path.join(tmp, "out") if _is_uri(out_dir) else out_dir
        record = meshseg.batch(
            [local], local_out, preset=preset, without=without, outputs=outputs, threads=threads
        )[0]
        if record["error"] is not None:
            record["error"] = record["error"].replace(local, path)
            record["exception"] = type(record["exception"])(record["error"])
        elif _is_uri(out_dir):
            stem = _basename(seg)[: -len(".seg")]
            for ext in [o for o in outputs if o != "seg"] + ["seg"]:  # the .seg last
                fs, p = _fs(f"{out_dir}/{stem}.{ext}")
                with open(os.path.join(local_out, f"{stem}.{ext}"), "rb") as src:
                    with fs.open_output_stream(p) as dst:
                        shutil.copyfileobj(src, dst)
        record.update(path=path, seg=seg)
        return record
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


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

    - ``paths``: one path or a list of them: mesh files (local paths or ``pyarrow.fs``
      URIs), or local folders, whose mesh files (``MESH_EXTENSIONS``, not in subfolders)
      are taken in name order. Two meshes with the same stem are refused (they would write
      the same file).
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
    "segments", "seconds", "error", "exception"}`` as ``meshseg.batch``'s (``faces``,
    ``segments`` and ``seconds`` are None for a skipped or failed mesh); ``error`` is None or
    the message ``meshseg batch`` prints for that mesh, ``exception`` the exception (a Ray
    task that died: Ray's).

    Raises ``ValueError`` before any task starts for a bad parameter or clashing stems.
    """
    import ray

    out_dir = os.fspath(out_dir)
    outputs = list(dict.fromkeys(outputs))
    without = meshseg._without(without)
    _meshseg.check_params(preset, without)
    if num_cpus <= 0:
        raise ValueError("num_cpus must be positive")
    threads = max(1, int(num_cpus))
    # Folders expanded, output names given and checked by the library (nothing written).
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]  # one path, not its characters
    jobs = _meshseg.batch_jobs([os.fspath(p) for p in paths], out_dir, outputs)
    files = [f for f, _ in jobs]
    if not _is_uri(out_dir):
        os.makedirs(out_dir, exist_ok=True)

    records: List[Optional[Record]] = [None] * len(files)
    todo = range(len(files))
    bar = _Progress(len(files), progress)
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
                f, seg = jobs[i]
                ref = task.remote(f, seg, out_dir, preset, without, outputs, skip_existing, threads)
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
                        f, seg = jobs[i]
                        record = _record(
                            f, seg, error=f"{f}: the Ray task failed: {e}", exception=e
                        )
                    records[i] = record
                    bar.update(record)
                submit()
        finally:
            bar.close()
    else:
        bar.close()
    return [r for r in records if r is not None]
