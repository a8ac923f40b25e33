//! Stage 3: the coarse feature points, the vertices on the convex hull of the embedding.

use std::collections::HashMap;

use meshseg_mesh_core::{DVec3, VertexId};
use parry3d_f64::math::Vector3;

use crate::fields::LandmarkFields;
use crate::mds::{ComponentEmbedding, Embedding};

/// Stage 3's result: per component (parallel to [`LandmarkFields::components`]), the
/// vertices whose embedded points are corners of the convex hull, ascending.
#[derive(Clone, Debug)]
pub struct CoarsePoints {
    /// Per component.
    pub components: Vec<Vec<VertexId>>,
}

impl CoarsePoints {
    /// Total number of coarse points.
    pub fn len(&self) -> usize {
        self.components.iter().map(Vec::len).sum()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Per component, every vertex whose mean geodesic distance
/// ([`crate::ComponentFields::mean_distance`]) is larger than that of each of its edge
/// neighbours (ties go to the smaller vertex id), ascending: the candidates
/// [`crate::Candidates::HullAndMaxima`] adds to the hull's corners.
pub fn score_maxima(topo: &meshseg_mesh_core::Topology, fields: &LandmarkFields) -> CoarsePoints {
    let (off, nbr, _) = topo.vertex_graph();
    let mut local = vec![u32::MAX; topo.num_vertices()];
    let components = fields
        .components
        .iter()
        .map(|comp| {
            for (i, v) in comp.vertices.iter().enumerate() {
                local[v.to_usize()] = i as u32;
            }
            let s = &comp.mean_distance;
            let maxima: Vec<VertexId> = comp
                .vertices
                .iter()
                .enumerate()
                .filter(|&(i, v)| {
                    let u = v.to_usize();
                    nbr[off[u] as usize..off[u + 1] as usize].iter().all(|&w| {
                        let j = local[w as usize];
                        j == u32::MAX
                            || s[j as usize] < s[i]
                            || (s[j as usize] == s[i] && w as usize > u)
                    })
                })
                .map(|(_, &v)| v)
                .collect();
            for v in &comp.vertices {
                local[v.to_usize()] = u32::MAX;
            }
            maxima
        })
        .collect();
    CoarsePoints { components }
}

/// Local indices of the hull corners of one embedding, ascending.
///
/// The points are centred and scaled to a unit box first (parry normalises again inside; doing
/// it here keeps the exact-equality lookup below independent of the mesh's units). Identical
/// embedded points map to the lowest local index. Falls back to the extreme points along each
/// axis (a warning is logged) if the hull algorithm reports a numerical failure.
pub fn hull_corners(embedding: &ComponentEmbedding) -> Vec<usize> {
    let pts = &embedding.points;
    if pts.len() < 4 || embedding.eigenvalues.is_empty() {
        return Vec::new();
    }
    let (lo, hi) = pts
        .iter()
        .fold((pts[0], pts[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    let center = (lo + hi) * 0.5;
    let scale = (hi - lo).max_element();
    if scale.is_nan() || scale <= 0.0 {
        return Vec::new();
    }
    let norm: Vec<Vector3> = pts
        .iter()
        .map(|&p| {
            let q = (p - center) / scale;
            Vector3::new(q.x, q.y, q.z)
        })
        .collect();
    let mut index: HashMap<[u64; 3], usize> = HashMap::with_capacity(norm.len());
    for (i, p) in norm.iter().enumerate() {
        index
            .entry([p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
            .or_insert(i);
    }
    let mut corners: Vec<usize> = match parry3d_f64::transformation::try_convex_hull(&norm) {
        Ok((vertices, _)) => vertices
            .iter()
            .filter_map(|p| index.get(&[p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]))
            .copied()
            .collect(),
        Err(e) => {
            tracing::warn!(
                component = embedding.component,
                "convex hull failed ({e:?}); using the extreme points along each axis"
            );
            extremes(pts)
        }
    };
    corners.sort_unstable();
    corners.dedup();
    corners
}

/// The lowest-index minimum and maximum along each axis.
fn extremes(pts: &[DVec3]) -> Vec<usize> {
    let mut out = Vec::new();
    for axis in 0..3 {
        let mut lo = 0;
        let mut hi = 0;
        for (i, p) in pts.iter().enumerate() {
            if p[axis] < pts[lo][axis] {
                lo = i;
            }
            if p[axis] > pts[hi][axis] {
                hi = i;
            }
        }
        out.push(lo);
        out.push(hi);
    }
    out
}

/// Stage 3 for every component: the coarse feature points as mesh vertices.
pub fn coarse_points(fields: &LandmarkFields, embedding: &Embedding) -> CoarsePoints {
    CoarsePoints {
        components: fields
            .components
            .iter()
            .zip(&embedding.components)
            .map(|(f, e)| hull_corners(e).into_iter().map(|i| f.vertices[i]).collect())
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_corners_are_the_hull() {
        let mut points = Vec::new();
        // Interior points first, then the corners, then points on faces and edges.
        for i in 0..27 {
            let (x, y, z) = (i % 3, (i / 3) % 3, i / 9);
            points.push(DVec3::new(x as f64, y as f64, z as f64) * 0.5 + 0.1);
        }
        let first_corner = points.len();
        for i in 0..8 {
            points.push(DVec3::new(
                (i & 1) as f64 * 2.0 - 0.5,
                ((i >> 1) & 1) as f64 * 2.0 - 0.5,
                ((i >> 2) & 1) as f64 * 2.0 - 0.5,
            ));
        }
        points.push(DVec3::new(0.5, 0.5, -0.5)); // centre of a face
        let e = ComponentEmbedding {
            component: 0,
            points,
            eigenvalues: vec![1.0; 3],
        };
        let corners = hull_corners(&e);
        assert_eq!(
            corners,
            (first_corner..first_corner + 8).collect::<Vec<_>>()
        );
    }
}
