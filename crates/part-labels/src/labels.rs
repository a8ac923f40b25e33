//! The label rules: from the parts cut along the marches to one label per face.
//!
//! The paper cuts one part per feature point and leaves the rest as the body; it says nothing
//! about parts that overlap, parts that are too large, or meshes with several connected
//! components. [`assign_labels`] takes one [`Proposal`] per feature point (its own part, cut
//! at the first boundary of its march, and its outer parts, cut at later boundaries along the
//! same march) and applies these rules, each parameter in [`LabelOptions`]:
//!
//! - **Size.** A part larger than [`LabelOptions::max_part_fraction`] of its connected
//!   component's area is not a salient part (the cut was on the wrong side of the body) and is
//!   dropped, unless it is within [`LabelOptions::large_part_fraction`] and cut along a
//!   section of at most [`LabelOptions::large_part_section`] of the component's area (a thin
//!   cut between two large pieces is a cut, whichever side is called the part), or it is a
//!   feature point's own part within [`LabelOptions::max_first_part_fraction`] (cut right
//!   behind the tip, it is a part even when it is the larger side: a bust's head). When a
//!   feature point's own part is dropped, its outer parts are not considered.
//! - **Flat sections.** A part cut along a section whose isoperimetric quotient
//!   (`4 pi area / perimeter^2`) is below [`LabelOptions::min_compactness`] crossed a slab (a
//!   table top cut at its corner, a cup's wall), not the root of a part, and is dropped.
//! - **Nesting and overlap.** Parts are laid down from the smallest to the largest: a face in
//!   several parts belongs to the smallest. So a part that holds another feature point's
//!   smaller part (an arm holding a hand) keeps the rest (the forearm), and the smaller part
//!   keeps its own label.
//! - **Merged parts.** A part left with less than [`LabelOptions::min_own_fraction`] of its
//!   area after smaller parts took theirs (two feature points on the same part, cut at nearly
//!   the same place) is merged: its remaining faces join the part that took most of its area.
//! - **Numbering.** The kept parts are numbered `1..=n` in the order of their feature points,
//!   a feature point's own part before its outer parts.
//! - **Several components.** The body of the component holding the lowest-numbered body face
//!   is 0; the body of every other component gets its own label after the parts (`n + 1, ...`,
//!   in order of their lowest face): bodies of separate objects are separate segments.
//! - **Fragments** ([`LabelOptions::merge_fragments`]): every edge-connected piece of a label
//!   other than its largest joins the neighbouring label it shares most edges with, smallest
//!   pieces first. A cut that grazes the surface leaves strips of single faces, each a segment
//!   for a benchmark.
//! - **Refinement** ([`LabelOptions::refine`], [`crate::refine`]): every boundary between two
//!   labels moves onto the concave crease next to it; fragments are merged again after it.
//! - **The body is 0.** Where the parts cover the whole mesh, the largest segment by area
//!   (ties: the lowest label) becomes label 0 and the labels above it move down by one.
//!
//! Ties are broken by feature order and face order throughout, so the labels do not depend on
//! the order the parts were found in.

use std::collections::BTreeMap;

use meshseg_mesh_core::{FaceId, Topology, TriMesh};

use crate::laid::{Laid, Origin, Reason};
use crate::refine::{Refine, refine_labels};

/// Options of [`assign_labels`] (see the module docs).
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct LabelOptions {
    /// A part larger than this fraction of its connected component's area is dropped.
    ///
    /// Default value: `0.5` (as in [`LabelOptions::PAPER`]).
    pub max_part_fraction: f64,
    /// A feature point's own part is kept up to this fraction of its component, whatever
    /// its section.
    ///
    /// Default value: `0.7` (in [`LabelOptions::PAPER`]: `0.5`).
    pub max_first_part_fraction: f64,
    /// A part keeps its own label only if at least this fraction of its area is not inside a
    /// smaller part.
    ///
    /// Default value: `0.15` (in [`LabelOptions::PAPER`]: `0.3`).
    pub min_own_fraction: f64,
    /// Merge every piece of a label but its largest into a neighbouring label.
    ///
    /// Default value: `true` (in [`LabelOptions::PAPER`]: `false`).
    pub merge_fragments: bool,
    /// A part larger than [`LabelOptions::max_part_fraction`] is kept up to this fraction of
    /// its component when its section is at most [`LabelOptions::large_part_section`].
    ///
    /// Default value: `0.7` (in [`LabelOptions::PAPER`]: `0.5`, no large parts).
    pub large_part_fraction: f64,
    /// See [`LabelOptions::large_part_fraction`], as a fraction of the component's area.
    ///
    /// Default value: `0.02` (in [`LabelOptions::PAPER`]: `0.01`).
    pub large_part_section: f64,
    /// A part cut along a section with an isoperimetric quotient below this is dropped.
    ///
    /// Default value: `0.2`, [`meshseg_mesh_core::geometry::FLAT_SECTION_QUOTIENT`] (in
    /// [`LabelOptions::PAPER`]: `0`, no such rule).
    pub min_compactness: f64,
    /// The boundary refinement, if any.
    ///
    /// Default value: `Some(Refine::DEFAULT)` (in [`LabelOptions::PAPER`]: `None`).
    pub refine: Option<Refine>,
}

impl LabelOptions {
    /// The paper's reading: one part per feature point up to half its component, nothing
    /// merged, no refinement.
    pub const PAPER: Self = Self {
        max_part_fraction: 0.5,
        max_first_part_fraction: 0.5,
        min_own_fraction: 0.3,
        merge_fragments: false,
        large_part_fraction: 0.5,
        large_part_section: 0.01,
        min_compactness: 0.0,
        refine: None,
    };

    /// The recommended values.
    pub const DEFAULT: Self = Self {
        max_part_fraction: 0.5,
        max_first_part_fraction: 0.7,
        min_own_fraction: 0.15,
        merge_fragments: true,
        large_part_fraction: 0.7,
        large_part_section: 0.02,
        min_compactness: meshseg_mesh_core::geometry::FLAT_SECTION_QUOTIENT,
        refine: Some(Refine::DEFAULT),
    };
}

impl Default for LabelOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One part proposed for the labelling.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Candidate<'a> {
    /// Its faces.
    pub faces: &'a [FaceId],
    /// Its area.
    pub area: f64,
    /// The largest area of the sections it was cut along (0 when there are none).
    pub section_area: f64,
    /// The smallest isoperimetric quotient of the sections it was cut along (infinite when
    /// there are none).
    pub section_compactness: f64,
}

impl<'a> Candidate<'a> {
    /// A part cut along no section (a crease-loop piece): its faces and area.
    pub fn without_section(faces: &'a [FaceId], area: f64) -> Self {
        Candidate {
            faces,
            area,
            section_area: 0.0,
            section_compactness: f64::INFINITY,
        }
    }
}

/// The parts of one feature point: its own part (if its march cut one) and its outer parts,
/// innermost first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Proposal<'a> {
    /// The part cut at the first boundary.
    pub own: Option<Candidate<'a>>,
    /// The parts cut at later boundaries of the same march.
    pub outer: Vec<Candidate<'a>>,
}

/// What became of one proposed part.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Verdict {
    /// Its label in the final labelling, if it has one.
    pub label: Option<u32>,
    /// Why it has none, if a rule rejected it ([`Reason::TooLarge`], [`Reason::FlatSection`]
    /// or [`Reason::Merged`]).
    pub rejected: Option<Reason>,
}

/// The verdicts on one [`Proposal`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ProposalVerdict {
    /// On its own part.
    pub own: Verdict,
    /// On each outer part, in the proposal's order (empty when the own part was rejected
    /// by size or flatness, or there was none).
    pub outer: Vec<Verdict>,
}

/// A labelling: one label per face, `0..num_labels`, 0 the body.
#[derive(Clone, Debug, PartialEq)]
pub struct Labelling {
    /// One label per face.
    pub labels: Vec<u32>,
    /// The number of labels.
    pub num_labels: u32,
    /// One entry per proposal, in order.
    pub verdicts: Vec<ProposalVerdict>,
    /// One entry per part of [`lay_parts`]' `extra`, in order.
    pub extra: Vec<Verdict>,
    /// One entry per part of [`lay_parts`]' `creases`, in order.
    pub creases: Vec<Verdict>,
    /// The labels as the rules laid them, before fragments merged and boundaries were
    /// refined, with their origins and nesting: the skeleton of the part tree
    /// ([`crate::tree`]).
    pub laid: Laid,
}

/// The label rules of the module docs, applied to one proposal per feature point (in feature
/// order): [`lay_parts`] without extra parts, then [`Laying::finish`].
pub fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    proposals: &[Proposal<'_>],
    options: &LabelOptions,
) -> Labelling {
    lay_parts(mesh, topo, proposals, &[], &[], options).finish(mesh, topo, options)
}

/// The parts laid down as labels, before fragments merge and boundaries are refined
/// ([`lay_parts`]); [`Laying::split`] may split its segments, [`Laying::finish`] ends the
/// rules.
#[derive(Clone, Debug)]
pub struct Laying {
    /// One label per face.
    labels: Vec<u32>,
    /// The next free label.
    next: u32,
    /// The origin of each label laid so far.
    origins: Vec<Option<Origin>>,
    /// (label, the part holding it, its component) of every laid part.
    part_parent: Vec<(u32, Option<u32>, usize)>,
    /// Each component's body label.
    body_of: Vec<Option<u32>>,
    /// (label, the label it was split from) of every split-off label.
    split_from: Vec<(u32, u32)>,
    verdicts: Vec<ProposalVerdict>,
    extra: Vec<Verdict>,
    creases: Vec<Verdict>,
}

/// The component of a part (of its first face) and each component's area.
struct Components<'a> {
    of_face: &'a [u32],
    area: Vec<f64>,
}

impl Components<'_> {
    fn of(&self, part: &Candidate<'_>) -> usize {
        part.faces
            .first()
            .map_or(0, |f| self.of_face[f.to_usize()] as usize)
    }
}

/// Lays the parts down as labels (the first rules of the module docs: size, flatness, nesting
/// and overlap, merged parts, numbering, several components):
///
/// - `proposals`: one per feature point, in feature order;
/// - `extra`: parts found without a feature point (a handle found from the topology), and
///   `creases`: the pieces closed loops of concave creases cut off ([`crate::crease_parts`],
///   as [`Candidate::without_section`]). Both obey a feature point's own part's size and
///   flatness rules, and are laid after the proposals' parts have their labels, smallest
///   first (ties: `extra` before `creases`, then their order), on the faces still in a body;
///   one of which other parts already hold more than `1 - min_own_fraction` of the area is
///   dropped ([`Reason::Merged`]) rather than merged: it was found from a feature point too,
///   and the rest is a sliver. Kept ones are numbered after the proposals' parts.
pub fn lay_parts(
    mesh: &TriMesh,
    topo: &Topology,
    proposals: &[Proposal<'_>],
    extra: &[Candidate<'_>],
    creases: &[Candidate<'_>],
    options: &LabelOptions,
) -> Laying {
    let face_area = mesh.face_areas();
    let comp = topo.face_components();
    let mut area = vec![0.0; topo.num_components()];
    for (f, &c) in comp.iter().enumerate() {
        area[c as usize] += face_area[f];
    }
    let comps = Components {
        of_face: comp,
        area,
    };
    let (mut verdicts, parts) = judge_proposals(proposals, &comps, options);
    let mut laying = lay_proposals(proposals, parts, &mut verdicts, &face_area, &comps, options);
    laying.verdicts = verdicts;
    let candidates: Vec<Candidate<'_>> = extra.iter().chain(creases).copied().collect();
    let mut verdicts = lay_extra(
        &mut laying,
        &candidates,
        extra.len(),
        &face_area,
        &comps,
        options,
    );
    laying.creases = verdicts.split_off(extra.len());
    laying.extra = verdicts;
    lay_bodies(&mut laying, topo, comp);
    laying
}

/// The size and flatness rules on every proposal: the verdicts, and the parts that pass as
/// (proposal index, 0 for the own part or 1 + outer index, area), smallest first (ties by
/// feature order).
fn judge_proposals(
    proposals: &[Proposal<'_>],
    comps: &Components<'_>,
    options: &LabelOptions,
) -> (Vec<ProposalVerdict>, Vec<(usize, usize, f64)>) {
    let mut verdicts: Vec<ProposalVerdict> = vec![ProposalVerdict::default(); proposals.len()];
    let mut parts: Vec<(usize, usize, f64)> = Vec::new();
    for (r, prop) in proposals.iter().enumerate() {
        let Some(own) = prop.own.as_ref() else {
            continue;
        };
        let ca = comps.area[comps.of(own)];
        let fits = |area: f64, section: f64| {
            area <= options.max_part_fraction * ca
                || (area <= options.large_part_fraction * ca
                    && section <= options.large_part_section * ca)
        };
        if !(fits(own.area, own.section_area) || own.area <= options.max_first_part_fraction * ca) {
            verdicts[r].own.rejected = Some(Reason::TooLarge);
            continue;
        }
        if own.section_compactness < options.min_compactness {
            verdicts[r].own.rejected = Some(Reason::FlatSection);
            continue;
        }
        parts.push((r, 0, own.area));
        verdicts[r].outer = vec![Verdict::default(); prop.outer.len()];
        for (i, o) in prop.outer.iter().enumerate() {
            if !fits(o.area, o.section_area) {
                verdicts[r].outer[i].rejected = Some(Reason::TooLarge);
            } else if o.section_compactness < options.min_compactness {
                verdicts[r].outer[i].rejected = Some(Reason::FlatSection);
            } else {
                parts.push((r, i + 1, o.area));
            }
        }
    }
    parts.sort_by(|a, b| a.2.total_cmp(&b.2).then(a.0.cmp(&b.0)).then(a.1.cmp(&b.1)));
    (verdicts, parts)
}

/// Lays the proposals' `parts` (from [`judge_proposals`]) down, smallest first: a face in
/// several parts belongs to the smallest, a part left with too little of its own merges into
/// the one covering most of it. Numbers the kept parts `1..=n` in feature order (a feature's
/// own part before its outer parts) and records their laid parents.
fn lay_proposals(
    proposals: &[Proposal<'_>],
    parts: Vec<(usize, usize, f64)>,
    verdicts: &mut [ProposalVerdict],
    face_area: &[f64],
    comps: &Components<'_>,
    options: &LabelOptions,
) -> Laying {
    let nf = face_area.len();
    let candidate = |r: usize, outer: usize| -> &Candidate<'_> {
        match outer {
            0 => proposals[r]
                .own
                .as_ref()
                .expect("a laid part has an own part"),
            o => &proposals[r].outer[o - 1],
        }
    };
    // owner[f]: index into `parts` of the smallest part holding f.
    const FREE: u32 = u32::MAX;
    let mut owner = vec![FREE; nf];
    let mut merged_into: Vec<Option<usize>> = vec![None; parts.len()];
    // For the part tree: each laid part's area on its own faces, and the smallest later part
    // that holds most of it.
    let mut own_area = vec![0.0; parts.len()];
    let mut parent_part: Vec<Option<usize>> = vec![None; parts.len()];
    for (pi, &(r, outer, area)) in parts.iter().enumerate() {
        let part = candidate(r, outer);
        let own: f64 = part
            .faces
            .iter()
            .filter(|f| owner[f.to_usize()] == FREE)
            .map(|f| face_area[f.to_usize()])
            .sum();
        let merged = own < options.min_own_fraction * area;
        if merged {
            // Merge: the remaining faces join the part covering most of this one.
            let mut cover: BTreeMap<u32, f64> = BTreeMap::new();
            for f in part.faces {
                let o = owner[f.to_usize()];
                if o != FREE {
                    *cover.entry(o).or_default() += face_area[f.to_usize()];
                }
            }
            let into = cover
                .iter()
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
                .map(|(&o, _)| o as usize);
            if let Some(into) = into {
                let into = resolve(&merged_into, into);
                merged_into[pi] = Some(into);
                for f in part.faces {
                    if owner[f.to_usize()] == FREE {
                        owner[f.to_usize()] = into as u32;
                        own_area[into] += face_area[f.to_usize()];
                    }
                }
            }
            verdict_mut(verdicts, r, outer).rejected = Some(Reason::Merged);
        } else {
            let mut cover: BTreeMap<u32, f64> = BTreeMap::new();
            for f in part.faces {
                let o = owner[f.to_usize()];
                if o == FREE {
                    owner[f.to_usize()] = pi as u32;
                    own_area[pi] += face_area[f.to_usize()];
                } else {
                    *cover.entry(o).or_default() += face_area[f.to_usize()];
                }
            }
            for (o, a) in cover {
                let o = o as usize;
                if parent_part[o].is_none() && a >= 0.5 * own_area[o] {
                    parent_part[o] = Some(pi);
                }
            }
        }
    }
    // Labels 1..=n in feature order among the kept parts; a feature's own part before its
    // outer parts.
    let mut kept: Vec<(usize, usize, usize)> = parts
        .iter()
        .enumerate()
        .filter(|(pi, _)| merged_into[*pi].is_none())
        .map(|(pi, &(r, outer, _))| (r, outer, pi))
        .collect();
    kept.sort();
    let mut label_of_part = vec![0u32; parts.len()];
    // The laid labels' origins (label 0, the first body, is filled in by `lay_bodies`).
    let mut origins: Vec<Option<Origin>> = vec![None];
    let mut next = 1u32;
    for &(r, outer, pi) in &kept {
        // A kept part may have lost every face to smaller ones only if min_own_fraction is 0.
        if !owner.contains(&(pi as u32)) {
            verdict_mut(verdicts, r, outer).rejected = Some(Reason::Merged);
            continue;
        }
        label_of_part[pi] = next;
        verdict_mut(verdicts, r, outer).label = Some(next);
        origins.push(Some(Origin::Proposal {
            index: r,
            outer: outer.checked_sub(1),
        }));
        next += 1;
    }
    // Each part's laid parent: the label of the smallest part holding most of it that kept
    // one, else (resolved in `Laying::finish`) its component's body.
    let mut part_parent: Vec<(u32, Option<u32>, usize)> = Vec::new();
    for &(r, outer, pi) in &kept {
        let l = label_of_part[pi];
        if l == 0 {
            continue;
        }
        let mut q = parent_part[pi];
        while let Some(p) = q {
            if merged_into[p].is_none() && label_of_part[p] != 0 {
                break;
            }
            q = parent_part[p];
        }
        part_parent.push((
            l,
            q.map(|p| label_of_part[p]),
            comps.of(candidate(r, outer)),
        ));
    }
    for (pi, m) in merged_into.iter().enumerate() {
        if let Some(into) = m {
            label_of_part[pi] = label_of_part[*into];
        }
    }
    let labels: Vec<u32> = owner
        .iter()
        .map(|&o| {
            if o == FREE {
                0
            } else {
                label_of_part[o as usize]
            }
        })
        .collect();
    Laying {
        labels,
        next,
        origins,
        part_parent,
        body_of: Vec::new(),
        split_from: Vec::new(),
        verdicts: Vec::new(),
        extra: Vec::new(),
        creases: Vec::new(),
    }
}

/// Lays the parts found without a feature point (`candidates`: the first `num_extra` are
/// [`lay_parts`]' `extra`, the rest its `creases`) on the faces still in a body, smallest
/// first; returns their verdicts in order.
fn lay_extra(
    laying: &mut Laying,
    candidates: &[Candidate<'_>],
    num_extra: usize,
    face_area: &[f64],
    comps: &Components<'_>,
    options: &LabelOptions,
) -> Vec<Verdict> {
    let mut verdicts = vec![Verdict::default(); candidates.len()];
    let mut order: Vec<usize> = (0..candidates.len()).collect();
    order.sort_by(|&a, &b| {
        candidates[a]
            .area
            .total_cmp(&candidates[b].area)
            .then(a.cmp(&b))
    });
    let labels = &mut laying.labels;
    for i in order {
        let p = &candidates[i];
        let c = comps.of(p);
        if p.area > options.max_first_part_fraction * comps.area[c] {
            verdicts[i].rejected = Some(Reason::TooLarge);
            continue;
        }
        if p.section_compactness < options.min_compactness {
            verdicts[i].rejected = Some(Reason::FlatSection);
            continue;
        }
        let free = || p.faces.iter().filter(|f| labels[f.to_usize()] == 0);
        let own: f64 = free().map(|f| face_area[f.to_usize()]).sum();
        if own == 0.0 || p.area - own > options.min_own_fraction * p.area {
            verdicts[i].rejected = Some(Reason::Merged);
            continue;
        }
        let faces: Vec<FaceId> = free().copied().collect();
        let next = laying.next;
        for f in faces {
            labels[f.to_usize()] = next;
        }
        verdicts[i].label = Some(next);
        laying.origins.push(Some(if i < num_extra {
            Origin::Extra(i)
        } else {
            Origin::Crease(i - num_extra)
        }));
        laying.part_parent.push((next, None, c));
        laying.next += 1;
    }
    verdicts
}

/// The bodies: the first component's is label 0, every other component's gets its own label
/// after the parts (module docs).
fn lay_bodies(laying: &mut Laying, topo: &Topology, comp: &[u32]) {
    let (after_bodies, body_of) = label_other_bodies(topo, comp, &mut laying.labels, laying.next);
    let mut other_bodies: Vec<(u32, usize)> = body_of
        .iter()
        .enumerate()
        .filter_map(|(c, l)| l.filter(|&l| l > 0).map(|l| (l, c)))
        .collect();
    other_bodies.sort_unstable();
    for (l, c) in other_bodies {
        debug_assert_eq!(laying.origins.len(), l as usize);
        laying.origins.push(Some(Origin::Body {
            component: c as u32,
        }));
    }
    if let Some(c) = body_of.iter().position(|&l| l == Some(0)) {
        laying.origins[0] = Some(Origin::Body {
            component: c as u32,
        });
    }
    laying.next = after_bodies;
    laying.body_of = body_of;
}

impl Laying {
    /// One label per face, as laid so far.
    pub fn labels(&self) -> &[u32] {
        &self.labels
    }

    /// The number of labels laid so far (`0..num_labels`).
    pub fn num_labels(&self) -> u32 {
        self.next
    }

    /// Splits segments: `split(labels, num_labels)` relabels faces and returns the new label
    /// count (labels it adds are `num_labels..`). Each new label is recorded as split off the
    /// laid label most of its faces had ([`Origin::Axis`]). The facade splits segments along
    /// their own axis here (`meshseg_plane_march::axis_split`).
    pub fn split(&mut self, split: impl FnOnce(&mut Vec<u32>, u32) -> u32) {
        let before = self.labels.clone();
        let first = self.next;
        self.next = split(&mut self.labels, first);
        if self.next <= first {
            return;
        }
        let mut from: Vec<BTreeMap<u32, usize>> =
            vec![BTreeMap::new(); (self.next - first) as usize];
        for (f, &l) in self.labels.iter().enumerate() {
            if l >= first {
                *from[(l - first) as usize].entry(before[f]).or_default() += 1;
            }
        }
        for (k, votes) in from.iter().enumerate() {
            if let Some((&p, _)) = votes.iter().max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0))) {
                self.split_from.push((first + k as u32, p));
            }
        }
    }

    /// The last rules (module docs: fragments, refinement, the body is 0) on the laid labels.
    pub fn finish(self, mesh: &TriMesh, topo: &Topology, options: &LabelOptions) -> Labelling {
        let Laying {
            mut labels,
            mut next,
            mut origins,
            part_parent,
            body_of,
            split_from,
            mut verdicts,
            mut extra,
            mut creases,
        } = self;
        let face_area = mesh.face_areas();
        let mut parents: Vec<Option<u32>> = vec![None; next as usize];
        origins.resize(next as usize, None);
        for (l, p, c) in part_parent {
            parents[l as usize] = p.or(body_of[c]);
        }
        for (l, p) in split_from {
            origins[l as usize] = Some(Origin::Axis { from: p });
            parents[l as usize] = Some(p);
        }
        let laid = Laid {
            labels: labels.clone(),
            origins,
            parents,
        };
        if options.merge_fragments {
            merge_fragments(topo, &face_area, &mut labels);
        }
        if let Some(r) = &options.refine {
            refine_labels(mesh, topo, &mut labels, r);
            if options.merge_fragments {
                merge_fragments(topo, &face_area, &mut labels);
            }
        }
        if !labels.is_empty() && !labels.contains(&0) {
            next = largest_segment_is_zero(
                &mut labels,
                &face_area,
                &mut verdicts,
                &mut [&mut extra[..], &mut creases[..]],
                next,
            );
        }
        tracing::debug!(labels = next, "labels assigned");
        Labelling {
            labels,
            num_labels: next,
            verdicts,
            extra,
            creases,
            laid,
        }
    }
}

/// The verdict on proposal `r`'s own part (`outer == 0`) or its outer part `outer - 1`.
fn verdict_mut(verdicts: &mut [ProposalVerdict], r: usize, outer: usize) -> &mut Verdict {
    match outer {
        0 => &mut verdicts[r].own,
        o => &mut verdicts[r].outer[o - 1],
    }
}

/// The body of every connected component after the first with a body face gets its own
/// label from `next` on, in component order of their lowest face. Returns the next free label
/// and each component's body label (0 for the first; `None` for a component without body
/// faces).
fn label_other_bodies(
    topo: &Topology,
    comp: &[u32],
    labels: &mut [u32],
    mut next: u32,
) -> (u32, Vec<Option<u32>>) {
    let mut body_label: Vec<Option<u32>> = vec![None; topo.num_components()];
    let mut first_body = None;
    for f in 0..labels.len() {
        if labels[f] != 0 {
            continue;
        }
        let c = comp[f] as usize;
        match first_body {
            None => first_body = Some(c),
            Some(b) if b == c => {}
            Some(_) => {
                if body_label[c].is_none() {
                    body_label[c] = Some(next);
                    next += 1;
                }
            }
        }
        if let Some(l) = body_label[c] {
            labels[f] = l;
        }
    }
    if let Some(b) = first_body {
        body_label[b] = Some(0);
    }
    (next, body_label)
}

/// Where the parts cover the whole mesh (no face is left in label 0), the largest segment by
/// area (ties: the lowest label) becomes label 0 and the labels above it move down by one, so
/// that labels stay `0..n` with 0 the body. Updates the labels recorded in `verdicts` and `extra`; returns
/// the new label count.
fn largest_segment_is_zero(
    labels: &mut [u32],
    face_area: &[f64],
    verdicts: &mut [ProposalVerdict],
    extra: &mut [&mut [Verdict]],
    num_labels: u32,
) -> u32 {
    let mut area = vec![0.0; num_labels as usize];
    for (f, &l) in labels.iter().enumerate() {
        area[l as usize] += face_area[f];
    }
    let Some(big) = (0..num_labels).max_by(|&a, &b| {
        area[a as usize]
            .total_cmp(&area[b as usize])
            .then(b.cmp(&a))
    }) else {
        return num_labels;
    };
    let map = |l: u32| match l.cmp(&big) {
        std::cmp::Ordering::Equal => 0,
        std::cmp::Ordering::Greater => l - 1,
        std::cmp::Ordering::Less => l,
    };
    for l in labels.iter_mut() {
        *l = map(*l);
    }
    for v in verdicts.iter_mut() {
        v.own.label = v.own.label.map(map);
        for o in &mut v.outer {
            o.label = o.label.map(map);
        }
    }
    for v in extra.iter_mut().flat_map(|e| e.iter_mut()) {
        v.label = v.label.map(map);
    }
    num_labels - 1
}

/// [`LabelOptions::merge_fragments`]: every edge-connected piece of a label but the label's
/// largest joins the neighbouring label sharing most edges with it, smallest pieces first
/// (ties by lowest face). A piece without a differently labelled neighbour stays.
pub fn merge_fragments(topo: &Topology, face_area: &[f64], labels: &mut [u32]) {
    let nf = labels.len();
    const NONE: u32 = u32::MAX;
    let mut piece = vec![NONE; nf];
    // (label, area, faces)
    let mut pieces: Vec<(u32, f64, Vec<u32>)> = Vec::new();
    let mut stack = Vec::new();
    for start in 0..nf {
        if piece[start] != NONE {
            continue;
        }
        let id = pieces.len() as u32;
        let l = labels[start];
        let mut faces = Vec::new();
        let mut area = 0.0;
        piece[start] = id;
        stack.push(start as u32);
        while let Some(f) = stack.pop() {
            faces.push(f);
            area += face_area[f as usize];
            for g in topo.face_neighbors(FaceId(f)) {
                if g.is_some() && piece[g.to_usize()] == NONE && labels[g.to_usize()] == l {
                    piece[g.to_usize()] = id;
                    stack.push(g.0);
                }
            }
        }
        pieces.push((l, area, faces));
    }
    // The largest piece of each label stays (ties: the piece found first, i.e. lowest face).
    let mut largest: BTreeMap<u32, usize> = BTreeMap::new();
    for (i, p) in pieces.iter().enumerate() {
        let e = largest.entry(p.0).or_insert(i);
        if p.1 > pieces[*e].1 {
            *e = i;
        }
    }
    let mut order: Vec<usize> = (0..pieces.len())
        .filter(|i| largest.get(&pieces[*i].0) != Some(i))
        .collect();
    order.sort_by(|&a, &b| pieces[a].1.total_cmp(&pieces[b].1).then(a.cmp(&b)));
    for i in order {
        let own = labels[pieces[i].2[0] as usize];
        let mut count: BTreeMap<u32, usize> = BTreeMap::new();
        for &f in &pieces[i].2 {
            for g in topo.face_neighbors(FaceId(f)) {
                if g.is_some() && labels[g.to_usize()] != own {
                    *count.entry(labels[g.to_usize()]).or_default() += 1;
                }
            }
        }
        // Most shared edges; ties to the lowest label.
        let Some((&into, _)) = count.iter().max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0))) else {
            continue;
        };
        for &f in &pieces[i].2 {
            labels[f as usize] = into;
        }
    }
}

/// Follows merge links to the part that finally holds the faces.
fn resolve(merged_into: &[Option<usize>], mut p: usize) -> usize {
    while let Some(q) = merged_into[p] {
        p = q;
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_a_body_the_largest_segment_becomes_zero() {
        // Labels 1..=3 cover four faces; label 2 has the most area.
        let mut labels = vec![1, 2, 2, 3];
        let area = [1.0, 1.0, 1.5, 0.5];
        assert_eq!(
            largest_segment_is_zero(&mut labels, &area, &mut [], &mut [], 4),
            3
        );
        assert_eq!(labels, [1, 0, 0, 2]);
        // Equal areas: the lowest label.
        let mut labels = vec![2, 1];
        assert_eq!(
            largest_segment_is_zero(&mut labels, &[1.0, 1.0], &mut [], &mut [], 3),
            2
        );
        assert_eq!(labels, [1, 0]);
    }

    /// A strip of `n` unit squares, two faces each (faces `2i`, `2i + 1` in square `i`).
    fn strip(n: usize) -> TriMesh {
        let mut p = Vec::new();
        for i in 0..=n {
            p.push([i as f64, 0.0, 0.0]);
            p.push([i as f64, 1.0, 0.0]);
        }
        let mut f = Vec::new();
        for i in 0..n as u32 {
            let (a, b, c, d) = (2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
            f.push([a, b, c]);
            f.push([a, c, d]);
        }
        TriMesh::from_arrays(&p, &f).unwrap()
    }

    fn faces(r: std::ops::Range<u32>) -> Vec<FaceId> {
        r.map(FaceId).collect()
    }

    #[test]
    fn extra_parts_are_laid_after_the_proposals_on_free_faces_or_dropped() {
        let mesh = strip(10);
        let topo = Topology::new(&mesh).unwrap();
        fn cand(f: &[FaceId], compactness: f64) -> Candidate<'_> {
            Candidate {
                faces: f,
                area: 0.5 * f.len() as f64,
                section_area: 0.0,
                section_compactness: compactness,
            }
        }
        let (own, free, covered, large, flat) = (
            faces(0..4),
            faces(12..16),
            faces(2..8),
            faces(0..16),
            faces(16..20),
        );
        let proposals = [Proposal {
            own: Some(cand(&own, f64::INFINITY)),
            outer: Vec::new(),
        }];
        let extra = [
            cand(&covered, 1.0),
            cand(&free, 1.0),
            cand(&large, 1.0),
            cand(&flat, 0.1),
        ];
        let options = LabelOptions {
            refine: None,
            merge_fragments: false,
            ..LabelOptions::DEFAULT
        };
        let l = lay_parts(&mesh, &topo, &proposals, &extra, &[], &options)
            .finish(&mesh, &topo, &options);
        assert_eq!(l.verdicts[0].own.label, Some(1));
        // A third of `covered` lies in the proposal's part, more than `min_own_fraction`:
        // dropped, not merged (its free faces stay in the body).
        assert_eq!(l.extra[0].rejected, Some(Reason::Merged));
        assert_eq!(l.extra[0].label, None);
        assert_eq!(l.extra[1].label, Some(2));
        assert_eq!(l.extra[2].rejected, Some(Reason::TooLarge));
        assert_eq!(l.extra[3].rejected, Some(Reason::FlatSection));
        assert_eq!(l.num_labels, 3);
        for f in 0..20 {
            let want = match f {
                0..4 => 1,
                12..16 => 2,
                _ => 0,
            };
            assert_eq!(l.labels[f], want, "face {f}");
        }
        // Without the proposal, `covered` is free: laid after `free` (smallest first).
        let l = lay_parts(&mesh, &topo, &[], &extra, &[], &options).finish(&mesh, &topo, &options);
        assert_eq!(l.extra[1].label, Some(1));
        assert_eq!(l.extra[0].label, Some(2));
    }
}
