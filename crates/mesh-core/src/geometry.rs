//! Geometry on single triangles and whole meshes: the distance from a point to a triangle
//! ([`point_triangle_distance`]), a per-vertex field interpolated at a point of a triangle
//! ([`interpolate_on_triangle`]) and the signed volume a closed mesh encloses
//! ([`six_signed_volume`], whose sign tells whether the faces are oriented outwards).

use glam::DVec3;

use crate::{FaceId, TriMesh};

/// The isoperimetric quotient (`4 pi area / perimeter^2`, 1 for a disc) below which a closed
/// cross-section is flat: a plane that crossed a slab (a table top at its corner, a cup's wall)
/// rather than the root of a part. The one value behind the flat-section rules of the label
/// step (`part-labels`' `LabelOptions::min_compactness`) and of the axis march
/// (`plane-march`'s `AxisMarch::min_compactness`) in their default options.
pub const FLAT_SECTION_QUOTIENT: f64 = 0.2;

/// Distance from `p` to the triangle `[a, b, c]` (closest point by Voronoi regions, after
/// Ericson, "Real-Time Collision Detection", 5.1.5). On a degenerate triangle (a repeated
/// corner) the result can be NaN: the regions' divisions become `0 / 0`.
///
/// ```
/// use meshseg_mesh_core::DVec3;
/// use meshseg_mesh_core::geometry::point_triangle_distance;
///
/// let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
/// assert_eq!(point_triangle_distance(DVec3::new(0.2, 0.2, 1.0), tri), 1.0);
/// assert_eq!(point_triangle_distance(DVec3::new(2.0, 0.0, 0.0), tri), 1.0);
/// ```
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

/// The linear interpolation at `p` of a per-vertex field whose values at the corners of
/// triangle `tri` are `values` (in corner order), with the barycentric coordinates of `p`'s
/// projection onto the triangle's plane, clamped to the triangle. A degenerate triangle gives
/// the mean of the three values.
///
/// ```
/// use meshseg_mesh_core::DVec3;
/// use meshseg_mesh_core::geometry::interpolate_on_triangle;
///
/// let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
/// let v = interpolate_on_triangle([0.0, 1.0, 2.0], tri, DVec3::new(0.5, 0.25, 3.0));
/// assert!((v - 1.0).abs() < 1e-15);
/// ```
pub fn interpolate_on_triangle(values: [f64; 3], tri: [DVec3; 3], p: DVec3) -> f64 {
    let [a, b, c] = tri;
    let (v0, v1, v2) = (b - a, c - a, p - a);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let den = d00 * d11 - d01 * d01;
    let f = values;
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

/// Six times the signed volume enclosed by the mesh, summed over faces as `a · (b × c)`:
/// positive when a closed mesh's faces are oriented outwards, negative when inwards. (Only
/// the sign and ratios are meant to be used; the factor six is left in to save a division.)
///
/// ```
/// use meshseg_mesh_core::TriMesh;
/// use meshseg_mesh_core::geometry::six_signed_volume;
///
/// // A tetrahedron with outward faces: volume 1/6.
/// let mesh = TriMesh::from_arrays(
///     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
///     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
/// )?;
/// assert!((six_signed_volume(&mesh) - 1.0).abs() < 1e-15);
/// # Ok::<(), meshseg_mesh_core::MeshError>(())
/// ```
pub fn six_signed_volume(mesh: &TriMesh) -> f64 {
    (0..mesh.num_faces())
        .map(|f| {
            let [a, b, c] = mesh.triangle(FaceId::new(f));
            a.dot(b.cross(c))
        })
        .sum()
}

/// The area-weighted centroid of `mesh`'s face centroids and their area-weighted second
/// moments about it (`sum of area * d d^T`), in face order; `None` when the total area is
/// not positive. The principal axes of the surface are the eigenvectors of the moments
/// ([`symmetric_eigen`]).
pub fn second_moments(mesh: &TriMesh) -> Option<(DVec3, [[f64; 3]; 3])> {
    let areas = mesh.face_areas();
    let cents = mesh.face_centroids();
    let total: f64 = areas.iter().sum();
    if total <= 0.0 {
        return None;
    }
    let centre = cents
        .iter()
        .zip(&areas)
        .map(|(c, a)| *c * *a)
        .sum::<DVec3>()
        / total;
    let mut m = [[0.0; 3]; 3];
    for (c, a) in cents.iter().zip(&areas) {
        let d = (*c - centre).to_array();
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x += a * d[i] * d[j];
            }
        }
    }
    Some((centre, m))
}

/// The eigenvalues and unit eigenvectors of the symmetric 3x3 matrix `m` (cyclic Jacobi
/// rotations, to a relative off-diagonal of 1e-15 or 50 sweeps), largest eigenvalue first
/// (a vector is 0 only for a matrix that is not finite).
///
/// ```
/// use meshseg_mesh_core::geometry::symmetric_eigen;
///
/// let [(l1, v1), (l2, _), (l3, v3)] =
///     symmetric_eigen([[2.0, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!((l1, l2, l3), (5.0, 2.0, 1.0));
/// assert_eq!(v1.y.abs(), 1.0);
/// assert_eq!(v3.z.abs(), 1.0);
/// ```
#[allow(clippy::needless_range_loop)]
pub fn symmetric_eigen(m: [[f64; 3]; 3]) -> [(f64, DVec3); 3] {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        if off < 1e-15 * (a[0][0].abs() + a[1][1].abs() + a[2][2].abs()).max(1e-300) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // a = J^T a J, v = v J with J the rotation in the (p, q) plane.
            for row in a.iter_mut() {
                let (x, y) = (row[p], row[q]);
                row[p] = c * x - s * y;
                row[q] = s * x + c * y;
            }
            for k in 0..3 {
                let (x, y) = (a[p][k], a[q][k]);
                a[p][k] = c * x - s * y;
                a[q][k] = s * x + c * y;
            }
            for row in v.iter_mut() {
                let (x, y) = (row[p], row[q]);
                row[p] = c * x - s * y;
                row[q] = s * x + c * y;
            }
        }
    }
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]));
    order.map(|c| {
        (
            a[c][c],
            DVec3::new(v[0][c], v[1][c], v[2][c]).normalize_or_zero(),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_by_region() {
        let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
        // Inside (above the face), at each corner's and each edge's region.
        assert!((point_triangle_distance(DVec3::new(0.2, 0.2, 1.0), tri) - 1.0).abs() < 1e-15);
        assert!(
            (point_triangle_distance(DVec3::new(-1.0, -1.0, 0.0), tri) - 2f64.sqrt()).abs() < 1e-15
        );
        assert!((point_triangle_distance(DVec3::new(2.0, 0.0, 0.0), tri) - 1.0).abs() < 1e-15);
        assert!((point_triangle_distance(DVec3::new(0.0, 3.0, 0.0), tri) - 2.0).abs() < 1e-15);
        assert!((point_triangle_distance(DVec3::new(0.5, -2.0, 0.0), tri) - 2.0).abs() < 1e-15);
        assert!((point_triangle_distance(DVec3::new(-2.0, 0.5, 0.0), tri) - 2.0).abs() < 1e-15);
        let hyp = point_triangle_distance(DVec3::new(1.0, 1.0, 0.0), tri);
        assert!((hyp - 0.5f64.sqrt()).abs() < 1e-15, "{hyp}");
    }

    #[test]
    fn interpolation_is_clamped_and_degenerate_is_the_mean() {
        let tri = [DVec3::ZERO, DVec3::X, DVec3::Y];
        let f = [1.0, 3.0, 5.0];
        for (i, corner) in tri.iter().enumerate() {
            assert_eq!(interpolate_on_triangle(f, tri, *corner), f[i]);
        }
        // Beyond corner b the weights clamp to b.
        assert_eq!(
            interpolate_on_triangle(f, tri, DVec3::new(5.0, -1.0, 0.0)),
            3.0
        );
        let flat = [DVec3::ZERO, DVec3::X, DVec3::X * 2.0];
        assert_eq!(interpolate_on_triangle(f, flat, DVec3::Y), 3.0);
    }

    #[test]
    fn volume_sign_follows_orientation() {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
        let out = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let inward: Vec<[u32; 3]> = out.iter().map(|t| [t[0], t[2], t[1]]).collect();
        let m = TriMesh::new(p.clone(), out).unwrap();
        assert!((six_signed_volume(&m) - 1.0).abs() < 1e-15);
        let m = TriMesh::new(p, inward).unwrap();
        assert!((six_signed_volume(&m) + 1.0).abs() < 1e-15);
    }
}
