#!/usr/bin/env python3
"""The best a planar cut can do on each fixture: an upper bound for the marching-plane method.

For every part of a fixture's ground truth, this tries planes at every tilt (two angles up to
45 degrees, in 5 degree steps) from the part's axis and every offset along it, and keeps the
plane that mislabels the fewest faces of that part and the body near it (the part is the faces
past the plane, within two part radii of its axis). The planes are chosen with the ground
truth, so no method that cuts each part with one plane can score better. It prints, per
fixture, the Rand Index error of these cuts (from `meshseg eval`) and of the perpendicular
cuts only (no tilt).

The part's axis runs from the centroid of its boundary faces (next to another label) to the
centroid of the part; its radius is the mean distance of the boundary faces from that axis.

Usage (from the workspace root, after `cargo build --release -p meshseg`; needs numpy):

    python3 xtask/scripts/fixture_oracle.py [FIXTURE ...]
"""

import collections
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MESHSEG = os.path.join(ROOT, "target", "release", "meshseg")
DEFAULT = [s + v for s in ("starfish", "stick", "mug", "plier")
           for v in ("", "-pose", "-noise", "-coarse", "-fine")]


def load_off(path):
    words = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line:
            words.extend(line.split())
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    at = 4
    v = np.array(words[at:at + 3 * nv], float).reshape(nv, 3)
    at += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[at])
        faces.append([int(x) for x in words[at + 1:at + 1 + n]])
        at += 1 + n
    return v, np.array(faces)


def neighbours(faces):
    by_edge = collections.defaultdict(list)
    for i, f in enumerate(faces):
        for a, b in zip(f, np.roll(f, -1)):
            by_edge[(min(a, b), max(a, b))].append(i)
    nb = [[] for _ in faces]
    for fs in by_edge.values():
        if len(fs) == 2:
            nb[fs[0]].append(fs[1])
            nb[fs[1]].append(fs[0])
    return nb


def directions(u, max_deg=45, step=5):
    """Unit vectors tilted from u by two angles in [-max_deg, max_deg]."""
    a = np.cross(u, [1.0, 0, 0])
    if np.linalg.norm(a) < 0.1:
        a = np.cross(u, [0, 1.0, 0])
    a /= np.linalg.norm(a)
    b = np.cross(u, a)
    out = []
    for t1 in np.radians(np.arange(-max_deg, max_deg + 1, step)):
        for t2 in np.radians(np.arange(-max_deg, max_deg + 1, step)):
            d = u + np.tan(t1) * a + np.tan(t2) * b
            out.append(d / np.linalg.norm(d))
    return out


def planar_cuts(centroids, truth, nb, tilt):
    pred = np.zeros(len(truth), int)
    for lab in sorted(set(truth) - {0}):
        part = truth == lab
        edge = np.array([part[f] and any(truth[g] != lab for g in nb[f]) for f in range(len(truth))])
        c = centroids[edge].mean(0)
        u = centroids[part].mean(0) - c
        u /= np.linalg.norm(u)
        x = centroids - c
        along = x @ u
        radius = np.linalg.norm(x[edge] - np.outer(along[edge], u), axis=1).mean()
        near = (np.linalg.norm(x - np.outer(along, u), axis=1) < 2 * radius) & (
            (truth == 0) | part) & (along > -2 * radius)
        best = None
        for d in (directions(u) if tilt else [u]):
            s = x[near] @ d
            order = np.argsort(s)
            is_part = part[near][order]
            # Cut after position i: faces order[i:] are the part.
            wrong = np.cumsum(is_part)  # part faces left on the body side
            body_after = (~is_part)[::-1].cumsum()[::-1]  # body faces past the cut
            errs = np.concatenate([[0], wrong]) + np.concatenate([body_after, [0]])
            i = int(errs.argmin())
            if best is None or errs[i] < best[0]:
                best = (errs[i], np.nonzero(near)[0][order[i:]])
        pred[best[1]] = lab
    return pred


def rand_error(mesh, seg, truth_path):
    with tempfile.NamedTemporaryFile("w", suffix=".seg", delete=False) as fh:
        fh.write("\n".join(map(str, seg)) + "\n")
    try:
        out = subprocess.run([MESHSEG, "eval", mesh, fh.name, truth_path, "--json"],
                             check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(fh.name)
    return json.loads(out)["mean"]["ri"]


def main():
    names = sys.argv[1:] or DEFAULT
    print(f"{'fixture':<18} {'perpendicular':>13} {'tilted':>8}")
    for name in names:
        mesh = os.path.join(ROOT, "fixtures", name + ".off")
        truth_path = os.path.join(ROOT, "fixtures", name + ".seg")
        v, faces = load_off(mesh)
        centroids = v[faces].mean(1)
        truth = np.array(open(truth_path).read().split(), int)
        nb = neighbours(faces)
        flat = rand_error(mesh, planar_cuts(centroids, truth, nb, False), truth_path)
        tilted = rand_error(mesh, planar_cuts(centroids, truth, nb, True), truth_path)
        print(f"{name:<18} {flat:>13.3f} {tilted:>8.3f}", flush=True)


if __name__ == "__main__":
    main()
