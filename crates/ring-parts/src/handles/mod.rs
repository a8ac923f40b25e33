//! Handles found from the mesh's topology, without a feature point (not in the paper).
//!
//! `meshseg::segment` calls it when `Params::handles` is set (the default preset does;
//! `--without handles` switches it off) and lays its parts after the feature points' parts.
//!
//! The paper's §3.6 loop cuts a ring-like part at both ends, but only when a feature point lies
//! on it: a vase's handle has no corner on the MDS hull, so it is never marched. A handle is a
//! hole of the surface, and the surface says so: a connected component with
//! `V - E + F = 2 - 2g - b` (`b` boundary loops) has `g` handles. [`find_handles`] finds,
//! for each handle, a short loop around it and starts the §3.6 loop there:
//!
//! 1. **Homology.** The boundary loops are capped (one virtual face each), a breadth-first
//!    spanning tree `T` of the vertices and a spanning tree `C` of the faces across the edges
//!    not in `T` are built; the `2g` edges in neither are the generators (tree–cotree,
//!    Eppstein 2003). For each generator a `Z/2` cocycle is solved by peeling `C` from its
//!    leaves, so that the class of any closed edge path is the bit mask of its cocycle values:
//!    zero exactly for the separating loops (those that bound on the capped surface).
//! 2. **Short loops** (Erickson and Whittlesey's greedy homology basis, on a sample of base
//!    points). From [`HandleOptions::seeds`] base points spread by farthest-point sampling,
//!    a shortest-path tree; every edge `(u, w)` outside the tree closes a loop through the
//!    tree paths to `u` and `w`, of class `P(u) ^ P(w) ^ phi(u, w)`. The loops of non-zero
//!    class are taken from the shortest, each where its class is independent of those taken,
//!    up to `2g` of them. Each taken loop is then tightened: from a few of its own vertices,
//!    the shortest loop of the same class through that vertex; the vertex with the shortest
//!    is the handle's start.
//! 3. **The §3.6 loop from the start.** The handle's loop lies around the ring, so the
//!    geodesic path from its start to the vertex farthest from it runs along the ring into the
//!    body: [`extract_part`] marches along it, cuts where the ring meets the body, removes
//!    the boundary faces and marches again along the path that is left (the ring's other
//!    half), and cuts again.
//!
//! The target is the vertex farthest from the start: on a cup or a vase the handle is shorter
//! than the body, so the farthest vertex is on the body and the path leaves the handle at one
//! end; a ring longer than the body it is attached to may keep the target on itself and is
//! then not found.
//!
//! A handle is kept only where its part was cut by at least two marches (a ring attached to
//! the body at two ends): a loop around the body itself (the tube of a torus-like bearing,
//! or a loop through a handle and back across the body) gives a march without a boundary,
//! or one cut that does not separate anything, and no handle. Which parts are then labels
//! (their size, their sections' shape) is the caller's rule, as for every other part.
//!
//! Loops are sampled, not exact: the greedy basis over every vertex as base point is the
//! shortest homology basis; over [`HandleOptions::seeds`] base points a loop may be a little
//! longer than the shortest, which the tightening step corrects where it matters (the start
//! vertex lies on the loop around the ring).
//!
//! ```
//! use meshseg_mesh_core::{Topology, TriMesh};
//! use meshseg_ring_parts::handles::{HandleOptions, component_genus};
//!
//! // A tetrahedron is a sphere: no handle.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! assert_eq!(component_genus(&mesh, &topo), vec![0]);
//! assert_eq!(HandleOptions::DEFAULT.seeds, 24);
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```

use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

use crate::{Extraction, Outcome, RingOptions, extract_part};

mod homology;

use homology::Homology;

/// Loop lengths within this fraction of each other are equal (their difference is rounding,
/// the same loop measured from another of its vertices).
const LENGTH_TIE: f64 = 1e-9;

/// Options of [`find_handles`].
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct HandleOptions {
    /// Base points of the shortest-path trees, per component (farthest-point sampling).
    ///
    /// Default value: `24`.
    pub seeds: usize,
    /// Vertices of each taken loop from which it is tightened.
    ///
    /// Default value: `6`.
    pub tighten: usize,
    /// The most handles tried per component (shortest loops first): a badly made mesh can have
    /// hundreds of tiny tunnels.
    ///
    /// Default value: `8`.
    pub max_handles: usize,
}

impl HandleOptions {
    /// The recommended values.
    pub const DEFAULT: Self = Self {
        seeds: 24,
        tighten: 6,
        max_handles: 8,
    };
}

impl Default for HandleOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A loop around a handle and the §3.6 extraction started from it.
#[derive(Clone, Debug, PartialEq)]
pub struct Handle {
    /// The connected component (of [`Topology::face_components`]).
    pub component: u32,
    /// The loop's vertices, in order (closed: the last joins the first).
    pub cycle: Vec<VertexId>,
    /// The loop's length.
    pub length: f64,
    /// The vertex the marches start from (on the loop).
    pub start: VertexId,
    /// The vertex farthest from `start` on its component, the marches' target.
    pub target: VertexId,
    /// The marches and the part.
    pub extraction: Extraction,
}

impl Handle {
    /// Whether the extraction cut a part at two ends or more (a ring attached to the body
    /// twice): the handles [`find_handles`] returns.
    pub fn is_ring(&self) -> bool {
        self.extraction.outcome == Outcome::Separated
            && self.extraction.part.is_some()
            && self
                .extraction
                .marches
                .iter()
                .filter(|m| m.march.boundary.is_some())
                .count()
                >= 2
    }
}

/// The genus of every connected component (`(2 - chi - b) / 2`, with `b` its boundary loops),
/// in component order; `0` where the count is not that of a surface (non-manifold meshes).
pub fn component_genus(mesh: &TriMesh, topo: &Topology) -> Vec<usize> {
    (0..topo.num_components() as u32)
        .map(|c| Homology::new(mesh, topo, c).map_or(0, |h| h.genus))
        .collect()
}

/// Finds the handles of every component with genus above 0 and cuts each at both ends (see
/// the module docs). `find_path(mesh, topo, from, to)` is [`extract_part`]'s path search; it
/// is also asked for the first path, from a handle's start to its target on the whole mesh.
/// Returns the handles whose extraction is a ring ([`Handle::is_ring`]), by component, then
/// by loop length.
pub fn find_handles<F>(
    mesh: &TriMesh,
    topo: &Topology,
    find_path: &mut F,
    ring: &RingOptions,
    options: &HandleOptions,
) -> Vec<Handle>
where
    F: FnMut(&TriMesh, &Topology, VertexId, VertexId) -> Option<Vec<DVec3>>,
{
    let mut out = Vec::new();
    for c in 0..topo.num_components() as u32 {
        let Some(h) = Homology::new(mesh, topo, c) else {
            continue;
        };
        if h.genus == 0 {
            continue;
        }
        let loops = h.short_loops(mesh, topo, options);
        tracing::debug!(
            component = c,
            genus = h.genus,
            loops = loops.len(),
            "handle loops"
        );
        let first = out.len();
        for l in loops {
            // Two loops of a basis can go round the same handle (around it, and along it
            // and back across the body): one part per handle.
            let covered = out[first..].iter().any(|h: &Handle| {
                h.extraction.part.as_ref().is_some_and(|p| {
                    topo.vertex_faces(l.start)
                        .iter()
                        .any(|&f| p.mask[f as usize])
                })
            });
            if covered {
                continue;
            }
            let Some(path) = find_path(mesh, topo, l.start, l.target) else {
                continue;
            };
            if path.len() < 2 {
                continue;
            }
            let extraction = extract_part(mesh, topo, l.start, l.target, &path, find_path, ring);
            let handle = Handle {
                component: c,
                cycle: l.cycle,
                length: l.length,
                start: l.start,
                target: l.target,
                extraction,
            };
            tracing::debug!(
                component = c,
                start = handle.start.0,
                length = handle.length,
                outcome = handle.extraction.outcome.name(),
                marches = handle.extraction.marches.len(),
                ring = handle.is_ring(),
                "handle"
            );
            if handle.is_ring() {
                out.push(handle);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::homology::NONE;
    use super::*;
    use std::f64::consts::{PI, TAU};

    /// A torus (major radius 3) with tube radius `r(theta)`; `rings` rings, `seg` vertices
    /// around the tube; faces `2 * (ring * seg + j)` and the next.
    fn torus(rings: usize, seg: usize, r: impl Fn(f64) -> f64) -> TriMesh {
        let mut p = Vec::new();
        for i in 0..rings {
            let th = TAU * i as f64 / rings as f64;
            let wrapped = if th > PI { th - TAU } else { th };
            let r = r(wrapped);
            for j in 0..seg {
                let ph = TAU * j as f64 / seg as f64;
                let rr = 3.0 + r * ph.cos();
                p.push(DVec3::new(rr * th.cos(), rr * th.sin(), r * ph.sin()));
            }
        }
        let id = |i: usize, j: usize| ((i % rings) * seg + j % seg) as u32;
        let mut f = Vec::new();
        for i in 0..rings {
            for j in 0..seg {
                f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        TriMesh::new(p, f).unwrap()
    }

    /// An open tube (a cylinder without caps): genus 0 with two boundary loops.
    fn tube(rings: usize, seg: usize) -> TriMesh {
        let mut p = Vec::new();
        for i in 0..rings {
            for j in 0..seg {
                let ph = TAU * j as f64 / seg as f64;
                p.push(DVec3::new(ph.cos(), ph.sin(), i as f64 * 0.3));
            }
        }
        let id = |i: usize, j: usize| (i * seg + j % seg) as u32;
        let mut f = Vec::new();
        for i in 0..rings - 1 {
            for j in 0..seg {
                f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        TriMesh::new(p, f).unwrap()
    }

    /// Shortest edge path from `from` to `to`, as positions from `from`.
    fn edge_path(m: &TriMesh, t: &Topology, from: VertexId, to: VertexId) -> Option<Vec<DVec3>> {
        let h = Homology {
            component: 0,
            genus: 0,
            phi: vec![0; t.num_edges()],
            inside: vec![true; m.num_vertices()],
        };
        let tree = h.tree(m, t, from.0);
        if !tree.dist[to.to_usize()].is_finite() {
            return None;
        }
        let mut v = to.0;
        let mut out = vec![m.positions()[v as usize]];
        while tree.parent[v as usize] != NONE {
            let [a, b] = t.edges()[tree.parent[v as usize] as usize];
            v = if a == v { b } else { a };
            out.push(m.positions()[v as usize]);
        }
        out.reverse();
        Some(out)
    }

    fn handles(m: &TriMesh) -> Vec<Handle> {
        let t = Topology::new(m).unwrap();
        let mut find = |m: &TriMesh, t: &Topology, a, b| edge_path(m, t, a, b);
        find_handles(
            m,
            &t,
            &mut find,
            &RingOptions::PAPER,
            &HandleOptions::DEFAULT,
        )
    }

    #[test]
    fn genus_from_the_euler_characteristic_and_the_boundary() {
        let donut = torus(24, 8, |_| 1.0);
        let t = Topology::new(&donut).unwrap();
        assert_eq!(component_genus(&donut, &t), vec![1]);
        let open = tube(6, 8);
        let t = Topology::new(&open).unwrap();
        assert_eq!(t.boundary_loops().len(), 2);
        assert_eq!(component_genus(&open, &t), vec![0]);
        // Two tori side by side: one handle each.
        let (mut p, mut f) = donut.clone().into_parts();
        let n = p.len() as u32;
        p.extend(
            donut
                .positions()
                .iter()
                .map(|&q| q + DVec3::new(10.0, 0.0, 0.0)),
        );
        f.extend(donut.faces().iter().map(|tri| tri.map(|v| v + n)));
        let two = TriMesh::new(p, f).unwrap();
        let t = Topology::new(&two).unwrap();
        assert_eq!(component_genus(&two, &t), vec![1, 1]);
        // A sphere-like tube has no handle to find.
        assert!(handles(&open).is_empty());
    }

    #[test]
    fn the_loop_around_a_torus_tube_is_shortest_and_non_separating() {
        let donut = torus(48, 12, |_| 0.5);
        let t = Topology::new(&donut).unwrap();
        let h = Homology::new(&donut, &t, 0).unwrap();
        assert_eq!(h.genus, 1);
        let loops = h.short_loops(&donut, &t, &HandleOptions::DEFAULT);
        assert_eq!(loops.len(), 2, "a basis of the torus' first homology");
        // The first is a meridian: about 2 pi 0.5 long, all its vertices on one ring.
        assert!(loops[0].length < TAU * 0.5 * 1.05, "{}", loops[0].length);
        let ring = |v: VertexId| v.to_usize() / 12;
        assert!(
            loops[0]
                .cycle
                .iter()
                .all(|&v| ring(v) == ring(loops[0].start))
        );
        assert_eq!(loops[0].cycle.len(), 12);
        // The second goes round the hole: at least 2 pi (3 - 0.5) long.
        assert!(loops[1].length > TAU * 2.5 * 0.95, "{}", loops[1].length);
    }

    #[test]
    fn a_thin_ring_on_a_thick_body_is_cut_at_both_ends() {
        let (rings, seg) = (96, 24);
        // The body takes |theta| <= 2.2; the handle is the thin arc beyond (as on a cup, the
        // handle is shorter than the body).
        let m = torus(rings, seg, |th| if th.abs() <= 2.2 { 1.5 } else { 0.3 });
        let found = handles(&m);
        assert_eq!(found.len(), 1, "one handle");
        let part = found[0].extraction.part.as_ref().unwrap();
        for f in 0..m.num_faces() {
            let ring = f / (2 * seg);
            let th = TAU * (ring as f64 + 0.5) / rings as f64;
            let wrapped = if th > PI { th - TAU } else { th };
            if wrapped.abs() < 2.2 {
                assert!(!part.mask[f], "body face {f} (ring {ring}) in the handle");
            } else if wrapped.abs() > 2.6 {
                assert!(part.mask[f], "handle face {f} (ring {ring}) not in it");
            }
        }
    }

    #[test]
    fn a_torus_like_body_has_no_handle_to_cut() {
        // A bearing's ring: the ring is the body, its tube the same all round.
        let m = torus(96, 24, |_| 0.6);
        let t = Topology::new(&m).unwrap();
        assert_eq!(component_genus(&m, &t), vec![1]);
        assert!(handles(&m).is_empty());
    }

    #[test]
    fn the_mug_fixture_handle_is_found_without_a_feature_point() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
        let m = meshseg_mesh_core::io::read_mesh(format!("{dir}mug.off")).unwrap();
        let truth =
            meshseg_mesh_core::read_seg(format!("{dir}mug.seg"), Some(m.num_faces())).unwrap();
        let t = Topology::new(&m).unwrap();
        assert_eq!(component_genus(&m, &t), vec![1]);
        let found = handles(&m);
        assert_eq!(found.len(), 1);
        let part = found[0].extraction.part.as_ref().unwrap();
        // The part agrees with the fixture's handle label on most of the mesh's area.
        let area = m.face_areas();
        let handle_label = {
            let mut a = std::collections::BTreeMap::<u32, f64>::new();
            for f in &part.faces {
                *a.entry(truth[f.to_usize()]).or_default() += area[f.to_usize()];
            }
            *a.iter().max_by(|x, y| x.1.total_cmp(y.1)).unwrap().0
        };
        assert_ne!(handle_label, 0, "the part is the handle, not the body");
        let wrong: f64 = (0..m.num_faces())
            .filter(|&f| part.mask[f] != (truth[f] == handle_label))
            .map(|f| area[f])
            .sum();
        assert!(
            wrong < 0.05 * m.total_area(),
            "{wrong} of {}",
            m.total_area()
        );
    }
}
