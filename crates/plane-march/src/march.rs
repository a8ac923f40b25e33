//! Marching along a path (§3.3–3.5): a plane at every sample, its cross-section, the areas,
//! `R_k` and the boundary.

use mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};

use crate::boundary::{BoundaryOptions, boundary_of, ratios_lag};
use crate::path::{NormalMode, normals_with, resample};
use crate::section::{CrossSection, Plane, SectionTracer};

/// Options of [`Marcher`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct MarchOptions {
    /// The path sampling step as a multiple of `sqrt(0.005 * area(mesh))` (§4).
    ///
    /// Default value: `0.25` (paper).
    pub step_factor: f64,
    /// `t` of eq. (2): the number of path points before and after `p_k` averaged for `n_k`.
    ///
    /// Default value: `3` (paper).
    pub normal_t: usize,
    /// How `n_k` is estimated.
    ///
    /// Default value: [`NormalMode::Centered`] (eq. 2).
    pub normal_mode: NormalMode,
    /// Boundary detection (eq. 3): `t`, `T_c` and the first tested section.
    ///
    /// Default value: [`BoundaryOptions::PAPER`].
    pub boundary: BoundaryOptions,
    /// A feature point whose first cross-section area exceeds this fraction of the mesh area
    /// is skipped (§4: it lies where there is no salient part).
    ///
    /// Default value: `0.03` (paper).
    pub max_first_area: f64,
    /// The first-area rule looks at the smallest of the first `first_area_samples` sections.
    /// The paper uses the first section only (`1`). At a round tip (a head) the first planes
    /// are perpendicular to the surface and cut the whole tip, so the first section is large
    /// even though a salient part is there; a few sections later it is not.
    ///
    /// Default value: `1` (paper).
    pub first_area_samples: usize,
    /// Take `n_k` from the axis of the part instead of the path: the direction between the
    /// centroids of the geodesic bands (from the feature point, width one step either side)
    /// at the samples before and after `p_k`, each band restricted to its loop through
    /// `p_k`'s face. On a limb the bands are rings around it, so their centroids follow its
    /// axis even where the path itself runs across a flat or round tip (where path-based
    /// normals lie in the surface and the plane cuts the limb lengthwise). Needs the
    /// feature's distance field ([`Marcher::march_points_in_field`]); kept only where it
    /// points along the path.
    ///
    /// Default value: `false` (paper: normals from the path, eq. 2).
    pub level_set_normals: bool,
    /// With [`Self::level_set_normals`], use them only for the first this many samples (the
    /// tip, where path normals fail); `0` for the whole path. Past the tip the bands of a
    /// part meeting the body lean onto the body and smear the jump, so path normals are
    /// better there.
    ///
    /// Default value: `0`.
    pub level_set_samples: usize,
}

impl MarchOptions {
    /// The paper's values (§3.3–3.5, §4).
    pub const PAPER: Self = Self {
        step_factor: 0.25,
        normal_t: 3,
        normal_mode: NormalMode::Centered,
        boundary: BoundaryOptions::PAPER,
        max_first_area: 0.03,
        first_area_samples: 1,
        level_set_normals: false,
        level_set_samples: 0,
    };
    /// The default options (the paper's).
    pub const DEFAULT: Self = Self::PAPER;

    /// Sets [`Self::step_factor`].
    pub const fn with_step_factor(mut self, f: f64) -> Self {
        self.step_factor = f;
        self
    }
    /// Sets [`Self::normal_t`].
    pub const fn with_normal_t(mut self, t: usize) -> Self {
        self.normal_t = t;
        self
    }
    /// Sets [`Self::normal_mode`].
    pub const fn with_normal_mode(mut self, m: NormalMode) -> Self {
        self.normal_mode = m;
        self
    }
    /// Sets [`Self::boundary`].
    pub const fn with_boundary(mut self, b: BoundaryOptions) -> Self {
        self.boundary = b;
        self
    }
    /// Sets [`Self::level_set_normals`].
    pub const fn with_level_set_normals(mut self, on: bool) -> Self {
        self.level_set_normals = on;
        self
    }
    /// Sets [`Self::first_area_samples`].
    pub const fn with_first_area_samples(mut self, n: usize) -> Self {
        self.first_area_samples = n;
        self
    }
    /// Sets [`Self::max_first_area`].
    pub const fn with_max_first_area(mut self, f: f64) -> Self {
        self.max_first_area = f;
        self
    }
}

impl Default for MarchOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One marching plane and its cross-section.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// `p_k`, the path point.
    pub point: DVec3,
    /// `n_k`, the plane normal (unit, pointing along the path).
    pub normal: DVec3,
    /// The face `p_k` lies on (the nearest face).
    pub face: FaceId,
    /// The cross-section traced from that face (or a crossed face next to it); `None` when no
    /// face near `p_k` is crossed by the plane.
    pub section: Option<CrossSection>,
}

impl Sample {
    /// The marching plane of this sample.
    pub fn plane(&self) -> Plane {
        Plane {
            origin: self.point,
            normal: self.normal,
        }
    }

    /// The section's area, NaN when there is no section.
    pub fn area(&self) -> f64 {
        self.section.as_ref().map_or(f64::NAN, |s| s.area)
    }
}

/// Why a march found no boundary to cut at.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Skip {
    /// The first cross-section is larger than [`MarchOptions::max_first_area`] of the mesh area.
    FirstAreaTooLarge,
    /// No `R_k` exceeded the threshold along the whole path.
    NoBoundary,
    /// The path has fewer than three samples (too short to march).
    PathTooShort,
}

impl Skip {
    /// A short lowercase name (`"first-area-too-large"`, ...), used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Skip::FirstAreaTooLarge => "first-area-too-large",
            Skip::NoBoundary => "no-boundary",
            Skip::PathTooShort => "path-too-short",
        }
    }
}

/// The result of marching one path.
#[derive(Clone, Debug, PartialEq)]
pub struct March {
    /// The planes and sections, from the feature point on.
    pub samples: Vec<Sample>,
    /// `R_k` for each sample (see [`crate::boundary::ratios`]).
    pub ratios: Vec<Option<f64>>,
    /// The boundary sample: the first `k` with `R_k > T_c` (and a section to cut along).
    pub boundary: Option<usize>,
    /// Why there is no boundary, if there is none.
    pub skipped: Option<Skip>,
}

impl March {
    /// The section areas (NaN where there is no section).
    pub fn areas(&self) -> Vec<f64> {
        self.samples.iter().map(Sample::area).collect()
    }

    /// The boundary's sample, if there is one.
    pub fn boundary_sample(&self) -> Option<&Sample> {
        self.boundary.map(|k| &self.samples[k])
    }
}

/// Marches planes along paths of one mesh (keeps the scratch buffers between paths).
pub struct Marcher<'a> {
    mesh: &'a TriMesh,
    topo: &'a Topology,
    area: f64,
    options: MarchOptions,
    tracer: SectionTracer<'a>,
    band_stamp: Vec<u32>,
    band_gen: u32,
}

impl<'a> Marcher<'a> {
    /// A marcher for `mesh` and its `topo`.
    pub fn new(mesh: &'a TriMesh, topo: &'a Topology, options: MarchOptions) -> Self {
        Self {
            mesh,
            topo,
            area: mesh.total_area(),
            options,
            tracer: SectionTracer::new(mesh, topo),
            band_stamp: vec![0; mesh.num_faces()],
            band_gen: 0,
        }
    }

    /// The mesh's total area.
    pub fn mesh_area(&self) -> f64 {
        self.area
    }

    /// The sampling step: `step_factor * sqrt(0.005 * area)`.
    pub fn step(&self) -> f64 {
        self.options.step_factor * (0.005 * self.area).sqrt()
    }

    /// Samples `path` (a polyline on the surface, starting at the feature point) every
    /// [`Self::step`] and marches along it.
    pub fn march_path(&mut self, path: &[DVec3]) -> March {
        let pts = resample(path, self.step());
        self.march_points(&pts, true)
    }

    /// Marches along already sampled points. With `check_first`, the first-area rule
    /// ([`MarchOptions::max_first_area`]) applies.
    pub fn march_points(&mut self, points: &[DVec3], check_first: bool) -> March {
        self.march_points_in_field(points, check_first, None)
    }

    /// As [`Self::march_points`], with the geodesic distance field from the feature point
    /// (one value per vertex), which [`MarchOptions::level_set_normals`] needs; without a
    /// field the normals come from the path points only.
    pub fn march_points_in_field(
        &mut self,
        points: &[DVec3],
        check_first: bool,
        field: Option<&[f64]>,
    ) -> March {
        let mut normals = normals_with(points, self.options.normal_t, self.options.normal_mode);
        let mut located = Vec::with_capacity(points.len());
        let mut hint = None;
        for &point in points {
            let (face, v) = locate(self.mesh, self.topo, point, hint);
            hint = Some(v);
            located.push((face, v));
        }
        if self.options.level_set_normals
            && let Some(field) = field.filter(|f| f.len() == self.mesh.num_vertices())
        {
            let h = self.step();
            let centres: Vec<Option<DVec3>> = located
                .iter()
                .map(|&(face, v)| self.band_centroid(field, field[v.to_usize()], h, face))
                .collect();
            let n = points.len();
            let upto = if self.options.level_set_samples == 0 {
                n
            } else {
                self.options.level_set_samples.min(n)
            };
            for (k, nk) in normals.iter_mut().enumerate().take(upto) {
                let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                if let (Some(ca), Some(cb)) = (centres[a], centres[b])
                    && let Some(d) = (cb - ca).try_normalize()
                    && d.dot(*nk) > 0.0
                {
                    *nk = d;
                }
            }
        }
        let mut samples = Vec::with_capacity(points.len());
        for ((&point, &normal), &(face, v)) in points.iter().zip(&normals).zip(&located) {
            let plane = Plane {
                origin: point,
                normal,
            };
            let section = self.section_near(&plane, face, v);
            samples.push(Sample {
                point,
                normal,
                face,
                section,
            });
        }
        let areas: Vec<f64> = samples.iter().map(Sample::area).collect();
        let rs = ratios_lag(&areas, self.options.boundary.t, self.options.boundary.lag);
        if samples.len() < 3 {
            return March {
                samples,
                ratios: rs,
                boundary: None,
                skipped: Some(Skip::PathTooShort),
            };
        }
        let first = areas
            .iter()
            .copied()
            .filter(|a| a.is_finite())
            .take(self.options.first_area_samples.max(1))
            .reduce(f64::min);
        if check_first
            && let Some(a0) = first
            && a0 > self.options.max_first_area * self.area
        {
            return March {
                samples,
                ratios: rs,
                boundary: None,
                skipped: Some(Skip::FirstAreaTooLarge),
            };
        }
        let boundary = boundary_of(&areas, &rs, &self.options.boundary);
        March {
            samples,
            ratios: rs,
            boundary,
            skipped: boundary.is_none().then_some(Skip::NoBoundary),
        }
    }

    /// The area-weighted centroid of the geodesic band `[d - h, d + h]` of `field`, taking
    /// only the band's faces edge-connected to `face` (the loop around the part the path is
    /// on, not other parts at the same distance).
    fn band_centroid(&mut self, field: &[f64], d: f64, h: f64, face: FaceId) -> Option<DVec3> {
        if !d.is_finite() || !face.is_some() {
            return None;
        }
        let faces = self.mesh.faces();
        let in_band = |f: u32| {
            let t = faces[f as usize];
            let ds = t.map(|v| field[v as usize]);
            let lo = ds.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = ds.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            lo <= d + h && hi >= d - h && hi.is_finite()
        };
        if !in_band(face.0) {
            return None;
        }
        self.band_gen = self.band_gen.wrapping_add(1);
        if self.band_gen == 0 {
            self.band_stamp.fill(0);
            self.band_gen = 1;
        }
        let g = self.band_gen;
        let mut stack = vec![face.0];
        self.band_stamp[face.to_usize()] = g;
        let mut acc = DVec3::ZERO;
        let mut area = 0.0;
        let nbr = self.topo.face_neighbors_raw();
        while let Some(f) = stack.pop() {
            let a = self.mesh.face_area(FaceId(f));
            acc += self.mesh.face_centroid(FaceId(f)) * a;
            area += a;
            for &n in &nbr[f as usize] {
                if n != u32::MAX && self.band_stamp[n as usize] != g && in_band(n) {
                    self.band_stamp[n as usize] = g;
                    stack.push(n);
                }
            }
        }
        (area > 0.0).then(|| acc / area)
    }

    /// The section of `plane` through `face`, or through the crossed face nearest to `p_k`
    /// around vertex `v` when `face` is not crossed (the path point lies on a vertex or edge
    /// that the perturbation rule puts on one side).
    fn section_near(&mut self, plane: &Plane, face: FaceId, v: VertexId) -> Option<CrossSection> {
        if let Some(s) = self.tracer.trace(plane, face) {
            return Some(s);
        }
        // Faces around the corners of `face` and around `v`, nearest first.
        let mut cands: Vec<(f64, FaceId)> = Vec::new();
        let mut corners: Vec<VertexId> = self.mesh.face(face).to_vec();
        corners.push(v);
        for c in corners {
            for &g in self.topo.vertex_faces(c) {
                let g = FaceId(g);
                if g != face && !cands.iter().any(|&(_, h)| h == g) {
                    let d = point_triangle_distance(plane.origin, self.mesh.triangle(g));
                    cands.push((d, g));
                }
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        cands
            .into_iter()
            .find_map(|(_, g)| self.tracer.trace(plane, g))
    }
}

/// The face nearest to `p` and the vertex nearest to `p`.
///
/// With a `hint` (the previous sample's vertex) a greedy walk over vertex neighbours finds the
/// nearest vertex; without one, or when the walk ends far from `p`, all vertices are scanned.
/// The face is the nearest among the faces around the nearest vertex and their neighbours.
pub fn locate(
    mesh: &TriMesh,
    topo: &Topology,
    p: DVec3,
    hint: Option<VertexId>,
) -> (FaceId, VertexId) {
    let pos = mesh.positions();
    let d2 = |v: u32| (pos[v as usize] - p).length_squared();
    let mut best = None;
    if let Some(h) = hint.filter(|h| h.to_usize() < pos.len()) {
        let mut cur = h.0;
        let mut cd = d2(cur);
        loop {
            let mut moved = false;
            for &w in topo.vertex_neighbors(VertexId(cur)) {
                let dw = d2(w);
                if dw < cd || (dw == cd && w < cur) {
                    cur = w;
                    cd = dw;
                    moved = true;
                }
            }
            if !moved {
                break;
            }
        }
        best = Some(cur);
    }
    let accept = best.is_some_and(|v| {
        let r = topo
            .vertex_neighbors(VertexId(v))
            .iter()
            .map(|&w| d2(w))
            .fold(0.0, f64::max);
        d2(v) <= r
    });
    let v = if accept {
        best.unwrap_or(0)
    } else {
        (0..pos.len() as u32)
            .filter(|&v| !topo.vertex_faces(VertexId(v)).is_empty())
            .min_by(|&a, &b| d2(a).total_cmp(&d2(b)).then(a.cmp(&b)))
            .unwrap_or(0)
    };
    let v = VertexId(v);
    let mut face = FaceId::NONE;
    let mut fd = f64::INFINITY;
    let mut consider = |g: u32| {
        let g = FaceId(g);
        let d = point_triangle_distance(p, mesh.triangle(g));
        if d < fd || (d == fd && g < face) {
            fd = d;
            face = g;
        }
    };
    if v.to_usize() < pos.len() {
        for &g in topo.vertex_faces(v) {
            consider(g);
            for &h in &topo.face_neighbors_raw()[g as usize] {
                if h != u32::MAX {
                    consider(h);
                }
            }
        }
    }
    (face, v)
}

/// Distance from `p` to the triangle `[a, b, c]` (closest point by Voronoi regions, after
/// Ericson, "Real-Time Collision Detection", 5.1.5).
pub fn point_triangle_distance(p: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return ap.length();
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return bp.length();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + ab * v)).length();
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return cp.length();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + ac * w)).length();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + (c - b) * w)).length();
    }
    let den = va + vb + vc;
    if den == 0.0 {
        // Degenerate triangle: the nearest of its corners.
        return ap.length().min(bp.length()).min(cp.length());
    }
    let v = vb / den;
    let w = vc / den;
    (p - (a + ab * v + ac * w)).length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes::cylinder;

    /// A "finger" on a "palm": a thin cylinder of radius 0.3 standing on a wide one of radius 2,
    /// joined as one closed surface by an annulus.
    fn finger_on_palm() -> TriMesh {
        use std::f64::consts::TAU;
        let seg = 32;
        let mut p = Vec::new();
        let mut f = Vec::new();
        // Rings from the finger tip down the finger (z 6 .. 2) then the palm (z 2 .. 0).
        let mut rings: Vec<(f64, f64)> = (0..=16).map(|k| (0.3, 6.0 - 0.25 * k as f64)).collect();
        for k in 1..=4 {
            rings.push((0.3 + 1.7 * k as f64 / 4.0, 2.0));
        }
        for k in 1..=8 {
            rings.push((2.0, 2.0 - 0.25 * k as f64));
        }
        for &(r, z) in &rings {
            for i in 0..seg {
                let a = TAU * i as f64 / seg as f64;
                p.push(DVec3::new(r * a.cos(), r * a.sin(), z));
            }
        }
        let id = |k: usize, i: usize| (k * seg + i % seg) as u32;
        for k in 0..rings.len() - 1 {
            for i in 0..seg {
                f.push([id(k, i), id(k + 1, i), id(k + 1, i + 1)]);
                f.push([id(k, i), id(k + 1, i + 1), id(k, i + 1)]);
            }
        }
        let tip = p.len() as u32;
        p.push(DVec3::new(0.0, 0.0, 6.0));
        let bottom = p.len() as u32;
        p.push(DVec3::new(0.0, 0.0, 0.0));
        let last = rings.len() - 1;
        for i in 0..seg {
            f.push([tip, id(0, i), id(0, i + 1)]);
            f.push([bottom, id(last, i + 1), id(last, i)]);
        }
        TriMesh::new(p, f).unwrap()
    }

    #[test]
    fn finds_the_finger_base() {
        let m = finger_on_palm();
        let t = Topology::new(&m).unwrap();
        // A path down the side of the finger then across the palm's top and down its side.
        let path = [
            DVec3::new(0.3, 0.0, 5.9),
            DVec3::new(0.3, 0.0, 2.0),
            DVec3::new(2.0, 0.0, 2.0),
            DVec3::new(2.0, 0.0, 0.5),
        ];
        // Samples every 0.2 down the finger's side, then along the path over the palm.
        let mut marcher = Marcher::new(&m, &t, MarchOptions::PAPER);
        let pts: Vec<DVec3> = (0..30)
            .map(|k| DVec3::new(0.3, 0.0, 5.9 - 0.2 * k as f64))
            .collect();
        let mut pts = pts;
        pts.retain(|p| p.z > 2.05);
        pts.extend(crate::path::resample(&path[1..], 0.2).into_iter().skip(1));
        let res = marcher.march_points(&pts, true);
        let k = res.boundary.expect("a boundary at the finger's base");
        let s = &res.samples[k];
        // The cut is on the finger, close to its base at z = 2.
        assert!(s.point.z > 2.0 && s.point.z < 2.7, "cut at {:?}", s.point);
        let a = s.section.as_ref().unwrap();
        assert!(a.closed);
        let finger = std::f64::consts::PI * 0.09;
        // The plane tilts towards the palm near the base, enlarging the section a little.
        assert!((a.area - finger).abs() / finger < 0.05, "{}", a.area);
        assert_eq!(res.skipped, None);
        // Every earlier sample's section is a finger section.
        for s in &res.samples[1..k] {
            assert!((s.area() - finger).abs() / finger < 0.05);
        }
        // A tiny first-area limit skips the feature.
        let mut strict = Marcher::new(&m, &t, MarchOptions::PAPER.with_max_first_area(1e-4));
        assert_eq!(
            strict.march_points(&pts, true).skipped,
            Some(Skip::FirstAreaTooLarge)
        );
    }

    #[test]
    fn locate_finds_the_face() {
        let m = cylinder(1.0, 2.0, 16, 4);
        let t = Topology::new(&m).unwrap();
        for f in (0..m.num_faces()).step_by(7) {
            let f = FaceId::new(f);
            let c = m.face_centroid(f);
            let (g, _) = locate(&m, &t, c, None);
            assert_eq!(g, f);
            let (g, _) = locate(&m, &t, c, Some(VertexId(0)));
            assert_eq!(g, f);
        }
        let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
        assert!((point_triangle_distance(DVec3::new(0.2, 0.2, 1.0), tri) - 1.0).abs() < 1e-15);
        assert!((point_triangle_distance(DVec3::new(2.0, 0.0, 0.0), tri) - 1.0).abs() < 1e-15);
    }
}
