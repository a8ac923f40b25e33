//! Taubin's lambda|mu smoothing of the vertex positions at a scale given as a fraction of the
//! mesh's size, so that what is measured on the smoothed mesh (face normals, edge angles,
//! cross-sections) describes the shape at that scale and not the noise of its vertices.
//!
//! One pass moves every vertex a fraction `lambda = 0.5` towards the mean of its neighbours,
//! then `mu = -0.53` back (Taubin 1995): a low-pass filter that removes the wiggles of a few
//! edges and, unlike plain Laplacian smoothing, hardly shrinks the shape. A pass spreads over
//! about one edge, and `n` passes over about `sqrt(n)` edges, so a scale `s` (a fraction of
//! the square root of the area) takes `(s * sqrt(area) / mean edge length)^2` passes, rounded
//! and at most [`MAX_PASSES`]: the same radius on a mesh and on its subdivision, as far as
//! the rounding and the cap allow. Boundary vertices move like the others (their neighbours
//! lie on one side, so open rims shrink a little).
//!
//! The passes run on the vertices renumbered along a Morton curve (each ring read in its
//! own order, so every sum is the one of the mesh's own numbering), which keeps the
//! neighbours' positions in cache; each vertex's new position depends on the old ones only,
//! so the vertices are updated in parallel and the result does not depend on the thread
//! count.
//!
//! ```
//! use meshseg_mesh_core::{Topology, TriMesh, smooth};
//!
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! // Scale 0: the positions as they are.
//! assert_eq!(smooth::taubin(&mesh, &topo, 0.0), mesh.positions());
//! // A scale of the mesh's size moves the corners towards each other.
//! let moved = smooth::taubin(&mesh, &topo, 1.0);
//! assert_ne!(moved, mesh.positions());
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```

use rayon::prelude::*;

use crate::{DVec3, Topology, TriMesh};

/// Taubin's `lambda`.
pub const LAMBDA: f64 = 0.5;
/// Taubin's `mu`.
pub const MU: f64 = -0.53;
/// The most passes [`taubin`] makes, whatever the scale.
pub const MAX_PASSES: usize = 64;

/// How many passes [`taubin`] makes at `scale` on `mesh` (module docs): 0 for a scale of 0,
/// a mesh without edges, or one whose edges are longer than the scale.
pub fn passes(mesh: &TriMesh, topo: &Topology, scale: f64) -> usize {
    if scale.is_nan() || scale <= 0.0 || topo.num_edges() == 0 {
        return 0;
    }
    let mean_edge = topo.edge_lengths(mesh).iter().sum::<f64>() / topo.num_edges() as f64;
    if mean_edge.is_nan() || mean_edge <= 0.0 {
        return 0;
    }
    let radius = scale * mesh.total_area().sqrt();
    let n = (radius / mean_edge).powi(2).round();
    if n.is_finite() {
        (n as usize).min(MAX_PASSES)
    } else {
        0
    }
}

/// The vertex positions of `mesh` after Taubin smoothing at `scale` times the square root of
/// its area (module docs); the positions as they are when that takes no pass.
pub fn taubin(mesh: &TriMesh, topo: &Topology, scale: f64) -> Vec<DVec3> {
    taubin_passes(mesh, topo, passes(mesh, topo, scale))
}

/// [`taubin`] with its number of passes given.
fn taubin_passes(mesh: &TriMesh, topo: &Topology, passes: usize) -> Vec<DVec3> {
    let mut pos = mesh.positions().to_vec();
    if passes == 0 {
        return pos;
    }
    let (off, nbr, _) = topo.vertex_graph();
    let (old_of_new, new_of_old) = crate::order::morton_order(&pos);
    let mut ring_off: Vec<u32> = Vec::with_capacity(pos.len() + 1);
    let mut ring: Vec<u32> = Vec::with_capacity(nbr.len());
    ring_off.push(0);
    for &u in &old_of_new {
        let r = &nbr[off[u as usize] as usize..off[u as usize + 1] as usize];
        ring.extend(r.iter().map(|&w| new_of_old[w as usize]));
        ring_off.push(ring.len() as u32);
    }
    let mut cur: Vec<DVec3> = old_of_new.iter().map(|&u| pos[u as usize]).collect();
    let mut next = cur.clone();
    for _ in 0..passes {
        for factor in [LAMBDA, MU] {
            next.par_iter_mut()
                .enumerate()
                .with_min_len(4096)
                .for_each(|(u, out)| {
                    let ring = &ring[ring_off[u] as usize..ring_off[u + 1] as usize];
                    *out = if ring.is_empty() {
                        cur[u]
                    } else {
                        let mean = ring.iter().fold(DVec3::ZERO, |a, &w| a + cur[w as usize])
                            / ring.len() as f64;
                        cur[u] + factor * (mean - cur[u])
                    };
                });
            std::mem::swap(&mut cur, &mut next);
        }
    }
    for (&u, p) in old_of_new.iter().zip(&cur) {
        pos[u as usize] = *p;
    }
    pos
}

/// `mesh` with its vertices smoothed by [`taubin`] at `scale` (the same faces); `None` when
/// that takes no pass.
pub fn smoothed(mesh: &TriMesh, topo: &Topology, scale: f64) -> Option<TriMesh> {
    let passes = passes(mesh, topo, scale);
    if passes == 0 {
        return None;
    }
    let pos = taubin_passes(mesh, topo, passes);
    let mut out = mesh.clone();
    out.positions_mut().copy_from_slice(&pos);
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat grid of `n x n` squares, each two triangles, with unit spacing.
    fn grid(n: usize, lift: impl Fn(usize, usize) -> f64) -> TriMesh {
        let mut pos = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                pos.push([i as f64, j as f64, lift(i, j)]);
            }
        }
        let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        let mut faces = Vec::new();
        for j in 0..n {
            for i in 0..n {
                faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                faces.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        TriMesh::from_arrays(&pos, &faces).unwrap()
    }

    #[test]
    fn removes_vertex_noise_and_keeps_a_plane() {
        // A checkerboard of heights (the noise of one edge) on a plane.
        let noisy = grid(20, |i, j| if (i + j) % 2 == 0 { 0.1 } else { -0.1 });
        let topo = Topology::new(&noisy).unwrap();
        let scale = 4.0 / noisy.total_area().sqrt();
        assert!(passes(&noisy, &topo, scale) >= 8);
        let pos = taubin(&noisy, &topo, scale);
        // Away from the rim, the heights fall to a small fraction of the noise's.
        let inner = |k: usize| {
            let (i, j) = (k % 21, k / 21);
            (4..=16).contains(&i) && (4..=16).contains(&j)
        };
        let worst = pos
            .iter()
            .enumerate()
            .filter(|&(k, _)| inner(k))
            .map(|(_, p)| p.z.abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.02, "largest height left {worst}");
        // A flat grid stays in its plane, and its centre where it is.
        let flat = grid(20, |_, _| 0.0);
        let pos = taubin(&flat, &Topology::new(&flat).unwrap(), scale);
        assert!(pos.iter().all(|p| p.z == 0.0));
        assert!((pos[10 * 21 + 10] - flat.positions()[10 * 21 + 10]).length() < 1e-9);
    }

    #[test]
    fn the_same_passes_on_a_mesh_and_its_refinement() {
        // Halving the edges quadruples the passes for the same scale.
        let coarse = grid(10, |_, _| 0.0);
        let fine = grid(20, |_, _| 0.0);
        let scale = 0.2;
        let pc = passes(&coarse, &Topology::new(&coarse).unwrap(), scale);
        let fine_scaled = TriMesh::from_arrays(
            &fine
                .positions()
                .iter()
                .map(|p| [p.x / 2.0, p.y / 2.0, p.z])
                .collect::<Vec<_>>(),
            fine.faces(),
        )
        .unwrap();
        let pf = passes(&fine_scaled, &Topology::new(&fine_scaled).unwrap(), scale);
        assert!(pc > 0);
        assert!(
            (pf as f64 / pc as f64 - 4.0).abs() < 0.5,
            "{pc} and {pf} passes"
        );
        assert_eq!(passes(&coarse, &Topology::new(&coarse).unwrap(), 0.0), 0);
        assert!(smoothed(&coarse, &Topology::new(&coarse).unwrap(), 0.0).is_none());
    }
}
