//! The part tree: every candidate part of a segmentation as a node of one hierarchy, from
//! which every labelling is cut (the hierarchical segmentation the paper leaves for future
//! work).
//!
//! **Nodes.** The tree is built from a finished automatic labelling and from what the label
//! rules laid down before fragments merged and boundaries moved ([`Laid`], recorded by
//! [`crate::assign_labels_with`]):
//!
//! - every segment of the automatic labelling is a node (node `l` is label `l`), its *own
//!   faces* the segment's faces. Its parent is the segment of the smallest laid part that held
//!   most of its part when it was laid (a hand inside an arm), else the body of its connected
//!   component. The body of each component is a root; in a component without a body (parts
//!   covering all of it) the segment with label 0, else the largest, is its root;
//! - every candidate the rules dropped ([`DroppedPart`], with its [`Reason`]: too large, cut
//!   along a flat section, merged into a smaller one, or a neck of a march's area profile no
//!   boundary rule cut) is a leaf above the automatic level: it
//!   takes, from the node that holds most of its faces at that level, the faces of its own
//!   that node holds. A candidate that would take almost none of them or almost all (a copy
//!   of a part already there: less than the label rules' share of its own faces, or all but
//!   less than that share of its host's) adds no segment and has no level.
//!
//! A node's *region* is its own faces and its descendants'. **Salience and score**: higher is
//! a stronger part. A node's salience is its region's share of the mesh's area weighted by how
//! far the region protrudes from its cut: `share * q / (1 + q)`, with `q = 4 pi A / P^2` the
//! region's area `A` over the area of the disc bounded by its cut's length `P` (the edges
//! between the region and the rest). A finger of length `L` and radius `r` has `q = 2 L / r`;
//! a patch cut off a flat or gently curved surface has `q` near 1; so of two parts of the same
//! area the one that sticks out comes first, and a large part cut along a long seam (half a
//! body) comes late. Both factors are measured on the region as a whole, not on single
//! triangles, so noise and a finer tessellation change them little. The segments of the
//! automatic labelling score their salience plus 1 ([`PartTree::THRESHOLD`]); a dropped
//! candidate scores its salience alone (of all its faces), below 1. So the automatic level is
//! exactly the nodes at or above the threshold. (Against area share alone, the protrusion
//! weight cuts the benchmark's RI error when told the number of segments: see
//! `docs/results.md`.)
//!
//! **Levels.** The roots are the coarsest labelling (one segment per component). Nodes are then
//! added one at a time, the highest score first among those whose parent is in (ties: the
//! lower node id); each addition splits one segment in two, so the labelling with `n + 1`
//! segments refines the one with `n` exactly, and [`PartNode::level`] is the segment count at
//! which a node first appears. A face belongs to the nearest ancestor of its node that is in.
//! Labels are numbered as in the automatic labelling, compacted (the automatic labelling's
//! label order, 0 first), the dropped candidates after them in level order; so the labels at
//! the automatic level are the automatic labelling's, bit for bit. Below it the boundaries are
//! the automatic labelling's (refined); above it a dropped candidate's cut is its own,
//! unrefined.
//!
//! **Salience cuts.** [`Cut::Salience`]`(t)` cuts the tree at a threshold on the salience
//! itself, whatever the label rules decided: the roots, and every node (automatic segment or
//! dropped candidate) whose salience is at least `t` and whose parent is in, so a part never
//! comes without the part that holds it. The labelling at a lower `t` refines the one at a
//! higher; its labels are numbered as above. ("Cut where salience >= t".) It is not the
//! automatic level: on the benchmark no threshold does as well, since the most salient nodes a
//! threshold lets in are candidates the label rules drop for their flat section or their size
//! (`docs/tuning-log.md`).
//!
//! Everything is ordered by labels, face ids and candidate order: the tree does not depend on
//! the thread count.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use mesh_core::{FaceId, Topology};

use crate::labels::Rejection;

/// What kind of rule found a node.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum NodeKind {
    /// The body of a connected component (what no part took).
    Body,
    /// A feature point's own part, cut at the first boundary of its march (§3.3–3.5).
    Feature,
    /// A ring-like part, cut at both ends (§3.6).
    Ring,
    /// A part cut at a later boundary of a feature point's march (an outer part).
    Outer,
    /// A handle found from the topology, cut at both ends.
    Handle,
    /// A piece cut off by a closed loop of concave creases.
    Crease,
    /// A step of a march along a segment's own axis.
    Axis,
    /// A neck of a march's area profile that no rule cut (a candidate above the automatic
    /// level).
    Neck,
}

impl NodeKind {
    /// A short lowercase name for reports (`body`, `feature`, `ring`, `outer`, `handle`,
    /// `crease`, `axis`, `neck`).
    pub fn name(self) -> &'static str {
        match self {
            NodeKind::Body => "body",
            NodeKind::Feature => "feature",
            NodeKind::Ring => "ring",
            NodeKind::Outer => "outer",
            NodeKind::Handle => "handle",
            NodeKind::Crease => "crease",
            NodeKind::Axis => "axis",
            NodeKind::Neck => "neck",
        }
    }
}

/// Where a label laid by the rules came from.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Origin {
    /// The body of connected component `component`.
    Body {
        /// The component (in [`mesh_core::Topology::face_components`]'s numbering).
        component: u32,
    },
    /// Proposal `index`'s own part (`outer: None`) or its outer part `outer`.
    Proposal {
        /// Index of the proposal (the feature point).
        index: usize,
        /// Index of the outer part, `None` for the own part.
        outer: Option<usize>,
    },
    /// Part `index` of [`crate::assign_labels_with`]'s `extra` (a handle).
    Extra(usize),
    /// Crease-loop part `index` ([`crate::Labelling::creases`]).
    Crease(usize),
    /// A step split off laid label `from` by the axis march.
    Axis {
        /// The laid label it was split from.
        from: u32,
    },
    /// Neck candidate `neck` of proposal `index`'s march (never laid: a dropped candidate).
    Neck {
        /// Index of the proposal (the feature point).
        index: usize,
        /// Index of the neck along its march.
        neck: usize,
    },
}

/// The labels as the rules laid them, before fragments merged and boundaries were refined:
/// the skeleton of the part tree.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Laid {
    /// One laid label per face.
    pub labels: Vec<u32>,
    /// The origin of each laid label (`None` for a label no face holds).
    pub origins: Vec<Option<Origin>>,
    /// The laid label each one lies in (the smallest part holding most of it, or its
    /// component's body); `None` for a body.
    pub parents: Vec<Option<u32>>,
}

/// Why a node is not in the automatic labelling.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Reason {
    /// Larger than the size rules allow.
    TooLarge,
    /// Cut along a flat section.
    FlatSection,
    /// Most of it lay in smaller parts; it merged into one of them.
    Merged,
    /// A neck of a march's area profile that no boundary rule cut.
    Neck,
}

impl Reason {
    /// Every reason, in declaration order.
    pub const ALL: [Reason; 4] = [
        Reason::TooLarge,
        Reason::FlatSection,
        Reason::Merged,
        Reason::Neck,
    ];

    /// A short lowercase name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Reason::TooLarge => "part-too-large",
            Reason::FlatSection => "flat-section",
            Reason::Merged => "merged",
            Reason::Neck => "uncut-neck",
        }
    }
}

impl From<Rejection> for Reason {
    fn from(r: Rejection) -> Self {
        match r {
            Rejection::TooLarge => Reason::TooLarge,
            Rejection::FlatSection => Reason::FlatSection,
            Rejection::Merged => Reason::Merged,
        }
    }
}

/// A candidate the label rules dropped, as [`PartTree::build`] takes it.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct DroppedPart<'a> {
    /// What found it.
    pub kind: NodeKind,
    /// Where it came from.
    pub origin: Origin,
    /// Its faces (in the numbering of the labelling's faces).
    pub faces: &'a [FaceId],
    /// Why the rules dropped it.
    pub reason: Reason,
}

/// One node of a [`PartTree`].
#[derive(Clone, Debug, PartialEq)]
pub struct PartNode {
    /// Its parent (`None` for a root).
    pub parent: Option<usize>,
    /// Its children, by node id.
    pub children: Vec<usize>,
    /// What found it.
    pub kind: NodeKind,
    /// Where it came from (`None` for a segment no laid label explains).
    pub origin: Option<Origin>,
    /// Its score (higher is stronger; see the module docs): its salience, plus
    /// [`PartTree::THRESHOLD`] for the automatic labelling's segments.
    pub score: f64,
    /// Its salience (module docs): of its region for a segment, of all its faces for a
    /// dropped candidate. In `0..1`; what [`Cut::Salience`] cuts at.
    pub salience: f64,
    /// The faces of its region at the level it appears.
    pub faces: usize,
    /// Its region's share of the mesh's area at the level it appears.
    pub area: f64,
    /// The segment count at which it first appears (`None`: it can add no segment).
    pub level: Option<usize>,
    /// Why the automatic labelling leaves it out (`None` for its segments).
    pub reason: Option<Reason>,
    /// Its label in the automatic labelling (its segments only).
    pub auto_label: Option<u32>,
}

/// Which labelling to cut from a [`PartTree`].
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Cut {
    /// The automatic level: the nodes scoring at least [`PartTree::THRESHOLD`].
    Auto,
    /// A segment count, clamped to [`PartTree::min_parts`]`..=`[`PartTree::max_parts`].
    Parts(usize),
    /// A salience threshold `t`: the roots, and every node with a level whose
    /// [`PartNode::salience`] is at least `t` and whose parent is in (automatic segments and
    /// dropped candidates alike). `t <= 0` gives [`PartTree::max_parts`] segments, `t` above
    /// every salience (or NaN) the roots; the labelling at a lower `t` refines the one at a
    /// higher.
    Salience(f64),
}

/// The part tree of a segmentation (see the module docs). The default is the tree of nothing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PartTree {
    nodes: Vec<PartNode>,
    /// The automatic labelling.
    auto_labels: Vec<u32>,
    /// The faces each dropped node takes at its level (empty for the segments).
    taken: Vec<Vec<FaceId>>,
    /// Node ids in level order (roots first).
    order: Vec<usize>,
    roots: usize,
}

/// A score with a total order, for the level heap: the highest score first, then the lowest id.
#[derive(PartialEq)]
struct Ready(f64, usize);

impl Eq for Ready {}

impl PartialOrd for Ready {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Ready {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(other.1.cmp(&self.1))
    }
}

impl PartTree {
    /// The score at and above which a node is in the automatic labelling.
    pub const THRESHOLD: f64 = 1.0;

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
        let nf = labels.len();
        let nl = num_labels as usize;
        let total: f64 = face_area.iter().sum();
        let share = |a: f64| {
            if total > 0.0 {
                (a / total).min(1.0)
            } else {
                0.0
            }
        };
        // Each segment's laid label: the one most of its faces had (ties: the lower label).
        let nlaid = laid.origins.len();
        let mut seg_area = vec![0.0; nl];
        let mut seg_faces = vec![0usize; nl];
        let mut votes: Vec<std::collections::BTreeMap<u32, usize>> = vec![Default::default(); nl];
        let mut comp_votes: Vec<std::collections::BTreeMap<u32, f64>> =
            vec![Default::default(); nl];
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
        let origin_of = |l: usize| {
            laid_of[l]
                .and_then(|p| laid.origins.get(p as usize).copied())
                .flatten()
        };
        let mut nodes: Vec<PartNode> = (0..nl)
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
            .collect();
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
        // One root per component: its body, else label 0, else the largest segment.
        let mut by_comp: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
        for &l in &top {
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
            .map(|l| (depth(l, &nodes), l))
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
        // The perimeter of every segment's region: the edges between it and the rest.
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
        for l in 0..nl {
            nodes[l].area = share(region[l]);
            nodes[l].faces = region_faces[l];
            nodes[l].salience = salience(nodes[l].area, region[l], perimeter[l]);
            nodes[l].score = Self::THRESHOLD + nodes[l].salience;
        }
        // Levels of the segments: roots, then the strongest ready node.
        let mut order: Vec<usize> = Vec::new();
        for &r in &roots {
            order.push(r);
        }
        let mut count = roots.len();
        for &r in &roots {
            nodes[r].level = Some(count);
        }
        let mut heap = BinaryHeap::new();
        for &r in &roots {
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
        // The dropped candidates, most salient first: each takes from the node holding most of
        // it. Their ids follow the candidates' order (`nl + i`).
        let mut taken: Vec<Vec<FaceId>> = vec![Vec::new(); nl + dropped.len()];
        let mut holder: Vec<usize> = labels.iter().map(|&l| l as usize).collect();
        let mut held: Vec<usize> = seg_faces.clone();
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

    /// The nodes, by id: the automatic labelling's segments first (node `l` is label `l`),
    /// then the dropped candidates in the order given.
    pub fn nodes(&self) -> &[PartNode] {
        &self.nodes
    }

    /// Node ids in the order they are added (roots first).
    pub fn level_order(&self) -> &[usize] {
        &self.order
    }

    /// The fewest segments a labelling of the tree has (its roots: one per component).
    pub fn min_parts(&self) -> usize {
        self.roots
    }

    /// The most segments a labelling of the tree has.
    pub fn max_parts(&self) -> usize {
        self.order.len()
    }

    /// The segment count of the automatic labelling.
    pub fn auto_parts(&self) -> usize {
        self.nodes
            .iter()
            .filter(|n| n.level.is_some() && n.score >= Self::THRESHOLD)
            .count()
    }

    /// The automatic labelling the tree was built from.
    pub fn auto_labels(&self) -> &[u32] {
        &self.auto_labels
    }

    /// The faces of node `id`'s region at its level (it and its descendants), in face order.
    pub fn node_faces(&self, id: usize) -> Vec<FaceId> {
        let Some(node) = self.nodes.get(id) else {
            return Vec::new();
        };
        let Some(level) = node.level else {
            return Vec::new();
        };
        let one = match node.auto_label {
            Some(l) => self.auto_labels.iter().position(|&x| x == l),
            None => self.taken[id].first().map(|f| f.to_usize()),
        };
        let Some(one) = one else {
            return Vec::new();
        };
        // At its level a node's region is one segment: its descendants come later.
        let labels = self.labels(Cut::Parts(level));
        let want = labels[one];
        (0..labels.len() as u32)
            .map(FaceId)
            .filter(|f| labels[f.to_usize()] == want)
            .collect()
    }

    /// The faces dropped node `id` takes from its holder at its level, in face order (empty
    /// for the automatic segments, for a node without a level and for an id out of range).
    pub fn taken_faces(&self, id: usize) -> &[FaceId] {
        self.taken.get(id).map_or(&[], Vec::as_slice)
    }

    /// The labelling at `cut`: one label per face, `0..n`, nested across counts (see the module
    /// docs).
    pub fn labels(&self, cut: Cut) -> Vec<u32> {
        let selected = match cut {
            Cut::Auto => self.selected(self.nearest_parts(self.auto_parts())),
            Cut::Parts(n) => self.selected(self.nearest_parts(n)),
            Cut::Salience(t) => self.salient(t),
        };
        self.labels_of(&selected)
    }

    /// The labelling of the nodes `selected` (closed under parents, the roots in).
    fn labels_of(&self, selected: &[bool]) -> Vec<u32> {
        // The nearest selected ancestor-or-self of every node.
        let mut up: Vec<usize> = (0..self.nodes.len()).collect();
        for (id, slot) in up.iter_mut().enumerate() {
            let mut a = id;
            while !selected[a] {
                match self.nodes[a].parent {
                    Some(p) => a = p,
                    None => break,
                }
            }
            *slot = a;
        }
        // Label numbers: the selected segments in label order, then the dropped in level order.
        let mut number: Vec<Option<u32>> = vec![None; self.nodes.len()];
        let mut next = 0u32;
        for (id, node) in self.nodes.iter().enumerate() {
            if selected[id] && node.auto_label.is_some() {
                number[id] = Some(next);
                next += 1;
            }
        }
        let mut holder: Vec<usize> = self.auto_labels.iter().map(|&l| l as usize).collect();
        for &id in self.order.iter().filter(|&&id| selected[id]) {
            if self.nodes[id].auto_label.is_none() {
                number[id] = Some(next);
                next += 1;
                for f in &self.taken[id] {
                    holder[f.to_usize()] = id;
                }
            }
        }
        // `up` ends at a selected node: the roots are always selected (0 only for a tree
        // without them, which has no faces).
        holder.iter().map(|&h| number[up[h]].unwrap_or(0)).collect()
    }

    /// The segment count [`Self::labels`] cuts for a request of `n`: `n` clamped to
    /// [`Self::min_parts`]`..=`[`Self::max_parts`]. Front ends warn where it is not `n`.
    pub fn nearest_parts(&self, n: usize) -> usize {
        n.clamp(self.min_parts(), self.max_parts().max(self.min_parts()))
    }

    /// Which nodes are in the labelling with `n` segments.
    fn selected(&self, n: usize) -> Vec<bool> {
        let mut s = vec![false; self.nodes.len()];
        for &id in self.order.iter().take(n) {
            s[id] = true;
        }
        s
    }

    /// Which nodes are in the labelling cut at salience `t` ([`Cut::Salience`]).
    fn salient(&self, t: f64) -> Vec<bool> {
        self.select_where(|_, node| node.salience >= t)
    }

    /// The roots, then in level order (a parent before its children) every node with a level
    /// that `keep` (given its id) takes and whose parent is in.
    fn select_where(&self, keep: impl Fn(usize, &PartNode) -> bool) -> Vec<bool> {
        let mut s = vec![false; self.nodes.len()];
        for (k, &id) in self.order.iter().enumerate() {
            let node = &self.nodes[id];
            s[id] = k < self.roots || (node.parent.is_some_and(|p| s[p]) && keep(id, node));
        }
        s
    }

    /// The labelling of the roots and of every node (by level order, given its id) that
    /// `keep` takes and whose parent is in: the cut of any rule that respects the tree, e.g.
    /// `|_, n| n.salience >= t` for [`Cut::Salience`]. Numbered as [`Self::labels`].
    pub fn labels_where(&self, keep: impl Fn(usize, &PartNode) -> bool) -> Vec<u32> {
        self.labels_of(&self.select_where(keep))
    }

    /// The segment count of the labelling cut at salience `t` ([`Cut::Salience`]).
    pub fn salience_parts(&self, t: f64) -> usize {
        self.salient(t).iter().filter(|&&x| x).count()
    }
}

/// A node's salience (module docs): its region's area share `share`, weighted by how much
/// the region protrudes from its cut, `q / (1 + q)` with `q = 4 pi area / perimeter^2` (the
/// region's area over the area of the disc its cut would bound); 0 without a cut. Below 1.
fn salience(share: f64, area: f64, perimeter: f64) -> f64 {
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

#[cfg(test)]
mod tests {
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
    fn strip(n: usize) -> mesh_core::TriMesh {
        let mut pos = Vec::new();
        for i in 0..=n {
            pos.push(mesh_core::DVec3::new(i as f64, 0.0, 0.0));
            pos.push(mesh_core::DVec3::new(i as f64, 1.0, 0.0));
        }
        let mut faces = Vec::new();
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
        mesh_core::TriMesh::new(pos, faces).expect("a valid strip")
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
}
