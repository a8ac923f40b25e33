#!/usr/bin/env python3
"""Where each part's cut lies along the part, in the ground truth and in segmentations.

For every part of a fixture (from `fixtures/manifest.json`), the part's axis runs from the
centroid of the ground truth's body to the part's tip. Among the faces near that axis (within
a quarter of the axis length of it, and past a tenth of its length), this finds the offset
along the axis of the perpendicular plane that best separates the part's faces from the
others, and prints it (as a distance from the body's centroid) with the number of faces that
plane leaves on the wrong side. For a segmentation, the part is the label holding most of
the ground truth part's faces. On straight parts (the starfish's arms) this shows how far a
method's cut lies from the ground truth's, and how planar it is; on bent parts the numbers
mean little.

Usage (from the workspace root; needs numpy):

    python3 xtask/scripts/fixture_cut_offsets.py FIXTURE [SEG ...]

e.g. `meshseg segment fixtures/starfish-coarse.off -o s.seg`, then
`python3 xtask/scripts/fixture_cut_offsets.py starfish-coarse s.seg`.
"""

import json
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fixture_oracle import load_off  # noqa: E402


def read_seg(path, n):
    labels = np.array([int(x) for x in open(path).read().split()])
    if len(labels) != n:
        sys.exit(f"{path}: {len(labels)} labels for {n} faces")
    return labels


def best_offset(inside, rho):
    """The threshold t (faces with rho > t are the part) with the fewest wrong faces."""
    order = np.argsort(rho)
    r, x = rho[order], inside[order].astype(int)
    # wrong(t between r[i-1] and r[i]) = part faces below + other faces from i on
    below_part = np.concatenate([[0], np.cumsum(x)])
    from_other = np.concatenate([np.cumsum((1 - x)[::-1])[::-1], [0]])
    wrong = below_part + from_other
    i = int(np.argmin(wrong))
    t = r[0] if i == 0 else r[-1] if i == len(r) else (r[i - 1] + r[i]) / 2
    return t, int(wrong[i])


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    name = sys.argv[1]
    manifest = json.load(open(os.path.join(ROOT, "fixtures", "manifest.json")))["meshes"]
    entry = next((m for m in manifest if m["mesh"] == name + ".off"), None)
    if entry is None:
        sys.exit(f"no fixture {name} in fixtures/manifest.json")
    v, f = load_off(os.path.join(ROOT, "fixtures", entry["mesh"]))
    centroids = v[f].mean(axis=1)
    truth = read_seg(os.path.join(ROOT, "fixtures", entry["seg"]), len(f))
    segs = [(p, read_seg(p, len(f))) for p in sys.argv[2:]]
    origin = centroids[truth == 0].mean(axis=0)
    print(f"{name}: offset of the best perpendicular cut from the body's centroid "
          "(wrong faces of that cut in brackets)")
    for i, (p, _) in enumerate(segs):
        print(f"  seg {i + 1}: {p}")
    print("part".ljust(8) + "truth".rjust(12) + "".join(f"seg {i + 1}".rjust(12) for i in range(len(segs))))
    for part in entry["parts"]:
        if part["tip"] is None:
            continue
        axis = np.array(part["tip"]) - origin
        length = np.linalg.norm(axis)
        axis /= length
        rel = centroids - origin
        rho = rel @ axis
        perp = np.linalg.norm(rel - np.outer(rho, axis), axis=1)
        near = (rho > 0.1 * length) & (perp < 0.25 * length)
        mine = truth == part["label"]
        cells = []
        t, w = best_offset(mine[near], rho[near])
        cells.append(f"{t:.2f} ({w})")
        for _, s in segs:
            label = np.bincount(s[mine]).argmax()
            t, w = best_offset((s == label)[near], rho[near])
            cells.append(f"{t:.2f} ({w})")
        print(part["name"].ljust(8) + "".join(c.rjust(12) for c in cells))


if __name__ == "__main__":
    main()
