use super::*;
use std::f64::consts::{PI, TAU};

/// A torus (major radius 3) whose tube is thick (radius 1.5) for |theta| <= 0.7 and thin
/// (radius 0.3) elsewhere: the thin arc is a handle attached to the thick "body" at both ends.
/// `rings` rings around the major circle, `seg` vertices around the tube.
fn handle_torus(rings: usize, seg: usize) -> TriMesh {
    let mut p = Vec::new();
    for i in 0..rings {
        let th = TAU * i as f64 / rings as f64;
        let wrapped = if th > PI { th - TAU } else { th };
        let r = if wrapped.abs() <= 0.7 { 1.5 } else { 0.3 };
        for j in 0..seg {
            let ph = TAU * j as f64 / seg as f64;
            let rr = 3.0 + r * ph.cos();
            p.push(DVec3::new(rr * th.cos(), rr * th.sin(), r * ph.sin()));
        }
    }
    let id = |i: usize, j: usize| ((i % rings) * seg + j % seg) as u32;
    let mut f = Vec::new();
    for i in 0..rings {
        for j in 0..seg {
            f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriMesh::new(p, f).unwrap()
}

/// Shortest edge path from `from` to `to` (Dijkstra distances from `from`, then a walk back
/// from `to` along tight edges), as positions from `from`.
fn edge_path(mesh: &TriMesh, topo: &Topology, from: VertexId, to: VertexId) -> Option<Vec<DVec3>> {
    let d = meshseg_geodesic::dijkstra(mesh, topo, &[from]);
    if !d[to.to_usize()].is_finite() {
        return None;
    }
    let pos = mesh.positions();
    let mut cur = to.0;
    let mut out = vec![pos[cur as usize]];
    while cur != from.0 {
        let next = topo
            .vertex_neighbors(VertexId(cur))
            .iter()
            .copied()
            .filter(|&w| d[w as usize] < d[cur as usize])
            .min_by(|&a, &b| {
                let la = d[a as usize] + (pos[a as usize] - pos[cur as usize]).length();
                let lb = d[b as usize] + (pos[b as usize] - pos[cur as usize]).length();
                la.total_cmp(&lb).then(a.cmp(&b))
            })?;
        cur = next;
        out.push(pos[cur as usize]);
    }
    out.reverse();
    Some(out)
}

#[test]
fn handle_is_cut_at_both_ends() {
    let (rings, seg) = (96, 24);
    let m = handle_torus(rings, seg);
    let t = Topology::new(&m).unwrap();
    let feature = VertexId::new(48 * seg); // theta = pi, outer equator
    let target = VertexId(0); // theta = 0, on the thick part
    let path = edge_path(&m, &t, feature, target).unwrap();
    let mut find = |m: &TriMesh, t: &Topology, a, b| edge_path(m, t, a, b);
    let ex = extract_part(
        &m,
        &t,
        feature,
        target,
        &path,
        &mut find,
        &RingOptions::PAPER,
    );
    assert_eq!(ex.outcome, Outcome::Separated);
    assert_eq!(ex.marches.len(), 2, "one cut at each end of the handle");
    let part = ex.part.unwrap();
    // Faces are numbered 2 * (ring * seg + j): the ring of face f is f / (2 seg).
    for f in 0..m.num_faces() {
        let ring = f / (2 * seg);
        let th = TAU * (ring as f64 + 0.5) / rings as f64;
        let wrapped = if th > PI { th - TAU } else { th };
        if wrapped.abs() < 0.7 {
            assert!(!part.mask[f], "body face {f} (ring {ring}) in the handle");
        } else if wrapped.abs() > 1.2 {
            assert!(
                part.mask[f],
                "handle face {f} (ring {ring}) not in the handle"
            );
        }
    }
    // The two cuts are near the two ends of the handle (theta = +0.7 and -0.7).
    let mut ends: Vec<f64> = ex
        .marches
        .iter()
        .map(|pm| {
            let p = pm.march.boundary_sample().unwrap().point;
            p.y.atan2(p.x)
        })
        .collect();
    ends.sort_by(f64::total_cmp);
    assert!(ends[0] < -0.7 && ends[0] > -1.2, "{ends:?}");
    assert!(ends[1] > 0.7 && ends[1] < 1.2, "{ends:?}");
}

#[test]
fn without_the_loop_a_handle_is_not_separated() {
    let (rings, seg) = (96, 24);
    let m = handle_torus(rings, seg);
    let t = Topology::new(&m).unwrap();
    let feature = VertexId::new(48 * seg);
    let target = VertexId(0);
    let path = edge_path(&m, &t, feature, target).unwrap();
    let mut find = |m: &TriMesh, t: &Topology, a, b| edge_path(m, t, a, b);
    let opts = RingOptions::PAPER.with_rings(false);
    let ex = extract_part(&m, &t, feature, target, &path, &mut find, &opts);
    assert_eq!(ex.outcome, Outcome::NotSeparated);
    assert!(ex.part.is_none());
    // One cut only, and with max_cuts = 1 the loop stops with a path still left.
    let opts = RingOptions::PAPER.with_max_cuts(1);
    let ex = extract_part(&m, &t, feature, target, &path, &mut find, &opts);
    assert_eq!(ex.outcome, Outcome::NotSeparated);
    assert_eq!(ex.marches.len(), 1);
}

#[test]
fn connectivity_without_removed_faces() {
    // A torus of 12 rings: removing one ring of faces leaves it connected the other way
    // round; removing two rings apart splits it.
    let (rings, seg) = (12, 8);
    let mesh = handle_torus(rings, seg);
    let topo = Topology::new(&mesh).unwrap();
    let ring_faces = |i: usize| (2 * seg * i)..(2 * seg * (i + 1));
    let (a, b) = (VertexId(0), VertexId((6 * seg) as u32));
    let mut removed = vec![false; mesh.num_faces()];
    assert!(connected_without(&mesh, &topo, &removed, a, b));
    ring_faces(2).for_each(|f| removed[f] = true);
    assert!(connected_without(&mesh, &topo, &removed, a, b));
    ring_faces(9).for_each(|f| removed[f] = true);
    assert!(!connected_without(&mesh, &topo, &removed, a, b));
    assert!(connected_without(&mesh, &topo, &removed, a, a));
    // Vertices out of range are not connected to anything.
    assert!(!connected_without(
        &mesh,
        &topo,
        &removed,
        a,
        VertexId(u32::MAX)
    ));
}
