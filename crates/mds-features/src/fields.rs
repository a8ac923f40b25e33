//! Stage 1: connected components, farthest-point landmarks and their geodesic fields, and the
//! approximate sum of geodesic distances.

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::FeatureOptions;
use crate::geo::Geo;

/// The geodesic fields of one connected component's landmarks.
///
/// All per-vertex arrays are indexed by the *local* index of a vertex in [`Self::vertices`].
#[derive(Clone, Debug)]
pub struct ComponentFields {
    /// The component's index in [`meshseg_mesh_core::Topology::face_components`] numbering.
    pub component: usize,
    /// The component's vertices, ascending.
    pub vertices: Vec<VertexId>,
    /// Surface area of the component.
    pub area: f64,
    /// The landmarks in the order farthest-point sampling chose them.
    pub landmarks: Vec<VertexId>,
    /// `fields[l][i]`: geodesic distance from `landmarks[l]` to `vertices[i]`.
    pub fields: Vec<Vec<f64>>,
    /// Share of the component's area whose nearest landmark is `landmarks[l]` (sums to 1).
    pub weights: Vec<f64>,
    /// Approximate area-weighted mean geodesic distance from each vertex to the whole
    /// component: `sum_l weights[l] * fields[l][i]` (the paper's "sum of the geodesic distance
    /// to other vertices", divided by the area so that it does not depend on tessellation).
    pub mean_distance: Vec<f64>,
}

impl ComponentFields {
    /// The local index of `v`, if it belongs to this component.
    pub fn local(&self, v: VertexId) -> Option<usize> {
        self.vertices.binary_search(&v).ok()
    }
}

/// Stage 1's result for the whole mesh: one [`ComponentFields`] per connected component with
/// at least one face, in component order.
#[derive(Clone, Debug)]
pub struct LandmarkFields {
    /// Per component.
    pub components: Vec<ComponentFields>,
    /// Number of vertices of the mesh the fields were computed on.
    pub num_vertices: usize,
}

/// Vertex areas (a third of each incident face's area).
fn vertex_areas(mesh: &TriMesh) -> Vec<f64> {
    let mut a = vec![0.0; mesh.num_vertices()];
    for (f, tri) in mesh.faces().iter().enumerate() {
        let fa = mesh.face_area(meshseg_mesh_core::FaceId::new(f)) / 3.0;
        for &v in tri {
            a[v as usize] += fa;
        }
    }
    a
}

/// Vertices of each face component, ascending; a vertex on several components (a non-manifold
/// vertex) goes to the one of its lowest-numbered face; isolated vertices go nowhere.
pub(crate) fn component_vertices(topo: &Topology) -> Vec<Vec<VertexId>> {
    let fc = topo.face_components();
    let mut out = vec![Vec::new(); topo.num_components()];
    for v in 0..topo.num_vertices() {
        let vid = VertexId::new(v);
        if let Some(&f) = topo.vertex_faces(vid).iter().min() {
            out[fc[f as usize] as usize].push(vid);
        }
    }
    out
}

/// Relative tolerance within which two distances are a tie for farthest-point sampling: a
/// later vertex replaces the farthest so far only when it is farther by more than this
/// fraction. A mirror-symmetric mesh has pairs of vertices at exactly the same distance, which
/// the rounding of a rotated copy would order either way; within the tolerance the lower index
/// wins, whatever the rounding (measured in `docs/tuning-log.md`, "Farthest-point landmarks").
pub const FARTHEST_TIE: f64 = 1e-9;

/// Whether `x` beats the best value `best` so far (`best` within [`FARTHEST_TIE`] of it keeps
/// its place).
fn farther(x: f64, best: f64) -> bool {
    x > best + FARTHEST_TIE * best.abs()
}

/// Index of the largest value, ties (within [`FARTHEST_TIE`]) to the smallest index. `None`
/// for an empty slice.
fn argmax(values: &[f64]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &x) in values.iter().enumerate() {
        match best {
            Some(b) if !farther(x, values[b]) => {}
            _ => best = Some(i),
        }
    }
    best
}

/// Computes stage 1 for one component.
fn component_fields(
    geo: &Geo,
    component: usize,
    vertices: Vec<VertexId>,
    vareas: &[f64],
    options: &FeatureOptions,
) -> ComponentFields {
    let n = vertices.len();
    let gather = |full: Vec<f64>| -> Vec<f64> {
        if full.len() == n {
            // The component is the whole mesh: local and global indices agree.
            full
        } else {
            vertices.iter().map(|v| full[v.to_usize()]).collect()
        }
    };
    let area: f64 = vertices.iter().map(|v| vareas[v.to_usize()]).sum();
    let count = options.landmarks.min(n);

    // Start farthest-point sampling at the vertex farthest from the component's first vertex,
    // a deterministic choice that lands on an extremity.
    let d0 = gather(geo.field(vertices[0]));
    let mut next = argmax(&d0).unwrap_or(0);
    let mut min_d = vec![f64::INFINITY; n];
    let mut nearest = vec![0u32; n];
    let mut landmarks = Vec::with_capacity(count);
    let mut fields = Vec::with_capacity(count);
    while landmarks.len() < count {
        let l = landmarks.len() as u32;
        let f = gather(geo.field(vertices[next]));
        // The distance to the nearest landmark so far, and its argmax (ties within
        // `FARTHEST_TIE` to the smallest index, as `argmax`), in one pass.
        let mut best: Option<usize> = None;
        for i in 0..n {
            if f[i] < min_d[i] {
                min_d[i] = f[i];
                nearest[i] = l;
            }
            match best {
                Some(b) if !farther(min_d[i], min_d[b]) => {}
                _ => best = Some(i),
            }
        }
        landmarks.push(vertices[next]);
        fields.push(f);
        match best {
            Some(i) if min_d[i] > 0.0 => next = i,
            _ => break, // every vertex is a landmark
        }
    }

    let mut weights = vec![0.0; landmarks.len()];
    for i in 0..n {
        weights[nearest[i] as usize] += vareas[vertices[i].to_usize()];
    }
    let total: f64 = weights.iter().sum();
    if total > 0.0 {
        weights.iter_mut().for_each(|w| *w /= total);
    } else {
        // A component of zero area: count vertices instead.
        let k = landmarks.len().max(1) as f64;
        weights.iter_mut().for_each(|w| *w = 1.0 / k);
    }
    let mut mean_distance = vec![0.0; n];
    for (w, f) in weights.iter().zip(&fields) {
        for (m, &d) in mean_distance.iter_mut().zip(f) {
            *m += w * d;
        }
    }
    ComponentFields {
        component,
        vertices,
        area,
        landmarks,
        fields,
        weights,
        mean_distance,
    }
}

/// Stage 1: farthest-point landmarks per component, their geodesic fields and the
/// approximate mean geodesic distance of every vertex.
///
/// Call [`crate::check_inputs`] first (done by [`crate::feature_points`]).
pub fn landmark_fields(
    mesh: &TriMesh,
    topo: &Topology,
    options: &FeatureOptions,
) -> LandmarkFields {
    let vareas = vertex_areas(mesh);
    let geo = Geo::new(mesh, topo, options.metric);
    let components = component_vertices(topo)
        .into_iter()
        .enumerate()
        .filter(|(_, vs)| !vs.is_empty())
        .map(|(c, vs)| component_fields(&geo, c, vs, &vareas, options))
        .collect();
    LandmarkFields {
        components,
        num_vertices: mesh.num_vertices(),
    }
}

/// The exact area-weighted mean geodesic distance from local vertex `i` of `comp` to the
/// component (one full geodesic field in `metric`), to measure [`ComponentFields::mean_distance`]'s
/// approximation error.
pub fn exact_mean_distance(
    mesh: &TriMesh,
    topo: &Topology,
    comp: &ComponentFields,
    i: usize,
    metric: crate::Metric,
) -> f64 {
    let vareas = vertex_areas(mesh);
    let f = Geo::new(mesh, topo, metric).field(comp.vertices[i]);
    let (mut s, mut a) = (0.0, 0.0);
    for v in &comp.vertices {
        s += vareas[v.to_usize()] * f[v.to_usize()];
        a += vareas[v.to_usize()];
    }
    if a > 0.0 { s / a } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_ties_go_to_the_lowest_index() {
        // Two distances equal but for rounding (a mirror pair of a rotated mesh): the first.
        assert_eq!(argmax(&[0.5, 2.0, 2.0 + 4e-16, 1.0]), Some(1));
        assert_eq!(argmax(&[0.5, 2.0 + 4e-16, 2.0, 1.0]), Some(1));
        // A real difference still wins.
        assert_eq!(argmax(&[0.5, 2.0, 2.0 + 1e-6, 1.0]), Some(2));
        assert_eq!(argmax(&[]), None);
        assert!(farther(1.0 + 2e-9, 1.0) && !farther(1.0 + 5e-10, 1.0));
        assert!(farther(1e-300, 0.0) && !farther(0.0, 0.0));
    }
}
