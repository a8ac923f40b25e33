#!/usr/bin/env python3
"""What a ``meshseg.Mesh`` kept between calls saves: paired runs, in one process.

For each mesh, ``meshseg.Mesh(v, f)`` is built once (not timed) and segmented once (the
call that finds its feature points); then, ``--repeats`` times, in alternating order:

- A: ``meshseg.segment(v, f, without=W)`` on the arrays (everything built again);
- B: ``meshseg.segment(mesh, without=W)`` on the kept ``Mesh`` (its topology and the feature
  points of its last segmentation reused where the feature options are the same).

``W`` cycles through ``--without`` values (default: none, then ``refine``, then
``growth``), the use a kept ``Mesh`` is for: the same mesh under other parameters. Each
pair's ratio B/A is taken; printed: per mesh the median ratio, and over all pairs the
median ratio and the ratio of summed times. B's labels are checked equal to A's.

Usage (from the repository, with the package installed):

    python crates/meshseg-python/benches/mesh_reuse.py [--data ../shared/psb/off --every 8]

Default data: the repository's fixtures (``fixtures/*.off``).
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import time

import numpy as np

import meshseg

REPO = pathlib.Path(__file__).resolve().parents[3]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=pathlib.Path, default=REPO / "fixtures")
    ap.add_argument("--every", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--without", nargs="*", default=["", "refine", "growth"])
    args = ap.parse_args()
    exts = {".off", ".obj", ".ply", ".stl", ".gltf", ".glb"}
    files = sorted(p for p in args.data.iterdir() if p.suffix.lower() in exts)[:: args.every]
    ratios, total_a, total_b = [], 0.0, 0.0
    print(f"{'mesh':<24} {'faces':>8} {'A s':>8} {'B s':>8} {'B/A':>6}")
    for path in files:
        v, f = meshseg.read_mesh(path)
        try:
            mesh = meshseg.Mesh(v, f)
            meshseg.segment(mesh)
        except ValueError as e:
            print(f"{path.name:<24} skipped: {e}")
            continue
        own, sa, sb = [], 0.0, 0.0
        for r in range(args.repeats):
            for w in args.without:
                order = ("A", "B") if (r + len(own)) % 2 == 0 else ("B", "A")
                t = {}
                out = {}
                for which in order:
                    t0 = time.perf_counter()
                    if which == "A":
                        out[which] = meshseg.segment(v, f, without=w)
                    else:
                        out[which] = meshseg.segment(mesh, without=w)
                    t[which] = time.perf_counter() - t0
                assert np.array_equal(out["A"], out["B"]), (path.name, w)
                own.append(t["B"] / t["A"])
                sa += t["A"]
                sb += t["B"]
        ratios += own
        total_a += sa
        total_b += sb
        n = len(own)
        print(f"{path.name:<24} {len(f):>8} {sa / n:>8.3f} {sb / n:>8.3f} "
              f"{statistics.median(own):>6.3f}")
    print(f"{len(ratios)} pairs over {len(files)} meshes: median B/A {statistics.median(ratios):.3f}, "
          f"summed times B/A {total_b / total_a:.3f} (A {total_a:.1f} s, B {total_b:.1f} s)")


if __name__ == "__main__":
    main()
