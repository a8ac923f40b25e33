"""meshseg.batch against `meshseg batch`: the same files, the same records, resuming."""

import threading

import pytest

import meshseg
from conftest import MESHES, assert_same_outcomes, files_of


def test_same_files_and_errors_as_the_command_line(dataset, batch, tmp_path):
    batch_out, _ = batch
    paths = sorted(str(p) for p in dataset.iterdir())
    out = tmp_path / "py"
    seen = []
    lock = threading.Lock()

    def progress(record, finished, total):
        with lock:
            seen.append((record["path"], finished, total))

    records = meshseg.batch(
        paths, out, outputs=("seg", "ply", "glb"), threads=2, progress=progress
    )
    assert files_of(out) == files_of(batch_out)
    assert len(files_of(out)) == 3 * len(MESHES)
    assert sorted(p for p, _, _ in seen) == paths
    assert sorted(n for _, n, _ in seen) == list(range(1, len(paths) + 1))
    assert {t for _, _, t in seen} == {len(paths)}
    assert_same_outcomes(records, batch, dataset)


def test_a_folder_skip_existing_and_bad_arguments(dataset, tmp_path):
    out = tmp_path / "out"
    first = meshseg.batch([dataset], out, skip_existing=True, threads=2)
    assert len(first) == len(MESHES) + 1
    assert all(r["path"].endswith(tuple("." + e for e in meshseg.MESH_EXTENSIONS)) for r in first)
    again = meshseg.batch([dataset], out, skip_existing=True)
    # Only the broken mesh, which wrote nothing, is tried again.
    assert [r["path"].rsplit("/", 1)[1] for r in again if not r["skipped"]] == ["broken.off"]
    with pytest.raises(ValueError, match="would both write mug.seg"):
        meshseg.batch([dataset / "mug.off", dataset / "mug.off"], out)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="holds no mesh file"):
        meshseg.batch([tmp_path / "empty"], out)
    with pytest.raises(ValueError, match="outputs must hold 'seg'"):
        meshseg.batch([dataset], out, outputs=("ply",))
    with pytest.raises(ValueError, match="unknown extension `nope`"):
        meshseg.batch([dataset], out, without="nope")


def test_an_exception_in_the_progress_callback_is_raised(dataset, tmp_path):
    def progress(record, finished, total):
        raise RuntimeError("stop")

    with pytest.raises(RuntimeError, match="stop"):
        meshseg.batch([dataset / "mug.off"], tmp_path, progress=progress)
