//! The benchmark data for tests.
//!
//! Tests that need the Princeton Segmentation Benchmark call [`psb_or_skip`]. When the data is
//! there it returns the folder. When it is not, the test skips (prints why and returns), unless
//! the environment sets [`REQUIRE_VAR`]`=1`: then it panics, naming the folders it looked in,
//! so that a run that is meant to have the data cannot pass without it. `.ci/run` sets the
//! variable when the data exists.

use std::path::{Path, PathBuf};

/// Set to `1` to make a missing benchmark fail the tests that need it.
pub const REQUIRE_VAR: &str = "MESHSEG_REQUIRE_PSB";

/// The folder searched when `$PSB_DIR` is not set: `../shared/psb` beside the workspace.
pub fn default_dir() -> PathBuf {
    crate::workspace_root().join("../shared/psb")
}

/// The folder to look in: `$PSB_DIR`, else [`default_dir`].
pub fn candidate() -> PathBuf {
    std::env::var_os("PSB_DIR").map_or_else(default_dir, PathBuf::from)
}

/// Whether `dir` holds benchmark meshes: `off/`, or `data/off/` (the archive as distributed).
fn has_meshes(dir: &Path) -> bool {
    dir.join("off").is_dir() || dir.join("data/off").is_dir()
}

/// The benchmark folder, if it is there.
pub fn psb_dir() -> Option<PathBuf> {
    let dir = candidate();
    has_meshes(&dir).then_some(dir)
}

/// Whether [`REQUIRE_VAR`] is set to `1`.
pub fn required() -> bool {
    std::env::var(REQUIRE_VAR).is_ok_and(|v| v.trim() == "1")
}

/// The benchmark folder for the test `test`; `None` (with a message on stderr) when it is
/// missing. Panics instead when [`REQUIRE_VAR`]`=1`.
pub fn psb_or_skip(test: &str) -> Option<PathBuf> {
    if let Some(dir) = psb_dir() {
        return Some(dir);
    }
    let looked = candidate();
    let msg = format!(
        "{test}: no benchmark data at {} (looked for off/ or data/off/; set PSB_DIR, or put \
         the data at ../shared/psb beside the workspace)",
        looked.display()
    );
    assert!(!required(), "{msg}; {REQUIRE_VAR}=1 requires it");
    eprintln!("SKIPPED {msg}");
    None
}
