//! A minimum s-t cut by Dinic's maximum flow, for [`crate::refine`].
//!
//! Written here rather than taken from petgraph (whose `dinics` the refinement used first):
//! petgraph's search for each augmenting path clears a visited map and allocates an array
//! the size of the graph, so a band of 24,000 faces (PSB model 305, a bust) took 2 s per
//! boundary. This one keeps a current-arc pointer per node (each phase costs `O(V E)` at
//! worst, the textbook bound) and stores each undirected edge as one pair of arcs.
//!
//! Capacities are `f64`; an arc counts as saturated once its residual capacity is at most
//! `1e-12` times the largest capacity, so rounding leftovers do not start new phases.

use std::collections::VecDeque;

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

    /// The nodes on the source's side of a minimum cut: those reachable from `source`
    /// through arcs with capacity left after a maximum flow. Among minimum cuts this is the
    /// one nearest the source. (With `sink == source` no flow is sent: the nodes reachable
    /// from it; with `source` out of range, none.)
    pub(crate) fn min_cut_source_side(mut self, source: usize, sink: usize) -> Vec<bool> {
        let n = self.n;
        if source >= n {
            return vec![false; n];
        }
        // Adjacency (CSR) of arc ids by tail.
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
        let eps = 1e-12 * max_cap.max(f64::MIN_POSITIVE);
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
