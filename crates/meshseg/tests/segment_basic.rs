//! The pipeline on small generated meshes: no errors on odd inputs, deterministic output.

use meshseg::mesh::{DVec3, TriMesh};
use meshseg::{Params, SegmentError, segment};
use std::f64::consts::TAU;

/// A closed cylinder along z with fan caps.
fn cylinder(
    r: f64,
    h: f64,
    seg: usize,
    rings: usize,
    offset: DVec3,
) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for k in 0..=rings {
        let z = h * k as f64 / rings as f64;
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(offset + DVec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let bottom = p.len() as u32;
    p.push(offset);
    let top = p.len() as u32;
    p.push(offset + DVec3::new(0.0, 0.0, h));
    let id = |k: usize, i: usize| (k * seg + i % seg) as u32;
    let mut f = Vec::new();
    for k in 0..rings {
        for i in 0..seg {
            f.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            f.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    for i in 0..seg {
        f.push([bottom, id(0, i + 1), id(0, i)]);
        f.push([top, id(rings, i), id(rings, i + 1)]);
    }
    (p, f)
}

#[test]
fn empty_mesh_is_an_error() {
    let m = TriMesh::new(Vec::new(), Vec::new()).unwrap();
    assert!(matches!(
        segment(&m, &Params::DEFAULT),
        Err(SegmentError::EmptyMesh)
    ));
}

#[test]
fn two_components_and_open_meshes_segment() {
    let (mut p, mut f) = cylinder(1.0, 6.0, 24, 24, DVec3::ZERO);
    let (p2, f2) = cylinder(0.5, 3.0, 16, 12, DVec3::new(5.0, 0.0, 0.0));
    let n = p.len() as u32;
    p.extend(p2);
    f.extend(f2.iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    let m = TriMesh::new(p.clone(), f.clone()).unwrap();
    // Faces of the first cylinder come first; the middle ring of each is its body.
    let first = 24 * 24 * 2 + 2 * 24;
    let (body_a, body_b) = (2 * 24 * 12, first + 2 * 16 * 6);
    for params in [Params::PAPER, Params::DEFAULT] {
        let a = segment(&m, &params).unwrap();
        assert_eq!(a.labels.len(), m.num_faces());
        assert!(a.labels.iter().all(|&l| l < a.num_labels));
        // Separate objects are separate segments: the first one's body is 0, the second's has
        // a label of its own, and no label is shared between the two.
        assert_eq!(a.labels[body_a], 0);
        assert_ne!(a.labels[body_b], 0);
        let labels_of = |r: std::ops::Range<usize>| {
            a.labels[r]
                .iter()
                .copied()
                .collect::<std::collections::BTreeSet<u32>>()
        };
        let (la, lb) = (labels_of(0..first), labels_of(first..m.num_faces()));
        assert!(la.is_disjoint(&lb), "{la:?} and {lb:?}");
        let b = segment(&m, &params).unwrap();
        assert_eq!(a.labels, b.labels, "deterministic");
    }
    // Drop the caps of the first cylinder: an open tube.
    let open: Vec<[u32; 3]> = f
        .iter()
        .copied()
        .filter(|t| !(t.contains(&(n - 2)) || t.contains(&(n - 1))))
        .collect();
    let m = TriMesh::new(p, open).unwrap();
    let s = segment(&m, &Params::DEFAULT).unwrap();
    assert_eq!(s.labels.len(), m.num_faces());
}

/// A closed surface of revolution around z through the rings `(z, r)` (poles at both ends).
fn revolution(rings: &[(f64, f64)], seg: usize) -> TriMesh {
    let mut p = vec![DVec3::new(0.0, 0.0, rings[0].0)];
    for &(z, r) in &rings[1..rings.len() - 1] {
        for i in 0..seg {
            let a = TAU * i as f64 / seg as f64;
            p.push(DVec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let last = p.len() as u32;
    p.push(DVec3::new(0.0, 0.0, rings[rings.len() - 1].0));
    let n = rings.len() - 2;
    let id = |k: usize, i: usize| (1 + k * seg + i % seg) as u32;
    let mut f = Vec::new();
    for i in 0..seg {
        f.push([0, id(0, i + 1), id(0, i)]);
        f.push([last, id(n - 1, i), id(n - 1, i + 1)]);
    }
    for k in 0..n - 1 {
        for i in 0..seg {
            f.push([id(k, i), id(k, i + 1), id(k + 1, i + 1)]);
            f.push([id(k, i), id(k + 1, i + 1), id(k + 1, i)]);
        }
    }
    TriMesh::new(p, f).unwrap()
}

/// A finger on an arm on a body: the default preset cuts the finger at its base and, as an
/// outer part, the arm at the body; the paper's single cut gives one part only.
#[test]
fn outer_part_is_cut_at_the_next_boundary() {
    // Rings every 0.05: a hemispherical tip, r = 0.15 up to z = 1, 0.4 up to z = 2, 1.2 up
    // to z = 4, with flat steps (two rings at z = 1 and at z = 2).
    let radius = |i: usize| match i {
        0..=2 => {
            let z = i as f64 * 0.05;
            (0.15f64.powi(2) - (0.15 - z).powi(2)).sqrt()
        }
        3..=20 => 0.15,
        21..=40 => 0.4,
        _ => 1.2,
    };
    let mut rings = vec![(0.0, 0.0)];
    for i in 1..80 {
        let z = i as f64 * 0.05;
        if i == 20 || i == 40 {
            rings.push((z, radius(i)));
            rings.push((z, radius(i + 1)));
        } else {
            rings.push((z, radius(i)));
        }
    }
    rings.push((4.0, 0.0));
    let m = revolution(&rings, 32);
    let topo = meshseg::segment::topology(&m).unwrap();
    let feature = |v: usize| meshseg::segment::Feature {
        vertex: meshseg::mesh::VertexId::new(v),
        position: m.positions()[v],
        score: 1.0,
    };
    let features = [feature(0), feature(m.num_vertices() - 1)];
    let label_at = |s: &meshseg::Segmentation, z: f64| -> Vec<u32> {
        let mut l: Vec<u32> = m
            .faces()
            .iter()
            .enumerate()
            .filter(|(_, t)| {
                let c = t.iter().map(|&v| m.positions()[v as usize].z).sum::<f64>() / 3.0;
                (c - z).abs() < 0.04
            })
            .map(|(f, _)| s.labels[f])
            .collect();
        l.sort();
        l.dedup();
        l
    };
    let s = meshseg::segment_with_features(&m, &topo, &features, &Params::DEFAULT).unwrap();
    let (finger, arm, body) = (label_at(&s, 0.5), label_at(&s, 1.5), label_at(&s, 3.0));
    assert_eq!(finger.len(), 1, "{finger:?}");
    assert_eq!(arm.len(), 1, "{arm:?}");
    // The whole arm, not the arm and a sliver of it: every section of the arm's cylinder has
    // the same area, and none of them is a neck (`meshseg_plane_march::Neck::flat`).
    for z in [1.1, 1.3, 1.7, 1.9] {
        assert_eq!(label_at(&s, z), arm, "z = {z}");
    }
    assert_eq!(body, vec![0]);
    assert!(finger[0] != 0 && arm[0] != 0 && finger != arm);
    assert!(s.results[0].outer.iter().any(|o| o.label == Some(arm[0])));
    let p = meshseg::segment_with_features(&m, &topo, &features, &Params::PAPER).unwrap();
    assert!(p.results[0].outer.is_empty());
    assert_eq!(
        label_at(&p, 1.5),
        vec![0],
        "the paper leaves the arm with the body"
    );

    // The tip alone: the paper has no path to march on; the default marches to the farthest
    // vertex (the other pole) and cuts the same finger.
    let lone = [feature(0)];
    let p = meshseg::segment_with_features(&m, &topo, &lone, &Params::PAPER).unwrap();
    assert_eq!(p.num_labels, 1);
    assert_eq!(
        p.results[0].dropped,
        Some(meshseg::segment::Dropped::NoTarget)
    );
    let d = meshseg::segment_with_features(&m, &topo, &lone, &Params::DEFAULT).unwrap();
    assert_eq!(d.results[0].target, None);
    assert_eq!(
        d.results[0].target_vertex,
        Some(meshseg::mesh::VertexId::new(m.num_vertices() - 1))
    );
    assert_eq!(label_at(&d, 0.5), finger);

    // A second feature point on the finger (z = 0.5): the straightest path from the tip is
    // the short one to it; the default only takes targets at least 0.75 as far as the
    // farthest, so the tip still marches to the far pole and the finger is cut.
    let near = [
        feature(0),
        feature(m.num_vertices() - 1),
        feature(1 + 9 * 32),
    ];
    let mut all = Params::DEFAULT;
    all.targets.min_fraction = 0.0;
    let a = meshseg::segment_with_features(&m, &topo, &near, &all).unwrap();
    assert_eq!(a.results[0].target, Some(2));
    let d = meshseg::segment_with_features(&m, &topo, &near, &Params::DEFAULT).unwrap();
    assert_eq!(d.results[0].target, Some(1));
    assert_eq!(label_at(&d, 0.5), finger);
}

/// Two balls joined by a thin neck, marched from the bigger one's pole only: its part (the
/// bigger ball) is over half the mesh but cut along a tiny section; the large-part rule keeps
/// the cut (as does, here, `max_first_part_fraction`), the paper's half-mesh limit drops it.
#[test]
fn large_part_behind_a_thin_section_is_kept() {
    let ball = |z: f64, c: f64, r: f64| (r * r - (z - c) * (z - c)).max(0.0).sqrt();
    let mut rings = vec![(0.0, 0.0)];
    for i in 1..88 {
        let z = i as f64 * 0.05;
        rings.push((z, ball(z, 1.0, 1.0).max(ball(z, 3.5, 0.9)).max(0.1)));
    }
    rings.push((4.4, 0.0));
    let m = revolution(&rings, 32);
    let topo = meshseg::segment::topology(&m).unwrap();
    let lone = [meshseg::segment::Feature {
        vertex: meshseg::mesh::VertexId::new(0),
        position: m.positions()[0],
        score: 1.0,
    }];
    // Without the axis march and the crease parts (this body of revolution has more steps
    // along its axis, and the neck meets the balls along concave creases).
    let plain = Params::DEFAULT
        .without(meshseg::Extension::AxisMarch)
        .without(meshseg::Extension::CreaseParts);
    assert_eq!(
        meshseg::segment_with_features(&m, &topo, &lone, &plain)
            .unwrap()
            .num_labels,
        2
    );
    // A feature point alone on its component has no other feature point to march to: without
    // the lone target (the farthest vertex) it has no march, and nothing is cut. (The shape
    // that needs `Extension::LoneTarget`, which changes no model of the benchmark.)
    let no_lone = plain.clone().without(meshseg::Extension::LoneTarget);
    let s = meshseg::segment_with_features(&m, &topo, &lone, &no_lone).unwrap();
    assert_eq!(s.num_labels, 1);
    // The large-part rule alone.
    let mut large = plain.clone();
    large.labels.max_first_part_fraction = 0.5;
    let s = meshseg::segment_with_features(&m, &topo, &lone, &large).unwrap();
    assert_eq!(s.num_labels, 2, "{:?}", s.results[0].dropped);
    let part = s.results[0]
        .extraction
        .as_ref()
        .unwrap()
        .part
        .as_ref()
        .unwrap();
    assert!(part.area > 0.5 * m.total_area());
    let mut strict = large.clone();
    strict.labels.large_part_fraction = 0.5;
    strict.labels.large_part_section = 0.0;
    let s = meshseg::segment_with_features(&m, &topo, &lone, &strict).unwrap();
    assert_eq!(s.num_labels, 1);
    assert_eq!(
        s.results[0].dropped,
        Some(meshseg::segment::Dropped::Rule(
            meshseg::part_labels::Reason::TooLarge
        ))
    );
}

/// A big head on a neck on a squat body: the head, cut at the neck, is more than half
/// of the mesh. The default keeps it as the head's feature point's own part
/// (`Params::max_first_part_fraction`); with that limit at `max_part_fraction` it is dropped.
#[test]
fn a_head_larger_than_the_body_is_still_a_part() {
    let mut rings = vec![(0.0, 0.0)];
    // A flat bottom, a drum (r = 1) up to z = 0.6, its flat top in to the neck.
    rings.extend((1..=4).map(|i| (0.0, 0.25 * i as f64)));
    rings.extend((1..=6).map(|i| (0.1 * i as f64, 1.0)));
    rings.extend((1..=3).map(|i| (0.6, 1.0 - 0.5 * i as f64 / 4.0)));
    // The neck (r = 0.5, a section too wide for `Params::large_part_section`) up to the
    // head, a unit sphere around z = 2.
    let z0 = 2.0 - (1.0f64 - 0.25).sqrt();
    rings.extend((0..=8).map(|i| (0.6 + (z0 - 0.6) * i as f64 / 8.0, 0.5)));
    let a0 = (0.5f64).asin();
    for i in 1..40 {
        let a = a0 + (std::f64::consts::PI - a0) * i as f64 / 40.0;
        rings.push((2.0 - a.cos(), a.sin()));
    }
    rings.push((3.0, 0.0));
    let m = revolution(&rings, 32);
    let topo = meshseg::segment::topology(&m).unwrap();
    let top = m.num_vertices() - 1;
    let feature = |v: usize| meshseg::segment::Feature {
        vertex: meshseg::mesh::VertexId::new(v),
        position: m.positions()[v],
        score: 1.0,
    };
    // The head's tip alone (it marches to the farthest vertex, the bottom's centre): nothing
    // cuts the body from its own side.
    let features = [feature(top)];
    let areas = m.face_areas();
    let total: f64 = areas.iter().sum();
    let head_area = |s: &meshseg::Segmentation| -> f64 {
        let l = s.labels[topo.vertex_faces(meshseg::mesh::VertexId::new(top))[0] as usize];
        (0..m.num_faces())
            .filter(|&f| s.labels[f] == l)
            .map(|f| areas[f])
            .sum()
    };
    // Without the axis march (the drum steps to the neck along the axis) and the crease
    // parts (the drum's flat top meets the neck at a right angle, a concave crease loop).
    let no_axis = Params::DEFAULT
        .without(meshseg::Extension::AxisMarch)
        .without(meshseg::Extension::CreaseParts);
    let s = meshseg::segment_with_features(&m, &topo, &features, &no_axis).unwrap();
    let frac = head_area(&s) / total;
    assert_eq!(s.num_labels, 2);
    assert!(frac > 0.5 && frac < 0.7, "{frac}");
    let mut strict = no_axis.clone();
    strict.labels.max_first_part_fraction = Params::DEFAULT.labels.max_part_fraction;
    let p = meshseg::segment_with_features(&m, &topo, &features, &strict).unwrap();
    assert_eq!(p.num_labels, 1);
    assert_eq!(
        p.results[0].dropped,
        Some(meshseg::segment::Dropped::Rule(
            meshseg::part_labels::Reason::TooLarge
        ))
    );
}

/// A surface pinched along an edge (four faces of one connected sheet on it, as a simplifier
/// can leave): split once into a manifold mesh and segmented, where it used to split into the
/// same mesh again and again until the stack overflowed.
#[test]
fn a_surface_pinched_along_an_edge_segments() {
    // A flat grid of 3 x 8 vertices, its inner edge (13, 14) glued onto the inner edge (9, 10).
    let id = |r: u32, c: u32| match r * 8 + c {
        13 => 9,
        14 => 10,
        v => v,
    };
    let positions: Vec<[f64; 3]> = (0..24)
        .map(|v| [(v % 8) as f64, (v / 8) as f64, 0.0])
        .collect();
    let mut faces = Vec::new();
    for r in 0..2 {
        for c in 0..7 {
            let (a, b, cc, d) = (id(r, c), id(r, c + 1), id(r + 1, c + 1), id(r + 1, c));
            faces.push([a, b, cc]);
            faces.push([a, cc, d]);
        }
    }
    let mesh = meshseg::mesh::TriMesh::from_arrays(&positions, &faces).unwrap();
    // The split: one non-manifold edge, cut apart into a manifold mesh of the same faces.
    let sheets = meshseg::mesh::sheets::split(&mesh).expect("the pinched edge is split");
    assert_eq!(sheets.non_manifold_edges, 1);
    assert_eq!(sheets.mesh.num_faces(), mesh.num_faces());
    assert!(sheets.duplicates.is_empty());
    meshseg::mesh::Topology::new(&sheets.mesh).expect("the split mesh is manifold");
    let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT).unwrap();
    assert_eq!(seg.labels.len(), mesh.num_faces());
    assert!(seg.labels.iter().all(|&l| l < seg.num_labels));
    // The labels are those of the split mesh, carried back face by face.
    let on_sheets = meshseg::segment(&sheets.mesh, &meshseg::Params::DEFAULT).unwrap();
    let back: Vec<u32> = (0..mesh.num_faces())
        .map(|f| {
            let g = sheets.face_origin.iter().position(|&o| o as usize == f);
            on_sheets.labels[g.expect("every face is in the split mesh")]
        })
        .collect();
    assert_eq!(seg.labels, back);
}
