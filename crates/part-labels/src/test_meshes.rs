//! Small generated meshes for the unit tests.

use meshseg_mesh_core::{DVec3, TriMesh};
use std::f64::consts::TAU;

/// A closed surface of revolution of the profile `(r, z)` (first and last point on the
/// axis), `seg` segments around.
pub fn revolve(profile: &[(f64, f64)], seg: usize) -> TriMesh {
    let n = profile.len();
    let mut p = vec![DVec3::new(0.0, 0.0, profile[0].1)];
    for &(r, z) in &profile[1..n - 1] {
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(DVec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let top = p.len() as u32;
    p.push(DVec3::new(0.0, 0.0, profile[n - 1].1));
    let id = |k: usize, i: usize| (1 + k * seg + i % seg) as u32;
    let rings = n - 2;
    let mut f = Vec::new();
    for i in 0..seg {
        f.push([0, id(0, i + 1), id(0, i)]);
        f.push([top, id(rings - 1, i), id(rings - 1, i + 1)]);
    }
    for k in 0..rings - 1 {
        for i in 0..seg {
            f.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            f.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    TriMesh::new(p, f).unwrap()
}
