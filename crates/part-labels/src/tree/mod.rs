//! The part tree: every candidate part of a segmentation as a node of one hierarchy, from
//! which every labelling is cut (the hierarchical segmentation the paper leaves for future
//! work).
//!
//! **Nodes.** The tree is built from a finished automatic labelling and from what the label
//! rules laid down before fragments merged and boundaries moved ([`Laid`], recorded by
//! [`crate::Laying::finish`]):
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

use meshseg_mesh_core::FaceId;

pub use crate::laid::{Laid, Origin, Reason};

mod build;
mod cut;
#[cfg(test)]
mod tests;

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
}
