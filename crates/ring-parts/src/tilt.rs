//! Tilted cuts: a part's planar cut turned about a point of its contour (not in the paper).
//!
//! The marching plane is perpendicular to the marching path, so it cuts a limb straight
//! across. Where a limb leaves the body at a slant, its boundary is slanted too: a leg's
//! boundary runs from the crotch up the outside of the hip, where the leg's surface goes on
//! into the body's without a crease. [`tilt_cut`] turns the cut's plane about the contour's
//! extreme point on one side (the crotch), so that the opposite side moves towards the body,
//! and keeps the tilt that gives the largest part while the section still looks like the
//! same limb cut at a slant:
//!
//! - the section is closed and its area is at most `(1 + area_slack) a / cos(tilt)`, `a` the
//!   plane's section (a tube cut at a slant has `a / cos(tilt)`);
//! - its width across the tilt (along the rotation axis) is at most `1 + width_slack` times
//!   the plane's section's (a slanted plane through a wider body would be wider);
//! - the part grows by at most `max_growth` of its area and still leaves the target outside.
//!
//! Eight tilt directions (every 45 degrees around the plane's normal) are tried, each from
//! `step_degrees` up to `max_degrees` in steps of `step_degrees`, stopping at the first tilt
//! that fails a test. Parts of more than `max_part_fraction` of the mesh's area are not tilted.
//!
//! The eight directions start from the mesh's own frame, not the world's: the principal axis
//! of the whole mesh (area-weighted second moments of its face centroids) most perpendicular
//! to the plane's normal, projected onto the plane. So a rotated mesh is tilted the same way
//! (a frame built from the normal's world coordinates gives other directions after a
//! rotation, and other parts), and on a model in its usual pose the directions still include
//! the model's own up, across and along wherever the plane's normal is one of them. The
//! frame's signs do not matter: the eight directions are symmetric under turning it by 180
//! degrees.

use meshseg_mesh_core::geometry::{second_moments, symmetric_eigen};
use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};
use meshseg_plane_march::{CrossSection, Cut, Part, Plane, SectionTracer, cut_part};

/// Options of [`tilt_cut`] (see the module docs).
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Tilt {
    /// The largest tilt tried, in degrees (at most 85 are tried).
    ///
    /// Default value: `35`.
    pub max_degrees: f64,
    /// The step between tilts, in degrees.
    ///
    /// Default value: `5`.
    pub step_degrees: f64,
    /// How much larger than a slanted tube's section a tilted section may be.
    ///
    /// Default value: `0.2`.
    pub area_slack: f64,
    /// How much wider across the tilt than the plane's section a tilted section may be.
    ///
    /// Default value: `0.2`.
    pub width_slack: f64,
    /// How much of its area the part may gain by the tilt.
    ///
    /// Default value: `0.3`.
    pub max_growth: f64,
    /// Parts larger than this fraction of the mesh's area are not tilted.
    ///
    /// Default value: `0.25`.
    pub max_part_fraction: f64,
}

impl Tilt {
    /// The recommended values (what the tilt brings: `cargo xtask ablate`, row `tilt` of
    /// `docs/results.md`).
    pub const DEFAULT: Self = Self {
        max_degrees: 35.0,
        step_degrees: 5.0,
        area_slack: 0.2,
        width_slack: 0.2,
        max_growth: 0.3,
        max_part_fraction: 0.25,
    };

    /// Sets [`Self::max_degrees`].
    pub const fn with_max_degrees(mut self, d: f64) -> Self {
        self.max_degrees = d;
        self
    }
    /// Sets [`Self::area_slack`].
    pub const fn with_area_slack(mut self, s: f64) -> Self {
        self.area_slack = s;
        self
    }
    /// Sets [`Self::width_slack`].
    pub const fn with_width_slack(mut self, s: f64) -> Self {
        self.width_slack = s;
        self
    }
    /// Sets [`Self::max_growth`].
    pub const fn with_max_growth(mut self, g: f64) -> Self {
        self.max_growth = g;
        self
    }
    /// Sets [`Self::max_part_fraction`].
    pub const fn with_max_part_fraction(mut self, f: f64) -> Self {
        self.max_part_fraction = f;
        self
    }
}

impl Default for Tilt {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A cut turned by [`tilt_cut`].
#[derive(Clone, Debug, PartialEq)]
pub struct TiltedCut {
    /// The tilt from the marching plane, in degrees.
    pub degrees: f64,
    /// The tilted plane.
    pub plane: Plane,
    /// Its section: the contour the part is cut along.
    pub section: CrossSection,
}

/// The contour's extent along `axis`.
fn width(points: &[DVec3], axis: DVec3) -> f64 {
    let (lo, hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            let x = p.dot(axis);
            (lo.min(x), hi.max(x))
        });
    hi - lo
}

/// The mesh's principal axes (area-weighted second moments of its face centroids,
/// [`second_moments`]), largest first.
fn principal_axes(mesh: &TriMesh) -> [DVec3; 3] {
    let m = second_moments(mesh).map_or([[0.0; 3]; 3], |(_, m)| m);
    symmetric_eigen(m).map(|(_, v)| v)
}

/// The frame of the tilt directions in the plane of normal `n`: the mesh's principal axis
/// most perpendicular to `n` (the smallest `|a . n|`), projected onto the plane, and `n`
/// times it. `None` when that projection vanishes.
fn principal_frame(mesh: &TriMesh, n: DVec3) -> Option<(DVec3, DVec3)> {
    let axes = principal_axes(mesh);
    let a = axes
        .iter()
        .copied()
        .min_by(|a, b| a.dot(n).abs().total_cmp(&b.dot(n).abs()))?;
    let u = (a - n * a.dot(n)).try_normalize()?;
    Some((u, n.cross(u)))
}

/// Tilts `cut`, whose part (cut from `feature`) is `part`, as the module docs describe: the
/// tilted cut and the part cut along it, or `None` when no tilt passes the tests (the cut
/// stays as it is).
pub fn tilt_cut(
    mesh: &TriMesh,
    topo: &Topology,
    feature: VertexId,
    target: VertexId,
    cut: &Cut<'_>,
    part: &Part,
    options: &Tilt,
) -> Option<(TiltedCut, Part)> {
    let sec = cut.section;
    let step = options.step_degrees;
    if !sec.closed
        || sec.points.len() < 3
        || sec.area <= 0.0
        || step <= 0.0
        || part.area > options.max_part_fraction * mesh.total_area()
    {
        return None;
    }
    let n = cut.plane.normal.normalize();
    let (e1, e2) = principal_frame(mesh, n).unwrap_or_else(|| cut.plane.basis());
    let holds_target = |p: &Part| {
        target.to_usize() < mesh.num_vertices()
            && topo
                .vertex_faces(target)
                .iter()
                .any(|&f| p.mask[f as usize])
    };
    let mut tracer = SectionTracer::new(mesh, topo);
    let mut best: Option<(TiltedCut, Part)> = None;
    for i in 0..8 {
        let phi = i as f64 * std::f64::consts::TAU / 8.0;
        let w = e1 * phi.cos() + e2 * phi.sin();
        let axis = n.cross(w).normalize();
        let width0 = width(&sec.points, axis);
        // The pivot: the contour point furthest towards -w (the first of equals).
        let j = (0..sec.points.len()).fold(0, |m, j| {
            if sec.points[j].dot(w) < sec.points[m].dot(w) {
                j
            } else {
                m
            }
        });
        let q = sec.points[j];
        let faces = topo.edge_faces_raw()[sec.edges.get(j)?.to_usize()];
        let mut k = 1;
        while k as f64 * step <= options.max_degrees.min(85.0) + 1e-9 {
            let degrees = k as f64 * step;
            k += 1;
            let t = degrees.to_radians();
            // Turned about the axis through q: the +w side moves along n, towards the body.
            let normal = n * t.cos() - w * t.sin();
            // A hair towards the body, so that the pivot lies on the part's side.
            let Some(plane) = Plane::new(q + normal * 1e-9, normal) else {
                break;
            };
            let Some(section) = faces
                .iter()
                .filter(|&&f| f != u32::MAX)
                .find_map(|&f| tracer.trace(&plane, FaceId(f)).filter(|s| s.closed))
            else {
                break;
            };
            if section.area > (1.0 + options.area_slack) * sec.area / t.cos()
                || width(&section.points, axis) > (1.0 + options.width_slack) * width0
            {
                break;
            }
            let tilted = cut_part(
                mesh,
                topo,
                feature,
                &[Cut {
                    plane,
                    section: &section,
                }],
            );
            if tilted.faces.is_empty()
                || holds_target(&tilted)
                || tilted.area < part.area
                || tilted.area > part.area * (1.0 + options.max_growth)
            {
                break;
            }
            if best.as_ref().is_none_or(|(_, b)| tilted.area > b.area) {
                best = Some((
                    TiltedCut {
                        degrees,
                        plane,
                        section,
                    },
                    tilted,
                ));
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use meshseg_mesh_core::{read_mesh, read_seg};
    use std::path::PathBuf;

    /// The fixture stick figure cut straight across its left leg below the crotch (its IoU
    /// with the ground truth's leg is 0.83; tilted 35 degrees, 0.94): the mesh, the ground
    /// truth, the cut's plane and section, the foot and the head.
    struct Leg {
        mesh: TriMesh,
        topo: Topology,
        truth: Vec<u32>,
        plane: Plane,
        section: CrossSection,
        foot: VertexId,
        head: VertexId,
    }

    impl Leg {
        fn new() -> Self {
            let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
            let mesh = read_mesh(dir.join("stick-coarse.off")).unwrap();
            let truth = read_seg(dir.join("stick-coarse.seg"), Some(mesh.num_faces())).unwrap();
            let topo = Topology::new(&mesh).unwrap();
            // The leg's axis (see `xtask/src/fixtures/shapes.rs`), from its root to the knee.
            let (root, knee) = (DVec3::new(-0.2, 0.0, 0.1), DVec3::new(-0.45, 0.0, -0.95));
            let at = root + (knee - root) * 0.4;
            let plane = Plane::new(at, (root - knee).normalize()).unwrap();
            let mut tracer = SectionTracer::new(&mesh, &topo);
            let section = (0..mesh.num_faces())
                .map(FaceId::new)
                .filter(|&f| (mesh.face_centroid(f) - at).length() < 0.3)
                .find_map(|f| tracer.trace(&plane, f).filter(|s| s.closed))
                .unwrap();
            let extreme = |dir: DVec3| {
                (0..mesh.num_vertices())
                    .map(VertexId::new)
                    .max_by(|&a, &b| {
                        mesh.position(a)
                            .dot(dir)
                            .total_cmp(&mesh.position(b).dot(dir))
                    })
                    .unwrap()
            };
            let (foot, head) = (extreme(DVec3::new(-0.15, 0.0, -1.0)), extreme(DVec3::Z));
            Leg {
                mesh,
                topo,
                truth,
                plane,
                section,
                foot,
                head,
            }
        }

        fn cut(&self) -> Cut<'_> {
            Cut {
                plane: self.plane,
                section: &self.section,
            }
        }

        /// The untilted part.
        fn part(&self) -> Part {
            cut_part(&self.mesh, &self.topo, self.foot, &[self.cut()])
        }

        fn tilt(&self, target: VertexId, options: &Tilt) -> Option<(TiltedCut, Part)> {
            let part = self.part();
            tilt_cut(
                &self.mesh,
                &self.topo,
                self.foot,
                target,
                &self.cut(),
                &part,
                options,
            )
        }
    }

    fn iou(part: &Part, truth: &[u32], label: u32) -> f64 {
        let inter = (0..truth.len())
            .filter(|&f| part.mask[f] && truth[f] == label)
            .count();
        let union = (0..truth.len())
            .filter(|&f| part.mask[f] || truth[f] == label)
            .count();
        inter as f64 / union as f64
    }

    #[test]
    fn a_leg_cut_is_tilted_up_the_outside_of_the_hip() {
        let leg = Leg::new();
        let part = leg.part();
        let (tilted, tilted_part) = leg.tilt(leg.head, &Tilt::DEFAULT).unwrap();
        assert!(tilted.degrees >= 10.0, "tilted by {}", tilted.degrees);
        assert!(tilted_part.area > part.area);
        assert!(tilted_part.area <= part.area * (1.0 + Tilt::DEFAULT.max_growth));
        // The leg is label 4 of the ground truth, whose boundary climbs the outside of the
        // hip: the tilted cut is nearer to it.
        let (before, after) = (iou(&part, &leg.truth, 4), iou(&tilted_part, &leg.truth, 4));
        assert!(after > before + 0.05, "IoU {before:.3} to {after:.3}");
        // The section is the leg's, cut at a slant (the tests of the module docs).
        assert!(tilted.section.closed);
        let slanted = leg.section.area / tilted.degrees.to_radians().cos();
        assert!(tilted.section.area <= 1.2 * slanted);
    }

    /// `p` turned by `angle` about the unit `axis` (Rodrigues), scaled and moved.
    fn moved(p: DVec3, axis: DVec3, angle: f64) -> DVec3 {
        let (s, c) = angle.sin_cos();
        let r = p * c + axis.cross(p) * s + axis * axis.dot(p) * (1.0 - c);
        r * 37.0 + DVec3::new(3.0, -5.0, 7.0)
    }

    #[test]
    fn a_rotated_leg_is_tilted_the_same_way() {
        let leg = Leg::new();
        let (tilted, part) = leg.tilt(leg.head, &Tilt::DEFAULT).unwrap();
        // Several rotations, none about a world axis: the tilt directions must turn with the
        // mesh (they did not when taken from the normal's world coordinates).
        for (axis, angle) in [
            (DVec3::new(1.0, 2.0, 3.0), 0.7),
            (DVec3::new(-2.0, 1.0, 0.5), 2.1),
            (DVec3::new(0.3, -1.0, 1.0), 4.0),
        ] {
            let axis = axis.normalize();
            let positions: Vec<DVec3> = leg
                .mesh
                .positions()
                .iter()
                .map(|&p| moved(p, axis, angle))
                .collect();
            let mesh = TriMesh::new(positions, leg.mesh.faces().to_vec()).unwrap();
            let topo = Topology::new(&mesh).unwrap();
            let origin = moved(leg.plane.origin, axis, angle);
            let normal = moved(leg.plane.normal, axis, angle) - moved(DVec3::ZERO, axis, angle);
            let plane = Plane::new(origin, normal).unwrap();
            let section = SectionTracer::new(&mesh, &topo)
                .trace(&plane, leg.section.faces[0])
                .unwrap();
            assert_eq!(section.faces, leg.section.faces);
            let cut = Cut {
                plane,
                section: &section,
            };
            let untilted = cut_part(&mesh, &topo, leg.foot, &[cut]);
            let (t, p) = tilt_cut(
                &mesh,
                &topo,
                leg.foot,
                leg.head,
                &cut,
                &untilted,
                &Tilt::DEFAULT,
            )
            .unwrap();
            assert_eq!(t.degrees, tilted.degrees);
            assert_eq!(p.faces, part.faces);
        }
    }

    #[test]
    fn no_tilt_when_the_part_is_large_or_the_options_forbid_it() {
        let leg = Leg::new();
        let fraction = 0.5 * leg.part().area / leg.mesh.total_area();
        let small = Tilt::DEFAULT.with_max_part_fraction(fraction);
        assert!(leg.tilt(leg.head, &small).is_none());
        assert!(
            leg.tilt(leg.head, &Tilt::DEFAULT.with_max_degrees(1.0))
                .is_none()
        );
        // Tilts past a right angle are not tried.
        let steep = Tilt::DEFAULT
            .with_max_degrees(180.0)
            .with_area_slack(f64::INFINITY)
            .with_width_slack(f64::INFINITY)
            .with_max_growth(f64::INFINITY)
            .with_max_part_fraction(1.0);
        assert!(
            leg.tilt(leg.head, &steep)
                .is_none_or(|(t, _)| t.degrees <= 85.0)
        );
        // The target inside every tilted part: nothing to tilt to.
        assert!(leg.tilt(leg.foot, &Tilt::DEFAULT).is_none());
    }
}
