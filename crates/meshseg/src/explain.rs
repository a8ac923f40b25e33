//! The `--explain` report: why each cut is where it is.
//!
//! [`Explain::new`] turns a [`Segmentation`] into plain serde structs; `meshseg segment
//! --explain FILE.json` writes them as JSON. Field names are a stable interface (plotting and
//! rendering tools read them); new fields may be added, existing ones keep their meaning.
//!
//! ```json
//! {
//!   "mesh": "fixtures/mug.off", "preset": "default", "area": 12.3, "faces": 4000,
//!   "step": 0.043, "threshold": 1.0,
//!   "features": [{"vertex": 17, "position": [x, y, z], "score": 0.8}],
//!   "paths": [{
//!     "feature": 0, "vertex": 17, "round": 0, "target": 2,
//!     "points": [[x, y, z], ...], "normals": [[x, y, z], ...],
//!     "areas": [0.01, ...], "ratios": [null, 0.2, ..., null],
//!     "threshold": 1.0, "boundary": 8, "skipped": null,
//!     "contour": [[x, y, z], ...], "contour_closed": true, "tilt": null,
//!     "outcome": "separated", "label": 1,
//!     "outer": [{"boundary": 30, "label": 2, "dropped": null}]
//!   }],
//!   "labels_count": 4,
//!   "timings": {"topology": 0.002, "sheets": 0.0, "features": 0.05, ..., "total": 0.2}
//! }
//! ```
//!
//! - `features`: the prominent feature points, in the order used (`feature` fields index it).
//! - `paths`: one entry per march. A feature point has one march, or several for a ring-like
//!   part (`round` 0, 1, ...: after each cut the boundary faces are removed and the plane
//!   marches again along the next path, §3.6), or none when its component has no other
//!   feature point (then it is listed in `unmarched`).
//!   - `points`: the sampled path points `p_k` (every `step` from the feature point);
//!     `normals`: the plane normals `n_k`; `areas`: the cross-section areas `a_k` (`null` where
//!     no section could be traced); `ratios`: `R_k` (`null` where undefined).
//!   - `boundary`: the index `k` of the cut (the first `R_k > threshold`, or the growth
//!     rule's cut when that comes first), or `null`;
//!     `skipped`: why there is no boundary (`"first-area-too-large"`, `"no-boundary"`,
//!     `"path-too-short"`), or `null`; `contour`: the boundary cross-section's points (empty
//!     without a boundary). This is the planar cut, turned by `tilt` degrees about a point
//!     of the marching plane's contour when [`meshseg_ring_parts::RingOptions::tilt`] tilted it
//!     (`tilt` is `null` otherwise; the areas are the untilted planes'). With
//!     [`meshseg_part_labels::LabelOptions::refine`] the labels' boundary is then moved onto the crease next to
//!     it, so it may run a little off the contour.
//!   - `outcome`: how the feature point's extraction ended (`"separated"`, `"not-separated"`,
//!     `"empty-part"`, or a `skipped` reason), then `dropped`: why its part is not in the
//!     labels (`"part-too-large"`, `"merged"`, `"flat-section"`, ...) or `null`; `label`: its part's label in
//!     the output, or `null`. These three are the same on every round of a feature point.
//!   - `candidates`: `[feature index, D]` for every path considered, eq. (1).
//!   - `outer` (round 0 only): the outer parts cut further along the march (`boundary`: its
//!     section index; `label`, `dropped` as above), innermost first.
//! - `handles`: the handles found from the topology (`start`, `target`: vertices; `cycle`:
//!   the loop's vertices; `length`: its length; `boundaries`: each march's cut; `contours`:
//!   the cut contours' points, one per march that found a boundary; `label`, `dropped` as
//!   above).
//! - `creases`: the pieces closed loops of concave creases cut off (`faces`: their face count;
//!   `area`; `edges`: the crease edges that cut them off, as vertex id pairs; `label`,
//!   `dropped` as above), by component, largest first.
//! - `labels_count`: the number of labels in the output (body included).
//! - `timings`: the wall seconds of each stage of the run that wrote the report (the fields
//!   of [`crate::timing::StageTimes`]). **The one field that is not deterministic**: it
//!   changes from run to run; leave it out when comparing reports.
//!
//! ## The part tree (`--tree FILE.json`)
//!
//! [`TreeReport::new`] turns a segmentation's part tree ([`crate::Segmentation::tree`],
//! [`meshseg_part_labels::tree`]) into plain serde structs; `meshseg segment --tree FILE.json` writes
//! them as JSON:
//!
//! ```json
//! {
//!   "mesh": "fixtures/mug.off", "faces": 4000, "threshold": 1.0,
//!   "min_parts": 1, "auto_parts": 3, "max_parts": 5,
//!   "nodes": [
//!     {"id": 0, "parent": null, "kind": "body", "score": 1.0, "salience": 0.0, "faces": 4000,
//!      "area": 1.0, "level": 1, "reason": null, "label": 0, "feature": null, "children": [1, 2]},
//!     {"id": 3, "parent": 0, "kind": "outer", "score": 0.33, "salience": 0.33, "faces": 900,
//!      "area": 0.41, "level": 4, "reason": "part-too-large", "label": null, "feature": 2,
//!      "children": []}
//!   ]
//! }
//! ```
//!
//! - `nodes`, by `id`: the automatic labelling's segments first (`id` = its `label`), then
//!   the candidates the rules dropped, in the order of the feature points, handles and crease
//!   parts they came from.
//!   - `parent`: the smallest node holding it (`null` for a root: the body of a connected
//!     component); `children`: the nodes it holds.
//!   - `kind`: the rule that found it: `"body"`, `"feature"` (a feature point's own part),
//!     `"ring"` (a ring-like part, cut at both ends), `"outer"` (cut at a later boundary of a
//!     feature point's march), `"handle"`, `"crease"`, `"axis"` (a step of an axis march).
//!   - `score`: higher is a stronger part; the automatic labelling is the nodes at or above
//!     `threshold`. `salience`: its salience (`meshseg_part_labels::tree`'s module docs), what
//!     `meshseg segment --salience T` cuts at (the node is in where it is at least `T` and
//!     its parent is in). `faces`, `area`: its region (it and the nodes it holds) at the level it
//!     appears, as a face count and a fraction of the mesh's area.
//!   - `level`: the part count at which it first appears (`meshseg segment --parts N` shows
//!     the nodes of level at most `N`); `null` for a dropped candidate that can add no segment
//!     (all its faces are already in one part, or none are).
//!   - `reason`: why the automatic labelling leaves it out (`"part-too-large"`,
//!     `"flat-section"`, `"merged"`), `null` for its segments; `label`: its label in the
//!     automatic labelling, `null` for the dropped; `feature`: the feature point it was
//!     marched from (an index of the explain report's `features`), else `null`.
//! - `min_parts`, `max_parts`: the fewest (one per component) and most segments a labelling
//!   of the tree has; `auto_parts`: the automatic labelling's count.

use serde::{Deserialize, Serialize};

use crate::results::Segmentation;

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Explain {
    /// The mesh file (as given by the user).
    pub mesh: String,
    /// The parameter preset (`"paper"`, `"default"`), followed by the extensions switched
    /// off with `--without` (`"default without refine,tilt"`).
    pub preset: String,
    /// The mesh's total area.
    pub area: f64,
    /// The mesh's face count.
    pub faces: usize,
    /// The path sampling step.
    pub step: f64,
    /// `T_c`.
    pub threshold: f64,
    /// The feature points.
    pub features: Vec<ExplainFeature>,
    /// Every march.
    pub paths: Vec<ExplainPath>,
    /// Feature points that were not marched from, with the reason.
    pub unmarched: Vec<ExplainUnmarched>,
    /// The handles found from the topology ([`crate::Params::handles`]).
    #[serde(default)]
    pub handles: Vec<ExplainHandle>,
    /// The crease-loop parts ([`crate::Params::creases`]).
    #[serde(default)]
    pub creases: Vec<ExplainCrease>,
    /// Number of labels in the output, the body included.
    pub labels_count: u32,
    /// The wall seconds of each stage of the run that made the report
    /// ([`crate::timing::StageTimes`]): **not deterministic**, unlike every other field.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timings: Option<crate::timing::StageTimes>,
}

/// A handle found from the topology, cut at both ends without a feature point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainHandle {
    /// The vertex its marches start from (on the loop around it).
    pub start: u32,
    /// The vertex its marches head for.
    pub target: u32,
    /// The loop around the handle, as vertex ids (closed: the last joins the first).
    pub cycle: Vec<u32>,
    /// The loop's length.
    pub length: f64,
    /// The section index of the cut on each march.
    pub boundaries: Vec<Option<usize>>,
    /// The cut contour of each march that found a boundary (the points of its boundary
    /// cross-section, the tilted cut's on the first march when it was tilted).
    #[serde(default)]
    pub contours: Vec<Vec<[f64; 3]>>,
    /// Its label, if it has one.
    pub label: Option<u32>,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<String>,
}

/// A piece cut off by closed loops of concave creases, laid as a part without a feature point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainCrease {
    /// Its face count.
    pub faces: usize,
    /// Its area.
    pub area: f64,
    /// The crease edges that cut it off, as vertex id pairs.
    #[serde(default)]
    pub edges: Vec<[u32; 2]>,
    /// Its label, if it has one.
    pub label: Option<u32>,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<String>,
}

/// A feature point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainFeature {
    /// Vertex id.
    pub vertex: u32,
    /// Position.
    pub position: [f64; 3],
    /// Score from the feature stage.
    pub score: f64,
}

/// One march.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainPath {
    /// Index into [`Explain::features`].
    pub feature: usize,
    /// The feature point's vertex.
    pub vertex: u32,
    /// 0 for the first march, 1.. for the ring-like loop's later marches.
    pub round: usize,
    /// Index into [`Explain::features`] of the path's other end.
    pub target: Option<usize>,
    /// `[feature index, D]` of every candidate path (eq. 1), on round 0 only.
    pub candidates: Vec<(usize, f64)>,
    /// The sampled path points `p_k`.
    pub points: Vec<[f64; 3]>,
    /// The plane normals `n_k`.
    pub normals: Vec<[f64; 3]>,
    /// The areas `a_k` (`null`: no section).
    pub areas: Vec<Option<f64>>,
    /// `R_k` (`null`: undefined).
    pub ratios: Vec<Option<f64>>,
    /// `T_c`.
    pub threshold: f64,
    /// The boundary index, if any.
    pub boundary: Option<usize>,
    /// Why there is no boundary.
    pub skipped: Option<String>,
    /// The boundary section's contour.
    pub contour: Vec<[f64; 3]>,
    /// Whether the boundary contour is closed.
    pub contour_closed: Option<bool>,
    /// The cut's tilt from the marching plane in degrees (round 0 only), or `null`.
    #[serde(default)]
    pub tilt: Option<f64>,
    /// How the feature point's extraction ended.
    pub outcome: String,
    /// Why its part is not in the labelling, if it is not.
    pub dropped: Option<String>,
    /// The part's label, if it has one.
    pub label: Option<u32>,
    /// The outer parts cut further along this march (first march only; see
    /// [`meshseg_plane_march::OuterOptions`]).
    #[serde(default)]
    pub outer: Vec<ExplainOuter>,
}

/// An outer part of a march.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainOuter {
    /// The section index of its boundary.
    pub boundary: usize,
    /// Its label, if it has one.
    pub label: Option<u32>,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<String>,
}

/// A feature point without a march.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplainUnmarched {
    /// Index into [`Explain::features`].
    pub feature: usize,
    /// Why (`"no-target"`).
    pub reason: String,
}

impl Explain {
    /// The report of `seg` for the mesh named `mesh`, segmented with the preset `preset`.
    pub fn new(seg: &Segmentation, mesh: &str, preset: &str, threshold: f64, step: f64) -> Self {
        let features = seg
            .features
            .iter()
            .map(|f| ExplainFeature {
                vertex: f.vertex.0,
                position: f.position.to_array(),
                score: f.score,
            })
            .collect();
        let mut paths = Vec::new();
        let mut unmarched = Vec::new();
        for r in &seg.results {
            let Some(ex) = &r.extraction else {
                unmarched.push(ExplainUnmarched {
                    feature: r.feature,
                    reason: r.dropped.map_or("none", |d| d.name()).to_string(),
                });
                continue;
            };
            for (round, pm) in ex.marches.iter().enumerate() {
                let m = &pm.march;
                let tilt = ex.tilt.as_ref().filter(|_| round == 0);
                let bs = cut_section(ex, round);
                paths.push(ExplainPath {
                    feature: r.feature,
                    vertex: seg.features[r.feature].vertex.0,
                    round,
                    target: r.target,
                    candidates: if round == 0 {
                        r.candidates.clone()
                    } else {
                        Vec::new()
                    },
                    points: m.samples.iter().map(|s| s.point.to_array()).collect(),
                    normals: m.samples.iter().map(|s| s.normal.to_array()).collect(),
                    areas: m
                        .samples
                        .iter()
                        .map(|s| s.section.as_ref().map(|c| c.area))
                        .collect(),
                    ratios: m.ratios.clone(),
                    threshold,
                    boundary: m.boundary,
                    skipped: m.skipped.map(|s| s.name().to_string()),
                    contour: bs.map_or_else(Vec::new, |s| {
                        s.points.iter().map(|p| p.to_array()).collect()
                    }),
                    contour_closed: bs.map(|s| s.closed),
                    tilt: tilt.map(|t| t.degrees),
                    outcome: ex.outcome.name().to_string(),
                    dropped: r.dropped.map(|d| d.name().to_string()),
                    label: r.label,
                    outer: if round == 0 {
                        r.outer
                            .iter()
                            .map(|o| ExplainOuter {
                                boundary: o.boundary,
                                label: o.label,
                                dropped: o.dropped.map(|d| d.name().to_string()),
                            })
                            .collect()
                    } else {
                        Vec::new()
                    },
                });
            }
        }
        let handles = seg
            .handles
            .iter()
            .map(|h| ExplainHandle {
                start: h.handle.start.0,
                target: h.handle.target.0,
                cycle: h.handle.cycle.iter().map(|v| v.0).collect(),
                length: h.handle.length,
                boundaries: h
                    .handle
                    .extraction
                    .marches
                    .iter()
                    .map(|m| m.march.boundary)
                    .collect(),
                contours: {
                    let ex = &h.handle.extraction;
                    (0..ex.marches.len())
                        .filter_map(|round| cut_section(ex, round))
                        .map(|s| s.points.iter().map(|p| p.to_array()).collect())
                        .collect()
                },
                label: h.label,
                dropped: h.dropped.map(|d| d.name().to_string()),
            })
            .collect();
        let creases = seg
            .creases
            .iter()
            .map(|c| ExplainCrease {
                faces: c.part.faces.len(),
                area: c.part.area,
                edges: c.part.boundary.iter().map(|[a, b]| [a.0, b.0]).collect(),
                label: c.label,
                dropped: c.dropped.map(|d| d.name().to_string()),
            })
            .collect();
        Self {
            mesh: mesh.to_string(),
            preset: preset.to_string(),
            area: seg.area,
            faces: seg.labels.len(),
            step,
            threshold,
            features,
            paths,
            unmarched,
            handles,
            creases,
            labels_count: seg.num_labels,
            timings: Some(seg.times),
        }
    }
}

/// The section march `round` of `ex` actually cut along: the tilted cut on the first round
/// when it was tilted, else the march's boundary section (`None` without a boundary).
fn cut_section(
    ex: &meshseg_ring_parts::Extraction,
    round: usize,
) -> Option<&meshseg_plane_march::CrossSection> {
    match &ex.tilt {
        Some(t) if round == 0 => Some(&t.section),
        _ => ex.marches[round]
            .march
            .boundary_sample()
            .and_then(|s| s.section.as_ref()),
    }
}

/// The part tree as the `--tree` report (module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TreeReport {
    /// The mesh file (as given by the user).
    pub mesh: String,
    /// The mesh's face count.
    pub faces: usize,
    /// The score at and above which a node is in the automatic labelling.
    pub threshold: f64,
    /// The fewest segments a labelling of the tree has.
    pub min_parts: usize,
    /// The automatic labelling's segment count.
    pub auto_parts: usize,
    /// The most segments a labelling of the tree has.
    pub max_parts: usize,
    /// The nodes, by id.
    pub nodes: Vec<TreeNode>,
}

/// One node of a [`TreeReport`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TreeNode {
    /// Its id (its index in [`TreeReport::nodes`]).
    pub id: usize,
    /// The node holding it, `None` for a root.
    pub parent: Option<usize>,
    /// The kind of rule that found it.
    pub kind: String,
    /// Its score (higher is stronger).
    pub score: f64,
    /// Its salience ([`meshseg_part_labels::PartNode::salience`]; 0 in reports written before it).
    #[serde(default)]
    pub salience: f64,
    /// Its region's face count at its level.
    pub faces: usize,
    /// Its region's fraction of the mesh's area at its level.
    pub area: f64,
    /// The part count at which it first appears.
    pub level: Option<usize>,
    /// Why the automatic labelling leaves it out.
    pub reason: Option<String>,
    /// Its automatic label.
    pub label: Option<u32>,
    /// The feature point it was marched from.
    pub feature: Option<usize>,
    /// The nodes it holds.
    pub children: Vec<usize>,
}

impl TreeReport {
    /// The report of `seg`'s part tree, for the mesh file `mesh_name`.
    pub fn new(seg: &Segmentation, mesh_name: &str) -> Self {
        let tree = seg.tree();
        let nodes = tree
            .nodes()
            .iter()
            .enumerate()
            .map(|(id, n)| TreeNode {
                id,
                parent: n.parent,
                kind: n.kind.name().to_string(),
                score: n.score,
                salience: n.salience,
                faces: n.faces,
                area: n.area,
                level: n.level,
                reason: n.reason.map(|r| r.name().to_string()),
                label: n.auto_label,
                feature: match n.origin {
                    Some(meshseg_part_labels::Origin::Proposal { index, .. }) => {
                        seg.results.get(index).map(|r| r.feature)
                    }
                    _ => None,
                },
                children: n.children.clone(),
            })
            .collect();
        TreeReport {
            mesh: mesh_name.to_string(),
            faces: seg.labels.len(),
            threshold: meshseg_part_labels::PartTree::THRESHOLD,
            min_parts: tree.min_parts(),
            auto_parts: tree.auto_parts(),
            max_parts: tree.max_parts(),
            nodes,
        }
    }
}
