#!/usr/bin/env python3
"""Benchmark of the Python package against the Rust library and `meshseg batch`.

Two ratios, each against a baseline measured in the same run:

1. Python overhead: `meshseg.segment(vertices, faces)` on numpy arrays against the Rust API
   (`meshseg::segment` on a `TriMesh`), mesh by mesh. The Rust time is taken inside the
   extension around the library call alone (`_meshseg._segment_timed`); the Python time is
   the wall time of the whole `meshseg.segment` call (argument checks, conversion of the
   arrays, the mesh's validation, the labels' array). Two numbers are printed:
   - within one call: (call time - library time) / library time, summed over the meshes:
     what the binding adds, free of the machine's noise between calls;
   - across calls: the sum of `meshseg.segment` times over the sum of library times of
     separate calls (alternating), which includes that noise.
   Target: under 3 % of the segmentation time.

2. Ray throughput: `meshseg.ray.segment_dataset` on a local Ray of 2 CPUs against
   `meshseg batch -j 2`, over the same meshes into fresh folders, alternating the two
   `--repeats` times; the ratio is batch's wall time over Ray's (at least 0.85 is the
   target). Ray is started and warmed up (two small meshes) before the timing; starting a
   cluster is not part of a dataset's throughput. Ray runs its workers at nice 15 by
   default (`worker_niceness`, below its own daemons); on a machine shared with other work
   that alone made them 3.4 times slower than `meshseg batch` at nice 0, so the workers run
   at nice 0 here, as batch does (`--worker-niceness` to change it).

Usage (from the repository, with the package installed in the current environment):

    python crates/meshseg-python/benches/bench.py --data ../shared/psb/off [--every 1]

`--data` is a folder of meshes (default ../shared/psb/off when it exists); `--every K`
takes every K-th mesh in name order (to shorten the run); `--meshseg` the binary (default
target/release/meshseg).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import meshseg
from meshseg import _meshseg

REPO = pathlib.Path(__file__).resolve().parents[3]


def mesh_files(data: pathlib.Path, every: int) -> list[pathlib.Path]:
    exts = {".off", ".obj", ".ply", ".stl", ".gltf", ".glb"}
    files = sorted(p for p in data.iterdir() if p.suffix.lower() in exts)
    return files[::every]


def overhead(files: list[pathlib.Path]) -> None:
    meshes = [meshseg.read_mesh(p) for p in files]
    within_call = 0.0
    library_same_call = 0.0
    python_calls = 0.0
    library_calls = 0.0
    for v, f in meshes:
        # The library alone (inside the extension) and the whole call around it.
        t = time.perf_counter()
        _, lib = _meshseg._segment_timed(v, f, "default", [], None)
        whole = time.perf_counter() - t
        within_call += whole - lib
        library_same_call += lib
        library_calls += lib
        # The public function, timed from Python.
        t = time.perf_counter()
        meshseg.segment(v, f)
        python_calls += time.perf_counter() - t
    faces = sum(len(f) for _, f in meshes)
    print(f"python segment vs the Rust API: {len(meshes)} meshes, {faces} faces")
    print(f"  library time (sum over meshes):          {library_same_call:9.3f} s")
    print(
        f"  overhead within one call:                 {within_call:9.4f} s = "
        f"{100 * within_call / library_same_call:.3f} % of the segmentation time"
    )
    print(
        f"  meshseg.segment over the library, across calls: {python_calls:.3f} s / "
        f"{library_calls:.3f} s = {python_calls / library_calls:.4f} "
        f"({100 * (python_calls / library_calls - 1):+.2f} %, machine noise included)"
    )


def throughput(files: list[pathlib.Path], binary: str, repeats: int, niceness: int) -> None:
    import ray

    import meshseg.ray

    ray.init(
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        _system_config={"worker_niceness": niceness},
    )
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="meshseg-bench-"))
    try:
        small = sorted(files, key=lambda p: p.stat().st_size)[:2]
        meshseg.ray.segment_dataset(small, tmp / "warm", progress=False)
        paths = [str(p) for p in files]
        batch_s, ray_s = [], []
        for i in range(repeats):
            out = tmp / f"batch{i}"
            t = time.perf_counter()
            p = subprocess.run(
                [binary, "batch", *paths, "--out-dir", str(out), "-j", "2"],
                capture_output=True,
                text=True,
            )
            batch_s.append(time.perf_counter() - t)
            if p.returncode != 0:
                print(p.stderr[-2000:], file=sys.stderr)
            out = tmp / f"ray{i}"
            t = time.perf_counter()
            records = meshseg.ray.segment_dataset(paths, out, progress=False)
            ray_s.append(time.perf_counter() - t)
            failed = [r for r in records if r["error"]]
            if failed:
                print(f"  {len(failed)} failed, e.g. {failed[0]['error']}", file=sys.stderr)
            same = all(
                (tmp / f"batch{i}" / n).read_bytes() == (out / n).read_bytes()
                for n in os.listdir(out)
            )
            print(
                f"  run {i + 1}: batch -j 2 {batch_s[-1]:7.2f} s, segment_dataset "
                f"{ray_s[-1]:7.2f} s, ratio {batch_s[-1] / ray_s[-1]:.3f}, "
                f"same files: {same}"
            )
        print(f"segment_dataset (2 local CPUs) vs meshseg batch -j 2: {len(files)} meshes")
        print(
            f"  throughput ratio (batch time / Ray time), total: "
            f"{sum(batch_s) / sum(ray_s):.3f}; best of each: {min(batch_s) / min(ray_s):.3f}"
        )
    finally:
        ray.shutdown()
        shutil.rmtree(tmp, ignore_errors=True)


def main() -> None:
    default_data = REPO.parent / "shared" / "psb" / "off"
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=pathlib.Path, default=default_data if default_data.is_dir() else None)
    ap.add_argument("--every", type=int, default=1, help="take every K-th mesh")
    ap.add_argument("--meshseg", default=str(REPO / "target" / "release" / "meshseg"))
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--skip-ray", action="store_true")
    ap.add_argument("--skip-overhead", action="store_true")
    ap.add_argument("--worker-niceness", type=int, default=0)
    args = ap.parse_args()
    if args.data is None:
        ap.error("--data DIR is needed (../shared/psb/off does not exist)")
    files = mesh_files(args.data, args.every)
    print(f"data: {args.data} ({len(files)} meshes), meshseg {meshseg.__version__}")
    if not args.skip_overhead:
        overhead(files)
    if not args.skip_ray:
        throughput(files, args.meshseg, args.repeats, args.worker_niceness)


if __name__ == "__main__":
    main()
