//! Plumbing shared by the `meshseg` command-line tests: running this package's binary
//! (`CARGO_BIN_EXE_meshseg`), fixture paths; how a run ended and small input files are
//! checked and written by [`test_meshes::cli`] (shared with the workspace's `tests/`).
//!
//! Each test binary compiles this module on its own and uses only a subset of it, so the
//! helpers one binary leaves unused must not warn.
#![allow(dead_code, unused_imports)]

use std::path::{Path, PathBuf};
use std::process::Output;

pub use test_meshes::cli::{Arg, assert_fails_with, assert_ok, stderr, write};

/// Runs `meshseg <subcommand> <args>…` and returns how it ended.
pub fn run(subcommand: &str, args: &[Arg]) -> Output {
    test_meshes::cli::run(Path::new(env!("CARGO_BIN_EXE_meshseg")), subcommand, args)
}

/// [`run`], asserting that it succeeded (showing its stderr if not).
pub fn run_ok(subcommand: &str, args: &[Arg]) -> Output {
    let out = run(subcommand, args);
    assert_ok(&out);
    out
}

/// `fixtures/<name>` at the workspace root.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}
