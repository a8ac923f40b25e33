//! Cutting a part along boundary sections (§3.5, last step).
//!
//! The part is the edge-connected set of faces reachable from the feature point without
//! crossing a boundary contour, i.e. the faces on the feature point's side of the contours.
//! Each face the contours pass through is split by its plane; it goes to the part when more
//! than half of its area lies on the feature's side (the negative side of the plane, since
//! normals point along the marching direction, away from the feature point).

use meshseg_mesh_core::{DVec3, FaceId, Topology, TriMesh, VertexId};

use crate::section::{CrossSection, Plane};

/// A cut: a boundary plane and the section traced in it.
#[derive(Copy, Clone, Debug)]
pub struct Cut<'a> {
    /// The marching plane at the boundary.
    pub plane: Plane,
    /// Its cross-section (the contour the part is cut along).
    pub section: &'a CrossSection,
}

/// The faces of the part, as a per-face membership mask.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// `true` for the faces of the part, indexed by face.
    pub mask: Vec<bool>,
    /// The part's faces, ascending.
    pub faces: Vec<FaceId>,
    /// The part's area.
    pub area: f64,
}

/// Marks the faces reachable from `seeds` by shared edges without entering a `blocked` face.
pub fn flood(topo: &Topology, seeds: &[FaceId], blocked: &[bool]) -> Vec<bool> {
    flood_with(topo, seeds, |f| blocked[f]).0
}

/// Area of the part of triangle `tri` on the negative side of `plane`.
pub fn negative_area(tri: [DVec3; 3], plane: &Plane) -> f64 {
    let d = tri.map(|p| plane.signed_distance(p));
    let total = 0.5 * (tri[1] - tri[0]).cross(tri[2] - tri[0]).length();
    let neg: Vec<usize> = (0..3).filter(|&i| d[i] < 0.0).collect();
    let clip = |apex: usize| {
        // The small triangle at corner `apex`, cut off by the plane.
        let (b, c) = ((apex + 1) % 3, (apex + 2) % 3);
        let ta = d[apex] / (d[apex] - d[b]);
        let tc = d[apex] / (d[apex] - d[c]);
        let pb = tri[apex] + (tri[b] - tri[apex]) * ta;
        let pc = tri[apex] + (tri[c] - tri[apex]) * tc;
        0.5 * (pb - tri[apex]).cross(pc - tri[apex]).length()
    };
    match neg.len() {
        0 => 0.0,
        3 => total,
        1 => clip(neg[0]).min(total),
        _ => {
            let pos = (0..3).find(|&i| d[i] >= 0.0).unwrap_or(0);
            (total - clip(pos)).max(0.0)
        }
    }
}

/// The part cut off by `cuts` on the side of the feature vertex `seed`: the faces reachable
/// from the faces around `seed` without entering a face crossed by a cut, plus each crossed
/// face with more than half of its area on the feature's side of its plane.
///
/// A crossed face that lies in several cuts is decided by the first. The part may be empty
/// (every face around `seed` is crossed) or the whole rest of the mesh (the cuts do not
/// separate `seed`); callers decide what to keep.
pub fn cut_part(mesh: &TriMesh, topo: &Topology, seed: VertexId, cuts: &[Cut<'_>]) -> Part {
    const FREE: u8 = 0;
    const CROSSED: u8 = 1;
    const DECIDED: u8 = 2;
    let nf = mesh.num_faces();
    let mut crossed = vec![FREE; nf];
    for c in cuts {
        for f in &c.section.faces {
            crossed[f.to_usize()] = CROSSED;
        }
    }
    let seeds: Vec<FaceId> = if seed.to_usize() < mesh.num_vertices() {
        topo.vertex_faces(seed).iter().map(|&f| FaceId(f)).collect()
    } else {
        Vec::new()
    };
    let (mut mask, reached) = flood_with(topo, &seeds, |f| crossed[f] != FREE);
    if reached > 0 {
        for c in cuts {
            for &f in &c.section.faces {
                let i = f.to_usize();
                if crossed[i] == DECIDED {
                    continue;
                }
                crossed[i] = DECIDED;
                let tri = mesh.triangle(f);
                let total = mesh.face_area(f);
                if negative_area(tri, &c.plane) > 0.5 * total {
                    mask[i] = true;
                }
            }
        }
    }
    let faces = marked(&mask);
    let area = faces.iter().map(|&f| mesh.face_area(f)).sum();
    Part { mask, faces, area }
}

/// [`flood`] with the blocked faces given by a predicate; also returns how many faces it
/// reached.
fn flood_with(
    topo: &Topology,
    seeds: &[FaceId],
    blocked: impl Fn(usize) -> bool,
) -> (Vec<bool>, usize) {
    let nf = topo.num_faces();
    let mut seen = vec![false; nf];
    let mut stack: Vec<u32> = Vec::new();
    let mut reached = 0;
    for &s in seeds {
        let i = s.to_usize();
        if i < nf && !blocked(i) && !seen[i] {
            seen[i] = true;
            reached += 1;
            stack.push(s.0);
        }
    }
    let nbr = topo.face_neighbors_raw();
    while let Some(f) = stack.pop() {
        for &g in &nbr[f as usize] {
            if g != u32::MAX && !blocked(g as usize) && !seen[g as usize] {
                seen[g as usize] = true;
                reached += 1;
                stack.push(g);
            }
        }
    }
    (seen, reached)
}

/// The faces marked in `mask`, ascending. Runs of eight unmarked faces are skipped at once.
fn marked(mask: &[bool]) -> Vec<FaceId> {
    let mut faces = Vec::new();
    let mut chunks = mask.chunks_exact(8);
    let mut base = 0;
    for chunk in &mut chunks {
        if chunk.iter().any(|&m| m) {
            for (k, &m) in chunk.iter().enumerate() {
                if m {
                    faces.push(FaceId::new(base + k));
                }
            }
        }
        base += 8;
    }
    for (k, &m) in chunks.remainder().iter().enumerate() {
        if m {
            faces.push(FaceId::new(base + k));
        }
    }
    faces
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::section::SectionTracer;
    use test_meshes::shapes::closed_cylinder as cylinder;

    #[test]
    fn clipped_areas() {
        let tri = [
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let plane = Plane::new(DVec3::new(1.0, 0.0, 0.0), DVec3::X).unwrap();
        // x < 1 holds 3/4 of the triangle.
        assert!((negative_area(tri, &plane) - 1.5).abs() < 1e-12);
        let flipped = Plane::new(DVec3::new(1.0, 0.0, 0.0), -DVec3::X).unwrap();
        assert!((negative_area(tri, &flipped) - 0.5).abs() < 1e-12);
        let far = Plane::new(DVec3::new(5.0, 0.0, 0.0), DVec3::X).unwrap();
        assert_eq!(negative_area(tri, &far), 2.0);
    }

    #[test]
    fn cut_a_cylinder() {
        // Cut the top of a cylinder (seed: the top centre vertex) at z = 3.1.
        let m = cylinder(1.0, 4.0, 24, 8);
        let t = Topology::new(&m).unwrap();
        let top = VertexId::new(m.num_vertices() - 1);
        let plane = Plane::new(DVec3::new(1.0, 0.0, 3.1), -DVec3::Z).unwrap();
        let mut tr = SectionTracer::new(&m, &t);
        let start = (0..m.num_faces())
            .map(FaceId::new)
            .find(|&f| tr.crosses(&plane, f))
            .unwrap();
        let s = tr.trace(&plane, start).unwrap();
        let part = cut_part(&m, &t, top, &[Cut { plane, section: &s }]);
        // The band at z 3..3.5 is crossed; 3.1 is nearer its bottom so its faces mostly lie
        // above: the part is the cap, the top band and the crossed band.
        for f in 0..m.num_faces() {
            let c = m.face_centroid(FaceId::new(f));
            assert_eq!(part.mask[f], c.z > 3.0, "face {f} at {c:?}");
        }
        // The cap (a 24-gon) and a unit of the side (24 rectangles of width 2 sin(pi / 24)).
        let a = std::f64::consts::PI / 24.0;
        let expected = 12.0 * (2.0 * a).sin() + 24.0 * 2.0 * a.sin();
        assert!((part.area - expected).abs() < 1e-9, "{}", part.area);
        // Without a cut the flood takes everything.
        let all = cut_part(&m, &t, top, &[]);
        assert_eq!(all.faces.len(), m.num_faces());
    }
}
