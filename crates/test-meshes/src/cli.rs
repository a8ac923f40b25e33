//! Running a command-line binary in a test and checking how it ended: the plumbing of the
//! `meshseg` binary's tests (`crates/meshseg-cli/tests`, which run `CARGO_BIN_EXE_meshseg`)
//! and of the workspace's end-to-end tests (`tests/`, which build the binary themselves).

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// One command-line argument: a string, a path, anything a [`Command`] takes (`&"-o"`,
/// `&path`).
pub type Arg<'a> = &'a dyn AsRef<OsStr>;

/// Runs `<bin> <subcommand> <args>…` and returns how it ended.
///
/// # Panics
/// When the binary cannot be started.
pub fn run(bin: &Path, subcommand: &str, args: &[Arg]) -> Output {
    Command::new(bin)
        .arg(subcommand)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{} cannot be run: {e}", bin.display()))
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

/// Writes `text` to `dir/name` and returns that path.
///
/// # Panics
/// When the file cannot be written.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}
