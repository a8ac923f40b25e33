//! Fast marching measures the surface, not its placement: a rotated, scaled and moved mesh
//! gets the same distances (times the scale) up to rounding.

use meshseg_geodesic::fmm;
use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};
use test_meshes::shapes::closed_cylinder;

/// `x -> s R x + t` with `R` the rotation of `angle` radians about `axis`.
fn moved(mesh: &TriMesh, axis: DVec3, angle: f64, s: f64, t: DVec3) -> TriMesh {
    let k = axis.normalize();
    let pos = mesh
        .positions()
        .iter()
        .map(|&p| {
            // Rodrigues' formula.
            let r = p * angle.cos() + k.cross(p) * angle.sin() + k * k.dot(p) * (1.0 - angle.cos());
            s * r + t
        })
        .collect();
    TriMesh::new(pos, mesh.faces().to_vec()).unwrap()
}

fn distances(mesh: &TriMesh) -> Vec<f64> {
    let topo = Topology::new(mesh).unwrap();
    fmm(mesh, &topo, &[VertexId(0)])
}

/// The cylinder's quads meet the axis at right angles (cosine exactly 0 before the rotation,
/// about ±1e-17 after it); splitting some of them as obtuse corners after a rotation changed
/// the distances by much more than rounding.
#[test]
fn a_moved_cylinder_has_the_same_distances() {
    let mesh = closed_cylinder(1.0, 3.0, 24, 12);
    let d0 = distances(&mesh);
    let top = d0.iter().copied().fold(0.0, f64::max);
    assert!(top > 3.0, "{top}");
    for (axis, angle, s, t) in [
        (DVec3::new(0.3, -0.5, 0.8), 0.7, 1.0, DVec3::ZERO),
        (
            DVec3::new(-1.0, 0.2, 0.1),
            2.1,
            37.0,
            DVec3::new(300.0, -250.0, 120.0),
        ),
    ] {
        let d = distances(&moved(&mesh, axis, angle, s, t));
        let worst = d0
            .iter()
            .zip(&d)
            .map(|(a, b)| (a - b / s).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-6 * top,
            "rotation {angle} about {axis}, scale {s}: {worst}"
        );
    }
}
