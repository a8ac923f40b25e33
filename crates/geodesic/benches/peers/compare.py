#!/usr/bin/env python3
"""Geodesic distances: this crate's fast marching and Dijkstra against peers.

Run through `run.sh` beside this file (it sets up the Python environment, builds the Rust
side and pins everything to one core). For each mesh: a few source vertices spread over the
vertex ids; exact MMP geodesics from tvb-gdist as ground truth; for every method the best over
REPEATS runs of the mean time per source (single-threaded, set-up excluded and reported
separately), and the mean absolute error divided by the largest exact distance, averaged over
the sources.

Methods: this crate's FMM and Dijkstra (the `peer_timing` example), geometry-central's fast
marching and heat method (potpourri3d), meshlib's computeSurfaceDistances.
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np


def read_off(path):
    with open(path) as f:
        tokens = []
        header = f.readline().strip()
        assert header.startswith("OFF"), path
        rest = f.read().split()
    nv, nf = int(rest[0]), int(rest[1])
    vals = rest[3:]
    v = np.array(vals[: 3 * nv], dtype=np.float64).reshape(nv, 3)
    fv = np.array(vals[3 * nv : 3 * nv + 4 * nf], dtype=np.int64).reshape(nf, 4)
    assert (fv[:, 0] == 3).all(), "triangles only"
    return v, fv[:, 1:].copy()


def best_time(fn, sources, repeats):
    """Best over at least `repeats` rounds (and at least 1 s, at most 50 rounds) of the mean
    time per source; returns (seconds, fields). The best round is the least disturbed by other
    load on the machine."""
    best = float("inf")
    fields = None
    start = time.perf_counter()
    rounds = 0
    while rounds < repeats or (time.perf_counter() - start < 1.0 and rounds < 50):
        t = time.perf_counter()
        out = [fn(s) for s in sources]
        best = min(best, (time.perf_counter() - t) / len(sources))
        fields = out
        rounds += 1
    return best, fields


def mean_error(fields, exact):
    errs = []
    for d, e in zip(fields, exact):
        d = np.asarray(d, dtype=np.float64).ravel()
        errs.append(np.mean(np.abs(d - e)) / np.max(e))
    return float(np.mean(errs))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.abspath(os.path.join(here, "..", "..", "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=os.path.join(root, "..", "shared", "psb"))
    ap.add_argument("--meshes", default="1,101,281,305", help="benchmark mesh ids")
    ap.add_argument("--sources", type=int, default=5, help="sources per mesh")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--example", default=os.path.join(root, "target", "release", "examples", "peer_timing"))
    ap.add_argument("--out", default=os.path.join(root, "target", "peers"))
    args = ap.parse_args()

    import gdist
    import potpourri3d as pp3d
    import meshlib.mrmeshpy as mm
    import meshlib.mrmeshnumpy as mn

    os.makedirs(args.out, exist_ok=True)
    rows = []
    for mid in args.meshes.split(","):
        path = os.path.join(args.data, "off", f"{mid}.off")
        if not os.path.exists(path):
            print(f"skipping mesh {mid}: {path} not found", file=sys.stderr)
            continue
        v, f = read_off(path)
        nv = len(v)
        sources = [int(x) for x in np.linspace(0, nv - 1, args.sources + 2)[1:-1].round()]
        print(f"mesh {mid}: {nv} vertices, {len(f)} faces, sources {sources}", file=sys.stderr)

        t = time.perf_counter()
        f32 = f.astype(np.int32)
        exact = [
            gdist.compute_gdist(v, f32, np.array([s], dtype=np.int32)) for s in sources
        ]
        exact = [np.asarray(e, dtype=np.float64) for e in exact]
        t_exact = (time.perf_counter() - t) / len(sources)
        print(f"  exact (tvb-gdist): {t_exact:.3f} s per source", file=sys.stderr)

        row = {"mesh": mid, "vertices": nv, "faces": len(f), "exact_s": t_exact, "methods": {}}

        # This crate.
        prefix = os.path.join(args.out, f"{mid}")
        out = subprocess.run(
            [args.example, path, ",".join(map(str, sources)), prefix, str(args.repeats)],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        ours = json.loads(out.strip().splitlines()[-1])
        for name, key in [("geodesic FMM", "fmm"), ("geodesic FMM planar", "fmm_planar"), ("geodesic Dijkstra", "dijkstra")]:
            fields = np.fromfile(f"{prefix}.{key}.f64", dtype="<f8").reshape(len(sources), nv)
            row["methods"][name] = {
                "time_s": ours[f"{key}_s"],
                "setup_s": ours["setup_s"] if key.startswith("fmm") else 0.0,
                "error": mean_error(fields, exact),
            }
        print(f"  geodesic: {ours}", file=sys.stderr)

        # geometry-central fast marching.
        t = time.perf_counter()
        gc_fmm = pp3d.MeshFastMarchingDistanceSolver(v, f)
        setup = time.perf_counter() - t
        secs, fields = best_time(lambda s: gc_fmm.compute_distance([[(s, [])]]), sources, args.repeats)
        row["methods"]["geometry-central FMM"] = {"time_s": secs, "setup_s": setup, "error": mean_error(fields, exact)}

        # geometry-central heat method (factorisation in the set-up).
        t = time.perf_counter()
        heat = pp3d.MeshHeatMethodDistanceSolver(v, f)
        heat.compute_distance(sources[0])  # the factorisations are lazy
        setup = time.perf_counter() - t
        secs, fields = best_time(heat.compute_distance, sources, args.repeats)
        row["methods"]["heat method"] = {"time_s": secs, "setup_s": setup, "error": mean_error(fields, exact)}

        # meshlib.
        t = time.perf_counter()
        mesh = mn.meshFromFacesVerts(f32, v.astype(np.float32))
        setup = time.perf_counter() - t
        assert mesh.topology.numValidVerts() == nv

        def ml(s):
            bits = mm.VertBitSet(nv)
            bits.set(mm.VertId(s), True)
            return mm.computeSurfaceDistances(mesh, bits)

        secs, fields = best_time(ml, sources, args.repeats)
        # Converted after timing (the Python-side copy is not meshlib's cost).
        fields = [np.array(list(d.vec), dtype=np.float64) for d in fields]
        row["methods"]["meshlib"] = {"time_s": secs, "setup_s": setup, "error": mean_error(fields, exact)}

        for name, m in row["methods"].items():
            print(f"  {name:22s} {1e3 * m['time_s']:9.3f} ms/source  error {100 * m['error']:.3f} %", file=sys.stderr)
        rows.append(row)

    with open(os.path.join(args.out, "results.json"), "w") as fh:
        json.dump(rows, fh, indent=2, sort_keys=True)
    if not rows:
        print("no meshes found", file=sys.stderr)
        return 1
    names = list(rows[0]["methods"].keys())
    print("| mesh | faces | " + " | ".join(f"{n} ms / err %" for n in names) + " |")
    print("|---|---|" + "---|" * len(names))
    for r in rows:
        cells = [f"{1e3 * r['methods'][n]['time_s']:.3f} / {100 * r['methods'][n]['error']:.2f}" for n in names]
        print(f"| {r['mesh']} | {r['faces']} | " + " | ".join(cells) + " |")
    print()
    print("set-up (s, once per mesh): " + "; ".join(
        f"{r['mesh']}: " + ", ".join(f"{n} {r['methods'][n]['setup_s']:.3f}" for n in names) for r in rows))
    fmm = [r["methods"]["geodesic FMM"] for r in rows]
    for r in rows:
        m = r["methods"]
        peer = min(m["geometry-central FMM"]["time_s"], m["meshlib"]["time_s"])
        best_err = min(m[n]["error"] for n in ["geometry-central FMM", "meshlib", "heat method"])
        print(f"mesh {r['mesh']}: speed-up over the fastest FMM peer {peer / m['geodesic FMM']['time_s']:.2f}x, "
              f"error {100 * m['geodesic FMM']['error']:.3f} % vs best peer {100 * best_err:.3f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
