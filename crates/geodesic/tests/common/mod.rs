//! Test meshes with analytic geodesic distances: the shapes come from `test-meshes`; the exact
//! distances on them are here.
#![allow(dead_code)]

use meshseg_mesh_core::{DVec3, Topology, TriMesh};

#[allow(unused_imports)] // Each test file uses a different subset.
pub use test_meshes::{Rng, flat_irregular, icosphere, jittered_sphere};

/// An open cylinder of radius 1 around the z axis, `z` in [0, height], with `around`
/// segments and `rows` rows of triangles (see `test_meshes::open_cylinder`).
pub fn cylinder(around: usize, rows: usize, height: f64) -> TriMesh {
    test_meshes::open_cylinder(around, rows, height)
}

/// Great-circle distance on the unit sphere.
pub fn great_circle(a: DVec3, b: DVec3) -> f64 {
    a.normalize().dot(b.normalize()).clamp(-1.0, 1.0).acos()
}

/// Geodesic distance on the unit cylinder between two points on it.
pub fn cylinder_distance(a: DVec3, b: DVec3) -> f64 {
    let da = (a.y.atan2(a.x) - b.y.atan2(b.x)).rem_euclid(2.0 * std::f64::consts::PI);
    let da = da.min(2.0 * std::f64::consts::PI - da);
    (da * da + (a.z - b.z) * (a.z - b.z)).sqrt()
}

/// Mean and maximum absolute error over all vertices, divided by the largest exact distance.
pub fn errors(d: &[f64], exact: &[f64]) -> (f64, f64) {
    let dmax = exact.iter().cloned().fold(0.0, f64::max);
    let mut sum = 0.0;
    let mut max: f64 = 0.0;
    for (a, b) in d.iter().zip(exact) {
        let e = (a - b).abs();
        sum += e;
        max = max.max(e);
    }
    (sum / d.len() as f64 / dmax, max / dmax)
}

pub fn topo(m: &TriMesh) -> Topology {
    Topology::new(m).unwrap()
}
