//! Fast marching against analytic geodesic distances.

mod common;

use common::*;
use geodesic::{dijkstra, fmm};
use mesh_core::VertexId;

#[test]
fn smoke_print() {
    for n in [16, 32, 64] {
        let (m, s) = flat_irregular(n, 7);
        let t = topo(&m);
        let c = m.position(s);
        let exact: Vec<f64> = m.positions().iter().map(|p| (*p - c).length()).collect();
        let f = errors(&fmm(&m, &t, &[s]), &exact);
        let d = errors(&dijkstra(&m, &t, &[s]), &exact);
        let solver = geodesic::FmmSolver::new(&m, &t);
        eprintln!(
            "flat {n}: fmm {f:?} dijkstra {d:?} obtuse {:?}",
            solver.obtuse_corners()
        );
    }
    for l in [2, 3, 4] {
        for jit in [0.0, 0.3] {
            let m = jittered_sphere(l, jit, 3);
            let t = topo(&m);
            let c = m.position(VertexId(0));
            let exact: Vec<f64> = m.positions().iter().map(|p| great_circle(*p, c)).collect();
            let f = errors(&fmm(&m, &t, &[VertexId(0)]), &exact);
            let d = errors(&dijkstra(&m, &t, &[VertexId(0)]), &exact);
            eprintln!("sphere {l} {jit}: fmm {f:?} dijkstra {d:?}");
        }
    }
    for k in [1, 2] {
        let m = cylinder(32 * k, 16 * k, 2.0);
        let t = topo(&m);
        let c = m.position(VertexId(0));
        let exact: Vec<f64> = m
            .positions()
            .iter()
            .map(|p| cylinder_distance(*p, c))
            .collect();
        let f = errors(&fmm(&m, &t, &[VertexId(0)]), &exact);
        let d = errors(&dijkstra(&m, &t, &[VertexId(0)]), &exact);
        eprintln!("cyl {k}: fmm {f:?} dijkstra {d:?}");
    }
}
