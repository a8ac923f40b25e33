//! Generated test shapes, each deterministic (no randomness but a fixed-seed SplitMix64).

use meshseg_mesh_core::{DVec3, TriMesh, VertexId};
use std::f64::consts::TAU;

/// SplitMix64 (Steele, Lea and Flood): a small, fast, seedable generator, so that the test
/// shapes, the generated fixtures and xtask's perturbations need no dependency and draw the
/// same numbers on every platform.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`, 53 bits.
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[-1, 1)`.
    pub fn symmetric(&mut self) -> f64 {
        self.f64() * 2.0 - 1.0
    }
    /// Two independent standard normal deviates (Box-Muller).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        // 1 - u is in (0, 1], so the logarithm is finite.
        let r = (-2.0 * (1.0 - self.f64()).ln()).sqrt();
        let t = TAU * self.f64();
        (r * t.cos(), r * t.sin())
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

/// An open cylinder of radius 1 around the z axis, `z` in [0, height], with `around`
/// segments and `rows` rows of triangles (alternating diagonals, rows twisted by half a step).
pub fn open_cylinder(around: usize, rows: usize, height: f64) -> TriMesh {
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

/// The arm directions of [`starfish`], in the xy-plane.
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
    let (p, f) = icosphere(level as usize).into_parts();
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

/// An axis-aligned box from `min` to `min + size`, 8 vertices (vertex `i` at `min` plus
/// `size` on the axes of the set bits of `i`: x = 1, y = 2, z = 4) and 12 outward faces, two
/// per side in the order -z, +z, -y, +y, -x, +x.
pub fn cuboid(min: DVec3, size: DVec3) -> TriMesh {
    let p: Vec<DVec3> = (0..8)
        .map(|i| {
            let on = |bit: u32| if i & bit != 0 { 1.0 } else { 0.0 };
            min + size * DVec3::new(on(1), on(2), on(4))
        })
        .collect();
    let f = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    TriMesh::new(p, f).unwrap()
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

/// A closed cylinder of radius `r` from z = 0 to z = `h`: `seg` segments, `rings + 1` vertex
/// rings at `z = h k / rings`, and a fan cap at each end.
pub fn closed_cylinder(r: f64, h: f64, seg: usize, rings: usize) -> TriMesh {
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
