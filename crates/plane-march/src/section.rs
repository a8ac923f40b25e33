//! Cross-sections (paper §3.4): the closed contour where a plane meets the mesh, traced from one
//! face, and its area.
//!
//! ## Reading and robustness choices
//! - **Only the loop through the start face.** A plane usually meets a mesh in several loops
//!   (both legs of a figure, an arm and the torso). The paper traces from the edge next to the
//!   path point until the contour closes; [`SectionTracer::trace`] does exactly that, walking
//!   from the start face to the neighbour across its exit edge, so only the loop through the
//!   start face is ever visited and no other loop can be picked by mistake.
//! - **No vertex is ever on the plane** (symbolic perturbation): a vertex is on the positive side
//!   when its signed distance is `>= 0`, on the negative side otherwise. With a strict side for
//!   every vertex, every face is crossed on exactly zero or two edges, so the walk is always
//!   well defined, whatever the number of vertices lying exactly on the plane (a plane through a
//!   vertex, along an edge, or tangent to the mesh). Crossing points are interpolated from the
//!   edge's smaller vertex id, so the same edge gives the same bits from both faces.
//! - **Mesh boundaries.** When the walk leaves the mesh through a boundary edge, it goes back to
//!   the start face and walks the other way until the boundary again; the section is then
//!   marked open ([`CrossSection::closed`] is `false`) and its area is that of the polygon closed
//!   by the chord between the two boundary points.
//! - **Area (Shoelace formula).** The points are projected onto the plane (an orthonormal basis
//!   of the plane, which keeps lengths) and the absolute value of the Shoelace sum is halved.

use meshseg_mesh_core::{DVec3, EdgeId, FaceId, Topology, TriMesh};

/// A plane through `origin` with unit `normal`; the marching direction is `+normal`.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Plane {
    /// A point of the plane (the marching-path point `p_k`).
    pub origin: DVec3,
    /// The unit normal (`n_k`, pointing in the marching direction).
    pub normal: DVec3,
}

impl Plane {
    /// A plane through `origin` with normal `normal` (normalised here); `None` when `normal`
    /// is zero or not finite.
    pub fn new(origin: DVec3, normal: DVec3) -> Option<Self> {
        let normal = normal.try_normalize()?;
        Some(Self { origin, normal })
    }

    /// Signed distance of `p` from the plane (positive ahead, in the marching direction).
    #[inline]
    pub fn signed_distance(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.normal)
    }

    /// Whether `p` is on the positive side, under the perturbation rule (distance `>= 0`).
    #[inline]
    pub fn is_positive(&self, p: DVec3) -> bool {
        self.signed_distance(p) >= 0.0
    }

    /// An orthonormal basis `(u, v)` of the plane with `u × v = normal`.
    pub fn basis(&self) -> (DVec3, DVec3) {
        let u = self.normal.any_orthonormal_vector();
        let v = self.normal.cross(u);
        (u, v)
    }
}

/// One traced cross-section: the contour through the start face, in walking order.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSection {
    /// The crossing points, one per crossed edge, in walking order (a closed contour does not
    /// repeat its first point).
    pub points: Vec<DVec3>,
    /// The crossed edges, parallel to [`Self::points`].
    pub edges: Vec<EdgeId>,
    /// The faces the contour passes through, in walking order (each once).
    pub faces: Vec<FaceId>,
    /// Whether the contour closed on itself (`false` when it reached a mesh boundary).
    pub closed: bool,
    /// The area enclosed by the contour projected onto the plane (Shoelace formula).
    pub area: f64,
}

impl CrossSection {
    /// The contour's length (an open contour closed by the chord from its last point to its
    /// first, as for [`Self::area`]).
    pub fn perimeter(&self) -> f64 {
        let n = self.points.len();
        (0..n)
            .map(|i| (self.points[(i + 1) % n] - self.points[i]).length())
            .sum()
    }

    /// The isoperimetric quotient `4 pi area / perimeter^2`: 1 for a circle, about
    /// `pi h / w` for a thin `w` by `h` rectangle (the section across a slab), 0 for an empty
    /// contour.
    pub fn compactness(&self) -> f64 {
        let p = self.perimeter();
        if p > 0.0 {
            (4.0 * std::f64::consts::PI * self.area / (p * p)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

/// Area of a polygon after projection onto `plane` (Shoelace formula; an open chain is closed
/// by the segment from its last point to its first).
pub fn polygon_area(points: &[DVec3], plane: &Plane) -> f64 {
    if points.len() < 3 {
        return 0.0;
    }
    let (u, v) = plane.basis();
    // Centre on the first point to keep the sum well conditioned.
    let o = points[0];
    let proj = |p: DVec3| {
        let d = p - o;
        (d.dot(u), d.dot(v))
    };
    let mut s = 0.0;
    let mut prev = proj(points[points.len() - 1]);
    for &p in points {
        let cur = proj(p);
        s += prev.0 * cur.1 - cur.0 * prev.1;
        prev = cur;
    }
    0.5 * s.abs()
}

/// One traced level-set curve of a scalar field ([`SectionTracer::trace_level`]).
#[derive(Clone, Debug, PartialEq)]
pub struct LevelLoop {
    /// The crossing points, one per crossed edge, in walking order.
    pub points: Vec<DVec3>,
    /// The faces the curve passes through, in walking order.
    pub faces: Vec<FaceId>,
    /// Whether the curve closed on itself.
    pub closed: bool,
    /// The curve's vector area `1/2 Σ x_i × x_{i+1}` (closed by its chord when open), oriented
    /// like the integral of the face normals over the low side (see
    /// [`SectionTracer::trace_level`]).
    pub low_vector_area: DVec3,
}

/// The vector area `1/2 Σ (x_i - x_0) × (x_{i+1} - x_0)` of a closed polygon (an open chain
/// is closed by the segment from its last point to its first). Its direction is the normal of
/// the polygon's best plane in the sense of Newell's method, its length the area enclosed
/// once projected there; for a planar polygon it is `area × normal`.
pub fn vector_area(points: &[DVec3]) -> DVec3 {
    let Some(&o) = points.first() else {
        return DVec3::ZERO;
    };
    let mut s = DVec3::ZERO;
    for w in points.windows(2) {
        s += (w[0] - o).cross(w[1] - o);
    }
    0.5 * s
}

/// What decides the sides of a vertex: a plane or a level of a scalar field.
#[derive(Copy, Clone)]
enum Side<'s> {
    Plane(&'s Plane),
    Level(&'s [f64], f64),
}

/// Traces cross-sections of one mesh, caching vertex sides between calls of the same plane.
///
/// Reuse one tracer for many planes: it keeps an `O(V)` scratch array and only touches the
/// vertices next to the traced contour, so a trace costs `O(contour length)`.
pub struct SectionTracer<'a> {
    mesh: &'a TriMesh,
    topo: &'a Topology,
    dist: Vec<f64>,
    touched: Vec<u32>,
    stamp: Vec<u32>,
    generation: u32,
}

impl<'a> SectionTracer<'a> {
    /// A tracer for `mesh` with its `topo`.
    pub fn new(mesh: &'a TriMesh, topo: &'a Topology) -> Self {
        Self {
            mesh,
            topo,
            dist: vec![f64::NAN; mesh.num_vertices()],
            touched: Vec::new(),
            stamp: vec![0; mesh.num_faces()],
            generation: 0,
        }
    }

    fn reset(&mut self) {
        for &v in &self.touched {
            self.dist[v as usize] = f64::NAN;
        }
        self.touched.clear();
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.fill(0);
            self.generation = 1;
        }
    }

    #[inline]
    fn d(&mut self, side: Side<'_>, v: u32) -> f64 {
        let x = self.dist[v as usize];
        if !x.is_nan() {
            return x;
        }
        let x = match side {
            Side::Plane(plane) => plane.signed_distance(self.mesh.positions()[v as usize]),
            Side::Level(values, level) => {
                let x = values.get(v as usize).map_or(f64::INFINITY, |&x| x - level);
                if x.is_nan() { f64::INFINITY } else { x }
            }
        };
        self.dist[v as usize] = x;
        self.touched.push(v);
        x
    }

    /// The two local edge indices of face `f` crossed by the plane, if any.
    fn crossed(&mut self, side: Side<'_>, f: FaceId) -> Option<[usize; 2]> {
        let tri = self.mesh.faces()[f.to_usize()];
        let s = [0, 1, 2].map(|i| self.d(side, tri[i]) >= 0.0);
        let mut out = [usize::MAX; 2];
        let mut n = 0;
        for i in 0..3 {
            if s[i] != s[(i + 1) % 3] {
                out[n.min(1)] = i;
                n += 1;
            }
        }
        (n == 2).then_some(out)
    }

    /// The crossing point on edge `e` (interpolated from its smaller vertex).
    fn crossing(&mut self, side: Side<'_>, e: EdgeId) -> DVec3 {
        let [a, b] = self.topo.edge_vertices(e);
        let da = self.d(side, a.0);
        let db = self.d(side, b.0);
        let pa = self.mesh.position(a);
        let pb = self.mesh.position(b);
        let den = da - db;
        let t = if den != 0.0 {
            (da / den).clamp(0.0, 1.0)
        } else {
            0.5
        };
        pa + (pb - pa) * t
    }

    /// Whether `plane` crosses face `f` (under the perturbation rule).
    pub fn crosses(&mut self, plane: &Plane, f: FaceId) -> bool {
        self.reset();
        self.crossed(Side::Plane(plane), f).is_some()
    }

    /// Traces the contour of `plane` through face `start`; `None` when the plane does not cross
    /// `start` (or `start` is out of range).
    ///
    /// The walk visits each face at most once, so it ends on any mesh, manifold or not.
    pub fn trace(&mut self, plane: &Plane, start: FaceId) -> Option<CrossSection> {
        let (points, edges, faces, closed) = self.trace_side(Side::Plane(plane), start)?;
        let area = polygon_area(&points, plane);
        Some(CrossSection {
            points,
            edges,
            faces,
            closed,
            area,
        })
    }

    /// Traces the level-set curve `values[v] = level` of a per-vertex scalar field (linear on
    /// each face) through face `start`: the same walk as [`Self::trace`], with a vertex on the
    /// positive side when `values[v] >= level` (NaN and missing values count as `+inf`).
    /// `None` when the level does not cross `start`.
    ///
    /// [`LevelLoop::low_vector_area`] is the vector area of the curve oriented so that, on a
    /// mesh whose faces are oriented consistently, it equals the integral of the unit face
    /// normal over the low side (`values < level`) when that side is a disc (Stokes: both are
    /// `1/2 ∮ x × dx` over its boundary).
    pub fn trace_level(&mut self, values: &[f64], level: f64, start: FaceId) -> Option<LevelLoop> {
        let side = Side::Level(values, level);
        let (points, _edges, faces, closed) = self.trace_side(side, start)?;
        let mut low_vector_area = vector_area(&points);
        // Orientation of the walk: the start face's segment runs from points[0] to points[1];
        // the low side is on its left (seen against the face normal) for a positive sign.
        if points.len() >= 2 {
            let tri = self.mesh.faces()[start.to_usize()];
            let [a, b, c] = self.mesh.triangle(start);
            let normal = (b - a).cross(c - a);
            let low = tri
                .iter()
                .position(|&v| self.d(side, v) < 0.0)
                .map(|i| self.mesh.positions()[tri[i] as usize]);
            if let Some(low) = low {
                let left = (points[1] - points[0]).cross(low - points[0]).dot(normal);
                if left < 0.0 {
                    low_vector_area = -low_vector_area;
                }
            }
        }
        Some(LevelLoop {
            points,
            faces,
            closed,
            low_vector_area,
        })
    }

    /// The walk shared by [`Self::trace`] and [`Self::trace_level`].
    #[allow(clippy::type_complexity)]
    fn trace_side(
        &mut self,
        side: Side<'_>,
        start: FaceId,
    ) -> Option<(Vec<DVec3>, Vec<EdgeId>, Vec<FaceId>, bool)> {
        self.reset();
        if start.to_usize() >= self.mesh.num_faces() {
            return None;
        }
        let [i0, i1] = self.crossed(side, start)?;
        self.stamp[start.to_usize()] = self.generation;
        let fe = self.topo.face_edges(start);
        let (e0, e1) = (fe[i0], fe[i1]);
        // Forward from `start` leaving through e1.
        let (fwd_pts, fwd_edges, fwd_faces, closed) = self.walk(side, start, e1);
        let mut points = vec![self.crossing(side, e0)];
        let mut edges = vec![e0];
        let mut faces = vec![start];
        if closed {
            points.extend(fwd_pts);
            edges.extend(fwd_edges);
            faces.extend(fwd_faces);
        } else {
            // Backward from `start` leaving through e0, then reverse and join.
            let (bp, be, bf, _) = self.walk(side, start, e0);
            let mut p: Vec<DVec3> = bp.into_iter().rev().collect();
            let mut e: Vec<EdgeId> = be.into_iter().rev().collect();
            let mut f: Vec<FaceId> = bf.into_iter().rev().collect();
            // The backward walk's first point is e0's crossing (already in `points`).
            p.pop();
            e.pop();
            p.extend(points);
            e.extend(edges);
            f.extend(faces);
            points = p;
            edges = e;
            faces = f;
            points.extend(fwd_pts);
            edges.extend(fwd_edges);
            faces.extend(fwd_faces);
        }
        Some((points, edges, faces, closed))
    }

    /// Walks from `start` out through `exit`; returns the crossing points and edges from `exit`
    /// on, the faces after `start`, and whether the walk came back to `start`. The returned
    /// points start with `exit`'s crossing and stop before returning to `start`.
    #[allow(clippy::type_complexity)]
    fn walk(
        &mut self,
        side: Side<'_>,
        start: FaceId,
        mut exit: EdgeId,
    ) -> (Vec<DVec3>, Vec<EdgeId>, Vec<FaceId>, bool) {
        let mut pts = Vec::new();
        let mut edges = Vec::new();
        let mut faces = Vec::new();
        let mut cur = start;
        let limit = self.mesh.num_faces() + 1;
        for _ in 0..limit {
            let [f0, f1] = self.topo.edge_faces(exit);
            let next = if f0 == cur { f1 } else { f0 };
            if !next.is_some() {
                pts.push(self.crossing(side, exit));
                edges.push(exit);
                return (pts, edges, faces, false);
            }
            if next == start {
                return (pts, edges, faces, true);
            }
            pts.push(self.crossing(side, exit));
            edges.push(exit);
            let Some([j0, j1]) = self.crossed(side, next) else {
                // Cannot happen with consistent vertex sides; treat as the end of the mesh.
                return (pts, edges, faces, false);
            };
            let fe = self.topo.face_edges(next);
            let out = if fe[j0] == exit { fe[j1] } else { fe[j0] };
            if self.stamp[next.to_usize()] == self.generation {
                // Only reachable on non-manifold input (an edge with three faces).
                return (pts, edges, faces, false);
            }
            self.stamp[next.to_usize()] = self.generation;
            faces.push(next);
            cur = next;
            exit = out;
        }
        (pts, edges, faces, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    use test_meshes::shapes::{closed_cylinder as cylinder, cone, grid};

    #[test]
    fn compactness_of_a_thin_rectangle() {
        // The section across a 10 by 1 slab: 4 pi 10 / 22^2.
        let s = CrossSection {
            points: vec![
                DVec3::ZERO,
                DVec3::new(10.0, 0.0, 0.0),
                DVec3::new(10.0, 1.0, 0.0),
                DVec3::new(0.0, 1.0, 0.0),
            ],
            edges: Vec::new(),
            faces: Vec::new(),
            closed: true,
            area: 10.0,
        };
        assert!((s.perimeter() - 22.0).abs() < 1e-12);
        assert!((s.compactness() - 40.0 * PI / 484.0).abs() < 1e-12);
        let empty = CrossSection {
            points: Vec::new(),
            area: 0.0,
            ..s
        };
        assert_eq!(empty.compactness(), 0.0);
    }

    #[test]
    fn cylinder_section_area() {
        // A closed cylinder of radius 1, height 4 along z, 64 segments: a horizontal plane meets
        // it in a regular 64-gon.
        let (m, n) = (cylinder(1.0, 4.0, 64, 16), 64.0);
        let t = Topology::new(&m).unwrap();
        let plane = Plane::new(DVec3::new(1.0, 0.0, 1.3), DVec3::Z).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        let start = (0..m.num_faces())
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let s = tr.trace(&plane, start).unwrap();
        assert!(s.closed);
        assert_eq!(s.points.len(), s.faces.len());
        let polygon = 0.5 * n * (2.0 * PI / n).sin();
        assert!((s.area - polygon).abs() < 1e-9, "{} vs {}", s.area, polygon);
        // A regular 64-gon is nearly a circle.
        let side = 2.0 * (PI / n).sin();
        assert!((s.perimeter() - n * side).abs() < 1e-9);
        assert!(s.compactness() > 0.998 && s.compactness() <= 1.0);
        // Every crossing point lies on the plane and on the unit circle (up to the chord sag).
        for p in &s.points {
            assert!(plane.signed_distance(*p).abs() < 1e-12);
            let r = p.truncate().length();
            assert!(r <= 1.0 + 1e-12 && r > (PI / n).cos() - 1e-12);
        }
        // A tilted plane: an ellipse of area pi r^2 / cos(theta) (polygonised).
        let tilt = 0.5f64;
        let plane = Plane::new(
            DVec3::new(0.0, 0.0, 2.0),
            DVec3::new(tilt.sin(), 0.0, tilt.cos()),
        )
        .unwrap();
        let start = (0..m.num_faces())
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let s = tr.trace(&plane, start).unwrap();
        assert!(s.closed);
        let ellipse = PI / tilt.cos();
        assert!((s.area - ellipse).abs() / ellipse < 0.01, "{}", s.area);
    }

    #[test]
    fn cone_section_area() {
        // A cone with apex at z = 2 and base radius 1 at z = 0: at height h the section is a
        // disc of radius 1 - h/2.
        let m = cone(1.0, 2.0, 96, 20);
        let t = Topology::new(&m).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        for h in [0.33, 1.01, 1.77] {
            let plane = Plane::new(DVec3::new(0.0, 0.0, h), DVec3::Z).unwrap();
            let start = (0..m.num_faces())
                .map(FaceId::new)
                .find(|&f| tr.crosses(&plane, f))
                .unwrap();
            let s = tr.trace(&plane, start).unwrap();
            assert!(s.closed);
            let r: f64 = 1.0 - h / 2.0;
            let exact = PI * r * r;
            assert!((s.area - exact).abs() / exact < 0.005, "h {h}: {}", s.area);
        }
    }

    #[test]
    fn plane_through_vertices_and_edges() {
        // Rings of the cylinder sit at z = 4 k / 16: a plane at z = 1 passes exactly through a
        // whole ring of vertices and along its edges.
        let m = cylinder(1.0, 4.0, 32, 16);
        let t = Topology::new(&m).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        let plane = Plane::new(DVec3::new(0.0, 0.0, 1.0), DVec3::Z).unwrap();
        let mut traced = 0;
        for f in 0..m.num_faces() {
            let f = FaceId::new(f);
            if let Some(s) = tr.trace(&plane, f) {
                traced += 1;
                assert!(s.closed);
                let polygon = 0.5 * 32.0 * (2.0 * PI / 32.0).sin();
                assert!((s.area - polygon).abs() < 1e-9, "{}", s.area);
                for p in &s.points {
                    assert!(plane.signed_distance(*p).abs() < 1e-12);
                }
            }
        }
        assert!(traced > 0);
        // A plane containing a single vertex of a flat grid (x = 0.5 exactly on a grid line at
        // an angle): sides are still strict and the contour is one open chain.
        let g = grid(8, 8);
        let tg = Topology::new(&g).unwrap();
        let mut tr = SectionTracer::new(&g, &tg);
        let plane = Plane::new(DVec3::new(0.5, 0.5, 0.0), DVec3::new(1.0, 1.0, 0.0)).unwrap();
        let start = (0..g.num_faces())
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let s = tr.trace(&plane, start).unwrap();
        assert!(!s.closed, "a flat grid's section reaches its boundary");
        // The chain goes from boundary to boundary: its ends are on the grid's border.
        let on_border = |p: DVec3| {
            p.x.abs() < 1e-12
                || p.y.abs() < 1e-12
                || (p.x - 1.0).abs() < 1e-12
                || (p.y - 1.0).abs() < 1e-12
        };
        assert!(on_border(s.points[0]) && on_border(*s.points.last().unwrap()));
        for p in &s.points {
            assert!(plane.signed_distance(*p).abs() < 1e-12);
        }
        // Faces are each visited once.
        let mut f = s.faces.clone();
        f.sort();
        f.dedup();
        assert_eq!(f.len(), s.faces.len());
    }

    #[test]
    fn tangent_plane() {
        // The plane z = 4 contains the cylinder's whole top cap: the positive side holds only
        // the cap vertices (distance 0), so no face of the cap is crossed and side faces are
        // crossed along the rim without panicking. The plane z = 5 misses everything.
        let m = cylinder(1.0, 4.0, 16, 4);
        let t = Topology::new(&m).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        let above = Plane::new(DVec3::new(0.0, 0.0, 5.0), DVec3::Z).unwrap();
        assert!((0..m.num_faces()).all(|f| tr.trace(&above, FaceId::new(f)).is_none()));
        let top = Plane::new(DVec3::new(0.0, 0.0, 4.0), DVec3::Z).unwrap();
        for f in 0..m.num_faces() {
            if let Some(s) = tr.trace(&top, FaceId::new(f)) {
                assert!(s.closed);
                assert!(s.area > 0.0 && s.area <= PI);
            }
        }
    }

    #[test]
    fn two_loops_only_the_start_one() {
        // Two cylinders side by side (two components, like two legs): a horizontal plane cuts
        // both; tracing from a face of the first never visits the second.
        let a = cylinder(1.0, 4.0, 24, 8);
        let b = cylinder(0.5, 4.0, 24, 8);
        let na = a.num_vertices() as u32;
        let (mut p, mut f) = a.clone().into_parts();
        let (pb, fb) = b.into_parts();
        p.extend(pb.iter().map(|q| *q + DVec3::new(5.0, 0.0, 0.0)));
        f.extend(fb.iter().map(|t| [t[0] + na, t[1] + na, t[2] + na]));
        let m = TriMesh::new(p, f).unwrap();
        let t = Topology::new(&m).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        let plane = Plane::new(DVec3::new(0.0, 0.0, 1.7), DVec3::Z).unwrap();
        let na_f = a.num_faces();
        let first = (0..na_f)
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let second = (na_f..m.num_faces())
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let s1 = tr.trace(&plane, first).unwrap();
        let s2 = tr.trace(&plane, second).unwrap();
        assert!(s1.faces.iter().all(|f| f.to_usize() < na_f));
        assert!(s2.faces.iter().all(|f| f.to_usize() >= na_f));
        assert!(s1.area > 3.0 * s2.area);
        // And a single bent surface met twice by the plane (a U-shaped strip) gives two chains.
        let g = grid(16, 4);
        let (mut p, f) = g.into_parts();
        for q in &mut p {
            // Bend the unit square around: x in [0, 1] -> a U in the xz plane.
            let ang = q.x * PI;
            *q = DVec3::new(ang.cos(), q.y, -ang.sin());
        }
        let u = TriMesh::new(p, f).unwrap();
        let tu = Topology::new(&u).unwrap();
        let mut tr = SectionTracer::new(&u, &tu);
        let plane = Plane::new(DVec3::new(0.0, 0.0, -0.5), DVec3::Z).unwrap();
        let crossed: Vec<FaceId> = (0..u.num_faces())
            .map(FaceId::new)
            .filter(|&f| tr.crosses(&plane, f))
            .collect();
        let s = tr.trace(&plane, crossed[0]).unwrap();
        assert!(!s.closed);
        assert!(
            s.faces.len() < crossed.len(),
            "the second chain is not visited"
        );
        for p in &s.points {
            assert_eq!(p.x.signum(), s.points[0].x.signum());
        }
    }

    #[test]
    fn level_set_loop_and_orientation() {
        // The field z on a closed cylinder (outward faces): the level 1.3 is a ring. The low side
        // (z < 1.3, the bottom cap and the lower side) has face normals integrating to minus
        // the top's, i.e. -z times the ring's area; the vector area says so whichever face the
        // walk starts from.
        let m = cylinder(1.0, 4.0, 32, 16);
        let t = Topology::new(&m).unwrap();
        let z: Vec<f64> = m.positions().iter().map(|p| p.z).collect();
        let mut tr = SectionTracer::new(&m, &t);
        let polygon = 0.5 * 32.0 * (2.0 * PI / 32.0).sin();
        let mut traced = 0;
        for f in 0..m.num_faces() {
            let Some(l) = tr.trace_level(&z, 1.3, FaceId::new(f)) else {
                continue;
            };
            traced += 1;
            assert!(l.closed);
            assert_eq!(l.points.len(), 64);
            assert!(l.points.iter().all(|p| (p.z - 1.3).abs() < 1e-12));
            let expected = DVec3::new(0.0, 0.0, -polygon);
            assert!(
                (l.low_vector_area - expected).length() < 1e-9,
                "{:?}",
                l.low_vector_area
            );
        }
        assert_eq!(traced, 64);
        // Flipping the faces flips the orientation.
        let (p, f) = m.clone().into_parts();
        let flipped = TriMesh::new(p, f.iter().map(|t| [t[0], t[2], t[1]]).collect()).unwrap();
        let tf = Topology::new(&flipped).unwrap();
        let mut tr = SectionTracer::new(&flipped, &tf);
        let start = (0..flipped.num_faces())
            .map(FaceId::new)
            .find_map(|f| tr.trace_level(&z, 1.3, f))
            .unwrap();
        assert!((start.low_vector_area.z - polygon).abs() < 1e-9);
        // A level outside the field's range crosses nothing; NaN values count as +inf.
        assert!(tr.trace_level(&z, 9.0, FaceId(0)).is_none());
        let nan = vec![f64::NAN; m.num_vertices()];
        assert!((0..m.num_faces()).all(|f| tr.trace_level(&nan, 1.0, FaceId::new(f)).is_none()));
        // vector_area of a planar square is its area times its normal.
        let sq = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        assert!((vector_area(&sq) - DVec3::Z).length() < 1e-15);
        assert_eq!(vector_area(&[]), DVec3::ZERO);
    }

    #[test]
    fn polygon_area_square() {
        let sq = [
            DVec3::new(0.0, 0.0, 3.0),
            DVec3::new(2.0, 0.0, 3.0),
            DVec3::new(2.0, 2.0, 3.0),
            DVec3::new(0.0, 2.0, 3.0),
        ];
        let plane = Plane::new(DVec3::ZERO, DVec3::Z).unwrap();
        assert!((polygon_area(&sq, &plane) - 4.0).abs() < 1e-12);
        let rev: Vec<_> = sq.iter().rev().copied().collect();
        assert!((polygon_area(&rev, &plane) - 4.0).abs() < 1e-12);
        assert_eq!(polygon_area(&sq[..2], &plane), 0.0);
    }
}
