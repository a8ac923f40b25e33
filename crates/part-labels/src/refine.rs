//! Boundary refinement: a planar cut moved onto the concave crease next to it.
//!
//! The marching plane cuts where the section starts to grow, perpendicular to the part's
//! axis. Where a part meets the body the surface usually folds along a concave crease, and
//! people cut there (the minima rule of part perception): along a slanted arm the crease is
//! slanted too, at a hip it climbs the sides, so the plane misses part of it. This is not in
//! the paper.
//!
//! [`refine_labels`] takes every boundary between two labels and lets the faces within a band
//! around it change sides so that the boundary runs where cutting is cheapest, by a minimum
//! cut on the faces' dual graph (as in Katz and Tal's fuzzy-cut decomposition, 2003):
//!
//! - Every edge between two faces of the pair costs its length times
//!   `1 / (1 + d / mean(d))`, where `d = eta * (1 - cos(angle between the face normals))` and
//!   `eta` is 1 on a concave edge and [`Refine::convex`] on a convex one; `mean(d)` is over the
//!   band. Concave creases are cheap, flat and convex surface dear. The normals are those of
//!   the mesh smoothed at [`Refine::smoothing`] (Taubin's lambda|mu smoothing of the vertex
//!   positions, at a scale of a fixed fraction of the model's size): on a noisy mesh the raw
//!   normals make the noise's edges as concave as the crease's.
//! - The band is the faces of the two labels within a geodesic distance (along face
//!   centroids) of the boundary: [`Refine::band`] times the boundary's radius (its length
//!   over `2 pi`) on the side of smaller area (the part), [`Refine::body_band`] times it on
//!   the larger side (the body). The marching plane cuts where the sections start to widen,
//!   so the crease is on the body's side. Faces outside the band keep their label: they are
//!   the flow's source and sink.
//! - The maximum flow is Boykov and Kolmogorov's algorithm (this crate's own, see the crate
//!   docs); the faces reachable from the source in the residual graph take the part's label.
//!
//! Since the old boundary is one of the cuts considered, the new one is never dearer (with
//! [`Refine::stay`], a cost for every face that changes sides, counted in). A pair
//! is left as it is when either side has no face outside the band (a part too small for its
//! band) or the area changing sides is more than [`Refine::max_change`] of the lower label's
//! area (the flow's source; against the body, label 0, that is the body). At the default 1 it
//! only stops a refinement that would move more area than the whole lower label holds.

use crate::maxflow::Network;
use meshseg_mesh_core::{FaceId, Topology, TriMesh};
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::{BTreeSet, BinaryHeap};

/// Options of [`refine_labels`].
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Refine {
    /// The band's half width, as a fraction of the boundary's radius (its length over
    /// `2 pi`).
    ///
    /// On the side of the boundary with the smaller area (the part).
    ///
    /// Default value: `0.5`.
    pub band: f64,
    /// The band's half width on the side with the larger area (the body), as a fraction of
    /// the boundary's radius.
    ///
    /// Default value: `1.25`.
    pub body_band: f64,
    /// The weight of a convex edge's angle relative to a concave one's (Katz and Tal's `eta`).
    ///
    /// Default value: `0.1`.
    pub convex: f64,
    /// A refinement that moves more than this fraction of the lower label's area to the
    /// other side is not taken (see the module docs).
    ///
    /// Default value: `1.0`.
    pub max_change: f64,
    /// Each face of the band pays `stay * sqrt(2 * its area)` (about its edge length times
    /// `stay`) for changing sides, so that where all cuts cost the same (along a plain tube)
    /// the boundary stays where it was instead of moving to the end of the band.
    ///
    /// Default value: `0`.
    pub stay: f64,
    /// The scale, as a fraction of the square root of the mesh's area, at which the vertex
    /// positions are smoothed before the face normals (and so the edge angles) are taken:
    /// Taubin's lambda|mu smoothing, `(smoothing * sqrt(area) / mean edge length)^2` passes
    /// (rounded, at most 64). Noise of the size of an edge otherwise makes every edge look
    /// like a crease. `0` takes the mesh's own normals.
    ///
    /// Default value: `0.03`.
    pub smoothing: f64,
}

impl Refine {
    /// The recommended values (the paper has no refinement).
    pub const DEFAULT: Self = Self {
        band: 0.5,
        body_band: 1.25,
        convex: 0.1,
        max_change: 1.0,
        stay: 0.0,
        smoothing: 0.03,
    };

    /// Sets [`Self::band`].
    pub const fn with_band(mut self, band: f64) -> Self {
        self.band = band;
        self
    }
    /// Sets [`Self::body_band`].
    pub const fn with_body_band(mut self, body_band: f64) -> Self {
        self.body_band = body_band;
        self
    }
    /// Sets [`Self::smoothing`].
    pub const fn with_smoothing(mut self, smoothing: f64) -> Self {
        self.smoothing = smoothing;
        self
    }
}

impl Default for Refine {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Refines every boundary between two labels (see the module docs), pair by pair in
/// ascending order of the two labels. The lower label is the flow's source; among cuts of
/// equal cost the one nearest the source is taken, so along a plain tube (with
/// [`Refine::stay`] 0) the higher label (for the body, label 0, a part) takes the band.
/// Returns how many boundaries changed; labels that are not one per face are left alone
/// (0).
pub fn refine_labels(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &mut [u32],
    options: &Refine,
) -> usize {
    if labels.is_empty() || labels.len() != mesh.num_faces() {
        return 0;
    }
    let normals = smoothed_normals(mesh, topo, options.smoothing);
    let centroids = mesh.face_centroids();
    let areas = mesh.face_areas();
    // The label pairs that touch.
    let mut pairs: BTreeSet<(u32, u32)> = BTreeSet::new();
    for e in 0..topo.num_edges() {
        let [f, g] = topo.edge_faces_raw()[e];
        if f == u32::MAX || g == u32::MAX {
            continue;
        }
        let (a, b) = (labels[f as usize], labels[g as usize]);
        if a != b {
            pairs.insert((a.min(b), a.max(b)));
        }
    }
    let mut changed = 0;
    let mut scratch = Scratch::new(labels.len());
    for (l, m) in pairs {
        let refined = refine_pair(
            mesh,
            topo,
            labels,
            (l, m),
            &normals,
            &centroids,
            &areas,
            options,
            &mut scratch,
        );
        scratch.reset();
        if refined {
            changed += 1;
        }
    }
    changed
}

/// Per-face working arrays of [`refine_pair`], kept from pair to pair: each pair touches
/// only its band, and [`Scratch::reset`] clears what it touched.
struct Scratch {
    /// Distance from the boundary along face centroids; `INFINITY` when not reached.
    dist: Vec<f64>,
    /// The faces whose `dist` is set.
    reached: Vec<u32>,
    /// A band face's index in the (ascending) band; `u32::MAX` outside the band.
    index: Vec<u32>,
    /// The band's faces.
    band: Vec<u32>,
}

impl Scratch {
    fn new(num_faces: usize) -> Self {
        Self {
            dist: vec![f64::INFINITY; num_faces],
            reached: Vec::new(),
            index: vec![u32::MAX; num_faces],
            band: Vec::new(),
        }
    }

    fn reset(&mut self) {
        for &f in &self.reached {
            self.dist[f as usize] = f64::INFINITY;
        }
        for &f in &self.band {
            self.index[f as usize] = u32::MAX;
        }
        self.reached.clear();
        self.band.clear();
    }
}

/// A face in the Dijkstra queue (smallest distance first, then lowest face).
#[derive(Copy, Clone, PartialEq)]
struct Queued(f64, u32);
impl Eq for Queued {}
impl Ord for Queued {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for Queued {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

#[allow(clippy::too_many_arguments)]
fn refine_pair(
    mesh: &TriMesh,
    topo: &Topology,
    labels: &mut [u32],
    (l, m): (u32, u32),
    normals: &[meshseg_mesh_core::DVec3],
    centroids: &[meshseg_mesh_core::DVec3],
    areas: &[f64],
    options: &Refine,
    scratch: &mut Scratch,
) -> bool {
    let Scratch {
        dist,
        reached,
        index,
        band,
    } = scratch;
    let in_pair = |f: u32| f != u32::MAX && (labels[f as usize] == l || labels[f as usize] == m);
    let edge_len = |e: usize| {
        let [a, b] = topo.edges()[e];
        (mesh.position(meshseg_mesh_core::VertexId(a))
            - mesh.position(meshseg_mesh_core::VertexId(b)))
        .length()
    };
    // The boundary: its faces (distance 0) and length.
    let mut length = 0.0;
    let mut heap = BinaryHeap::new();
    for (e, &[f, g]) in topo.edge_faces_raw().iter().enumerate() {
        if !in_pair(f) || !in_pair(g) || labels[f as usize] == labels[g as usize] {
            continue;
        }
        length += edge_len(e);
        for x in [f, g] {
            if dist[x as usize] == f64::INFINITY {
                dist[x as usize] = 0.0;
                reached.push(x);
                heap.push(Queued(0.0, x));
            }
        }
    }
    if length <= 0.0 {
        return false;
    }
    // The band: faces of the pair within the side's width of the boundary.
    let radius = length / std::f64::consts::TAU;
    let (mut area_l, mut area_m) = (0.0, 0.0);
    for f in 0..labels.len() {
        if labels[f] == l {
            area_l += areas[f];
        } else if labels[f] == m {
            area_m += areas[f];
        }
    }
    let body = if area_l >= area_m { l } else { m };
    let width = |f: usize| {
        radius
            * if labels[f] == body {
                options.body_band
            } else {
                options.band
            }
    };
    // `index` marks the band's faces while it grows (any value but `u32::MAX`), then holds
    // their indices in the ascending band.
    while let Some(Queued(d, f)) = heap.pop() {
        if d > dist[f as usize] || index[f as usize] != u32::MAX {
            continue;
        }
        index[f as usize] = 0;
        band.push(f);
        for g in topo.face_neighbors(FaceId(f)) {
            if !in_pair(g.0) {
                continue;
            }
            let nd = d + (centroids[f as usize] - centroids[g.to_usize()]).length();
            // `nd` is finite here, so `nd < INFINITY` stands for "not reached yet".
            if nd <= width(g.to_usize()) && nd < dist[g.to_usize()] {
                if dist[g.to_usize()] == f64::INFINITY {
                    reached.push(g.0);
                }
                dist[g.to_usize()] = nd;
                heap.push(Queued(nd, g.0));
            }
        }
    }
    band.sort_unstable();
    for (i, &f) in band.iter().enumerate() {
        index[f as usize] = i as u32;
    }
    let band: &[u32] = band;
    let index: &[u32] = index;
    // Edge angles: d = eta (1 - cos) per dual edge touching the band.
    let angular = |f: u32, g: u32| {
        let (nf, ng) = (normals[f as usize], normals[g as usize]);
        let cos = nf.dot(ng).clamp(-1.0, 1.0);
        let concave = (centroids[g as usize] - centroids[f as usize]).dot(nf) > 0.0;
        let eta = if concave { 1.0 } else { options.convex };
        eta * (1.0 - cos)
    };
    // (from, to, length, d): to is a band index, or `source` / `sink`.
    let (source, sink) = (band.len(), band.len() + 1);
    let mut arcs: Vec<(usize, usize, f64, f64)> = Vec::new();
    let (mut to_source, mut to_sink) = (false, false);
    for (i, &f) in band.iter().enumerate() {
        for (k, g) in topo.face_neighbors(FaceId(f)).into_iter().enumerate() {
            if !in_pair(g.0) {
                continue;
            }
            let e = topo.face_edges(FaceId(f))[k].to_usize();
            let (len, d) = (edge_len(e), angular(f, g.0));
            match index[g.to_usize()] {
                j if j != u32::MAX && i < j as usize => arcs.push((i, j as usize, len, d)),
                j if j != u32::MAX => {}
                _ if labels[g.to_usize()] == l => {
                    to_source = true;
                    arcs.push((source, i, len, d));
                }
                _ => {
                    to_sink = true;
                    arcs.push((i, sink, len, d));
                }
            }
        }
    }
    if !to_source || !to_sink {
        return false;
    }
    let mean_d = arcs.iter().map(|a| a.3).sum::<f64>() / arcs.len() as f64;
    let cost = |len: f64, d: f64| {
        if mean_d > 0.0 {
            len / (1.0 + d / mean_d)
        } else {
            len
        }
    };
    let mut network = Network::new(band.len() + 2);
    // Staying costs nothing, changing sides `stay * sqrt(2 area)`.
    if options.stay > 0.0 {
        for (i, &f) in band.iter().enumerate() {
            let c = options.stay * (2.0 * areas[f as usize]).sqrt();
            if c > 0.0 {
                if labels[f as usize] == l {
                    network.add(source, i, c, 0.0);
                } else {
                    network.add(i, sink, c, 0.0);
                }
            }
        }
    }
    for &(a, b, len, d) in &arcs {
        let c = cost(len, d);
        let back = if a != source && b != sink { c } else { 0.0 };
        network.add(a, b, c, back);
    }
    let reached = network.min_cut_source_side(source, sink);
    // How much area changes sides: what label `l` gains (the other label loses as much).
    let gained: f64 = band
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let a = areas[f as usize];
            match (reached[i], labels[f as usize] == l) {
                (true, false) => a,
                (false, true) => -a,
                _ => 0.0,
            }
        })
        .sum();
    if gained.abs() > options.max_change * area_l {
        return false;
    }
    let mut any = false;
    for (i, &f) in band.iter().enumerate() {
        let new = if reached[i] { l } else { m };
        if labels[f as usize] != new {
            labels[f as usize] = new;
            any = true;
        }
    }
    any
}

/// The face normals after Taubin smoothing at `smoothing` times the square root of the
/// mesh's area (see [`Refine::smoothing`], [`meshseg_mesh_core::smooth`]).
fn smoothed_normals(
    mesh: &TriMesh,
    topo: &Topology,
    smoothing: f64,
) -> Vec<meshseg_mesh_core::DVec3> {
    match meshseg_mesh_core::smooth::smoothed(mesh, topo, smoothing) {
        Some(smooth) => (0..smooth.num_faces())
            .into_par_iter()
            .with_min_len(4096)
            .map(|f| smooth.face_normal(FaceId::new(f)))
            .collect(),
        None => mesh.face_normals(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_meshes::shapes::revolve;

    #[test]
    fn a_cut_near_a_crease_moves_onto_it() {
        // A wide drum (r = 1, z 0..1) with a thin arm (r = 0.3) standing on its top: a
        // concave crease where the arm meets the drum's top at z = 1.
        let mut profile = vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.65, 1.0), (0.3, 1.0)];
        profile.extend((1..=20).map(|k| (0.3, 1.0 + 0.1 * k as f64)));
        profile.push((0.0, 3.0));
        let mesh = revolve(&profile, 32);
        let topo = Topology::new(&mesh).unwrap();
        let on_arm: Vec<bool> = (0..mesh.num_faces())
            .map(|f| {
                let c = mesh.face_centroid(FaceId::new(f));
                c.z > 1.0 + 1e-9
            })
            .collect();
        // The planar cut one ring (0.1) above the crease; the band reaches 0.15 up the arm
        // and 0.3 towards the drum.
        let mut labels: Vec<u32> = (0..mesh.num_faces())
            .map(|f| u32::from(mesh.face_centroid(FaceId::new(f)).z > 1.1))
            .collect();
        let wrong_before = (0..labels.len())
            .filter(|&f| (labels[f] == 1) != on_arm[f])
            .count();
        assert_eq!(wrong_before, 64, "one ring of the arm on the drum's side");
        let changed = refine_labels(&mesh, &topo, &mut labels, &Refine::DEFAULT);
        assert_eq!(changed, 1);
        for f in 0..labels.len() {
            assert_eq!(labels[f] == 1, on_arm[f], "face {f}");
        }
        // From the other side too: the cut one ring down on the drum's top (r 0.65).
        let mut labels: Vec<u32> = (0..mesh.num_faces())
            .map(|f| {
                let c = mesh.face_centroid(FaceId::new(f));
                u32::from(c.z > 1.0 + 1e-9 || c.truncate().length() < 0.6)
            })
            .collect();
        refine_labels(&mesh, &topo, &mut labels, &Refine::DEFAULT);
        for f in 0..labels.len() {
            assert_eq!(labels[f] == 1, on_arm[f], "face {f}");
        }
        // Refining again changes nothing.
        assert_eq!(
            refine_labels(&mesh, &topo, &mut labels, &Refine::DEFAULT),
            0
        );
    }

    #[test]
    fn small_parts_and_single_labels_are_left_alone() {
        let mut profile = vec![(0.0, 0.0)];
        profile.extend((0..=10).map(|k| (0.5, 0.2 * k as f64)));
        profile.push((0.0, 2.0));
        let mesh = revolve(&profile, 16);
        let topo = Topology::new(&mesh).unwrap();
        // One label: nothing to refine.
        let mut labels = vec![0u32; mesh.num_faces()];
        assert_eq!(
            refine_labels(&mesh, &topo, &mut labels, &Refine::DEFAULT),
            0
        );
        assert!(labels.iter().all(|&l| l == 0));
        // A one-face part: its band covers it, so it stays as it is.
        labels[5] = 1;
        let before = labels.clone();
        assert_eq!(
            refine_labels(&mesh, &topo, &mut labels, &Refine::DEFAULT),
            0
        );
        assert_eq!(labels, before);
        assert_eq!(refine_labels(&mesh, &topo, &mut [], &Refine::DEFAULT), 0);
        // Labels that are not one per face: left alone, no panic.
        let mut short = vec![0u32, 1, 1];
        assert_eq!(refine_labels(&mesh, &topo, &mut short, &Refine::DEFAULT), 0);
        assert_eq!(short, [0, 1, 1]);
    }

    #[test]
    fn smoothing_finds_a_crease_under_noise() {
        // A drum with an arm on its top, joined by a fillet, every vertex moved along its
        // normal by up to a fifth of the edge length (a fixed sequence). The crease is the
        // fillet's middle (z = 1.06); the cut starts two rings up the arm.
        let mut profile = vec![(0.0, 0.0), (1.0, 0.0)];
        profile.extend((1..=10).map(|k| (1.0, 0.1 * k as f64)));
        profile.extend((1..=5).map(|k| (1.0 - 0.1 * k as f64, 1.0)));
        // A fillet of radius 0.2 (centre (0.5, 1.2)) from the drum's top to the arm.
        profile.extend((1..=6).map(|k| {
            let a = std::f64::consts::FRAC_PI_2 * k as f64 / 6.0;
            (0.5 - 0.2 * a.sin(), 1.2 - 0.2 * a.cos())
        }));
        profile.extend((1..=28).map(|k| (0.3, 1.2 + 0.05 * k as f64)));
        profile.push((0.0, 2.6));
        const NOISE: f64 = 0.01; // edges are about 0.05 long
        let clean = revolve(&profile, 48);
        let topo = Topology::new(&clean).unwrap();
        let normals = clean.vertex_normals();
        let mut state = 12345u64;
        let mut positions = clean.positions().to_vec();
        for (p, n) in positions.iter_mut().zip(&normals) {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            *p += n.normalize_or_zero() * (2.0 * u - 1.0) * NOISE;
        }
        let mesh = TriMesh::new(positions, clean.faces().to_vec()).unwrap();
        let on_arm: Vec<bool> = (0..mesh.num_faces())
            .map(|f| clean.face_centroid(FaceId::new(f)).z > 1.06)
            .collect();
        let wrong = |smoothing: f64| {
            let mut labels: Vec<u32> = (0..mesh.num_faces())
                .map(|f| u32::from(clean.face_centroid(FaceId::new(f)).z > 1.3))
                .collect();
            refine_labels(
                &mesh,
                &topo,
                &mut labels,
                &Refine::DEFAULT.with_smoothing(smoothing),
            );
            (0..labels.len())
                .filter(|&f| (labels[f] == 1) != on_arm[f])
                .count()
        };
        // With the mesh's own normals the noise's edges look as concave as the crease's (129
        // faces on the wrong side); with the smoothed ones the cut lands in
        // the rings next to the crease (96 faces to a ring): none with the body band 1, 54
        // with the default 1.25, which lets the part take faces of the fillet's lower half.
        let (raw, smoothed) = (wrong(0.0), wrong(Refine::DEFAULT.smoothing));
        assert!(smoothed <= 64, "{smoothed} faces on the wrong side");
        assert!(2 * smoothed < raw, "smoothed {smoothed}, raw {raw}");
    }
}
