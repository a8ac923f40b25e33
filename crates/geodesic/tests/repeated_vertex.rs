//! Faces that repeat a vertex (`[v, a, a]`, as a welded pole fan or an editor's collapsed
//! edge leaves them) add no path: fast marching gives the distances of the mesh without them,
//! bit for bit, and never pushes a vertex's key again unchanged (the heap's debug check that
//! a key only decreases, which the paper preset's feature stage tripped on
//! `fixtures/wild/capsule.obj`).

use meshseg_geodesic::{FmmOptions, FmmSolver, Source};
use meshseg_mesh_core::{Topology, TopologyOptions, TriMesh, VertexId};
use test_meshes::shapes::closed_cylinder;

fn solve(mesh: &TriMesh, source: u32) -> Vec<f64> {
    let topo = Topology::with_options(mesh, TopologyOptions::LENIENT).unwrap();
    FmmSolver::new(mesh, &topo).solve(&[Source::Vertex(VertexId(source))], &FmmOptions::DEFAULT)
}

#[test]
fn faces_repeating_a_vertex_change_no_distance() {
    let mesh = closed_cylinder(1.0, 3.0, 24, 12);
    // For every 5th face, the face of its first edge with the second end repeated, in both
    // orders; before the mesh's own faces, so that a vertex's first wedges are theirs.
    let mut faces = Vec::new();
    for t in mesh.faces().iter().step_by(5) {
        faces.push([t[0], t[1], t[1]]);
        faces.push([t[1], t[1], t[0]]);
    }
    faces.extend_from_slice(mesh.faces());
    let damaged = TriMesh::new(mesh.positions().to_vec(), faces).unwrap();
    for source in [0, 7, 100, (mesh.num_vertices() - 1) as u32] {
        let clean = solve(&mesh, source);
        let d = solve(&damaged, source);
        assert!(d.iter().all(|x| x.is_finite()), "source {source}");
        assert_eq!(
            d.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            clean.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "source {source}"
        );
    }
}
