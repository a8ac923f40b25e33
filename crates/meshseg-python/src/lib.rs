//! `meshseg._meshseg`: the compiled part of the Python package `meshseg`.
//!
//! The public functions, with their docs and the handling of mesh objects (`trimesh.Trimesh`),
//! are in `python/meshseg/__init__.py`; this module converts numpy arrays to meshes and label
//! arrays, calls `engine` (the only module that calls into the meshseg libraries) with the
//! GIL released, and maps errors to Python exceptions:
//!
//! - a bad array (shape, dtype, an index out of range, a NaN or infinite coordinate, no faces)
//!   or bad parameters: `ValueError`, with the message of the command line where it has one;
//! - a file that cannot be read or written (missing, not a valid mesh, ...): `OSError`
//!   (`FileNotFoundError`, `PermissionError`, `IsADirectoryError` where the system says so).
//!
//! Arrays may have any strides (C or Fortran order, slices); vertices any real dtype, faces
//! and labels any integer dtype. Nothing the caller passes can panic the module.

use std::path::PathBuf;

use meshseg_mesh_core::{DVec3, MeshError, TriMesh};
use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{
    PyFileNotFoundError, PyIsADirectoryError, PyOSError, PyPermissionError, PyValueError,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

mod engine;

/// A `ValueError` with `msg`.
fn value_error(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

/// A file error as `OSError` (the subclass the system error calls for), with the CLI's
/// message (which names the file).
fn file_error(e: MeshError) -> PyErr {
    let msg = e.to_string();
    match e.kind() {
        MeshError::Io { error, .. } => match error.kind() {
            std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(msg),
            std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(msg),
            std::io::ErrorKind::IsADirectory => PyIsADirectoryError::new_err(msg),
            _ => PyOSError::new_err(msg),
        },
        _ => PyOSError::new_err(msg),
    }
}

/// `obj` as a numpy array (`numpy.asarray` for anything else, such as nested lists).
fn as_array<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyUntypedArray>> {
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Ok(a.clone());
    }
    let np = obj.py().import("numpy")?;
    np.call_method1("asarray", (obj,))
        .map_err(|e| value_error(format!("{what} is not an array: {e}")))?
        .cast_into::<PyUntypedArray>()
        .map_err(|_| value_error(format!("{what} is not an array")))
}

/// The dtype's kind character (`f`, `i`, `u`, `b`, ...) and its name.
fn kind(a: &Bound<'_, PyUntypedArray>) -> PyResult<(u8, String)> {
    let d = a.dtype();
    Ok((d.kind(), d.str()?.to_string()))
}

/// A shape as Python prints it: `(4, 2)`, `(12,)`.
fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Checks an `(n, 3)` shape.
fn check_rows3(a: &Bound<'_, PyUntypedArray>, what: &str, of: &str) -> PyResult<()> {
    if a.ndim() != 2 || a.shape()[1] != 3 {
        let rows = if what == "faces" { "m" } else { "n" };
        return Err(value_error(format!(
            "{what} must be an ({rows}, 3) array of {of}; got shape {}",
            shape_str(a.shape())
        )));
    }
    Ok(())
}

/// `a.astype(dtype, copy=False)`.
fn astype<'py>(a: &Bound<'py, PyUntypedArray>, dtype: &str) -> PyResult<Bound<'py, PyAny>> {
    let kwargs = PyDict::new(a.py());
    kwargs.set_item("copy", false)?;
    a.call_method("astype", (dtype,), Some(&kwargs))
}

/// Vertex positions from an `(n, 3)` array of any real dtype.
fn positions(obj: &Bound<'_, PyAny>) -> PyResult<Vec<DVec3>> {
    let a = as_array(obj, "vertices")?;
    check_rows3(&a, "vertices", "floats")?;
    let (k, name) = kind(&a)?;
    if !matches!(k, b'f' | b'i' | b'u') {
        return Err(value_error(format!(
            "vertices must be an (n, 3) array of floats; got dtype {name}"
        )));
    }
    let a = astype(&a, "float64")?;
    let a = a.cast::<PyArray2<f64>>().map_err(PyErr::from)?.readonly();
    Ok(a.as_array()
        .rows()
        .into_iter()
        .map(|r| DVec3::new(r[0], r[1], r[2]))
        .collect())
}

/// Integer values of an array of any integer dtype (as `i128`, so every `int64` and `uint64`
/// value is exact), in the array's logical (C) order.
fn integers(a: &Bound<'_, PyUntypedArray>, what: &str, shape: &str) -> PyResult<Vec<i128>> {
    let (k, name) = kind(a)?;
    match k {
        b'i' => {
            let a = astype(a, "int64")?;
            let a = a.cast::<numpy::PyArrayDyn<i64>>().map_err(PyErr::from)?;
            Ok(a.readonly().as_array().iter().map(|&x| x as i128).collect())
        }
        b'u' => {
            let a = astype(a, "uint64")?;
            let a = a.cast::<numpy::PyArrayDyn<u64>>().map_err(PyErr::from)?;
            Ok(a.readonly().as_array().iter().map(|&x| x as i128).collect())
        }
        _ => Err(value_error(format!(
            "{what} must be {shape} of integers; got dtype {name}"
        ))),
    }
}

/// A mesh from vertex and face arrays, with the library's checks and messages.
fn mesh_from(vertices: &Bound<'_, PyAny>, faces: &Bound<'_, PyAny>) -> PyResult<TriMesh> {
    let pos = positions(vertices)?;
    let fa = as_array(faces, "faces")?;
    check_rows3(&fa, "faces", "integers")?;
    let flat = integers(&fa, "faces", "an (m, 3) array")?;
    // Indices outside u32 (negative ones, say) cannot reach `TriMesh::new`: the first is
    // kept aside and reported, in the library's words, unless the library finds an earlier
    // problem.
    let n = pos.len();
    let mut first_bad: Option<(usize, i128)> = None;
    let tris: Vec<[u32; 3]> = flat
        .chunks_exact(3)
        .enumerate()
        .map(|(f, c)| {
            let mut t = [0u32; 3];
            for (slot, &i) in t.iter_mut().zip(c) {
                match u32::try_from(i) {
                    Ok(v) => *slot = v,
                    Err(_) => {
                        first_bad.get_or_insert((f, i));
                    }
                }
            }
            t
        })
        .collect();
    let out_of_range = |f: usize, i: i128| {
        value_error(format!(
            "face {f}: vertex index {i} is out of range (the mesh has {n} vertices)"
        ))
    };
    match TriMesh::new(pos, tris) {
        Ok(m) => match first_bad {
            Some((f, i)) => Err(out_of_range(f, i)),
            None => Ok(m),
        },
        Err(MeshError::IndexOutOfRange { face, .. })
            if first_bad.is_some_and(|(f, _)| f <= face.to_usize()) =>
        {
            let (f, i) = first_bad.unwrap_or_default();
            Err(out_of_range(f, i))
        }
        Err(e) => Err(value_error(e.to_string())),
    }
}

/// One label per face from a 1-D integer array (`what` names it in messages).
fn labels_from(obj: &Bound<'_, PyAny>, what: &str, num_faces: usize) -> PyResult<Vec<u32>> {
    let a = as_array(obj, what)?;
    if a.ndim() != 1 {
        return Err(value_error(format!(
            "{what} must be a 1-D array of integers; got shape {}",
            shape_str(a.shape())
        )));
    }
    let values = integers(&a, what, "a 1-D array")?;
    if values.len() != num_faces {
        return Err(value_error(format!(
            "{what} has {} labels but the mesh has {num_faces} faces",
            values.len()
        )));
    }
    values
        .iter()
        .enumerate()
        .map(|(f, &l)| {
            // The range of the outputs' type (`int32`), so that every label read back is
            // the one written.
            i32::try_from(l)
                .ok()
                .and_then(|l| u32::try_from(l).ok())
                .ok_or_else(|| {
                    value_error(format!(
                        "{what}: face {f} has label {l}; labels are 0 to {} (int32, as every \
                         label array meshseg returns)",
                        i32::MAX
                    ))
                })
        })
        .collect()
}

/// Labels as an `int32` array.
fn labels_out(py: Python<'_>, labels: Vec<u32>) -> Bound<'_, PyArray1<i32>> {
    PyArray1::from_vec(py, labels.into_iter().map(|l| l as i32).collect())
}

/// A mesh as numpy arrays: vertices `(n, 3)` float64, faces `(m, 3)` int64.
type MeshArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>);

/// The vertices `(n, 3)` float64 and faces `(m, 3)` int64 of a mesh file.
#[pyfunction]
fn read_mesh<'py>(py: Python<'py>, path: PathBuf) -> PyResult<MeshArrays<'py>> {
    let mesh = py.detach(|| engine::read(&path)).map_err(file_error)?;
    arrays_of(py, &mesh)
}

/// A mesh's arrays.
fn arrays_of<'py>(py: Python<'py>, mesh: &TriMesh) -> PyResult<MeshArrays<'py>> {
    let v: Vec<f64> = mesh.positions().iter().flat_map(|p| p.to_array()).collect();
    let f: Vec<i64> = mesh.faces().iter().flat_map(|t| t.map(i64::from)).collect();
    let v = PyArray1::from_vec(py, v).reshape([mesh.num_vertices(), 3])?;
    let f = PyArray1::from_vec(py, f).reshape([mesh.num_faces(), 3])?;
    Ok((v, f))
}

/// The parameters of a preset with extensions switched off.
fn params_of(preset: &str, without: Vec<String>) -> PyResult<engine::Params> {
    engine::params(preset, &without).map_err(value_error)
}

/// Checks a thread count (taken as a signed integer, so that `-1` is a `ValueError` with this
/// message rather than an `OverflowError`).
fn threads_of(threads: Option<i64>) -> PyResult<Option<usize>> {
    match threads {
        None => Ok(None),
        Some(t) if t >= 1 => usize::try_from(t)
            .map(Some)
            .map_err(|_| value_error(format!("threads={t} is too many"))),
        Some(t) => Err(value_error(format!("threads must be at least 1; got {t}"))),
    }
}

/// Checks a part count.
fn parts_of(parts: Option<usize>) -> PyResult<Option<usize>> {
    match parts {
        Some(0) => Err(value_error("parts must be at least 1 (the body alone)")),
        p => Ok(p),
    }
}

/// Segments a mesh given as arrays; with `parts`, the labelling with that many segments cut
/// from the part tree (a `UserWarning` when the tree holds another count).
#[pyfunction]
#[pyo3(signature = (vertices, faces, preset, without, threads, parts=None))]
fn segment<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    faces: &Bound<'py, PyAny>,
    preset: &str,
    without: Vec<String>,
    threads: Option<i64>,
    parts: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<i32>>> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let parts = parts_of(parts)?;
    let mesh = mesh_from(vertices, faces)?;
    let (labels, warning) = py
        .detach(|| engine::segment_parts(&mesh, &params, threads, parts))
        .map_err(value_error)?;
    warn(py, warning)?;
    Ok(labels_out(py, labels))
}

/// Issues `warning`, if any, as a Python `UserWarning`.
fn warn(py: Python<'_>, warning: Option<String>) -> PyResult<()> {
    if let Some(w) = warning {
        let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
        let message = std::ffi::CString::new(w).unwrap_or_default();
        PyErr::warn(py, &category, &message, 2)?;
    }
    Ok(())
}

/// As [`segment`], also returning the seconds spent in the library's segmentation alone
/// (the benchmark's baseline: the Python overhead is the rest of the call).
#[pyfunction]
#[pyo3(signature = (vertices, faces, preset, without, threads))]
fn _segment_timed<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    faces: &Bound<'py, PyAny>,
    preset: &str,
    without: Vec<String>,
    threads: Option<i64>,
) -> PyResult<(Bound<'py, PyArray1<i32>>, f64)> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let mesh = mesh_from(vertices, faces)?;
    let (labels, seconds) = py.detach(|| {
        let t = std::time::Instant::now();
        let labels = engine::segment(&mesh, &params, threads);
        (labels, t.elapsed().as_secs_f64())
    });
    Ok((labels_out(py, labels.map_err(value_error)?), seconds))
}

/// Reads and segments a mesh file (with `parts`, as [`segment`]).
#[pyfunction]
#[pyo3(signature = (path, preset, without, threads, parts=None))]
fn segment_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    preset: &str,
    without: Vec<String>,
    threads: Option<i64>,
    parts: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<i32>>> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let parts = parts_of(parts)?;
    let (labels, warning) = py.detach(|| -> PyResult<(Vec<u32>, Option<String>)> {
        let mesh = engine::read(&path).map_err(file_error)?;
        engine::segment_parts(&mesh, &params, threads, parts)
            .map_err(|e| value_error(format!("segmenting {}: {e}", path.display())))
    })?;
    warn(py, warning)?;
    Ok(labels_out(py, labels))
}

/// Feature points as dicts.
#[pyfunction]
#[pyo3(signature = (vertices, faces, preset))]
fn features<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    faces: &Bound<'py, PyAny>,
    preset: &str,
) -> PyResult<Bound<'py, PyList>> {
    let mesh = mesh_from(vertices, faces)?;
    let points = py
        .detach(|| engine::features(&mesh, preset))
        .map_err(value_error)?;
    let list = PyList::empty(py);
    for (vertex, position, score) in points {
        let d = PyDict::new(py);
        d.set_item("vertex", vertex)?;
        d.set_item("position", position.to_vec())?;
        d.set_item("score", score)?;
        list.append(d)?;
    }
    Ok(list)
}

/// Geodesic (or edge-graph) distances to the nearest source.
#[pyfunction]
#[pyo3(signature = (vertices, faces, sources, method))]
fn geodesic_distance<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    faces: &Bound<'py, PyAny>,
    sources: &Bound<'py, PyAny>,
    method: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mesh = mesh_from(vertices, faces)?;
    let s = as_array(sources, "sources")?;
    if s.ndim() > 1 {
        return Err(value_error(format!(
            "sources must be a vertex id or a 1-D array of vertex ids; got shape {}",
            shape_str(s.shape())
        )));
    }
    let ids = integers(&s, "sources", "a 1-D array")?;
    if ids.is_empty() {
        return Err(value_error("sources is empty: give at least one vertex id"));
    }
    let n = mesh.num_vertices();
    let ids = ids
        .iter()
        .map(|&v| {
            u32::try_from(v).map_err(|_| {
                value_error(format!(
                    "source vertex {v} is out of range: the mesh has {n} vertices (ids 0..{n})"
                ))
            })
        })
        .collect::<PyResult<Vec<u32>>>()?;
    let d = py
        .detach(|| engine::distance(&mesh, &ids, method))
        .map_err(value_error)?;
    Ok(PyArray1::from_vec(py, d))
}

/// The benchmark's scores of `labels` against reference label arrays.
#[pyfunction]
#[pyo3(signature = (vertices, faces, labels, references, raw))]
fn evaluate<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    faces: &Bound<'py, PyAny>,
    labels: &Bound<'py, PyAny>,
    references: Vec<Bound<'py, PyAny>>,
    raw: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let mesh = mesh_from(vertices, faces)?;
    let nf = mesh.num_faces();
    let labels = labels_from(labels, "labels", nf)?;
    if references.is_empty() {
        return Err(value_error("references is empty: give at least one"));
    }
    let refs = references
        .iter()
        .enumerate()
        .map(|(i, r)| labels_from(r, &format!("references[{i}]"), nf))
        .collect::<PyResult<Vec<_>>>()?;
    let ev = py
        .detach(|| engine::evaluate(&mesh, &labels, &refs, raw))
        .map_err(value_error)?;
    let scores = |s: &engine::Scores| -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in s {
            d.set_item(*k, *v)?;
        }
        Ok(d)
    };
    let out = PyDict::new(py);
    let per = PyList::empty(py);
    for s in &ev.per_reference {
        per.append(scores(s)?)?;
    }
    out.set_item("per_reference", per)?;
    out.set_item("mean", scores(&ev.mean)?)?;
    out.set_item("segments", ev.segments)?;
    Ok(out)
}

/// Writes the mesh coloured by segment (format from the extension).
#[pyfunction]
fn write_segments(
    py: Python<'_>,
    path: PathBuf,
    vertices: &Bound<'_, PyAny>,
    faces: &Bound<'_, PyAny>,
    labels: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let mesh = mesh_from(vertices, faces)?;
    let labels = labels_from(labels, "labels", mesh.num_faces())?;
    py.detach(|| engine::write_labelled(&path, &mesh, &labels))
        .map_err(|e| {
            if matches!(e.kind(), MeshError::UnknownFormat { .. }) {
                value_error(e.to_string())
            } else {
                file_error(e)
            }
        })
}

/// Writes a `.seg` file.
#[pyfunction]
fn write_seg(py: Python<'_>, path: PathBuf, labels: &Bound<'_, PyAny>) -> PyResult<()> {
    let a = as_array(labels, "labels")?;
    let n = if a.ndim() == 1 { a.shape()[0] } else { 0 };
    let labels = labels_from(labels, "labels", n)?;
    py.detach(|| engine::write_seg(&path, &labels))
        .map_err(file_error)
}

/// Reads a `.seg` file.
#[pyfunction]
#[pyo3(signature = (path, num_faces=None))]
fn read_seg(
    py: Python<'_>,
    path: PathBuf,
    num_faces: Option<usize>,
) -> PyResult<Bound<'_, PyArray1<i32>>> {
    let labels = py
        .detach(|| engine::read_seg(&path, num_faces))
        .map_err(file_error)?;
    Ok(labels_out(py, labels))
}

/// The colours of labels `0..n` as the previews, PLY and GLB files draw them: sRGB bytes
/// `(n, 3)` uint8, or with `linear` the linear-light values in `0..=1` `(n, 3)` float64 of
/// the GLB materials (what Blender's and glTF's material colours take).
#[pyfunction]
#[pyo3(signature = (n, linear=false))]
fn label_colors<'py>(py: Python<'py>, n: i64, linear: bool) -> PyResult<Bound<'py, PyAny>> {
    let n = u32::try_from(n)
        .ok()
        .filter(|&n| i32::try_from(n).is_ok())
        .ok_or_else(|| value_error(format!("n must be 0 to {}; got {n}", i32::MAX)))?;
    let rows = n as usize;
    Ok(if linear {
        let flat: Vec<f64> = (0..n)
            .flat_map(|l| meshseg_mesh_core::palette::label_color_linear(l).map(f64::from))
            .collect();
        PyArray1::from_vec(py, flat).reshape([rows, 3])?.into_any()
    } else {
        let flat: Vec<u8> = (0..n)
            .flat_map(meshseg_mesh_core::palette::label_color)
            .collect();
        PyArray1::from_vec(py, flat).reshape([rows, 3])?.into_any()
    })
}

/// Checks a preset and its `without` list (`ValueError` with the CLI's message).
#[pyfunction]
fn check_params(preset: &str, without: Vec<String>) -> PyResult<()> {
    params_of(preset, without).map(|_| ())
}

/// The extension names `without` accepts.
#[pyfunction]
fn extensions() -> Vec<&'static str> {
    engine::extension_names()
}

/// The mesh extensions a folder given to `batch` is searched for.
#[pyfunction]
fn mesh_extensions() -> Vec<&'static str> {
    engine::mesh_extensions()
}

fn batch_error(e: engine::BatchRefused) -> PyErr {
    match e {
        engine::BatchRefused::Input(m) => value_error(m),
        engine::BatchRefused::System(m) => PyOSError::new_err(m),
    }
}

/// The extra outputs (`"ply"`, `"glb"`) of an `outputs` list, which must hold `"seg"`.
fn extras_of(outputs: &[String]) -> PyResult<Vec<&'static str>> {
    let known = ["seg", "ply", "glb"];
    if !outputs.iter().any(|o| o == "seg") || outputs.iter().any(|o| !known.contains(&o.as_str())) {
        return Err(value_error(format!(
            "outputs must hold 'seg' and any of 'ply', 'glb'; got {outputs:?}"
        )));
    }
    Ok(["ply", "glb"]
        .into_iter()
        .filter(|e| outputs.iter().any(|o| o == e))
        .collect())
}

/// Each mesh of `inputs` (folders expanded) and its labels file in `out_dir`, checked as
/// `meshseg batch` checks them; nothing is written.
#[pyfunction]
fn batch_jobs(
    py: Python<'_>,
    inputs: Vec<PathBuf>,
    out_dir: PathBuf,
    outputs: Vec<String>,
) -> PyResult<Vec<(String, String)>> {
    let extras = extras_of(&outputs)?;
    let jobs = py
        .detach(|| engine::batch_jobs(&inputs, &out_dir, &extras))
        .map_err(batch_error)?;
    Ok(jobs
        .into_iter()
        .map(|j| (j.mesh.display().to_string(), j.seg.display().to_string()))
        .collect())
}

/// The exception a failed mesh of `batch` holds in its record: the one `read_mesh` or
/// `segment_file` raises for that mesh.
fn failure_exception<'py>(
    py: Python<'py>,
    failure: engine::Failure,
    msg: &str,
) -> Bound<'py, pyo3::exceptions::PyBaseException> {
    use engine::Failure as F;
    let msg = msg.to_owned();
    let e = match failure {
        F::NotFound => PyFileNotFoundError::new_err(msg),
        F::Permission => PyPermissionError::new_err(msg),
        F::IsADirectory => PyIsADirectoryError::new_err(msg),
        F::File => PyOSError::new_err(msg),
        F::Segment => PyValueError::new_err(msg),
    };
    e.value(py).clone()
}

/// One record of `batch` (see `meshseg.batch`).
fn record<'py>(
    py: Python<'py>,
    o: &engine::Outcome,
    failure: Option<engine::Failure>,
) -> PyResult<Bound<'py, PyDict>> {
    use engine::Done;
    let r = PyDict::new(py);
    r.set_item("path", o.mesh.display().to_string())?;
    r.set_item("seg", o.seg.display().to_string())?;
    let none = py.None();
    let (skipped, faces, segments, seconds, error) = match &o.result {
        Ok(Done::Skipped) => (
            true,
            none.clone_ref(py),
            none.clone_ref(py),
            none.clone_ref(py),
            none,
        ),
        Ok(Done::Segmented {
            faces,
            labels,
            seconds,
        }) => (
            false,
            faces.into_pyobject(py)?.into_any().unbind(),
            labels.into_pyobject(py)?.into_any().unbind(),
            seconds.into_pyobject(py)?.into_any().unbind(),
            none,
        ),
        Err(e) => (
            false,
            none.clone_ref(py),
            none.clone_ref(py),
            none.clone_ref(py),
            e.into_pyobject(py)?.into_any().unbind(),
        ),
    };
    r.set_item("skipped", skipped)?;
    r.set_item("faces", faces)?;
    r.set_item("segments", segments)?;
    r.set_item("seconds", seconds)?;
    r.set_item("error", error)?;
    let exception = match (&o.result, failure) {
        (Err(msg), Some(f)) => failure_exception(py, f, msg).into_any().unbind(),
        (Err(msg), None) => failure_exception(py, engine::Failure::File, msg)
            .into_any()
            .unbind(),
        _ => py.None(),
    };
    r.set_item("exception", exception)?;
    Ok(r)
}

/// Segments the meshes of `inputs` into `out_dir` as `meshseg batch` does; one record per
/// mesh, in input order; `progress(record, finished, total)` after each mesh.
#[pyfunction]
#[pyo3(signature = (inputs, out_dir, preset, without, outputs, skip_existing, threads, progress=None))]
#[allow(clippy::too_many_arguments)]
fn batch<'py>(
    py: Python<'py>,
    inputs: Vec<PathBuf>,
    out_dir: PathBuf,
    preset: &str,
    without: Vec<String>,
    outputs: Vec<String>,
    skip_existing: bool,
    threads: Option<i64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyList>> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let extras = extras_of(&outputs)?;
    let options = engine::BatchOptions::DEFAULT
        .with_skip_existing(skip_existing)
        .with_threads(threads);
    // The first exception the callback raised, raised again at the end.
    let failed: std::sync::Mutex<Option<PyErr>> = std::sync::Mutex::new(None);
    let report = |p: &engine::Progress<'_>, failure: Option<engine::Failure>| {
        let Some(cb) = &progress else { return };
        Python::attach(|py| {
            let mut failed = failed.lock().unwrap_or_else(|e| e.into_inner());
            if failed.is_some() {
                return;
            }
            let res =
                record(py, p.outcome, failure).and_then(|r| cb.call1(py, (r, p.finished, p.total)));
            if let Err(e) = res {
                *failed = Some(e);
            }
        });
    };
    let records = py
        .detach(|| engine::batch(&inputs, &out_dir, &params, &extras, &options, report))
        .map_err(batch_error)?;
    if let Some(e) = failed.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e);
    }
    let list = PyList::empty(py);
    for r in &records {
        list.append(record(py, &r.outcome, r.failure)?)?;
    }
    Ok(list)
}

/// A mesh with its topology, built once for repeated calls (`meshseg.Mesh`).
#[pyclass(frozen, name = "_Mesh", module = "meshseg._meshseg")]
struct PyMesh {
    inner: engine::Prepared,
}

#[pymethods]
impl PyMesh {
    #[new]
    fn new(
        py: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let mesh = mesh_from(vertices, faces)?;
        let inner = py.detach(|| engine::prepare(mesh)).map_err(value_error)?;
        Ok(PyMesh { inner })
    }

    /// The vertices `(n, 3)` float64 and faces `(m, 3)` int64.
    fn arrays<'py>(&self, py: Python<'py>) -> PyResult<MeshArrays<'py>> {
        arrays_of(py, &self.inner.mesh)
    }

    fn num_faces(&self) -> usize {
        self.inner.mesh.num_faces()
    }

    fn num_vertices(&self) -> usize {
        self.inner.mesh.num_vertices()
    }
}

/// A whole segmentation (`meshseg.Segmentation` wraps it).
#[pyclass(frozen, name = "_Segmentation", module = "meshseg._meshseg")]
struct PySegmentation {
    seg: meshseg::Segmentation,
    params: meshseg::Params,
    /// The cut contours, computed when first asked for (the explain report's work, which
    /// most callers never need).
    cuts: std::sync::OnceLock<Vec<Vec<[f64; 3]>>>,
}

#[pymethods]
impl PySegmentation {
    fn labels<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i32>> {
        labels_out(py, self.seg.labels.clone())
    }

    fn labels_with_parts<'py>(
        &self,
        py: Python<'py>,
        n: usize,
    ) -> PyResult<Bound<'py, PyArray1<i32>>> {
        if n == 0 {
            return Err(value_error("parts must be at least 1 (the body alone)"));
        }
        warn(py, engine::parts_warning(&self.seg, n))?;
        Ok(labels_out(py, self.seg.labels_with_parts(n)))
    }

    fn labels_with_salience<'py>(
        &self,
        py: Python<'py>,
        t: f64,
    ) -> PyResult<Bound<'py, PyArray1<i32>>> {
        if t.is_nan() {
            return Err(value_error(
                "the salience threshold must be a number, not NaN",
            ));
        }
        Ok(labels_out(py, self.seg.labels_with_salience(t)))
    }

    fn features<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(
            py,
            self.seg
                .features
                .iter()
                .map(|f| i64::from(f.vertex.0))
                .collect(),
        )
    }

    fn feature_positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.seg.features.len();
        let flat: Vec<f64> = self
            .seg
            .features
            .iter()
            .flat_map(|f| f.position.to_array())
            .collect();
        PyArray1::from_vec(py, flat).reshape([n, 3])
    }

    fn feature_scores<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.seg.features.iter().map(|f| f.score).collect())
    }

    fn cuts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let cuts = py.detach(|| {
            self.cuts
                .get_or_init(|| engine::cuts(&self.seg, &self.params))
        });
        let list = PyList::empty(py);
        for c in cuts {
            let flat: Vec<f64> = c.iter().flatten().copied().collect();
            list.append(PyArray1::from_vec(py, flat).reshape([c.len(), 3])?)?;
        }
        Ok(list)
    }

    /// The part tree's nodes as columns: a dict of arrays and lists (see `meshseg.Tree`).
    fn tree<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let tree = self.seg.tree();
        let nodes = tree.nodes();
        let opt = |o: Option<usize>| o.map_or(-1, |v| v as i64);
        let feature = |n: &meshseg::PartNode| match n.origin {
            Some(meshseg::part_labels::Origin::Proposal { index, .. }) => {
                self.seg.results.get(index).map_or(-1, |r| r.feature as i64)
            }
            _ => -1,
        };
        let d = PyDict::new(py);
        d.set_item(
            "parent",
            PyArray1::from_vec(py, nodes.iter().map(|n| opt(n.parent)).collect()),
        )?;
        d.set_item(
            "kind",
            nodes.iter().map(|n| n.kind.name()).collect::<Vec<_>>(),
        )?;
        d.set_item(
            "score",
            PyArray1::from_vec(py, nodes.iter().map(|n| n.score).collect()),
        )?;
        d.set_item(
            "salience",
            PyArray1::from_vec(py, nodes.iter().map(|n| n.salience).collect()),
        )?;
        d.set_item(
            "faces",
            PyArray1::from_vec(py, nodes.iter().map(|n| n.faces as i64).collect()),
        )?;
        d.set_item(
            "area",
            PyArray1::from_vec(py, nodes.iter().map(|n| n.area).collect()),
        )?;
        d.set_item(
            "level",
            PyArray1::from_vec(py, nodes.iter().map(|n| opt(n.level)).collect()),
        )?;
        d.set_item(
            "reason",
            nodes
                .iter()
                .map(|n| n.reason.map(|r| r.name()))
                .collect::<Vec<_>>(),
        )?;
        d.set_item(
            "label",
            PyArray1::from_vec(
                py,
                nodes
                    .iter()
                    .map(|n| n.auto_label.map_or(-1, i64::from))
                    .collect(),
            ),
        )?;
        d.set_item(
            "feature",
            PyArray1::from_vec(py, nodes.iter().map(feature).collect()),
        )?;
        d.set_item("min_parts", tree.min_parts())?;
        d.set_item("auto_parts", tree.auto_parts())?;
        d.set_item("max_parts", tree.max_parts())?;
        d.set_item("threshold", meshseg::PartTree::THRESHOLD)?;
        Ok(d)
    }

    /// The faces of node `id`'s region at its level (int64).
    fn node_faces<'py>(&self, py: Python<'py>, id: usize) -> PyResult<Bound<'py, PyArray1<i64>>> {
        if id >= self.seg.tree().nodes().len() {
            return Err(value_error(format!(
                "node {id} is out of range ({} nodes)",
                self.seg.tree().nodes().len()
            )));
        }
        Ok(PyArray1::from_vec(
            py,
            self.seg
                .tree()
                .node_faces(id)
                .iter()
                .map(|f| i64::from(f.0))
                .collect(),
        ))
    }
}

/// The whole segmentation of a prepared mesh.
#[pyfunction]
#[pyo3(signature = (mesh, preset, without, threads))]
fn segmentation(
    py: Python<'_>,
    mesh: &Bound<'_, PyMesh>,
    preset: &str,
    without: Vec<String>,
    threads: Option<i64>,
) -> PyResult<PySegmentation> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let mesh = mesh.get();
    let seg = py
        .detach(|| engine::segmentation(&mesh.inner, &params, threads))
        .map_err(value_error)?;
    Ok(PySegmentation {
        seg,
        params,
        cuts: std::sync::OnceLock::new(),
    })
}

/// The labels of a prepared mesh (as [`segment`], with its topology and feature points
/// reused: `engine::Prepared`), without the rest of the segmentation.
#[pyfunction]
#[pyo3(signature = (mesh, preset, without, threads, parts=None))]
fn segment_prepared<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyMesh>,
    preset: &str,
    without: Vec<String>,
    threads: Option<i64>,
    parts: Option<usize>,
) -> PyResult<Bound<'py, PyArray1<i32>>> {
    let params = params_of(preset, without)?;
    let threads = threads_of(threads)?;
    let parts = parts_of(parts)?;
    let mesh = mesh.get();
    let (labels, warning) = py
        .detach(|| {
            engine::segmentation(&mesh.inner, &params, threads).map(|seg| match parts {
                None => (seg.labels, None),
                Some(n) => (seg.labels_with_parts(n), engine::parts_warning(&seg, n)),
            })
        })
        .map_err(value_error)?;
    warn(py, warning)?;
    Ok(labels_out(py, labels))
}

#[pymodule]
fn _meshseg(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMesh>()?;
    m.add_class::<PySegmentation>()?;
    m.add_function(wrap_pyfunction!(segmentation, m)?)?;
    m.add_function(wrap_pyfunction!(segment_prepared, m)?)?;
    m.add_function(wrap_pyfunction!(read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(segment, m)?)?;
    m.add_function(wrap_pyfunction!(segment_file, m)?)?;
    m.add_function(wrap_pyfunction!(_segment_timed, m)?)?;
    m.add_function(wrap_pyfunction!(features, m)?)?;
    m.add_function(wrap_pyfunction!(geodesic_distance, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(write_segments, m)?)?;
    m.add_function(wrap_pyfunction!(write_seg, m)?)?;
    m.add_function(wrap_pyfunction!(read_seg, m)?)?;
    m.add_function(wrap_pyfunction!(extensions, m)?)?;
    m.add_function(wrap_pyfunction!(check_params, m)?)?;
    m.add_function(wrap_pyfunction!(label_colors, m)?)?;
    m.add_function(wrap_pyfunction!(mesh_extensions, m)?)?;
    m.add_function(wrap_pyfunction!(batch_jobs, m)?)?;
    m.add_function(wrap_pyfunction!(batch, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
