//! # ring-parts
//!
//! Salient parts that are attached to the body more than once, like a cup's handle (paper
//! §3.6), and the per-feature cut loop that the `meshseg` facade runs for every feature point.
//!
//! After the first boundary of a feature point's part is found (§3.5), the faces crossed by its
//! contour are removed (sub-step 1) and the geodesic path to the same target feature point is
//! searched again on what is left (sub-step 2). If there is still a path, the plane marches
//! along it from the feature point and cuts again (sub-step 3); this repeats until no path is
//! left. A handle attached at both ends is therefore cut at both ends; an ordinary part is cut
//! once, because its closed contour separates it from the target.
//!
//! The geodesic search is passed in as a closure (`find_path(mesh, topo, from, to)` returning
//! the path's points from `from` to `to`, or `None` when `to` is unreachable), so this crate
//! does not depend on how paths are computed; the facade uses fast marching. It is called
//! only where the faces left still join the feature point to the target (a breadth-first
//! search over the whole mesh's topology): after an ordinary part's cut they do not, and the
//! reduced mesh, its topology and the search are skipped; the labels are the same as with the
//! search always run.
//!
//! ```
//! use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};
//! use meshseg_plane_march::MarchOptions;
//! use meshseg_ring_parts::{Outcome, RingOptions, extract_part};
//!
//! // A marching path of one point is too short to march on.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let path = [mesh.position(VertexId(0))];
//! let mut find = |_: &TriMesh, _: &Topology, _: VertexId, _: VertexId| None;
//! let ex = extract_part(&mesh, &topo, VertexId(0), VertexId(1), &path, &mut find,
//!     &RingOptions::PAPER);
//! assert!(ex.part.is_none());
//! assert_eq!(ex.outcome, Outcome::Skipped(meshseg_plane_march::Skip::PathTooShort));
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```
//!
//! ## Choices where the paper is silent
//! - Cross-sections are always traced on the whole mesh; only the path search runs on the mesh
//!   without the removed faces (tracing on the reduced mesh would make every later contour
//!   open at the holes).
//! - The first-area rule (§4) applies to the first march only.
//! - When a later march finds no boundary, or [`RingOptions::max_cuts`] cuts still leave a
//!   path, the cuts do not separate a part and the feature point gives no part
//!   ([`Outcome::NotSeparated`]).
//! - The part is the faces reachable from the feature point without crossing any of the
//!   contours, plus the crossed faces with most of their area on its side
//!   ([`meshseg_plane_march::cut_part`]).
//!
//! ## Beyond the paper
//! - [`RingOptions::tilt`]: a part cut by one march may have its cut tilted about a point of
//!   its contour, where the part's boundary runs at a slant (see [`tilt_cut`]). Off in
//!   [`RingOptions::PAPER`].
//!
//! ## Dependencies
//! `mesh-core` and `plane-march` (marching and cutting); nothing else.

use meshseg_mesh_core::{DVec3, Topology, TopologyOptions, TriMesh, VertexId};
use meshseg_plane_march::{Cut, March, MarchOptions, Marcher, Part, Skip, cut_part};

pub mod handles;
mod tilt;
pub use tilt::{Tilt, TiltedCut, tilt_cut};

/// Options of [`extract_part`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct RingOptions {
    /// The marching options for every march.
    ///
    /// Default value: [`MarchOptions::DEFAULT`] (in [`RingOptions::PAPER`]:
    /// [`MarchOptions::PAPER`]).
    pub march: MarchOptions,
    /// The most cuts made from one feature point. The paper repeats "until there is no other
    /// path"; this bound only stops pathological inputs (a part attached many times).
    ///
    /// Default value: `6`.
    pub max_cuts: usize,
    /// Whether to search for another path after a cut at all. `false` gives the plain §3.5
    /// method, which cannot cut ring-like parts.
    ///
    /// Default value: `true` (paper §3.6).
    pub rings: bool,
    /// Tilt a part's cut about a point of its contour where that gives a larger part along a
    /// slanted boundary ([`tilt_cut`]; not in the paper), for parts cut by one march.
    ///
    /// Default value: `Some(Tilt::DEFAULT)` (in [`RingOptions::PAPER`]: `None`).
    pub tilt: Option<Tilt>,
}

impl RingOptions {
    /// The paper's method: §3.5 marches, repeated by §3.6.
    pub const PAPER: Self = Self {
        march: MarchOptions::PAPER,
        max_cuts: 6,
        rings: true,
        tilt: None,
    };
    /// The recommended values: the paper's, with [`MarchOptions::DEFAULT`] and tilted cuts.
    pub const DEFAULT: Self = Self {
        march: MarchOptions::DEFAULT,
        tilt: Some(Tilt::DEFAULT),
        ..Self::PAPER
    };

    /// Sets [`Self::max_cuts`].
    pub const fn with_max_cuts(mut self, n: usize) -> Self {
        self.max_cuts = n;
        self
    }
    /// Sets [`Self::rings`].
    pub const fn with_rings(mut self, rings: bool) -> Self {
        self.rings = rings;
        self
    }
}

impl Default for RingOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// How the extraction of one feature point's part ended.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Outcome {
    /// The cuts separate a part from the target.
    Separated,
    /// The first march gave no boundary (first area too large, no `R_k` above `T_c`, path too
    /// short).
    Skipped(Skip),
    /// There were cuts, but a path to the target remained (a later march found no boundary,
    /// or the cut limit was reached).
    NotSeparated,
    /// The feature's side of the cuts holds no face.
    EmptyPart,
}

impl Outcome {
    /// A short lowercase name (`"separated"`, `"no-boundary"`, ...), used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Separated => "separated",
            Outcome::Skipped(s) => s.name(),
            Outcome::NotSeparated => "not-separated",
            Outcome::EmptyPart => "empty-part",
        }
    }
}

/// One march of the loop: the path it followed and what it found.
#[derive(Clone, Debug, PartialEq)]
pub struct PathMarch {
    /// The geodesic path from the feature point (before resampling).
    pub path: Vec<DVec3>,
    /// The planes, sections, ratios and boundary along it.
    pub march: March,
}

/// The result of [`extract_part`].
#[derive(Clone, Debug, PartialEq)]
pub struct Extraction {
    /// Every march made, in order (the first along the given marching path).
    pub marches: Vec<PathMarch>,
    /// The part, when the cuts separate one.
    pub part: Option<Part>,
    /// How the loop ended.
    pub outcome: Outcome,
    /// The tilted cut along which [`Self::part`] was cut, when [`RingOptions::tilt`] turned
    /// the first march's cut (the march's own boundary section is then the cut before the
    /// tilt).
    pub tilt: Option<TiltedCut>,
}

/// Cuts the part of feature point `feature` (§3.5 with the §3.6 loop).
///
/// `path` is the marching path from `feature` towards the target feature point `target`
/// (the straightest geodesic, §3.2). `find_path(mesh, topo, feature, target)` must return a
/// geodesic path from `feature` to `target` on the given (reduced) mesh, or `None` when there
/// is none; it is called after every cut with the mesh minus every face crossed so far (same
/// vertex ids).
pub fn extract_part<F>(
    mesh: &TriMesh,
    topo: &Topology,
    feature: VertexId,
    target: VertexId,
    path: &[DVec3],
    find_path: &mut F,
    options: &RingOptions,
) -> Extraction
where
    F: FnMut(&TriMesh, &Topology, VertexId, VertexId) -> Option<Vec<DVec3>>,
{
    extract_part_in_field(mesh, topo, feature, target, path, None, find_path, options)
}

/// As [`extract_part`], with the geodesic distance field from `feature` on the whole mesh
/// (for the circle normals at the tip, [`meshseg_plane_march::MarchOptions::circle_normals`]); it
/// is used for every march.
#[allow(clippy::too_many_arguments)]
pub fn extract_part_in_field<F>(
    mesh: &TriMesh,
    topo: &Topology,
    feature: VertexId,
    target: VertexId,
    path: &[DVec3],
    field: Option<&[f64]>,
    find_path: &mut F,
    options: &RingOptions,
) -> Extraction
where
    F: FnMut(&TriMesh, &Topology, VertexId, VertexId) -> Option<Vec<DVec3>>,
{
    let mut marcher = Marcher::new(mesh, topo, options.march);
    let mut marches: Vec<PathMarch> = Vec::new();
    let mut removed = vec![false; mesh.num_faces()];
    let mut current: Vec<DVec3> = path.to_vec();
    let mut separated = false;
    for round in 0..options.max_cuts.max(1) {
        let resampled = meshseg_plane_march::resample(&current, marcher.step());
        let march = marcher.march_points_in_field(&resampled, round == 0, field);
        let boundary = march.boundary;
        let skipped = march.skipped;
        marches.push(PathMarch {
            path: std::mem::take(&mut current),
            march,
        });
        let Some(k) = boundary else {
            if round == 0 {
                return Extraction {
                    marches,
                    part: None,
                    outcome: Outcome::Skipped(skipped.unwrap_or(Skip::NoBoundary)),
                    tilt: None,
                };
            }
            break;
        };
        if let Some(s) = &marches[round].march.samples[k].section {
            for f in &s.faces {
                removed[f.to_usize()] = true;
            }
        }
        if !options.rings {
            separated = true;
            break;
        }
        // Sub-step 2: is there still a path to the target without the boundary faces? Where
        // the faces left do not even connect the two, there is none, and the reduced mesh,
        // its topology and the search are not needed (the common case: an ordinary part).
        if !connected_without(mesh, topo, &removed, feature, target) {
            separated = true;
            break;
        }
        let faces: Vec<[u32; 3]> = mesh
            .faces()
            .iter()
            .zip(&removed)
            .filter(|&(_, &r)| !r)
            .map(|(f, _)| *f)
            .collect();
        let next = TriMesh::new(mesh.positions().to_vec(), faces)
            .ok()
            .and_then(|m| {
                let t = Topology::with_options(&m, TopologyOptions::LENIENT).ok()?;
                find_path(&m, &t, feature, target)
            });
        match next {
            Some(p) if p.len() >= 2 => {
                tracing::debug!(round, "another path to the target: marching again");
                current = p;
            }
            _ => {
                separated = true;
                break;
            }
        }
    }
    if !separated {
        return Extraction {
            marches,
            part: None,
            outcome: Outcome::NotSeparated,
            tilt: None,
        };
    }
    let cuts: Vec<Cut<'_>> = marches
        .iter()
        .filter_map(|m| {
            let s = m.march.boundary_sample()?;
            Some(Cut {
                plane: s.plane(),
                section: s.section.as_ref()?,
            })
        })
        .collect();
    let part = cut_part(mesh, topo, feature, &cuts);
    // The cuts must leave the target outside the part (they may not, without the §3.6 loop).
    let holds_target = target.to_usize() < mesh.num_vertices()
        && topo
            .vertex_faces(target)
            .iter()
            .any(|&f| part.mask[f as usize]);
    let (part, outcome) = if holds_target {
        (None, Outcome::NotSeparated)
    } else if part.faces.is_empty() {
        (None, Outcome::EmptyPart)
    } else {
        (Some(part), Outcome::Separated)
    };
    // A part cut by one march may be cut at a slant instead.
    let tilted = match (&part, options.tilt, &cuts[..]) {
        (Some(p), Some(t), [cut]) => tilt_cut(mesh, topo, feature, target, cut, p, &t),
        _ => None,
    };
    let (tilt, part) = match tilted {
        Some((t, p)) => (Some(t), Some(p)),
        None => (None, part),
    };
    Extraction {
        marches,
        part,
        outcome,
        tilt,
    }
}

/// Whether `from` and `to` are joined by a chain of faces not in `removed`, each sharing a
/// vertex with the next (a breadth-first search over `topo`). A path on the mesh without the
/// removed faces needs such a chain. Not `meshseg_plane_march::cut::flood`: that follows shared edges
/// only, and fast marching also passes a vertex where two remaining fans meet.
fn connected_without(
    mesh: &TriMesh,
    topo: &Topology,
    removed: &[bool],
    from: VertexId,
    to: VertexId,
) -> bool {
    let n = mesh.num_vertices();
    if from.to_usize() >= n || to.to_usize() >= n {
        return false;
    }
    if from == to {
        return true;
    }
    let mut seen = vec![false; n];
    seen[from.to_usize()] = true;
    let mut queue = std::collections::VecDeque::from([from.0]);
    while let Some(v) = queue.pop_front() {
        for &f in topo.vertex_faces(VertexId(v)) {
            if removed[f as usize] {
                continue;
            }
            for &w in &mesh.faces()[f as usize] {
                if !seen[w as usize] {
                    if w == to.0 {
                        return true;
                    }
                    seen[w as usize] = true;
                    queue.push_back(w);
                }
            }
        }
    }
    false
}

#[cfg(test)]
mod tests;
