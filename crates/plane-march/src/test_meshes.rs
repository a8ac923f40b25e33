//! Small generated meshes for the unit tests.

use meshseg_mesh_core::{DVec3, TriMesh};
use std::f64::consts::TAU;

/// A closed cylinder of radius `r` from z = 0 to z = `h`: `seg` segments, `rings + 1` vertex
/// rings at `z = h k / rings`, and a fan cap at each end.
pub fn cylinder(r: f64, h: f64, seg: usize, rings: usize) -> TriMesh {
    let mut p = Vec::new();
    for k in 0..=rings {
        let z = h * k as f64 / rings as f64;
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(DVec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let bottom = p.len() as u32;
    p.push(DVec3::new(0.0, 0.0, 0.0));
    let top = p.len() as u32;
    p.push(DVec3::new(0.0, 0.0, h));
    let id = |k: usize, i: usize| (k * seg + i % seg) as u32;
    let mut f = Vec::new();
    for k in 0..rings {
        for i in 0..seg {
            f.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            f.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    for i in 0..seg {
        f.push([bottom, id(0, i + 1), id(0, i)]);
        f.push([top, id(rings, i), id(rings, i + 1)]);
    }
    TriMesh::new(p, f).unwrap()
}

/// A closed cone: base radius `r` at z = 0, apex at z = `h`, `rings` bands.
pub fn cone(r: f64, h: f64, seg: usize, rings: usize) -> TriMesh {
    let mut p = Vec::new();
    for k in 0..rings {
        let s = k as f64 / rings as f64;
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(DVec3::new(
                r * (1.0 - s) * a.cos(),
                r * (1.0 - s) * a.sin(),
                h * s,
            ));
        }
    }
    let apex = p.len() as u32;
    p.push(DVec3::new(0.0, 0.0, h));
    let bottom = p.len() as u32;
    p.push(DVec3::ZERO);
    let id = |k: usize, i: usize| (k * seg + i % seg) as u32;
    let mut f = Vec::new();
    for k in 0..rings - 1 {
        for i in 0..seg {
            f.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            f.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    for i in 0..seg {
        f.push([id(rings - 1, i), id(rings - 1, i + 1), apex]);
        f.push([bottom, id(0, i + 1), id(0, i)]);
    }
    TriMesh::new(p, f).unwrap()
}

/// A flat `nx` by `ny` grid over the unit square (z = 0), two triangles per cell.
pub fn grid(nx: usize, ny: usize) -> TriMesh {
    let mut p = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            p.push(DVec3::new(i as f64 / nx as f64, j as f64 / ny as f64, 0.0));
        }
    }
    let id = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    let mut f = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriMesh::new(p, f).unwrap()
}
