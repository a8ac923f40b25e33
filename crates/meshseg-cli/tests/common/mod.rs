//! Plumbing shared by the `meshseg` command-line tests: running the binary, checking how a
//! run ended, fixture paths and small input files.
//!
//! Each test binary compiles this module on its own and uses only a subset of it, so the
//! helpers one binary leaves unused must not warn.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// One command-line argument: a string, a path, anything a [`Command`] takes (`&"-o"`,
/// `&path`).
pub type Arg<'a> = &'a dyn AsRef<OsStr>;

/// Runs `meshseg <subcommand> <args>…` and returns how it ended.
pub fn run(subcommand: &str, args: &[Arg]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_meshseg"))
        .arg(subcommand)
        .args(args)
        .output()
        .unwrap()
}

/// [`run`], asserting that it succeeded (showing its stderr if not).
pub fn run_ok(subcommand: &str, args: &[Arg]) -> Output {
    let out = run(subcommand, args);
    assert_ok(&out);
    out
}

/// Asserts that a run succeeded, showing its stderr if not.
pub fn assert_ok(out: &Output) {
    assert!(out.status.success(), "{}", stderr(out));
}

/// Asserts that a run failed (exited non-zero) and that its stderr names every one of
/// `needles`.
pub fn assert_fails_with(out: &Output, needles: &[&str]) {
    assert!(
        !out.status.success(),
        "expected a failure; stdout: {:?}, stderr: {:?}",
        String::from_utf8_lossy(&out.stdout),
        stderr(out)
    );
    let err = stderr(out);
    for n in needles {
        assert!(err.contains(n), "{n:?} not in {err:?}");
    }
}

/// A run's stderr as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `fixtures/<name>` at the workspace root.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name)
}

/// Writes `text` to `dir/name` and returns that path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}
