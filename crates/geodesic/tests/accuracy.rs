//! Fast marching against analytic geodesic distances: a flat irregular triangulation
//! (Euclidean distance), a sphere (great-circle distance) and an open cylinder (unrolled
//! distance), each at two resolutions, against the edge-graph (Dijkstra) distance.
//!
//! Errors are absolute errors divided by the largest exact distance (mean and maximum over all
//! vertices), the same measure as the peer comparison.

mod common;

use common::*;
use meshseg_geodesic::{FmmOptions, Source, Update, dijkstra, fmm, fmm_with};
use meshseg_mesh_core::{TriMesh, VertexId};

struct Errs {
    fmm: (f64, f64),
    planar: (f64, f64),
    dijkstra: (f64, f64),
}

fn measure(m: &TriMesh, s: VertexId, exact: impl Fn(meshseg_mesh_core::DVec3) -> f64) -> Errs {
    let t = topo(m);
    let ex: Vec<f64> = m.positions().iter().map(|&p| exact(p)).collect();
    let planar = fmm_with(
        m,
        &t,
        &[Source::Vertex(s)],
        &FmmOptions::DEFAULT.with_update(Update::Planar),
    );
    let e = Errs {
        fmm: errors(&fmm(m, &t, &[s]), &ex),
        planar: errors(&planar, &ex),
        dijkstra: errors(&dijkstra(m, &t, &[s]), &ex),
    };
    eprintln!(
        "{} faces: fmm {:.2e}/{:.2e}, planar {:.2e}/{:.2e}, dijkstra {:.2e}/{:.2e} (mean/max)",
        m.num_faces(),
        e.fmm.0,
        e.fmm.1,
        e.planar.0,
        e.planar.1,
        e.dijkstra.0,
        e.dijkstra.1
    );
    e
}

#[test]
fn flat_irregular_triangulation_is_euclidean() {
    let run = |n| {
        let (m, s) = flat_irregular(n, 7);
        let c = m.position(s);
        // The irregular grids have many obtuse corners: check the unfolding found them.
        let t = topo(&m);
        let (obtuse, split) = meshseg_geodesic::FmmSolver::new(&m, &t).obtuse_corners();
        assert!(obtuse > m.num_faces() / 10, "{obtuse} obtuse corners");
        assert!(
            split as f64 >= 0.95 * obtuse as f64,
            "{split} of {obtuse} split"
        );
        measure(&m, s, |p| (p - c).length())
    };
    let coarse = run(16);
    let fine = run(32);
    for e in [&coarse, &fine] {
        // The point-source update is exact on a plane up to rare causality failures.
        assert!(e.fmm.0 < 1e-4 && e.fmm.1 < 1e-2, "{:?}", e.fmm);
        // Measured ratios of mean errors, Dijkstra / FMM: about 2e6 and 6000.
        assert!(
            e.dijkstra.0 > 1000.0 * e.fmm.0,
            "{:?} {:?}",
            e.dijkstra,
            e.fmm
        );
        // Kimmel & Sethian's planar update: about 2x and 2.6x better than Dijkstra.
        assert!(
            e.dijkstra.0 > 1.8 * e.planar.0,
            "{:?} {:?}",
            e.dijkstra,
            e.planar
        );
    }
    // The first-order planar update's error falls with refinement.
    assert!(fine.planar.0 < 0.7 * coarse.planar.0);
    assert!(fine.planar.1 < coarse.planar.1);
}

#[test]
fn sphere_is_great_circle() {
    let run = |levels| {
        let m = jittered_sphere(levels, 0.3, 3);
        let c = m.position(VertexId(0));
        measure(&m, VertexId(0), |p| great_circle(p, c))
    };
    let coarse = run(3);
    let fine = run(4);
    // Mean and maximum errors fall with refinement (measured: mean 0.40 % -> 0.18 %,
    // max 2.4 % -> 1.4 %).
    assert!(
        fine.fmm.0 < 0.6 * coarse.fmm.0,
        "{:?} {:?}",
        fine.fmm,
        coarse.fmm
    );
    assert!(
        fine.fmm.1 < 0.8 * coarse.fmm.1,
        "{:?} {:?}",
        fine.fmm,
        coarse.fmm
    );
    assert!(fine.planar.0 < 0.9 * coarse.planar.0);
    assert!(fine.planar.1 < coarse.planar.1);
    // FMM against Dijkstra (measured ratios of mean errors: 8.5 and 19).
    assert!(coarse.dijkstra.0 > 6.0 * coarse.fmm.0);
    assert!(fine.dijkstra.0 > 12.0 * fine.fmm.0);
    assert!(fine.fmm.0 < 3e-3);
}

#[test]
fn cylinder_is_unrolled_distance() {
    let run = |k: usize| {
        let m = cylinder(32 * k, 16 * k, 2.0);
        let c = m.position(VertexId(0));
        measure(&m, VertexId(0), |p| cylinder_distance(p, c))
    };
    let coarse = run(1);
    let fine = run(2);
    // Measured: mean 0.057 % -> 0.014 %, max 0.79 % -> 0.36 %.
    assert!(
        fine.fmm.0 < 0.5 * coarse.fmm.0,
        "{:?} {:?}",
        fine.fmm,
        coarse.fmm
    );
    assert!(
        fine.fmm.1 < 0.7 * coarse.fmm.1,
        "{:?} {:?}",
        fine.fmm,
        coarse.fmm
    );
    // Measured ratios of mean errors, Dijkstra / FMM: 88 and 360.
    assert!(coarse.dijkstra.0 > 40.0 * coarse.fmm.0);
    assert!(fine.dijkstra.0 > 150.0 * fine.fmm.0);
}

#[test]
fn point_source_inside_a_face() {
    let (m, _) = flat_irregular(16, 11);
    let t = topo(&m);
    let face = meshseg_mesh_core::FaceId(77);
    let bary = [0.2, 0.5, 0.3];
    let [a, b, c] = m.triangle(face);
    let p = a * bary[0] + b * bary[1] + c * bary[2];
    let d = fmm_with(
        &m,
        &t,
        &[Source::Point {
            face,
            barycentric: bary,
        }],
        &FmmOptions::DEFAULT,
    );
    let exact: Vec<f64> = m.positions().iter().map(|q| (*q - p).length()).collect();
    let (mean, max) = errors(&d, &exact);
    eprintln!("point source: mean {mean:.2e} max {max:.2e}");
    assert!(mean < 1e-3 && max < 1e-2, "{mean} {max}");
    // The face's corners are exact.
    for &v in &m.faces()[face.to_usize()] {
        assert!((d[v as usize] - exact[v as usize]).abs() < 1e-12);
    }
}
