//! The `Z/2` homology of a component (steps 1 and 2 of [`super`]'s docs): the tree–cotree
//! generators and their cocycles, and the short non-separating loops of a greedy homology basis.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, VecDeque};

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use super::{HandleOptions, LENGTH_TIE};

/// A loop of [`Homology::short_loops`].
pub(super) struct Loop {
    pub(super) cycle: Vec<VertexId>,
    pub(super) length: f64,
    pub(super) start: VertexId,
    pub(super) target: VertexId,
}

/// The `Z/2` cohomology of one component (step 1 of the module docs).
pub(super) struct Homology {
    pub(super) component: u32,
    pub(super) genus: usize,
    /// Per edge: the cocycle values, one bit per generator (at most 64 generators).
    pub(super) phi: Vec<u64>,
    /// Per vertex: whether it belongs to the component.
    pub(super) inside: Vec<bool>,
}

pub(super) const NONE: u32 = u32::MAX;

impl Homology {
    /// `None` where the component is not a surface the construction applies to (a
    /// non-manifold edge, a boundary loop whose steps are no edges).
    pub(super) fn new(mesh: &TriMesh, topo: &Topology, component: u32) -> Option<Self> {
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
    pub(super) fn short_loops(
        &self,
        mesh: &TriMesh,
        topo: &Topology,
        options: &HandleOptions,
    ) -> Vec<Loop> {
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
    pub(super) fn tree(&self, mesh: &TriMesh, topo: &Topology, s: u32) -> Tree {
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
pub(super) struct Tree {
    pub(super) dist: Vec<f64>,
    pub(super) parent: Vec<u32>,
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
