//! A minimum s-t cut by maximum flow, for [`crate::refine`].
//!
//! The flow is Boykov and Kolmogorov's algorithm ("An experimental comparison of
//! min-cut/max-flow algorithms for energy minimization in vision", 2004), written for the
//! refinement's networks: a band of faces between two terminals, nearly planar, with a few
//! thousand to tens of thousands of nodes. It grows a search tree from each terminal once and
//! repairs the trees after each augmentation, instead of searching the whole band again per
//! phase as Dinic's algorithm does (a band has hundreds of distinct shortest-path lengths).
//! No crate was taken: petgraph's `dinics` clears and reallocates arrays the size of the graph
//! for every augmenting path.
//!
//! Dinic's algorithm stays in the tests as the reference: both give the same source side on
//! random bands.
//!
//! Capacities are `f64`; an arc counts as saturated once its residual capacity is at most
//! `1e-12` times the largest capacity, so that rounding leftovers do not count as capacity.

use std::collections::VecDeque;

/// A node of the Boykov-Kolmogorov search: in neither tree, the source's or the sink's.
const FREE: u8 = 0;
const S: u8 = 1;
const T: u8 = 2;
/// `parent[v]` in that search is the arc from v's parent to v (source tree) or from v to its
/// parent (sink tree); `ROOT` for the two roots, `NONE` for free nodes and orphans.
const NONE: u32 = u32::MAX;
const ROOT: u32 = u32::MAX - 1;

/// A flow network under construction: nodes `0..n`, arcs with capacities.
#[derive(Clone, Debug)]
pub(crate) struct Network {
    n: usize,
    /// Per arc: its tail and its residual capacity. Arcs `2k` and `2k + 1` are each other's
    /// reverse, so the head of arc `e` is the tail of `e ^ 1`.
    tail: Vec<u32>,
    residual: Vec<f64>,
}

impl Network {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            tail: Vec::new(),
            residual: Vec::new(),
        }
    }

    /// An arc `a -> b` of capacity `forward` whose reverse `b -> a` has capacity `backward`
    /// (0 for a one-way arc, the same for an undirected edge).
    pub(crate) fn add(&mut self, a: usize, b: usize, forward: f64, backward: f64) {
        self.tail.extend([a as u32, b as u32]);
        self.residual.extend([forward.max(0.0), backward.max(0.0)]);
    }

    /// Arc ids grouped by tail (compressed rows: node `u`'s arcs are
    /// `arcs[start[u]..start[u + 1]]`), and the capacity below which an arc counts as
    /// saturated.
    fn rows(&self) -> (Vec<u32>, Vec<u32>, f64) {
        let n = self.n;
        let mut start = vec![0u32; n + 1];
        for &t in &self.tail {
            start[t as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut arcs = vec![0u32; self.tail.len()];
        for (e, &t) in self.tail.iter().enumerate() {
            arcs[fill[t as usize] as usize] = e as u32;
            fill[t as usize] += 1;
        }
        let max_cap = self.residual.iter().fold(0.0f64, |m, &c| m.max(c));
        (start, arcs, 1e-12 * max_cap.max(f64::MIN_POSITIVE))
    }

    /// The nodes on the source's side of a minimum cut: those reachable from `source`
    /// through arcs with capacity left after a maximum flow. Among minimum cuts this is the
    /// one nearest the source. (With `sink == source` no flow is sent: the nodes reachable
    /// from it; with `source` out of range, none.)
    ///
    /// The flow is Boykov and Kolmogorov's (2004): two search trees grow from the source and
    /// the sink until they touch, flow is pushed along the path they make, and the nodes cut
    /// off from their tree's root are re-attached or freed. Unlike Dinic's algorithm (kept in
    /// the tests as the reference), it does not search the whole band again for every phase
    /// of shortest paths, which the refinement's wide, flat bands have by the hundred. When
    /// no active node is left, the source's tree is exactly the set reachable from the
    /// source.
    pub(crate) fn min_cut_source_side(mut self, source: usize, sink: usize) -> Vec<bool> {
        let n = self.n;
        if source >= n {
            return vec![false; n];
        }
        let (start, arcs, eps) = self.rows();
        let tail = &self.tail;
        let head = |e: usize| tail[e ^ 1] as usize;
        let out = |u: usize| {
            arcs[start[u] as usize..start[u + 1] as usize]
                .iter()
                .map(|&e| e as usize)
        };
        if sink >= n || sink == source {
            let mut seen = vec![false; n];
            seen[source] = true;
            let mut stack = vec![source];
            while let Some(u) = stack.pop() {
                for e in out(u) {
                    let v = head(e);
                    if !seen[v] && self.residual[e] > eps {
                        seen[v] = true;
                        stack.push(v);
                    }
                }
            }
            return seen;
        }
        let mut tree = vec![FREE; n];
        let mut parent = vec![NONE; n];
        // A node's parent in its tree, from the arc that joins them.
        let parent_node = |tree: u8, a: u32| {
            if tree == S {
                tail[a as usize] as usize
            } else {
                head(a as usize)
            }
        };
        // The last augmentation at which a node was seen to hang from its root.
        let mut stamp = vec![0u64; n];
        let mut time = 1u64;
        let mut active: VecDeque<u32> = VecDeque::new();
        let mut is_active = vec![false; n];
        let mut orphans: VecDeque<u32> = VecDeque::new();
        for (root, side) in [(source, S), (sink, T)] {
            tree[root] = side;
            parent[root] = ROOT;
            active.push_back(root as u32);
            is_active[root] = true;
        }
        loop {
            // Growth: the first arc from the source's tree into the sink's.
            let mut meet = None;
            while let Some(&p) = active.front() {
                let p = p as usize;
                let side = tree[p];
                if side != FREE {
                    for e in out(p) {
                        // The arc that would join p and q in p's tree's direction.
                        let a = if side == S { e } else { e ^ 1 };
                        if self.residual[a] <= eps {
                            continue;
                        }
                        let q = head(e);
                        if tree[q] == FREE {
                            tree[q] = side;
                            parent[q] = a as u32;
                            if !is_active[q] {
                                is_active[q] = true;
                                active.push_back(q as u32);
                            }
                        } else if tree[q] != side {
                            meet = Some(a);
                            break;
                        }
                    }
                    if meet.is_some() {
                        break;
                    }
                }
                active.pop_front();
                is_active[p] = false;
            }
            let Some(m) = meet else {
                break;
            };
            // Augmentation along source .. tail(m) -> head(m) .. sink.
            let mut push = self.residual[m];
            let mut v = tail[m] as usize;
            while parent[v] != ROOT {
                let a = parent[v] as usize;
                push = push.min(self.residual[a]);
                v = tail[a] as usize;
            }
            let mut v = head(m);
            while parent[v] != ROOT {
                let a = parent[v] as usize;
                push = push.min(self.residual[a]);
                v = head(a);
            }
            self.residual[m] -= push;
            self.residual[m ^ 1] += push;
            for (first, side) in [(tail[m] as usize, S), (head(m), T)] {
                let mut v = first;
                while parent[v] != ROOT {
                    let a = parent[v] as usize;
                    self.residual[a] -= push;
                    self.residual[a ^ 1] += push;
                    let next = parent_node(side, a as u32);
                    if self.residual[a] <= eps {
                        parent[v] = NONE;
                        orphans.push_back(v as u32);
                    }
                    v = next;
                }
            }
            time += 1;
            // Adoption: every orphan finds a parent in its tree that still hangs from the
            // root, or is freed (and its children become orphans).
            while let Some(o) = orphans.pop_front() {
                let o = o as usize;
                let side = tree[o];
                let mut adopted = None;
                for e in out(o) {
                    let q = head(e);
                    let a = if side == S { e ^ 1 } else { e };
                    if tree[q] != side || self.residual[a] <= eps {
                        continue;
                    }
                    if rooted(q, side, &parent, &mut stamp, time, &parent_node) {
                        adopted = Some(a as u32);
                        break;
                    }
                }
                if let Some(a) = adopted {
                    parent[o] = a;
                    stamp[o] = time;
                    continue;
                }
                for e in out(o) {
                    let q = head(e);
                    if tree[q] != side {
                        continue;
                    }
                    let a = if side == S { e ^ 1 } else { e };
                    if self.residual[a] > eps && !is_active[q] {
                        is_active[q] = true;
                        active.push_back(q as u32);
                    }
                    let pq = parent[q];
                    if pq != NONE && pq != ROOT && parent_node(side, pq) == o {
                        parent[q] = NONE;
                        orphans.push_back(q as u32);
                    }
                }
                tree[o] = FREE;
            }
        }
        tree.iter().map(|&t| t == S).collect()
    }

    /// [`Self::min_cut_source_side`] by Dinic's algorithm (levels by breadth-first search,
    /// then a blocking flow along rising levels with a current-arc pointer per node): the
    /// reference the tests compare with, and what the refinement used before.
    #[cfg(test)]
    pub(crate) fn dinic_source_side(mut self, source: usize, sink: usize) -> Vec<bool> {
        let n = self.n;
        if source >= n {
            return vec![false; n];
        }
        let (start, arcs, eps) = self.rows();
        let mut level = vec![u32::MAX; n];
        let mut current = vec![0u32; n];
        let mut queue = VecDeque::with_capacity(n);
        let mut stack: Vec<u32> = Vec::new();
        let tail = &self.tail;
        let head = |e: usize| tail[e ^ 1] as usize;
        // Levels by breadth-first search from the source over arcs with capacity left
        // (`u32::MAX`: not reached).
        let bfs = |residual: &[f64], level: &mut Vec<u32>, queue: &mut VecDeque<u32>| {
            level.fill(u32::MAX);
            level[source] = 0;
            queue.clear();
            queue.push_back(source as u32);
            while let Some(u) = queue.pop_front() {
                let u = u as usize;
                for &e in &arcs[start[u] as usize..start[u + 1] as usize] {
                    let v = head(e as usize);
                    if level[v] == u32::MAX && residual[e as usize] > eps {
                        level[v] = level[u] + 1;
                        queue.push_back(v as u32);
                    }
                }
            }
        };
        loop {
            bfs(&self.residual, &mut level, &mut queue);
            if sink >= n || sink == source || level[sink] == u32::MAX {
                // No augmenting path is left: the levels mark the source's side.
                break;
            }
            // A blocking flow: depth-first paths along rising levels, each node's current
            // arc moving past arcs that lead nowhere.
            current.copy_from_slice(&start[..n]);
            loop {
                stack.clear();
                let mut u = source;
                let found = loop {
                    if u == sink {
                        break true;
                    }
                    let end = start[u + 1];
                    let mut advanced = false;
                    while current[u] < end {
                        let e = arcs[current[u] as usize] as usize;
                        let v = head(e);
                        if self.residual[e] > eps && level[v] == level[u] + 1 {
                            stack.push(e as u32);
                            u = v;
                            advanced = true;
                            break;
                        }
                        current[u] += 1;
                    }
                    if advanced {
                        continue;
                    }
                    // A dead end: no path from `u` in this phase; back up.
                    level[u] = u32::MAX;
                    match stack.pop() {
                        Some(e) => {
                            u = tail[e as usize] as usize;
                            current[u] += 1;
                        }
                        None => break false,
                    }
                };
                if !found {
                    break;
                }
                let push = stack
                    .iter()
                    .map(|&e| self.residual[e as usize])
                    .fold(f64::INFINITY, f64::min);
                for &e in &stack {
                    self.residual[e as usize] -= push;
                    self.residual[(e ^ 1) as usize] += push;
                }
            }
        }
        level.iter().map(|&l| l != u32::MAX).collect()
    }
}

/// Whether `v` hangs from its tree's root through parents that are all still attached,
/// walking up at most to a node already seen rooted at this `time` (then marking the walk).
fn rooted(
    v: usize,
    side: u8,
    parent: &[u32],
    stamp: &mut [u64],
    time: u64,
    parent_node: &impl Fn(u8, u32) -> usize,
) -> bool {
    let mut u = v;
    loop {
        if stamp[u] == time || parent[u] == ROOT {
            break;
        }
        if parent[u] == NONE {
            return false;
        }
        u = parent_node(side, parent[u]);
    }
    let mut u = v;
    while stamp[u] != time && parent[u] != ROOT {
        stamp[u] = time;
        u = parent_node(side, parent[u]);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn textbook_network() {
        // s = 0, t = 5; the maximum flow is 23 and the minimum cut {s, 1, 2, 4}.
        let mut g = Network::new(6);
        for (a, b, c) in [
            (0, 1, 16.0),
            (0, 2, 13.0),
            (1, 3, 12.0),
            (2, 1, 4.0),
            (2, 4, 14.0),
            (3, 2, 9.0),
            (3, 5, 20.0),
            (4, 3, 7.0),
            (4, 5, 4.0),
        ] {
            g.add(a, b, c, 0.0);
        }
        let side = g.min_cut_source_side(0, 5);
        assert_eq!(side, [true, true, true, false, true, false]);
    }

    #[test]
    fn undirected_chain_cuts_at_its_cheapest_edge() {
        // 0 - 1 - 2 - 3 - 4 with the cheapest edge between 2 and 3.
        let mut g = Network::new(5);
        for (a, c) in [(0, 5.0), (1, 3.0), (2, 1.0), (3, 2.0)] {
            g.add(a, a + 1, c, c);
        }
        assert_eq!(
            g.min_cut_source_side(0, 4),
            [true, true, true, false, false]
        );
        // No arcs: only the source is on its side, also when it is the sink.
        let g = Network::new(3);
        assert_eq!(g.clone().min_cut_source_side(0, 2), [true, false, false]);
        assert_eq!(g.min_cut_source_side(1, 1), [false, true, false]);
    }

    #[test]
    fn matches_dinic_on_random_bands() {
        // Grids of 6 to 30 by 4 to 12 nodes, every edge both ways with a random capacity (and
        // some one-way arcs), the first column tied to a source and the last to a sink as
        // the refinement's bands are: both algorithms find the same source side.
        let mut state = 11u64;
        let mut rand = move |m: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % m
        };
        for round in 0..60 {
            let (w, h) = (6 + rand(25) as usize, 4 + rand(9) as usize);
            let n = w * h + 2;
            let (source, sink) = (w * h, w * h + 1);
            let mut g = Network::new(n);
            for r in 0..h {
                for c in 0..w {
                    let i = r * w + c;
                    for j in [(c + 1 < w).then_some(i + 1), (r + 1 < h).then_some(i + w)]
                        .into_iter()
                        .flatten()
                    {
                        let cap = (rand(1000) + 1) as f64 / 97.0;
                        let back = if rand(8) == 0 { 0.0 } else { cap };
                        g.add(i, j, cap, back);
                    }
                }
                g.add(source, r * w, (rand(50) + 1) as f64, 0.0);
                g.add(r * w + w - 1, sink, (rand(50) + 1) as f64, 0.0);
            }
            let (bk, dinic) = (
                g.clone().min_cut_source_side(source, sink),
                g.dinic_source_side(source, sink),
            );
            assert_eq!(bk, dinic, "round {round}: {w} x {h}");
            assert!(bk[source] && !bk[sink]);
        }
    }

    #[test]
    fn matches_a_brute_force_cut_on_small_grids() {
        // 3 x 3 grids with pseudo-random capacities: the flow's cut is as cheap as the
        // cheapest of all 2^7 cuts separating corner 0 from corner 8.
        let mut state = 7u64;
        let mut rand = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % 97 + 1) as f64 / 10.0
        };
        for _ in 0..20 {
            let mut edges = Vec::new();
            for r in 0..3 {
                for c in 0..3 {
                    let i = r * 3 + c;
                    if c < 2 {
                        edges.push((i, i + 1, rand()));
                    }
                    if r < 2 {
                        edges.push((i, i + 3, rand()));
                    }
                }
            }
            let mut g = Network::new(9);
            for &(a, b, c) in &edges {
                g.add(a, b, c, c);
            }
            let side = g.min_cut_source_side(0, 8);
            let cost = |s: &dyn Fn(usize) -> bool| -> f64 {
                edges
                    .iter()
                    .filter(|&&(a, b, _)| s(a) != s(b))
                    .map(|e| e.2)
                    .sum()
            };
            let found = cost(&|i| side[i]);
            let best = (0..128u32)
                .map(|mask| cost(&|i| i == 0 || (i < 8 && mask >> (i - 1) & 1 == 1)))
                .fold(f64::INFINITY, f64::min);
            assert!((found - best).abs() < 1e-9, "{found} {best}");
            assert!(side[0] && !side[8]);
        }
    }
}
