//! Metric invariants (proptest): identical inputs score 0, label permutations change nothing,
//! RI/HD/CD/GCE/LCE are symmetric while Rm and Rf swap, and normalisation only splits.

use meshseg_benchmark_eval::{EvalMesh, Scores, compact_labels, evaluate, normalize_segmentation};
use meshseg_mesh_core::{Topology, TriMesh};
use proptest::prelude::*;

const NU: usize = 6;
const NV: usize = 5;
const FACES: usize = 2 * NU * NV;

/// A closed torus of `2·NU·NV` triangles with unequal face areas (the radii vary around it).
fn torus() -> (TriMesh, Topology) {
    let mut pos = Vec::new();
    for i in 0..NU {
        for j in 0..NV {
            let u = i as f64 / NU as f64 * std::f64::consts::TAU;
            let v = j as f64 / NV as f64 * std::f64::consts::TAU;
            let r = 0.5 + 0.1 * (i as f64) + 0.05 * (j as f64);
            let big = 2.0 + 0.3 * u.sin();
            pos.push([
                (big + r * v.cos()) * u.cos(),
                (big + r * v.cos()) * u.sin(),
                r * v.sin(),
            ]);
        }
    }
    let id = |i: usize, j: usize| ((i % NU) * NV + (j % NV)) as u32;
    let mut faces = Vec::new();
    for i in 0..NU {
        for j in 0..NV {
            faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            faces.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let m = TriMesh::from_arrays(&pos, &faces).unwrap();
    let t = Topology::new(&m).unwrap();
    assert!(t.is_closed());
    (m, t)
}

fn labels() -> impl Strategy<Value = Vec<u32>> {
    prop_oneof![
        prop::collection::vec(0u32..2, FACES),
        prop::collection::vec(0u32..5, FACES),
        prop::collection::vec(0u32..40, FACES),
        // Blocky labellings (contiguous runs), closer to real segmentations.
        prop::collection::vec(0u32..4, NU)
            .prop_map(|rows| { (0..FACES).map(|f| rows[f / (2 * NV)]).collect() }),
    ]
}

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12
}

fn same(a: &Scores, b: &Scores) -> bool {
    let cd = match (a.cd, b.cd) {
        (Some(x), Some(y)) => near(x, y),
        (None, None) => true,
        _ => false,
    };
    cd && near(a.hd, b.hd)
        && near(a.ri, b.ri)
        && near(a.gce, b.gce)
        && near(a.lce, b.lce)
        && near(a.gcef, b.gcef)
        && near(a.lcef, b.lcef)
}

proptest! {
    #![proptest_config(ProptestConfig { failure_persistence: None, ..ProptestConfig::with_cases(128) })]

    #[test]
    fn identical_scores_zero(s in labels()) {
        let (m, t) = torus();
        let e = evaluate(&m, &t, &s, &s).unwrap();
        for (metric, v) in e.iter() {
            if let Some(v) = v {
                prop_assert!(v.abs() <= 1e-12, "{metric:?} = {v}");
            }
        }
        let one_segment = s.iter().all(|&l| l == s[0]);
        prop_assert_eq!(e.cd.is_none(), one_segment);
        // One segment against anything: every reference segment lies inside it, so the
        // missing rate is exactly 0, and the consistency errors are 0 by the one-segment rule.
        let none = evaluate(&m, &t, &[0; FACES], &s).unwrap();
        prop_assert_eq!(none.rm, 0.0);
        prop_assert_eq!(none.gce + none.lce + none.gcef + none.lcef, 0.0);
        prop_assert_eq!(none.cd, None);
    }

    #[test]
    fn label_permutation_changes_nothing(
        s1 in labels(),
        s2 in labels(),
        perm in Just((0u32..40).collect::<Vec<_>>()).prop_shuffle(),
    ) {
        let (m, t) = torus();
        let base = evaluate(&m, &t, &s1, &s2).unwrap();
        let p1: Vec<u32> = s1.iter().map(|&l| 1000 + 7 * perm[l as usize]).collect();
        let p2: Vec<u32> = s2.iter().map(|&l| perm[(39 - l) as usize]).collect();
        // Label classes are unchanged, so the scores are bit-for-bit the same.
        prop_assert_eq!(evaluate(&m, &t, &p1, &s2).unwrap(), base);
        prop_assert_eq!(evaluate(&m, &t, &p1, &p2).unwrap(), base);
    }

    #[test]
    fn symmetric_and_bounded(s1 in labels(), s2 in labels()) {
        let (m, t) = torus();
        let a = evaluate(&m, &t, &s1, &s2).unwrap();
        let b = evaluate(&m, &t, &s2, &s1).unwrap();
        prop_assert!(same(&a, &b), "{a:?} vs {b:?}");
        prop_assert!(near(a.rm, b.rf) && near(a.rf, b.rm), "{a:?} vs {b:?}");
        prop_assert!(near(a.hd, (a.rm + a.rf) / 2.0));
        for (metric, v) in a.iter() {
            if let Some(v) = v {
                prop_assert!(v >= 0.0, "{metric:?} = {v}");
                if metric != meshseg_benchmark_eval::Metric::Cd {
                    prop_assert!(v <= 1.0, "{metric:?} = {v}");
                }
            }
        }
        prop_assert!(a.lce <= a.gce + 1e-12 && a.lcef <= a.gcef + 1e-12);
    }

    #[test]
    fn normalisation_only_splits(s in labels()) {
        let (m, t) = torus();
        let n = normalize_segmentation(&t, &s).unwrap();
        // Idempotent up to renumbering (split-off parts get labels after the original ones,
        // so the output itself is not in first-appearance order).
        let again = normalize_segmentation(&t, &n).unwrap();
        prop_assert_eq!(compact_labels(&again), compact_labels(&n));
        // Labels are 0..k, all used.
        let k = *n.iter().max().unwrap() as usize + 1;
        prop_assert_eq!(compact_labels(&n).1, k);
        // Every new segment lies inside one old label, and is edge-connected.
        let mut owner = vec![u32::MAX; k];
        for f in 0..FACES {
            let o = &mut owner[n[f] as usize];
            prop_assert!(*o == u32::MAX || *o == s[f]);
            *o = s[f];
        }
        for seg in 0..k as u32 {
            let faces: Vec<usize> = (0..FACES).filter(|&f| n[f] == seg).collect();
            let mut seen = [false; FACES];
            let mut stack = vec![faces[0]];
            seen[faces[0]] = true;
            let mut count = 0;
            while let Some(f) = stack.pop() {
                count += 1;
                for g in t.face_neighbors(meshseg_mesh_core::FaceId::new(f)) {
                    let g = g.to_usize();
                    if n[g] == seg && !seen[g] {
                        seen[g] = true;
                        stack.push(g);
                    }
                }
            }
            prop_assert_eq!(count, faces.len());
        }
        // Cuts do not change, so neither does CD against anything.
        let em = EvalMesh::new(&m, &t).unwrap();
        let (ps, pn) = (em.prepare(&s).unwrap(), em.prepare(&n).unwrap());
        prop_assert_eq!(ps.cut_vertices(), pn.cut_vertices());
    }
}
