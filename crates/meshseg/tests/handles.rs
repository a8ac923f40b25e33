//! Handles found from the topology (`Params::handles`): a part with no feature point on it.

use meshseg::mesh::{DVec3, TriMesh};
use meshseg::segment::{segment_with_features, topology};
use meshseg::{Extension, Params};
use std::f64::consts::{PI, TAU};

/// A torus (major radius 3) whose tube is thick (1.5) for |theta| <= 2.2 and thin (0.3)
/// beyond: a handle on a body. Faces `2 * (ring * seg + j)` and the next.
fn handle_on_body(rings: usize, seg: usize) -> TriMesh {
    let mut p = Vec::new();
    for i in 0..rings {
        let th = TAU * i as f64 / rings as f64;
        let w = if th > PI { th - TAU } else { th };
        let r = if w.abs() <= 2.2 { 1.5 } else { 0.3 };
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

#[test]
fn a_handle_without_a_feature_point_becomes_a_label() {
    let (rings, seg) = (96, 24);
    let m = handle_on_body(rings, seg);
    let t = topology(&m).unwrap();
    // No feature point at all: only the handles module (or, here, the concave step where the
    // thin tube meets the thick one, a closed crease loop) can find the part.
    let base = Params::DEFAULT.without(Extension::CreaseParts);
    let off =
        segment_with_features(&m, &t, &[], &base.clone().without(Extension::Handles)).unwrap();
    assert_eq!(off.num_labels, 1, "no feature point, no part");
    assert!(off.handles.is_empty());
    let on = segment_with_features(&m, &t, &[], &base).unwrap();
    assert_eq!(on.num_labels, 2, "the body and the handle");
    assert_eq!(on.handles.len(), 1, "{:?}", on.handles.len());
    assert_eq!(on.handles[0].label, Some(1));
    assert_eq!(on.handles[0].dropped, None);
    let creases = Params::DEFAULT.without(Extension::Handles);
    let by_creases = segment_with_features(&m, &t, &[], &creases).unwrap();
    assert_eq!(
        by_creases.num_labels, 2,
        "the crease loops cut the same handle"
    );
    let kept: Vec<_> = by_creases
        .creases
        .iter()
        .filter(|c| c.label.is_some())
        .collect();
    assert_eq!(kept.len(), 1, "{:?}", by_creases.creases.len());
    assert_eq!((kept[0].label, kept[0].dropped), (Some(1), None));
    assert!(on.creases.is_empty(), "crease parts off");
    for labels in [&on.labels, &by_creases.labels] {
        for (f, &l) in labels.iter().enumerate() {
            let th = TAU * ((f / (2 * seg)) as f64 + 0.5) / rings as f64;
            let w = if th > PI { th - TAU } else { th };
            if w.abs() < 2.0 {
                assert_eq!(l, 0, "body face {f}");
            } else if w.abs() > 2.7 {
                assert_eq!(l, 1, "handle face {f}");
            }
        }
    }
}

#[test]
fn a_sphere_has_no_handles() {
    let m = test_meshes::icosphere(2);
    let t = topology(&m).unwrap();
    let seg = segment_with_features(&m, &t, &[], &Params::DEFAULT).unwrap();
    assert!(seg.handles.is_empty());
    assert_eq!(seg.num_labels, 1);
}
