//! Write -> read round trips for every format, with and without labels, welding, and the
//! no-partial-file guarantee of the writers.

use std::path::Path;

use meshseg_mesh_core::io::{
    Format, ReadOptions, WarningKind, Weld, read_mesh_with, write_mesh_as, write_mesh_with_labels,
};
use meshseg_mesh_core::palette::label_color;
use meshseg_mesh_core::{DVec3, FaceId, MeshError, Topology, TriMesh, read_mesh, write_mesh};

/// A closed octahedron with coordinates that are exact `f32` values (multiples of 1/8), so
/// that the `f32` formats (STL, glTF) round-trip exactly, with faces in a scrambled order.
fn octahedron() -> TriMesh {
    TriMesh::from_arrays(
        &[
            [1.25, 0.0, 0.125],
            [-1.0, 0.0, 0.0],
            [0.0, 1.5, 0.0],
            [0.0, -1.0, -0.25],
            [0.0, 0.0, 1.0],
            [0.375, 0.0, -2.0],
        ],
        &[
            [3, 0, 4],
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ],
    )
    .unwrap()
}

/// The same octahedron with coordinates that need all 53 bits (for the exact formats).
fn irrational_octahedron() -> TriMesh {
    let mut m = octahedron();
    for (i, p) in m.positions_mut().iter_mut().enumerate() {
        *p += DVec3::new(0.1, 1.0 / 3.0, std::f64::consts::PI * 1e-3 * i as f64);
    }
    m
}

const LABELS: [u32; 8] = [2, 2, 0, 7, 7, 0, 2, 15];

fn triangles(m: &TriMesh) -> Vec<[DVec3; 3]> {
    (0..m.num_faces())
        .map(|f| m.triangle(FaceId::new(f)))
        .collect()
}

fn sorted_triangles(m: &TriMesh) -> Vec<[[u64; 3]; 3]> {
    let mut t: Vec<_> = triangles(m)
        .into_iter()
        .map(|t| t.map(|p| p.to_array().map(f64::to_bits)))
        .collect();
    t.sort();
    t
}

#[test]
fn every_format_round_trips_without_labels() {
    let dir = tempfile::tempdir().unwrap();
    for format in Format::ALL {
        let m = if matches!(format, Format::Stl | Format::Gltf | Format::Glb) {
            octahedron()
        } else {
            irrational_octahedron()
        };
        let path = dir.path().join(format!("mesh.{}", format.extension()));
        write_mesh(&path, &m).unwrap();
        let (r, report) = read_mesh_with(&path, &ReadOptions::DEFAULT).unwrap();
        assert_eq!(report.format, format);
        assert_eq!(report.polygons, m.num_faces(), "{format}");
        // Same faces, in the same order, with the same corners.
        assert_eq!(triangles(&r), triangles(&m), "{format}");
        assert_eq!(r.num_vertices(), m.num_vertices(), "{format}");
        match format {
            // Indexed formats keep the vertex numbering too; so does glTF without labels.
            Format::Off | Format::Ply | Format::Gltf | Format::Glb => assert_eq!(r, m, "{format}"),
            // OBJ (tobj) numbers vertices by first use, STL has none: compare connectivity.
            Format::Obj | Format::Stl => {
                let (a, b) = (Topology::new(&r).unwrap(), Topology::new(&m).unwrap());
                assert_eq!(a.num_edges(), b.num_edges());
                assert!(a.is_closed() && a.euler_characteristic() == 2, "{format}");
            }
            _ => unreachable!(),
        }
    }
}

#[test]
fn every_format_round_trips_with_labels() {
    let dir = tempfile::tempdir().unwrap();
    for format in Format::ALL {
        let m = octahedron();
        let path = dir.path().join(format!("seg.{}", format.extension()));
        write_mesh_with_labels(&path, &m, Some(&LABELS)).unwrap();
        let r = read_mesh(&path).unwrap();
        assert_eq!(r.num_vertices(), m.num_vertices(), "{format}");
        if matches!(format, Format::Gltf | Format::Glb) {
            // Faces are grouped by label (ascending), in face order within a label.
            let mut order: Vec<usize> = (0..8).collect();
            order.sort_by_key(|&f| (LABELS[f], f));
            let want: Vec<_> = order.iter().map(|&f| m.triangle(FaceId::new(f))).collect();
            assert_eq!(triangles(&r), want, "{format}");
            assert_eq!(sorted_triangles(&r), sorted_triangles(&m));
            // Welding rejoins the segments into one closed surface.
            assert!(Topology::new(&r).unwrap().is_closed());
        } else {
            assert_eq!(triangles(&r), triangles(&m), "{format}");
        }
    }
}

#[test]
fn ply_and_off_carry_the_palette_colours() {
    let dir = tempfile::tempdir().unwrap();
    let m = octahedron();
    let ply = dir.path().join("c.ply");
    write_mesh_with_labels(&ply, &m, Some(&LABELS)).unwrap();
    let bytes = std::fs::read(&ply).unwrap();
    let body = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap()
        + 11;
    let faces = body + 24 * m.num_vertices();
    for (f, &l) in LABELS.iter().enumerate() {
        let rec = faces + 16 * f;
        assert_eq!(bytes[rec], 3);
        assert_eq!(bytes[rec + 13..rec + 16], label_color(l), "face {f}");
    }
    let off = dir.path().join("c.off");
    write_mesh_with_labels(&off, &m, Some(&LABELS)).unwrap();
    let text = std::fs::read_to_string(&off).unwrap();
    let last = text.lines().last().unwrap();
    let [r, g, b] = label_color(15);
    assert_eq!(last, format!("3 0 3 5 {r} {g} {b}"));
}

#[test]
fn welding_is_reported_and_can_be_switched_off() {
    let dir = tempfile::tempdir().unwrap();
    let m = octahedron();
    let path = dir.path().join("w.stl");
    write_mesh(&path, &m).unwrap();
    let (welded, report) = read_mesh_with(&path, &ReadOptions::DEFAULT).unwrap();
    let w = report.weld.unwrap();
    assert_eq!((w.vertices_before, w.vertices_after, w.merged), (24, 6, 18));
    assert_eq!(welded.num_vertices(), 6);
    // Exact copies, merged with a warning that counts them; none under strict.
    let kinds: Vec<_> = report.warnings.iter().map(|w| (w.kind, w.count)).collect();
    assert_eq!(kinds, [(WarningKind::DuplicatePositionsWelded, 18)]);
    let (strict, report) = read_mesh_with(&path, &ReadOptions::STRICT).unwrap();
    assert_eq!((strict, report.weld.unwrap().merged), (welded.clone(), 18));
    assert!(report.warnings.is_empty());
    let (raw, report) =
        read_mesh_with(&path, &ReadOptions::DEFAULT.with_weld(Weld::Never)).unwrap();
    assert!(report.weld.is_none());
    assert_eq!(raw.num_vertices(), 24);
    assert_eq!(triangles(&raw), triangles(&welded));
    // OFF is indexed, but these triangles share no vertex (a soup): welded, with a warning,
    // unless strict.
    let off = dir.path().join("w.off");
    let (p, f) = raw.clone().into_parts();
    write_mesh(&off, &TriMesh::new(p, f).unwrap()).unwrap();
    let (r, report) = read_mesh_with(&off, &ReadOptions::DEFAULT).unwrap();
    assert_eq!(report.weld.unwrap().merged, 18);
    assert_eq!(report.warnings.len(), 1);
    assert_eq!(
        report.warnings[0].kind,
        WarningKind::DuplicatePositionsWelded
    );
    assert_eq!(r.num_vertices(), 6);
    let (r, report) = read_mesh_with(&off, &ReadOptions::STRICT).unwrap();
    assert!(report.weld.is_none());
    assert_eq!(r.num_vertices(), 24);
    let (r, report) = read_mesh_with(&off, &ReadOptions::DEFAULT.with_weld(Weld::Always)).unwrap();
    assert_eq!(report.weld.unwrap().merged, 18);
    assert_eq!(r.num_vertices(), 6);
}

#[test]
fn format_override_reads_a_misnamed_file() {
    let dir = tempfile::tempdir().unwrap();
    let m = octahedron();
    let path = dir.path().join("really_ply.dat");
    write_mesh_as(&path, &m, None, Format::Ply).unwrap();
    let e = read_mesh(&path).unwrap_err();
    assert!(matches!(e.kind(), MeshError::UnknownFormat { .. }), "{e}");
    assert!(e.to_string().contains("really_ply.dat"));
    let (r, _) =
        read_mesh_with(&path, &ReadOptions::DEFAULT.with_format(Some(Format::Ply))).unwrap();
    assert_eq!(r, m);
}

#[test]
fn a_missing_file_without_extension_is_not_found_not_an_unknown_format() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nonexistent");
    let e = read_mesh(&path).unwrap_err();
    match e.kind() {
        MeshError::Io { error, .. } => {
            assert_eq!(error.kind(), std::io::ErrorKind::NotFound, "{e}");
        }
        _ => panic!("expected the OS error, got {e}"),
    }
    assert!(e.to_string().contains("nonexistent"), "{e}");
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn failed_writes_leave_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let m = octahedron();
    let e = write_mesh_with_labels(dir.path().join("a.glb"), &m, Some(&[1, 2])).unwrap_err();
    assert!(
        matches!(
            e.kind(),
            MeshError::LabelCount {
                expected: 8,
                found: 2
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("a.glb"));
    let e = write_mesh(dir.path().join("a.xyz"), &m).unwrap_err();
    assert!(matches!(e.kind(), MeshError::UnknownFormat { .. }), "{e}");
    assert!(
        files_in(dir.path()).is_empty(),
        "{:?}",
        files_in(dir.path())
    );
    // A writer failing half way (here: the destination is a directory) removes its temporary.
    std::fs::create_dir(dir.path().join("taken.off")).unwrap();
    let e = write_mesh(dir.path().join("taken.off"), &m).unwrap_err();
    assert!(matches!(e, MeshError::Io { .. }), "{e}");
    assert_eq!(files_in(dir.path()), ["taken.off"]);
}
