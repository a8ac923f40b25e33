//! Plumbing shared by the workspace's end-to-end tests (`tests/tests/*.rs`): where the
//! workspace and its fixtures are, running the `meshseg` binary, checking how a run ended, and
//! the workspace's manifests as `cargo metadata` reads them. How a run ended is checked by
//! [`test_meshes::cli`], which the command line's own tests share.
//!
//! The binary belongs to another package (`meshseg-cli`), so Cargo does not hand its path to
//! these tests as it does to the CLI's own (`CARGO_BIN_EXE_meshseg`). [`meshseg_bin`] builds it
//! once per test process with the Cargo that runs the tests, in the same target folder and
//! profile, so that the tests always run the binary of the code under test; `MESHSEG_BIN`
//! names a binary to use instead.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

pub use test_meshes::cli::{Arg, assert_fails_with, assert_ok, stderr};

/// The workspace's root folder.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the tests package is one folder below the workspace root")
        .to_path_buf()
}

/// `fixtures/<name>` at the workspace root.
pub fn fixture(name: &str) -> PathBuf {
    workspace_root().join("fixtures").join(name)
}

/// The Cargo that runs the tests (`$CARGO`), else `cargo` on the path.
fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// The `meshseg` binary: `$MESHSEG_BIN` if set, else built by `cargo build -p meshseg-cli` in
/// the target folder and profile of the running test (once per test process).
///
/// # Panics
/// When the build fails (with Cargo's output), as a test should.
pub fn meshseg_bin() -> &'static Path {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        if let Some(bin) = std::env::var_os("MESHSEG_BIN") {
            return PathBuf::from(bin);
        }
        // The test runs as <target>/<profile>/deps/<test>-<hash>.
        let exe = std::env::current_exe().expect("the test binary's path");
        let profile_dir = exe
            .parent()
            .and_then(Path::parent)
            .expect("the test binary is in <target>/<profile>/deps");
        let target = profile_dir.parent().expect("<target>/<profile>");
        let profile = profile_dir
            .file_name()
            .and_then(OsStr::to_str)
            .expect("a profile folder name");
        let profile = if profile == "debug" { "dev" } else { profile };
        let out = cargo()
            .current_dir(workspace_root())
            .args(["build", "--quiet", "-p", "meshseg-cli", "--bin", "meshseg"])
            .args(["--profile", profile])
            .arg("--target-dir")
            .arg(target)
            .output()
            .expect("cargo runs");
        assert!(
            out.status.success(),
            "cargo build -p meshseg-cli failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let bin = profile_dir.join(format!("meshseg{}", std::env::consts::EXE_SUFFIX));
        assert!(bin.is_file(), "{} was not built", bin.display());
        bin
    })
}

/// Runs `meshseg <subcommand> <args>…` and returns how it ended.
pub fn run(subcommand: &str, args: &[Arg]) -> Output {
    test_meshes::cli::run(meshseg_bin(), subcommand, args)
}

/// [`run`], asserting that it succeeded (showing its stderr if not).
pub fn run_ok(subcommand: &str, args: &[Arg]) -> Output {
    let out = run(subcommand, args);
    assert_ok(&out);
    out
}

/// The workspace's manifests as `cargo metadata --no-deps` reads them (the JSON of format
/// version 1: `packages`, each with `name`, `manifest_path`, `targets` and `dependencies`).
///
/// # Panics
/// When Cargo fails or prints something that is not JSON.
pub fn workspace_metadata() -> serde_json::Value {
    let out = cargo()
        .current_dir(workspace_root())
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo metadata failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}
