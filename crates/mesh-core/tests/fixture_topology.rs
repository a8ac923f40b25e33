//! Topology invariants on the generated closed fixtures (`fixtures/*.off`, from
//! `cargo xtask fixtures`): every edge has two faces, one component, and the Euler
//! characteristic of the surface's genus (2 for the genus-0 shapes, 0 for the mug, whose
//! handle makes a ring).

use std::path::{Path, PathBuf};

use mesh_core::{EdgeId, Topology, read_mesh};

#[test]
fn closed_fixtures_have_the_expected_topology() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.map(|e| e.unwrap().path())
                .filter(|p| p.extension().is_some_and(|e| e == "off"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    if files.is_empty() {
        eprintln!(
            "SKIPPED closed_fixtures_have_the_expected_topology: no fixtures/*.off yet \
             (run `cargo xtask fixtures`)"
        );
        return;
    }
    for p in &files {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        let mesh = read_mesh(p).unwrap();
        let topo = Topology::new(&mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
        for e in 0..topo.num_edges() {
            let [a, b] = topo.edge_faces(EdgeId::new(e));
            assert!(
                a.is_some() && b.is_some() && a != b,
                "{name}: edge {e} has faces {a:?} {b:?}"
            );
        }
        assert!(
            topo.inconsistent_edges().is_empty(),
            "{name}: inconsistent orientation"
        );
        assert_eq!(topo.num_components(), 1, "{name}");
        let want = if name.starts_with("mug") { 0 } else { 2 };
        assert_eq!(topo.euler_characteristic(), want, "{name}");
    }
    eprintln!("checked {} fixtures", files.len());
}
