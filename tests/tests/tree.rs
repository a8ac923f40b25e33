//! The part tree on every fixture and on meshes from the wild: its automatic level is the
//! segmentation's labels, every count it holds is cut exactly, and each count's segments lie
//! inside the segments of the count below it.

use std::collections::{BTreeMap, BTreeSet};

use meshseg::mesh::read_mesh;
use meshseg::{Cut, Params, Segmentation, segment};

/// Every mesh file of `fixtures/` and `fixtures/wild/`.
fn meshes() -> Vec<std::path::PathBuf> {
    let root = test_meshes::workspace_root().join("fixtures");
    let mut out = Vec::new();
    for dir in [root.clone(), root.join("wild")] {
        let mut found: Vec<_> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .filter(|p| {
                p.extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| ["off", "obj", "ply", "stl"].contains(&e))
            })
            .collect();
        found.sort();
        out.extend(found);
    }
    assert!(
        out.len() >= 25,
        "the fixtures are missing: {}",
        root.display()
    );
    out
}

fn count(labels: &[u32]) -> usize {
    labels.iter().collect::<BTreeSet<_>>().len()
}

/// The faces of `fine` that do not lie in the segment of `coarse` that holds most of their
/// segment (0 when every segment of `fine` lies inside one of `coarse`).
fn outside(coarse: &[u32], fine: &[u32]) -> usize {
    let mut votes: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for (&c, &f) in coarse.iter().zip(fine) {
        *votes.entry((f, c)).or_default() += 1;
    }
    let mut best: BTreeMap<u32, usize> = BTreeMap::new();
    for (&(f, _), &n) in &votes {
        let b = best.entry(f).or_default();
        *b = (*b).max(n);
    }
    fine.len() - best.values().sum::<usize>()
}

fn check(name: &str, seg: &Segmentation) {
    let tree = seg.tree();
    assert_eq!(
        tree.labels(Cut::Auto),
        seg.labels,
        "{name}: automatic level"
    );
    assert_eq!(tree.auto_parts(), seg.num_labels as usize, "{name}");
    assert!(tree.min_parts() <= tree.auto_parts() && tree.auto_parts() <= tree.max_parts());
    let mut previous: Option<Vec<u32>> = None;
    for n in tree.min_parts()..=tree.max_parts() {
        let labels = seg.labels_with_parts(n);
        assert_eq!(count(&labels), n, "{name}: {n} parts");
        assert_eq!(
            *labels.iter().max().unwrap() as usize,
            n - 1,
            "{name}: labels 0..{n}"
        );
        if let Some(p) = &previous {
            assert_eq!(
                outside(p, &labels),
                0,
                "{name}: {n} parts nest in {}",
                n - 1
            );
        }
        previous = Some(labels);
    }
    // Parents come before their children, and a node's region holds its children's.
    let nodes = tree.nodes();
    for (id, node) in nodes.iter().enumerate() {
        if let (Some(p), Some(level)) = (node.parent, node.level) {
            let parent_level = nodes[p].level.expect("a parent has a level");
            assert!(
                parent_level < level,
                "{name}: node {id} before its parent {p}"
            );
            assert!(nodes[p].faces > node.faces, "{name}: node {id} in {p}");
        }
        if node.auto_label.is_some() {
            assert!(
                node.score >= meshseg::PartTree::THRESHOLD,
                "{name}: node {id}"
            );
        } else {
            assert!(node.score < meshseg::PartTree::THRESHOLD && node.reason.is_some());
        }
    }
}

#[test]
fn every_fixture_cuts_exact_nested_counts_from_its_tree() {
    for path in meshes() {
        let name = path.display().to_string();
        let mesh = read_mesh(&path).unwrap();
        // Both presets, on the wild fixtures too (`wild/capsule.obj`'s welded poles, faces
        // that repeat a vertex, once tripped the fast-marching heap's check that a key only
        // decreases in the paper preset's feature stage).
        for params in [Params::DEFAULT, Params::PAPER] {
            let seg = segment(&mesh, &params).unwrap_or_else(|e| panic!("{name}: {e}"));
            check(&name, &seg);
        }
    }
}

#[test]
fn the_tree_does_not_depend_on_the_thread_count() {
    let mesh = read_mesh(test_meshes::fixture("starfish.off")).unwrap();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| segment(&mesh, &Params::DEFAULT).unwrap())
    };
    assert_eq!(run(1).tree, run(2).tree);
}

/// `fixtures/arm.off`: three fingers (ground-truth labels 3, 4, 5) on a hand (2) on a wrist at
/// the end of a thick arm (1) on a body (0). Its tree nests them so, and its labellings of 2
/// to 6 parts are the ground truth with the finer parts merged into the coarser.
#[test]
fn fingers_nest_in_a_hand_in_an_arm_on_a_body() {
    let mesh = read_mesh(test_meshes::fixture("arm.off")).unwrap();
    let truth =
        meshseg::mesh::read_seg(test_meshes::fixture("arm.seg"), Some(mesh.num_faces())).unwrap();
    let seg = segment(&mesh, &Params::DEFAULT).unwrap();
    check("arm", &seg);
    let tree = seg.tree();
    // Each automatic segment's ground-truth part.
    let part_of = |label: u32| {
        let mut votes = [0usize; 6];
        for (f, &l) in seg.labels.iter().enumerate() {
            if l == label {
                votes[truth[f] as usize] += 1;
            }
        }
        (0..6).max_by_key(|&p| votes[p]).unwrap() as u32
    };
    let node_of_part: BTreeMap<u32, usize> = (0..seg.num_labels)
        .map(|l| (part_of(l), l as usize))
        .collect();
    assert_eq!(
        node_of_part.len(),
        6,
        "one segment per part: {node_of_part:?}"
    );
    let parent_part = |p: u32| {
        tree.nodes()[node_of_part[&p]]
            .parent
            .map(|n| part_of(tree.nodes()[n].auto_label.unwrap()))
    };
    assert_eq!(parent_part(0), None);
    assert_eq!(parent_part(1), Some(0));
    assert_eq!(parent_part(2), Some(1));
    for finger in 3..6 {
        assert_eq!(parent_part(finger), Some(2));
    }
    // The ground truth with every part finer than `keep` merged into its parent.
    let merged = |keep: &[u32]| -> Vec<u32> {
        truth
            .iter()
            .map(|&t| {
                let mut p = t;
                while !keep.contains(&p) {
                    p = match p {
                        3..=5 => 2,
                        2 => 1,
                        _ => 0,
                    };
                }
                p
            })
            .collect()
    };
    let ri = |n: usize, keep: &[u32]| {
        meshseg_benchmark_eval::rand_index(&seg.labels_with_parts(n), &merged(keep)).unwrap()
    };
    assert!(ri(1, &[0]) < 1e-12);
    assert!(ri(2, &[0, 1]) < 0.03, "{}", ri(2, &[0, 1]));
    assert!(ri(3, &[0, 1, 2]) < 0.03, "{}", ri(3, &[0, 1, 2]));
    assert!(
        ri(6, &[0, 1, 2, 3, 4, 5]) < 0.03,
        "{}",
        ri(6, &[0, 1, 2, 3, 4, 5])
    );
    // On the way from 3 to 6 parts, one finger at a time.
    for n in 4..6 {
        let labels = seg.labels_with_parts(n);
        let fingers = (3..6)
            .filter(|&p| {
                let node = node_of_part[&p];
                let l = labels[seg.labels.iter().position(|&x| x as usize == node).unwrap()];
                // The finger is a segment of its own: no face outside it has its label.
                (0..labels.len()).all(|f| (labels[f] == l) == (seg.labels[f] as usize == node))
            })
            .count();
        assert_eq!(fingers, n - 3, "{n} parts");
    }
}

#[test]
fn neck_candidates_add_nodes_above_the_automatic_level_only() {
    // The chair's legs narrow below the seat without a boundary rule cutting there: with
    // neck candidates its tree offers them above the automatic level, and the automatic
    // labels stay as they are.
    let mesh = read_mesh(test_meshes::fixture("chair.off")).unwrap();
    let plain = segment(&mesh, &Params::DEFAULT).unwrap();
    let mut params = Params::DEFAULT;
    params.necks = meshseg::plane_march::NeckCandidates::THREE;
    let with = segment(&mesh, &params).unwrap();
    assert_eq!(with.labels, plain.labels);
    let necks: Vec<_> = with
        .tree()
        .nodes()
        .iter()
        .filter(|n| n.kind == meshseg::NodeKind::Neck)
        .collect();
    assert!(
        necks.iter().any(|n| n.level.is_some()),
        "no neck with a level"
    );
    assert!(necks.iter().all(|n| n.score < meshseg::PartTree::THRESHOLD));
    assert!(with.tree().max_parts() > plain.tree().max_parts());
    assert!(
        plain
            .tree()
            .nodes()
            .iter()
            .all(|n| n.kind != meshseg::NodeKind::Neck)
    );
    check("chair with necks", &with);
}
