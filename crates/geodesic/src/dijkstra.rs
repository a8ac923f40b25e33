//! Exact shortest paths along mesh edges (Euclidean edge lengths).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

/// Heap entry ordered so that the smallest `(distance, vertex)` pops first.
#[derive(Copy, Clone, PartialEq)]
pub(crate) struct Entry {
    pub(crate) dist: f64,
    pub(crate) vertex: u32,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .dist
            .total_cmp(&self.dist)
            .then_with(|| other.vertex.cmp(&self.vertex))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Multi-source Dijkstra distances along mesh edges: for every vertex, the length of the
/// shortest edge path to the nearest source. Unreachable vertices get `f64::INFINITY`.
///
/// Ties are broken by vertex id, so the result is deterministic. Source ids out of range are
/// ignored. For many fields on one mesh, build a [`DijkstraSolver`] once instead: it keeps
/// the edge lengths, and gives the same distances to the bit.
pub fn dijkstra(mesh: &TriMesh, topo: &Topology, sources: &[VertexId]) -> Vec<f64> {
    let pos = mesh.positions();
    let (off, nbr, _) = topo.vertex_graph();
    run(off, mesh.num_vertices(), sources, |u, k| {
        let w = nbr[k];
        (w, (pos[w as usize] - pos[u]).length())
    })
}

/// Dijkstra over the vertex graph `off` (CSR offsets of `n` vertices); `entry(u, k)` is the
/// `k`-th entry's neighbour of `u` and the edge's length.
fn run(
    off: &[u32],
    n: usize,
    sources: &[VertexId],
    entry: impl Fn(usize, usize) -> (u32, f64),
) -> Vec<f64> {
    let mut dist = vec![f64::INFINITY; n];
    let mut heap = BinaryHeap::with_capacity(sources.len() + 64);
    for &s in sources {
        if s.to_usize() < n {
            dist[s.to_usize()] = 0.0;
            heap.push(Entry {
                dist: 0.0,
                vertex: s.0,
            });
        }
    }
    while let Some(Entry { dist: d, vertex: u }) = heap.pop() {
        let u = u as usize;
        if d > dist[u] {
            continue;
        }
        for k in off[u] as usize..off[u + 1] as usize {
            let (w, len) = entry(u, k);
            let w = w as usize;
            let nd = d + len;
            if nd < dist[w] {
                dist[w] = nd;
                heap.push(Entry {
                    dist: nd,
                    vertex: w as u32,
                });
            }
        }
    }
    dist
}

/// [`dijkstra`] for many fields on one mesh: the vertex graph with its edge lengths, built
/// once.
///
/// ```
/// use meshseg_geodesic::DijkstraSolver;
/// use meshseg_mesh_core::{Topology, TriMesh, VertexId};
///
/// let mesh = TriMesh::from_arrays(
///     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
///     &[[0, 1, 2]],
/// )
/// .unwrap();
/// let topo = Topology::new(&mesh).unwrap();
/// let solver = DijkstraSolver::new(&mesh, &topo);
/// let d = solver.solve(&[VertexId(0)]);
/// assert_eq!(d, vec![0.0, 1.0, 1.0]);
/// assert_eq!(d, meshseg_geodesic::dijkstra(&mesh, &topo, &[VertexId(0)]));
/// ```
#[derive(Clone, Debug)]
pub struct DijkstraSolver<'a> {
    offsets: &'a [u32],
    /// Per entry of the vertex graph: the neighbour (the topology's array) ...
    neighbors: &'a [u32],
    /// ... and the edge's length (two arrays: the loop reads 12 bytes per entry, not 16).
    lengths: Vec<f64>,
    /// The width of a bucket of [`Self::solve`]'s queue ([`BUCKET_FRACTION`] of the mean edge
    /// length), or 0 when the graph has no edge of positive finite length (the heap is used
    /// then).
    width: f64,
    /// The number of buckets, a power of two, enough for every pending distance (see
    /// [`Self::solve`]).
    slots: usize,
}

/// The bucket width of [`DijkstraSolver::solve`] as a fraction of the mean edge length.
///
/// Narrower buckets hold fewer superseded entries (vertices whose distance fell after they
/// were queued): on benchmark meshes a width of one mean edge pops 1.5 entries per vertex,
/// half of it 1.3-1.4, a quarter 1.2-1.3, each a little faster; with the prefetch of
/// [`PREFETCH_AHEAD`] a quarter and a half were within the noise of each other. The
/// results do not depend on the width (see [`DijkstraSolver::solve`]).
const BUCKET_FRACTION: f64 = 0.5;

/// How many entries of the bucket being emptied ahead of the one popped the search
/// prefetches the adjacency of (its rows are the loop's main cache misses: the bucket's
/// vertices lie anywhere in memory). 4 to 8 were best on benchmark meshes, the search about
/// twice as fast as without with a cold cache; 16 was slower again.
const PREFETCH_AHEAD: usize = 8;

impl<'a> DijkstraSolver<'a> {
    /// The vertex graph of `topo` (which must belong to `mesh`) with `mesh`'s edge lengths.
    pub fn new(mesh: &TriMesh, topo: &'a Topology) -> Self {
        let pos = mesh.positions();
        let (offsets, neighbors, _) = topo.vertex_graph();
        let n = offsets.len().saturating_sub(1);
        let mut lengths = Vec::with_capacity(neighbors.len());
        for u in 0..n {
            let pu = pos[u];
            for &w in &neighbors[offsets[u] as usize..offsets[u + 1] as usize] {
                lengths.push((pos[w as usize] - pu).length());
            }
        }
        let (mut sum, mut max, mut count) = (0.0, 0.0f64, 0usize);
        for &l in &lengths {
            if l.is_finite() && l > 0.0 {
                sum += l;
                max = max.max(l);
                count += 1;
            }
        }
        let all_finite = lengths.iter().all(|&l| l.is_finite() && l >= 0.0);
        let width = if count > 0 && all_finite {
            BUCKET_FRACTION * sum / count as f64
        } else {
            0.0
        };
        // Pending distances lie within [b w, (b + 1) w + max) of the bucket b being emptied;
        // one more slot covers rounding in the bucket index. A power of two, so that the
        // ring index is a mask.
        let slots = if width > 0.0 {
            ((max / width) as usize + 3).next_power_of_two()
        } else {
            0
        };
        Self {
            offsets,
            neighbors,
            lengths,
            width,
            slots,
        }
    }

    /// The number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Distances from the nearest of `sources` (see [`dijkstra`]; the same bits).
    ///
    /// The queue is a ring of buckets of width `w` (`BUCKET_FRACTION`, half of the mean edge
    /// length), emptied in order of distance: Dial's bucket queue with buckets that may be
    /// wider than the shortest edge, as in delta-stepping (Meyer & Sanders, 2003). A vertex
    /// whose distance falls while its bucket is being emptied is processed again, so the
    /// search is label-correcting within a bucket; it stops when every vertex's last value
    /// has been propagated, i.e. when `d(v) <= d(u) + |uv|` (as rounded) on every edge. That
    /// fixed point is the minimum over edge paths of the path's rounded left-to-right length
    /// sum, whatever the processing order (rounding is monotone), which is also what the
    /// heap-ordered search of [`dijkstra`] returns: the results are bit-identical, with O(1)
    /// queue operations.
    pub fn solve(&self, sources: &[VertexId]) -> Vec<f64> {
        let n = self.num_vertices();
        if self.width <= 0.0 {
            return run(self.offsets, n, sources, |_, k| {
                (self.neighbors[k], self.lengths[k])
            });
        }
        let inv = 1.0 / self.width;
        let slots = self.slots;
        let mask = slots - 1;
        let mut dist = vec![f64::INFINITY; n];
        let mut ring: Vec<Vec<(u32, f64)>> = (0..slots).map(|_| Vec::new()).collect();
        let mut pending = 0usize;
        for &s in sources {
            if s.to_usize() < n && dist[s.to_usize()] != 0.0 {
                dist[s.to_usize()] = 0.0;
                ring[0].push((s.0, 0.0));
                pending += 1;
            }
        }
        let mut bucket = 0usize;
        while pending > 0 {
            let slot = bucket & mask;
            while let Some((u, d)) = ring[slot].pop() {
                pending -= 1;
                // Prefetching never changes a result.
                let left = &ring[slot];
                if let Some(&(next, _)) = left.get(left.len().saturating_sub(PREFETCH_AHEAD)) {
                    let lo = self.offsets[next as usize] as usize;
                    crate::prefetch::line(self.neighbors.as_ptr().wrapping_add(lo));
                    crate::prefetch::line(self.lengths.as_ptr().wrapping_add(lo));
                    crate::prefetch::line(self.lengths.as_ptr().wrapping_add(lo + 7));
                }
                let u = u as usize;
                if d > dist[u] {
                    continue; // superseded by a smaller value, pushed later
                }
                let (lo, hi) = (self.offsets[u] as usize, self.offsets[u + 1] as usize);
                for (&w, &len) in self.neighbors[lo..hi].iter().zip(&self.lengths[lo..hi]) {
                    let nd = d + len;
                    if nd < dist[w as usize] {
                        dist[w as usize] = nd;
                        // `nd >= d`, so its bucket is this one or a later one.
                        let b = ((nd * inv) as usize).max(bucket);
                        ring[b & mask].push((w, nd));
                        pending += 1;
                    }
                }
            }
            bucket += 1;
        }
        dist
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strip_distances() {
        // A strip of two triangles: 0-1 along x, 2-3 above.
        let m = TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0, 1.0, 0.0],
                [9.0, 9.0, 9.0],
            ],
            &[[0, 1, 3], [0, 3, 2]],
        )
        .unwrap();
        let t = Topology::new(&m).unwrap();
        let d = dijkstra(&m, &t, &[VertexId(0)]);
        assert_eq!(d[0], 0.0);
        assert_eq!(d[1], 1.0);
        assert!((d[3] - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(d[4], f64::INFINITY);
        // The solver gives the same bits, from any sources.
        let solver = DijkstraSolver::new(&m, &t);
        assert_eq!(solver.num_vertices(), 5);
        for s in [
            vec![VertexId(0)],
            vec![VertexId(3), VertexId(1)],
            vec![VertexId(9)],
        ] {
            let a = solver.solve(&s);
            let b = dijkstra(&m, &t, &s);
            assert_eq!(a.len(), b.len());
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }
}
