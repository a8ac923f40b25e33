//! Synthetic test meshes: an icosphere, optionally pushed out along a few directions into arms.
#![allow(dead_code)] // Each test file uses a different subset.

use std::collections::HashMap;

use mesh_core::{DVec3, TriMesh};

/// A unit icosphere with `level` subdivisions (`10 * 4^level + 2` vertices).
pub fn icosphere(level: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut p: Vec<DVec3> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .iter()
    .map(|&a| DVec3::from_array(a).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut m = |a: u32, b: u32, p: &mut Vec<DVec3>| -> u32 {
            let k = (a.min(b), a.max(b));
            *mid.entry(k).or_insert_with(|| {
                p.push(((p[a as usize] + p[b as usize]) * 0.5).normalize());
                (p.len() - 1) as u32
            })
        };
        let mut nf = Vec::with_capacity(f.len() * 4);
        for &[a, b, c] in &f {
            let ab = m(a, b, &mut p);
            let bc = m(b, c, &mut p);
            let ca = m(c, a, &mut p);
            nf.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = nf;
    }
    (p, f)
}

/// The five arm directions of [`starfish`], in the xy-plane.
pub fn star_directions(arms: usize) -> Vec<DVec3> {
    (0..arms)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / arms as f64;
            DVec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect()
}

/// An icosphere with `arms` arms in the xy-plane: each vertex is pushed out radially by
/// `length * max(0, n·d)^12` for each arm direction `d`. Returns the mesh and, per arm, the
/// vertex at its tip (the one farthest along `d`).
pub fn starfish(level: u32, arms: usize, length: f64) -> (TriMesh, Vec<u32>) {
    let (p, f) = icosphere(level);
    let dirs = star_directions(arms);
    let q: Vec<DVec3> = p
        .iter()
        .map(|&n| {
            let push: f64 = dirs.iter().map(|d| n.dot(*d).max(0.0).powi(12)).sum();
            n * (1.0 + length * push)
        })
        .collect();
    let tips = dirs
        .iter()
        .map(|d| {
            (0..q.len())
                .max_by(|&i, &j| q[i].dot(*d).total_cmp(&q[j].dot(*d)))
                .unwrap() as u32
        })
        .collect();
    (TriMesh::new(q, f).unwrap(), tips)
}

/// Two meshes side by side as one mesh with two components (the second shifted by `offset`).
pub fn concat(a: &TriMesh, b: &TriMesh, offset: DVec3) -> TriMesh {
    let n = a.num_vertices() as u32;
    let mut p = a.positions().to_vec();
    p.extend(b.positions().iter().map(|&x| x + offset));
    let mut f = a.faces().to_vec();
    f.extend(b.faces().iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    TriMesh::new(p, f).unwrap()
}

/// The benchmark folder, if present (`$PSB_DIR` or `../shared/psb` beside the workspace).
pub fn psb_dir() -> Option<std::path::PathBuf> {
    let dir = std::env::var_os("PSB_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb")
        });
    dir.join("off").is_dir().then_some(dir)
}
