//! Known answers on a tiny mesh, worked out by hand (the derivations are in the comments).

use meshseg_benchmark_eval::{
    EvalError, EvalMesh, average_radius, consistency_errors, cut_discrepancy, cut_vertices,
    evaluate, hamming_distance, normalize_segmentation, rand_index,
};
use meshseg_mesh_core::{Topology, TriMesh, VertexId};

/// An octahedron with its top apex raised to z = 2:
/// v0 (1,0,0), v1 (0,1,0), v2 (-1,0,0), v3 (0,-1,0), v4 (0,0,2) top, v5 (0,0,-1) bottom.
/// Top faces f0..f3 = (0,1,4) (1,2,4) (2,3,4) (3,0,4), bottom faces f4..f7 = (1,0,5) (2,1,5)
/// (3,2,5) (0,3,5).
///
/// A face with equator corners (1,0,0), (0,1,0) and apex (0,0,h) has area
/// ½ |(-1,1,0) × (-1,0,h)| = ½ |(h, h, 1)| = ½ √(2h² + 1): top faces (h = 2) t = 3/2,
/// bottom faces (h = 1) b = √3/2. All top faces are congruent, and so are the bottom ones.
fn octahedron() -> (TriMesh, Topology) {
    let m = TriMesh::from_arrays(
        &[
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 2.0],
            [0.0, 0.0, -1.0],
        ],
        &[
            [0, 1, 4],
            [1, 2, 4],
            [2, 3, 4],
            [3, 0, 4],
            [1, 0, 5],
            [2, 1, 5],
            [3, 2, 5],
            [0, 3, 5],
        ],
    )
    .unwrap();
    let t = Topology::new(&m).unwrap();
    (m, t)
}

const T: f64 = 1.5;
fn b() -> f64 {
    3f64.sqrt() / 2.0
}

/// S1: top (0) / bottom (1).
const S1: [u32; 8] = [0, 0, 0, 0, 1, 1, 1, 1];
/// S2: {f0, f1, f4} = 0, {f2, f3} = 1, {f5, f6, f7} = 2 (each edge-connected).
const S2: [u32; 8] = [0, 0, 1, 1, 0, 2, 2, 2];

// The contingency table of (S1, S2), N = 8:
//   cell (0,0) = {f0, f1}: n = 2, α = 2t = 3
//   cell (0,1) = {f2, f3}: n = 2, α = 2t = 3
//   cell (1,0) = {f4}:     n = 1, α = b
//   cell (1,2) = {f5..f7}: n = 3, α = 3b
// r = (4, 4), c = (3, 2, 3); R = (6, 4b), C = (3 + b, 3, 3b); A = 6 + 4b.

fn close(a: f64, e: f64) {
    assert!((a - e).abs() <= 1e-12 * e.abs().max(1.0), "{a} != {e}");
}

#[test]
fn areas_are_as_computed_by_hand() {
    let (m, _) = octahedron();
    let a = m.face_areas();
    for f in 0..4 {
        close(a[f], T);
        close(a[f + 4], b());
    }
}

#[test]
fn rand_index_by_hand() {
    // Σ P(r_i) = P(4) + P(4) = 6 + 6 = 12; Σ P(c_j) = P(3) + P(2) + P(3) = 3 + 1 + 3 = 7;
    // Σ P(n_ij) = P(2) + P(2) + P(1) + P(3) = 1 + 1 + 0 + 3 = 5.
    // Numerator 12 + 7 - 2·5 = 9 disagreeing pairs. Denominator N · ((N-1) div 2) = 8 · 3 = 24
    // (the textbook pair count would be 28).
    let ri = rand_index(&S1, &S2).unwrap();
    assert_eq!(ri, 9.0 / 24.0);
    assert_ne!(ri, 9.0 / 28.0);
    assert_eq!(rand_index(&S2, &S1).unwrap(), 9.0 / 24.0);
}

#[test]
fn rand_index_integer_division_even_and_odd() {
    // Even N = 4, S1 = {0,1},{2,3}, S2 = {0},{1,2,3}: ΣP(r) = 2, ΣP(c) = 3, ΣP(n) = P(1) +
    // P(1) + P(2) = 1 → numerator 3. (N-1) div 2 = 1 (not 1.5): RI = 3 / 4 / 1 = 0.75, where
    // the textbook value is 3/6 = 0.5.
    assert_eq!(rand_index(&[0, 0, 1, 1], &[0, 1, 1, 1]).unwrap(), 0.75);
    // Odd N = 5, S1 = {0,1,2},{3,4}, S2 = all one segment: ΣP(r) = 3 + 1 = 4, ΣP(c) = 10,
    // ΣP(n) = 4 → numerator 6; (N-1) div 2 = 2 exactly, so RI = 6/5/2 = 0.6, the textbook 6/10.
    assert_eq!(rand_index(&[0, 0, 0, 1, 1], &[0; 5]).unwrap(), 0.6);
    // N = 7 (N - 1 = 6, the divisor 3 is exact again). S1 = {0..3},{4..6}, S2 one segment:
    // ΣP(r) + ΣP(c) − 2ΣP(n) = (6 + 3) + 21 − 2 (6 + 3) = 12 → 12 / 7 / 3 = 4/7.
    close(
        rand_index(&[0, 0, 0, 0, 1, 1, 1], &[9; 7]).unwrap(),
        4.0 / 7.0,
    );
}

#[test]
fn hamming_by_hand() {
    let (m, _) = octahedron();
    let areas = m.face_areas();
    let b = b();
    let a = 6.0 + 4.0 * b;
    // Column maxima (best S1 segment per S2 segment): j=0: max(3, b) = 3; j=1: 3; j=2: 3b.
    // D12 = A − (6 + 3b) = b → Rm = b / (6 + 4b).
    // Row maxima: i=0: max(3, 3) = 3; i=1: max(b, 3b) = 3b. D21 = A − (3 + 3b) = 3 + b →
    // Rf = (3 + b) / (6 + 4b). HD = (3 + 2b) / (2 (6 + 4b)) = 1/4 exactly.
    let h = hamming_distance(&areas, &S1, &S2).unwrap();
    close(h.missing_rate, b / a);
    close(h.false_alarm_rate, (3.0 + b) / a);
    close(h.distance, 0.25);
    // Swapping the roles swaps the rates.
    let g = hamming_distance(&areas, &S2, &S1).unwrap();
    close(g.missing_rate, (3.0 + b) / a);
    close(g.false_alarm_rate, b / a);
}

#[test]
fn consistency_by_hand() {
    let (m, _) = octahedron();
    let areas = m.face_areas();
    let b = b();
    // Face counts, per cell (n; E12 = 1 − n/r_i; E21 = 1 − n/c_j):
    //   (0,0): 2; 1 − 2/4 = 1/2; 1 − 2/3 = 1/3
    //   (0,1): 2; 1/2; 1 − 2/2 = 0
    //   (1,0): 1; 1 − 1/4 = 3/4; 1 − 1/3 = 2/3
    //   (1,2): 3; 1 − 3/4 = 1/4; 0
    // Σ n E12 = 1 + 1 + 3/4 + 3/4 = 7/2; Σ n E21 = 2/3 + 0 + 2/3 + 0 = 4/3.
    // GCEf = min(7/2, 4/3) / 8 = 1/6; LCEf = (2·1/3 + 0 + 2/3 + 0) / 8 = 1/6.
    // By area (α; Ea12 = 1 − α/R_i; Ea21 = 1 − α/C_j), still weighted by n:
    //   (0,0): 3; 1 − 3/6 = 1/2; 1 − 3/(3+b) = b/(3+b)
    //   (0,1): 3; 1/2; 1 − 3/3 = 0
    //   (1,0): b; 1 − b/4b = 3/4; 1 − b/(3+b) = 3/(3+b)
    //   (1,2): 3b; 1/4; 0
    // Σ n Ea12 = 7/2; Σ n Ea21 = 2b/(3+b) + 3/(3+b) = (3 + 2b)/(3 + b) ≈ 1.224 → GCE =
    // (3 + 2b) / (8 (3 + b)). LCE: min per cell = b/(3+b) (since b/(3+b) ≈ 0.224 < 1/2), 0,
    // min(3/4, 3/(3+b) ≈ 0.776) = 3/4, 0 → LCE = (2b/(3+b) + 3/4) / 8.
    let c = consistency_errors(&areas, &S1, &S2).unwrap();
    close(c.gcef, 1.0 / 6.0);
    close(c.lcef, 1.0 / 6.0);
    close(c.gce, (3.0 + 2.0 * b) / (8.0 * (3.0 + b)));
    close(c.lce, (2.0 * b / (3.0 + b) + 0.75) / 8.0);
    // One segment, or N segments, on either side: all zero.
    let single = consistency_errors(&areas, &S1, &[0; 8]).unwrap();
    assert_eq!(single.gce + single.lce + single.gcef + single.lcef, 0.0);
    let each: Vec<u32> = (0..8).collect();
    let all = consistency_errors(&areas, &each, &S2).unwrap();
    assert_eq!(all.gce + all.lce + all.gcef + all.lcef, 0.0);
}

#[test]
fn cut_discrepancy_by_hand() {
    let (m, t) = octahedron();
    let b = b();
    // S1 cuts the four equator edges: C1 = {v0, v1, v2, v3}.
    let c1 = cut_vertices(&t, &S1).unwrap();
    assert_eq!(c1, (0..4).map(VertexId).collect::<Vec<_>>());
    // S2's cut edges: 0-4 (f0|f3), 1-2 (f1|f5), 2-4 (f1|f2), 2-3 (f2|f6), 0-3 (f3|f7),
    // 0-5 (f4|f7), 1-5 (f4|f5): C2 = all six vertices.
    assert_eq!(cut_vertices(&t, &S2).unwrap().len(), 6);
    // d1 (distance to the equator): 0 on v0..v3, √(1+4) = √5 at the top apex, √2 at the
    // bottom apex. d2 = 0 everywhere. Pooled mean: (√5 + √2 + 0) / (4 + 6).
    // Average radius: face centroids are (±1/3, ±1/3, 2/3) on top, (±1/3, ±1/3, −1/3) below,
    // so g = (0, 0, z) with z = (4t·2/3 − 4b·1/3) / (4t + 4b) = (2t − b) / (3 (t + b)), and
    // R̄ = (t √(2/9 + (2/3 − z)²) + b √(2/9 + (1/3 + z)²)) / (t + b).
    let z = (2.0 * T - b) / (3.0 * (T + b));
    let r = (T * (2.0 / 9.0 + (2.0 / 3.0 - z).powi(2)).sqrt()
        + b * (2.0 / 9.0 + (1.0 / 3.0 + z).powi(2)).sqrt())
        / (T + b);
    close(average_radius(&m, &m.face_areas()), r);
    let expected = (5f64.sqrt() + 2f64.sqrt()) / 10.0 / r;
    close(
        cut_discrepancy(&m, &t, &S1, &S2).unwrap().unwrap(),
        expected,
    );
    close(
        cut_discrepancy(&m, &t, &S2, &S1).unwrap().unwrap(),
        expected,
    );
    // Undefined (not zero) when one side has no cut.
    assert_eq!(cut_discrepancy(&m, &t, &S1, &[5; 8]).unwrap(), None);
}

#[test]
fn evaluate_collects_every_metric() {
    let (m, t) = octahedron();
    let s = evaluate(&m, &t, &S1, &S2).unwrap();
    let areas = m.face_areas();
    let h = hamming_distance(&areas, &S1, &S2).unwrap();
    let c = consistency_errors(&areas, &S1, &S2).unwrap();
    assert_eq!(s.ri, 9.0 / 24.0);
    assert_eq!(
        (s.hd, s.rm, s.rf),
        (h.distance, h.missing_rate, h.false_alarm_rate)
    );
    assert_eq!(
        (s.gce, s.lce, s.gcef, s.lcef),
        (c.gce, c.lce, c.gcef, c.lcef)
    );
    assert_eq!(s.cd, cut_discrepancy(&m, &t, &S1, &S2).unwrap());
    // The prepared path gives the same bits.
    let em = EvalMesh::new(&m, &t).unwrap();
    let p = em
        .evaluate(&em.prepare(&S1).unwrap(), &em.prepare(&S2).unwrap())
        .unwrap();
    assert_eq!(p, s);
}

#[test]
fn normalisation_renumbers_and_splits() {
    let (_, t) = octahedron();
    // Labels 9, 3, 4 are renumbered 0, 1, 2 by first appearance. f0 and f2 (label 0) only
    // share the apex vertex, not an edge: f0 keeps 0, f2 gets the first new label 3. Likewise
    // f1 keeps 1 and f3 gets 4. The bottom faces are edge-connected and keep 2.
    let n = normalize_segmentation(&t, &[9, 3, 9, 3, 4, 4, 4, 4]).unwrap();
    assert_eq!(n, vec![0, 1, 3, 4, 2, 2, 2, 2]);
    // Already normalised input only gets renumbered.
    assert_eq!(normalize_segmentation(&t, &S2).unwrap(), S2.to_vec());
    assert_eq!(
        normalize_segmentation(&t, &[5, 5, 5, 5, 0, 0, 0, 0]).unwrap(),
        S1.to_vec()
    );
    // Alternating labels: label 0 = {f0, f4} ∪ {f2, f6} (the two pairs share only v4 or v5),
    // label 1 = {f1, f5} ∪ {f3, f7}: four segments of two faces after splitting, numbered by
    // their lowest face.
    let raw = [0, 1, 0, 1, 0, 1, 0, 1];
    let norm = normalize_segmentation(&t, &raw).unwrap();
    assert_eq!(norm, vec![0, 1, 2, 3, 0, 1, 2, 3]);
    // As partitions they differ: ΣP(r) = 2 P(4) = 12, ΣP(c) = 4 P(2) = 4, ΣP(n) = 4 → 8 / 24.
    assert_eq!(rand_index(&raw, &norm).unwrap(), 8.0 / 24.0);
}

#[test]
fn wrong_lengths_are_errors() {
    let (m, t) = octahedron();
    let e = evaluate(&m, &t, &[0; 7], &S1).unwrap_err();
    assert!(matches!(
        e,
        EvalError::LabelCount {
            what: "segmentation",
            expected: 8,
            found: 7
        }
    ));
    let e = evaluate(&m, &t, &S1, &[0; 9]).unwrap_err();
    assert!(e.to_string().contains("reference has 9 labels"), "{e}");
    assert!(normalize_segmentation(&t, &[0; 3]).is_err());
    assert!(rand_index(&[0; 3], &[0; 4]).is_err());
}
