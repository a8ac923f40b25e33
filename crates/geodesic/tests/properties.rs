//! Invariants of the distance fields on a fixture suite: zero at sources, the edge bound
//! `d(v) <= d(u) + |uv|`, multi-source fields against the minimum of single-source fields,
//! stop rules, unreachable components, and bit-for-bit determinism across thread counts.

mod common;

use common::*;
use meshseg_geodesic::{FmmOptions, Source, dijkstra, fmm, fmm_many, fmm_with};
use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};
use proptest::prelude::*;

/// Two disjoint components: a jittered sphere and a flat patch with a boundary.
fn two_components(seed: u64) -> TriMesh {
    let a = jittered_sphere(2, 0.3, seed);
    let (b, _) = flat_irregular(8, seed);
    let (mut pos, mut faces) = a.into_parts();
    let off = pos.len() as u32;
    let (pb, fb) = b.into_parts();
    pos.extend(pb.iter().map(|p| *p + DVec3::new(5.0, 0.0, 0.0)));
    faces.extend(fb.iter().map(|f| f.map(|i| i + off)));
    TriMesh::new(pos, faces).unwrap()
}

fn fixtures(seed: u64) -> Vec<(&'static str, TriMesh)> {
    vec![
        ("flat", flat_irregular(12, seed).0),
        ("sphere", jittered_sphere(2, 0.35, seed)),
        ("cylinder", cylinder(20, 9, 1.5)),
        ("two components", two_components(seed)),
    ]
}

/// Checks `d(v) <= d(u) + |uv|` on every edge with a finite end (relative tolerance for the
/// `f32` edge lengths kept by the solver).
fn check_edge_bound(m: &TriMesh, t: &Topology, d: &[f64]) -> Result<(), TestCaseError> {
    for &[a, b] in t.edges() {
        let (da, db) = (d[a as usize], d[b as usize]);
        let len = (m.position(VertexId(a)) - m.position(VertexId(b))).length();
        let tol = 1e-6 * len + 1e-12;
        if da.is_finite() || db.is_finite() {
            prop_assert!(db <= da + len + tol, "edge {a}-{b}: {db} > {da} + {len}");
            prop_assert!(da <= db + len + tol, "edge {a}-{b}: {da} > {db} + {len}");
        }
    }
    Ok(())
}

proptest! {
    // A fixed seed keeps the suite reproducible (bound checks below are measured margins).
    #![proptest_config(ProptestConfig {
        cases: 32,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261213),
        ..ProptestConfig::default()
    })]

    #[test]
    fn fields_are_zero_at_sources_and_bounded_by_edges(seed in 0u64..1000, pick in 0usize..10_000) {
        for (name, m) in fixtures(seed) {
            let t = topo(&m);
            let s = VertexId::new(pick % m.num_vertices());
            for d in [fmm(&m, &t, &[s]), dijkstra(&m, &t, &[s])] {
                prop_assert_eq!(d[s.to_usize()], 0.0, "{}", name);
                prop_assert!(d.iter().all(|x| *x >= 0.0), "{}", name);
                check_edge_bound(&m, &t, &d)?;
                // Every vertex of the source's component is reached, no other.
                let comp = t.face_components();
                let mut vcomp = vec![u32::MAX; m.num_vertices()];
                for (f, tri) in m.faces().iter().enumerate() {
                    for &v in tri {
                        vcomp[v as usize] = comp[f];
                    }
                }
                for v in 0..m.num_vertices() {
                    prop_assert_eq!(d[v].is_finite(), vcomp[v] == vcomp[s.to_usize()], "{} v{}", name, v);
                }
            }
        }
    }

    #[test]
    fn multi_source_is_min_of_single_sources(seed in 0u64..1000, a in 0usize..10_000, b in 0usize..10_000) {
        for (name, m) in fixtures(seed) {
            let t = topo(&m);
            let n = m.num_vertices();
            let (sa, sb) = (VertexId::new(a % n), VertexId::new(b % n));
            // Dijkstra: exactly the minimum.
            let dm = dijkstra(&m, &t, &[sa, sb]);
            let (da, db) = (dijkstra(&m, &t, &[sa]), dijkstra(&m, &t, &[sb]));
            for v in 0..n {
                prop_assert_eq!(dm[v], da[v].min(db[v]));
            }
            // FMM: equal away from where the two fronts meet; where they meet, the updates
            // that mix both fronts may differ by a fraction of an edge length.
            let fm = fmm(&m, &t, &[sa, sb]);
            let (fa, fb) = (fmm(&m, &t, &[sa]), fmm(&m, &t, &[sb]));
            let h = m.mean_edge_length();
            // Longest edge at each vertex: the scale of the local error.
            let mut hv = vec![0.0f64; n];
            for &[p, q] in t.edges() {
                let l = (m.position(VertexId(p)) - m.position(VertexId(q))).length();
                hv[p as usize] = hv[p as usize].max(l);
                hv[q as usize] = hv[q as usize].max(l);
            }
            let mut worst = 0.0f64;
            for v in 0..n {
                let min = fa[v].min(fb[v]);
                if min.is_finite() {
                    let dev = (fm[v] - min).abs();
                    worst = worst.max(dev / hv[v]);
                    // Away from the meeting line (where both fronts are more than four edge
                    // lengths apart), the fields agree to rounding.
                    if (fa[v] - fb[v]).abs() > 4.0 * h {
                        prop_assert!(dev <= 1e-9 * min.max(h), "{}: v{} {} vs {}", name, v, fm[v], min);
                    }
                } else {
                    prop_assert!(fm[v].is_infinite());
                }
            }
            // Where they meet, within half of the longest local edge (measured worst: 0.4).
            prop_assert!(worst <= 0.5, "{}: deviation {} local edge lengths", name, worst);
            prop_assert_eq!(fm[sa.to_usize()], 0.0);
            prop_assert_eq!(fm[sb.to_usize()], 0.0);
        }
    }
}

#[test]
fn stop_rules() {
    let m = jittered_sphere(3, 0.3, 5);
    let t = topo(&m);
    let s = [Source::Vertex(VertexId(0))];
    let full = fmm_with(&m, &t, &s, &FmmOptions::DEFAULT);
    // Maximum distance: exact below it, infinity above.
    let limited = fmm_with(&m, &t, &s, &FmmOptions::DEFAULT.with_max_distance(1.0));
    let mut cut = 0;
    for (a, b) in full.iter().zip(&limited) {
        if *a <= 1.0 {
            assert_eq!(a, b);
        } else {
            assert_eq!(*b, f64::INFINITY);
            cut += 1;
        }
    }
    assert!(cut > m.num_vertices() / 2);
    // Targets: their values are final; marching stopped early.
    let targets = vec![VertexId(5), VertexId(17)];
    let early = fmm_with(
        &m,
        &t,
        &s,
        &FmmOptions::DEFAULT.with_targets(targets.clone()),
    );
    for v in &targets {
        assert_eq!(early[v.to_usize()], full[v.to_usize()]);
    }
    let reached = early.iter().filter(|x| x.is_finite()).count();
    assert!(reached < m.num_vertices(), "{reached}");
    for (a, b) in full.iter().zip(&early) {
        assert!(b.is_infinite() || a == b);
    }
}

#[test]
fn visiting_solve_freezes_in_distance_order_and_stops_when_asked() {
    let m = jittered_sphere(3, 0.3, 5);
    let t = topo(&m);
    let solver = meshseg_geodesic::FmmSolver::new(&m, &t);
    let s = [Source::Vertex(VertexId(0))];
    let options = FmmOptions::DEFAULT.with_max_distance(1.5);
    let full = solver.solve(&s, &options);
    // Visiting to the end: the same field, every reached vertex visited once, in ascending
    // order of its final distance.
    let mut order = Vec::new();
    let same = solver.solve_visit(&s, &options, |v, d| {
        order.push((v, d));
        true
    });
    assert_eq!(same, full);
    assert_eq!(order.len(), full.iter().filter(|d| d.is_finite()).count());
    for w in order.windows(2) {
        assert!(w[0].1 <= w[1].1);
    }
    for &(v, d) in &order {
        assert_eq!(d, full[v.to_usize()]);
    }
    // Stopping at the 20th vertex: those 20 keep their distances, nothing else is reached.
    let mut n = 0;
    let early = solver.solve_visit(&s, &options, |_, _| {
        n += 1;
        n < 20
    });
    assert_eq!(n, 20);
    let reached: Vec<usize> = (0..early.len()).filter(|&v| early[v].is_finite()).collect();
    let mut first: Vec<usize> = order[..20].iter().map(|(v, _)| v.to_usize()).collect();
    first.sort_unstable();
    assert_eq!(reached, first);
    for v in reached {
        assert_eq!(early[v], full[v]);
    }
}

#[test]
fn invalid_sources_are_ignored_or_reported() {
    let m = icosphere(1);
    let t = topo(&m);
    let bad = [
        Source::Vertex(VertexId(10_000)),
        Source::Point {
            face: meshseg_mesh_core::FaceId(0),
            barycentric: [0.5, 0.6, 0.1],
        },
    ];
    assert!(
        fmm_with(&m, &t, &bad, &FmmOptions::DEFAULT)
            .iter()
            .all(|x| x.is_infinite())
    );
    let e = meshseg_geodesic::check_sources(&m, &bad[..1]).unwrap_err();
    assert!(e.to_string().contains("10000"), "{e}");
    assert!(matches!(
        meshseg_geodesic::check_sources(&m, &bad[1..]),
        Err(meshseg_geodesic::GeodesicError::BadBarycentric { .. })
    ));
    let e = meshseg_geodesic::check_sources(
        &m,
        &[Source::Point {
            face: meshseg_mesh_core::FaceId(999),
            barycentric: [1.0, 0.0, 0.0],
        }],
    )
    .unwrap_err();
    assert!(matches!(
        e,
        meshseg_geodesic::GeodesicError::FaceOutOfRange { .. }
    ));
    // Empty meshes and empty source lists.
    let empty = TriMesh::default();
    assert!(fmm(&empty, &topo(&empty), &[]).is_empty());
    assert!(fmm(&m, &t, &[]).iter().all(|x| x.is_infinite()));
}

#[test]
fn many_sources_are_deterministic_across_thread_counts() {
    let m = jittered_sphere(3, 0.3, 9);
    let t = topo(&m);
    let sources: Vec<VertexId> = (0..24).map(|i| VertexId(i * 25)).collect();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| fmm_many(&m, &t, &sources))
    };
    let one = run(1);
    let two = run(2);
    let bits =
        |f: &Vec<Vec<f64>>| -> Vec<u64> { f.iter().flatten().map(|x| x.to_bits()).collect() };
    assert_eq!(bits(&one), bits(&two));
    for (i, &s) in sources.iter().enumerate() {
        let single = fmm(&m, &t, &[s]);
        assert_eq!(
            single.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            one[i].iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261217),
        ..ProptestConfig::default()
    })]

    /// The bucket-queue search of `DijkstraSolver` returns the heap-ordered search's bits, on
    /// the fixtures and on a grid whose edge lengths span three orders of magnitude (many
    /// vertices re-processed within a bucket, distances spread over many buckets).
    #[test]
    fn dijkstra_solver_matches_the_heap_search_bit_for_bit(
        seed in 0u64..1000,
        picks in proptest::collection::vec(0usize..10_000, 1..4),
    ) {
        let (pos, faces) = test_meshes::shapes::grid(24, 18).into_parts();
        let stretched: Vec<DVec3> = pos
            .iter()
            .map(|p| DVec3::new((p.x * 7.0).exp(), p.y * (1.0 + p.x), 0.1 * (p.x * p.y).sin()))
            .collect();
        let mut meshes = fixtures(seed);
        meshes.push(("stretched grid", TriMesh::new(stretched, faces).unwrap()));
        for (name, m) in meshes {
            let t = topo(&m);
            let solver = meshseg_geodesic::DijkstraSolver::new(&m, &t);
            let s: Vec<VertexId> = picks.iter().map(|&p| VertexId::new(p % m.num_vertices())).collect();
            let a = solver.solve(&s);
            let b = dijkstra(&m, &t, &s);
            prop_assert_eq!(a.len(), b.len());
            for (v, (x, y)) in a.iter().zip(&b).enumerate() {
                prop_assert_eq!(x.to_bits(), y.to_bits(), "{} vertex {}", name, v);
            }
        }
    }
}
