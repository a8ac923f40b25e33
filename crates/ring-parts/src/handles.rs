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

use std::cmp::Ordering;
use std::collections::{BinaryHeap, VecDeque};

use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

use crate::{Extraction, Outcome, RingOptions, extract_part};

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

/// A loop of [`Homology::short_loops`].
struct Loop {
    cycle: Vec<VertexId>,
    length: f64,
    start: VertexId,
    target: VertexId,
}

/// The `Z/2` cohomology of one component (step 1 of the module docs).
struct Homology {
    component: u32,
    genus: usize,
    /// Per edge: the cocycle values, one bit per generator (at most 64 generators).
    phi: Vec<u64>,
    /// Per vertex: whether it belongs to the component.
    inside: Vec<bool>,
}

const NONE: u32 = u32::MAX;

impl Homology {
    /// `None` where the component is not a surface the construction applies to (a
    /// non-manifold edge, a boundary loop whose steps are no edges).
    fn new(mesh: &TriMesh, topo: &Topology, component: u32) -> Option<Self> {
        let comp = topo.face_components();
        let nv = mesh.num_vertices();
        let ne = topo.num_edges();
        let faces: Vec<u32> = (0..mesh.num_faces() as u32)
            .filter(|&f| comp[f as usize] == component)
            .collect();
        let mut inside = vec![false; nv];
        for &f in &faces {
            for &v in &mesh.faces()[f as usize] {
                inside[v as usize] = true;
            }
        }
        if topo
            .non_manifold_edges()
            .iter()
            .any(|e| topo.edge_vertices(*e).iter().any(|v| inside[v.to_usize()]))
        {
            return None;
        }
        let ef = topo.edge_faces_raw();
        let fe = topo.face_edges_raw();
        let edge_in = |e: usize| comp[ef[e][0] as usize] == component;
        // Caps: one virtual node per boundary loop of this component, after the faces.
        let mut cap_of_edge = vec![NONE; ne];
        let mut caps: Vec<Vec<u32>> = Vec::new();
        for lp in topo.boundary_loops() {
            if lp.is_empty() || !inside[lp[0].to_usize()] {
                continue;
            }
            let mut edges = Vec::with_capacity(lp.len());
            for i in 0..lp.len() {
                let e = topo.find_edge(lp[i], lp[(i + 1) % lp.len()])?;
                if !topo.is_boundary_edge(e) || !edge_in(e.to_usize()) {
                    return None;
                }
                edges.push(e.0);
            }
            for &e in &edges {
                cap_of_edge[e as usize] = caps.len() as u32;
            }
            caps.push(edges);
        }
        // Dual node ids: local face index, then caps.
        let mut local = vec![NONE; mesh.num_faces()];
        for (i, &f) in faces.iter().enumerate() {
            local[f as usize] = i as u32;
        }
        let nodes = faces.len() + caps.len();
        let other_nodes = |e: usize| -> Option<[u32; 2]> {
            let [a, b] = ef[e];
            let na = local[a as usize];
            let nb = if b == NONE {
                let c = cap_of_edge[e];
                if c == NONE {
                    return None;
                }
                faces.len() as u32 + c
            } else {
                local[b as usize]
            };
            Some([na, nb])
        };
        // Primal spanning tree (breadth-first from the component's lowest vertex).
        let mut in_tree = vec![false; ne];
        let root = (0..nv).find(|&v| inside[v])?;
        let mut seen = vec![false; nv];
        seen[root] = true;
        let mut queue = VecDeque::from([root as u32]);
        while let Some(v) = queue.pop_front() {
            let v = VertexId(v);
            for (&w, &e) in topo.vertex_neighbors(v).iter().zip(topo.vertex_edges(v)) {
                if !seen[w as usize] {
                    seen[w as usize] = true;
                    in_tree[e as usize] = true;
                    queue.push_back(w);
                }
            }
        }
        // Dual spanning tree across the other edges (breadth-first from node 0).
        let node_edges = |n: u32| -> Vec<u32> {
            if (n as usize) < faces.len() {
                fe[faces[n as usize] as usize].to_vec()
            } else {
                caps[n as usize - faces.len()].clone()
            }
        };
        let mut in_cotree = vec![false; ne];
        let mut parent_edge = vec![NONE; nodes];
        let mut order: Vec<u32> = Vec::with_capacity(nodes);
        let mut nseen = vec![false; nodes];
        if nodes > 0 {
            nseen[0] = true;
            let mut queue = VecDeque::from([0u32]);
            while let Some(n) = queue.pop_front() {
                order.push(n);
                for e in node_edges(n) {
                    if in_tree[e as usize] || in_cotree[e as usize] {
                        continue;
                    }
                    let Some([a, b]) = other_nodes(e as usize) else {
                        continue;
                    };
                    let m = if a == n { b } else { a };
                    if m == NONE || nseen[m as usize] {
                        continue;
                    }
                    nseen[m as usize] = true;
                    in_cotree[e as usize] = true;
                    parent_edge[m as usize] = e;
                    queue.push_back(m);
                }
            }
        }
        // Generators: edges of the component in neither tree.
        let mut phi = vec![0u64; ne];
        let mut generators = 0usize;
        for e in 0..ne {
            if edge_in(e) && !in_tree[e] && !in_cotree[e] {
                if generators < 64 {
                    phi[e] = 1u64 << generators;
                }
                generators += 1;
            }
        }
        // Peel the dual tree from its leaves: each node's edges sum to 0.
        for &n in order.iter().rev() {
            let pe = parent_edge[n as usize];
            if pe == NONE {
                continue;
            }
            let mut s = 0u64;
            for e in node_edges(n) {
                if e != pe {
                    s ^= phi[e as usize];
                }
            }
            phi[pe as usize] = s;
        }
        if generators % 2 != 0 {
            return None;
        }
        Some(Self {
            component,
            genus: generators / 2,
            phi,
            inside,
        })
    }

    /// Step 2 of the module docs: up to `2g` independent short loops, shortest first, each
    /// tightened, at most [`HandleOptions::max_handles`].
    fn short_loops(&self, mesh: &TriMesh, topo: &Topology, options: &HandleOptions) -> Vec<Loop> {
        let nv = mesh.num_vertices();
        let rank = (2 * self.genus).min(64);
        // Candidate loops from the base points: (length, class, base, edge).
        let mut cands: Vec<(f64, u64, u32, u32)> = Vec::new();
        let mut nearest = vec![f64::INFINITY; nv];
        let mut seed = (0..nv).find(|&v| self.inside[v]).map(|v| v as u32);
        for _ in 0..options.seeds.max(1) {
            let Some(s) = seed else { break };
            let t = self.tree(mesh, topo, s);
            cands.extend(
                self.best_per_class(mesh, topo, &t, None)
                    .into_iter()
                    .map(|(l, c, e)| (l, c, s, e)),
            );
            for (n, d) in nearest.iter_mut().zip(&t.dist) {
                *n = n.min(*d);
            }
            seed = (0..nv)
                .filter(|&v| self.inside[v] && nearest[v].is_finite() && nearest[v] > 0.0)
                .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]).then(b.cmp(&a)))
                .map(|v| v as u32);
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)).then(a.3.cmp(&b.3)));
        // Greedy independent classes (Gaussian elimination over Z/2).
        let mut basis: Vec<u64> = Vec::new();
        let mut taken: Vec<(u64, u32, u32)> = Vec::new();
        for &(_, class, s, e) in &cands {
            if taken.len() >= rank.min(options.max_handles) {
                break;
            }
            let mut r = class;
            for &b in &basis {
                r = r.min(r ^ b);
            }
            if r == 0 {
                continue;
            }
            basis.push(r);
            basis.sort_unstable_by(|a, b| b.cmp(a));
            taken.push((class, s, e));
        }
        let mut out = Vec::new();
        for (class, s, e) in taken {
            let t = self.tree(mesh, topo, s);
            let cycle = t.cycle(topo, e);
            // Tighten: from a few of its own vertices, the shortest loop of the same class.
            let k = options.tighten.max(1).min(cycle.len());
            let mut best: Option<(f64, u32, u32, Tree)> = None;
            for i in 0..k {
                let v = cycle[i * cycle.len() / k].0;
                let tv = self.tree(mesh, topo, v);
                // Only a shorter loop replaces the first: the same loop through another of
                // its vertices has the same length up to rounding, which a rotation decides.
                if let Some((l, _, e2)) = self.best_per_class(mesh, topo, &tv, Some(class)).first()
                    && best.as_ref().is_none_or(|b| *l < b.0 * (1.0 - LENGTH_TIE))
                {
                    best = Some((*l, v, *e2, tv));
                }
            }
            let Some((length, start, e2, tv)) = best else {
                continue;
            };
            let target = (0..nv)
                .filter(|&v| tv.dist[v].is_finite())
                .max_by(|&a, &b| tv.dist[a].total_cmp(&tv.dist[b]).then(b.cmp(&a)))
                .map(|v| VertexId(v as u32));
            let Some(target) = target else { continue };
            out.push(Loop {
                cycle: tv.cycle(topo, e2),
                length,
                start: VertexId(start),
                target,
            });
        }
        let _ = self.component;
        out
    }

    /// A shortest-path tree (edge lengths) from `s` within the component, with the class
    /// prefix `P` of every vertex.
    fn tree(&self, mesh: &TriMesh, topo: &Topology, s: u32) -> Tree {
        let nv = mesh.num_vertices();
        let pos = mesh.positions();
        let mut dist = vec![f64::INFINITY; nv];
        let mut parent = vec![NONE; nv];
        let mut prefix = vec![0u64; nv];
        let mut done = vec![false; nv];
        let mut heap = BinaryHeap::new();
        dist[s as usize] = 0.0;
        heap.push(Entry(0.0, s));
        while let Some(Entry(d, v)) = heap.pop() {
            if done[v as usize] {
                continue;
            }
            done[v as usize] = true;
            let vv = VertexId(v);
            for (&w, &e) in topo.vertex_neighbors(vv).iter().zip(topo.vertex_edges(vv)) {
                let nd = d + (pos[w as usize] - pos[v as usize]).length();
                if nd < dist[w as usize] {
                    dist[w as usize] = nd;
                    parent[w as usize] = e;
                    prefix[w as usize] = prefix[v as usize] ^ self.phi[e as usize];
                    heap.push(Entry(nd, w));
                }
            }
        }
        Tree {
            dist,
            parent,
            prefix,
        }
    }

    /// The shortest loop of every non-zero class closed by an edge outside tree `t` (or only
    /// of class `only`), shortest first: `(length, class, edge)`.
    fn best_per_class(
        &self,
        mesh: &TriMesh,
        topo: &Topology,
        t: &Tree,
        only: Option<u64>,
    ) -> Vec<(f64, u64, u32)> {
        let pos = mesh.positions();
        let mut best: std::collections::BTreeMap<u64, (f64, u32)> = Default::default();
        for (e, &[a, b]) in topo.edges().iter().enumerate() {
            let (a, b) = (a as usize, b as usize);
            if !t.dist[a].is_finite() || !t.dist[b].is_finite() {
                continue;
            }
            if t.parent[a] == e as u32 || t.parent[b] == e as u32 {
                continue;
            }
            let class = t.prefix[a] ^ t.prefix[b] ^ self.phi[e];
            if class == 0 || only.is_some_and(|c| c != class) {
                continue;
            }
            let len = t.dist[a] + t.dist[b] + (pos[a] - pos[b]).length();
            let entry = best.entry(class).or_insert((f64::INFINITY, NONE));
            if len < entry.0 {
                *entry = (len, e as u32);
            }
        }
        let mut v: Vec<(f64, u64, u32)> = best.into_iter().map(|(c, (l, e))| (l, c, e)).collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        v
    }
}

/// A shortest-path tree: distance, parent edge and class prefix per vertex.
struct Tree {
    dist: Vec<f64>,
    parent: Vec<u32>,
    prefix: Vec<u64>,
}

impl Tree {
    /// The loop closed by edge `e`: the tree path from `a` up to the two paths' meeting
    /// vertex, and back down to `b`.
    fn cycle(&self, topo: &Topology, e: u32) -> Vec<VertexId> {
        let [a, b] = topo.edges()[e as usize];
        let up = |mut v: u32| {
            let mut p = vec![v];
            while self.parent[v as usize] != NONE {
                let [x, y] = topo.edges()[self.parent[v as usize] as usize];
                v = if x == v { y } else { x };
                p.push(v);
            }
            p
        };
        let pa = up(a);
        let pb = up(b);
        // Strip the common tail (from the root down to the meeting vertex, keeping it once).
        let (mut i, mut j) = (pa.len(), pb.len());
        while i > 1 && j > 1 && pa[i - 2] == pb[j - 2] {
            i -= 1;
            j -= 1;
        }
        let mut c: Vec<VertexId> = pa[..i].iter().map(|&v| VertexId(v)).collect();
        c.extend(pb[..j - 1].iter().rev().map(|&v| VertexId(v)));
        c
    }
}

/// A heap entry ordered by smallest distance first (ties: lowest vertex).
#[derive(PartialEq)]
struct Entry(f64, u32);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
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
