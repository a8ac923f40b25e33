//! What a segmentation keeps of each stage ([`Segmentation`], [`FeatureResult`],
//! [`HandleResult`]), how a result is slimmed once its part is cut, and how results are handed
//! to the label rules of `part-labels` ([`meshseg_part_labels::Proposal`], [`meshseg_part_labels::Candidate`]).

use meshseg_mesh_core::{DVec3, VertexId};
use meshseg_part_labels::{Candidate, Cut, PartTree, Proposal};
pub use meshseg_plane_march::TargetChoice;
use meshseg_ring_parts::{Extraction, Outcome};

/// A feature point given to [`crate::segment_with_features`].
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Feature {
    /// The mesh vertex.
    pub vertex: VertexId,
    /// Its position.
    pub position: DVec3,
    /// Its prominence score (from the feature stage; only reported).
    pub score: f64,
}

/// The results of the resolution-independent stages: the feature points (§3.1) and, when
/// they were computed on a proxy ([`crate::proxy`]), each one's marching target (§3.2).
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalStages {
    /// The feature points, as vertices of the full mesh.
    pub features: Vec<Feature>,
    /// The target of each feature point (parallel to [`Self::features`]) when it was chosen
    /// on a proxy; `None` when [`crate::march_feature`] chooses it on the full mesh. A feature
    /// point without an entry here has its target chosen on the full mesh.
    pub targets: Option<Vec<TargetChoice>>,
    /// The proxy's face count, when there was one.
    pub proxy_faces: Option<usize>,
}

/// What happened at one feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct FeatureResult {
    /// Index of the feature point in [`Segmentation::features`].
    pub feature: usize,
    /// The other feature point the marching path leads to, if there was one.
    pub target: Option<usize>,
    /// The vertex the marching path leads to: the target feature point's, or the vertex
    /// farthest from a feature point alone on its component ([`meshseg_plane_march::TargetOptions::lone_target`]).
    pub target_vertex: Option<VertexId>,
    /// Eq. (1) straightness `D` of the path to each other feature point of the component
    /// (`(feature index, D)`), in feature order.
    pub candidates: Vec<(usize, f64)>,
    /// The marches and the cut (absent when the component has no other feature point). Of
    /// the marches' cross-sections only the boundaries keep their contours (points, edges,
    /// faces); the others keep their area and whether they closed. The part keeps its faces
    /// and area; its per-face mask is emptied once it is cut.
    pub extraction: Option<Extraction>,
    /// Why this feature point gave no label of its own, if it did not.
    pub dropped: Option<Dropped>,
    /// The label of the part in the final labelling (`None` if it has none).
    pub label: Option<u32>,
    /// The outer parts ([`meshseg_plane_march::outer_parts`]), innermost first.
    pub outer: Vec<OuterPart>,
    /// The necks of the march past its last cut that no rule cut
    /// ([`meshseg_plane_march::neck_cuts`]), nearest first: candidates of the part tree above the
    /// automatic level.
    pub necks: Vec<NeckPart>,
}

/// A neck candidate along a feature point's march ([`meshseg_plane_march::neck_cuts`]).
#[derive(Clone, Debug, PartialEq)]
pub struct NeckPart {
    /// The section index of the neck on the first march.
    pub boundary: usize,
    /// Everything on the feature point's side of the neck (faces and area; mask emptied).
    pub part: meshseg_plane_march::Part,
    /// How much the section narrows ([`meshseg_plane_march::NeckCut::ratio`]).
    pub ratio: f64,
}

/// A part cut at a later boundary along the same march ([`meshseg_plane_march::outer_parts`]); it
/// holds the first part, which keeps its own label.
#[derive(Clone, Debug, PartialEq)]
pub struct OuterPart {
    /// The section index of the second boundary on the first march.
    pub boundary: usize,
    /// Everything on the feature point's side of the second boundary (its faces and area;
    /// its mask is emptied once it is cut, as for [`FeatureResult::extraction`]'s part).
    pub part: meshseg_plane_march::Part,
    /// The area of the boundary's cross-section.
    pub section_area: f64,
    /// The isoperimetric quotient of the boundary's cross-section
    /// ([`meshseg_plane_march::CrossSection::compactness`]).
    pub section_compactness: f64,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label (of the faces outside the first part), if it has one.
    pub label: Option<u32>,
}

/// Why a feature point's part is not in the final labelling.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Dropped {
    /// No other feature point on its component: no marching path.
    NoTarget,
    /// The march or cut gave no part (see the extraction's outcome).
    NoPart(Outcome),
    /// A label rule dropped the part it cut ([`meshseg_part_labels::Reason`]: too large, cut along a
    /// flat section, or merged into a smaller one).
    Rule(meshseg_part_labels::Reason),
}

impl Dropped {
    /// A short lowercase name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Dropped::NoTarget => "no-target",
            Dropped::NoPart(o) => o.name(),
            Dropped::Rule(r) => r.name(),
        }
    }

    /// The label rule's reason, if a rule dropped the part.
    pub fn reason(self) -> Option<meshseg_part_labels::Reason> {
        match self {
            Dropped::Rule(r) => Some(r),
            _ => None,
        }
    }
}

/// A segmentation: one label per face and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// One label per face: 0 for the body, `1..num_labels` for the parts.
    pub labels: Vec<u32>,
    /// Number of distinct labels (the body and the parts).
    pub num_labels: u32,
    /// The mesh's total area.
    pub area: f64,
    /// The feature points used.
    pub features: Vec<Feature>,
    /// One entry per feature point, in feature order.
    pub results: Vec<FeatureResult>,
    /// The face count of the proxy the feature points and their targets were found on
    /// ([`crate::proxy`]), when one was used.
    pub proxy_faces: Option<usize>,
    /// The handles found from the topology ([`crate::Params::handles`]), by component, then by
    /// loop length.
    pub handles: Vec<HandleResult>,
    /// The pieces closed loops of concave creases cut off ([`crate::Params::creases`]),
    /// by component, then largest first.
    pub creases: Vec<CreaseResult>,
    /// The part tree ([`meshseg_part_labels::tree`]) on the given mesh's faces: every candidate part
    /// as a node, [`Self::labels`] its automatic level, every other part count cut from it
    /// ([`Self::labels_with_parts`]). Its nodes' `origin`s index [`Self::results`] (proposals),
    /// [`Self::handles`] (extra parts) and [`Self::creases`].
    pub tree: PartTree,
    /// The wall seconds of each stage of this run ([`crate::timing`]): they vary from run to
    /// run, nothing depends on them, and they compare equal whatever they are.
    pub times: crate::timing::StageTimes,
}

impl Segmentation {
    /// The part tree ([`Self::tree`]).
    pub fn tree(&self) -> &PartTree {
        &self.tree
    }

    /// The labelling with `n` segments cut from the part tree: exactly `n` where the tree holds
    /// that many ([`PartTree::min_parts`]`..=`[`PartTree::max_parts`]), else the nearest count
    /// it holds. At the automatic count it is [`Self::labels`], and the labelling with `n + 1`
    /// segments refines the one with `n`.
    pub fn labels_with_parts(&self, n: usize) -> Vec<u32> {
        self.tree.labels(Cut::Parts(n))
    }

    /// The labelling cut from the part tree at salience `t` ([`Cut::Salience`]): every part
    /// whose salience is at least `t` and whose parent is in, whatever the label rules
    /// decided. A lower `t` refines the labelling of a higher one.
    pub fn labels_with_salience(&self, t: f64) -> Vec<u32> {
        self.tree.labels(Cut::Salience(t))
    }
}

/// A piece cut off by closed loops of concave creases ([`meshseg_part_labels::creases`]), laid as a
/// part without a feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct CreaseResult {
    /// Its faces and area.
    pub part: meshseg_part_labels::CreasePart,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label, if it has one.
    pub label: Option<u32>,
}

/// A handle found from the topology ([`meshseg_ring_parts::handles::find_handles`]), cut at both ends
/// without a feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct HandleResult {
    /// The loop around it and its extraction.
    pub handle: meshseg_ring_parts::handles::Handle,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label, if it has one.
    pub label: Option<u32>,
}

/// Frees the contours (points, edges, faces) of every section of `ex`'s marches but their
/// boundaries', keeping each section's area and closedness: the contours of the other
/// sections are only needed while marching, and on a large mesh they are most of a
/// feature point's result (a few thousand crossings for each of a hundred planes).
pub(crate) fn drop_contours(ex: &mut Extraction) {
    if let Some(p) = ex.part.as_mut() {
        compact_part(p);
    }
    for m in &mut ex.marches {
        let boundary = m.march.boundary;
        for (k, s) in m.march.samples.iter_mut().enumerate() {
            if let Some(c) = s.section.as_mut().filter(|_| Some(k) != boundary) {
                c.points = Vec::new();
                c.edges = Vec::new();
                c.faces = Vec::new();
            }
        }
    }
}

/// Frees what a part holds beyond its face list and area once it is cut: its per-face mask
/// (a byte per face of the mesh, for every part) and the face list's spare capacity.
pub(crate) fn compact_part(part: &mut meshseg_plane_march::Part) {
    part.mask = Vec::new();
    part.faces.shrink_to_fit();
}

/// A feature point's parts as `part-labels` takes them: its own part with the sections it was
/// cut along (one per march of a ring-like part), and its outer parts.
pub(crate) fn proposal(res: &FeatureResult) -> Proposal<'_> {
    let Some(own) = res.extraction.as_ref().and_then(own_candidate) else {
        return Proposal::default();
    };
    Proposal {
        own: Some(own),
        outer: res
            .outer
            .iter()
            .map(|o| Candidate {
                faces: &o.part.faces,
                area: o.part.area,
                section_area: o.section_area,
                section_compactness: o.section_compactness,
            })
            .collect(),
    }
}

/// An extraction's part with the sections it was cut along (one per march of a ring-like
/// part), if it cut one.
pub(crate) fn own_candidate(ex: &Extraction) -> Option<Candidate<'_>> {
    let part = ex.part.as_ref()?;
    let sections: Vec<&meshseg_plane_march::CrossSection> = ex
        .marches
        .iter()
        .filter_map(|m| m.march.boundary_sample()?.section.as_ref())
        .collect();
    Some(Candidate {
        faces: &part.faces,
        area: part.area,
        section_area: sections.iter().map(|s| s.area).fold(0.0, f64::max),
        section_compactness: sections
            .iter()
            .map(|s| s.compactness())
            .fold(f64::INFINITY, f64::min),
    })
}
