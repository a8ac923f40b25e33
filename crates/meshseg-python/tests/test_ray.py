"""meshseg.ray.segment_dataset on a local Ray cluster of 2 CPUs, against `meshseg batch`."""

import shutil

import pytest

ray = pytest.importorskip("ray")

import meshseg.ray  # noqa: E402
from conftest import MESHES, assert_same_outcomes, files_of  # noqa: E402


@pytest.fixture(scope="module", autouse=True)
def local_ray():
    """One local Ray for the whole module (starting one takes seconds)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_same_files_as_batch_and_a_broken_mesh_reported(dataset, batch, tmp_path):
    batch_out, _ = batch
    paths = sorted(str(p) for p in dataset.iterdir())
    out = tmp_path / "ray"
    records = meshseg.ray.segment_dataset(paths, out, outputs=("seg", "ply", "glb"))
    assert files_of(out) == files_of(batch_out)
    assert len(files_of(out)) == 3 * len(MESHES)
    assert_same_outcomes(records, batch, dataset)


def test_a_folder_as_input_and_resume_with_skip_existing(dataset, batch, tmp_path):
    batch_out, _ = batch
    out = tmp_path / "resume"
    out.mkdir()
    # An interrupted run: some labels already there. Their files must be left alone.
    done = [m.stem for m in MESHES[::3]]
    for stem in done:
        (out / f"{stem}.seg").write_text("kept\n")
    records = meshseg.ray.segment_dataset([dataset], out, skip_existing=True, progress=False)
    assert len(records) == len(MESHES) + 1
    by_stem = {r["path"].rsplit("/", 1)[1].rsplit(".", 1)[0]: r for r in records}
    for stem, r in by_stem.items():
        if stem in done:
            assert r["skipped"] and r["error"] is None
            assert (out / f"{stem}.seg").read_text() == "kept\n"
        elif stem == "broken":
            assert r["error"] and not (out / "broken.seg").exists()
        else:
            assert not r["skipped"] and r["error"] is None
            assert (out / f"{stem}.seg").read_bytes() == (batch_out / f"{stem}.seg").read_bytes()
    # A second resume has nothing left but the broken mesh.
    again = meshseg.ray.segment_dataset([dataset], out, skip_existing=True, progress=False)
    assert sum(not r["skipped"] for r in again) == 1


def test_uris_through_pyarrow_fs(dataset, batch, tmp_path):
    pytest.importorskip("pyarrow.fs")
    batch_out, _ = batch
    mug = dataset / "mug.off"
    out = tmp_path / "uri-out"
    out.mkdir()
    records = meshseg.ray.segment_dataset(
        [mug.as_uri()], out.as_uri(), outputs=("seg", "ply"), progress=False
    )
    assert records[0]["error"] is None
    assert files_of(out) == {n: b for n, b in files_of(batch_out).items() if n in ("mug.seg", "mug.ply")}
    missing = (tmp_path / "missing.off").as_uri()
    [r] = meshseg.ray.segment_dataset([missing], out.as_uri(), progress=False)
    assert r["error"] and "missing.off" in r["error"]


def test_bad_arguments_are_refused_before_any_task(dataset, tmp_path):
    out = tmp_path / "never"
    twin = tmp_path / "twin"
    twin.mkdir()
    shutil.copy(dataset / "mug.off", twin / "mug.obj")
    with pytest.raises(ValueError, match="would both write mug.seg"):
        meshseg.ray.segment_dataset([dataset / "mug.off", twin / "mug.obj"], out)
    with pytest.raises(ValueError, match="unknown extension"):
        meshseg.ray.segment_dataset([dataset / "mug.off"], out, without=["nope"])
    with pytest.raises(ValueError, match="outputs must hold 'seg'"):
        meshseg.ray.segment_dataset([dataset / "mug.off"], out, outputs=("png",))
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(ValueError, match="holds no mesh file"):
        meshseg.ray.segment_dataset([empty], out)
    assert not out.exists()
