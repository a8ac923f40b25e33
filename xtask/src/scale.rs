//! `cargo xtask scale`: how time, memory and the parts change with the tessellation.
//!
//! The mesh is subdivided `--levels` times by midpoint subdivision (every edge split at its
//! midpoint, every face into four; the surface stays exactly the same, only the triangles
//! multiply, x4 faces a level). Each level is written to `target/scale/` as OFF and
//! segmented by the release `meshseg segment` binary in a child process of its own, so the
//! wall time and the peak resident memory (`ru_maxrss` from `wait4`) are those of that one
//! run; `meshseg info` on the same file is timed the same way as the reference cost of
//! loading the file and building its topology. The labels of level `k` are mapped back to
//! the level-0 faces by majority over each face's `4^k` children (ties to the smaller label)
//! and compared with level 0's labels by the Rand Index error (`meshseg_benchmark_eval::rand_index`).
//!
//! The subdivided files are deleted once segmented unless `--keep` is given (to profile a
//! level on its own, e.g. with `cargo run --release -p meshseg --example memory -- FILE`,
//! which reports the heap of each stage in bytes per face).
//!
//! Output: a table on stdout, `target/scale/<mesh>.md` and `.csv`, and
//! `target/scale/<mesh>.svg` (time and peak memory against faces, log-log). Progress goes to
//! stderr.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Parser;
use meshseg_mesh_core::{DVec3, TriMesh};

/// Arguments of `cargo xtask scale`.
#[derive(Parser)]
pub struct Args {
    /// The mesh (any format `meshseg` reads). Default: `fixtures/plier.off`.
    mesh: Option<PathBuf>,
    /// Number of subdivision levels after the original (level 0).
    #[arg(long, default_value_t = 3)]
    levels: usize,
    /// The `meshseg` binary (default: `target/release/meshseg`, built with
    /// `cargo build --release -p meshseg` if missing).
    #[arg(long)]
    bin: Option<PathBuf>,
    /// Parameter preset passed to `meshseg segment`.
    #[arg(long, default_value = "default")]
    preset: String,
    /// Extensions of the default preset switched off, passed to `meshseg segment --without`
    /// (comma-separated names, e.g. `refine,crease-parts`).
    #[arg(long)]
    without: Option<String>,
    /// Output folder.
    #[arg(long, default_value = "target/scale")]
    out_dir: PathBuf,
    /// Keep the subdivided meshes (`<mesh>-L<k>.off` in the output folder); by default only
    /// level 0's file is kept.
    #[arg(long)]
    keep: bool,
}

/// Time and peak memory of one child process.
#[derive(Copy, Clone, Debug)]
struct Usage {
    seconds: f64,
    max_rss_bytes: u64,
}

/// One row of the table.
struct Row {
    level: usize,
    faces: usize,
    vertices: usize,
    segment: Usage,
    info: Usage,
    parts: usize,
    ri_error: f64,
}

/// Runs `cmd` to completion with stdout discarded and returns its wall time and peak memory.
fn measure(cmd: &mut Command) -> Result<Usage> {
    let start = Instant::now();
    let child = cmd
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("starting {cmd:?}"))?;
    let pid = child.id() as libc::pid_t;
    // Read stderr on a thread so that a chatty child cannot block on a full pipe.
    let mut stderr = child.stderr.expect("piped");
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut stderr, &mut s);
        s
    });
    let mut status: libc::c_int = 0;
    // SAFETY: `rusage` is plain data, zero is a valid value; `wait4` writes into both out
    // parameters for our own child `pid`, which is not waited on anywhere else.
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut ru) };
    let seconds = start.elapsed().as_secs_f64();
    let err = reader.join().unwrap_or_default();
    if r != pid {
        bail!(
            "wait4 failed for {cmd:?}: {}",
            std::io::Error::last_os_error()
        );
    }
    if !(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0) {
        bail!("{cmd:?} failed (status {status}):\n{err}");
    }
    Ok(Usage {
        seconds,
        // Linux reports ru_maxrss in kilobytes.
        max_rss_bytes: ru.ru_maxrss as u64 * 1024,
    })
}

/// One level of midpoint subdivision. Face `f` becomes faces `4f..4f+4` (corner faces of its
/// corners 0, 1, 2, then the middle one), so the level-0 parent of face `g` after `k` levels
/// is `g >> 2k`.
pub(crate) fn subdivide(mesh: &TriMesh) -> Result<TriMesh> {
    let mut pos: Vec<DVec3> = mesh.positions().to_vec();
    let mut mid: HashMap<(u32, u32), u32> = HashMap::with_capacity(mesh.num_faces() * 3 / 2);
    let mut faces = Vec::with_capacity(mesh.num_faces() * 4);
    for &[a, b, c] in mesh.faces() {
        let mut m = |u: u32, v: u32| -> u32 {
            let key = (u.min(v), u.max(v));
            *mid.entry(key).or_insert_with(|| {
                pos.push(0.5 * (pos[u as usize] + pos[v as usize]));
                (pos.len() - 1) as u32
            })
        };
        let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
        faces.push([a, ab, ca]);
        faces.push([ab, b, bc]);
        faces.push([ca, bc, c]);
        faces.push([ab, bc, ca]);
    }
    Ok(TriMesh::new(pos, faces)?)
}

/// The labels of a level-`k` mesh mapped to the level-0 faces by majority over each face's
/// `4^k` children (ties to the smaller label).
pub(crate) fn map_back(labels: &[u32], level: usize, faces0: usize) -> Vec<u32> {
    let group = 1usize << (2 * level);
    let mut out = Vec::with_capacity(faces0);
    let mut count: HashMap<u32, usize> = HashMap::new();
    for f in 0..faces0 {
        count.clear();
        for &l in &labels[f * group..(f + 1) * group] {
            *count.entry(l).or_default() += 1;
        }
        let best = count
            .iter()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map_or(0, |(&l, _)| l);
        out.push(best);
    }
    out
}

fn mb(bytes: u64) -> f64 {
    bytes as f64 / 1e6
}

/// Runs the scale series.
pub fn run(args: Args) -> Result<()> {
    let mesh_path = args
        .mesh
        .clone()
        .unwrap_or_else(|| PathBuf::from("fixtures/plier.off"));
    let bin = match &args.bin {
        Some(b) => b.clone(),
        None => {
            let b = PathBuf::from("target/release/meshseg");
            if !b.exists() {
                eprintln!("building the release meshseg binary");
                let ok = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
                    .args([
                        "build",
                        "--release",
                        "-p",
                        "meshseg-cli",
                        "--bin",
                        "meshseg",
                    ])
                    .status()?
                    .success();
                if !ok {
                    bail!("cargo build --release -p meshseg-cli failed");
                }
            }
            b
        }
    };
    let stem = mesh_path
        .file_stem()
        .map_or_else(|| "mesh".into(), |s| s.to_string_lossy().into_owned());
    std::fs::create_dir_all(&args.out_dir)
        .with_context(|| format!("creating {}", args.out_dir.display()))?;
    let mut mesh = meshseg_mesh_core::io::read_mesh(&mesh_path)
        .with_context(|| format!("reading {}", mesh_path.display()))?;
    let faces0 = mesh.num_faces();
    let mut rows: Vec<Row> = Vec::new();
    let mut labels0: Vec<u32> = Vec::new();
    for level in 0..=args.levels {
        if level > 0 {
            mesh = subdivide(&mesh)?;
        }
        let file = args.out_dir.join(format!("{stem}-L{level}.off"));
        let seg = args.out_dir.join(format!("{stem}-L{level}.seg"));
        meshseg_mesh_core::io::write_mesh(&file, &mesh)
            .with_context(|| format!("writing {}", file.display()))?;
        eprintln!(
            "level {level}: {} faces, {} vertices: segmenting",
            mesh.num_faces(),
            mesh.num_vertices()
        );
        let segment = measure(
            Command::new(&bin)
                .arg("segment")
                .arg(&file)
                .arg("-o")
                .arg(&seg)
                .args(["--preset", &args.preset])
                .args(args.without.iter().flat_map(|w| ["--without", w.as_str()])),
        )?;
        eprintln!("level {level}: info");
        let info = measure(Command::new(&bin).arg("info").arg(&file))?;
        let labels = meshseg_mesh_core::read_seg(&seg, Some(mesh.num_faces()))
            .with_context(|| format!("reading {}", seg.display()))?;
        let mut distinct = labels.clone();
        distinct.sort_unstable();
        distinct.dedup();
        let back = map_back(&labels, level, faces0);
        if level == 0 {
            labels0 = back.clone();
        }
        let ri_error = meshseg_benchmark_eval::rand_index(&back, &labels0)?;
        rows.push(Row {
            level,
            faces: mesh.num_faces(),
            vertices: mesh.num_vertices(),
            segment,
            info,
            parts: distinct.len(),
            ri_error,
        });
        // Keep only the original's copy on disk: the subdivided files are large.
        if level > 0 && !args.keep {
            let _ = std::fs::remove_file(&file);
        }
    }
    let preset = match &args.without {
        Some(w) => format!("{} without {w}", args.preset),
        None => args.preset.clone(),
    };
    let md = table(&mesh_path, &preset, &rows);
    print!("{md}");
    let base = args.out_dir.join(&stem);
    write(&base.with_extension("md"), &md)?;
    write(&base.with_extension("csv"), &csv(&rows))?;
    write(&base.with_extension("svg"), &svg(&stem, &rows))?;
    eprintln!("wrote {}.{{md,csv,svg}}", base.display());
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

fn table(mesh: &Path, preset: &str, rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Scale series of `{}` (midpoint subdivision, preset {preset}):\n",
        mesh.display()
    );
    s.push_str(
        "| level | faces | vertices | segment s | segment MB | info s | info MB | time / info | memory / info | parts | RI error vs level 0 |\n",
    );
    s.push_str("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3} | {:.1} | {:.3} | {:.1} | {:.1} | {:.2} | {} | {:.4} |",
            r.level,
            r.faces,
            r.vertices,
            r.segment.seconds,
            mb(r.segment.max_rss_bytes),
            r.info.seconds,
            mb(r.info.max_rss_bytes),
            r.segment.seconds / r.info.seconds,
            r.segment.max_rss_bytes as f64 / r.info.max_rss_bytes as f64,
            r.parts,
            r.ri_error
        );
    }
    s
}

fn csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "level,faces,vertices,segment_s,segment_max_rss_bytes,info_s,info_max_rss_bytes,parts,ri_error\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{:.6},{},{:.6},{},{},{:.6}",
            r.level,
            r.faces,
            r.vertices,
            r.segment.seconds,
            r.segment.max_rss_bytes,
            r.info.seconds,
            r.info.max_rss_bytes,
            r.parts,
            r.ri_error
        );
    }
    s
}

/// Two log-log panels side by side: wall time and peak memory against faces, for
/// `meshseg segment` (solid) and `meshseg info` (dashed).
fn svg(stem: &str, rows: &[Row]) -> String {
    let (pw, ph, margin) = (360.0, 260.0, 60.0);
    let width = 2.0 * (pw + margin) + margin;
    let height = ph + 2.0 * margin;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">{stem}: meshseg segment (solid) and meshseg info (dashed) against faces</text>",
        width / 2.0
    );
    let xs: Vec<f64> = rows.iter().map(|r| r.faces as f64).collect();
    let panels: [(&str, Vec<f64>, Vec<f64>); 2] = [
        (
            "wall time (s)",
            rows.iter().map(|r| r.segment.seconds).collect(),
            rows.iter().map(|r| r.info.seconds).collect(),
        ),
        (
            "peak memory (MB)",
            rows.iter().map(|r| mb(r.segment.max_rss_bytes)).collect(),
            rows.iter().map(|r| mb(r.info.max_rss_bytes)).collect(),
        ),
    ];
    let log_range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min).max(1e-6);
        let hi = v.iter().copied().fold(0.0, f64::max).max(lo * 1.0001);
        (
            lo.log10().floor(),
            hi.log10().ceil().max(lo.log10().floor() + 1.0),
        )
    };
    let (x0, x1) = log_range(&xs);
    for (p, (name, seg, info)) in panels.iter().enumerate() {
        let left = margin + p as f64 * (pw + margin);
        let top = margin;
        let all: Vec<f64> = seg.iter().chain(info).copied().collect();
        let (y0, y1) = log_range(&all);
        let px = |x: f64| left + (x.max(1e-9).log10() - x0) / (x1 - x0) * pw;
        let py = |y: f64| top + ph - (y.max(1e-9).log10() - y0) / (y1 - y0) * ph;
        let _ = writeln!(
            s,
            "<rect x=\"{left}\" y=\"{top}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#888\"/>"
        );
        for e in x0 as i32..=x1 as i32 {
            let x = px(10f64.powi(e));
            let _ = writeln!(
                s,
                "<line x1=\"{x:.1}\" y1=\"{top}\" x2=\"{x:.1}\" y2=\"{}\" stroke=\"#eee\"/><text x=\"{x:.1}\" y=\"{}\" text-anchor=\"middle\">1e{e}</text>",
                top + ph,
                top + ph + 16.0
            );
        }
        for e in y0 as i32..=y1 as i32 {
            let y = py(10f64.powi(e));
            let _ = writeln!(
                s,
                "<line x1=\"{left}\" y1=\"{y:.1}\" x2=\"{}\" y2=\"{y:.1}\" stroke=\"#eee\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">1e{e}</text>",
                left + pw,
                left - 4.0,
                y + 4.0
            );
        }
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">faces</text><text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{name}</text>",
            left + pw / 2.0,
            top + ph + 34.0,
            left + pw / 2.0,
            top - 8.0
        );
        for (vals, dash, colour) in [(seg, "", "#c0392b"), (info, "6,4", "#2c3e50")] {
            let pts: Vec<String> = xs
                .iter()
                .zip(vals.iter())
                .map(|(&x, &y)| format!("{:.1},{:.1}", px(x), py(y)))
                .collect();
            let _ = writeln!(
                s,
                "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\" stroke-dasharray=\"{dash}\"/>",
                pts.join(" ")
            );
            for (&x, &y) in xs.iter().zip(vals.iter()) {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3\" fill=\"{colour}\"/>",
                    px(x),
                    py(y)
                );
            }
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subdivision_keeps_the_surface_and_maps_back() {
        let m = TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
        .unwrap();
        let s1 = subdivide(&m).unwrap();
        let s2 = subdivide(&s1).unwrap();
        assert_eq!(s1.num_faces(), 16);
        // A closed mesh: V - E + F = 2 with E = 3F/2.
        assert_eq!(s1.num_vertices(), 4 + 6);
        assert_eq!(s2.num_faces(), 64);
        assert_eq!(
            s2.num_vertices() + s2.num_faces() - 3 * s2.num_faces() / 2,
            2
        );
        // Every child lies in its level-0 parent's plane, and the total area is unchanged.
        let area = |m: &TriMesh| -> f64 {
            m.faces()
                .iter()
                .map(|&[a, b, c]| {
                    let p = m.positions();
                    (p[b as usize] - p[a as usize])
                        .cross(p[c as usize] - p[a as usize])
                        .length()
                        / 2.0
                })
                .sum()
        };
        assert!((area(&m) - area(&s2)).abs() < 1e-12);
        for (g, tri) in s2.faces().iter().enumerate() {
            let [a, b, c] = m.faces()[g >> 4];
            let p = m.positions();
            let n = (p[b as usize] - p[a as usize]).cross(p[c as usize] - p[a as usize]);
            for &v in tri {
                let d = (s2.positions()[v as usize] - p[a as usize]).dot(n);
                assert!(d.abs() < 1e-12, "face {g} leaves its parent's plane");
            }
        }
        // Labels constant on each parent map back to the parent's label.
        let labels: Vec<u32> = (0..64).map(|g| (g >> 4) as u32 * 7).collect();
        assert_eq!(map_back(&labels, 2, 4), vec![0, 7, 14, 21]);
        // Majority, ties to the smaller label.
        let mut l1 = vec![5u32, 5, 3, 3, 1, 1, 1, 2];
        assert_eq!(map_back(&l1, 1, 2), vec![3, 1]);
        l1[2] = 5;
        assert_eq!(map_back(&l1, 1, 2), vec![5, 1]);
    }
}
