//! Geodesic paths traced down a distance field, and arc-length resampling.
//!
//! [`trace_path`] follows the steepest descent of the distance field's piecewise-linear
//! interpolant (Kimmel & Sethian 1998 back-track the geodesic along `-∇T` the same way): from
//! a vertex it enters the incident face whose gradient descends most steeply into that face,
//! walks straight across it to the opposite edge, and continues across the next face. Where
//! no face offers a descent direction that stays inside it (a degenerate gradient: at a ridge,
//! on a flat or degenerate face, at a saddle vertex) it steps along the mesh edge that descends
//! most steeply instead. Every step lowers the interpolated distance, so the path cannot loop;
//! it ends at a vertex where the field has a local minimum on the edge graph, which for a field
//! computed by [`crate::fmm`] or [`crate::dijkstra`] is a source vertex (distance 0). For point
//! sources ([`crate::Source::Point`]) the path ends at the nearest corner of the source's face.

use mesh_core::{DVec3, EdgeId, FaceId, Topology, TriMesh, VertexId};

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
/// descent across faces (see the [module docs](self)).
///
/// `distances` has one value per vertex, e.g. from [`crate::fmm`]; infinite values are never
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
        let mut points = vec![self.point(Cur::Vertex(from))];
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
            points.push(self.point(cur));
        }
        GeodesicPath { points }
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
