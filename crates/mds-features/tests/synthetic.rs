//! The feature stage on synthetic meshes: a starfish (known arm tips), a sphere, tiny meshes,
//! several components, determinism and input errors.

mod common;

use common::{concat, icosphere, starfish};
use meshseg_mds_features::{
    Candidates, FeatureError, FeatureOptions, exact_mean_distance, feature_fields, feature_points,
};
use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

/// Asserts that `points` match `tips` one to one, each within `tol` (geodesic) of its tip.
fn assert_tips(mesh: &TriMesh, topo: &Topology, points: &[VertexId], tips: &[u32], tol: f64) {
    assert_eq!(
        points.len(),
        tips.len(),
        "expected one feature per tip: {points:?} vs tips {tips:?}"
    );
    let mut used = vec![false; points.len()];
    for &t in tips {
        let d = meshseg_geodesic::dijkstra(mesh, topo, &[VertexId(t)]);
        let (best, dist) = points
            .iter()
            .enumerate()
            .filter(|(i, _)| !used[*i])
            .map(|(i, p)| (i, d[p.to_usize()]))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            dist <= tol,
            "tip v#{t}: nearest feature {} is {dist} away (tolerance {tol})",
            points[best]
        );
        used[best] = true;
    }
}

#[test]
fn starfish_gives_its_five_arm_tips() {
    let (mesh, tips) = starfish(4, 5, 1.5);
    let topo = Topology::new(&mesh).unwrap();
    let tol = 0.05 * mesh.total_area().sqrt();
    for options in [FeatureOptions::DEFAULT, FeatureOptions::PAPER] {
        let f = feature_points(&mesh, &topo, &options).unwrap();
        assert_tips(&mesh, &topo, &f.vertices(), &tips, tol);
        // Scores are sorted, and every point is a coarse point or climbed from one.
        assert!(f.points.windows(2).all(|w| w[0].score >= w[1].score));
        assert!(f.coarse.components[0].len() >= 5);
        assert_eq!(f.fields.components[0].landmarks.len(), options.landmarks);
    }
}

#[test]
fn three_and_seven_arms() {
    for arms in [3, 7] {
        let (mesh, tips) = starfish(4, arms, 1.5);
        let topo = Topology::new(&mesh).unwrap();
        let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
        assert_tips(
            &mesh,
            &topo,
            &f.vertices(),
            &tips,
            0.05 * mesh.total_area().sqrt(),
        );
    }
}

#[test]
fn sphere_gives_no_features() {
    let (p, f) = icosphere(4);
    let mesh = TriMesh::new(p, f).unwrap();
    let topo = Topology::new(&mesh).unwrap();
    // At the recommended prominence (0.025) the tessellation's ripples pass as weak points;
    // a prominence of 0.1 rejects every one of them.
    let strict = FeatureOptions::DEFAULT.with_min_protrusion(0.1);
    let default = feature_points(&mesh, &topo, &strict).unwrap();
    assert!(default.points.is_empty(), "{:?}", default.points);
    let weak = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
    assert!(
        weak.points.iter().all(|p| p.protrusion < 0.1),
        "{:?}",
        weak.points
    );
    // The paper's filter has no threshold: the icosphere's tessellation ripples the score, and
    // its maxima near the 12 valence-5 vertices (1.1 apart, for a radius of 1.0) can survive.
    // They barely stand out: the protrusion test of the default removes them.
    let paper = feature_points(&mesh, &topo, &FeatureOptions::PAPER).unwrap();
    assert!(paper.points.len() <= 12, "{:?}", paper.points);
    assert!(
        paper.points.iter().all(|p| p.protrusion < 0.1),
        "{:?}",
        paper.points
    );
}

#[test]
fn tiny_and_degenerate_meshes_are_not_errors() {
    let tet = TriMesh::from_arrays(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    )
    .unwrap();
    let tri =
        TriMesh::from_arrays(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], &[[0, 1, 2]]).unwrap();
    let flat =
        TriMesh::from_arrays(&[[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], &[[0, 1, 2]]).unwrap();
    let empty = TriMesh::default();
    for mesh in [tet, tri, flat, empty] {
        let topo = Topology::new(&mesh).unwrap();
        let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
        assert!(f.points.len() <= 1, "{:?}", f.points);
        // The paper's radius is shorter than the tetrahedron's edges: each corner is alone in
        // its neighbourhood. Few points, no error.
        let f = feature_points(&mesh, &topo, &FeatureOptions::PAPER).unwrap();
        assert!(
            f.points.len() <= mesh.num_vertices().min(4),
            "{:?}",
            f.points
        );
    }
}

#[test]
fn features_per_component() {
    let (a, tips_a) = starfish(3, 5, 1.5);
    let (b, tips_b) = starfish(3, 3, 1.5);
    let n = a.num_vertices() as u32;
    let mesh = concat(&a, &b, DVec3::new(10.0, 0.0, 0.0));
    let topo = Topology::new(&mesh).unwrap();
    let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
    assert_eq!(f.fields.components.len(), 2);
    let (in_a, in_b): (Vec<&meshseg_mds_features::FeaturePoint>, Vec<_>) =
        f.points.iter().partition(|p| p.vertex.0 < n);
    assert!(
        in_a.iter()
            .all(|p| p.component == f.fields.components[0].component)
    );
    assert!(
        in_b.iter()
            .all(|p| p.component == f.fields.components[1].component)
    );
    let tips: Vec<u32> = tips_a
        .iter()
        .copied()
        .chain(tips_b.iter().map(|t| t + n))
        .collect();
    assert_tips(
        &mesh,
        &topo,
        &f.vertices(),
        &tips,
        0.05 * a.total_area().sqrt(),
    );
}

#[test]
fn deterministic_across_runs_and_thread_counts() {
    let (mesh, _) = starfish(4, 5, 1.5);
    let topo = Topology::new(&mesh).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
            let bits: Vec<(u32, u64, u64, [u64; 3])> = f
                .points
                .iter()
                .map(|p| {
                    (
                        p.vertex.0,
                        p.score.to_bits(),
                        p.protrusion.to_bits(),
                        p.position.to_array().map(f64::to_bits),
                    )
                })
                .collect();
            let emb: Vec<u64> = f.embedding.components[0]
                .points
                .iter()
                .flat_map(|p| p.to_array().map(f64::to_bits))
                .collect();
            let ff = feature_fields(&mesh, &topo, &f.points);
            (bits, emb, f.coarse.components.clone(), ff)
        })
    };
    let one = run(1);
    assert!(!one.0.is_empty());
    assert_eq!(one, run(1));
    assert_eq!(one, run(2));
}

#[test]
fn mean_distance_approximation_is_close() {
    let (mesh, _) = starfish(4, 5, 1.5);
    let topo = Topology::new(&mesh).unwrap();
    let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT).unwrap();
    let c = &f.fields.components[0];
    for i in (0..c.vertices.len()).step_by(211) {
        let exact = exact_mean_distance(&mesh, &topo, c, i, FeatureOptions::DEFAULT.metric);
        let rel = (c.mean_distance[i] - exact).abs() / exact;
        assert!(
            rel < 0.01,
            "vertex {i}: {} vs exact {exact}",
            c.mean_distance[i]
        );
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let (mesh, _) = starfish(2, 5, 1.5);
    let topo = Topology::new(&mesh).unwrap();
    let bad = [
        FeatureOptions::DEFAULT.with_mds_dimension(4),
        FeatureOptions::DEFAULT.with_landmarks(3),
        FeatureOptions::DEFAULT.with_radius_factor(0.0),
        FeatureOptions::DEFAULT.with_radius_factor(f64::NAN),
        FeatureOptions::DEFAULT.with_min_protrusion(-1.0),
    ];
    for o in bad {
        let e = feature_points(&mesh, &topo, &o).unwrap_err();
        assert!(matches!(e, FeatureError::InvalidOptions { .. }), "{e}");
    }
    let (other, _) = starfish(1, 5, 1.5);
    let other_topo = Topology::new(&other).unwrap();
    let e = feature_points(&mesh, &other_topo, &FeatureOptions::DEFAULT).unwrap_err();
    assert!(matches!(e, FeatureError::TopologyMismatch { .. }), "{e}");
}

#[test]
fn two_dimensional_embedding_also_finds_a_planar_star() {
    let (mesh, tips) = starfish(4, 5, 1.5);
    let topo = Topology::new(&mesh).unwrap();
    let f = feature_points(&mesh, &topo, &FeatureOptions::DEFAULT.with_mds_dimension(2)).unwrap();
    assert!(f.embedding.components[0].eigenvalues.len() <= 2);
    assert_tips(
        &mesh,
        &topo,
        &f.vertices(),
        &tips,
        0.05 * mesh.total_area().sqrt(),
    );
}

/// Nine long thin arms of different lengths, a little in and out of the xy-plane (a fixed
/// pseudo-random sequence): an octopus. The embedding's hull misses one arm's tip, whose arm
/// then gets no feature point; the score's local maxima do not.
#[test]
fn every_arm_of_an_octopus_gets_its_point() {
    let (p, f) = icosphere(5);
    let mut state = 2u64;
    let mut rnd = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let arms: Vec<(DVec3, f64)> = (0..9)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 9.0 + 0.2 * rnd();
            let d = DVec3::new(a.cos(), a.sin(), 0.3 * (rnd() - 0.5)).normalize();
            (d, 3.0 + 2.0 * rnd())
        })
        .collect();
    let q: Vec<DVec3> = p
        .iter()
        .map(|&v| {
            let push: f64 = arms
                .iter()
                .map(|(d, l)| l * v.dot(*d).max(0.0).powi(80))
                .sum();
            v * (1.0 + push)
        })
        .collect();
    let tips: Vec<u32> = arms
        .iter()
        .map(|(d, _)| {
            (0..q.len())
                .max_by(|&i, &j| q[i].dot(*d).total_cmp(&q[j].dot(*d)))
                .unwrap() as u32
        })
        .collect();
    let mesh = TriMesh::new(q, f).unwrap();
    let topo = Topology::new(&mesh).unwrap();
    let options = FeatureOptions::DEFAULT;
    assert_eq!(options.candidates, Candidates::HullAndMaxima);
    let all = feature_points(&mesh, &topo, &options).unwrap();
    assert_tips(
        &mesh,
        &topo,
        &all.vertices(),
        &tips,
        0.05 * mesh.total_area().sqrt(),
    );
    let hull = feature_points(&mesh, &topo, &options.with_candidates(Candidates::Hull)).unwrap();
    assert_eq!(hull.points.len(), 8, "the hull alone misses an arm");
    // The hull's corners are among the candidates of the default.
    for (h, a) in hull.coarse.components.iter().zip(&all.coarse.components) {
        assert!(h.iter().all(|v| a.binary_search(v).is_ok()));
        assert!(a.len() > h.len());
    }
}
