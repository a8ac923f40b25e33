"""Shared fixtures: the repository's meshes and the `meshseg` command line's results on them.

The command line is found as $MESHSEG_BIN, else target/release/meshseg, else
target/debug/meshseg (build it with `cargo build --release --bin meshseg`).
"""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
FIXTURES = REPO / "fixtures"
MALFORMED = FIXTURES / "malformed"
MESHES = sorted(FIXTURES.glob("*.off"))


def meshseg_bin() -> str:
    env = os.environ.get("MESHSEG_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = REPO / "target" / profile / "meshseg"
        if p.is_file():
            return str(p)
    pytest.fail("no meshseg binary: set MESHSEG_BIN or run `cargo build --release --bin meshseg`")


def run_cli(*args, check=True):
    """Runs the command line; returns the completed process (text output)."""
    p = subprocess.run([meshseg_bin(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"meshseg {' '.join(map(str, args))} failed:\n{p.stderr}")
    return p


@pytest.fixture(scope="session")
def dataset(tmp_path_factory):
    """The fixtures' meshes and a deliberately broken one, in one folder (as given to both
    `meshseg batch` and `segment_dataset`)."""
    d = tmp_path_factory.mktemp("dataset")
    for m in MESHES:
        shutil.copy(m, d / m.name)
    shutil.copy(MALFORMED / "garbage.off", d / "broken.off")
    return d


@pytest.fixture(scope="session")
def batch(dataset, tmp_path_factory):
    """`meshseg batch -j 2 --ply --glb --json` over the dataset: (out_dir, records by path)."""
    out = tmp_path_factory.mktemp("batch")
    paths = sorted(str(p) for p in dataset.iterdir())
    p = run_cli("batch", *paths, "--out-dir", out, "-j", "2", "--ply", "--glb", "--json",
                check=False)
    assert p.returncode == 1, p.stderr  # the broken mesh fails, the others go on
    records = {r["mesh"]: r for r in json.loads(p.stdout)}
    assert len(records) == len(paths)
    return out, records


def files_of(d):
    """The files of folder `d` by name, with their bytes (hidden files left out)."""
    return {p.name: p.read_bytes() for p in sorted(d.iterdir()) if not p.name.startswith(".")}


def assert_same_outcomes(records, batch, dataset):
    """`records` (of `meshseg.batch` or `meshseg.ray.segment_dataset` over the dataset) are in
    input order and report what `meshseg batch` reported for every mesh, the broken one's
    error included."""
    _, batch_records = batch
    paths = sorted(str(p) for p in dataset.iterdir())
    assert [r["path"] for r in records] == paths  # input order
    broken = str(dataset / "broken.off")
    for r in records:
        b = batch_records[r["path"]]
        if r["path"] == broken:
            assert r["error"] == b["error"]
            assert r["error"].startswith(broken + ": line 1:")
            assert r["faces"] is None and r["segments"] is None
        else:
            assert r["error"] is None, r["error"]
            assert (r["faces"], r["segments"]) == (b["faces"], b["labels_count"])
            assert r["seconds"] > 0 and not r["skipped"]
