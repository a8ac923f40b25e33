//! Every call the Python module makes into the meshseg libraries, in one place.
//!
//! Each function does what the corresponding `meshseg` subcommand does (the same reader, the
//! same topology options, the same parameters, the same writers), so that the Python results
//! are the command line's bit for bit:
//!
//! | function | as |
//! |---|---|
//! | [`params`] | `--preset` and `--without` (`meshseg segment`, `meshseg batch`: [`Preset::params_without`]) |
//! | [`read`] | every subcommand's mesh reader |
//! | [`segment`] | `meshseg segment` / `meshseg batch` |
//! | [`write_labelled`], [`write_seg`] | `--ply`, `--glb` and `-o OUT.seg` / `<stem>.seg` |
//! | [`features`] | `meshseg features --json` |
//! | [`distance`] | `meshseg distance` |
//! | [`evaluate`] | `meshseg eval --json` |
//! | [`batch`], [`batch_jobs`], [`mesh_extensions`] | `meshseg batch` (its loop is [`meshseg::batch`]) |
//!
//! The rest of the crate converts Python values and maps errors; it does not name the
//! `meshseg` facade.

use std::path::Path;

pub use meshseg::Params;
pub use meshseg::batch::{BatchOptions, Done, Outcome, Progress};
use meshseg::{Extension, Preset};
use meshseg_mesh_core::{MeshError, Topology, TopologyOptions, TriMesh, VertexId};

/// The parameters of `--preset PRESET --without A,B` ([`Preset::params_without`]), or its
/// message for a bad one.
pub fn params(preset: &str, without: &[String]) -> Result<Params, String> {
    preset_without(preset, without).map(|(p, w)| p.params_without(&w).map_err(|e| e.to_string()))?
}

/// The preset and the extensions of `--preset PRESET --without A,B`, parsed as the command
/// line parses them.
fn preset_without(preset: &str, without: &[String]) -> Result<(Preset, Vec<Extension>), String> {
    let preset: Preset = preset
        .parse()
        .map_err(|e: meshseg::PresetError| e.to_string())?;
    let without = without
        .iter()
        .map(|name| name.parse::<Extension>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    Ok((preset, without))
}

/// The names of the extensions `without` accepts.
pub fn extension_names() -> Vec<&'static str> {
    Extension::ALL.iter().map(|e| e.name()).collect()
}

/// Reads a mesh as the CLI does (format from the extension).
pub fn read(path: &Path) -> Result<TriMesh, MeshError> {
    meshseg_mesh_core::read_mesh(path)
}

/// Segments a mesh as `meshseg segment` does: one label per face. With `threads`, the work
/// runs on a pool of that many threads (the labels do not depend on it); otherwise on the
/// global pool (one thread per core).
pub fn segment(
    mesh: &TriMesh,
    params: &Params,
    threads: Option<usize>,
) -> Result<Vec<u32>, String> {
    segment_parts(mesh, params, threads, None).map(|(labels, _)| labels)
}

/// [`segment`], with `parts: Some(n)` the labelling with `n` segments cut from the part tree
/// (as `meshseg segment --parts n`). Also returns, when `n` is outside the counts the tree
/// holds, the warning the command line prints.
pub fn segment_parts(
    mesh: &TriMesh,
    params: &Params,
    threads: Option<usize>,
    parts: Option<usize>,
) -> Result<(Vec<u32>, Option<String>), String> {
    let run = || {
        meshseg::segment(mesh, params).map(|s| match parts {
            None => (s.labels, None),
            Some(n) => (s.labels_with_parts(n), parts_warning(&s, n)),
        })
    };
    on_threads(threads, run)?.map_err(|e| e.to_string())
}

/// The warning for a request of `n` segments where `seg`'s part tree holds another count (as
/// the command line's), `None` where it holds `n`.
pub fn parts_warning(seg: &meshseg::Segmentation, n: usize) -> Option<String> {
    let tree = seg.tree();
    let got = tree.nearest_parts(n);
    (got != n).then(|| {
        format!(
            "parts={n}: the part tree holds {} to {} segments; returning {got}",
            tree.min_parts(),
            tree.max_parts()
        )
    })
}

/// Runs `f` on a pool of `threads` threads, or on the global pool (one thread per core).
fn on_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T, String> {
    match threads {
        None => Ok(f()),
        Some(n) => Ok(rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| format!("starting {n} worker threads: {e}"))?
            .install(f)),
    }
}

/// Writes the mesh coloured by `labels` (format by extension: `.ply` per-face colours, `.glb`
/// one node per segment, ...), as `meshseg segment --ply/--glb`.
pub fn write_labelled(path: &Path, mesh: &TriMesh, labels: &[u32]) -> Result<(), MeshError> {
    meshseg_mesh_core::io::write_mesh_with_labels(path, mesh, Some(labels))
}

/// Writes a `.seg` file (one label per line), as `meshseg segment -o`.
pub fn write_seg(path: &Path, labels: &[u32]) -> Result<(), MeshError> {
    meshseg_mesh_core::write_seg(path, labels)
}

/// Reads a `.seg` file, checked against `num_faces` when given.
pub fn read_seg(path: &Path, num_faces: Option<usize>) -> Result<Vec<u32>, MeshError> {
    meshseg_mesh_core::read_seg(path, num_faces)
}

/// One feature point: vertex, position, score.
pub type FeaturePoint = (u32, [f64; 3], f64);

/// The feature points of `meshseg features --json --preset PRESET`.
pub fn features(mesh: &TriMesh, preset: &str) -> Result<Vec<FeaturePoint>, String> {
    let options = preset_without(preset, &[])?.0.params().features;
    // The topology `segment` uses: non-manifold edges and duplicate faces are accepted.
    let topo = meshseg::segment::topology(mesh).map_err(|e| e.to_string())?;
    let found =
        meshseg_mds_features::feature_points(mesh, &topo, &options).map_err(|e| e.to_string())?;
    Ok(found
        .points
        .iter()
        .map(|p| (p.vertex.0, p.position.to_array(), p.score))
        .collect())
}

/// The topology of `meshseg distance` and `meshseg eval` (non-manifold edges accepted).
fn lenient_topology(mesh: &TriMesh) -> Result<Topology, String> {
    Topology::with_options(mesh, TopologyOptions::LENIENT).map_err(|e| e.to_string())
}

/// The distance of every vertex to the nearest source, as `meshseg distance --method METHOD`
/// (`fmm` or `dijkstra`); `INFINITY` where unreachable.
pub fn distance(mesh: &TriMesh, sources: &[u32], method: &str) -> Result<Vec<f64>, String> {
    if method != "fmm" && method != "dijkstra" {
        return Err(format!(
            "unknown method {method:?} (expected fmm or dijkstra)"
        ));
    }
    let n = mesh.num_vertices();
    for &v in sources {
        if v as usize >= n {
            return Err(format!(
                "source vertex {v} is out of range: the mesh has {n} vertices (ids 0..{n})"
            ));
        }
    }
    let topo = lenient_topology(mesh)?;
    let sources: Vec<VertexId> = sources.iter().map(|&v| VertexId(v)).collect();
    Ok(if method == "fmm" {
        let s: Vec<meshseg_geodesic::Source> = sources
            .iter()
            .map(|&v| meshseg_geodesic::Source::Vertex(v))
            .collect();
        meshseg_geodesic::fmm_with(mesh, &topo, &s, &meshseg_geodesic::FmmOptions::DEFAULT)
    } else {
        meshseg_geodesic::dijkstra(mesh, &topo, &sources)
    })
}

/// One metric's value per key of `meshseg eval --json` (`None` where undefined).
pub type Scores = Vec<(&'static str, Option<f64>)>;

/// The scores of `meshseg eval --json`: per reference, and their mean.
pub struct Evaluation {
    /// One entry per reference, in order.
    pub per_reference: Vec<Scores>,
    /// The mean over the references.
    pub mean: Scores,
    /// Segments of the evaluated segmentation (after normalisation unless raw).
    pub segments: usize,
}

/// Scores `labels` against `references` as `meshseg eval` does (with `raw`, as `--raw`:
/// without the benchmark's normalisation).
pub fn evaluate(
    mesh: &TriMesh,
    labels: &[u32],
    references: &[Vec<u32>],
    raw: bool,
) -> Result<Evaluation, String> {
    use meshseg_benchmark_eval::{Scores as S, evaluate_labels};
    let topo = lenient_topology(mesh)?;
    let result =
        evaluate_labels(mesh, &topo, labels, references, raw).map_err(|e| e.to_string())?;
    let scores = |x: &S| x.iter().map(|(m, v)| (m.key(), v)).collect::<Scores>();
    Ok(Evaluation {
        per_reference: result.per_reference.iter().map(scores).collect(),
        mean: scores(&result.mean),
        segments: result.segments[0],
    })
}

/// A mesh with the topology `segment` builds for it, kept for repeated calls (Python's
/// `meshseg.Mesh`), and the feature points of its last segmentation.
///
/// What a second segmentation of the same mesh reuses: the topology (and the check that the
/// mesh is one manifold sheet set, [`meshseg_mesh_core::sheets::split_with_topology`]), and, when
/// the feature options are the same as the last call's, its feature points (the feature
/// stage, §3.1: [`meshseg::segment_with_global`]). The labels are [`segment`]'s bit for bit:
/// the pipeline run from given feature points is the one run after computing them. Not
/// reused (each call computes them): the feature points of a mesh segmented as its sheets
/// (non-manifold edges, duplicate faces) or simplified to a proxy (a large mesh, where the
/// proxy also chose the marching targets), and the fast-marching solver of the marches.
pub struct Prepared {
    /// The mesh.
    pub mesh: TriMesh,
    /// Its topology ([`meshseg::segment::topology`]).
    pub topo: Topology,
    /// Whether the pipeline splits it into sheets.
    sheets: bool,
    /// The feature points of the last segmentation whose global stages may be reused, with
    /// the feature options that found them.
    features: std::sync::Mutex<
        Option<(
            meshseg_mds_features::FeatureOptions,
            Vec<meshseg::segment::Feature>,
        )>,
    >,
}

/// Builds the topology of `mesh` once.
pub fn prepare(mesh: TriMesh) -> Result<Prepared, String> {
    let topo = meshseg::segment::topology(&mesh).map_err(|e| e.to_string())?;
    let sheets = meshseg_mesh_core::sheets::split_with_topology(&mesh, &topo).is_some();
    Ok(Prepared {
        mesh,
        topo,
        sheets,
        features: std::sync::Mutex::new(None),
    })
}

/// The whole segmentation of a prepared mesh (labels, feature points, parts, tree), on
/// `threads` threads when given; the labels are [`segment`]'s. Reuses the feature points of
/// the mesh's last segmentation where [`Prepared`] says.
pub fn segmentation(
    mesh: &Prepared,
    params: &Params,
    threads: Option<usize>,
) -> Result<meshseg::Segmentation, String> {
    let reusable = !mesh.sheets && meshseg::proxy::applicable(&mesh.mesh, params).is_none();
    let kept = || {
        let kept = mesh.features.lock().unwrap_or_else(|e| e.into_inner());
        kept.as_ref()
            .filter(|(options, _)| *options == params.features)
            .map(|(_, features)| features.clone())
    };
    let given = if reusable { kept() } else { None };
    let seg = on_threads(threads, || match &given {
        Some(features) => meshseg::segment_with_features(&mesh.mesh, &mesh.topo, features, params),
        None => meshseg::segment_with_topology(&mesh.mesh, &mesh.topo, params),
    })?
    .map_err(|e| e.to_string())?;
    if reusable && given.is_none() {
        // Without a proxy or sheets the global stages are the feature points alone.
        *mesh.features.lock().unwrap_or_else(|e| e.into_inner()) =
            Some((params.features, seg.features.clone()));
    }
    Ok(seg)
}

/// The cut contours of a segmentation (the boundary sections of every march and handle that
/// found one), as in the explain report of `meshseg segment --explain`.
pub fn cuts(seg: &meshseg::Segmentation, params: &Params) -> Vec<Vec<[f64; 3]>> {
    let step = params.ring.march.step(seg.area);
    let threshold = params.ring.march.boundary.threshold;
    let ex = meshseg::explain::Explain::new(seg, "", "", threshold, step);
    ex.paths
        .iter()
        .map(|p| p.contour.clone())
        .chain(ex.handles.iter().flat_map(|h| h.contours.clone()))
        .filter(|c| !c.is_empty())
        .collect()
}

/// The mesh extensions a folder is searched for ([`meshseg::batch::mesh_extensions`]).
pub fn mesh_extensions() -> Vec<&'static str> {
    meshseg::batch::mesh_extensions()
}

/// Why a batch cannot start: a bad input or output (`ValueError`) or a file system error
/// (`OSError`), with the library's message.
pub enum BatchRefused {
    /// Clashing names, an empty folder, an output over an input.
    Input(String),
    /// A folder that cannot be listed or created, threads that cannot start.
    System(String),
}

fn refused(e: meshseg::batch::BatchError) -> BatchRefused {
    use meshseg::batch::BatchError as E;
    let msg = meshseg::batch::message(&e);
    match e {
        E::ReadFolder { .. } | E::CreateFolder { .. } | E::Threads(_) => BatchRefused::System(msg),
        _ => BatchRefused::Input(msg),
    }
}

/// The jobs of `meshseg batch INPUTS --out-dir OUT_DIR` with outputs `extras` (`"ply"`,
/// `"glb"`) beside the labels: each mesh and its `.seg`, in order, checked as the command
/// line checks them (nothing is written).
pub fn batch_jobs(
    inputs: &[std::path::PathBuf],
    out_dir: &Path,
    extras: &[&str],
) -> Result<Vec<meshseg::batch::Job>, BatchRefused> {
    let files = meshseg::batch::mesh_files(inputs).map_err(refused)?;
    let jobs = meshseg::batch::jobs(&files, out_dir).map_err(refused)?;
    meshseg::batch::check_outputs(&jobs, extras).map_err(refused)?;
    Ok(jobs)
}

/// What kind of error a failed mesh of a batch met, for the exception Python's record holds
/// (the exceptions `read_mesh` and `segment_file` raise for the same mesh).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The file does not exist (`FileNotFoundError`).
    NotFound,
    /// The file may not be read (`PermissionError`).
    Permission,
    /// The path is a folder (`IsADirectoryError`).
    IsADirectory,
    /// Another error reading or writing a file, a file that is not a valid mesh (`OSError`).
    File,
    /// The mesh was read but cannot be segmented (`ValueError`).
    Segment,
}

impl Failure {
    /// The kind of a file error.
    fn of_mesh_error(e: &MeshError) -> Self {
        match e.kind() {
            MeshError::Io { error, .. } => match error.kind() {
                std::io::ErrorKind::NotFound => Failure::NotFound,
                std::io::ErrorKind::PermissionDenied => Failure::Permission,
                std::io::ErrorKind::IsADirectory => Failure::IsADirectory,
                _ => Failure::File,
            },
            _ => Failure::File,
        }
    }
}

/// One mesh of a batch: its outcome, and for a failed one the kind of its error.
pub struct Record {
    /// As `meshseg batch` reports it.
    pub outcome: Outcome,
    /// `Some` exactly when the outcome is an error.
    pub failure: Option<Failure>,
}

/// `meshseg batch INPUTS --out-dir OUT_DIR [--ply] [--glb] [--skip-existing] [-j THREADS]`:
/// the same files, bit for bit, and one record per mesh in input order; `progress` is called
/// as each mesh finishes (from the worker threads) with its outcome and failure kind. An
/// output folder this call created is removed again when no mesh wrote into it (every mesh
/// failed), so that a failed batch leaves nothing behind.
pub fn batch(
    inputs: &[std::path::PathBuf],
    out_dir: &Path,
    params: &Params,
    extras: &[&str],
    options: &meshseg::batch::BatchOptions,
    progress: impl Fn(&meshseg::batch::Progress<'_>, Option<Failure>) + Sync,
) -> Result<Vec<Record>, BatchRefused> {
    use meshseg::batch::{self, Done, FileError};
    use std::collections::HashMap;
    use std::sync::Mutex;
    let jobs = batch_jobs(inputs, out_dir, extras)?;
    let created = !out_dir.exists();
    batch::create_out_dir(out_dir).map_err(refused)?;
    // The failure kind of each failed mesh, by path (the paths of a batch differ: their stems
    // do).
    let failures: Mutex<HashMap<std::path::PathBuf, Failure>> = Mutex::new(HashMap::new());
    let fail = |job: &batch::Job, kind: Failure, msg: String| {
        failures
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(job.mesh.clone(), kind);
        msg
    };
    let work = |job: &batch::Job| -> Result<Done, String> {
        let s = batch::read_and_segment(job, params, false).map_err(|e| {
            let kind = match &e {
                FileError::Read(m) => Failure::of_mesh_error(m),
                _ => Failure::Segment,
            };
            fail(job, kind, batch::message(&e))
        })?;
        let labels = &s.segmentation.labels;
        let written = |e: MeshError| {
            let kind = Failure::of_mesh_error(&e);
            fail(job, kind, batch::message(&e))
        };
        for ext in extras {
            meshseg_mesh_core::io::write_mesh_with_labels(job.output(ext), &s.mesh, Some(labels))
                .map_err(written)?;
        }
        // The labels last, as the command line: a `.seg` present means all the files are.
        meshseg_mesh_core::write_seg(&job.seg, labels).map_err(written)?;
        Ok(Done::Segmented {
            faces: s.mesh.num_faces(),
            labels: s.segmentation.num_labels,
            seconds: s.seconds,
        })
    };
    let failure_of = |o: &Outcome| {
        o.result.as_ref().err().map(|_| {
            failures
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .get(&o.mesh)
                .copied()
                .unwrap_or(Failure::File)
        })
    };
    let outcomes =
        batch::run(jobs, options, work, |p| progress(p, failure_of(p.outcome))).map_err(refused)?;
    if created && std::fs::read_dir(out_dir).is_ok_and(|mut d| d.next().is_none()) {
        // Best effort: a folder that cannot be removed stays, empty; the records say why.
        let _ = std::fs::remove_dir(out_dir);
    }
    Ok(outcomes
        .into_iter()
        .map(|outcome| Record {
            failure: failure_of(&outcome),
            outcome,
        })
        .collect())
}
