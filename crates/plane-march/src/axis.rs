//! Axis marches: the marching plane moved along a segment's own axis, for bodies without a tip
//! (beyond the paper; issue 17).
//!
//! The paper marches only from feature points, i.e. from the tips of salient parts. A body of
//! revolution with steps (a shaft with shoulders, a goblet's bowl, stem and foot, a vase's
//! neck) has no such tip: its parts are told apart only by their cross-sections, which step
//! where one part meets the next. An axis march runs the same §3.3–3.5 machinery along a
//! straight axis instead of a geodesic path:
//!
//! 1. **The segment alone.** The segment's faces (the body left after the salient parts were
//!    cut, or a whole component that had no part) are taken as a mesh of their own; where a
//!    part was cut off it has a hole, and a section reaching the hole is closed by its chord
//!    ([`SectionTracer`]), so the parts already cut do not count in the body's sections.
//! 2. **The axis.** The principal axis of the segment's surface (area-weighted second moments
//!    of its face centroids), taken as the eigenvector whose eigenvalue stands furthest from
//!    the other two: the long axis of an elongated body (a shaft, a goblet), the short axis of
//!    a flat one (a plate), the axis of symmetry of a body of revolution either way.
//! 3. **The planes.** Planes perpendicular to the axis every `step` (the march's own step,
//!    `step_factor * sqrt(0.005 * area)` of the whole mesh), from one end of the segment to the
//!    other, centred on its extent along the axis (the same planes whichever way the axis
//!    points). A plane meets the segment in several loops; the section `a_k` is the largest loop
//!    that encloses the axis point (the paper's "contour through the path point": the loop
//!    round the body the plane is centred in); where no loop encloses it the section is
//!    missing and no boundary is tested there.
//! 4. **The boundary rules.** The areas are searched in both directions with the march's own
//!    rules ([`crate::boundary_of`] with the given [`BoundaryOptions`], eq. (3) as read in
//!    [`crate::boundary`]): marching up the axis a step up in area ends a part below it,
//!    marching down the axis one above it. After a boundary the search goes on from the
//!    section after it, so a body with several shoulders is cut at each. With eq. (3) (`T_c =
//!    1`) a boundary is where the area more than doubles from the mean of the last `t + 1`
//!    sections to the next, i.e. where the radius jumps by more than `sqrt(2)` relative to
//!    the local radius: a rule in the section's own units, no new constant.
//! 5. **Flat sections are no boundary.** A cut whose section has an isoperimetric quotient
//!    below [`AxisMarch::min_compactness`] crosses a slab (the plane runs across a plate or a
//!    seat, not around a body) and is not made: the same rule as the feature points' parts.
//! 6. **The split.** The faces crossed by the cut sections are set aside, the rest of the
//!    segment falls into edge-connected pieces, and every crossed face joins the piece on its
//!    side of its plane (by its centroid). A cut that does not separate the segment changes
//!    nothing. The largest piece keeps the segment's label; the others get new labels, in
//!    the order of their lowest face.
//!
//! Deterministic: no hashing, no parallelism, ties broken by index.

use meshseg_mesh_core::geometry::{second_moments, symmetric_eigen};
use meshseg_mesh_core::{DVec3, FaceId, Submesh, Topology, TopologyOptions, TriMesh, VertexOrder};

use crate::boundary::{BoundaryOptions, boundary_of, ratios};
use crate::section::{CrossSection, Plane, SectionTracer};

/// Options of the axis march ([`axis_split`]).
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct AxisMarch {
    /// The boundary rules applied to the areas along the axis.
    ///
    /// Default value: eq. (3) as read in [`crate::boundary`] (`t = 3`, `T_c = 1`), tested from
    /// the 5th section (`first_k = 4`, as the default march), no growth or neck rule: only
    /// a step of the section counts, not a smooth widening (a torso's own taper).
    pub boundary: BoundaryOptions,
    /// The distance between planes, as a factor of `sqrt(0.005 * area)` of the mesh.
    ///
    /// Default value: `0.25` (the paper's marching step, §4).
    pub step_factor: f64,
    /// A cut whose section's isoperimetric quotient is below this is not made.
    ///
    /// Default value: `0.2`, [`meshseg_mesh_core::geometry::FLAT_SECTION_QUOTIENT`] (the
    /// pipeline's flat-section rule).
    pub min_compactness: f64,
}

impl AxisMarch {
    /// The recommended options (see each field).
    pub const DEFAULT: Self = Self {
        boundary: BoundaryOptions::PAPER.with_first_k(4),
        step_factor: 0.25,
        min_compactness: meshseg_mesh_core::geometry::FLAT_SECTION_QUOTIENT,
    };
}

impl Default for AxisMarch {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One axis march over a segment: the axis, the planes' areas and the cuts found.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisTrace {
    /// A point on the axis (the segment's area-weighted centroid).
    pub centre: DVec3,
    /// The unit axis direction.
    pub axis: DVec3,
    /// The offset along the axis (from `centre`) of each plane.
    pub offsets: Vec<f64>,
    /// The section area at each plane (NaN where no loop encloses the axis).
    pub areas: Vec<f64>,
    /// The cuts made: indices into `offsets`, ascending.
    pub cuts: Vec<usize>,
}

/// The principal direction of a symmetric 3x3 matrix whose eigenvalue stands furthest from
/// the other two ([`symmetric_eigen`]).
fn distinct_axis(m: [[f64; 3]; 3]) -> DVec3 {
    let [(l1, v1), (l2, _), (l3, v3)] = symmetric_eigen(m);
    if l1 - l2 >= l2 - l3 { v1 } else { v3 }
}

/// Whether the 2D point `(0, 0)` is inside the polygon (crossing number).
fn encloses(points: &[(f64, f64)]) -> bool {
    let n = points.len();
    let mut inside = false;
    for i in 0..n {
        let (x0, y0) = points[i];
        let (x1, y1) = points[(i + 1) % n];
        if (y0 > 0.0) != (y1 > 0.0) {
            let x = x0 + (x1 - x0) * (0.0 - y0) / (y1 - y0);
            if x > 0.0 {
                inside = !inside;
            }
        }
    }
    inside
}

/// Marches planes along the principal axis of `mesh` (the segment as a mesh of its own) and
/// finds the cuts (module docs, steps 2–5). `step` is the distance between planes.
pub fn axis_trace(mesh: &TriMesh, topo: &Topology, step: f64, options: &AxisMarch) -> AxisTrace {
    let nf = mesh.num_faces();
    let mut trace = AxisTrace {
        centre: DVec3::ZERO,
        axis: DVec3::Z,
        offsets: Vec::new(),
        areas: Vec::new(),
        cuts: Vec::new(),
    };
    if nf == 0 || step.is_nan() || step <= 0.0 {
        return trace;
    }
    let Some((centre, m)) = second_moments(mesh) else {
        return trace;
    };
    let axis = distinct_axis(m);
    trace.centre = centre;
    trace.axis = axis;
    if axis == DVec3::ZERO {
        return trace;
    }
    let proj: Vec<f64> = mesh
        .positions()
        .iter()
        .map(|p| (*p - centre).dot(axis))
        .collect();
    let (lo, hi) = proj
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let n = ((hi - lo) / step).floor() as usize;
    if n < 2 * options.boundary.t + 2 {
        return trace;
    }
    // The planes centred on the segment's extent, so that they lie where they lie whichever
    // way the eigenvector points (its sign is the rotation's, not the shape's).
    let lo = lo + 0.5 * ((hi - lo) - n as f64 * step);
    trace.offsets = (0..n).map(|k| lo + (k as f64 + 0.5) * step).collect();
    // Faces by the planes they may cross.
    let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (f, tri) in mesh.faces().iter().enumerate() {
        let t = tri.map(|v| proj[v as usize]);
        let (a, b) = (t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2]));
        let k0 = ((a - lo) / step - 0.5).ceil().max(0.0) as usize;
        let k1 = (((b - lo) / step - 0.5).floor().max(-1.0) + 1.0) as usize;
        for bucket in buckets.iter_mut().take(k1.min(n)).skip(k0) {
            bucket.push(f as u32);
        }
    }
    let mut tracer = SectionTracer::new(mesh, topo);
    let mut visited = vec![u32::MAX; nf];
    let mut sections: Vec<Option<CrossSection>> = Vec::with_capacity(n);
    for (k, bucket) in buckets.iter().enumerate() {
        let origin = centre + axis * trace.offsets[k];
        let Some(plane) = Plane::new(origin, axis) else {
            sections.push(None);
            continue;
        };
        let (u, w) = plane.basis();
        let mut best: Option<CrossSection> = None;
        for &f in bucket {
            if visited[f as usize] == k as u32 || !tracer.crosses(&plane, FaceId(f)) {
                continue;
            }
            let Some(s) = tracer.trace(&plane, FaceId(f)) else {
                continue;
            };
            for g in &s.faces {
                visited[g.to_usize()] = k as u32;
            }
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|p| ((*p - origin).dot(u), (*p - origin).dot(w)))
                .collect();
            if encloses(&pts) && best.as_ref().is_none_or(|b| s.area > b.area) {
                best = Some(s);
            }
        }
        sections.push(best);
    }
    trace.areas = sections
        .iter()
        .map(|s| s.as_ref().map_or(f64::NAN, |s| s.area))
        .collect();
    let bo = &options.boundary;
    let mut cuts: Vec<usize> = Vec::new();
    for reverse in [false, true] {
        let seq: Vec<f64> = if reverse {
            trace.areas.iter().rev().copied().collect()
        } else {
            trace.areas.clone()
        };
        let mut s = 0;
        while s + 2 < seq.len() {
            let a = &seq[s..];
            let Some(k) = boundary_of(a, &ratios(a, bo.t), bo) else {
                break;
            };
            let k = s + k;
            let idx = if reverse { n - 1 - k } else { k };
            if let Some(sec) = &sections[idx]
                && sec.compactness() >= options.min_compactness
            {
                cuts.push(idx);
            }
            s = k + 1;
        }
    }
    cuts.sort_unstable();
    cuts.dedup();
    trace.cuts = cuts;
    // Keep the sections of the cuts for the split.
    trace
}

/// The pieces of `mesh` after cutting along the given planes' sections (module docs, step 6):
/// a piece index per face, pieces numbered from 0 in the order of their lowest face.
fn pieces(mesh: &TriMesh, topo: &Topology, trace: &AxisTrace, step: f64) -> (Vec<u32>, u32) {
    let nf = mesh.num_faces();
    let mut blocked = vec![false; nf];
    let mut side_plane: Vec<Option<Plane>> = vec![None; nf];
    let mut tracer = SectionTracer::new(mesh, topo);
    let cents = mesh.face_centroids();
    for &k in &trace.cuts {
        let origin = trace.centre + trace.axis * trace.offsets[k];
        let Some(plane) = Plane::new(origin, trace.axis) else {
            continue;
        };
        // Re-trace the cut's loop: the largest loop enclosing the axis point.
        let (u, w) = plane.basis();
        let mut best: Option<CrossSection> = None;
        let mut seen = vec![false; nf];
        for f in 0..nf {
            let d = (cents[f] - origin).dot(trace.axis);
            if d.abs() > 2.0 * step + mesh.face_area(FaceId::new(f)).sqrt() * 2.0 || seen[f] {
                continue;
            }
            if !tracer.crosses(&plane, FaceId::new(f)) {
                continue;
            }
            let Some(s) = tracer.trace(&plane, FaceId::new(f)) else {
                continue;
            };
            for g in &s.faces {
                seen[g.to_usize()] = true;
            }
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|p| ((*p - origin).dot(u), (*p - origin).dot(w)))
                .collect();
            if encloses(&pts) && best.as_ref().is_none_or(|b| s.area > b.area) {
                best = Some(s);
            }
        }
        if let Some(s) = best {
            for g in &s.faces {
                blocked[g.to_usize()] = true;
                side_plane[g.to_usize()].get_or_insert(plane);
            }
        }
    }
    // Pieces of the unblocked faces.
    const NONE: u32 = u32::MAX;
    let mut piece = vec![NONE; nf];
    let mut count = 0u32;
    let nbr = topo.face_neighbors_raw();
    for seed in 0..nf {
        if blocked[seed] || piece[seed] != NONE {
            continue;
        }
        piece[seed] = count;
        let mut stack = vec![seed as u32];
        while let Some(f) = stack.pop() {
            for &g in &nbr[f as usize] {
                if g != NONE && !blocked[g as usize] && piece[g as usize] == NONE {
                    piece[g as usize] = count;
                    stack.push(g);
                }
            }
        }
        count += 1;
    }
    // Crossed faces join a neighbouring piece on their side of their plane, ring by ring.
    loop {
        let mut changed = false;
        for f in 0..nf {
            if piece[f] != NONE {
                continue;
            }
            let side = side_plane[f].map(|p| p.signed_distance(cents[f]) >= 0.0);
            let mut any = NONE;
            let mut same = NONE;
            for &g in &nbr[f] {
                if g == NONE || piece[g as usize] == NONE {
                    continue;
                }
                let gp = piece[g as usize];
                any = any.min(gp);
                let gs = side_plane[f].map(|p| p.signed_distance(cents[g as usize]) >= 0.0);
                if gs == side {
                    same = same.min(gp);
                }
            }
            let pick = if same != NONE { same } else { any };
            if pick != NONE {
                piece[f] = pick;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    // Faces with no piece at all (a segment made only of crossed faces) form piece 0.
    for p in piece.iter_mut() {
        if *p == NONE {
            *p = 0;
            count = count.max(1);
        }
    }
    (piece, count)
}

/// Axis marches over the segments `segments` of `labels` (module docs): every segment whose
/// sections step along its axis is split into pieces; the largest piece keeps the segment's
/// label, the others get new labels from `next` on. Returns the next free label.
///
/// ```
/// use meshseg_mesh_core::{DVec3, TriMesh};
/// use meshseg_plane_march::axis::{AxisMarch, axis_split};
///
/// // A thin cylinder standing on a wide one: a shaft with one shoulder.
/// let mut pos = Vec::new();
/// let mut faces = Vec::new();
/// let n = 32;
/// let rings = [(1.0, 0.0), (1.0, 0.5), (1.0, 1.0), (0.4, 1.0), (0.4, 1.5), (0.4, 2.0), (0.4, 2.5), (0.4, 3.0)];
/// for &(r, z) in &rings {
///     for i in 0..n {
///         let a = i as f64 * std::f64::consts::TAU / n as f64;
///         pos.push(DVec3::new(r * a.cos(), r * a.sin(), z));
///     }
/// }
/// for j in 0..rings.len() as u32 - 1 {
///     for i in 0..n {
///         let (a, b) = (j * n + i, j * n + (i + 1) % n);
///         faces.push([a, b, b + n]);
///         faces.push([a, b + n, a + n]);
///     }
/// }
/// let (bottom, top) = (pos.len() as u32, pos.len() as u32 + 1);
/// pos.push(DVec3::ZERO);
/// pos.push(DVec3::new(0.0, 0.0, 3.0));
/// let last = (rings.len() as u32 - 1) * n;
/// for i in 0..n {
///     faces.push([bottom, (i + 1) % n, i]);
///     faces.push([top, last + i, last + (i + 1) % n]);
/// }
/// let mesh = TriMesh::new(pos, faces)?;
/// let mut labels = vec![0; mesh.num_faces()];
/// let next = axis_split(&mesh, &mut labels, &[0], 1, &AxisMarch::DEFAULT);
/// assert_eq!(next, 2);
/// // The wide base and the thin shaft are told apart.
/// let c = mesh.face_centroid(meshseg_mesh_core::FaceId::new(0));
/// assert!(c.z < 1.0);
/// assert_ne!(labels[0], labels[mesh.num_faces() - 1]);
/// # Ok::<(), meshseg_mesh_core::MeshError>(())
/// ```
pub fn axis_split(
    mesh: &TriMesh,
    labels: &mut [u32],
    segments: &[u32],
    mut next: u32,
    options: &AxisMarch,
) -> u32 {
    let step = crate::march::marching_step(options.step_factor, mesh.total_area());
    for &seg in segments {
        let faces: Vec<usize> = (0..labels.len()).filter(|&f| labels[f] == seg).collect();
        if faces.len() < 4 {
            continue;
        }
        // The segment as a mesh of its own.
        let sub = faces.iter().map(|&f| mesh.faces()[f]);
        let Ok(Submesh { mesh: m, .. }) = mesh.submesh(sub, VertexOrder::FirstUse) else {
            continue;
        };
        let Ok(t) = Topology::with_options(&m, TopologyOptions::LENIENT) else {
            continue;
        };
        let trace = axis_trace(&m, &t, step, options);
        tracing::debug!(
            segment = seg,
            planes = trace.offsets.len(),
            cuts = trace.cuts.len(),
            "axis march"
        );
        if trace.cuts.is_empty() {
            continue;
        }
        let (piece, count) = pieces(&m, &t, &trace, step);
        if count < 2 {
            continue;
        }
        let fa = m.face_areas();
        let mut area = vec![0.0; count as usize];
        for (f, &p) in piece.iter().enumerate() {
            area[p as usize] += fa[f];
        }
        let keep = (0..count)
            .max_by(|&a, &b| {
                area[a as usize]
                    .total_cmp(&area[b as usize])
                    .then(b.cmp(&a))
            })
            .unwrap_or(0);
        let mut label_of = vec![seg; count as usize];
        for p in 0..count {
            if p != keep {
                label_of[p as usize] = next;
                next += 1;
            }
        }
        for (i, &f) in faces.iter().enumerate() {
            labels[f] = label_of[piece[i] as usize];
        }
    }
    next
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distinct_axis_of_a_flat_and_of_a_long_body() {
        // Long along x: the largest eigenvalue stands out.
        let long = [[4.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.1]];
        assert!(distinct_axis(long).x.abs() > 0.999);
        // Flat across z: the smallest stands out.
        let flat = [[4.0, 0.0, 0.0], [0.0, 4.2, 0.0], [0.0, 0.0, 0.5]];
        assert!(distinct_axis(flat).z.abs() > 0.999);
        // Rotated: a body long along (1, 1, 0).
        let s = 0.5f64.sqrt();
        let r = [[2.5, 1.5, 0.0], [1.5, 2.5, 0.0], [0.0, 0.0, 1.0]];
        let a = distinct_axis(r);
        assert!((a.dot(DVec3::new(s, s, 0.0))).abs() > 0.999, "{a:?}");
    }

    #[test]
    fn encloses_the_origin() {
        let sq = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        assert!(encloses(&sq));
        let off = [(1.0, -1.0), (3.0, -1.0), (3.0, 1.0), (1.0, 1.0)];
        assert!(!encloses(&off));
    }
}
