//! The method mode of `cargo xtask bench-psb` (`--preset paper|default`, the default mode):
//! segments every model with `meshseg::segment`, then prints beside the method's table the
//! None baseline's RI per category (measured in the same run) and the time per mesh against
//! its face count.

use std::fmt::Write as _;

use anyhow::Result;
use benchmark_eval::PsbDataset;
use indicatif::ProgressBar;

use super::parts::{self, Protocol};
use super::runner::{self, BenchResults};

/// A `meshseg::segment` parameter preset (the library's: `paper` or `default`).
pub use meshseg::Preset;

/// The parsers of `--preset` and `--without`, as `meshseg segment`'s.
pub use meshseg_cli::method::{extension_parser, preset_parser};

/// The method's name: `marching-plane-default`, with ` without a,b` for switched-off
/// extensions, ` at N faces` with `coarse` and `, parts P` with a protocol.
pub fn method_name(
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    parts: Option<Protocol>,
) -> String {
    let mut name = format!("marching-plane-{}", preset.label(without));
    if let Some(n) = coarse {
        let _ = write!(name, " at {n} faces");
    }
    if let Some(p) = parts {
        let _ = write!(name, ", parts {}", p.name());
    }
    name
}

/// Segments `mesh` with `params` as [`run_preset`] does, on its simplification to about
/// `coarse` faces when it is larger; returns the segmentation and, for a simplification, the coarse face nearest to
/// each of the mesh's faces (to carry labels back by).
fn segment(
    id: u32,
    mesh: &meshseg::mesh::TriMesh,
    params: &meshseg::Params,
    coarse: Option<usize>,
) -> Result<(meshseg::Segmentation, Option<Vec<usize>>)> {
    let run = |m: &meshseg::mesh::TriMesh| {
        meshseg::segment(m, params).map_err(|e| anyhow::anyhow!("model {id}: {e}"))
    };
    match coarse {
        // A mesh no larger than the bound is its own simplification.
        Some(n) if mesh.num_faces() > n => {
            let proxy = meshseg::proxy::simplify(mesh, n);
            let seg = run(&proxy.mesh)?;
            Ok((seg, Some(super::coarse::nearest_faces(mesh, &proxy.mesh))))
        }
        _ => Ok((run(mesh)?, None)),
    }
}

/// Labels of a (possibly coarse) segmentation on the mesh's own faces.
fn carried(labels: Vec<u32>, nearest: Option<&[usize]>) -> Vec<u32> {
    match nearest {
        None => labels,
        Some(near) => near.iter().map(|&j| labels[j]).collect(),
    }
}

/// Segments and scores every model with the preset, with the extensions of `without`
/// switched off (the method is then named `marching-plane-default without a,b`). With
/// `coarse`, each model is segmented on its simplification to about that many faces and the
/// labels are carried back to its faces ([`super::coarse`]; the name ends in `at N faces`).
pub fn run_preset(
    data: &PsbDataset,
    models: &[u32],
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    let params = preset.params_without(without)?;
    let name = method_name(preset, without, coarse, None);
    runner::run_segmenter_with_id(data, models, &name, progress, |id, mesh| {
        let run = |m: &meshseg::mesh::TriMesh| {
            meshseg::segment(m, &params).map_err(|e| anyhow::anyhow!("model {id}: {e}"))
        };
        match coarse {
            None => Ok(run(mesh)?.labels),
            // A mesh no larger than the bound is its own simplification.
            Some(n) if mesh.num_faces() <= n => Ok(run(mesh)?.labels),
            Some(n) => {
                let proxy = meshseg::proxy::simplify(mesh, n);
                let seg = run(&proxy.mesh)?;
                Ok(super::coarse::carry_back(mesh, &proxy.mesh, &seg.labels))
            }
        }
    })
}

/// As [`run_preset`] for the method told the number of segments by `protocol`
/// ([`super::parts`]): each model is segmented once and every part count its references need
/// is cut from its part tree (on the coarse mesh with `coarse`, then carried back). The name
/// ends in `, parts PROTOCOL`.
pub fn run_preset_with_parts(
    data: &PsbDataset,
    models: &[u32],
    preset: Preset,
    without: &[meshseg::Extension],
    coarse: Option<usize>,
    protocol: Protocol,
    progress: &ProgressBar,
) -> Result<BenchResults> {
    let params = preset.params_without(without)?;
    let name = method_name(preset, without, coarse, Some(protocol));
    let requested = parts::requested_counts(protocol, &parts::reference_counts(data, models)?);
    runner::run_segmenter_with_counts(
        data,
        models,
        &name,
        progress,
        protocol,
        &requested,
        |id, mesh, counts| {
            let (seg, nearest) = segment(id, mesh, &params, coarse)?;
            let labellings = counts
                .iter()
                .map(|&n| carried(seg.labels_with_parts(n), nearest.as_deref()))
                .collect();
            Ok(runner::Cuts {
                auto: carried(seg.labels, nearest.as_deref()),
                labellings,
            })
        },
    )
}

/// The method's RI beside the None baseline's, per category and overall, with `worse` where
/// the method is worse than doing nothing.
pub fn versus_none(method: &BenchResults, none: &BenchResults) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<10} {:>8} {:>8}  (RI error; None measured in this run)",
        "category", "RI", "None"
    );
    for c in &method.categories {
        let n = none.categories.iter().find(|d| d.name == c.name);
        let nv = n.map_or(f64::NAN, |d| d.mean.ri);
        let _ = writeln!(
            s,
            "{:<10} {:>8.4} {:>8.4}{}",
            c.name,
            c.mean.ri,
            nv,
            if c.mean.ri > nv {
                "  worse than None"
            } else {
                ""
            }
        );
    }
    let _ = writeln!(
        s,
        "{:<10} {:>8.4} {:>8.4}",
        "overall", method.overall.ri, none.overall.ri
    );
    s
}

/// Segmentation time per mesh against its face count: bins of faces with the mean and
/// largest time, and the seconds per thousand faces over all meshes.
pub fn timing(method: &BenchResults) -> String {
    let mut s = String::new();
    let bins = [0usize, 5_000, 10_000, 20_000, 30_000, 40_000, usize::MAX];
    let _ = writeln!(
        s,
        "{:>15} {:>6} {:>10} {:>10}",
        "faces", "meshes", "mean s", "max s"
    );
    for w in bins.windows(2) {
        let ms: Vec<_> = method
            .models
            .iter()
            .filter(|m| m.faces >= w[0] && m.faces < w[1])
            .collect();
        if ms.is_empty() {
            continue;
        }
        let mean = ms.iter().map(|m| m.segment_seconds).sum::<f64>() / ms.len() as f64;
        let max = ms.iter().map(|m| m.segment_seconds).fold(0.0, f64::max);
        let hi = if w[1] == usize::MAX {
            "+".to_string()
        } else {
            format!("-{}", w[1])
        };
        let _ = writeln!(
            s,
            "{:>15} {:>6} {:>10.3} {:>10.3}",
            format!("{}{}", w[0], hi),
            ms.len(),
            mean,
            max
        );
    }
    let faces: usize = method.models.iter().map(|m| m.faces).sum();
    let secs: f64 = method.models.iter().map(|m| m.segment_seconds).sum();
    let _ = writeln!(
        s,
        "segmentation: {:.2} s in total over {} meshes ({:.3} s per 1000 faces, one thread each); \
         whole run (load, segment, evaluate, {} threads): {:.2} s",
        secs,
        method.models.len(),
        1000.0 * secs / faces.max(1) as f64,
        method.threads,
        method.seconds
    );
    s
}
