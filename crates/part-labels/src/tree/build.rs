//! Building a [`PartTree`] from a finished labelling, the labels as laid and the dropped
//! candidates, in the phases of the module docs (one function each).

use std::collections::BinaryHeap;

use meshseg_mesh_core::{FaceId, Topology};

use super::{DroppedPart, Laid, NodeKind, Origin, PartNode, PartTree, Ready};

impl PartTree {
    /// Builds the tree of the automatic labelling `labels` (`0..num_labels`, one per face)
    /// from what the rules laid (`laid`, on the same faces) and the candidates they dropped.
    /// `face_area` and `component` (one per face) are the mesh's face areas and connected
    /// components; `kind_of` names the kind of a laid part from its origin. A dropped candidate
    /// becomes a segment of its own only where it keeps at least `min_share` of its faces and
    /// leaves its host at least `min_share` of its own (the facade passes
    /// [`crate::LabelOptions::min_own_fraction`]), and only its largest piece connected across
    /// the edges of `topo` (when given; the mesh's topology) counts. `edge_length` (one per
    /// edge of `topo`) measures the cuts of the salience (module docs); without `topo` and it,
    /// every cut has length 0 and every salience is 0 (ties go to the lower node id).
    #[allow(clippy::too_many_arguments)] // Each is one input of the construction (module docs).
    pub fn build(
        labels: &[u32],
        num_labels: u32,
        face_area: &[f64],
        component: &[u32],
        laid: &Laid,
        kind_of: impl Fn(Origin) -> NodeKind,
        dropped: &[DroppedPart<'_>],
        min_share: f64,
        topo: Option<&Topology>,
        edge_length: Option<&[f64]>,
    ) -> PartTree {
        let nl = num_labels as usize;
        let total: f64 = face_area.iter().sum();
        let share = |a: f64| {
            if total > 0.0 {
                (a / total).min(1.0)
            } else {
                0.0
            }
        };
        let segs = segments(labels, nl, face_area, component, laid);
        let mut nodes = segment_nodes(&segs, laid, kind_of);
        let top = link_parents(&mut nodes, &segs, laid);
        let roots = pick_roots(&mut nodes, &segs, &top);
        let (region, region_faces) = regions(&mut nodes, &segs);
        let perimeter = region_perimeters(&nodes, labels, topo, edge_length);
        for l in 0..nl {
            nodes[l].area = share(region[l]);
            nodes[l].faces = region_faces[l];
            nodes[l].salience = salience(nodes[l].area, region[l], perimeter[l]);
            nodes[l].score = Self::THRESHOLD + nodes[l].salience;
        }
        let (mut order, count) = segment_levels(&mut nodes, &roots);
        let taken = add_dropped(
            &mut nodes,
            &mut order,
            count,
            &segs.faces,
            labels,
            face_area,
            dropped,
            min_share,
            topo,
            edge_length,
            share,
        );
        for n in nodes.iter_mut() {
            n.children.sort_unstable();
        }
        PartTree {
            nodes,
            auto_labels: labels.to_vec(),
            taken,
            order,
            roots: roots.len(),
        }
    }
}

/// Each segment's area, face count, laid label (the one most of its faces had; ties: the
/// lower label) and component, and the segment standing for each laid label.
struct Segments {
    area: Vec<f64>,
    faces: Vec<usize>,
    laid_of: Vec<Option<u32>>,
    comp_of: Vec<u32>,
    rep: Vec<Option<usize>>,
}

fn segments(
    labels: &[u32],
    nl: usize,
    face_area: &[f64],
    component: &[u32],
    laid: &Laid,
) -> Segments {
    let nf = labels.len();
    let nlaid = laid.origins.len();
    let mut seg_area = vec![0.0; nl];
    let mut seg_faces = vec![0usize; nl];
    let mut votes: Vec<std::collections::BTreeMap<u32, usize>> = vec![Default::default(); nl];
    let mut comp_votes: Vec<std::collections::BTreeMap<u32, f64>> = vec![Default::default(); nl];
    for f in 0..nf {
        let l = labels[f] as usize;
        seg_area[l] += face_area[f];
        seg_faces[l] += 1;
        if let Some(&p) = laid.labels.get(f) {
            *votes[l].entry(p).or_default() += 1;
        }
        *comp_votes[l].entry(component[f]).or_default() += face_area[f];
    }
    let laid_of: Vec<Option<u32>> = votes
        .iter()
        .map(|v| {
            v.iter()
                .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
                .map(|(&p, _)| p)
        })
        .collect();
    let comp_of: Vec<u32> = comp_votes
        .iter()
        .map(|v| {
            v.iter()
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
                .map_or(0, |(&c, _)| c)
        })
        .collect();
    // The segment standing for each laid label: the one with most of the label's faces.
    let mut rep: Vec<Option<usize>> = vec![None; nlaid];
    for (l, p) in laid_of.iter().enumerate() {
        let Some(p) = *p else { continue };
        let p = p as usize;
        if p >= nlaid {
            continue;
        }
        let count = |s: usize| votes[s].get(&(p as u32)).copied().unwrap_or(0);
        match rep[p] {
            Some(s) if count(s) >= count(l) => {}
            _ => rep[p] = Some(l),
        }
    }
    Segments {
        area: seg_area,
        faces: seg_faces,
        laid_of,
        comp_of,
        rep,
    }
}

/// One node per segment, its kind and origin from its laid label.
fn segment_nodes(
    segs: &Segments,
    laid: &Laid,
    kind_of: impl Fn(Origin) -> NodeKind,
) -> Vec<PartNode> {
    let Segments {
        faces: seg_faces,
        laid_of,
        ..
    } = segs;
    let nl = seg_faces.len();
    let origin_of = |l: usize| {
        laid_of[l]
            .and_then(|p| laid.origins.get(p as usize).copied())
            .flatten()
    };
    (0..nl)
        .map(|l| {
            let origin = origin_of(l);
            PartNode {
                parent: None,
                children: Vec::new(),
                kind: origin.map_or(NodeKind::Body, &kind_of),
                origin,
                score: 0.0,
                salience: 0.0,
                faces: seg_faces[l],
                area: 0.0,
                level: None,
                reason: None,
                auto_label: Some(l as u32),
            }
        })
        .collect()
}

/// Links each segment to the segment of its nearest laid ancestor that has one; returns the
/// segments left without a parent.
fn link_parents(nodes: &mut [PartNode], segs: &Segments, laid: &Laid) -> Vec<usize> {
    let Segments {
        faces: seg_faces,
        laid_of,
        rep,
        ..
    } = segs;
    let (nl, nlaid) = (seg_faces.len(), laid.origins.len());
    // Parents: the segment of the nearest laid ancestor that has one.
    let mut top: Vec<usize> = Vec::new();
    for l in 0..nl {
        if seg_faces[l] == 0 {
            continue;
        }
        let mut parent = None;
        if let Some(p) = laid_of[l].map(|p| p as usize).filter(|&p| p < nlaid) {
            if rep[p] != Some(l) {
                parent = rep[p];
            } else {
                let mut q = laid.parents[p];
                let mut steps = 0;
                while let Some(a) = q.map(|a| a as usize).filter(|&a| a < nlaid) {
                    if let Some(s) = rep[a].filter(|&s| s != l) {
                        parent = Some(s);
                        break;
                    }
                    q = laid.parents[a];
                    steps += 1;
                    if steps > nlaid {
                        break;
                    }
                }
            }
        }
        match parent {
            Some(p) if seg_faces[p] > 0 => nodes[l].parent = Some(p),
            _ => top.push(l),
        }
    }
    top
}

/// One root per component among the segments `top`: its body, else label 0, else the largest
/// segment; the others of its component become its children.
fn pick_roots(nodes: &mut [PartNode], segs: &Segments, top: &[usize]) -> Vec<usize> {
    let Segments {
        area: seg_area,
        comp_of,
        ..
    } = segs;
    let nl = seg_area.len();
    // One root per component: its body, else label 0, else the largest segment.
    let mut by_comp: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for &l in top {
        by_comp.entry(comp_of[l]).or_default().push(l);
    }
    let mut roots = Vec::new();
    for ls in by_comp.values() {
        let pick = |pred: &dyn Fn(usize) -> bool| {
            ls.iter()
                .copied()
                .filter(|&l| pred(l))
                .max_by(|&a, &b| seg_area[a].total_cmp(&seg_area[b]).then(b.cmp(&a)))
        };
        let root = pick(&|l| nodes[l].kind == NodeKind::Body)
            .or_else(|| ls.iter().copied().find(|&l| l == 0))
            .or_else(|| pick(&|_| true))
            .expect("a component with segments");
        roots.push(root);
        for &l in ls {
            if l != root {
                nodes[l].parent = Some(root);
            }
        }
    }
    // Break any cycle (a guard: the laid parents form a forest).
    for l in 0..nl {
        let mut seen = 0;
        let mut a = nodes[l].parent;
        while let Some(p) = a {
            if p == l || seen > nl {
                nodes[l].parent = None;
                roots.push(l);
                break;
            }
            a = nodes[p].parent;
            seen += 1;
        }
    }
    roots.sort_unstable();
    roots.dedup();
    roots
}

/// Each segment's region (its faces and its descendants'): area and face count, children
/// linked.
fn regions(nodes: &mut [PartNode], segs: &Segments) -> (Vec<f64>, Vec<usize>) {
    let Segments {
        area: seg_area,
        faces: seg_faces,
        ..
    } = segs;
    let nl = seg_area.len();
    // Regions and scores, children before parents.
    let mut region = seg_area.clone();
    let mut region_faces = seg_faces.clone();
    let depth = |mut l: usize, nodes: &[PartNode]| {
        let mut d = 0;
        while let Some(p) = nodes[l].parent {
            l = p;
            d += 1;
        }
        d
    };
    let mut by_depth: Vec<(usize, usize)> = (0..nl)
        .filter(|&l| seg_faces[l] > 0)
        .map(|l| (depth(l, nodes), l))
        .collect();
    by_depth.sort_unstable_by(|a, b| b.cmp(a));
    for &(_, l) in &by_depth {
        if let Some(p) = nodes[l].parent {
            region[p] += region[l];
            region_faces[p] += region_faces[l];
            nodes[p].children.push(l);
        }
    }
    for n in nodes.iter_mut() {
        n.children.sort_unstable();
    }
    (region, region_faces)
}

/// The perimeter of every segment's region: the edges between it and the rest.
fn region_perimeters(
    nodes: &[PartNode],
    labels: &[u32],
    topo: Option<&Topology>,
    edge_length: Option<&[f64]>,
) -> Vec<f64> {
    let (nf, nl) = (labels.len(), nodes.len());
    let mut perimeter = vec![0.0f64; nl];
    if let (Some(topo), Some(len)) = (topo, edge_length) {
        let chain = |mut l: usize| {
            let mut c = vec![l];
            while let Some(p) = nodes[l].parent {
                l = p;
                c.push(l);
                if c.len() > nl {
                    break;
                }
            }
            c
        };
        for (e, fs) in topo.edge_faces_raw().iter().enumerate() {
            let (f, g) = (fs[0] as usize, fs[1] as usize);
            if f >= nf || g >= nf {
                continue;
            }
            let (a, b) = (labels[f] as usize, labels[g] as usize);
            if a == b {
                continue;
            }
            let (ca, cb) = (chain(a), chain(b));
            let l = len.get(e).copied().unwrap_or(0.0);
            for &x in ca.iter().filter(|x| !cb.contains(x)) {
                perimeter[x] += l;
            }
            for &x in cb.iter().filter(|x| !ca.contains(x)) {
                perimeter[x] += l;
            }
        }
    }
    perimeter
}

/// The segments' levels: the roots, then the strongest ready node. Returns the level order
/// and the segment count reached.
fn segment_levels(nodes: &mut [PartNode], roots: &[usize]) -> (Vec<usize>, usize) {
    // Levels of the segments: roots, then the strongest ready node.
    let mut order: Vec<usize> = Vec::new();
    for &r in roots {
        order.push(r);
    }
    let mut count = roots.len();
    for &r in roots {
        nodes[r].level = Some(count);
    }
    let mut heap = BinaryHeap::new();
    for &r in roots {
        for &c in &nodes[r].children {
            heap.push(Ready(nodes[c].score, c));
        }
    }
    while let Some(Ready(_, n)) = heap.pop() {
        count += 1;
        nodes[n].level = Some(count);
        order.push(n);
        for &c in &nodes[n].children {
            heap.push(Ready(nodes[c].score, c));
        }
    }
    (order, count)
}

/// Adds the dropped candidates, most salient first: each takes from the node holding most of
/// it. Their ids follow the candidates' order (`nl + i`). Returns the faces each takes.
#[allow(clippy::too_many_arguments)] // The build's inputs and its state so far.
fn add_dropped(
    nodes: &mut Vec<PartNode>,
    order: &mut Vec<usize>,
    mut count: usize,
    seg_faces: &[usize],
    labels: &[u32],
    face_area: &[f64],
    dropped: &[DroppedPart<'_>],
    min_share: f64,
    topo: Option<&Topology>,
    edge_length: Option<&[f64]>,
    share: impl Fn(f64) -> f64,
) -> Vec<Vec<FaceId>> {
    let (nf, nl) = (labels.len(), seg_faces.len());
    let mut taken: Vec<Vec<FaceId>> = vec![Vec::new(); nl + dropped.len()];
    let mut holder: Vec<usize> = labels.iter().map(|&l| l as usize).collect();
    let mut held: Vec<usize> = seg_faces.to_vec();
    held.resize(nl + dropped.len(), 0);
    // What candidate `d` takes given who holds each face: its host (the node holding
    // most of its area) and, of its faces the host holds, the largest connected piece.
    // Where the candidate's own cut and the refined boundaries of the segments it overlaps
    // differ, it holds slivers along them: only that piece is a part.
    let take = |d: &DroppedPart<'_>, holder: &[usize]| -> Option<(usize, Vec<FaceId>)> {
        let mut cover: std::collections::BTreeMap<usize, f64> = Default::default();
        for f in d.faces.iter().filter(|f| f.to_usize() < nf) {
            *cover.entry(holder[f.to_usize()]).or_default() += face_area[f.to_usize()];
        }
        let h = cover
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(&h, _)| h)?;
        let mut seen = std::collections::BTreeSet::new();
        let mut mine: Vec<FaceId> = d
            .faces
            .iter()
            .copied()
            .filter(|f| f.to_usize() < nf && holder[f.to_usize()] == h)
            .filter(|f| seen.insert(f.0))
            .collect();
        mine.sort_unstable();
        if let Some(topo) = topo {
            mine = largest_piece(topo, face_area, &mine);
        }
        Some((h, mine))
    };
    // Each candidate's salience: of all its faces, as the rule that found it cut it (it
    // orders the candidates better than the salience of the faces each would take from
    // the automatic labelling: docs/tuning-log.md).
    let mut cands: Vec<(f64, usize)> = dropped
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let a: f64 = d
                .faces
                .iter()
                .filter(|f| f.to_usize() < nf)
                .map(|f| face_area[f.to_usize()])
                .sum();
            let p = match (topo, edge_length) {
                (Some(topo), Some(len)) => perimeter_of(topo, len, d.faces, nf),
                _ => 0.0,
            };
            (salience(share(a), a, p), i)
        })
        .collect();
    cands.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    nodes.extend(dropped.iter().map(|d| PartNode {
        parent: None,
        children: Vec::new(),
        kind: d.kind,
        origin: Some(d.origin),
        score: 0.0,
        salience: 0.0,
        faces: 0,
        area: 0.0,
        level: None,
        reason: Some(d.reason),
        auto_label: None,
    }));
    for &(score, i) in &cands {
        let d = &dropped[i];
        let id = nl + i;
        let taken_now = take(d, &holder);
        nodes[id].parent = taken_now.as_ref().map(|t| t.0);
        nodes[id].score = score;
        nodes[id].salience = score;
        let Some((h, mine)) = taken_now else { continue };
        // A new segment, not a sliver of its host nor a crumb of itself: each side keeps at
        // least `min_share` of what it had (the label rules' own bound on a part's own
        // share, [`crate::LabelOptions::min_own_fraction`]).
        let keeps = |part: usize, of: usize| part as f64 >= min_share * of as f64;
        let fits = !mine.is_empty()
            && mine.len() < held[h]
            && keeps(held[h] - mine.len(), held[h])
            && keeps(mine.len(), d.faces.len());
        if !fits {
            continue;
        }
        for f in &mine {
            holder[f.to_usize()] = id;
        }
        held[h] -= mine.len();
        held[id] = mine.len();
        count += 1;
        nodes[id].level = Some(count);
        nodes[id].faces = mine.len();
        nodes[id].area = share(mine.iter().map(|f| face_area[f.to_usize()]).sum());
        order.push(id);
        nodes[h].children.push(id);
        taken[id] = mine;
    }
    taken
}

/// A node's salience (module docs): its region's area share `share`, weighted by how much
/// the region protrudes from its cut, `q / (1 + q)` with `q = 4 pi area / perimeter^2` (the
/// region's area over the area of the disc its cut would bound); 0 without a cut. Below 1.
pub(super) fn salience(share: f64, area: f64, perimeter: f64) -> f64 {
    let q = if perimeter > 0.0 && area > 0.0 {
        4.0 * std::f64::consts::PI * area / (perimeter * perimeter)
    } else {
        0.0
    };
    (share * q / (1.0 + q)).clamp(0.0, 1.0 - 1e-9)
}

/// The length of the edges between `faces` (face ids below `nf`; any order, repeats allowed)
/// and the other faces; edges of the mesh's boundary do not count.
fn perimeter_of(topo: &Topology, edge_length: &[f64], faces: &[FaceId], nf: usize) -> f64 {
    let mut inside: Vec<FaceId> = faces
        .iter()
        .copied()
        .filter(|f| f.to_usize() < nf)
        .collect();
    inside.sort_unstable();
    inside.dedup();
    let mut p = 0.0;
    for &f in &inside {
        for e in topo.face_edges(f) {
            let [x, y] = topo.edge_faces(e);
            let other = if x == f { y } else { x };
            if other.to_usize() < nf && inside.binary_search(&other).is_err() {
                p += edge_length.get(e.to_usize()).copied().unwrap_or(0.0);
            }
        }
    }
    p
}

/// The largest edge-connected piece of `faces` (sorted face ids) by area; ties: the piece with
/// the lowest face. In face order.
fn largest_piece(topo: &Topology, face_area: &[f64], faces: &[FaceId]) -> Vec<FaceId> {
    let inside = |f: FaceId| faces.binary_search(&f).is_ok();
    let mut seen = std::collections::BTreeSet::new();
    let mut best: (f64, Vec<FaceId>) = (f64::NEG_INFINITY, Vec::new());
    for &start in faces {
        if !seen.insert(start) {
            continue;
        }
        let mut piece = vec![start];
        let mut area = 0.0;
        let mut i = 0;
        while i < piece.len() {
            let f = piece[i];
            i += 1;
            area += face_area[f.to_usize()];
            for g in topo.face_neighbors(f) {
                if g.is_some() && inside(g) && seen.insert(g) {
                    piece.push(g);
                }
            }
        }
        if area > best.0 {
            best = (area, piece);
        }
    }
    best.1.sort_unstable();
    best.1
}
