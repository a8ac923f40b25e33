//! The pipeline on small generated meshes: no errors on odd inputs, deterministic output.

use meshseg::mesh::{DVec3, TriMesh};
use meshseg::{Params, SegmentError, segment};
use std::f64::consts::TAU;

/// A closed cylinder along z with fan caps.
fn cylinder(
    r: f64,
    h: f64,
    seg: usize,
    rings: usize,
    offset: DVec3,
) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for k in 0..=rings {
        let z = h * k as f64 / rings as f64;
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(offset + DVec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let bottom = p.len() as u32;
    p.push(offset);
    let top = p.len() as u32;
    p.push(offset + DVec3::new(0.0, 0.0, h));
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
    (p, f)
}

#[test]
fn empty_mesh_is_an_error() {
    let m = TriMesh::new(Vec::new(), Vec::new()).unwrap();
    assert!(matches!(
        segment(&m, &Params::DEFAULT),
        Err(SegmentError::EmptyMesh)
    ));
}

#[test]
fn two_components_and_open_meshes_segment() {
    let (mut p, mut f) = cylinder(1.0, 6.0, 24, 24, DVec3::ZERO);
    let (p2, f2) = cylinder(0.5, 3.0, 16, 12, DVec3::new(5.0, 0.0, 0.0));
    let n = p.len() as u32;
    p.extend(p2);
    f.extend(f2.iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    let m = TriMesh::new(p.clone(), f.clone()).unwrap();
    for params in [Params::PAPER, Params::DEFAULT] {
        let a = segment(&m, &params).unwrap();
        assert_eq!(a.labels.len(), m.num_faces());
        assert!(a.labels.iter().all(|&l| l < a.num_labels));
        let b = segment(&m, &params).unwrap();
        assert_eq!(a.labels, b.labels, "deterministic");
    }
    // Drop the caps of the first cylinder: an open tube.
    let open: Vec<[u32; 3]> = f
        .iter()
        .copied()
        .filter(|t| !(t.contains(&(n - 2)) || t.contains(&(n - 1))))
        .collect();
    let m = TriMesh::new(p, open).unwrap();
    let s = segment(&m, &Params::DEFAULT).unwrap();
    assert_eq!(s.labels.len(), m.num_faces());
}
