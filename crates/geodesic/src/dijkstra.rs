//! Exact shortest paths along mesh edges (Euclidean edge lengths).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use mesh_core::{Topology, TriMesh, VertexId};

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
/// ignored.
pub fn dijkstra(mesh: &TriMesh, topo: &Topology, sources: &[VertexId]) -> Vec<f64> {
    let pos = mesh.positions();
    let (off, nbr, _) = topo.vertex_graph();
    let n = mesh.num_vertices();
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
        let pu = pos[u];
        for &w in &nbr[off[u] as usize..off[u + 1] as usize] {
            let w = w as usize;
            let nd = d + (pos[w] - pu).length();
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
    }
}
