//! Where a path point lies on the mesh: its nearest vertex (a greedy walk from the previous
//! sample's vertex) and its nearest face ([`locate`]).

use meshseg_mesh_core::geometry::point_triangle_distance;
use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};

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
                for h in topo.adjacent_faces(FaceId(g)) {
                    consider(h.0);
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

#[cfg(test)]
mod tests {
    use super::*;
    use test_meshes::shapes::{closed_cylinder as cylinder, grid};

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
