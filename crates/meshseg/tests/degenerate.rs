//! Meshes the readers accept but the marches cannot measure: refused with a typed error, not
//! marched for minutes. `fuzz_segment_needle*.stl` are the two inputs the whole-pipeline fuzz
//! target (`fuzz/fuzz_targets/segment.rs`) reported as timeouts: binary STLs of 4 triangles,
//! three of them without area, whose coordinates span from `1e-41` to `7e34` (and to `1.7e38`),
//! so that the marching step from the mesh's area was a few millionths of the needle's length.

use std::path::PathBuf;

use meshseg::mesh::{DVec3, TriMesh, read_mesh};
use meshseg::{MAX_STEPS_PER_PIECE, Params, SegmentError, segment};

fn malformed(name: &str) -> TriMesh {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/malformed")
        .join(name);
    read_mesh(&p).unwrap_or_else(|e| panic!("{name}: the reader refused it: {e}"))
}

#[test]
fn fuzz_needles_are_refused_as_degenerate() {
    for name in ["fuzz_segment_needle.stl", "fuzz_segment_needle_2.stl"] {
        let mesh = malformed(name);
        assert_eq!(mesh.num_faces(), 4, "{name}");
        for params in [Params::DEFAULT, Params::PAPER] {
            match segment(&mesh, &params) {
                Err(e @ SegmentError::Degenerate { steps, .. }) => {
                    assert!(steps > MAX_STEPS_PER_PIECE, "{name}: {e}");
                    assert!(e.to_string().contains("degenerate geometry"), "{e}");
                }
                other => panic!("{name}: expected a degenerate-geometry error, got {other:?}"),
            }
        }
    }
}

#[test]
fn a_mesh_without_area_is_refused() {
    let mesh = malformed("no_area.off");
    assert_eq!(mesh.total_area(), 0.0);
    for params in [Params::DEFAULT, Params::PAPER] {
        let e = segment(&mesh, &params).expect_err("a mesh of collinear faces");
        assert!(
            matches!(e, SegmentError::Degenerate { steps, .. } if steps.is_infinite()),
            "{e}"
        );
        // Numbers as people write them, not `inf marching steps of 0e0`.
        let msg = e.to_string();
        assert!(
            msg.contains("infinitely many marching steps of 0.0"),
            "{msg}"
        );
        assert!(msg.contains("the mesh's area 0.0"), "{msg}");
        assert!(msg.contains("the bound of 10000"), "{msg}");
    }
}

#[test]
fn an_overflowing_extent_is_refused() {
    let mesh = malformed("huge_extent.off");
    assert!(mesh.total_area().is_infinite());
    for params in [Params::DEFAULT, Params::PAPER] {
        let e = segment(&mesh, &params).expect_err("coordinates of 1e200");
        assert!(matches!(e, SegmentError::ExtentOverflow { .. }), "{e}");
        assert!(e.to_string().contains("overflows"), "{e}");
    }
}

/// The bound is on each piece, not on the whole mesh: two small cubes far apart (a scene)
/// segment, and a needle as long is refused.
#[test]
fn the_bound_is_per_piece() {
    let cube = |size: DVec3| test_meshes::shapes::cuboid(DVec3::ZERO, size);
    // Apart by 10^6 of their size: the whole mesh is far more than the bound across.
    let far = 1e6;
    let scene = test_meshes::shapes::concat(
        &cube(DVec3::ONE),
        &cube(DVec3::ONE),
        DVec3::new(far, 0.0, 0.0),
    );
    let step = meshseg::plane_march::marching_step(0.25, scene.total_area());
    assert!(scene.bounding_box().diagonal() > MAX_STEPS_PER_PIECE * step);
    let seg = segment(&scene, &Params::DEFAULT).expect("two cubes far apart segment");
    assert_eq!(seg.labels.len(), 24);
    // One box as long as the scene and 1e-6 thick: refused.
    let needle = cube(DVec3::new(far, 1e-6, 1e-6));
    assert!(matches!(
        segment(&needle, &Params::DEFAULT),
        Err(SegmentError::Degenerate { .. })
    ));
}
