//! Geodesic paths traced down a distance field, and arc-length resampling.
//!
//! [`trace_path`] follows the steepest descent of the distance field's piecewise-linear
//! interpolant (Kimmel & Sethian 1998 back-track the geodesic along `-∇T` the same way): from
//! a vertex it enters the incident face whose gradient descends most steeply into that face,
//! walks straight across it to the opposite edge, and continues across the next face. Where
//! no face offers a descent direction that stays inside it (a degenerate gradient: at a ridge,
//! on a flat or degenerate face, at a saddle vertex) it steps along the mesh edge that descends
//! most steeply instead. Every step lowers the interpolated distance, so the path cannot loop;
//! each run of edge points between two vertices is then straightened within its strip of faces
//! (funnel algorithm). The path
//! ends at a vertex where the field has a local minimum on the edge graph, which for a field
//! computed by [`crate::fmm()`] or [`crate::dijkstra`] is a source vertex (distance 0). For point
//! sources ([`crate::Source::Point`]) the path ends at the nearest corner of the source's face.

use meshseg_mesh_core::{DVec3, EdgeId, FaceId, Topology, TriMesh, VertexId};

use crate::error::GeodesicError;

/// Where a point on the surface lies.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Location {
    /// At a mesh vertex.
    Vertex(VertexId),
    /// On an edge, at parameter `t` in `[0, 1]` from the edge's first vertex
    /// (`topo.edges()[edge][0]`, the smaller id) to its second.
    Edge {
        /// The edge.
        edge: EdgeId,
        /// Parameter along the edge.
        t: f64,
    },
    /// Inside a face, with barycentric coordinates of its corners in face order.
    Face {
        /// The face.
        face: FaceId,
        /// Barycentric coordinates (non-negative, summing to 1).
        barycentric: [f64; 3],
    },
}

/// A point on the surface: its position and the mesh element it lies on.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Position in space.
    pub position: DVec3,
    /// The vertex, edge or face holding the point.
    pub location: Location,
}

/// A polyline on the surface, each point with its mesh element.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GeodesicPath {
    /// The points, from the start of the path to its end. For [`trace_path`]: from the start
    /// vertex to a source; consecutive points share a face.
    pub points: Vec<SurfacePoint>,
}

impl GeodesicPath {
    /// Length of the polyline (sum of its segment lengths).
    pub fn length(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1].position - w[0].position).length())
            .sum()
    }

    /// The point positions in order.
    pub fn positions(&self) -> Vec<DVec3> {
        self.points.iter().map(|p| p.position).collect()
    }
}

/// Resamples a polyline at a uniform arc-length `step`: points at arc length `0, step,
/// 2 step, …` from the first point, then the last point (unless the last sample already lies
/// within `1e-9` of the total length from it). Both ends are kept.
///
/// The paper samples marching paths every `0.25 * sqrt(0.005 * area)` (its §3.2). A `step`
/// that is not positive and finite, or a polyline of fewer than two points, returns the input
/// unchanged.
pub fn resample(points: &[DVec3], step: f64) -> Vec<DVec3> {
    if points.len() < 2 || !(step > 0.0 && step.is_finite()) {
        return points.to_vec();
    }
    let total: f64 = points.windows(2).map(|w| (w[1] - w[0]).length()).sum();
    let mut out = Vec::with_capacity((total / step) as usize + 2);
    out.push(points[0]);
    let mut next = step; // arc length of the next sample
    let mut acc = 0.0; // arc length at the start of the current segment
    let tol = 1e-9 * total;
    for w in points.windows(2) {
        let len = (w[1] - w[0]).length();
        while next < acc + len && next < total - tol {
            let s = (next - acc) / len;
            out.push(w[0].lerp(w[1], s));
            next += step;
        }
        acc += len;
    }
    out.push(points[points.len() - 1]);
    out
}

/// Current position of the tracer.
#[derive(Copy, Clone, Debug)]
enum Cur {
    Vertex(u32),
    /// On edge `e` = `(a, b)` (a < b), at `(1 - t) a + t b`, `0 < t < 1`.
    Edge {
        e: u32,
        a: u32,
        b: u32,
        t: f64,
    },
}

/// Traces the geodesic from vertex `from` back to the source set of `distances` by steepest
/// descent across faces, then shortens it within the strip of faces it crossed.
///
/// The descent follows `-∇T` of the field's piecewise-linear interpolant (Kimmel & Sethian
/// 1998 back-track geodesics along `-∇T` the same way): from a vertex it enters the incident
/// face whose gradient descends most steeply into that face, crosses it in a straight line to
/// the opposite edge, and continues across the next face. Where no face offers a descent
/// direction that stays inside it (a degenerate gradient: along a valley of the interpolant,
/// on a flat or degenerate face, at a saddle) it steps along the most steeply descending mesh
/// edge instead. Every step lowers the interpolated distance, and a hard step cap finishes
/// along the edge graph, so the tracer cannot loop. Each run of edge points between two
/// vertices of the result is then unfolded into the plane and replaced by the shortest path
/// through the same edges (the funnel algorithm), which removes the zig-zag of the
/// piecewise-linear gradient (on a plane such runs become exactly straight).
///
/// `distances` has one value per vertex, e.g. from [`crate::fmm()`]; infinite values are never
/// descended into. The returned path starts at `from` and ends at a vertex where the field has
/// a local minimum (a source for fields from this crate); a path from a source is that single
/// point.
///
/// # Errors
/// [`GeodesicError::DistancesLength`] if `distances` does not have one value per vertex,
/// [`GeodesicError::VertexOutOfRange`] for a bad `from`, [`GeodesicError::Unreachable`] if
/// `distances[from]` is infinite or NaN.
pub fn trace_path(
    mesh: &TriMesh,
    topo: &Topology,
    distances: &[f64],
    from: VertexId,
) -> Result<GeodesicPath, GeodesicError> {
    let n = mesh.num_vertices();
    if distances.len() != n {
        return Err(GeodesicError::DistancesLength {
            len: distances.len(),
            num_vertices: n,
        });
    }
    if from.to_usize() >= n {
        return Err(GeodesicError::VertexOutOfRange {
            vertex: from,
            num_vertices: n,
        });
    }
    let d0 = distances[from.to_usize()];
    if !d0.is_finite() {
        return Err(GeodesicError::Unreachable {
            vertex: from,
            distance: d0,
        });
    }
    let tracer = Tracer {
        mesh,
        topo,
        d: distances,
    };
    Ok(tracer.run(from.0))
}

struct Tracer<'a> {
    mesh: &'a TriMesh,
    topo: &'a Topology,
    d: &'a [f64],
}

/// A step chosen at the current point.
enum Step {
    /// Across face `f` to the point with these barycentric coordinates.
    Face { f: u32, bary: [f64; 3] },
    /// Along the edge graph to a vertex.
    ToVertex(u32),
    /// No descent: the end.
    Stop,
}

impl Tracer<'_> {
    fn run(&self, from: u32) -> GeodesicPath {
        let mut trail = vec![Cur::Vertex(from)];
        let mut cur = Cur::Vertex(from);
        let mut value = self.d[from as usize];
        // Every step lowers the value, but a hard cap keeps termination independent of
        // floating-point subtleties; past it the path finishes along the edge graph.
        let max_steps = 4 * (self.mesh.num_faces() + self.mesh.num_vertices()) + 16;
        let mut steps = 0;
        loop {
            steps += 1;
            let step = if steps > max_steps {
                self.graph_step(cur, value)
            } else {
                self.choose(cur, value)
            };
            let next = match step {
                Step::Stop => break,
                Step::ToVertex(v) => Cur::Vertex(v),
                Step::Face { f, bary } => match self.at_bary(f, bary) {
                    Some(c) if self.value(c) < value => c,
                    // No strict progress (rounding): fall back to the edge graph.
                    _ => match self.graph_step(cur, value) {
                        Step::ToVertex(v) => Cur::Vertex(v),
                        _ => break,
                    },
                },
            };
            cur = next;
            value = self.value(cur);
            trail.push(cur);
        }
        let trail = self.straighten(&trail);
        GeodesicPath {
            points: trail.into_iter().map(|c| self.point(c)).collect(),
        }
    }

    fn value(&self, c: Cur) -> f64 {
        match c {
            Cur::Vertex(v) => self.d[v as usize],
            Cur::Edge { a, b, t, .. } => (1.0 - t) * self.d[a as usize] + t * self.d[b as usize],
        }
    }

    fn point(&self, c: Cur) -> SurfacePoint {
        let pos = self.mesh.positions();
        match c {
            Cur::Vertex(v) => SurfacePoint {
                position: pos[v as usize],
                location: Location::Vertex(VertexId(v)),
            },
            Cur::Edge { e, a, b, t } => SurfacePoint {
                position: pos[a as usize].lerp(pos[b as usize], t),
                location: Location::Edge { edge: EdgeId(e), t },
            },
        }
    }

    /// Steepest descent along the edge graph: from a vertex to its lowest lower neighbour, from
    /// an edge point to the lower end of its edge.
    fn graph_step(&self, cur: Cur, value: f64) -> Step {
        match cur {
            Cur::Vertex(v) => {
                let mut best: Option<(f64, u32)> = None;
                for &w in self.topo.vertex_neighbors(VertexId(v)) {
                    let dw = self.d[w as usize];
                    if dw < value && best.is_none_or(|(bd, _)| dw < bd) {
                        best = Some((dw, w));
                    }
                }
                match best {
                    Some((_, w)) => Step::ToVertex(w),
                    None => Step::Stop,
                }
            }
            Cur::Edge { a, b, .. } => {
                if self.d[a as usize] <= self.d[b as usize] {
                    Step::ToVertex(a)
                } else {
                    Step::ToVertex(b)
                }
            }
        }
    }

    /// The steepest descent step from `cur`.
    fn choose(&self, cur: Cur, value: f64) -> Step {
        let pos = self.mesh.positions();
        let faces = self.mesh.faces();
        let mut best_slope = 0.0;
        let mut best = Step::Stop;
        // Edge-graph candidates.
        match cur {
            Cur::Vertex(v) => {
                if value <= 0.0 {
                    return Step::Stop;
                }
                let pv = pos[v as usize];
                for &w in self.topo.vertex_neighbors(VertexId(v)) {
                    let dw = self.d[w as usize];
                    if dw < value {
                        let len = (pos[w as usize] - pv).length();
                        let slope = if len > 0.0 {
                            (value - dw) / len
                        } else {
                            f64::INFINITY
                        };
                        if slope > best_slope {
                            best_slope = slope;
                            best = Step::ToVertex(w);
                        }
                    }
                }
            }
            Cur::Edge { a, b, .. } => {
                let (da, db) = (self.d[a as usize], self.d[b as usize]);
                let len = (pos[b as usize] - pos[a as usize]).length();
                let slope = if len > 0.0 {
                    (da - db).abs() / len
                } else {
                    f64::INFINITY
                };
                if da != db {
                    best_slope = slope;
                    best = Step::ToVertex(if da < db { a } else { b });
                }
            }
        }
        // Face candidates: a face step is taken when at least as steep as the best edge.
        let mut try_face = |f: u32, bary: [f64; 3]| {
            let tri = faces[f as usize];
            let dv = [
                self.d[tri[0] as usize],
                self.d[tri[1] as usize],
                self.d[tri[2] as usize],
            ];
            if !dv.iter().all(|x| x.is_finite()) {
                return;
            }
            let p = [
                pos[tri[0] as usize],
                pos[tri[1] as usize],
                pos[tri[2] as usize],
            ];
            let nrm = (p[1] - p[0]).cross(p[2] - p[0]);
            let area2 = nrm.length();
            let scale = (p[1] - p[0])
                .length_squared()
                .max((p[2] - p[0]).length_squared());
            if area2.is_nan() || area2 <= 1e-12 * scale {
                return;
            }
            let nu = nrm / area2;
            let gphi = [
                nu.cross(p[2] - p[1]) / area2,
                nu.cross(p[0] - p[2]) / area2,
                nu.cross(p[1] - p[0]) / area2,
            ];
            let g = gphi[0] * dv[0] + gphi[1] * dv[1] + gphi[2] * dv[2];
            let slope = g.length();
            if slope.is_nan() || slope <= best_slope {
                return;
            }
            let dir = -g;
            let db = [gphi[0].dot(dir), gphi[1].dot(dir), gphi[2].dot(dir)];
            let dmax = db.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let eps = 1e-9 * dmax;
            // The direction must enter the face where the point is on its border.
            for i in 0..3 {
                if bary[i] <= 1e-12 && db[i] < -eps {
                    return;
                }
            }
            let mut s = f64::INFINITY;
            let mut exit = usize::MAX;
            for i in 0..3 {
                if db[i] < -eps && bary[i] > 1e-12 {
                    let si = bary[i] / -db[i];
                    if si < s {
                        s = si;
                        exit = i;
                    }
                }
            }
            if exit == usize::MAX || !s.is_finite() {
                return;
            }
            let mut nb = [0.0; 3];
            for i in 0..3 {
                nb[i] = (bary[i] + s * db[i]).max(0.0);
            }
            nb[exit] = 0.0;
            let sum = nb[0] + nb[1] + nb[2];
            if sum.is_nan() || sum <= 0.0 {
                return;
            }
            for x in &mut nb {
                *x /= sum;
            }
            best_slope = slope;
            best = Step::Face { f, bary: nb };
        };
        match cur {
            Cur::Vertex(v) => {
                for &f in self.topo.vertex_faces(VertexId(v)) {
                    let tri = faces[f as usize];
                    let mut bary = [0.0; 3];
                    for i in 0..3 {
                        if tri[i] == v {
                            bary[i] = 1.0;
                        }
                    }
                    try_face(f, bary);
                }
            }
            Cur::Edge { e, a, b, t } => {
                for f in self.topo.edge_faces_raw()[e as usize] {
                    if f == u32::MAX {
                        continue;
                    }
                    let tri = faces[f as usize];
                    let mut bary = [0.0; 3];
                    for i in 0..3 {
                        if tri[i] == a {
                            bary[i] = 1.0 - t;
                        } else if tri[i] == b {
                            bary[i] = t;
                        }
                    }
                    try_face(f, bary);
                }
            }
        }
        best
    }

    /// Shortens the traced path within the strip of faces it crosses: every run of edge points
    /// between two vertices is unfolded into the plane and replaced by the shortest path
    /// through the same edges (the funnel algorithm), which bends only at strip vertices.
    fn straighten(&self, trail: &[Cur]) -> Vec<Cur> {
        let mut out = Vec::with_capacity(trail.len());
        let mut i = 0;
        while i < trail.len() {
            out.push(trail[i]);
            if !matches!(trail[i], Cur::Vertex(_)) {
                i += 1;
                continue;
            }
            // The next vertex of the trail.
            let Some(j) = (i + 1..trail.len()).find(|&j| matches!(trail[j], Cur::Vertex(_))) else {
                out.extend_from_slice(&trail[i + 1..]);
                break;
            };
            if j > i + 1 {
                match self.funnel(&trail[i..=j]) {
                    Some(run) => out.extend(run),
                    None => out.extend_from_slice(&trail[i + 1..j]),
                }
            }
            i = j;
        }
        out
    }

    /// The shortest path through the edges of `run` (vertex, edge points, vertex), without
    /// its two end vertices; `None` if the strip cannot be rebuilt.
    fn funnel(&self, run: &[Cur]) -> Option<Vec<Cur>> {
        let faces = self.mesh.faces();
        let pos = self.mesh.positions();
        let (Cur::Vertex(v0), Cur::Vertex(v1)) = (run[0], run[run.len() - 1]) else {
            return None;
        };
        let edges: Vec<(u32, u32, u32)> = run[1..run.len() - 1]
            .iter()
            .map(|c| match *c {
                Cur::Edge { e, a, b, .. } => Some((e, a, b)),
                Cur::Vertex(_) => None,
            })
            .collect::<Option<_>>()?;
        let ef = self.topo.edge_faces_raw();
        let has = |f: u32, v: u32| f != u32::MAX && faces[f as usize].contains(&v);
        let shares = |f: u32, e: u32| ef[e as usize].contains(&f);
        // The faces of the strip: one before each edge point and one after the last.
        let mut strip = Vec::with_capacity(edges.len() + 1);
        let first = *ef[edges[0].0 as usize].iter().find(|&&f| has(f, v0))?;
        strip.push(first);
        for w in edges.windows(2) {
            let prev = *strip.last()?;
            let f = *ef[w[0].0 as usize]
                .iter()
                .find(|&&f| f != u32::MAX && shares(f, w[1].0) && f != prev)?;
            strip.push(f);
        }
        let last = *ef[edges[edges.len() - 1].0 as usize]
            .iter()
            .find(|&&f| has(f, v1) && f != *strip.last().unwrap())?;
        strip.push(last);

        // Unfold: 2D positions of the current face's corners.
        let len = |a: u32, b: u32| (pos[a as usize] - pos[b as usize]).length();
        let tri = faces[first as usize];
        let (l01, l02, l12) = (
            len(tri[0], tri[1]),
            len(tri[0], tri[2]),
            len(tri[1], tri[2]),
        );
        let x2 = (l01 * l01 + l02 * l02 - l12 * l12) / (2.0 * l01);
        let y2 = (l02 * l02 - x2 * x2).max(0.0).sqrt();
        let mut cur: [(u32, [f64; 2]); 3] = [
            (tri[0], [0.0, 0.0]),
            (tri[1], [l01, 0.0]),
            (tri[2], [x2, y2]),
        ];
        let at = |cur: &[(u32, [f64; 2]); 3], v: u32| cur.iter().find(|c| c.0 == v).map(|c| c.1);
        let start = at(&cur, v0)?;
        // Portals (left, right) with their vertices, in travel order.
        let mut portals: Vec<([f64; 2], [f64; 2], u32, u32)> = Vec::with_capacity(edges.len());
        let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
            (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
        };
        let mut ends: Vec<([f64; 2], [f64; 2])> = Vec::with_capacity(edges.len());
        for (k, &(_, a, b)) in edges.iter().enumerate() {
            let (pa, pb) = (at(&cur, a)?, at(&cur, b)?);
            let apex = cur.iter().find(|c| c.0 != a && c.0 != b)?.1;
            ends.push((pa, pb));
            // Seen from the apex of the face we leave, a is on the right if (a, b) turns
            // counter-clockwise.
            if cross(apex, pa, pb) > 0.0 {
                portals.push((pb, pa, b, a));
            } else {
                portals.push((pa, pb, a, b));
            }
            // Unfold the next face across (a, b), away from the apex.
            let g = faces[strip[k + 1] as usize];
            let x = *g.iter().find(|&&v| v != a && v != b)?;
            let (ra, rb) = (len(a, x), len(b, x));
            let d = len(a, b);
            let ex = [(pb[0] - pa[0]) / d, (pb[1] - pa[1]) / d];
            let mut ey = [-ex[1], ex[0]];
            if (apex[0] - pa[0]) * ey[0] + (apex[1] - pa[1]) * ey[1] > 0.0 {
                ey = [-ey[0], -ey[1]];
            }
            let s = (ra * ra - rb * rb + d * d) / (2.0 * d);
            let h = (ra * ra - s * s).max(0.0).sqrt();
            let px = [pa[0] + s * ex[0] + h * ey[0], pa[1] + s * ex[1] + h * ey[1]];
            cur = [(a, pa), (b, pb), (x, px)];
        }
        let end = at(&cur, v1)?;

        // Simple funnel: corners are (portal index, vertex, 2D position).
        let n = portals.len();
        let portal = |i: usize| -> ([f64; 2], [f64; 2], u32, u32) {
            if i < n {
                portals[i]
            } else {
                (end, end, v1, v1)
            }
        };
        let mut corners: Vec<(usize, u32, [f64; 2])> = Vec::new();
        let mut apex = start;
        let (mut left, mut left_i, mut left_v) = (start, usize::MAX, v0);
        let (mut right, mut right_i, mut right_v) = (start, usize::MAX, v0);
        let mut i = 0;
        let mut guard = 0;
        while i <= n {
            guard += 1;
            if guard > 4 * (n + 2) * (n + 2) {
                return None;
            }
            let (l, r, lv, rv) = portal(i);
            // Right side.
            if cross(apex, right, r) >= 0.0 {
                if apex == right || cross(apex, left, r) <= 0.0 {
                    (right, right_i, right_v) = (r, i, rv);
                } else {
                    corners.push((left_i, left_v, left));
                    apex = left;
                    (right, right_i, right_v) = (left, left_i, left_v);
                    i = left_i.wrapping_add(1);
                    continue;
                }
            }
            // Left side.
            if cross(apex, left, l) <= 0.0 {
                if apex == left || cross(apex, right, l) >= 0.0 {
                    (left, left_i, left_v) = (l, i, lv);
                } else {
                    corners.push((right_i, right_v, right));
                    apex = right;
                    (left, left_i, left_v) = (right, right_i, right_v);
                    i = right_i.wrapping_add(1);
                    continue;
                }
            }
            i += 1;
        }

        // Back to surface points: each portal is crossed by the segment between the corners
        // around it, or passes through a corner.
        let mut out = Vec::with_capacity(n);
        let mut seg_start = start;
        let mut ci = 0;
        for (k, &(e, a, b)) in edges.iter().enumerate() {
            while ci < corners.len() && corners[ci].0 < k {
                ci += 1;
            }
            if ci < corners.len() && corners[ci].0 == k {
                let v = corners[ci].1;
                if !matches!(out.last(), Some(Cur::Vertex(w)) if *w == v) {
                    out.push(Cur::Vertex(v));
                }
                seg_start = corners[ci].2;
                continue;
            }
            let seg_end = corners.get(ci).map_or(end, |c| c.2);
            let (pa, pb) = ends[k];
            let dir = [seg_end[0] - seg_start[0], seg_end[1] - seg_start[1]];
            let ab = [pb[0] - pa[0], pb[1] - pa[1]];
            let den = ab[0] * dir[1] - ab[1] * dir[0];
            let num = (seg_start[0] - pa[0]) * dir[1] - (seg_start[1] - pa[1]) * dir[0];
            let t = if den != 0.0 {
                (num / den).clamp(0.0, 1.0)
            } else {
                0.5
            };
            const SNAP: f64 = 1e-9;
            let c = if t <= SNAP {
                Cur::Vertex(a)
            } else if t >= 1.0 - SNAP {
                Cur::Vertex(b)
            } else {
                Cur::Edge { e, a, b, t }
            };
            if let Cur::Vertex(v) = c
                && matches!(out.last(), Some(Cur::Vertex(w)) if *w == v)
            {
                continue;
            }
            out.push(c);
        }
        // No repeated end vertices.
        while matches!(out.last(), Some(Cur::Vertex(w)) if *w == v1) {
            out.pop();
        }
        Some(out)
    }

    /// The tracer position for barycentric coordinates on the border of face `f` (one
    /// coordinate is 0): a vertex if a second one is (nearly) 0, else an edge point.
    fn at_bary(&self, f: u32, bary: [f64; 3]) -> Option<Cur> {
        let tri = self.mesh.faces()[f as usize];
        const SNAP: f64 = 1e-9;
        if let Some(i) = (0..3).find(|&i| bary[i] >= 1.0 - SNAP) {
            return Some(Cur::Vertex(tri[i]));
        }
        let zero = (0..3).find(|&i| bary[i] == 0.0)?;
        let (i, j) = ((zero + 1) % 3, (zero + 2) % 3);
        let (u, w) = (tri[i], tri[j]);
        let e = self.topo.find_edge(VertexId(u), VertexId(w))?;
        // Parameter from the smaller id.
        let (a, b, t) = if u < w {
            (u, w, bary[j])
        } else {
            (w, u, bary[i])
        };
        Some(Cur::Edge { e: e.0, a, b, t })
    }
}
