//! Shared pieces of meshseg's tests (a dev-only crate, never published):
//!
//! - [`shapes`]: generated test meshes (icospheres, cylinders, a cone, a grid, surfaces of
//!   revolution, a starfish), each deterministic;
//! - [`psb`]: where the Princeton Segmentation Benchmark is (`$PSB_DIR`, else `../shared/psb`
//!   beside the workspace), and what a test does when it is not there;
//! - [`fixture`] and [`workspace_root`]: the committed files of `fixtures/`;
//! - [`cli`]: running a command-line binary and checking how it ended.
//!
//! ```
//! let sphere = test_meshes::icosphere(1);
//! assert_eq!(sphere.num_faces(), 80);
//! ```
//!
//! # Who may use it
//! The crate depends on `mesh-core` (its shapes are `meshseg_mesh_core::TriMesh`es). A crate's
//! integration tests (`tests/*.rs`) and benches link the same `mesh-core` library as this
//! crate does, so every crate may dev-depend on it, `mesh-core` included. Unit tests inside
//! `mesh-core/src` may not: there `mesh-core` is compiled a second time as the test harness,
//! and its `TriMesh` is a different type from the one this crate returns. Those unit tests
//! keep their own small meshes.

pub mod cli;
pub mod psb;
pub mod shapes;

pub use psb::{psb_dir, psb_or_skip};
pub use shapes::*;

use std::path::PathBuf;

/// The workspace root (two folders above this crate).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The committed file `fixtures/<name>`. Panics when it is missing: a committed file is never
/// skipped.
pub fn fixture(name: &str) -> PathBuf {
    let p = workspace_root().join("fixtures").join(name);
    assert!(
        p.is_file(),
        "committed fixture {} is missing (run `cargo xtask fixtures`)",
        p.display()
    );
    p
}

/// Headless Chromium on `PATH`, if any (the browser tests skip without it).
pub fn chromium() -> Option<PathBuf> {
    find_chromium()
}

/// [`chromium`] for a test that needs it: `None` (the test skips, saying so) when there is
/// none, but a panic under `MESHSEG_REQUIRE_CHROMIUM=1`, which `.ci/run` sets after installing
/// Chromium, so that a browser test in CI cannot pass by skipping.
///
/// # Panics
/// Under `MESHSEG_REQUIRE_CHROMIUM=1` without Chromium on `PATH`.
pub fn chromium_or_skip(test: &str) -> Option<PathBuf> {
    let exe = find_chromium();
    if exe.is_none() {
        if std::env::var_os("MESHSEG_REQUIRE_CHROMIUM").is_some_and(|v| v == "1") {
            panic!("{test}: MESHSEG_REQUIRE_CHROMIUM=1 but no chromium on PATH");
        }
        eprintln!("skipping {test}: no chromium on PATH (apt-get install -y chromium)");
    }
    exe
}

fn find_chromium() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|n| {
            std::env::split_paths(&path)
                .map(|d| d.join(n))
                .find(|p| p.is_file())
        })
}

/// The flags the viewer tests run headless Chromium with: no sandbox (root), none of its
/// network services (this machine's network is closed), WebGL through Chromium's software GL,
/// 10 s of virtual time for the page to draw. Add `--user-data-dir` (a fresh profile) and the
/// test's own flags.
pub const HEADLESS_FLAGS: &[&str] = &[
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-gl=angle",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--virtual-time-budget=10000",
];
