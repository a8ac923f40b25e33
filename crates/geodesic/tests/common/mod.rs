//! Test meshes with analytic geodesic distances.
#![allow(dead_code)]

use mesh_core::{DVec3, Topology, TriMesh, VertexId};

/// A small deterministic generator (SplitMix64), so the fixtures need no dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// An irregular triangulation of the square [-1, 1]²: an `n × n` grid of cells whose interior
/// vertices are jittered by up to 35 % of the cell size and whose diagonals are random. Returns
/// the mesh and the centre vertex.
pub fn flat_irregular(n: usize, seed: u64) -> (TriMesh, VertexId) {
    assert!(n % 2 == 0);
    let mut rng = Rng::new(seed);
    let h = 2.0 / n as f64;
    let mut pos = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let mut x = -1.0 + i as f64 * h;
            let mut y = -1.0 + j as f64 * h;
            let centre = i == n / 2 && j == n / 2;
            if i > 0 && i < n && j > 0 && j < n && !centre {
                x += (rng.f64() - 0.5) * 0.7 * h;
                y += (rng.f64() - 0.5) * 0.7 * h;
            }
            pos.push([x, y, 0.0]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if rng.next_u64() & 1 == 0 {
                faces.push([a, b, c]);
                faces.push([a, c, d]);
            } else {
                faces.push([a, b, d]);
                faces.push([b, c, d]);
            }
        }
    }
    let m = TriMesh::from_arrays(&pos, &faces).unwrap();
    (m, VertexId(id(n / 2, n / 2)))
}

/// An icosphere of radius 1 with `levels` subdivisions (20 · 4^levels faces).
pub fn icosphere(levels: usize) -> TriMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut pos: Vec<DVec3> = [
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
    .map(|&p| DVec3::from_array(p).normalize())
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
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
    for _ in 0..levels {
        let mut mid = std::collections::HashMap::new();
        let mut next = Vec::with_capacity(faces.len() * 4);
        let mut midpoint = |a: u32, b: u32, pos: &mut Vec<DVec3>| -> u32 {
            let key = (a.min(b), a.max(b));
            *mid.entry(key).or_insert_with(|| {
                pos.push(((pos[a as usize] + pos[b as usize]) * 0.5).normalize());
                (pos.len() - 1) as u32
            })
        };
        for &[a, b, c] in &faces {
            let ab = midpoint(a, b, &mut pos);
            let bc = midpoint(b, c, &mut pos);
            let ca = midpoint(c, a, &mut pos);
            next.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    TriMesh::new(pos, faces).unwrap()
}

/// A sphere of radius 1 from an icosphere whose vertices are moved randomly (tangentially, by
/// up to `jitter` times the local edge length) and projected back: irregular triangles.
pub fn jittered_sphere(levels: usize, jitter: f64, seed: u64) -> TriMesh {
    let m = icosphere(levels);
    let h = m.mean_edge_length();
    let (mut pos, faces) = m.into_parts();
    let mut rng = Rng::new(seed);
    for p in pos.iter_mut().skip(1) {
        let r = DVec3::new(rng.f64() - 0.5, rng.f64() - 0.5, rng.f64() - 0.5) * (2.0 * jitter * h);
        *p = (*p + r).normalize();
    }
    TriMesh::new(pos, faces).unwrap()
}

/// Great-circle distance on the unit sphere.
pub fn great_circle(a: DVec3, b: DVec3) -> f64 {
    a.normalize().dot(b.normalize()).clamp(-1.0, 1.0).acos()
}

/// An open cylinder of radius 1 around the z axis, `z` in [0, height], with `around`
/// segments and `rows` rows of triangles (alternating diagonals, rows twisted by half a step).
pub fn cylinder(around: usize, rows: usize, height: f64) -> TriMesh {
    let mut pos = Vec::new();
    for j in 0..=rows {
        let z = height * j as f64 / rows as f64;
        let shift = if j % 2 == 1 { 0.5 } else { 0.0 };
        for i in 0..around {
            let a = 2.0 * std::f64::consts::PI * (i as f64 + shift) / around as f64;
            pos.push([a.cos(), a.sin(), z]);
        }
    }
    let id = |i: usize, j: usize| (j * around + i % around) as u32;
    let mut faces = Vec::new();
    for j in 0..rows {
        for i in 0..around {
            if j % 2 == 0 {
                faces.push([id(i, j), id(i + 1, j), id(i, j + 1)]);
                faces.push([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            } else {
                faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                faces.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    TriMesh::from_arrays(&pos, &faces).unwrap()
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
