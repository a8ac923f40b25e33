//! On the benchmark's development half (skipped without the data): each plier has two handle
//! ends and two jaw ends, so four feature points.

mod common;

use meshseg_mds_features::{FeatureOptions, feature_points};
use meshseg_mesh_core::{Topology, read_mesh};

#[test]
fn pliers_have_four_ends() {
    let Some(dir) = test_meshes::psb_or_skip("pliers_have_four_ends") else {
        return;
    };
    let mut checked = 0;
    for id in 201..=220 {
        let path = dir.join("off").join(format!("{id}.off"));
        if !path.exists() {
            continue;
        }
        let mesh = read_mesh(&path).unwrap();
        let topo = Topology::new(&mesh).unwrap();
        let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
        assert_eq!(f.points.len(), 4, "plier {id}: {:?}", f.vertices());
        checked += 1;
    }
    // The development half holds the first 10 pliers (201-210), the whole benchmark 20: a
    // folder where none of them is found must not pass.
    assert!(checked >= 10, "only {checked} pliers in {}", dir.display());
}
