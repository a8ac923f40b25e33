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
    /// Default value: [`NormalMode::Backward`] (paper: [`NormalMode::Centered`], eq. 2).
    pub normal_mode: NormalMode,
    /// Boundary detection (eq. 3): `t`, `T_c` and the first tested section.
    ///
    /// Default value: [`BoundaryOptions::DEFAULT`] (paper: [`BoundaryOptions::PAPER`]).
    pub boundary: BoundaryOptions,
    /// A feature point whose first cross-section area exceeds this fraction of the mesh area
    /// is skipped (§4: it lies where there is no salient part).
    ///
    /// Default value: `0.05` (paper: `0.03`).
    pub max_first_area: f64,
    /// The first-area rule looks at the smallest of the first `first_area_samples` sections.
    /// The paper uses the first section only (`1`). At a round tip (a head) the first planes
    /// are perpendicular to the surface and cut the whole tip, so the first section is large
    /// even though a salient part is there; a few sections later it is not.
    ///
    /// Default value: `8` (paper: `1`).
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
    /// Plane normals from the geodesic circles around the feature point at the tip, where the
    /// path's own direction is wrong (see [`CircleNormals`] for what, why and the measured
    /// effect). Needs the feature's distance field
    /// ([`Marcher::march_points_in_field`]); without one the option does nothing.
    ///
    /// Default value: `Some(CircleNormals::DEFAULT)` (paper: `None`, normals from the path, eq. 2).
    pub circle_normals: Option<CircleNormals>,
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
        circle_normals: None,
    };
    /// The recommended values: the paper's, with backward plane normals, the boundary
    /// options' [`BoundaryOptions::DEFAULT`], the first-area rule on the smallest of the
    /// first 8 sections with the limit 0.05, and circle normals at blunt tips.
    pub const DEFAULT: Self = Self {
        normal_mode: NormalMode::Backward,
        boundary: BoundaryOptions::DEFAULT,
        first_area_samples: 8,
        max_first_area: 0.05,
        circle_normals: Some(CircleNormals::DEFAULT),
        ..Self::PAPER
    };

    /// The path sampling step on a mesh of total area `mesh_area`:
    /// `step_factor * sqrt(0.005 * mesh_area)` (§4).
    pub fn step(&self, mesh_area: f64) -> f64 {
        marching_step(self.step_factor, mesh_area)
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
    /// Sets [`Self::circle_normals`].
    pub const fn with_circle_normals(mut self, c: Option<CircleNormals>) -> Self {
        self.circle_normals = c;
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

/// Plane normals perpendicular to the part's axis at a blunt tip ([`MarchOptions::circle_normals`]).
///
/// **Why.** Eq. (2) takes `n_k` from the marching path. At a flat or round tip (the end of a
/// cylinder, the top of a head, the face of a box) the geodesic path starts tangent to the
/// surface and runs across the tip, so the first planes contain the part's axis and slice the
/// whole part lengthwise: the first sections are huge although a salient part is there, and
/// the first-area rule (§4) skips the feature point.
///
/// **What.** Around a tip, the geodesic circles of the feature point (level sets of its
/// distance field) are rings around the part, so the normal of the ring through `p_k` is the
/// part's axis there: Newell's normal (the vector area `1/2 ∮ x × dx`) of the level-set loop
/// through `p_k`'s face, turned away from the feature point (by the orientation of the faces
/// and the sign of the mesh's volume). On a flat cap the loop lies in the cap and its normal is
/// the cap's; on a round tip the loops are the parallels of the dome; at a box corner it is
/// the corner's diagonal. From the first sample on, both planes through `p_k` are cut: the
/// circle's plane is used as long as the path's section is more than
/// [`Self::switch_ratio`] times larger (the path plane still cuts the tip lengthwise); at the
/// first sample where it is not, the march switches to path normals for good. The switch
/// happens where both sections are alike, so it does not create a jump in the areas.
/// Past the tip the path normals are kept on purpose: near the part's base the geodesic
/// circles spread onto the body and lean, and planes following them cut glancing, small
/// sections that hide the jump (measured: circle normals along the whole path raised the
/// benchmark error of the `DEFAULT` of the time from 0.242 to 0.320).
///
/// The boundary is searched from [`Self::guard`] sections after the tip region at the
/// earliest: inside it the sections are the growing sections of the tip itself, whose
/// relative growth exceeds `T_c` at a pointed or dome-shaped end.
///
/// **Where.** By default ([`Self::only_if_skipped`]) only a march that path normals would skip
/// by the first-area rule is redone with circle normals, so every march that already works is
/// left as it was. Used on every march, circle normals also change marches from pointed tips,
/// where the path planes were right: the smaller, correct tip sections grow faster relative
/// to their mean, and near a thin part's base (a bird's leg) the circle planes sometimes never
/// hand over to the path and hide the jump; the benchmark error is then a little worse than
/// with the fallback alone (see the crate docs).
///
/// **Measured** (PSB development half, 190 meshes, mean Rand Index error, `cargo xtask
/// bench-psb`): see the crate docs of `plane-march`.
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct CircleNormals {
    /// The tip region ends at the first sample whose path-normal section is at most this many
    /// times the circle-normal section.
    ///
    /// Default value: `1.5`.
    pub switch_ratio: f64,
    /// The first boundary tested is at least this many sections after the tip region.
    ///
    /// Default value: `2`.
    pub guard: usize,
    /// Use circle normals only where the march with path normals is skipped by the first-area
    /// rule ([`Skip::FirstAreaTooLarge`]): the feature point is marched again with them. With
    /// `false`, every march with a distance field uses them from its first sample.
    ///
    /// Default value: `true` (measured better, see the crate docs).
    pub only_if_skipped: bool,
}

impl CircleNormals {
    /// The recommended values (`switch_ratio = 1.5`, `guard = 2`, `only_if_skipped`).
    pub const DEFAULT: Self = Self {
        switch_ratio: 1.5,
        guard: 2,
        only_if_skipped: true,
    };
}

impl Default for CircleNormals {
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
    /// The face `p_k` lies on (the nearest face); `None` when no face near `p_k` has a
    /// distance to it (a NaN point, or only degenerate faces around the nearest vertex).
    pub face: Option<FaceId>,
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
    /// `1` when the faces are oriented outwards (positive signed volume), `-1` otherwise.
    orientation: f64,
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
            // Only circle normals need it (an O(F) sum).
            orientation: if options.circle_normals.is_some() && signed_volume(mesh) < 0.0 {
                -1.0
            } else {
                1.0
            },
        }
    }

    /// The mesh's total area.
    pub fn mesh_area(&self) -> f64 {
        self.area
    }

    /// The sampling step: `step_factor * sqrt(0.005 * area)`.
    pub fn step(&self) -> f64 {
        self.options.step(self.area)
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
        let Some(c) = self.options.circle_normals else {
            return self.march_inner(points, check_first, field, false);
        };
        if c.only_if_skipped {
            let plain = self.march_inner(points, check_first, field, false);
            if plain.skipped != Some(Skip::FirstAreaTooLarge) {
                return plain;
            }
        }
        self.march_inner(points, check_first, field, true)
    }

    fn march_inner(
        &mut self,
        points: &[DVec3],
        check_first: bool,
        field: Option<&[f64]>,
        use_circles: bool,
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
        let circle = self
            .options
            .circle_normals
            .filter(|_| use_circles)
            .zip(field.filter(|f| f.len() == self.mesh.num_vertices()));
        // While `tip` holds, the planes follow the geodesic circles (see `CircleNormals`);
        // `tip_end` is the first sample with a path normal.
        let mut tip = circle.is_some();
        let mut tip_end = 0;
        let mut samples = Vec::with_capacity(points.len());
        for (k, (&point, &(face, v))) in points.iter().zip(&located).enumerate() {
            let mut normal = normals[k];
            let plane = Plane {
                origin: point,
                normal,
            };
            let mut section = self.section_near(&plane, face, v);
            if tip && let Some((opts, field)) = circle {
                // At the feature point itself the circle is a point: use the next one's.
                let c = self
                    .circle_normal(field, points[k], located[k])
                    .or_else(|| {
                        (k == 0 && points.len() > 1)
                            .then(|| self.circle_normal(field, points[1], located[1]))
                            .flatten()
                    });
                match c {
                    Some(c) => {
                        let alt = Plane {
                            origin: point,
                            normal: c,
                        };
                        let s = self.section_near(&alt, face, v);
                        let a_circle = s.as_ref().map_or(f64::NAN, |s| s.area);
                        let a_path = section.as_ref().map_or(f64::NAN, |s| s.area);
                        if a_path <= opts.switch_ratio * a_circle {
                            tip = false;
                            tip_end = k;
                        } else {
                            section = s;
                            normal = c;
                        }
                    }
                    None => {
                        tip = false;
                        tip_end = k;
                    }
                }
            }
            samples.push(Sample {
                point,
                normal,
                face,
                section,
            });
        }
        if tip {
            tip_end = samples.len();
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
        let mut bopt = self.options.boundary;
        if let Some(c) = self.options.circle_normals.filter(|_| use_circles)
            && tip_end > 0
        {
            bopt.first_k = bopt.first_k.max(tip_end + c.guard);
        }
        let boundary = boundary_of(&areas, &rs, &bopt);
        March {
            samples,
            ratios: rs,
            boundary,
            skipped: boundary.is_none().then_some(Skip::NoBoundary),
        }
    }

    /// The normal of the geodesic circle through `p` (located on `face`, nearest vertex `v`):
    /// the level set of `field` at `p`'s (interpolated) value, traced from `p`'s face; the
    /// unit vector of its vector area (Newell's normal of the loop), turned away from the
    /// feature point. `None` at the feature point itself (level 0) or where no level set is
    /// found near `p`.
    fn circle_normal(
        &mut self,
        field: &[f64],
        p: DVec3,
        (face, v): (Option<FaceId>, VertexId),
    ) -> Option<DVec3> {
        let face = face?;
        let level = interpolate(field, self.mesh.face(face), self.mesh.triangle(face), p);
        if !(level.is_finite() && level > 0.0) {
            return None;
        }
        let circle = self.level_near(field, level, face, v, p)?;
        // The low side (the geodesic disc around the feature point) has vector area along
        // the outward normal at the tip; the marching direction is the opposite.
        (-circle.low_vector_area * self.orientation).try_normalize()
    }

    /// [`SectionTracer::trace_level`] through `face`, or the crossed face nearest to `p`
    /// around `face`'s corners and `v`.
    fn level_near(
        &mut self,
        field: &[f64],
        level: f64,
        face: FaceId,
        v: VertexId,
        p: DVec3,
    ) -> Option<crate::section::LevelLoop> {
        if let Some(l) = self.tracer.trace_level(field, level, face) {
            return Some(l);
        }
        let mut cands: Vec<(f64, FaceId)> = Vec::new();
        let mut corners: Vec<VertexId> = self.mesh.face(face).to_vec();
        corners.push(v);
        for c in corners {
            for &g in self.topo.vertex_faces(c) {
                let g = FaceId(g);
                if g != face && !cands.iter().any(|&(_, h)| h == g) {
                    cands.push((point_triangle_distance(p, self.mesh.triangle(g)), g));
                }
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        cands
            .into_iter()
            .find_map(|(_, g)| self.tracer.trace_level(field, level, g))
    }

    /// The area-weighted centroid of the geodesic band `[d - h, d + h]` of `field`, taking
    /// only the band's faces edge-connected to `face` (the loop around the part the path is
    /// on, not other parts at the same distance).
    fn band_centroid(
        &mut self,
        field: &[f64],
        d: f64,
        h: f64,
        face: Option<FaceId>,
    ) -> Option<DVec3> {
        let face = face?;
        if !d.is_finite() {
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
    /// that the perturbation rule puts on one side) or not known (then around `v` only).
    fn section_near(
        &mut self,
        plane: &Plane,
        face: Option<FaceId>,
        v: VertexId,
    ) -> Option<CrossSection> {
        let mut corners: Vec<VertexId> = Vec::with_capacity(4);
        if let Some(face) = face {
            if let Some(s) = self.tracer.trace(plane, face) {
                return Some(s);
            }
            corners.extend(self.mesh.face(face));
        }
        // Faces around the corners of `face` and around `v`, nearest first.
        let mut cands: Vec<(f64, FaceId)> = Vec::new();
        if v.to_usize() < self.mesh.num_vertices() {
            corners.push(v);
        }
        for c in corners {
            for &g in self.topo.vertex_faces(c) {
                let g = FaceId(g);
                if Some(g) != face && !cands.iter().any(|&(_, h)| h == g) {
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

/// Six times the signed volume enclosed by the mesh (positive when its faces are oriented
/// outwards), summed over faces as `a · (b × c)`.
fn signed_volume(mesh: &TriMesh) -> f64 {
    (0..mesh.num_faces())
        .map(|f| {
            let [a, b, c] = mesh.triangle(FaceId::new(f));
            a.dot(b.cross(c))
        })
        .sum()
}

/// The linear interpolation of per-vertex `field` at `p` on triangle `tri` (corners `ids`),
/// with barycentric coordinates of `p`'s projection, clamped to the triangle.
fn interpolate(field: &[f64], ids: [VertexId; 3], tri: [DVec3; 3], p: DVec3) -> f64 {
    let [a, b, c] = tri;
    let (v0, v1, v2) = (b - a, c - a, p - a);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let den = d00 * d11 - d01 * d01;
    let f = ids.map(|v| field[v.to_usize()]);
    if den.abs() <= f64::EPSILON * d00 * d11 || !den.is_finite() {
        return (f[0] + f[1] + f[2]) / 3.0;
    }
    let mut w1 = ((d11 * d20 - d01 * d21) / den).clamp(0.0, 1.0);
    let mut w2 = ((d00 * d21 - d01 * d20) / den).clamp(0.0, 1.0);
    if w1 + w2 > 1.0 {
        let s = w1 + w2;
        w1 /= s;
        w2 /= s;
    }
    (1.0 - w1 - w2) * f[0] + w1 * f[1] + w2 * f[2]
}

/// The face nearest to `p` and the vertex nearest to `p`.
///
/// With a `hint` (the previous sample's vertex) a greedy walk over vertex neighbours finds the
/// nearest vertex; without one, or when the walk ends far from `p`, all vertices are scanned.
/// The face is the nearest among the faces around the nearest vertex and their neighbours;
/// `None` when none of them has a distance to `p` (`p` is NaN, or they are all degenerate
/// faces, whose distance is NaN) or the mesh has no face.
pub fn locate(
    mesh: &TriMesh,
    topo: &Topology,
    p: DVec3,
    hint: Option<VertexId>,
) -> (Option<FaceId>, VertexId) {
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
    // The nearest face around `v` and its distance (ties: the lower face; a NaN distance is
    // never nearest).
    let nearest_face = |v: VertexId| {
        let mut nearest: Option<(FaceId, f64)> = None;
        let mut consider = |g: u32| {
            let g = FaceId(g);
            let d = point_triangle_distance(p, mesh.triangle(g));
            let closer = match nearest {
                None => !d.is_nan(),
                Some((face, fd)) => d < fd || (d == fd && g < face),
            };
            if closer {
                nearest = Some((g, d));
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
        nearest
    };
    // The walk from the hint can stop in a local minimum of the distance (a fold, a long
    // sliver): accept it only if the point lies on (within a quarter edge of) a face there.
    if let Some(v) = best {
        let edge2 = topo
            .vertex_neighbors(VertexId(v))
            .iter()
            .map(|&w| (pos[w as usize] - pos[v as usize]).length_squared())
            .fold(0.0, f64::max);
        if let Some((face, fd)) = nearest_face(VertexId(v))
            && fd * fd <= 0.0625 * edge2
        {
            return (Some(face), VertexId(v));
        }
    }
    let v = (0..pos.len() as u32)
        .filter(|&v| !topo.vertex_faces(VertexId(v)).is_empty())
        .min_by(|&a, &b| d2(a).total_cmp(&d2(b)).then(a.cmp(&b)))
        .unwrap_or(0);
    let v = VertexId(v);
    (nearest_face(v).map(|(face, _)| face), v)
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

/// The marching step of the paper's §4 on a mesh of total area `mesh_area`:
/// `step_factor * sqrt(0.005 * mesh_area)` (`step_factor` 0.25 in the paper). Every march of the
/// workspace takes its step from here ([`MarchOptions::step`], the axis marches).
pub fn marching_step(step_factor: f64, mesh_area: f64) -> f64 {
    step_factor * (0.005 * mesh_area).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes::{cylinder, grid};

    #[test]
    fn locate_leaves_a_local_minimum_of_the_walk() {
        // Two parallel sheets 0.5 apart; the hint is on the lower sheet right under the
        // point, where every step of the walk moves away from it.
        let low = grid(10, 10);
        let n = low.num_vertices() as u32;
        let mut p: Vec<DVec3> = low.positions().to_vec();
        p.extend(
            low.positions()
                .iter()
                .map(|q| *q + DVec3::new(0.0, 0.0, 0.5)),
        );
        let mut f: Vec<[u32; 3]> = low.faces().to_vec();
        f.extend(low.faces().iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
        let m = TriMesh::new(p, f).unwrap();
        let topo = Topology::new(&m).unwrap();
        let target = DVec3::new(0.45, 0.55, 0.5);
        let under = VertexId::new(5 * 11 + 5);
        let (face, v) = locate(&m, &topo, target, Some(under));
        assert!(v.0 >= n, "stayed on the lower sheet at {v:?}");
        assert!(point_triangle_distance(target, m.triangle(face.unwrap())) < 1e-12);
        // A point on the sheet of the hint is found by the walk.
        let (face, _) = locate(&m, &topo, DVec3::new(0.12, 0.93, 0.0), Some(under));
        let face = face.unwrap();
        assert!(point_triangle_distance(DVec3::new(0.12, 0.93, 0.0), m.triangle(face)) < 1e-12);
    }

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
            assert_eq!(g, Some(f));
            let (g, _) = locate(&m, &t, c, Some(VertexId(0)));
            assert_eq!(g, Some(f));
        }
        let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
        assert!((point_triangle_distance(DVec3::new(0.2, 0.2, 1.0), tri) - 1.0).abs() < 1e-15);
        assert!((point_triangle_distance(DVec3::new(2.0, 0.0, 0.0), tri) - 1.0).abs() < 1e-15);
    }
}

#[cfg(test)]
mod circle_tests {
    use super::*;
    use std::f64::consts::PI;

    /// A cylinder of radius 1 standing on a wide disc-shaped "body" (radius 3), one closed
    /// surface, with the exact geodesic distance from the centre of the cylinder's flat top
    /// (radially across the top, then straight down the side and out across the body's top).
    fn post_on_base(seg: usize) -> (TriMesh, Vec<f64>) {
        use std::f64::consts::TAU;
        let (r, top, base) = (1.0, 6.0, 1.0);
        let mut rings: Vec<(f64, f64)> = Vec::new();
        for k in 1..=8 {
            rings.push((r * k as f64 / 8.0, top));
        }
        for k in 1..=40 {
            rings.push((r, top - (top - base) * k as f64 / 40.0));
        }
        for k in 1..=16 {
            rings.push((r + 2.0 * k as f64 / 16.0, base));
        }
        for k in 1..=8 {
            rings.push((3.0, base - base * k as f64 / 8.0));
        }
        let mut p = vec![DVec3::new(0.0, 0.0, top)];
        let mut d = vec![0.0];
        for (i, &(rho, z)) in rings.iter().enumerate() {
            // Geodesic distance: across the top, down the post, across the body's top, down.
            let g = if i < 8 {
                rho
            } else if i < 48 {
                r + (top - z)
            } else if i < 64 {
                r + (top - base) + (rho - r)
            } else {
                3.0 + (top - base) + (base - z)
            };
            for j in 0..seg {
                let a = TAU * (j as f64 + 0.5 * (i % 2) as f64) / seg as f64;
                p.push(DVec3::new(rho * a.cos(), rho * a.sin(), z));
                d.push(g);
            }
        }
        let bottom = p.len() as u32;
        p.push(DVec3::ZERO);
        d.push(3.0 + top);
        let id = |i: usize, j: usize| (1 + i * seg + j % seg) as u32;
        let mut f = Vec::new();
        for j in 0..seg {
            f.push([0, id(0, j), id(0, j + 1)]);
        }
        for i in 0..rings.len() - 1 {
            for j in 0..seg {
                // Rings alternate a half-step twist: zig-zag strips.
                if i % 2 == 0 {
                    f.push([id(i, j), id(i + 1, j), id(i, j + 1)]);
                    f.push([id(i, j + 1), id(i + 1, j), id(i + 1, j + 1)]);
                } else {
                    f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                    f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
                }
            }
        }
        let last = rings.len() - 1;
        for j in 0..seg {
            f.push([bottom, id(last, j + 1), id(last, j)]);
        }
        (TriMesh::new(p, f).unwrap(), d)
    }

    /// The geodesic path from the top's centre: across the top, down the side, onto the body.
    fn path() -> Vec<DVec3> {
        resample(
            &[
                DVec3::new(0.0, 0.0, 6.0),
                DVec3::new(1.0, 0.0, 6.0),
                DVec3::new(1.0, 0.0, 1.0),
                DVec3::new(3.0, 0.0, 1.0),
            ],
            0.2,
        )
    }

    #[test]
    fn flat_tip_sections_follow_the_axis() {
        let (m, field) = post_on_base(48);
        let t = Topology::new(&m).unwrap();
        let pts = path();
        let post = PI * 1.0;
        let base = MarchOptions::PAPER
            .with_normal_mode(NormalMode::Backward)
            .with_boundary(BoundaryOptions::PAPER.with_first_k(4));
        // Path normals: the first planes stand across the flat top and cut the post lengthwise
        // (a rectangle of about 2 x 5 plus the body, far more than the post's section).
        let mut plain = Marcher::new(&m, &t, base);
        let res = plain.march_points_in_field(&pts, true, Some(&field));
        let a = res.areas();
        assert!(a[0] > 3.0 * post, "lengthwise first section: {}", a[0]);
        // Circle normals: every section from the rim down is the post's disc, and the first
        // area (the smallest finite of the first sections) is not larger than it.
        let circ = base.with_circle_normals(Some(CircleNormals::DEFAULT));
        let mut m2 = Marcher::new(&m, &t, circ);
        let res = m2.march_points_in_field(&pts, true, Some(&field));
        let a = res.areas();
        let polygon = 0.5 * 48.0 * (2.0 * PI / 48.0).sin();
        assert!(
            a.iter().take(4).all(|x| x.is_nan() || *x <= 1.01 * polygon),
            "{a:?}"
        );
        for (k, s) in res.samples.iter().enumerate() {
            if s.point.z > 1.3 {
                // Never a lengthwise cut; at the switch to path normals (just over the rim,
                // where the backward normal still leans over the top) at most the allowed
                // ratio.
                assert!(a[k].is_nan() || a[k] <= 1.5 * polygon, "k {k}: {}", a[k]);
            }
            if s.point.z > 5.99 {
                assert!(s.normal.z < -0.999, "k {k}: {:?}", s.normal);
            }
            if s.point.z < 5.2 && s.point.z > 1.3 {
                assert!(
                    (a[k] - polygon).abs() / polygon < 0.02,
                    "k {k}: {} vs {polygon}",
                    a[k]
                );
                assert!(s.normal.z < -0.999, "k {k}: {:?}", s.normal);
            }
        }
        // With max_first_area just above the post's section, the plain march is skipped and
        // the circle one finds the post's base.
        let limit = 1.5 * post / m.total_area();
        let mut plain = Marcher::new(&m, &t, base.with_max_first_area(limit));
        assert_eq!(
            plain
                .march_points_in_field(&pts, true, Some(&field))
                .skipped,
            Some(Skip::FirstAreaTooLarge)
        );
        let mut m3 = Marcher::new(&m, &t, circ.with_max_first_area(limit));
        let res = m3.march_points_in_field(&pts, true, Some(&field));
        let k = res.boundary.expect("a boundary at the post's base");
        let z = res.samples[k].point.z;
        assert!(z > 1.0 && z < 1.5, "cut at z = {z}");
        // Faces oriented inwards: the normals still point away from the feature point.
        let (p, f) = m.clone().into_parts();
        let inward = TriMesh::new(p, f.iter().map(|t| [t[0], t[2], t[1]]).collect()).unwrap();
        let ti = Topology::new(&inward).unwrap();
        let mut mi = Marcher::new(&inward, &ti, circ);
        let res = mi.march_points_in_field(&pts, true, Some(&field));
        for s in res
            .samples
            .iter()
            .filter(|s| s.point.z < 5.2 && s.point.z > 1.3)
        {
            assert!(s.normal.z < -0.999, "{:?}", s.normal);
        }
        // Without a field the option changes nothing.
        let mut m4 = Marcher::new(&m, &t, circ);
        let mut m5 = Marcher::new(&m, &t, base);
        assert_eq!(m4.march_points(&pts, true), m5.march_points(&pts, true));
    }
}

#[cfg(test)]
mod invalid_tests {
    use super::*;
    use crate::test_meshes::cylinder;

    /// The cylinder with one more vertex `q` off its side whose only faces are degenerate
    /// (they repeat a vertex, as collapsing an edge leaves them): every distance from a point
    /// to them is NaN.
    fn with_degenerate_fan() -> (TriMesh, VertexId) {
        let c = cylinder(1.0, 2.0, 16, 4);
        let mut p = c.positions().to_vec();
        let mut f = c.faces().to_vec();
        let q = p.len() as u32;
        p.push(DVec3::new(3.0, 0.0, 1.0));
        f.push([q, q, 0]);
        f.push([q, 0, 0]);
        (TriMesh::new(p, f).unwrap(), VertexId(q))
    }

    #[test]
    fn a_point_near_only_degenerate_faces_is_located_and_marched() {
        let (m, q) = with_degenerate_fan();
        let t = Topology::with_options(
            &m,
            mesh_core::TopologyOptions::DEFAULT.with_allow_non_manifold(true),
        )
        .unwrap();
        let p = DVec3::new(3.0, 0.0, 1.0);
        let (_, v) = locate(&m, &t, p, Some(q));
        assert_eq!(v, q);
        let pts: Vec<DVec3> = (0..6)
            .map(|k| DVec3::new(3.0, 0.0, 0.2 * k as f64))
            .collect();
        for opts in [MarchOptions::PAPER, MarchOptions::DEFAULT] {
            let res = Marcher::new(&m, &t, opts).march_points(&pts, true);
            assert_eq!(res.samples.len(), pts.len());
        }
    }

    #[test]
    fn a_path_with_a_nan_point_is_marched() {
        let m = cylinder(1.0, 2.0, 16, 4);
        let t = Topology::new(&m).unwrap();
        let mut pts: Vec<DVec3> = (0..8)
            .map(|k| DVec3::new(1.0, 0.0, 0.25 * k as f64))
            .collect();
        pts[3] = DVec3::NAN;
        for opts in [MarchOptions::PAPER, MarchOptions::DEFAULT] {
            let res = Marcher::new(&m, &t, opts).march_points(&pts, true);
            assert_eq!(res.samples.len(), pts.len());
            assert!(res.samples[3].section.is_none());
        }
    }
}
