//! Every benchmark mesh in `$PSB_DIR/off` (default `../shared/psb/off` beside the workspace)
//! loads as one closed, edge-manifold component with the face count of its header.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use meshseg_mesh_core::Topology;
use meshseg_mesh_core::io::{ReadOptions, read_mesh_with};

/// The meshes' folder: `off/`, or `data/off/` in the archive as distributed.
fn psb_off_dir(test: &str) -> Option<PathBuf> {
    let root = test_meshes::psb_or_skip(test)?;
    Some(if root.join("off").is_dir() {
        root.join("off")
    } else {
        root.join("data/off")
    })
}

/// The face count of an OFF header (`OFF` then `nv nf ne`), read independently of the parser.
fn header_faces(path: &Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let mut words = text
        .lines()
        .map(|l| l.split('#').next().unwrap())
        .flat_map(str::split_whitespace);
    assert_eq!(words.next(), Some("OFF"), "{}", path.display());
    words.next().unwrap();
    words.next().unwrap().parse().unwrap()
}

fn check(path: &Path) -> Result<(), String> {
    let name = path.display();
    let (mesh, report) = read_mesh_with(path, &ReadOptions::DEFAULT).map_err(|e| e.to_string())?;
    let nf = header_faces(path);
    if report.polygons != nf || mesh.num_faces() != nf {
        return Err(format!(
            "{name}: header says {nf} faces, read {} polygons / {} triangles",
            report.polygons,
            mesh.num_faces()
        ));
    }
    let topo = Topology::new(&mesh).map_err(|e| format!("{name}: {e}"))?;
    if !topo.is_closed() {
        return Err(format!(
            "{name}: {} boundary edges",
            topo.boundary_edges().len()
        ));
    }
    if topo.num_components() != 1 {
        return Err(format!("{name}: {} components", topo.num_components()));
    }
    Ok(())
}

#[test]
fn every_psb_mesh_is_one_closed_manifold_component() {
    let Some(dir) = psb_off_dir("every_psb_mesh_is_one_closed_manifold_component") else {
        return;
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "off"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{} has no .off files", dir.display());
    // Two workers pulling from a shared queue (the files are independent).
    let queue = Mutex::new(files.iter());
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let Some(p) = queue.lock().unwrap().next() else {
                        break;
                    };
                    if let Err(e) = check(p) {
                        failures.lock().unwrap().push(e);
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(
        failures.is_empty(),
        "{} meshes failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!(
        "checked {} benchmark meshes in {}",
        files.len(),
        dir.display()
    );
}
