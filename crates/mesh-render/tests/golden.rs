//! Golden-image tests: every `tests/golden/<name>.png` must equal a fresh render of
//! `fixtures/<name>.off` coloured by `fixtures/<name>.seg` (default options, the three standard
//! views, at the golden image's own size), pixel for pixel.
//!
//! Tolerance: none (exact RGB equality). Coverage is integer-exact and the standard views use
//! exact angles, so only a deliberate change of the renderer changes pixels. Regenerate with
//! `cargo xtask golden` (and look at the pictures); `cargo xtask golden --check` lists stale ones.

use std::path::Path;

use meshseg_mesh_core::{read_mesh, read_seg};
use meshseg_mesh_render::{Overlay, RenderOptions, RgbImage, View, render};

#[test]
fn golden_images_match_fresh_renders() {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let golden = crate_dir.join("tests/golden");
    let fixtures = crate_dir.join("../../fixtures");
    // The fixtures are committed: a missing folder is a failure, not a skip.
    assert!(fixtures.is_dir(), "{} is missing", fixtures.display());
    let mut names: Vec<String> = std::fs::read_dir(&golden)
        .expect("tests/golden exists")
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(
        names.len() >= 5,
        "expected the golden images, found {names:?}"
    );
    let mut failures = Vec::new();
    for name in &names {
        let want = RgbImage::from_png(&std::fs::read(golden.join(format!("{name}.png"))).unwrap())
            .unwrap();
        let mesh_path = fixtures.join(format!("{name}.off"));
        let mesh = read_mesh(&mesh_path).unwrap_or_else(|e| panic!("{e}"));
        let labels = read_seg(mesh_path.with_extension("seg"), Some(mesh.num_faces())).unwrap();
        let opts = RenderOptions::DEFAULT.with_size(want.width(), want.height());
        let got = render(
            &mesh,
            Some(&labels),
            &Overlay::default(),
            &View::standard(3),
            &opts,
        )
        .unwrap();
        if got != want {
            let diff = got.max_channel_diff(&want).unwrap();
            let n = got
                .as_raw()
                .chunks_exact(3)
                .zip(want.as_raw().chunks_exact(3))
                .filter(|(a, b)| a != b)
                .count();
            failures.push(format!(
                "{name}: {n} pixels differ (max channel difference {diff})"
            ));
        }
        // Sanity: the picture is not blank and shows more than the body colour.
        let distinct: std::collections::BTreeSet<&[u8]> = want.as_raw().chunks_exact(3).collect();
        assert!(
            distinct.len() > 20,
            "{name}: only {} colours",
            distinct.len()
        );
    }
    assert!(
        failures.is_empty(),
        "stale golden images (run `cargo xtask golden`, look at them, commit):\n{}",
        failures.join("\n")
    );
}
