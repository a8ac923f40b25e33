//! The march along one path ([`Marcher`]): the planes at the samples, their sections (with
//! the circle normals of `tip.rs` at blunt tips), the first-area rule, the ratios and
//! the boundary.

use meshseg_mesh_core::geometry::{point_triangle_distance, six_signed_volume};
use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};

use super::{March, MarchOptions, Sample, Skip, locate};
use crate::boundary::{boundary_of, ratios};
use crate::path::{normals_with, resample};
use crate::section::{CrossSection, Plane, SectionTracer};

/// Marches planes along paths of one mesh (keeps the scratch buffers between paths).
pub struct Marcher<'a> {
    pub(crate) mesh: &'a TriMesh,
    pub(crate) topo: &'a Topology,
    area: f64,
    options: MarchOptions,
    pub(super) tracer: SectionTracer<'a>,
    /// `1` when the faces are oriented outwards (positive signed volume), `-1` otherwise.
    pub(super) orientation: f64,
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
            // Only circle normals need it (an O(F) sum).
            orientation: if options.circle_normals.is_some() && six_signed_volume(mesh) < 0.0 {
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
    /// (one value per vertex), which the circle normals at the tip need
    /// ([`MarchOptions::circle_normals`]); without a field the normals come from the path
    /// points only.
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
        let normals = normals_with(points, self.options.normal_t, self.options.normal_mode);
        let mut located = Vec::with_capacity(points.len());
        let mut hint = None;
        for &point in points {
            let (face, v) = locate(self.mesh, self.topo, point, hint);
            hint = Some(v);
            located.push((face, v));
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
        let rs = ratios(&areas, self.options.boundary.t);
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
        let mut boundary = boundary_of(&areas, &rs, &bopt);
        if let Some(p) = self.options.profile {
            let prof = self.profile(&samples, p.phases);
            if let Some(f) = crate::profile::best(
                &crate::profile::features(&prof.s, &prof.width, prof.step, &p),
                p.threshold,
            ) {
                // The candidate's own plane replaces the nearest of the march's.
                let (k, j) = (prof.of_point[f.index], prof.phase[f.index]);
                let k = if 2 * j <= p.phases.max(1) { k } else { k + 1 };
                if k < samples.len() {
                    samples[k] = prof.samples[f.index].clone();
                    boundary = Some(k);
                }
            }
        }
        March {
            samples,
            ratios: rs,
            boundary,
            skipped: boundary.is_none().then_some(Skip::NoBoundary),
        }
    }

    /// The section of `plane` through `face`, or through the crossed face nearest to `p_k`
    /// around vertex `v` when `face` is not crossed (the path point lies on a vertex or edge
    /// that the perturbation rule puts on one side) or not known (then around `v` only).
    pub(crate) fn section_near(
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

#[cfg(test)]
mod tests {
    use super::*;
    use test_meshes::shapes::closed_cylinder as cylinder;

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
        let t = Topology::with_options(&m, meshseg_mesh_core::TopologyOptions::LENIENT).unwrap();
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
