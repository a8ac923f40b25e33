//! `meshseg eval`: score a segmentation against reference segmentations with the Princeton
//! Segmentation Benchmark's metrics (`benchmark-eval`).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use meshseg::mesh::{Topology, TopologyOptions, read_mesh, read_seg};
use meshseg_benchmark_eval::{Metric, Scores, evaluate_labels, seg_files};
use serde_json::{Map, Value, json};

/// Arguments of `meshseg eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file (off, obj, ply, stl, gltf, glb).
    mesh: PathBuf,
    /// The segmentation to score: a `.seg` file, one label per face in face order.
    seg: PathBuf,
    /// Reference segmentations (`.seg` files, or folders whose `.seg` files are all used).
    #[arg(required = true, value_name = "REF")]
    references: Vec<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Score SEG's labels as given, without the benchmark's normalisation (renumbering and
    /// splitting every label into its edge-connected components).
    #[arg(long)]
    raw: bool,
}

/// Expands folders into their `.seg` files (natural order).
fn reference_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let files = seg_files(p)?;
            if files.is_empty() {
                bail!("{}: folder holds no .seg file", p.display());
            }
            out.extend(files);
        } else if !p.exists() {
            bail!("{}: no such reference file or folder", p.display());
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

/// Formats `x` with `sig` significant digits (scientific for very large or small values).
pub fn fmt_sig(x: f64, sig: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exp = x.abs().log10().floor() as i64;
    if exp < -4 || exp >= sig as i64 {
        return format!("{:.*e}", sig - 1, x);
    }
    let decimals = (sig as i64 - 1 - exp).max(0) as usize;
    format!("{x:.decimals$}")
}

fn scores_json(s: &Scores) -> Map<String, Value> {
    s.iter()
        .map(|(m, v)| (m.key().to_string(), v.map_or(Value::Null, Value::from)))
        .collect()
}

fn path_str(p: &Path) -> String {
    p.display().to_string()
}

pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?;
    let topo = Topology::with_options(&mesh, TopologyOptions::LENIENT)
        .map_err(|e| e.in_file(&args.mesh))?;
    let nf = mesh.num_faces();
    let labels = read_seg(&args.seg, Some(nf))?;
    let ref_paths = reference_files(&args.references)?;
    let references = ref_paths
        .iter()
        .map(|p| Ok(read_seg(p, Some(nf))?))
        .collect::<Result<Vec<_>>>()?;
    let result = evaluate_labels(&mesh, &topo, &labels, &references, args.raw)
        .with_context(|| args.mesh.display().to_string())?;

    if args.json {
        let per_reference: Vec<Value> = ref_paths
            .iter()
            .zip(&result.per_reference)
            .map(|(p, s)| {
                let mut o = scores_json(s);
                o.insert("reference".into(), Value::from(path_str(p)));
                Value::Object(o)
            })
            .collect();
        let v = json!({
            "mesh": path_str(&args.mesh),
            "segmentation": path_str(&args.seg),
            "per_reference": per_reference,
            "mean": scores_json(&result.mean),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }

    println!("mesh:          {} ({nf} faces)", args.mesh.display());
    println!(
        "segmentation:  {} ({} segments{})",
        args.seg.display(),
        result.segments[0],
        if args.raw {
            ", labels as given (--raw)"
        } else {
            " after normalisation"
        }
    );
    println!("references:");
    for (i, p) in ref_paths.iter().enumerate() {
        println!("  [{}] {}", i + 1, p.display());
    }
    const W: usize = 14;
    let mut header = format!("{:<6}", "");
    for m in Metric::ALL {
        header += &format!(" {:>W$}", m.label());
    }
    println!("{header}");
    let row = |name: String, s: &Scores| {
        let mut line = format!("{name:<6}");
        for (_, v) in s.iter() {
            let cell = v.map_or_else(|| "undefined".to_string(), |x| fmt_sig(x, 10));
            line += &format!(" {cell:>W$}");
        }
        println!("{line}");
    };
    for (i, s) in result.per_reference.iter().enumerate() {
        row(format!("[{}]", i + 1), s);
    }
    row("mean".into(), &result.mean);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::fmt_sig;

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.103, 10), "0.1030000000");
        assert_eq!(fmt_sig(1.5, 10), "1.500000000");
        assert_eq!(fmt_sig(0.0, 10), "0");
        assert_eq!(fmt_sig(1.0 / 3.0, 10), "0.3333333333");
        assert_eq!(fmt_sig(2.5e-7, 10), "2.500000000e-7");
    }
}
