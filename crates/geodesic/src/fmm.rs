//! Fast marching on triangle meshes (Kimmel & Sethian 1998).
//!
//! The solver follows R. Kimmel and J. A. Sethian, "Computing geodesic paths on manifolds",
//! PNAS 95(15), 1998, §"Fast marching on triangulated domains":
//!
//! - **Two-point update.** A vertex `C` of a triangle `(C, A, B)` whose corners `A` and `B`
//!   are frozen with values `T_A`, `T_B` gets the value `T_C = t` of the planar wavefront
//!   `T(x) = t + n·(x - C)`, `|n| = 1`, through `(A, T_A)` and `(B, T_B)`. With
//!   `E = [A - C, B - C]`, `Q = (EᵀE)⁻¹` and `δ = (T_A, T_B)`, `t` is the larger root of
//!   `(1ᵀQ1) t² - 2 (1ᵀQδ) t + δᵀQδ - 1 = 0` (the paper's quadratic written with the inverse
//!   Gram matrix, as in the vector form of the update; `Q` is precomputed per face corner).
//! - **Causality (upwind) condition.** The update is accepted only if the characteristic that
//!   reaches `C` comes from inside the triangle, i.e. `-n` lies in the cone spanned by
//!   `A - C` and `B - C` (`Q(δ - t1) <= 0` componentwise), and `t >= max(T_A, T_B)`.
//! - **One-point fallback.** Otherwise `C` gets `min(T_A + |CA|, T_B + |CB|)`; these edge
//!   updates are applied along every edge when a vertex is frozen, so the minimum over all
//!   updates is exactly the paper's rule.
//! - **Obtuse triangles.** At a corner `C` with an obtuse angle the paper's "splitting
//!   section": the faces across the opposite edge are unfolded into the plane of the triangle
//!   until a vertex `D` lands in the section bounded by the two rays from `C` perpendicular to
//!   `CA` and `CB`. The triangle is then replaced by the two acute virtual triangles
//!   `(C, A, D)` and `(C, D, B)` for the updates of `C`. The search stops after
//!   [`MAX_UNFOLD`] faces or at the boundary, in which case the obtuse triangle is used as it
//!   is (still guarded by the causality condition).
//! - **Marching.** Vertices are frozen in increasing order of `(distance, id)` from a binary
//!   heap (lazy deletion), so the result does not depend on anything but the input.
//!
//! The geometry (edge lengths, the inverse Gram matrix of every corner, the virtual triangles)
//! is computed once per mesh by [`FmmSolver::new`]; each query then only allocates its output
//! and its heap.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};
use rayon::prelude::*;

use crate::error::GeodesicError;

/// Maximum number of faces unfolded when looking for the virtual vertex of an obtuse corner.
pub const MAX_UNFOLD: usize = 16;

/// Options of [`fmm_with`] and [`FmmSolver::solve`].
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct FmmOptions {
    /// Stop marching once the front passes this distance. Vertices farther than it get
    /// `f64::INFINITY`; all others get their final distance.
    ///
    /// Default value: `f64::INFINITY` (no limit).
    pub max_distance: f64,
    /// Stop marching as soon as every one of these vertices is frozen (has its final
    /// distance). Vertices not yet frozen then get `f64::INFINITY`; out-of-range ids are
    /// ignored. An empty list means "march to the end".
    ///
    /// Default value: empty.
    pub targets: Vec<VertexId>,
}

impl FmmOptions {
    /// The default options: no stop rule.
    pub const DEFAULT: Self = Self {
        max_distance: f64::INFINITY,
        targets: Vec::new(),
    };

    /// Sets [`Self::max_distance`].
    pub const fn with_max_distance(mut self, max_distance: f64) -> Self {
        self.max_distance = max_distance;
        self
    }

    /// Sets [`Self::targets`].
    pub fn with_targets(mut self, targets: Vec<VertexId>) -> Self {
        self.targets = targets;
        self
    }
}

impl Default for FmmOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Where a distance field starts (its zero set).
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Source {
    /// A mesh vertex: distance 0 there.
    Vertex(VertexId),
    /// A point inside (or on the border of) a face, given by barycentric coordinates of the
    /// face's corners in [`TriMesh::faces`] order (non-negative, summing to 1). The face's
    /// corners start with their Euclidean distance to the point (exact within a flat face);
    /// marching continues from there.
    Point {
        /// The face holding the point.
        face: FaceId,
        /// Barycentric coordinates of the point.
        barycentric: [f64; 3],
    },
}

impl From<VertexId> for Source {
    fn from(v: VertexId) -> Self {
        Source::Vertex(v)
    }
}

/// Checks that every source names an existing vertex or face, with valid barycentric
/// coordinates.
///
/// # Errors
/// The first invalid source as [`GeodesicError::VertexOutOfRange`],
/// [`GeodesicError::FaceOutOfRange`] or [`GeodesicError::BadBarycentric`].
pub fn check_sources(mesh: &TriMesh, sources: &[Source]) -> Result<(), GeodesicError> {
    for s in sources {
        check_source(mesh, s)?;
    }
    Ok(())
}

fn check_source(mesh: &TriMesh, s: &Source) -> Result<(), GeodesicError> {
    match *s {
        Source::Vertex(v) => {
            if v.to_usize() >= mesh.num_vertices() {
                return Err(GeodesicError::VertexOutOfRange {
                    vertex: v,
                    num_vertices: mesh.num_vertices(),
                });
            }
        }
        Source::Point { face, barycentric } => {
            if face.to_usize() >= mesh.num_faces() {
                return Err(GeodesicError::FaceOutOfRange {
                    face,
                    num_faces: mesh.num_faces(),
                });
            }
            let sum: f64 = barycentric.iter().sum();
            let ok = barycentric.iter().all(|b| b.is_finite() && *b >= -1e-9)
                && (sum - 1.0).abs() <= 1e-9;
            if !ok {
                return Err(GeodesicError::BadBarycentric { face, barycentric });
            }
        }
    }
    Ok(())
}

/// Fast-marching distances from a set of source vertices, with default options.
///
/// Builds an [`FmmSolver`] (per-mesh geometry) and runs one query; keep a solver to run many.
/// Unreachable vertices get `f64::INFINITY`; out-of-range sources are ignored.
///
/// # Panics
/// If `topo` was not built from `mesh`.
pub fn fmm(mesh: &TriMesh, topo: &Topology, sources: &[VertexId]) -> Vec<f64> {
    let sources: Vec<Source> = sources.iter().map(|&v| Source::Vertex(v)).collect();
    FmmSolver::new(mesh, topo).solve(&sources, &FmmOptions::DEFAULT)
}

/// Fast-marching distances from vertex and point sources, with stop rules.
///
/// See [`FmmOptions`] for the stop rules and [`Source`] for point sources. Unreachable
/// vertices (and those cut off by a stop rule) get `f64::INFINITY`; invalid sources are
/// ignored with a warning (use [`check_sources`] to reject them).
///
/// # Panics
/// If `topo` was not built from `mesh`.
pub fn fmm_with(
    mesh: &TriMesh,
    topo: &Topology,
    sources: &[Source],
    options: &FmmOptions,
) -> Vec<f64> {
    FmmSolver::new(mesh, topo).solve(sources, options)
}

/// One single-source fast-marching field per source vertex, computed in parallel with rayon.
///
/// `result[i]` is the field of `sources[i]`; it is bit-identical to
/// `fmm(mesh, topo, &[sources[i]])` whatever the number of threads. An out-of-range source
/// gets a field of `f64::INFINITY`.
///
/// # Panics
/// If `topo` was not built from `mesh`.
pub fn fmm_many(mesh: &TriMesh, topo: &Topology, sources: &[VertexId]) -> Vec<Vec<f64>> {
    FmmSolver::new(mesh, topo).solve_many(sources)
}

/// A neighbour along a mesh edge.
#[derive(Copy, Clone, Debug)]
struct Nbr {
    v: u32,
    len: f64,
}

/// A two-point update triggered when its vertex `u` (the CSR row) is frozen: vertex `c` is
/// updated from `u` and `o` (which must be frozen already). `(p, r, s)` is the inverse Gram
/// matrix of `(u - c, o - c)`: `[[p, r], [r, s]]`.
#[derive(Copy, Clone, Debug)]
struct Trig {
    c: u32,
    o: u32,
    p: f64,
    r: f64,
    s: f64,
}

/// Per-mesh geometry for fast marching, computed once and shared by any number of queries
/// (also across threads: the solver is `Sync`).
#[derive(Clone, Debug)]
pub struct FmmSolver<'a> {
    mesh: &'a TriMesh,
    nbr_off: Vec<u32>,
    nbr: Vec<Nbr>,
    trig_off: Vec<u32>,
    trig: Vec<Trig>,
    obtuse_corners: usize,
    unfolded_corners: usize,
}

/// Inverse of the Gram matrix of `(a, b)`, or `None` if they are (nearly) parallel.
fn inverse_gram(aa: f64, ab: f64, bb: f64) -> Option<(f64, f64, f64)> {
    let det = aa * bb - ab * ab;
    if det.is_nan() || det <= 1e-12 * aa * bb || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    Some((bb * inv, -ab * inv, aa * inv))
}

/// `(C, A, B, Q)` for one update stencil: `Q` the inverse Gram matrix of `(A - C, B - C)`.
type Stencil = (u32, u32, u32, (f64, f64, f64));

impl<'a> FmmSolver<'a> {
    /// Precomputes edge lengths, the update geometry of every face corner and the virtual
    /// triangles of obtuse corners.
    ///
    /// # Panics
    /// If `topo` was not built from `mesh` (different vertex or face counts).
    pub fn new(mesh: &'a TriMesh, topo: &Topology) -> Self {
        assert_eq!(
            topo.num_vertices(),
            mesh.num_vertices(),
            "geodesic: topology built for another mesh"
        );
        assert_eq!(
            topo.num_faces(),
            mesh.num_faces(),
            "geodesic: topology built for another mesh"
        );
        let pos = mesh.positions();
        let n = mesh.num_vertices();
        let (off, vv, ve) = topo.vertex_graph();
        let edge_len: Vec<f64> = topo
            .edges()
            .iter()
            .map(|&[a, b]| (pos[b as usize] - pos[a as usize]).length())
            .collect();
        let nbr: Vec<Nbr> = vv
            .iter()
            .zip(ve)
            .map(|(&v, &e)| Nbr {
                v,
                len: edge_len[e as usize],
            })
            .collect();
        let nbr_off = off.to_vec();

        // Stencils (C, A, B) with the inverse Gram matrix of (A - C, B - C).
        let faces = mesh.faces();
        let ff = topo.face_neighbors_raw();
        let mut stencils: Vec<Stencil> = Vec::with_capacity(3 * faces.len() + 64);
        let mut obtuse_corners = 0;
        let mut unfolded_corners = 0;
        for (f, tri) in faces.iter().enumerate() {
            for k in 0..3 {
                let (c, a, b) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
                if c == a || c == b || a == b {
                    continue;
                }
                let ea = pos[a as usize] - pos[c as usize];
                let eb = pos[b as usize] - pos[c as usize];
                let (aa, ab, bb) = (ea.dot(ea), ea.dot(eb), eb.dot(eb));
                if ab < 0.0 {
                    obtuse_corners += 1;
                    if let Some((d, d2)) = unfold(pos, faces, ff, f, k) {
                        // 2D frame: C at the origin, A on the x axis.
                        let la = aa.sqrt();
                        let a2 = [la, 0.0];
                        let cos = ab / (la * bb.sqrt());
                        let sin = (1.0 - cos * cos).max(0.0).sqrt();
                        let lb = bb.sqrt();
                        let b2 = [lb * cos, lb * sin];
                        let dot = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
                        let q1 = inverse_gram(dot(a2, a2), dot(a2, d2), dot(d2, d2));
                        let q2 = inverse_gram(dot(d2, d2), dot(d2, b2), dot(b2, b2));
                        if let (Some(q1), Some(q2)) = (q1, q2) {
                            unfolded_corners += 1;
                            stencils.push((c, a, d, q1));
                            stencils.push((c, d, b, q2));
                            continue;
                        }
                    }
                }
                if let Some(q) = inverse_gram(aa, ab, bb) {
                    stencils.push((c, a, b, q));
                }
            }
        }
        // Each stencil is triggered by either of its two known vertices.
        let mut trig_off = vec![0u32; n + 1];
        for &(_, a, b, _) in &stencils {
            trig_off[a as usize + 1] += 1;
            trig_off[b as usize + 1] += 1;
        }
        for i in 0..n {
            trig_off[i + 1] += trig_off[i];
        }
        let mut fill = trig_off.clone();
        let mut trig = vec![
            Trig {
                c: 0,
                o: 0,
                p: 0.0,
                r: 0.0,
                s: 0.0
            };
            trig_off[n] as usize
        ];
        for &(c, a, b, (p, r, s)) in &stencils {
            trig[fill[a as usize] as usize] = Trig { c, o: b, p, r, s };
            fill[a as usize] += 1;
            trig[fill[b as usize] as usize] = Trig {
                c,
                o: a,
                p: s,
                r,
                s: p,
            };
            fill[b as usize] += 1;
        }
        tracing::debug!(
            vertices = n,
            faces = faces.len(),
            obtuse_corners,
            unfolded_corners,
            "fast marching geometry ready"
        );
        Self {
            mesh,
            nbr_off,
            nbr,
            trig_off,
            trig,
            obtuse_corners,
            unfolded_corners,
        }
    }

    /// Number of face corners with an obtuse angle, and how many of them were split by a
    /// virtual vertex found by unfolding.
    pub fn obtuse_corners(&self) -> (usize, usize) {
        (self.obtuse_corners, self.unfolded_corners)
    }

    /// Distances from `sources` with the stop rules of `options` (see [`fmm_with`]).
    pub fn solve(&self, sources: &[Source], options: &FmmOptions) -> Vec<f64> {
        let n = self.mesh.num_vertices();
        let mut dist = vec![f64::INFINITY; n];
        let mut state = vec![FAR; n];
        let mut heap = BinaryHeap::with_capacity(64);
        for s in sources {
            if let Err(e) = check_source(self.mesh, s) {
                tracing::warn!("fast marching: ignoring source: {e}");
                continue;
            }
            match *s {
                Source::Vertex(v) => {
                    let v = v.to_usize();
                    if dist[v] > 0.0 {
                        dist[v] = 0.0;
                        heap.push(Entry {
                            dist: 0.0,
                            v: v as u32,
                        });
                    }
                }
                Source::Point { face, barycentric } => {
                    let tri = self.mesh.faces()[face.to_usize()];
                    let pos = self.mesh.positions();
                    let p: DVec3 = (0..3).map(|i| barycentric[i] * pos[tri[i] as usize]).sum();
                    for &c in &tri {
                        let d = (pos[c as usize] - p).length();
                        if d < dist[c as usize] {
                            dist[c as usize] = d;
                            heap.push(Entry { dist: d, v: c });
                        }
                    }
                }
            }
        }
        let mut targets_left = 0usize;
        for &t in &options.targets {
            if let Some(st) = state.get_mut(t.to_usize())
                && *st & TARGET == 0
            {
                *st |= TARGET;
                targets_left += 1;
            }
        }
        let stop_on_targets = targets_left > 0;
        let max = options.max_distance;
        while let Some(Entry { dist: d, v: u }) = heap.pop() {
            let ui = u as usize;
            if state[ui] & FROZEN != 0 || d > dist[ui] {
                continue;
            }
            if d > max {
                break;
            }
            state[ui] |= FROZEN;
            if state[ui] & TARGET != 0 {
                targets_left -= 1;
                if stop_on_targets && targets_left == 0 {
                    break;
                }
            }
            let (lo, hi) = (self.nbr_off[ui] as usize, self.nbr_off[ui + 1] as usize);
            for nb in &self.nbr[lo..hi] {
                let w = nb.v as usize;
                if state[w] & FROZEN == 0 {
                    let nd = d + nb.len;
                    if nd < dist[w] {
                        dist[w] = nd;
                        heap.push(Entry { dist: nd, v: nb.v });
                    }
                }
            }
            let (lo, hi) = (self.trig_off[ui] as usize, self.trig_off[ui + 1] as usize);
            for tr in &self.trig[lo..hi] {
                let c = tr.c as usize;
                let o = tr.o as usize;
                if state[c] & FROZEN == 0 && state[o] & FROZEN != 0 {
                    let nd = two_point(d, dist[o], tr.p, tr.r, tr.s);
                    if nd < dist[c] {
                        dist[c] = nd;
                        heap.push(Entry { dist: nd, v: tr.c });
                    }
                }
            }
        }
        for (d, st) in dist.iter_mut().zip(&state) {
            if st & FROZEN == 0 {
                *d = f64::INFINITY;
            }
        }
        dist
    }

    /// One single-source field per source, in parallel (see [`fmm_many`]).
    pub fn solve_many(&self, sources: &[VertexId]) -> Vec<Vec<f64>> {
        sources
            .par_iter()
            .map(|&s| self.solve(&[Source::Vertex(s)], &FmmOptions::DEFAULT))
            .collect()
    }
}

const FAR: u8 = 0;
const FROZEN: u8 = 1;
const TARGET: u8 = 2;

/// The two-point update of `c` from `u` (value `du`, just frozen) and `o` (value `dov <= du`).
/// Returns `f64::INFINITY` when the causality condition fails.
#[inline(always)]
fn two_point(du: f64, dov: f64, p: f64, r: f64, s: f64) -> f64 {
    // Values relative to du: delta = (0, x).
    let x = dov - du;
    let a = p + 2.0 * r + s;
    let b = (r + s) * x;
    let c = s * x * x - 1.0;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return f64::INFINITY;
    }
    let t = (b + disc.sqrt()) / a;
    // n = E w with w = Q (delta - t 1); the characteristic -n must lie in the cone: w <= 0.
    let w1 = -p * t + r * (x - t);
    let w2 = -r * t + s * (x - t);
    if t >= 0.0 && w1 <= 0.0 && w2 <= 0.0 {
        du + t
    } else {
        f64::INFINITY
    }
}

/// Finds the virtual vertex of the obtuse corner `k` of face `f` by unfolding the faces across
/// its opposite edge (Kimmel & Sethian's splitting section). Returns the vertex and its
/// position in the 2D frame with the corner at the origin and the corner's first edge
/// (to corner `k + 1`) along the x axis, the triangle in the upper half plane.
fn unfold(
    pos: &[DVec3],
    faces: &[[u32; 3]],
    ff: &[[u32; 3]],
    f: usize,
    k: usize,
) -> Option<(u32, [f64; 2])> {
    let tri = faces[f];
    let (c, a, b) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
    let pc = pos[c as usize];
    let ea = pos[a as usize] - pc;
    let eb = pos[b as usize] - pc;
    let la = ea.length();
    let lb = eb.length();
    let cos = ea.dot(eb) / (la * lb);
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let a2 = [la, 0.0];
    let b2 = [lb * cos, lb * sin];
    let dot = |x: [f64; 2], y: [f64; 2]| x[0] * y[0] + x[1] * y[1];
    let cross = |x: [f64; 2], y: [f64; 2]| x[0] * y[1] - x[1] * y[0];
    // Bisector of the section (between the perpendiculars to CA and CB).
    let ua = [0.0, 1.0]; // perpendicular to CA towards B
    let ub = [sin, -cos]; // perpendicular to CB towards A
    let mid = [ua[0] + ub[0], ua[1] + ub[1]];
    // Current edge (p, q) with 2D positions, p on A's side, and the apex y of the face we
    // come from; g the face to enter across (p, q).
    let (mut p, mut p2) = (a, a2);
    let (mut q, mut q2) = (b, b2);
    let mut y2 = [0.0, 0.0];
    let mut from = f;
    let mut edge = (k + 1) % 3;
    for _ in 0..MAX_UNFOLD {
        let g = ff[from][edge];
        if g == u32::MAX {
            return None;
        }
        let g = g as usize;
        let gt = faces[g];
        let x = *gt.iter().find(|&&v| v != p && v != q)?;
        if x == c || !(gt.contains(&p) && gt.contains(&q)) {
            return None;
        }
        // Unfold x across (p, q), on the side opposite to y.
        let px = (pos[x as usize] - pos[p as usize]).length();
        let qx = (pos[x as usize] - pos[q as usize]).length();
        let e = [q2[0] - p2[0], q2[1] - p2[1]];
        let d = dot(e, e).sqrt();
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let ex = [e[0] / d, e[1] / d];
        let mut ey = [-ex[1], ex[0]];
        let side = dot([y2[0] - p2[0], y2[1] - p2[1]], ey);
        if side > 0.0 {
            ey = [-ey[0], -ey[1]];
        }
        let s = (px * px - qx * qx + d * d) / (2.0 * d);
        let h = (px * px - s * s).max(0.0).sqrt();
        let x2 = [p2[0] + s * ex[0] + h * ey[0], p2[1] + s * ex[1] + h * ey[1]];
        if dot(x2, a2) > 0.0 && dot(x2, b2) > 0.0 {
            return Some((x, x2));
        }
        // The section passes through (p, x) if x lies beyond it on B's side, else (x, q).
        let (np, nq, ny) = if cross(mid, x2) > 0.0 {
            ((p, p2), (x, x2), q2)
        } else {
            ((x, x2), (q, q2), p2)
        };
        (p, p2) = np;
        (q, q2) = nq;
        y2 = ny;
        // The edge of g between the new p and q.
        edge = (0..3).find(|&i| {
            let (u, w) = (gt[i], gt[(i + 1) % 3]);
            (u == p && w == q) || (u == q && w == p)
        })?;
        from = g;
    }
    None
}

/// Heap entry: the smallest `(dist, v)` pops first.
#[derive(Copy, Clone, PartialEq)]
struct Entry {
    dist: f64,
    v: u32,
}

impl Eq for Entry {}

impl Ord for Entry {
    #[inline]
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .dist
            .total_cmp(&self.dist)
            .then_with(|| other.v.cmp(&self.v))
    }
}

impl PartialOrd for Entry {
    #[inline]
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
