//! The geodesic distance functions this crate calls, behind one place so the choice of
//! algorithm (Dijkstra along edges now, fast marching when `geodesic` has it) is one line.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use mesh_core::{Topology, TriMesh, VertexId};

/// Distances from `sources` to every vertex (`f64::INFINITY` where unreachable).
pub(crate) fn field(mesh: &TriMesh, topo: &Topology, sources: &[VertexId]) -> Vec<f64> {
    geodesic::dijkstra(mesh, topo, sources)
}

/// Heap entry: smallest `(distance, vertex)` first.
#[derive(Copy, Clone, PartialEq)]
struct Entry(f64, u32);
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Visits the geodesic ball of radius `radius` around `source`: every vertex within that
/// distance, in the order they are settled (increasing distance, ties by id), until `visit`
/// returns `false`.
///
/// Same metric as [`field`] (edge-path Dijkstra), truncated so a small ball costs only its own
/// size. To be replaced by `geodesic`'s truncated fast marching together with [`field`].
pub(crate) fn ball(
    mesh: &TriMesh,
    topo: &Topology,
    source: VertexId,
    radius: f64,
    mut visit: impl FnMut(u32) -> bool,
) {
    let pos = mesh.positions();
    let (off, nbr, _) = topo.vertex_graph();
    // Sparse tentative distances: a ball is usually a small part of the mesh.
    let mut dist: std::collections::HashMap<u32, f64> = std::collections::HashMap::new();
    let mut heap = BinaryHeap::new();
    dist.insert(source.0, 0.0);
    heap.push(Entry(0.0, source.0));
    while let Some(Entry(d, u)) = heap.pop() {
        if d > dist[&u] {
            continue;
        }
        if !visit(u) {
            return;
        }
        let pu = pos[u as usize];
        let u = u as usize;
        for &w in &nbr[off[u] as usize..off[u + 1] as usize] {
            let nd = d + (pos[w as usize] - pu).length();
            if nd > radius {
                continue;
            }
            let e = dist.entry(w).or_insert(f64::INFINITY);
            if nd < *e {
                *e = nd;
                heap.push(Entry(nd, w));
            }
        }
    }
}
