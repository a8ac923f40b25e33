//! Topology invariants on the generated fixtures (`fixtures/*.off`, from `cargo xtask
//! fixtures`), from what each shape is rather than from the generator's manifest: the closed
//! shapes have two faces on every edge, one component and the Euler characteristic of their
//! genus (2 for genus 0, 0 for the mug, whose handle makes a ring, -2 for the vase with two
//! handles); `two-starfish` is two such
//! components (χ = 4); `open-cup` is the mug without a lid: genus 1 with one boundary loop (χ = 2 - 2·1 - 1 = -1).

use std::path::{Path, PathBuf};

use meshseg_mesh_core::{EdgeId, Topology, read_mesh};

#[test]
fn closed_fixtures_have_the_expected_topology() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    // The fixtures are committed: a missing folder or an empty one is a failure, not a skip.
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "off"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 10,
        "only {} fixtures in {}",
        files.len(),
        dir.display()
    );
    for p in &files {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        let mesh = read_mesh(p).unwrap();
        let topo = Topology::new(&mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            topo.inconsistent_edges().is_empty(),
            "{name}: inconsistent orientation"
        );
        let (components, loops, chi) = if name.starts_with("open-cup") {
            (1, 1, -1)
        } else if name.starts_with("two-starfish") {
            (2, 0, 4)
        } else if name.starts_with("mug") {
            (1, 0, 0)
        } else if name.starts_with("vase") {
            // Two handles: genus 2.
            (1, 0, -2)
        } else {
            (1, 0, 2)
        };
        if loops == 0 {
            for e in 0..topo.num_edges() {
                let [a, b] = topo.edge_faces(EdgeId::new(e));
                assert!(
                    a.is_some() && b.is_some() && a != b,
                    "{name}: edge {e} has faces {a:?} {b:?}"
                );
            }
        }
        assert_eq!(topo.boundary_loops().len(), loops, "{name}");
        assert_eq!(topo.num_components(), components, "{name}");
        assert_eq!(topo.euler_characteristic(), chi, "{name}");
        let report = meshseg_mesh_core::validate(&mesh);
        assert!(
            report.degenerate_faces().is_empty(),
            "{name}: degenerate faces"
        );
        assert_eq!(report.duplicate_faces(), 0, "{name}");
    }
    eprintln!("checked {} fixtures", files.len());
}
