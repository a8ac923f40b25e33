//! `cargo xtask golden`: regenerates the golden preview images that
//! `crates/mesh-render/tests/golden.rs` compares against; `--check` fails when a committed
//! image is stale, missing or not produced by any case.
//!
//! Each case renders `fixtures/<name>.off` coloured by `fixtures/<name>.seg` with
//! `RenderOptions::DEFAULT` and `View::standard(3)` at 128x96 into
//! `crates/mesh-render/tests/golden/<name>.png`. Images are compared by decoded pixels, exactly
//! (the renderer is integer-exact in coverage and uses exact angles for the standard views), so
//! a `png` crate upgrade that changes the compressed bytes does not make them stale.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use meshseg_mesh_core::io::write_atomic;
use meshseg_mesh_core::{read_mesh, read_seg};
use meshseg_mesh_render::{Overlay, RenderOptions, RgbImage, View, render};

/// The fixtures drawn (one of each shape; variants would add little).
pub const CASES: &[&str] = &[
    "starfish",
    "stick",
    "mug",
    "plier",
    "sphere",
    "open-cup",
    "two-starfish",
];

/// Golden image size.
pub const SIZE: (u32, u32) = (128, 96);

/// Arguments of `cargo xtask golden`.
#[derive(clap::Args)]
pub struct Args {
    /// Compare instead of writing: fail when any golden image differs, is missing or is extra.
    #[arg(long)]
    check: bool,
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace root")
        .to_path_buf()
}

/// The golden image folder.
pub fn golden_dir(root: &Path) -> PathBuf {
    root.join("crates/mesh-render/tests/golden")
}

/// Renders one case from the fixtures under `root`.
pub fn render_case(root: &Path, name: &str) -> Result<RgbImage> {
    let mesh_path = root.join("fixtures").join(format!("{name}.off"));
    let mesh = read_mesh(&mesh_path)?;
    let seg_path = mesh_path.with_extension("seg");
    let labels = read_seg(&seg_path, Some(mesh.num_faces()))?;
    let opts = RenderOptions::DEFAULT.with_size(SIZE.0, SIZE.1);
    render(
        &mesh,
        Some(&labels),
        &Overlay::default(),
        &View::standard(3),
        &opts,
    )
    .with_context(|| format!("rendering {}", mesh_path.display()))
}

pub fn run(args: Args) -> Result<()> {
    let root = root();
    let dir = golden_dir(&root);
    let mut problems = Vec::new();
    for name in CASES {
        let img = render_case(&root, name)?;
        let path = dir.join(format!("{name}.png"));
        if args.check {
            match std::fs::read(&path) {
                Err(_) => problems.push(format!("{}: missing", path.display())),
                Ok(bytes) => match RgbImage::from_png(&bytes) {
                    Err(e) => problems.push(format!("{}: {e}", path.display())),
                    Ok(old) if old != img => problems.push(format!(
                        "{}: stale (differs from a fresh render; max channel difference {})",
                        path.display(),
                        old.max_channel_diff(&img)
                            .map_or("n/a: other size".into(), |d| d.to_string())
                    )),
                    Ok(_) => {}
                },
            }
        } else {
            std::fs::create_dir_all(&dir)?;
            write_atomic(&path, |w| img.write_png(w).map_err(std::io::Error::other))?;
            eprintln!("wrote {}", path.display());
        }
    }
    if let Ok(entries) = std::fs::read_dir(&dir) {
        let mut extra: Vec<String> = entries
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
            .filter(|p| {
                let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("");
                !CASES.contains(&stem)
            })
            .map(|p| format!("{}: no case produces it (remove it)", p.display()))
            .collect();
        extra.sort();
        problems.extend(extra);
    }
    if !problems.is_empty() {
        for p in &problems {
            eprintln!("{p}");
        }
        bail!(
            "{} golden image problem(s); run `cargo xtask golden` to regenerate, then look at the pictures",
            problems.len()
        );
    }
    if args.check {
        eprintln!("{} golden images up to date", CASES.len());
    }
    Ok(())
}
