//! Stage 4: keep one prominent feature point per salient part (geodesic local maxima of the
//! sum of geodesic distances) and map it to a mesh vertex.

use std::collections::BinaryHeap;

use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

use crate::fields::{ComponentFields, LandmarkFields};
use crate::geo::Geo;
use crate::hull::CoarsePoints;
use crate::{FeatureOptions, Selection};

/// A prominent feature point.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FeaturePoint {
    /// The mesh vertex.
    pub vertex: VertexId,
    /// Its position.
    pub position: DVec3,
    /// The filter's score: the (approximate) area-weighted mean geodesic distance from the
    /// vertex to its component, in mesh units. Larger means farther out on a part.
    pub score: f64,
    /// How far the point stands out, as a multiple of the filter radius (see
    /// [`FeatureOptions::min_protrusion`] and [`Selection`]).
    pub protrusion: f64,
    /// The connected component (as in [`ComponentFields::component`]).
    pub component: usize,
    /// The lowest-numbered coarse feature point that led to this vertex (itself unless
    /// [`FeatureOptions::snap_to_maximum`] moved it).
    pub coarse: VertexId,
}

/// The filter's neighbourhood radius for a component of area `area`:
/// `radius_factor * sqrt(0.005 * area)`.
pub fn filter_radius(area: f64, options: &FeatureOptions) -> f64 {
    options.radius_factor * (0.005 * area).sqrt()
}

/// Orders `(score, vertex)` pairs: larger score first, then smaller id.
fn beats(sa: f64, a: u32, sb: f64, b: u32) -> bool {
    sa > sb || (sa == sb && a < b)
}

/// Steepest ascent on the score along mesh edges, from local index `start`.
fn climb(topo: &Topology, comp: &ComponentFields, local_of: &[u32], start: usize) -> usize {
    let s = &comp.mean_distance;
    let mut cur = start;
    loop {
        let v = comp.vertices[cur];
        let mut best = cur;
        for &w in topo.vertex_neighbors(v) {
            let lw = local_of[w as usize];
            if lw == u32::MAX {
                continue;
            }
            let lw = lw as usize;
            if beats(s[lw], comp.vertices[lw].0, s[best], comp.vertices[best].0) {
                best = lw;
            }
        }
        if best == cur {
            return cur;
        }
        cur = best;
    }
}

/// Topographic prominence of the score at local index `m`: the drop below `s(m)` that a path
/// from `m` to any vertex with a higher score must go through (the minimax path found by a
/// max-heap flood), or `s(m) - min s` for the component's maximum. Zero if `m` is not a local
/// maximum.
///
/// `seen` (one entry per local vertex) marks the flood's vertices with `stamp`, which must
/// differ from every value in it: one array serves all the floods of a component.
fn prominence(
    topo: &Topology,
    comp: &ComponentFields,
    local_of: &[u32],
    m: usize,
    seen: &mut [u32],
    stamp: u32,
) -> f64 {
    let s = &comp.mean_distance;
    let vm = comp.vertices[m].0;
    let mut heap = BinaryHeap::new();
    seen[m] = stamp;
    heap.push(Peak(s[m], comp.vertices[m].0, m));
    let mut saddle = s[m];
    while let Some(Peak(sv, v, lv)) = heap.pop() {
        if v != vm && beats(sv, v, s[m], vm) {
            break;
        }
        saddle = saddle.min(sv);
        for &w in topo.vertex_neighbors(comp.vertices[lv]) {
            let lw = local_of[w as usize];
            if lw != u32::MAX && seen[lw as usize] != stamp {
                seen[lw as usize] = stamp;
                heap.push(Peak(s[lw as usize], w, lw as usize));
            }
        }
    }
    s[m] - saddle
}

/// Max-heap entry `(score, vertex, local index)`: higher score first, then smaller id.
#[derive(Copy, Clone, PartialEq)]
struct Peak(f64, u32, usize);
impl Eq for Peak {}
impl Ord for Peak {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0).then_with(|| o.1.cmp(&self.1))
    }
}
impl PartialOrd for Peak {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

/// Stage 4 for one component; `local_of` maps a global vertex to its local index in `comp`
/// (`u32::MAX` outside).
fn filter_component(
    mesh: &TriMesh,
    topo: &Topology,
    geo: Option<&Geo>,
    comp: &ComponentFields,
    coarse: &[VertexId],
    local_of: &[u32],
    options: &FeatureOptions,
) -> Vec<FeaturePoint> {
    let s = &comp.mean_distance;
    let r = filter_radius(comp.area, options);
    if r.is_nan() || r <= 0.0 {
        return Vec::new();
    }
    // (candidate local index, lowest coarse vertex that reached it)
    let mut cand: Vec<(usize, VertexId)> = coarse
        .iter()
        .filter_map(|&v| {
            let l = local_of[v.to_usize()];
            (l != u32::MAX).then_some((l as usize, v))
        })
        .map(|(l, v)| {
            let t = if options.snap_to_maximum {
                climb(topo, comp, local_of, l)
            } else {
                l
            };
            (t, v)
        })
        .collect();
    cand.sort_unstable();
    cand.dedup_by_key(|c| c.0);

    // Highest score first: a candidate within the radius of a higher one cannot be a maximum,
    // so every vertex a search settles is marked and later candidates there are rejected
    // without a search of their own (symmetric distances make this exact).
    cand.sort_by(|a, b| {
        let (va, vb) = (comp.vertices[a.0], comp.vertices[b.0]);
        s[b.0].total_cmp(&s[a.0]).then(va.cmp(&vb))
    });
    let mut covered = vec![false; comp.vertices.len()];
    // The prominence floods' marks (see [`prominence`]).
    let mut seen = match options.selection {
        Selection::Prominence => vec![0u32; comp.vertices.len()],
        Selection::RadiusMaximum => Vec::new(),
    };
    let mut stamp = 0u32;
    let mut out = Vec::new();
    for &(c, from) in &cand {
        if covered[c] {
            continue;
        }
        let vc = comp.vertices[c];
        let sc = s[c];
        let protrusion = match options.selection {
            Selection::RadiusMaximum => {
                let mut min_s = sc;
                let mut is_max = true;
                let Some(geo) = geo else {
                    continue; // not reached: the solver exists for this selection
                };
                // Every vertex the search reaches is within `r` of this candidate, which
                // outscores every later one, so any later candidate there is no maximum:
                // marking only the vertices reached before the search stops (at the first
                // higher score) is still exact.
                geo.ball_visit(vc, r, |v| {
                    let i = local_of[v.to_usize()];
                    if i == u32::MAX {
                        return true;
                    }
                    let i = i as usize;
                    covered[i] = true;
                    if v != vc && beats(s[i], v.0, sc, vc.0) {
                        is_max = false;
                        return false;
                    }
                    min_s = min_s.min(s[i]);
                    true
                });
                if !is_max {
                    continue;
                }
                ((sc - min_s) / r).clamp(0.0, 1.0)
            }
            Selection::Prominence => {
                stamp += 1;
                prominence(topo, comp, local_of, c, &mut seen, stamp) / r
            }
        };
        if protrusion >= options.min_protrusion {
            out.push(FeaturePoint {
                vertex: vc,
                position: mesh.position(vc),
                score: sc,
                protrusion,
                component: comp.component,
                coarse: from,
            });
        }
    }
    out
}

/// Stage 4 for every component. The result is sorted by descending score, then vertex id.
pub fn filter(
    mesh: &TriMesh,
    topo: &Topology,
    fields: &LandmarkFields,
    coarse: &CoarsePoints,
    options: &FeatureOptions,
) -> Vec<FeaturePoint> {
    let mut local_of = vec![u32::MAX; mesh.num_vertices()];
    // The solver is only needed for the radius test.
    let geo = (options.selection == Selection::RadiusMaximum)
        .then(|| Geo::new(mesh, topo, options.metric));
    let mut out = Vec::new();
    for (comp, pts) in fields.components.iter().zip(&coarse.components) {
        for (i, v) in comp.vertices.iter().enumerate() {
            local_of[v.to_usize()] = i as u32;
        }
        out.extend(filter_component(
            mesh,
            topo,
            geo.as_ref(),
            comp,
            pts,
            &local_of,
            options,
        ));
        for v in &comp.vertices {
            local_of[v.to_usize()] = u32::MAX;
        }
    }
    out.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.vertex.cmp(&b.vertex)));
    out
}
