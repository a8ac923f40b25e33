//! Circle normals at blunt tips ([`CircleNormals`]): the normal of the geodesic circle
//! through a path point, from the level set of the feature point's distance field.

use meshseg_mesh_core::geometry::interpolate_on_triangle;
use meshseg_mesh_core::geometry::point_triangle_distance;
use meshseg_mesh_core::{DVec3, FaceId, VertexId};

use super::Marcher;
use crate::section::LevelLoop;

#[cfg(doc)]
use super::CircleNormals;
#[cfg(doc)]
use crate::section::SectionTracer;

impl Marcher<'_> {
    /// The normal of the geodesic circle through `p` (located on `face`, nearest vertex `v`):
    /// the level set of `field` at `p`'s (interpolated) value, traced from `p`'s face; the
    /// unit vector of its vector area (Newell's normal of the loop), turned away from the
    /// feature point. `None` at the feature point itself (level 0) or where no level set is
    /// found near `p`.
    pub(super) fn circle_normal(
        &mut self,
        field: &[f64],
        p: DVec3,
        (face, v): (Option<FaceId>, VertexId),
    ) -> Option<DVec3> {
        let face = face?;
        let values = self.mesh.face(face).map(|v| field[v.to_usize()]);
        let level = interpolate_on_triangle(values, self.mesh.triangle(face), p);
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
    ) -> Option<LevelLoop> {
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
}

#[cfg(test)]
mod tests {
    use meshseg_mesh_core::{Topology, TriMesh};

    use super::*;
    use crate::boundary::BoundaryOptions;
    use crate::march::{CircleNormals, MarchOptions, Skip};
    use crate::path::{NormalMode, resample};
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
