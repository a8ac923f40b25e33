//! The generated fixtures (`fixtures/`, `cargo xtask fixtures`): one feature point per part
//! tip of the manifest, for every pose, tessellation and noise variant; none on the sphere.

mod common;

use std::path::PathBuf;

use meshseg_mds_features::{FeatureOptions, feature_points};
use meshseg_mesh_core::{Topology, VertexId, read_mesh};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// Tolerance for "at the tip": a fraction of the square root of the area (about 2 to 5 mean
/// edge lengths on the fixtures).
const TIP_TOLERANCE: f64 = 0.06;

/// Checks every manifest mesh of the given shapes with `options`; returns the worst distance
/// from a tip to its feature point, relative to sqrt(area).
fn check_shapes(shapes: &[&str], options: &FeatureOptions) -> f64 {
    let manifest: serde_json::Value = serde_json::from_slice(
        &std::fs::read(fixtures().join("manifest.json")).expect("fixtures/manifest.json"),
    )
    .expect("manifest JSON");
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for m in manifest["meshes"].as_array().expect("meshes") {
        let shape = m["shape"].as_str().unwrap();
        if !shapes.contains(&shape) {
            continue;
        }
        let name = m["mesh"].as_str().unwrap();
        let mesh = read_mesh(fixtures().join(name)).unwrap();
        let topo = Topology::new(&mesh).unwrap();
        let f = feature_points(&mesh, &topo, options).unwrap();
        let tips: Vec<u32> = m["parts"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|p| p["tip_vertex"].as_u64())
            .map(|t| t as u32)
            .collect();
        let found = f.vertices();
        assert_eq!(
            found.len(),
            tips.len(),
            "{name}: {} features {found:?} for {} tips {tips:?}",
            found.len(),
            tips.len()
        );
        let scale = mesh.total_area().sqrt();
        let mut used = vec![false; found.len()];
        for &t in &tips {
            let d = meshseg_geodesic::dijkstra(&mesh, &topo, &[VertexId(t)]);
            let (i, dist) = found
                .iter()
                .enumerate()
                .filter(|(i, _)| !used[*i])
                .map(|(i, v)| (i, d[v.to_usize()]))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            assert!(
                dist <= TIP_TOLERANCE * scale,
                "{name}: tip v#{t} is {:.3} sqrt(area) from the nearest feature {}",
                dist / scale,
                found[i]
            );
            used[i] = true;
            worst = worst.max(dist / scale);
        }
        checked += 1;
    }
    assert!(checked >= 5, "only {checked} fixture meshes of {shapes:?}");
    worst
}

#[test]
fn starfish_arms() {
    let w = check_shapes(&["starfish"], &FeatureOptions::DEFAULT);
    eprintln!("starfish: worst tip distance {w:.4} sqrt(area)");
}

#[test]
fn stick_figure_hands_feet_head() {
    let w = check_shapes(&["stick"], &FeatureOptions::DEFAULT);
    eprintln!("stick: worst tip distance {w:.4} sqrt(area)");
}

#[test]
fn plier_handles_and_jaw() {
    let w = check_shapes(&["plier"], &FeatureOptions::DEFAULT);
    eprintln!("plier: worst tip distance {w:.4} sqrt(area)");
}

#[test]
fn sphere_has_no_feature() {
    let mesh = read_mesh(fixtures().join("sphere.off")).unwrap();
    let topo = Topology::new(&mesh).unwrap();
    // The recommended prominence (0.025) is low enough to let the tessellation's ripples
    // through as weak points (the later stages find no part behind them); a prominence of 0.1
    // rejects them all.
    let strict = FeatureOptions::DEFAULT.with_min_protrusion(0.1);
    let f = feature_points(&mesh, &topo, &strict).unwrap();
    assert!(f.points.is_empty(), "{:?}", f.points);
    let weak = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
    assert!(
        weak.points.iter().all(|p| p.protrusion < 0.1),
        "{:?}",
        weak.points
    );
}
