//! COSEG in `cargo xtask bench-psb`: `--data DIR` naming a COSEG folder
//! ([`meshseg_benchmark_eval::CosegDataset`]: `SET/NAME.obj` with `SET/NAME.seg`) scores the method on
//! it alone; `--coseg DIR` beside a benchmark run scores the same method on both and prints
//! COSEG's table below the benchmark's (its overall row and halves), with one line holding
//! them side by side.
//!
//! Each shape has one reference, its labels split into their edge-connected parts; the
//! method's labels are normalised as the benchmark's protocol does. A set's score is the mean
//! over its shapes, the overall score the mean over all shapes (not over sets). Shapes run in
//! parallel with rayon and are aggregated in the dataset's order, so the scores do not depend
//! on the thread count.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use indicatif::ProgressBar;
use meshseg_benchmark_eval::{CosegDataset, EvalMesh, Metric, Scores};
use meshseg_mesh_core::TriMesh;
use rayon::prelude::*;
use serde_json::{Map, Value};

use super::output::RunInfo;

/// The result of one shape.
#[derive(Clone, Debug)]
pub struct ShapeResult {
    /// Its set (folder).
    pub set: String,
    /// Its name (file stem).
    pub name: String,
    /// Faces of the mesh.
    pub faces: usize,
    /// Segments of the method's labels after normalisation.
    pub segments: usize,
    /// Segments of the reference after splitting its labels into connected parts.
    pub reference_segments: usize,
    /// The scores against the reference.
    pub scores: Scores,
    /// Seconds spent in the segmenter.
    pub segment_seconds: f64,
}

/// The result of a run over a COSEG folder.
#[derive(Clone, Debug)]
pub struct CosegResults {
    /// The method's name.
    pub method: String,
    /// The folder.
    pub data: PathBuf,
    /// Per shape, in the dataset's order (by set, then name).
    pub shapes: Vec<ShapeResult>,
    /// Per set in the dataset's order: name, shapes, mean scores.
    pub sets: Vec<(String, usize, Scores)>,
    /// The mean over all shapes.
    pub overall: Scores,
    /// Wall-clock seconds of the run.
    pub seconds: f64,
    /// Rayon threads used.
    pub threads: usize,
}

/// Segments every shape of `data` with `segmenter` (one label per face) and scores it against
/// the shape's reference; any error fails the run, naming the shape's file.
pub fn run<F>(
    data: &CosegDataset,
    method: &str,
    progress: &ProgressBar,
    segmenter: F,
) -> Result<CosegResults>
where
    F: Fn(&TriMesh) -> Result<Vec<u32>> + Sync,
{
    let start = Instant::now();
    progress.set_length(data.len() as u64);
    let shapes = (0..data.len())
        .into_par_iter()
        .map(|i| {
            let r = (|| -> Result<ShapeResult> {
                let shape = data.load_shape(i)?;
                let t = Instant::now();
                let labels = segmenter(&shape.mesh).context("segmenting")?;
                let segment_seconds = t.elapsed().as_secs_f64();
                let em = EvalMesh::new(&shape.mesh, &shape.topology)?;
                let reference = em.prepare(&shape.reference)?;
                let seg = em.prepare_normalized(&labels)?;
                Ok(ShapeResult {
                    faces: shape.mesh.num_faces(),
                    segments: seg.num_segments(),
                    reference_segments: reference.num_segments(),
                    scores: em.evaluate(&seg, &reference)?,
                    segment_seconds,
                    set: shape.set,
                    name: shape.name,
                })
            })()
            .with_context(|| data.mesh_path(i).display().to_string());
            progress.inc(1);
            r
        })
        .collect::<Result<Vec<_>>>()?;
    progress.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let sets = data
        .sets()
        .iter()
        .filter_map(|set| {
            let of: Vec<Scores> = shapes
                .iter()
                .filter(|s| &s.set == set)
                .map(|s| s.scores)
                .collect();
            Some((set.clone(), of.len(), Scores::mean(&of)?))
        })
        .collect();
    let all: Vec<Scores> = shapes.iter().map(|s| s.scores).collect();
    Ok(CosegResults {
        method: method.to_string(),
        data: data.root().to_path_buf(),
        sets,
        overall: Scores::mean(&all).context("no shapes")?,
        shapes,
        seconds,
        threads: rayon::current_num_threads(),
    })
}

fn fixed(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.4}"))
}

fn full(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x}"))
}

fn mean_segments(r: &CosegResults, set: Option<&str>) -> (f64, f64) {
    let of: Vec<&ShapeResult> = r
        .shapes
        .iter()
        .filter(|s| set.is_none_or(|set| s.set == set))
        .collect();
    let n = of.len().max(1) as f64;
    (
        of.iter().map(|s| s.segments as f64).sum::<f64>() / n,
        of.iter().map(|s| s.reference_segments as f64).sum::<f64>() / n,
    )
}

/// The per-set and overall table as printed (4 decimals), with the mean segment counts of the
/// method and of the split references.
pub fn table(r: &CosegResults) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "COSEG: method {}, data {}, {} shapes, {:.2} s on {} threads \
         (one reference a shape, each label split into its connected parts)",
        r.method,
        r.data.display(),
        r.shapes.len(),
        r.seconds,
        r.threads
    );
    let _ = write!(
        s,
        "{:<10} {:>6} {:>6} {:>6}",
        "set", "shapes", "segs", "ref"
    );
    for m in Metric::ALL {
        let _ = write!(s, " {:>7}", m.label());
    }
    s.push('\n');
    let mut row = |name: &str, n: usize, segs: (f64, f64), sc: &Scores| {
        let _ = write!(s, "{name:<10} {n:>6} {:>6.2} {:>6.2}", segs.0, segs.1);
        for (_, v) in sc.iter() {
            let _ = write!(s, " {:>7}", fixed(v));
        }
        s.push('\n');
    };
    for (set, n, sc) in &r.sets {
        row(set, *n, mean_segments(r, Some(set)), sc);
    }
    row(
        "overall",
        r.shapes.len(),
        mean_segments(r, None),
        &r.overall,
    );
    s
}

/// One line: the benchmark's overall RI error and halves beside COSEG's overall and sets'.
pub fn side_by_side(psb: &super::runner::BenchResults, coseg: &CosegResults) -> String {
    let mut s = format!("RI error: benchmark {:.4}", psb.overall.ri);
    if let Some([(_, a), (_, b)]) = &psb.halves {
        let _ = write!(s, " (halves {:.4} / {:.4})", a.ri, b.ri);
    }
    let _ = write!(s, "; COSEG {:.4} (", coseg.overall.ri);
    let sets: Vec<String> = coseg
        .sets
        .iter()
        .map(|(n, _, sc)| format!("{n} {:.4}", sc.ri))
        .collect();
    let _ = writeln!(s, "{})", sets.join(", "));
    s
}

fn metric_map(s: &Scores) -> Map<String, Value> {
    s.iter()
        .map(|(m, v)| (m.key().to_string(), v.map_or(Value::Null, Value::from)))
        .collect()
}

/// `coseg.json` (keys sorted): `method`, `data`, `shapes`, `seconds`, `threads`, `host`, `git_revision`,
/// `overall` (metric → mean), `sets` (name → `{"shapes": n, metric: mean}`), `per_shape`
/// (`SET/NAME` → metric → value, plus `segments` and `reference_segments`).
pub fn summary_json(r: &CosegResults, info: &RunInfo) -> Value {
    let mut sets = Map::new();
    for (name, n, sc) in &r.sets {
        let mut o = metric_map(sc);
        o.insert("shapes".into(), Value::from(*n));
        sets.insert(name.clone(), Value::Object(o));
    }
    let per_shape: Map<String, Value> = r
        .shapes
        .iter()
        .map(|s| {
            let mut o = metric_map(&s.scores);
            o.insert("segments".into(), Value::from(s.segments));
            o.insert(
                "reference_segments".into(),
                Value::from(s.reference_segments),
            );
            (format!("{}/{}", s.set, s.name), Value::Object(o))
        })
        .collect();
    let mut top = Map::new();
    top.insert("method".into(), Value::from(r.method.clone()));
    top.insert("data".into(), Value::from(r.data.display().to_string()));
    top.insert("shapes".into(), Value::from(r.shapes.len()));
    top.insert("seconds".into(), Value::from(r.seconds));
    top.insert("threads".into(), Value::from(r.threads));
    top.insert("host".into(), Value::from(info.host.clone()));
    top.insert(
        "git_revision".into(),
        Value::from(info.git_revision.clone()),
    );
    top.insert("overall".into(), Value::Object(metric_map(&r.overall)));
    top.insert("sets".into(), Value::Object(sets));
    top.insert("per_shape".into(), Value::Object(per_shape));
    super::output::sorted(Value::Object(top))
}

/// The per-shape CSV: `set,name,faces,segments,reference_segments,segment_seconds` and the
/// metric keys (CD empty where undefined), full precision.
pub fn per_shape_csv(r: &CosegResults) -> String {
    let mut s = String::from("set,name,faces,segments,reference_segments,segment_seconds");
    for m in Metric::ALL {
        let _ = write!(s, ",{}", m.key());
    }
    s.push('\n');
    for sh in &r.shapes {
        let _ = write!(
            s,
            "{},{},{},{},{},{}",
            sh.set, sh.name, sh.faces, sh.segments, sh.reference_segments, sh.segment_seconds
        );
        for (_, v) in sh.scores.iter() {
            let _ = write!(s, ",{}", full(v));
        }
        s.push('\n');
    }
    s
}

/// Writes `coseg.json`, `coseg.txt` (the table) and `coseg_per_shape.csv` into `out`
/// (created if needed), each atomically; returns the paths written.
pub fn write_outputs(r: &CosegResults, info: &RunInfo, out: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let json = serde_json::to_string_pretty(&summary_json(r, info))? + "\n";
    let files = [
        ("coseg.json", json),
        ("coseg.txt", table(r)),
        ("coseg_per_shape.csv", per_shape_csv(r)),
    ];
    super::output::write_files(out, files)
}
