//! Fast marching on triangle meshes (Kimmel & Sethian 1998), with a point-source update.
//!
//! The solver follows R. Kimmel and J. A. Sethian, "Computing geodesic paths on manifolds",
//! PNAS 95(15), 1998, §"Fast marching on triangulated domains" (the method the paper, Hong &
//! Kim §3, measures everything with):
//!
//! - **Marching.** Vertices are frozen in increasing order of `(distance, id)` (ties by the
//!   vertex id of the input mesh) from an indexed binary heap with decrease-key (one entry per
//!   vertex of the front), so the result depends on nothing but the input. When a vertex is
//!   frozen, every not-yet-frozen corner of its faces is updated.
//! - **Two-point update** of a corner `C` of a triangle `(C, A, B)` whose corners `A`, `B` are
//!   frozen with values `T_A`, `T_B`. Two rules ([`Update`]):
//!   - [`Update::Planar`], the paper's: `T_C = T_A + t` for the planar wavefront
//!     `T(x) = T_A + t + n·(x - C)`, `|n| = 1`, through `(A, T_A)` and `(B, T_B)`. With
//!     `E = [A - C, B - C]`, `Q = (EᵀE)⁻¹` and `δ = (0, T_B - T_A)`, `t` is the larger root of
//!     `(1ᵀQ1) t² - 2 (1ᵀQδ) t + δᵀQδ - 1 = 0` (the paper's quadratic in the vector form).
//!     **Causality (upwind) condition:** accepted only if the characteristic reaching `C`
//!     comes from inside the triangle (`-n` in the cone of `A - C`, `B - C`, i.e.
//!     `Q(δ - t1) <= 0` componentwise) and `T_C >= max(T_A, T_B)`.
//!   - [`Update::PointSource`], the default: the wavefront of a point source `S` unfolded into
//!     the triangle's plane on the far side of `AB`, with `|SA| = T_A` and `|SB| = T_B`;
//!     `T_C = |SC|`. The same causality condition in its point-source form: the ray from `S`
//!     to `C` must cross the edge `AB` (within [`RAY_TOLERANCE`] of its length beyond its
//!     ends) and `T_C >= max(T_A, T_B)`. When it fails (the circles do not meet, or the ray
//!     misses), the planar update is tried. This is the "virtual source" refinement of fast
//!     marching; it is exact on a plane for a point source and, against exact geodesics on the
//!     benchmark meshes, about ten times more accurate than the planar rule (see the crate
//!     docs) at the same cost. It departs from the paper's planar approximation; the planar
//!     rule stays available.
//! - **One-point fallback.** `C` also gets `min(T_A + |CA|, T_B + |CB|)`: these edge updates
//!   are applied along every edge when a vertex is frozen, so taking the minimum over all
//!   updates is exactly the paper's "two-point if causal, else one-point" rule (a causal
//!   two-point value never exceeds the one-point values).
//! - **Obtuse triangles.** At a corner `C` with an obtuse angle (cosine below
//!   `-`[`RIGHT_ANGLE_COS`], so that right angles are not split whatever the orientation; the
//!   paper's "splitting section"): the faces across the opposite edge are unfolded into the plane of the triangle
//!   until a vertex `D` lands in the section bounded by the two rays from `C` perpendicular to
//!   `CA` and `CB`. The triangle's update of `C` is then replaced by those of the two acute
//!   virtual triangles `(C, A, D)` and `(C, D, B)`. The search stops after [`MAX_UNFOLD`]
//!   faces or at the boundary; the obtuse triangle is then used as it is (still guarded by the
//!   causality condition). On the benchmark meshes 99.8-100 % of obtuse corners are split.
//! - **Several sources.** Each vertex remembers the source whose front reached it; a
//!   two-point update of corners on two different fronts uses the planar rule (there is no
//!   single point source behind them). Away from where fronts meet, the field equals the
//!   minimum of the single-source fields exactly; where they meet, within a fraction of an
//!   edge length (`tests/properties.rs`).
//! - **Stop rules** ([`FmmOptions`]): a maximum distance, and a set of targets.
//!
//! The per-mesh geometry (edge lengths, the side lengths and area of every face, seen from
//! each vertex, and the virtual triangles) is computed once by [`FmmSolver::new`] and stored
//! per vertex (24 bytes per face corner, `f32`), so that the loop reads memory sequentially.
//! The solver numbers the vertices internally along a Morton curve of their positions
//! ([`meshseg_mesh_core::order`]), so that the rows and distances of vertices frozen one after the other are
//! near each other in memory whatever the order of the mesh file; sources, targets and the
//! output are translated, and ties still go to the smaller id of the input mesh. Frozen
//! vertices are marked by the sign bit of their distance. A query allocates its working
//! distances and output, the heap (with a position per vertex) and (with several sources)
//! the front labels.

use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};
use rayon::prelude::*;

use crate::error::GeodesicError;
use crate::heap::IndexedHeap;
use meshseg_mesh_core::order::morton_order;

/// Maximum number of faces unfolded when looking for the virtual vertex of an obtuse corner.
pub const MAX_UNFOLD: usize = 16;

/// A corner is obtuse (and split) when the cosine of its angle is below `-RIGHT_ANGLE_COS`:
/// a right angle stays a right angle whatever the mesh's orientation. Two axis-aligned edges
/// meet at a cosine of exactly 0, which a rotation turns into about ±1e-17; a threshold of 0
/// would split about half of those corners after a rotation and move the distances
/// (`tests/invariance.rs` checks that a rotated cylinder's distances agree).
pub const RIGHT_ANGLE_COS: f64 = 1e-12;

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
    /// The two-point update across a triangle: see [`Update`].
    ///
    /// Default value: [`Update::PointSource`].
    pub update: Update,
}

/// The two-point update rule of [`fmm_with`].
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Update {
    /// Kimmel & Sethian's planar wavefront through the two known corners, with their
    /// causality condition. First-order accurate.
    Planar,
    /// A point-source (circular) wavefront: the virtual source at distances `T_A`, `T_B` from
    /// the two known corners, unfolded into the triangle's plane; accepted when the straight
    /// ray from it to the updated corner crosses the opposite edge (the same causality
    /// condition), else the planar update is tried. Exact on flat meshes for a point source;
    /// on the benchmark meshes its error is lower than the planar one's (see the crate docs).
    PointSource,
}

impl FmmOptions {
    /// The default options: no stop rule.
    pub const DEFAULT: Self = Self {
        max_distance: f64::INFINITY,
        targets: Vec::new(),
        update: Update::PointSource,
    };

    /// Sets [`Self::max_distance`].
    pub const fn with_max_distance(mut self, max_distance: f64) -> Self {
        self.max_distance = max_distance;
        self
    }

    /// Sets [`Self::update`].
    pub const fn with_update(mut self, update: Update) -> Self {
        self.update = update;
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

/// Per-face data for the marching loop, one cache line per face.
///
/// `frame[k]` places corner `k` at the origin, corner `k + 1` at `(la, 0)` and corner `k + 2`
/// at `(bx, by)` with `by > 0`; `len[k]` is the length of the edge from corner `k` to corner
/// `k + 1`. Bit `k` of `skip` marks a corner without a two-point update from this face (split
/// by a virtual vertex, or degenerate). `f32` is ample for the geometry (relative rounding
/// 6e-8, far below the discretisation error) and halves the memory traffic.
#[derive(Copy, Clone, Debug, Default)]
#[repr(C, align(64))]
struct FaceRec {
    v: [u32; 3],
    len: [f32; 3],
    frame: [[f32; 3]; 3],
    skip: u32,
}

/// One face around a vertex `u` (the CSR row), with what freezing `u` needs to update the
/// face's two other corners `a` and `b` (counter-clockwise after `u`): the side lengths
/// `|ua|`, `|ub|`, `|ab|` and twice the area, from which the 2D frames of corners `a` and `b`
/// follow with a few flops. 24 bytes, stored per vertex, so that the marching loop reads
/// little memory and reads it sequentially. The sign bit of `lab` (of `area2`) set means "no
/// two-point update of `a` (of `b`) from this face" (split by a virtual vertex, or degenerate).
#[derive(Copy, Clone, Debug, Default)]
#[repr(C)]
struct Wedge {
    a: u32,
    b: u32,
    la: f32,
    lb: f32,
    lab: f32,
    area2: f32,
}

/// A two-point update through a virtual triangle of a split obtuse corner, triggered when
/// its vertex (the CSR row) is frozen: `c` is updated from the trigger and `o`. The frame is
/// that of the virtual triangle `(c, first, second)` as in [`FaceRec`]; `l` is the unfolded
/// distance between `first` and `second`; `first` says whether the trigger is `first`.
#[derive(Copy, Clone, Debug)]
struct Virt {
    c: u32,
    o: u32,
    frame: [f32; 3],
    l: f32,
    first: bool,
}

/// Per-mesh geometry for fast marching, computed once and shared by any number of queries
/// (also across threads: the solver is `Sync`).
#[derive(Clone, Debug)]
pub struct FmmSolver<'a> {
    mesh: &'a TriMesh,
    /// The internal vertex order ([`meshseg_mesh_core::order`]): every array below is indexed by the
    /// internal id and holds internal ids.
    old_of_new: Vec<u32>,
    new_of_old: Vec<u32>,
    wedge_off: Vec<u32>,
    wedges: Vec<Wedge>,
    virt_off: Vec<u32>,
    virt: Vec<Virt>,
    obtuse_corners: usize,
    unfolded_corners: usize,
}

/// The 2D frame of the triangle `(origin, p, q)` given in any 2D coordinates, rotated so that
/// `p` lies on the positive x axis: `(|p|, qx, qy)`, or `None` if degenerate or not
/// counter-clockwise.
fn frame_2d(p: [f64; 2], q: [f64; 2]) -> Option<[f32; 3]> {
    let lp = (p[0] * p[0] + p[1] * p[1]).sqrt();
    let lq = (q[0] * q[0] + q[1] * q[1]).sqrt();
    let qx = (p[0] * q[0] + p[1] * q[1]) / lp;
    let qy = (p[0] * q[1] - p[1] * q[0]) / lp;
    if lp.is_finite() && lq.is_finite() && qy > 1e-6 * lp.max(lq) {
        Some([lp as f32, qx as f32, qy as f32])
    } else {
        None
    }
}

impl<'a> FmmSolver<'a> {
    /// Precomputes edge lengths, the 2D geometry of every face corner and the virtual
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
        let faces = mesh.faces();
        let ff = topo.face_neighbors_raw();
        let mut recs = vec![FaceRec::default(); faces.len()];
        // (c, first, second, frame, unfolded |first second|)
        type VirtTri = (u32, u32, u32, [f32; 3], f32);
        // Faces are independent: chunks in parallel, their virtual triangles concatenated in
        // face order.
        const CHUNK: usize = 4096;
        let chunks: Vec<(Vec<VirtTri>, usize, usize)> = recs
            .par_chunks_mut(CHUNK)
            .enumerate()
            .map(|(ci, chunk)| {
                let mut virt_list: Vec<VirtTri> = Vec::new();
                let mut obtuse_corners = 0;
                let mut unfolded_corners = 0;
                for (j, rec) in chunk.iter_mut().enumerate() {
                    let f = ci * CHUNK + j;
                    let tri = &faces[f];
                    rec.v = *tri;
                    for k in 0..3 {
                        let (c, a, b) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
                        rec.len[k] = (pos[a as usize] - pos[c as usize]).length() as f32;
                        let (a2, b2, cos, _) = corner_2d(pos, c, a, b);
                        let Some(fr) = frame_2d(a2, b2).filter(|_| c != a && c != b && a != b)
                        else {
                            rec.skip |= 1 << k;
                            continue;
                        };
                        rec.frame[k] = fr;
                        if cos < -RIGHT_ANGLE_COS {
                            obtuse_corners += 1;
                            if let Some((d, d2)) = unfold(pos, faces, ff, f, k) {
                                let f1 = frame_2d(a2, d2);
                                let f2 = frame_2d(d2, b2);
                                if let (Some(f1), Some(f2)) = (f1, f2) {
                                    let dist2 = |x: [f64; 2], y: [f64; 2]| {
                                        ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2)).sqrt()
                                            as f32
                                    };
                                    unfolded_corners += 1;
                                    rec.skip |= 1 << k;
                                    virt_list.push((c, a, d, f1, dist2(a2, d2)));
                                    virt_list.push((c, d, b, f2, dist2(d2, b2)));
                                }
                            }
                        }
                    }
                }
                (virt_list, obtuse_corners, unfolded_corners)
            })
            .collect();
        let obtuse_corners = chunks.iter().map(|c| c.1).sum();
        let unfolded_corners = chunks.iter().map(|c| c.2).sum();
        let mut virt_list: Vec<VirtTri> =
            Vec::with_capacity(chunks.iter().map(|c| c.0.len()).sum());
        for (v, _, _) in chunks {
            virt_list.extend(v);
        }
        let (old_of_new, new_of_old) = morton_order(pos);
        let new = |v: u32| new_of_old[v as usize];
        let mut wedge_off = Vec::with_capacity(n + 1);
        wedge_off.push(0u32);
        let mut wedges = Vec::with_capacity(3 * faces.len());
        // The faces of a vertex lie anywhere in `recs`: their records are fetched a few
        // vertices ahead (prefetching changes no result).
        const AHEAD: usize = 4;
        for (i, &v) in old_of_new.iter().enumerate() {
            if let Some(&ahead) = old_of_new.get(i + AHEAD) {
                for &f in topo.vertex_faces(VertexId(ahead)) {
                    crate::prefetch::line(recs.as_ptr().wrapping_add(f as usize));
                }
            }
            let v = v as usize;
            for &f in topo.vertex_faces(VertexId::new(v)) {
                let rec = &recs[f as usize];
                let Some(k) = (0..3).find(|&k| rec.v[k] as usize == v) else {
                    continue;
                };
                let (k1, k2) = (NEXT[k], NEXT[NEXT[k]]);
                let skip_a = (rec.skip >> k1) & 1 != 0;
                let skip_b = (rec.skip >> k2) & 1 != 0;
                let sign = |x: f32, neg: bool| if neg { -x } else { x };
                // Twice the area from corner k's frame (la * by).
                let area2 = rec.frame[k][0] * rec.frame[k][2];
                wedges.push(Wedge {
                    a: new(rec.v[k1]),
                    b: new(rec.v[k2]),
                    la: rec.len[k],
                    // A face that repeats a vertex other than `v` (`[v, a, a]`, a pole's fan
                    // welded) joins `v` to `a` by one edge, seen from both ends of the wedge:
                    // the march reads `a`'s distance once for both updates, so the second
                    // would lower it again to the same value (and push an unchanged key).
                    // Its infinite length drops it; the first still crosses the edge.
                    lb: if rec.v[k1] == rec.v[k2] {
                        f32::INFINITY
                    } else {
                        rec.len[k2]
                    },
                    lab: sign(rec.len[k1], skip_a),
                    area2: sign(area2, skip_b),
                });
            }
            wedge_off.push(wedges.len() as u32);
        }
        drop(recs);
        // Each virtual triangle is triggered by either of its two known vertices.
        for x in &mut virt_list {
            (x.0, x.1, x.2) = (new(x.0), new(x.1), new(x.2));
        }
        let mut virt_off = vec![0u32; n + 1];
        for &(_, a, b, _, _) in &virt_list {
            virt_off[a as usize + 1] += 1;
            virt_off[b as usize + 1] += 1;
        }
        for i in 0..n {
            virt_off[i + 1] += virt_off[i];
        }
        let mut fill = virt_off.clone();
        let blank = Virt {
            c: 0,
            o: 0,
            frame: [0.0; 3],
            l: 0.0,
            first: false,
        };
        let mut virt = vec![blank; virt_off[n] as usize];
        for &(c, a, b, frame, l) in &virt_list {
            virt[fill[a as usize] as usize] = Virt {
                c,
                o: b,
                frame,
                l,
                first: true,
            };
            fill[a as usize] += 1;
            virt[fill[b as usize] as usize] = Virt {
                c,
                o: a,
                frame,
                l,
                first: false,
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
            old_of_new,
            new_of_old,
            wedge_off,
            wedges,
            virt_off,
            virt,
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
        self.solve_visit(sources, options, |_, _| true)
    }

    /// [`Self::solve`], calling `visit(vertex, distance)` for each vertex as it is frozen (in
    /// ascending order of distance, within the stop rules of `options`). Marching stops as
    /// soon as `visit` returns `false`; the vertices frozen up to then (that one included)
    /// keep their distances and all others get `f64::INFINITY`, as beyond
    /// [`FmmOptions::max_distance`].
    ///
    /// This is for searches that can stop early: "is there a vertex within `r` with a larger
    /// score?" usually meets one within a few vertices, and the solve then costs that much
    /// instead of the whole ball.
    ///
    /// ```
    /// use meshseg_geodesic::{FmmOptions, FmmSolver, Source};
    /// use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};
    ///
    /// // A strip of four triangles along x.
    /// let positions: Vec<DVec3> = (0..6)
    ///     .map(|i| DVec3::new((i / 2) as f64, (i % 2) as f64, 0.0))
    ///     .collect();
    /// let mesh = TriMesh::new(positions, vec![[0, 2, 1], [1, 2, 3], [2, 4, 3], [3, 4, 5]])?;
    /// let topo = Topology::new(&mesh)?;
    /// let solver = FmmSolver::new(&mesh, &topo);
    /// // Stop at the first vertex with x >= 1.
    /// let mut seen = Vec::new();
    /// let d = solver.solve_visit(&[Source::Vertex(VertexId(0))], &FmmOptions::DEFAULT, |v, _| {
    ///     seen.push(v);
    ///     mesh.position(v).x < 1.0
    /// });
    /// assert_eq!(seen[0], VertexId(0));
    /// assert_eq!(mesh.position(*seen.last().unwrap()).x, 1.0);
    /// assert!(d[4].is_infinite() && d[5].is_infinite()); // never reached
    /// # Ok::<(), meshseg_mesh_core::MeshError>(())
    /// ```
    pub fn solve_visit(
        &self,
        sources: &[Source],
        options: &FmmOptions,
        mut visit: impl FnMut(VertexId, f64) -> bool,
    ) -> Vec<f64> {
        let n = self.mesh.num_vertices();
        // Frozen vertices hold their distance negated (sign bit set, also for 0 as -0.0), so
        // one load tells both the value and the state.
        let mut dist = vec![f64::INFINITY; n];
        // With several sources, each vertex remembers which source's front gave it its value
        // (`label`), and two-point updates only combine values of the same front: a triangle
        // whose known corners lie on different fronts has no single wavefront through it.
        let mut label: Vec<u32> = Vec::new();
        let mut heap = IndexedHeap::new(n);
        let new = |v: u32| self.new_of_old[v as usize];
        let valid: Vec<&Source> = sources
            .iter()
            .filter(|s| match check_source(self.mesh, s) {
                Ok(()) => true,
                Err(e) => {
                    tracing::warn!("fast marching: ignoring source: {e}");
                    false
                }
            })
            .collect();
        let labelled = valid.len() > 1;
        if labelled {
            label = vec![u32::MAX; n];
        }
        for (i, s) in valid.iter().enumerate() {
            // `v` is an internal id, `old` the original one (the tie-breaker).
            let mut seed = |old: u32, d: f64| {
                let v = new(old);
                if d < dist[v as usize] {
                    dist[v as usize] = d;
                    if labelled {
                        label[v as usize] = i as u32;
                    }
                    heap.push(d, v, old);
                }
            };
            match **s {
                Source::Vertex(v) => seed(v.0, 0.0),
                Source::Point { face, barycentric } => {
                    let tri = self.mesh.faces()[face.to_usize()];
                    let pos = self.mesh.positions();
                    let p: DVec3 = (0..3).map(|i| barycentric[i] * pos[tri[i] as usize]).sum();
                    for &c in &tri {
                        seed(c, (pos[c as usize] - p).length());
                    }
                }
            }
        }
        let mut is_target = Vec::new();
        let mut targets_left = 0usize;
        if !options.targets.is_empty() {
            is_target = vec![false; n];
            for &t in &options.targets {
                if let Some(x) = self
                    .new_of_old
                    .get(t.to_usize())
                    .and_then(|&v| is_target.get_mut(v as usize))
                    && !*x
                {
                    *x = true;
                    targets_left += 1;
                }
            }
        }
        let mut march = March {
            dist: &mut dist,
            label: &mut label,
            heap: &mut heap,
            is_target: &is_target,
            targets_left,
            max: options.max_distance,
            planar: options.update == Update::Planar,
        };
        if labelled {
            self.march::<true>(&mut march, &mut visit);
        } else {
            self.march::<false>(&mut march, &mut visit);
        }
        // Back to the original order; unfrozen vertices are cut off by a stop rule.
        self.new_of_old
            .iter()
            .map(|&v| {
                let d = dist[v as usize];
                if d.is_sign_negative() {
                    -d
                } else {
                    f64::INFINITY
                }
            })
            .collect()
    }

    /// The marching loop; `LABELS` enables the same-front rule of several sources.
    #[inline(never)]
    fn march<const LABELS: bool>(
        &self,
        m: &mut March<'_>,
        visit: &mut impl FnMut(VertexId, f64) -> bool,
    ) {
        let dist: &mut [f64] = &mut m.dist[..];
        let label: &mut [u32] = &mut m.label[..];
        let heap = &mut *m.heap;
        let stop_on_targets = m.targets_left > 0;
        let mut targets_left = m.targets_left;
        let (max, planar) = (m.max, m.planar);
        // Two corners on different fronts: only the planar update (a plane through both
        // values is still a fair local model where fronts meet; a single point source is not).
        let mode = |label: &[u32], x: usize, y: usize| planar || (LABELS && label[x] != label[y]);
        let tie = |v: u32| self.old_of_new[v as usize];
        while let Some(item) = heap.pop() {
            let (d, u) = (f64::from_bits(item.key), item.v);
            let ui = u as usize;
            let x = dist[ui];
            if x.is_sign_negative() || d > x {
                continue; // stale entry
            }
            if d > max {
                break;
            }
            dist[ui] = -d;
            if !visit(VertexId(item.tie), d) {
                break;
            }
            if stop_on_targets && m.is_target[ui] {
                targets_left -= 1;
                if targets_left == 0 {
                    break;
                }
            }
            // The next vertex to freeze is most likely the heap's top: start loading its
            // wedges now (they are the loop's main cache misses).
            if let Some(next) = heap.peek() {
                let lo = self.wedge_off[next.v as usize] as usize;
                prefetch(self.wedges.as_ptr().wrapping_add(lo));
            }
            let (lo, hi) = (self.wedge_off[ui] as usize, self.wedge_off[ui + 1] as usize);
            for w in &self.wedges[lo..hi] {
                let (a, b) = (w.a as usize, w.b as usize);
                let (xa, xb) = (dist[a], dist[b]);
                let (fa, fb) = (xa.is_sign_negative(), xb.is_sign_negative());
                let (la, lb) = (w.la as f64, w.lb as f64);
                if !fa {
                    let mut nd = d + la;
                    if fb && w.lab.is_sign_positive() {
                        // Corner a, from b and u.
                        let (lab, area2) = (w.lab as f64, w.area2.abs() as f64);
                        let t = two_point(-xb, d, lab, la, lb, area2, mode(label, ui, b));
                        nd = nd.min(t);
                    }
                    if nd < xa {
                        dist[a] = nd;
                        if LABELS {
                            label[a] = label[ui];
                        }
                        heap.push(nd, w.a, tie(w.a));
                    }
                }
                if !fb {
                    let mut nd = d + lb;
                    if fa && w.area2.is_sign_positive() {
                        // Corner b, from u and a.
                        let (lab, area2) = (w.lab.abs() as f64, w.area2 as f64);
                        let t = two_point(d, -xa, lb, lab, la, area2, mode(label, ui, a));
                        nd = nd.min(t);
                    }
                    if nd < xb {
                        dist[b] = nd;
                        if LABELS {
                            label[b] = label[ui];
                        }
                        heap.push(nd, w.b, tie(w.b));
                    }
                }
            }
            let (lo, hi) = (self.virt_off[ui] as usize, self.virt_off[ui + 1] as usize);
            for vt in &self.virt[lo..hi] {
                let (c, o) = (vt.c as usize, vt.o as usize);
                let xc = dist[c];
                let xo = dist[o];
                if !xc.is_sign_negative() && xo.is_sign_negative() {
                    let (ta, tb) = if vt.first { (d, -xo) } else { (-xo, d) };
                    let [la, bx, by] = vt.frame.map(f64::from);
                    let lcb = (bx * bx + by * by).sqrt();
                    let planar = mode(label, ui, o);
                    let nd = two_point(ta, tb, la, lcb, vt.l as f64, la * by, planar);
                    if nd < xc {
                        dist[c] = nd;
                        if LABELS {
                            label[c] = label[ui];
                        }
                        heap.push(nd, vt.c, tie(vt.c));
                    }
                }
            }
        }
    }

    /// One single-source field per source, in parallel (see [`fmm_many`]).
    pub fn solve_many(&self, sources: &[VertexId]) -> Vec<Vec<f64>> {
        sources
            .par_iter()
            .map(|&s| self.solve(&[Source::Vertex(s)], &FmmOptions::DEFAULT))
            .collect()
    }
}

const NEXT: [usize; 3] = [1, 2, 0];

/// Cache prefetch hints for the three lines from `p` on (see [`crate::prefetch::line`]).
#[inline(always)]
fn prefetch<T>(p: *const T) {
    let p = p.cast::<u8>();
    crate::prefetch::line(p);
    crate::prefetch::line(p.wrapping_add(64));
    crate::prefetch::line(p.wrapping_add(128));
}

/// The state of one marching run.
struct March<'a> {
    dist: &'a mut Vec<f64>,
    label: &'a mut Vec<u32>,
    heap: &'a mut IndexedHeap,
    is_target: &'a [bool],
    targets_left: usize,
    max: f64,
    planar: bool,
}

/// How far beyond the opposite edge (as a fraction of its length) the ray from the virtual
/// point source may cross it for [`Update::PointSource`] to be accepted.
///
/// With 0 (the strict causality condition) a vertex whose ray arrives through a sliver face
/// whose far corner is frozen after it falls back to a worse update, and the error spreads
/// downstream. Accepting rays that pass just outside the triangle (through the neighbouring
/// face, which on a smooth surface is nearly coplanar) fixes most such cases; much larger
/// values admit rays through faces that bend away and underestimate. 0.5 was chosen on PSB
/// meshes against exact geodesics (the sweep is in `docs/tuning-log.md`).
pub const RAY_TOLERANCE: f64 = 0.5;

/// The two-point update of corner `C` of a triangle `(C, A, B)` given by its side lengths
/// `lca = |CA|`, `lcb = |CB|`, `lab = |AB|` and twice its area, from the frozen values `ta` at
/// `A` and `tb` at `B`. Returns `f64::INFINITY` when the causality condition fails.
#[inline(always)]
fn two_point(ta: f64, tb: f64, lca: f64, lcb: f64, lab: f64, area2: f64, planar: bool) -> f64 {
    let tmax = ta.max(tb);
    if !planar {
        // Point-source wavefront, in the frame A = (0, 0), B = (lab, 0), C below the x axis:
        // the virtual source S = (s, h) above it with |SA| = ta, |SB| = tb; T_C = |SC|,
        // accepted if the segment SC crosses AB (within the tolerance beyond its ends).
        let il = 1.0 / lab;
        let s = ((ta - tb) * (ta + tb) + lab * lab) * (0.5 * il);
        let h2 = (ta - s) * (ta + s);
        if h2 >= 0.0 {
            let h = h2.sqrt();
            let cx = ((lca - lcb) * (lca + lcb) + lab * lab) * (0.5 * il);
            let cy = -area2 * il;
            // SC crosses y = 0 at x = s + (cx - s) h / (h - cy); compared without dividing.
            let hc = h - cy;
            let xnum = s * hc + (cx - s) * h;
            let tol = RAY_TOLERANCE;
            if xnum >= -tol * lab * hc && xnum <= (1.0 + tol) * lab * hc {
                let (dx, dy) = (s - cx, hc);
                let t = (dx * dx + dy * dy).sqrt();
                if t >= tmax {
                    return t;
                }
            }
        }
    }
    // Planar wavefront (Kimmel & Sethian), in the frame C = (0, 0), A = (la, 0),
    // B = (bx, by): T(x) = ta + t + n·(x - C) with |n| = 1; with Q = (EᵀE)⁻¹ for E = [A, B]
    // and values relative to ta: delta = (0, x).
    let la = lca;
    let bx = ((lca - lab) * (lca + lab) + lcb * lcb) / (2.0 * lca);
    let by = area2 / lca;
    let det = la * la * by * by;
    let idet = 1.0 / det;
    let p = (bx * bx + by * by) * idet;
    let r = -la * bx * idet;
    let q = la * la * idet;
    let x = tb - ta;
    let a = p + 2.0 * r + q;
    let b = (r + q) * x;
    let c = q * x * x - 1.0;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return f64::INFINITY;
    }
    let t = (b + disc.sqrt()) / a;
    // n = E w with w = Q (delta - t 1); the characteristic -n must lie in the cone: w <= 0.
    let w1 = -p * t + r * (x - t);
    let w2 = -r * t + q * (x - t);
    if ta + t >= tmax && w1 <= 0.0 && w2 <= 0.0 {
        ta + t
    } else {
        f64::INFINITY
    }
}

/// The triangle `c, a, b` laid flat with `c` at the origin, `a` on the positive x axis and `b`
/// in the upper half plane: the 2D positions of `a` and `b`, and the cosine and sine of the
/// angle at `c`.
fn corner_2d(pos: &[DVec3], c: u32, a: u32, b: u32) -> ([f64; 2], [f64; 2], f64, f64) {
    let pc = pos[c as usize];
    let ea = pos[a as usize] - pc;
    let eb = pos[b as usize] - pc;
    let la = ea.length();
    let lb = eb.length();
    let cos = ea.dot(eb) / (la * lb);
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    ([la, 0.0], [lb * cos, lb * sin], cos, sin)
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
    let (a2, b2, cos, sin) = corner_2d(pos, c, a, b);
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
