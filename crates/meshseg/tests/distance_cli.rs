//! `meshseg distance` end to end: values, methods, several sources, unreachable vertices,
//! errors, atomic output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A unit square of two triangles (v0..v3) and a separate triangle (v4..v6).
const OFF: &str = "OFF\n7 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n\
3 0 1 2\n3 0 2 3\n3 4 5 6\n";

fn mesh(dir: &Path) -> PathBuf {
    let p = dir.join("m.off");
    std::fs::write(&p, OFF).unwrap();
    p
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_meshseg"))
        .arg("distance")
        .args(args)
        .output()
        .unwrap()
}

fn values(out: &Output) -> Vec<f64> {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            if l == "inf" {
                f64::INFINITY
            } else {
                l.parse().unwrap()
            }
        })
        .collect()
}

#[test]
fn distances_per_vertex() {
    let dir = tempfile::tempdir().unwrap();
    let m = mesh(dir.path());
    let m = m.to_str().unwrap();
    let d = values(&run(&[m, "--source", "0"]));
    assert_eq!(d.len(), 7);
    assert_eq!(d[0], 0.0);
    assert!((d[1] - 1.0).abs() < 1e-6 && (d[3] - 1.0).abs() < 1e-6);
    assert!((d[2] - 2f64.sqrt()).abs() < 1e-6);
    assert!(d[4..].iter().all(|x| x.is_infinite()));
    let text = String::from_utf8(run(&[m, "--source", "0"]).stdout).unwrap();
    assert!(text.ends_with("inf\ninf\ninf\n"), "{text}");
    // Dijkstra along edges; two sources.
    let d = values(&run(&[
        m, "--source", "1", "--source", "5", "--method", "dijkstra",
    ]));
    assert_eq!(d[1], 0.0);
    assert_eq!(d[5], 0.0);
    assert_eq!(d[4], 1.0);
    assert_eq!(d[3], 2.0); // along two edges: there is no edge 1-3
}

#[test]
fn output_file_and_errors() {
    let dir = tempfile::tempdir().unwrap();
    let m = mesh(dir.path());
    let ms = m.to_str().unwrap();
    let out = dir.path().join("d.txt");
    let o = run(&[ms, "--source", "2", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.stdout.is_empty());
    assert_eq!(std::fs::read_to_string(&out).unwrap().lines().count(), 7);
    // An out-of-range source names the id, fails, and leaves no file behind.
    let bad = dir.path().join("bad.txt");
    let o = run(&[ms, "--source", "7", "-o", bad.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("source vertex 7") && err.contains("7 vertices"),
        "{err}"
    );
    assert!(!bad.exists());
    // A missing mesh names the file.
    let o = run(&["/nonexistent/x.off", "--source", "0"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/x.off"));
    // No leftover temporary files.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}
