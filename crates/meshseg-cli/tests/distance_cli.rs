//! `meshseg distance` end to end: values, methods, several sources, unreachable vertices,
//! errors, atomic output.

mod common;

use std::process::Output;

use common::{assert_fails_with, assert_ok, run, run_ok, write};

/// A unit square of two triangles (v0..v3) and a separate triangle (v4..v6).
const OFF: &str = "OFF\n7 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n\
3 0 1 2\n3 0 2 3\n3 4 5 6\n";

fn values(out: &Output) -> Vec<f64> {
    assert_ok(out);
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
    let m = write(dir.path(), "m.off", OFF);
    let m = m.to_str().unwrap();
    let d = values(&run("distance", &[&m, &"--source", &"0"]));
    assert_eq!(d.len(), 7);
    assert_eq!(d[0], 0.0);
    assert!((d[1] - 1.0).abs() < 1e-6 && (d[3] - 1.0).abs() < 1e-6);
    assert!((d[2] - 2f64.sqrt()).abs() < 1e-6);
    assert!(d[4..].iter().all(|x| x.is_infinite()));
    let text = String::from_utf8(run("distance", &[&m, &"--source", &"0"]).stdout).unwrap();
    assert!(text.ends_with("inf\ninf\ninf\n"), "{text}");
    // Dijkstra along edges; two sources.
    let d = values(&run(
        "distance",
        &[
            &m,
            &"--source",
            &"1",
            &"--source",
            &"5",
            &"--method",
            &"dijkstra",
        ],
    ));
    assert_eq!(d[1], 0.0);
    assert_eq!(d[5], 0.0);
    assert_eq!(d[4], 1.0);
    assert_eq!(d[3], 2.0); // along two edges: there is no edge 1-3
}

#[test]
fn output_file_and_errors() {
    let dir = tempfile::tempdir().unwrap();
    let m = write(dir.path(), "m.off", OFF);
    let ms = m.to_str().unwrap();
    let out = dir.path().join("d.txt");
    let o = run_ok(
        "distance",
        &[&ms, &"--source", &"2", &"-o", &out.to_str().unwrap()],
    );
    assert!(o.stdout.is_empty());
    assert_eq!(std::fs::read_to_string(&out).unwrap().lines().count(), 7);
    // An out-of-range source names the id, fails, and leaves no file behind.
    let bad = dir.path().join("bad.txt");
    let o = run(
        "distance",
        &[&ms, &"--source", &"7", &"-o", &bad.to_str().unwrap()],
    );
    assert_fails_with(&o, &["source vertex 7", "7 vertices"]);
    assert!(!bad.exists());
    // A missing mesh names the file.
    let o = run("distance", &[&"/nonexistent/x.off", &"--source", &"0"]);
    assert_fails_with(&o, &["/nonexistent/x.off"]);
    // No leftover temporary files.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}
