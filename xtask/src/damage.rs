//! `cargo xtask damage`: the damage an editor can leave (issue 26), applied to every fixture
//! and every benchmark mesh, each then segmented; a panic is the failure looked for.
//!
//! ```text
//! cargo xtask damage [--data DIR] [--fraction 0.02] [--seed S] [--fixtures DIR] [-j N]
//!                    [--out FILE.md] [--quiet] [--models 1,2,...] [--no-fixtures]
//!                    [--keep-meshes DIR] [--reps N]
//! ```
//!
//! The damage ([`collapse_edges`]) collapses a `--fraction` of the mesh's edges (default 2 %):
//! for each chosen edge, one end is renamed to the other in every face, so that faces repeat
//! a vertex and edges become non-manifold, as a careless "merge vertices" leaves a mesh. The
//! edges are the distinct vertex pairs of the faces, in ascending order; a SplitMix64
//! stream seeded by `--seed` and the mesh's name ([`mesh_seed`]) picks them (a partial
//! Fisher-Yates shuffle), so a mesh's damage does not depend on the other meshes nor on the
//! thread count. The collapses compose (an end renamed earlier is followed to its present
//! name); the faces keep their count and order, and no vertex is removed.
//!
//! The meshes: every mesh file directly in the fixtures folder (default `fixtures/` of the
//! workspace) and in its `wild/` folder, read as the command line reads them (the default
//! [`meshseg_mesh_core::io::ReadOptions`]; a file the readers refuse is listed as such), and every
//! `off/<id>.off` of the benchmark folder (`--data`, default `../shared/psb` beside the
//! workspace; skipped with a note when there is none). Each damaged mesh is segmented by
//! [`meshseg::segment()`] with the default and the paper presets inside
//! [`std::panic::catch_unwind`]; the outcome per model and preset is [`Outcome`]: a valid
//! labelling (one label per face, each below the label count), a typed error, an invalid
//! labelling, or a panic (with its message and place).
//!
//! **Time.** The default preset's segmentation of the clean mesh and of the damaged one are
//! timed `--reps` times each, interleaved (clean, damaged, clean, ...), each run on a rayon
//! pool of one thread (so that the segmentation's own parallel loops stay on it) and measured
//! by that thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), which the other meshes segmented at
//! the same time move much less than wall time; the table gives each mesh's medians and their
//! ratio (damaged over clean), and a summary line the median and the largest ratio.
//! `--keep-meshes DIR` writes each damaged mesh as OFF, to time or profile it elsewhere.
//!
//! A progress line per mesh goes to
//! stderr (as each finishes: `[k/n] name: default ok, paper error`), the
//! table (and a summary) to stdout and, with `--out`, to a Markdown file. The exit status is
//! non-zero when any mesh panicked or got an invalid labelling.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{Context, Result, bail};
use meshseg::Params;
use meshseg_mesh_core::TriMesh;
use rayon::prelude::*;

use crate::bench_psb::{self, output::RunInfo};
use crate::robust::Rng;

/// The default `--fraction`: the issue's 2 % of the edges.
pub const DEFAULT_FRACTION: f64 = 0.02;
/// The default `--seed`.
pub const DEFAULT_SEED: u64 = 26;

/// Arguments of `cargo xtask damage`.
#[derive(clap::Args)]
pub struct Args {
    /// The benchmark folder (default: ../shared/psb beside the workspace, when it exists).
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// The fixtures folder (default: fixtures/ of the workspace; its wild/ folder too).
    #[arg(long, value_name = "DIR")]
    pub fixtures: Option<PathBuf>,
    /// The share of a mesh's edges collapsed.
    #[arg(long, default_value_t = DEFAULT_FRACTION)]
    pub fraction: f64,
    /// The seed of the damage.
    #[arg(long, default_value_t = DEFAULT_SEED)]
    pub seed: u64,
    /// Meshes segmented at once (default: the rayon default, one per core).
    #[arg(short = 'j', long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Also write the table as Markdown to this file.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Only these benchmark models (comma-separated ids; default: all of them).
    #[arg(long, value_name = "IDS", value_delimiter = ',')]
    pub models: Option<Vec<u32>>,
    /// Leave out the fixtures (the benchmark models only).
    #[arg(long)]
    pub no_fixtures: bool,
    /// Write each damaged mesh into this folder as OFF (`psb-12.off`, `fixtures-mug.off`), to
    /// time or profile it outside this command.
    #[arg(long, value_name = "DIR")]
    pub keep_meshes: Option<PathBuf>,
    /// Timed runs of each clean and damaged mesh (interleaved; the median is kept).
    #[arg(long, default_value_t = 1)]
    pub reps: usize,
}

/// The outcome of one segmentation of a damaged mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// A labelling with one label per face, each below the label count: the label count.
    Ok(u32),
    /// A typed error ([`meshseg::SegmentError`]), its message.
    Error(String),
    /// A labelling of the wrong length or with a label out of range.
    Invalid(String),
    /// A panic: its message and place.
    Panic(String),
}

impl Outcome {
    /// `ok`, `error`, `invalid` or `panic`.
    pub fn key(&self) -> &'static str {
        match self {
            Outcome::Ok(_) => "ok",
            Outcome::Error(_) => "error",
            Outcome::Invalid(_) => "invalid",
            Outcome::Panic(_) => "panic",
        }
    }

    /// Whether this is a failure of the pipeline (a panic or an invalid labelling).
    pub fn is_failure(&self) -> bool {
        matches!(self, Outcome::Invalid(_) | Outcome::Panic(_))
    }

    fn cell(&self) -> String {
        match self {
            Outcome::Ok(n) => format!("ok ({n} labels)"),
            Outcome::Error(e) => format!("typed error: {}", e.replace('|', "\\|")),
            Outcome::Invalid(e) => format!("INVALID: {}", e.replace('|', "\\|")),
            Outcome::Panic(e) => format!("PANIC: {}", e.replace('|', "\\|")),
        }
    }
}

/// The seed of one mesh's damage: `seed` and the mesh's name mixed by SplitMix64.
pub fn mesh_seed(seed: u64, name: &str) -> u64 {
    // FNV-1a of the name, then one SplitMix64 step with the seed.
    let h = name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    });
    Rng::new(seed ^ h).next_u64()
}

/// The distinct edges (vertex pairs, lower id first) of `mesh`'s faces, ascending.
pub fn edges(mesh: &TriMesh) -> Vec<[u32; 2]> {
    let mut e: Vec<[u32; 2]> = mesh
        .faces()
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[2], t[0]]])
        .filter(|[a, b]| a != b)
        .map(|[a, b]| [a.min(b), a.max(b)])
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// `mesh` with `round(fraction * edges)` of its edges collapsed (module docs), drawn from
/// `seed`; also the number collapsed.
pub fn collapse_edges(mesh: &TriMesh, fraction: f64, seed: u64) -> (TriMesh, usize) {
    let mut e = edges(mesh);
    let k = ((fraction.clamp(0.0, 1.0) * e.len() as f64).round() as usize).min(e.len());
    let mut rng = Rng::new(seed);
    // Partial Fisher-Yates: the first k entries are the chosen edges.
    for i in 0..k {
        let j = i + (rng.next_u64() % (e.len() - i) as u64) as usize;
        e.swap(i, j);
    }
    // Each vertex's present name: a forest whose roots are the surviving names.
    let mut name: Vec<u32> = (0..mesh.num_vertices() as u32).collect();
    let find = |name: &mut Vec<u32>, mut v: u32| {
        while name[v as usize] != v {
            let up = name[name[v as usize] as usize];
            name[v as usize] = up;
            v = up;
        }
        v
    };
    for &[a, b] in &e[..k] {
        // Rename the second end to the first (as they are now named).
        let (ra, rb) = (find(&mut name, a), find(&mut name, b));
        if ra != rb {
            name[rb as usize] = ra;
        }
    }
    let faces: Vec<[u32; 3]> = mesh
        .faces()
        .iter()
        .map(|t| t.map(|v| find(&mut name, v)))
        .collect();
    let damaged = TriMesh::new(mesh.positions().to_vec(), faces)
        .expect("renaming vertices to vertices of the mesh keeps every index in range");
    (damaged, k)
}

/// Where each panic message was raised: the hook records `message -> file:line`.
static PLACES: Mutex<Option<HashMap<String, String>>> = Mutex::new(None);

fn payload_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

/// Installs a panic hook that records each panic's place (instead of printing it), for
/// [`segment_outcome`]'s report.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = payload_message(info.payload());
        let place = info
            .location()
            .map_or_else(|| "?".into(), |l| format!("{}:{}", l.file(), l.line()));
        if let Ok(mut g) = PLACES.lock() {
            g.get_or_insert_with(HashMap::new).insert(msg, place);
        }
    }));
}

/// Segments `mesh` with `params` inside `catch_unwind` and checks the labelling.
pub fn segment_outcome(mesh: &TriMesh, params: &Params) -> Outcome {
    match catch_unwind(AssertUnwindSafe(|| meshseg::segment(mesh, params))) {
        Ok(Ok(seg)) => {
            if seg.labels.len() != mesh.num_faces() {
                Outcome::Invalid(format!(
                    "{} labels for {} faces",
                    seg.labels.len(),
                    mesh.num_faces()
                ))
            } else if let Some(f) = seg.labels.iter().position(|&l| l >= seg.num_labels) {
                Outcome::Invalid(format!(
                    "face {f}: label {} of {}",
                    seg.labels[f], seg.num_labels
                ))
            } else {
                Outcome::Ok(seg.num_labels)
            }
        }
        Ok(Err(e)) => Outcome::Error(e.to_string()),
        Err(p) => {
            let msg = payload_message(p.as_ref());
            let place = PLACES
                .lock()
                .ok()
                .and_then(|g| g.as_ref().and_then(|m| m.get(&msg).cloned()));
            Outcome::Panic(match place {
                Some(at) => format!("{msg} (at {at})"),
                None => msg,
            })
        }
    }
}

/// One mesh's row: name, faces, edges collapsed, outcome per preset (default, paper), times.
#[derive(Clone, Debug)]
pub struct Row {
    /// The fixture's file name or the benchmark model's id.
    pub name: String,
    /// Faces of the mesh.
    pub faces: usize,
    /// Edges collapsed.
    pub collapsed: usize,
    /// `None` when the file could not be read (with the reader's error in `read_error`).
    pub outcomes: Option<[Outcome; 2]>,
    /// The reader's error.
    pub read_error: Option<String>,
    /// The CPU seconds of the default preset's segmentation of the clean and of the damaged
    /// mesh (medians of the timed runs), when both gave a labelling.
    pub times: Option<[f64; 2]>,
}

impl Row {
    /// The damaged mesh's time over the clean one's.
    pub fn ratio(&self) -> Option<f64> {
        self.times.map(|[c, d]| d / c.max(1e-9))
    }
}

/// This thread's CPU time, in seconds.
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// `f` run on a pool of one thread (so that all of its work, its parallel loops included, is
/// on that thread), with the CPU seconds it took there.
fn timed_on_one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> (T, f64) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a pool of one thread");
    pool.install(|| {
        let t0 = thread_cpu_seconds();
        let out = f();
        (out, thread_cpu_seconds() - t0)
    })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// A file name for `name` (`psb/12` is `psb-12.off`).
pub fn kept_file_name(name: &str) -> String {
    let stem: String = name
        .chars()
        .map(|c| if c == '/' || c == '.' { '-' } else { c })
        .collect();
    format!("{stem}.off")
}

/// Reads `path`, damages it and segments it with both presets; the default preset's
/// segmentations of the clean and of the damaged mesh are timed `reps` times each,
/// interleaved (clean, damaged, clean, ...), each on one thread ([`Row::times`]). With
/// `keep`, the damaged mesh is written there ([`kept_file_name`]).
pub fn run_one(
    name: &str,
    path: &Path,
    fraction: f64,
    seed: u64,
    reps: usize,
    keep: Option<&Path>,
) -> Row {
    let mesh = match meshseg_mesh_core::io::read_mesh_with(
        path,
        &meshseg_mesh_core::io::ReadOptions::DEFAULT,
    ) {
        Ok((m, _)) => m,
        Err(e) => {
            return Row {
                name: name.into(),
                faces: 0,
                collapsed: 0,
                outcomes: None,
                read_error: Some(e.to_string()),
                times: None,
            };
        }
    };
    let (damaged, collapsed) = collapse_edges(&mesh, fraction, mesh_seed(seed, name));
    if let Some(dir) = keep {
        let out = dir.join(kept_file_name(name));
        if let Err(e) = meshseg_mesh_core::io::write_mesh(&out, &damaged) {
            eprintln!("warning: not kept: {e}");
        }
    }
    let mut clean_s = Vec::new();
    let mut damaged_s = Vec::new();
    let mut default = None;
    let mut clean_ok = true;
    for _ in 0..reps.max(1) {
        let (clean, t) = timed_on_one_thread(|| segment_outcome(&mesh, &Params::DEFAULT));
        clean_ok &= matches!(clean, Outcome::Ok(_));
        clean_s.push(t);
        let (o, t) = timed_on_one_thread(|| segment_outcome(&damaged, &Params::DEFAULT));
        damaged_s.push(t);
        default = Some(o);
    }
    let default = default.expect("at least one run");
    let paper = segment_outcome(&damaged, &Params::PAPER);
    let times = (clean_ok && matches!(default, Outcome::Ok(_)))
        .then(|| [median(&mut clean_s), median(&mut damaged_s)]);
    Row {
        name: name.into(),
        faces: mesh.num_faces(),
        collapsed,
        outcomes: Some([default, paper]),
        read_error: None,
        times,
    }
}

/// The mesh files directly in `dir` (by the readers' extensions), sorted by name.
fn mesh_files(dir: &Path) -> Vec<PathBuf> {
    const EXT: [&str; 7] = ["off", "obj", "ply", "stl", "gltf", "glb", "OFF"];
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && p.extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| EXT.contains(&e))
        })
        .collect();
    out.sort();
    out
}

/// The Markdown table of `rows` and a summary line per preset.
pub fn table(rows: &[Row]) -> String {
    let mut s = String::new();
    let mut counts = [[0usize; 4]; 2];
    let keys = ["ok", "error", "invalid", "panic"];
    s.push_str(
        "| mesh | faces | edges collapsed | default | paper | clean s | damaged s | ratio |\n\
         |---|---:|---:|---|---|---:|---:|---:|\n",
    );
    for r in rows {
        match (&r.outcomes, &r.read_error) {
            (Some(o), _) => {
                for (p, out) in o.iter().enumerate() {
                    let i = keys.iter().position(|k| *k == out.key()).unwrap_or(0);
                    counts[p][i] += 1;
                }
                let (c, d, q) = match (r.times, r.ratio()) {
                    (Some([c, d]), Some(q)) => {
                        (format!("{c:.3}"), format!("{d:.3}"), format!("{q:.2}"))
                    }
                    _ => ("-".into(), "-".into(), "-".into()),
                };
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {c} | {d} | {q} |",
                    r.name,
                    r.faces,
                    r.collapsed,
                    o[0].cell(),
                    o[1].cell()
                );
            }
            (None, e) => {
                let _ = writeln!(
                    s,
                    "| {} | - | - | not read: {} | not read | - | - | - |",
                    r.name,
                    e.as_deref().unwrap_or("?").replace('|', "\\|")
                );
            }
        }
    }
    let read = rows.iter().filter(|r| r.outcomes.is_some()).count();
    let _ = writeln!(
        s,
        "\n{} meshes ({} read). default: {} ok, {} typed errors, {} invalid, {} panics; \
         paper: {} ok, {} typed errors, {} invalid, {} panics.",
        rows.len(),
        read,
        counts[0][0],
        counts[0][1],
        counts[0][2],
        counts[0][3],
        counts[1][0],
        counts[1][1],
        counts[1][2],
        counts[1][3],
    );
    s.push_str(&ratio_summary(rows));
    s
}

/// The median and the largest of the rows' time ratios, for the benchmark models and for the
/// fixtures apart.
pub fn ratio_summary(rows: &[Row]) -> String {
    let mut s = String::new();
    for (what, prefix) in [("benchmark", "psb/"), ("fixtures", "fixtures/")] {
        let mut r: Vec<(f64, &str)> = rows
            .iter()
            .filter(|r| r.name.starts_with(prefix))
            .filter_map(|r| Some((r.ratio()?, r.name.as_str())))
            .collect();
        if r.is_empty() {
            continue;
        }
        let mut q: Vec<f64> = r.iter().map(|x| x.0).collect();
        let med = median(&mut q);
        r.sort_by(|a, b| b.0.total_cmp(&a.0));
        let over = |t: f64| r.iter().filter(|x| x.0 > t).count();
        let _ = writeln!(
            s,
            "{what}: damaged over clean time (default preset, CPU seconds on one thread), \
             median {med:.2} over {} meshes, largest {:.2} ({}), {} over 1.5, {} over 3.",
            r.len(),
            r[0].0,
            r[0].1,
            over(1.5),
            over(3.0),
        );
    }
    s
}

/// `cargo xtask damage`.
pub fn run(args: Args) -> Result<()> {
    if !(0.0..=1.0).contains(&args.fraction) {
        bail!("--fraction must be in [0, 1], not {}", args.fraction);
    }
    let root = bench_psb::workspace_root();
    let fixtures = args
        .fixtures
        .clone()
        .unwrap_or_else(|| root.join("fixtures"));
    let mut inputs: Vec<(String, PathBuf)> = Vec::new();
    let fixture_dirs = if args.no_fixtures {
        vec![]
    } else {
        vec![fixtures.clone(), fixtures.join("wild")]
    };
    for dir in fixture_dirs {
        for p in mesh_files(&dir) {
            let rel = p
                .strip_prefix(&fixtures)
                .unwrap_or(&p)
                .display()
                .to_string();
            inputs.push((format!("fixtures/{rel}"), p));
        }
    }
    if inputs.is_empty() && !args.no_fixtures {
        bail!("no mesh files in {}", fixtures.display());
    }
    let data = args.data.clone().or_else(bench_psb::default_data_dir);
    match &data {
        Some(d) => {
            let ds = meshseg_benchmark_eval::PsbDataset::open(d)
                .with_context(|| format!("opening the benchmark folder {}", d.display()))?;
            for &id in ds.models() {
                if args.models.as_ref().is_some_and(|m| !m.contains(&id)) {
                    continue;
                }
                inputs.push((format!("psb/{id}"), ds.mesh_path(id)));
            }
        }
        None => eprintln!("no --data and no ../shared/psb: the fixtures only"),
    }
    println!(
        "damage: {} meshes, {} of the edges collapsed, seed {}",
        inputs.len(),
        args.fraction,
        args.seed
    );
    if let Some(dir) = &args.keep_meshes {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    install_panic_hook();
    let total = inputs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let work = || -> Vec<Row> {
        inputs
            .par_iter()
            .map(|(name, path)| {
                let row = run_one(
                    name,
                    path,
                    args.fraction,
                    args.seed,
                    args.reps,
                    args.keep_meshes.as_deref(),
                );
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if !args.quiet {
                    let state = row.outcomes.as_ref().map_or("not read".to_string(), |o| {
                        format!("default {}, paper {}", o[0].key(), o[1].key())
                    });
                    let state = match (row.times, row.ratio()) {
                        (Some([c, d]), Some(q)) => {
                            format!("{state}; clean {c:.2} s, damaged {d:.2} s ({q:.2}x)")
                        }
                        _ => state,
                    };
                    eprintln!("[{k}/{total}] {name}: {state}");
                }
                row
            })
            .collect()
    };
    let rows = match args.jobs {
        Some(j) => rayon::ThreadPoolBuilder::new()
            .num_threads(j.max(1))
            .build()
            .context("building the thread pool")?
            .install(work),
        None => work(),
    };
    let info = RunInfo::detect(&root);
    let mut text = format!(
        "`cargo xtask damage --fraction {} --seed {} --reps {}{}{}{}` at {}, {}:\n\n",
        args.fraction,
        args.seed,
        args.reps.max(1),
        data.as_ref()
            .map(|d| format!(" --data {}", d.display()))
            .unwrap_or_default(),
        args.models
            .as_ref()
            .map(|m| {
                let ids: Vec<String> = m.iter().map(u32::to_string).collect();
                format!(" --models {}", ids.join(","))
            })
            .unwrap_or_default(),
        if args.no_fixtures {
            " --no-fixtures"
        } else {
            ""
        },
        info.git_revision,
        crate::ablate::utc_date(std::time::SystemTime::now()),
    );
    text.push_str(&table(&rows));
    print!("{text}");
    if let Some(out) = &args.out {
        std::fs::write(out, &text).with_context(|| format!("writing {}", out.display()))?;
    }
    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| {
            r.outcomes
                .as_ref()
                .is_some_and(|o| o.iter().any(Outcome::is_failure))
        })
        .map(|r| r.name.as_str())
        .collect();
    if !failed.is_empty() {
        bail!(
            "{} meshes panicked or got an invalid labelling: {}",
            failed.len(),
            failed.join(", ")
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixture(name: &str) -> PathBuf {
        bench_psb::workspace_root().join("fixtures").join(name)
    }

    #[test]
    fn collapse_renames_ends_and_keeps_faces() {
        let mesh = meshseg_mesh_core::io::read_mesh(fixture("mug.off")).expect("the mug fixture");
        let (damaged, k) = collapse_edges(&mesh, 0.02, 7);
        let e = edges(&mesh).len();
        assert_eq!(k, (0.02 * e as f64).round() as usize);
        assert!(k > 0);
        assert_eq!(damaged.num_faces(), mesh.num_faces());
        // Faces that repeat a vertex now exist, and no face got a vertex it did not have
        // except by renaming (each collapse removes one vertex name at most).
        let repeated = damaged
            .faces()
            .iter()
            .filter(|t| t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            .count();
        assert!(
            repeated > 0,
            "collapsing {k} edges left no face repeating a vertex"
        );
        let used = |m: &TriMesh| {
            let mut v: Vec<u32> = m.faces().iter().flatten().copied().collect();
            v.sort_unstable();
            v.dedup();
            v.len()
        };
        assert!(used(&damaged) >= used(&mesh) - k);
        assert!(used(&damaged) < used(&mesh));
        // Seeded: the same damage again, another with another seed.
        assert_eq!(collapse_edges(&mesh, 0.02, 7).0.faces(), damaged.faces());
        assert_ne!(collapse_edges(&mesh, 0.02, 8).0.faces(), damaged.faces());
    }

    #[test]
    fn damaged_fixtures_segment_without_panic() {
        // (No `install_panic_hook` here: it would silence the other tests' panics.)
        for name in ["mug.off", "chair.off", "plier.off", "wild/part-286.ply"] {
            let row = run_one(
                name,
                &fixture(name),
                DEFAULT_FRACTION,
                DEFAULT_SEED,
                1,
                None,
            );
            let outcomes = row
                .outcomes
                .unwrap_or_else(|| panic!("{name} not read: {:?}", row.read_error));
            assert!(row.collapsed > 0, "{name}: nothing collapsed");
            for o in outcomes {
                assert!(
                    matches!(o, Outcome::Ok(n) if n >= 1) || matches!(o, Outcome::Error(_)),
                    "{name}: {o:?}"
                );
            }
        }
    }
}
