//! The part tree's tests.

use meshseg_mesh_core::Topology;

use super::build::salience;
use super::*;

/// Whether every segment of `fine` lies inside one segment of `coarse`.
fn nests(coarse: &[u32], fine: &[u32]) -> bool {
    let mut into = std::collections::BTreeMap::new();
    coarse
        .iter()
        .zip(fine)
        .all(|(&c, &f)| *into.entry(f).or_insert(c) == c)
}

fn count(labels: &[u32]) -> usize {
    labels
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len()
}

fn kind(o: Origin) -> NodeKind {
    match o {
        Origin::Body { .. } => NodeKind::Body,
        _ => NodeKind::Feature,
    }
}

/// 20 faces of one component: body 0..8, an arm 8..14 holding a hand 14..18 holding a
/// finger 18..20; laid as the rules would (the finger inside the hand inside the arm).
fn arm() -> (Vec<u32>, Laid) {
    let labels: Vec<u32> = (0..20)
        .map(|f| match f {
            0..8 => 0,
            8..14 => 1,
            14..18 => 2,
            _ => 3,
        })
        .collect();
    let p = |index| Some(Origin::Proposal { index, outer: None });
    let laid = Laid {
        labels: labels.clone(),
        origins: vec![Some(Origin::Body { component: 0 }), p(0), p(1), p(2)],
        parents: vec![None, Some(0), Some(1), Some(2)],
    };
    (labels, laid)
}

#[test]
fn a_finger_in_a_hand_in_an_arm_nests_and_counts_exactly() {
    let (labels, laid) = arm();
    let area = vec![1.0; 20];
    let comp = vec![0; 20];
    let tree = PartTree::build(&labels, 4, &area, &comp, &laid, kind, &[], 0.15, None, None);
    let parents: Vec<Option<usize>> = tree.nodes().iter().map(|n| n.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(1), Some(2)]);
    assert_eq!(tree.nodes()[1].faces, 12);
    assert_eq!(tree.nodes()[1].children, [2]);
    assert_eq!(
        (tree.min_parts(), tree.auto_parts(), tree.max_parts()),
        (1, 4, 4)
    );
    assert_eq!(tree.labels(Cut::Auto), labels);
    let levels: Vec<Vec<u32>> = (1..=4).map(|n| tree.labels(Cut::Parts(n))).collect();
    for (n, l) in levels.iter().enumerate() {
        assert_eq!(count(l), n + 1);
    }
    for w in levels.windows(2) {
        assert!(nests(&w[0], &w[1]));
    }
    // Two segments: the body, and the arm with its hand and finger.
    assert!(levels[1][8..].iter().all(|&l| l == 1) && levels[1][..8].iter().all(|&l| l == 0));
    // Counts outside the tree's range are clamped.
    assert_eq!(tree.labels(Cut::Parts(0)), levels[0]);
    assert_eq!(tree.labels(Cut::Parts(9)), labels);
    assert_eq!(tree.node_faces(1).len(), 12);
}

#[test]
fn dropped_candidates_add_segments_below_the_automatic_level() {
    let (labels, laid) = arm();
    let area = vec![1.0; 20];
    let comp = vec![0; 20];
    let big: Vec<FaceId> = (0..4).map(FaceId).collect();
    let all_of_finger: Vec<FaceId> = (18..20).map(FaceId).collect();
    let half_hand: Vec<FaceId> = (14..16).map(FaceId).collect();
    let d = |faces, reason| DroppedPart {
        kind: NodeKind::Outer,
        origin: Origin::Extra(0),
        faces,
        reason,
    };
    let dropped = [
        d(&big, Reason::TooLarge),
        d(&all_of_finger, Reason::Merged),
        d(&half_hand, Reason::FlatSection),
    ];
    let tree = PartTree::build(
        &labels, 4, &area, &comp, &laid, kind, &dropped, 0.15, None, None,
    );
    assert_eq!(tree.nodes().len(), 7);
    // The candidates keep their order as node ids 4, 5, 6.
    assert_eq!(tree.nodes()[4].reason, Some(Reason::TooLarge));
    assert_eq!(tree.nodes()[4].parent, Some(0));
    assert!(tree.nodes()[4].score < PartTree::THRESHOLD);
    // The finger's copy would take the whole finger: it adds no segment.
    assert_eq!(tree.nodes()[5].level, None);
    assert_eq!(tree.nodes()[6].parent, Some(2));
    assert_eq!(tree.max_parts(), 6);
    assert_eq!(tree.auto_parts(), 4);
    assert_eq!(tree.labels(Cut::Auto), labels);
    let l5 = tree.labels(Cut::Parts(5));
    let l6 = tree.labels(Cut::Parts(6));
    assert_eq!((count(&l5), count(&l6)), (5, 6));
    assert!(nests(&labels, &l5) && nests(&l5, &l6));
    // The largest first: the body's quarter, then half the hand.
    assert!(l5[..4].iter().all(|&l| l == 4));
    assert!(l6[14..16].iter().all(|&l| l == 5));
}

#[test]
fn two_components_are_two_roots_and_a_part_may_hold_a_whole_component() {
    // Component 0: faces 0..6 (body 0..4, part 4..6); component 1: faces 6..10, all in one
    // part (label 2, no body there); the rules laid it without a parent.
    let labels = vec![0, 0, 0, 0, 1, 1, 2, 2, 2, 2];
    let comp = vec![0, 0, 0, 0, 0, 0, 1, 1, 1, 1];
    let p = |index| Some(Origin::Proposal { index, outer: None });
    let laid = Laid {
        labels: labels.clone(),
        origins: vec![Some(Origin::Body { component: 0 }), p(0), p(1)],
        parents: vec![None, Some(0), None],
    };
    let tree = PartTree::build(
        &labels,
        3,
        &[1.0; 10],
        &comp,
        &laid,
        kind,
        &[],
        0.15,
        None,
        None,
    );
    assert_eq!(tree.min_parts(), 2);
    assert_eq!(tree.nodes()[2].parent, None);
    assert_eq!(tree.labels(Cut::Parts(1)), [0, 0, 0, 0, 0, 0, 1, 1, 1, 1]);
    assert_eq!(tree.labels(Cut::Parts(3)), labels);
}

#[test]
fn refined_labels_find_their_laid_label_by_majority() {
    // The refinement moved the boundary by one face and fragments renumbered nothing.
    let (laid_labels, laid) = arm();
    let mut labels = laid_labels.clone();
    labels[8] = 0;
    labels[17] = 3;
    let tree = PartTree::build(
        &labels,
        4,
        &[1.0; 20],
        &[0; 20],
        &laid,
        kind,
        &[],
        0.15,
        None,
        None,
    );
    assert_eq!(tree.nodes()[3].parent, Some(2));
    assert_eq!(tree.labels(Cut::Auto), labels);
    assert_eq!(tree.nodes()[1].faces, 11);
}

/// A strip of `n` unit squares along x (two triangles each, faces `2i` and `2i + 1`).
fn strip(n: usize) -> meshseg_mesh_core::TriMesh {
    let mut pos = Vec::new();
    for i in 0..=n {
        pos.push(meshseg_mesh_core::DVec3::new(i as f64, 0.0, 0.0));
        pos.push(meshseg_mesh_core::DVec3::new(i as f64, 1.0, 0.0));
    }
    let mut faces = Vec::new();
    for i in 0..n as u32 {
        let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
        faces.push([a, b, c]);
        faces.push([a, c, d]);
    }
    meshseg_mesh_core::TriMesh::new(pos, faces).expect("a valid strip")
}

#[test]
fn a_part_that_sticks_out_comes_before_one_of_the_same_area_cut_on_two_sides() {
    // Eight squares: the end part (squares 0-1, one cut of length 1) and a middle part
    // (squares 4-5, two cuts) have the same area; the end part protrudes (q = 8 pi
    // against 2 pi), so it is the first part added to the body.
    let mesh = strip(8);
    let topo = Topology::new(&mesh).expect("manifold");
    let labels: Vec<u32> = (0..16)
        .map(|f| match f / 2 {
            0 | 1 => 2,
            4 | 5 => 1,
            _ => 0,
        })
        .collect();
    let p = |index| Some(Origin::Proposal { index, outer: None });
    let laid = Laid {
        labels: labels.clone(),
        origins: vec![Some(Origin::Body { component: 0 }), p(0), p(1)],
        parents: vec![None, Some(0), Some(0)],
    };
    let len = topo.edge_lengths(&mesh);
    let build = |geometry: Option<(&Topology, &[f64])>| {
        PartTree::build(
            &labels,
            3,
            &mesh.face_areas(),
            topo.face_components(),
            &laid,
            kind,
            &[],
            0.15,
            geometry.map(|g| g.0),
            geometry.map(|g| g.1),
        )
    };
    let tree = build(Some((&topo, &len)));
    let (end, middle) = (&tree.nodes()[2], &tree.nodes()[1]);
    assert!(
        end.score > middle.score,
        "{} <= {}",
        end.score,
        middle.score
    );
    assert_eq!(end.level, Some(2));
    assert_eq!(middle.level, Some(3));
    let two = tree.labels(Cut::Parts(2));
    assert_eq!(count(&two), 2);
    assert!((0..4).all(|f| two[f] != two[8]) && (4..16).all(|f| two[f] == two[8]));
    // Without the geometry every salience is 0 and the lower id comes first.
    let flat = build(None);
    assert_eq!(flat.nodes()[1].level, Some(2));
}

#[test]
fn a_salience_cut_takes_every_node_above_it_whose_parent_is_in() {
    // Twelve squares: the body; an end part F (squares 0-3) and a middle part M (squares
    // 8-9), both automatic; a merged candidate D (squares 1-5) whose host is F. D is more
    // salient than F (more area, cut as sharply), F than M.
    let mesh = strip(12);
    let topo = Topology::new(&mesh).expect("manifold");
    let labels: Vec<u32> = (0..24)
        .map(|f| match f / 2 {
            0..=3 => 1,
            8 | 9 => 2,
            _ => 0,
        })
        .collect();
    let p = |index| Some(Origin::Proposal { index, outer: None });
    let laid = Laid {
        labels: labels.clone(),
        origins: vec![Some(Origin::Body { component: 0 }), p(0), p(1)],
        parents: vec![None, Some(0), Some(0)],
    };
    let len = topo.edge_lengths(&mesh);
    let d_faces: Vec<FaceId> = (2..12).map(FaceId).collect();
    let dropped = [DroppedPart {
        kind: NodeKind::Outer,
        origin: Origin::Extra(0),
        faces: &d_faces,
        reason: Reason::Merged,
    }];
    let tree = PartTree::build(
        &labels,
        3,
        &mesh.face_areas(),
        topo.face_components(),
        &laid,
        kind,
        &dropped,
        0.15,
        Some(&topo),
        Some(&len),
    );
    let n = tree.nodes();
    let (f, m, d) = (n[1].salience, n[2].salience, n[3].salience);
    assert_eq!(n[3].parent, Some(1));
    assert!(n[3].level.is_some());
    assert!(d > f && f > m && m > 0.0, "{d} {f} {m}");
    assert_eq!(n[1].score, PartTree::THRESHOLD + f);
    assert_eq!(n[3].score, d);
    let at = |t: f64| tree.labels(Cut::Salience(t));
    // Above every salience: the body alone; at 0 every node with a level.
    assert_eq!(at(1.0), vec![0; 24]);
    assert_eq!(at(f64::NAN), vec![0; 24]);
    assert_eq!(at(0.0), tree.labels(Cut::Parts(tree.max_parts())));
    assert_eq!(count(&at(0.0)), 4);
    // Between F and D: D is salient enough, but its parent F is out, so it is too.
    assert_eq!(at((f + d) / 2.0), vec![0; 24]);
    assert_eq!(tree.salience_parts((f + d) / 2.0), 1);
    // Between M and F: F and D, not M; no part count cuts this labelling.
    let fd = at((m + f) / 2.0);
    assert_eq!(count(&fd), 3);
    assert!((0..2).all(|x| fd[x] == 1) && (2..8).all(|x| fd[x] == 2));
    assert!((8..24).all(|x| fd[x] == 0));
    assert!((1..=4).all(|k| tree.labels(Cut::Parts(k)) != fd));
    // As the threshold falls, each labelling refines the last, one count at a time.
    let mut ts: Vec<f64> = n.iter().map(|x| x.salience).collect();
    ts.push(1.0);
    ts.sort_by(|a, b| b.total_cmp(a));
    for w in ts.windows(2) {
        let (hi, lo) = (at(w[0]), at(w[1]));
        assert!(nests(&hi, &lo));
        assert_eq!(count(&lo), tree.salience_parts(w[1]));
    }
}

#[test]
fn salience_weights_the_area_share_by_protrusion() {
    // q = 4 pi A / P^2: a long finger (A = 2 pi r L, P = 2 pi r, q = 2 L / r) against a
    // disc cut off a plane (q = 1).
    let finger = salience(
        0.1,
        2.0 * std::f64::consts::PI * 10.0,
        2.0 * std::f64::consts::PI,
    );
    assert!((finger - 0.1 * 20.0 / 21.0).abs() < 1e-12);
    let disc = salience(0.1, std::f64::consts::PI, 2.0 * std::f64::consts::PI);
    assert!((disc - 0.05).abs() < 1e-12);
    assert_eq!(salience(0.3, 1.0, 0.0), 0.0);
    assert!(salience(1.0, 1e9, 1e-9) < 1.0);
}
