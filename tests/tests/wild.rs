//! Meshes from the wild segment into the same parts as their clean versions, without crumbs
//! (issue 20): a triangle soup, faces meeting at non-manifold edges (two copies of a mesh
//! sharing an edge; a fan of three sheets on one edge) and duplicate faces. Built from the
//! committed fixtures, so the clean version's segmentation is the reference.

use meshseg_tests::{assert_fails_with, run, run_ok, stderr};

use meshseg::mesh::io::{Format, ReadOptions, WarningKind, parse_mesh, write_off};
use meshseg::mesh::{DVec3, Topology, TopologyOptions, TriMesh, read_mesh};
use meshseg::{Params, segment};

fn fixture(name: &str) -> TriMesh {
    read_mesh(meshseg_tests::fixture(name)).unwrap()
}

fn labels(mesh: &TriMesh) -> Vec<u32> {
    segment(mesh, &Params::DEFAULT).unwrap().labels
}

/// Rand index error between two labellings of the same faces.
fn ri_error(a: &[u32], b: &[u32]) -> f64 {
    meshseg_benchmark_eval::rand_index(a, b).unwrap()
}

/// Every segment (faces of one label within one object) has at least 1 % of its object's
/// faces, or is the whole object.
fn assert_no_crumbs(mesh: &TriMesh, labels: &[u32], what: &str) {
    let topo = Topology::with_options(mesh, TopologyOptions::LENIENT).unwrap();
    let comp = topo.face_components();
    let mut objects = vec![0usize; topo.num_components()];
    let mut segs = std::collections::BTreeMap::<(u32, u32), usize>::new();
    for (&c, &l) in comp.iter().zip(labels) {
        objects[c as usize] += 1;
        *segs.entry((c, l)).or_default() += 1;
    }
    for (&(c, l), &n) in &segs {
        let total = objects[c as usize];
        assert!(
            n == total || n as f64 >= 0.01 * total as f64,
            "{what}: label {l} has {n} of its object's {total} faces"
        );
    }
}

/// `mesh` with `copy` appended (vertex `v` of the copy becomes `shared(v)` when that names a
/// vertex of `mesh`, else a new vertex).
fn join(mesh: &TriMesh, copy: &TriMesh, shared: impl Fn(u32) -> Option<u32>) -> TriMesh {
    let mut p: Vec<[f64; 3]> = mesh.positions().iter().map(|v| v.to_array()).collect();
    let mut f: Vec<[u32; 3]> = mesh.faces().to_vec();
    let mut map = Vec::new();
    for (v, q) in copy.positions().iter().enumerate() {
        map.push(shared(v as u32).unwrap_or_else(|| {
            p.push(q.to_array());
            (p.len() - 1) as u32
        }));
    }
    f.extend(copy.faces().iter().map(|t| t.map(|v| map[v as usize])));
    TriMesh::from_arrays(&p, &f).unwrap()
}

/// `mesh` with every position mapped by `g` and, when `flip`, every face reversed.
fn mapped(mesh: &TriMesh, g: impl Fn(DVec3) -> DVec3, flip: bool) -> TriMesh {
    let p: Vec<[f64; 3]> = mesh.positions().iter().map(|&v| g(v).to_array()).collect();
    let f: Vec<[u32; 3]> = mesh
        .faces()
        .iter()
        .map(|&[a, b, c]| if flip { [a, c, b] } else { [a, b, c] })
        .collect();
    TriMesh::from_arrays(&p, &f).unwrap()
}

/// The edge of `mesh` (a boundary edge when `boundary`) whose midpoint has the largest x.
fn rightmost_edge(mesh: &TriMesh, boundary: bool) -> [u32; 2] {
    let topo = Topology::new(mesh).unwrap();
    let p = mesh.positions();
    (0..topo.num_edges())
        .map(meshseg::mesh::EdgeId::new)
        .filter(|&e| !boundary || topo.is_boundary_edge(e))
        .map(|e| topo.edges()[e.to_usize()])
        .max_by(|a, b| {
            let x = |e: &[u32; 2]| p[e[0] as usize].x + p[e[1] as usize].x;
            x(a).total_cmp(&x(b))
        })
        .unwrap()
}

#[test]
fn a_triangle_soup_segments_as_the_indexed_mesh() {
    for name in ["stick.off", "mug.off"] {
        let mesh = fixture(name);
        // The same triangles, each with its own three corners, as an exporter writes a soup.
        let corners: Vec<[f64; 3]> = mesh
            .faces()
            .iter()
            .flat_map(|t| t.map(|v| mesh.positions()[v as usize].to_array()))
            .collect();
        let faces: Vec<[u32; 3]> = (0..mesh.num_faces() as u32)
            .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
            .collect();
        let mut bytes = Vec::new();
        write_off(&mut bytes, &TriMesh::from_arrays(&corners, &faces).unwrap()).unwrap();
        let (soup, report) = parse_mesh(&bytes, Format::Off, &ReadOptions::DEFAULT).unwrap();
        assert_eq!(
            report.warnings[0].kind,
            WarningKind::DuplicatePositionsWelded,
            "{name}"
        );
        assert_eq!(soup.num_vertices(), mesh.num_vertices(), "{name}");
        let (a, b) = (labels(&mesh), labels(&soup));
        let e = ri_error(&a, &b);
        eprintln!("{name}: soup vs indexed RI error {e:.4}");
        assert!(e < 0.01, "{name}: {e}");
        assert_no_crumbs(&soup, &b, name);
    }
}

/// On the stick figure the axis march splits a piece of 173 faces off the body, which the
/// boundary refinement then shrinks to a sliver of 23 (0.4 % of the 5,958 faces, isoperimetric
/// quotient 0.36): the crumbs rule (under 1 % and flat) merges it.
#[test]
fn the_stick_has_no_crumbs() {
    let mesh = fixture("stick.off");
    assert_no_crumbs(&mesh, &labels(&mesh), "stick.off");
}

/// The copies are split apart at the shared edge and segmented as two mugs, one object for
/// the crumbs rule.
#[test]
fn two_copies_sharing_an_edge_are_one_object_with_each_copy_s_parts() {
    let mesh = fixture("mug.off");
    let [a, b] = rightmost_edge(&mesh, false);
    // Mirror across the plane through the edge, perpendicular to x's part across the edge.
    let (pa, pb) = (mesh.positions()[a as usize], mesh.positions()[b as usize]);
    let d = (pb - pa).normalize();
    let n = (DVec3::X - d * d.x).normalize();
    let copy = mapped(&mesh, |q| q - 2.0 * (q - pa).dot(n) * n, true);
    let both = join(&mesh, &copy, |v| (v == a || v == b).then_some(v));
    let topo = Topology::with_options(&both, TopologyOptions::LENIENT).unwrap();
    assert_eq!(topo.non_manifold_edges().len(), 1);
    assert_eq!(topo.num_components(), 1);
    let nf = mesh.num_faces();
    let clean = labels(&mesh);
    let l = labels(&both);
    assert_no_crumbs(&both, &l, "mirrored mugs");
    for (k, part) in [&l[..nf], &l[nf..]].into_iter().enumerate() {
        let e = ri_error(part, &clean);
        eprintln!("copy {k}: RI error {e:.4} against the mug alone");
        assert!(e < 0.05, "copy {k}: {e}");
    }
}

/// A stray triangle on an edge of the mug (a fin: a third face on the edge) is a sheet of its
/// own, too small to be a part: the mug keeps its parts and the fin joins the mug's segment it
/// hangs on.
#[test]
fn a_fin_on_a_non_manifold_edge_joins_its_object() {
    let mesh = fixture("mug.off");
    let [a, b] = rightmost_edge(&mesh, false);
    let (pa, pb) = (mesh.positions()[a as usize], mesh.positions()[b as usize]);
    let apex = (pa + pb) / 2.0 + DVec3::X * pa.distance(pb);
    let fin = TriMesh::new(vec![pa, pb, apex], vec![[0, 1, 2]]).unwrap();
    let both = join(&mesh, &fin, |v| [Some(a), Some(b), None][v as usize]);
    let topo = Topology::with_options(&both, TopologyOptions::LENIENT).unwrap();
    assert_eq!(topo.non_manifold_edges().len(), 1);
    assert_eq!(topo.num_components(), 1);
    let nf = mesh.num_faces();
    let l = labels(&both);
    assert_eq!(ri_error(&l[..nf], &labels(&mesh)), 0.0);
    assert_no_crumbs(&both, &l, "mug with a fin");
    // The fin takes the label of a face on its edge.
    let on_edge: Vec<u32> = (0..nf)
        .filter(|&f| {
            let t = mesh.faces()[f];
            t.contains(&a) && t.contains(&b)
        })
        .map(|f| l[f])
        .collect();
    assert!(on_edge.contains(&l[nf]), "{:?} {}", on_edge, l[nf]);
}

/// The three sheets are split apart at their edge and segmented each on its own.
#[test]
fn a_fan_of_three_sheets_on_one_edge() {
    let mesh = fixture("open-cup.off");
    let [a, b] = rightmost_edge(&mesh, true);
    let (pa, pb) = (mesh.positions()[a as usize], mesh.positions()[b as usize]);
    let axis = (pb - pa).normalize();
    // Rodrigues' rotation about the edge's line.
    let turn = |deg: f64| {
        let (s, c) = deg.to_radians().sin_cos();
        mapped(
            &mesh,
            move |p| {
                let v = p - pa;
                pa + v * c + axis.cross(v) * s + axis * axis.dot(v) * (1.0 - c)
            },
            false,
        )
    };
    let two = join(&mesh, &turn(120.0), |v| (v == a || v == b).then_some(v));
    let three = join(&two, &turn(240.0), |v| (v == a || v == b).then_some(v));
    let topo = Topology::with_options(&three, TopologyOptions::LENIENT).unwrap();
    assert_eq!(topo.non_manifold_edges().len(), 1);
    assert_eq!(topo.num_components(), 1);
    let nf = mesh.num_faces();
    let clean = labels(&mesh);
    let l = labels(&three);
    assert_no_crumbs(&three, &l, "fan");
    for k in 0..3 {
        let e = ri_error(&l[k * nf..(k + 1) * nf], &clean);
        eprintln!("sheet {k}: RI error {e:.4} against the open cup alone");
        assert!(e < 0.05, "sheet {k}: {e}");
    }
}

/// The mesh is segmented without its duplicates, which then take their twin's label.
#[test]
fn duplicate_faces_take_their_twin_s_label() {
    let mesh = fixture("stick.off");
    let nf = mesh.num_faces();
    // Every 37th face again, at the end, corners rotated (the same face).
    let twins: Vec<usize> = (0..nf).step_by(37).collect();
    let p: Vec<[f64; 3]> = mesh.positions().iter().map(|v| v.to_array()).collect();
    let mut f = mesh.faces().to_vec();
    f.extend(twins.iter().map(|&t| {
        let [x, y, z] = mesh.faces()[t];
        [y, z, x]
    }));
    let dup = TriMesh::from_arrays(&p, &f).unwrap();
    let clean = labels(&mesh);
    let l = labels(&dup);
    for (k, &t) in twins.iter().enumerate() {
        assert_eq!(l[nf + k], l[t], "duplicate of face {t}");
    }
    let e = ri_error(&l[..nf], &clean);
    eprintln!(
        "stick with {} duplicate faces: RI error {e:.4}",
        twins.len()
    );
    assert!(e < 0.05, "{e}");
    // The stick's own segments, exactly.
    assert_eq!(l[..nf], clean[..]);
    assert_no_crumbs(&dup, &l, "stick with duplicates");
}

#[test]
fn info_lists_read_warnings_and_strict_refuses() {
    let file = meshseg_tests::fixture("wild").join("obj_short_face.obj");
    let o = run_ok("info", &[&file, &"--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let w = &v["read_warnings"][0];
    assert_eq!(w["kind"], "obj-short-face");
    assert_eq!(w["count"], 1);
    assert_eq!(w["first_line"], 13);
    // The library's tracing warning reaches stderr.
    assert!(
        stderr(&o).contains("face 3 has 2 corners"),
        "{}",
        stderr(&o)
    );
    let o = run_ok("info", &[&meshseg_tests::fixture("wild").join("soup.ply")]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("welded:        28 coincident vertices"),
        "{text}"
    );
    assert!(
        text.contains("read warning:  a vertex at exactly the position of an earlier one"),
        "{text}"
    );
    let o = run("info", &[&file, &"--strict"]);
    assert_fails_with(
        &o,
        &["obj_short_face.obj", "line 13", "face 3 has 2 corners"],
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.seg");
    let o = run("segment", &[&file, &"--strict", &"-o", &out]);
    assert_fails_with(&o, &["obj_short_face.obj", "line 13"]);
    assert!(!out.exists());
}

/// No segment of 1 to 3 faces inside a connected piece of the file (pieces joined across
/// non-manifold edges), unless the piece itself is that small; returns the piece count.
fn assert_no_tiny_segments(mesh: &TriMesh, labels: &[u32], what: &str) -> usize {
    let topo = Topology::with_options(mesh, TopologyOptions::LENIENT).unwrap();
    let comp = topo.face_components();
    let mut pieces = vec![0usize; topo.num_components()];
    let mut segs = std::collections::BTreeMap::<(u32, u32), usize>::new();
    for (&c, &l) in comp.iter().zip(labels) {
        pieces[c as usize] += 1;
        *segs.entry((c, l)).or_default() += 1;
    }
    for (&(c, l), &n) in &segs {
        let total = pieces[c as usize];
        assert!(
            n == total || n >= 4,
            "{what}: label {l} has {n} of its piece's {total} faces"
        );
    }
    pieces.len()
}

fn wild_file(name: &str) -> std::path::PathBuf {
    meshseg_tests::workspace_root()
        .join("fixtures/wild")
        .join(name)
}

/// Issue 26's generated files: each loads with its warnings, segments without a panic and
/// without a segment of 1 to 3 faces inside a piece, into the pieces it should have.
#[test]
fn issue_26_files_segment_without_tiny_segments() {
    use meshseg::mesh::read_mesh_with;
    // (file, warnings, pieces after the default read, whether a strict read (exact welding
    // only) leaves it in more pieces)
    const BOTH: &[WarningKind] = &[
        WarningKind::DuplicatePositionsWelded,
        WarningKind::NearCoincidentWelded,
    ];
    let cases: [(&str, &[WarningKind], usize, bool); 6] = [
        (
            "capsule.obj",
            &[WarningKind::DuplicatePositionsWelded],
            1,
            false,
        ),
        ("riser.stl", BOTH, 1, true),
        ("pocket.ply", BOTH, 1, true),
        ("thin-slab.stl", BOTH, 1, false),
        ("polygons.ply", &[], 498, false),
        ("part-286.ply", &[], 1, false),
    ];
    for (name, warnings, pieces, strict_splits) in cases {
        let (mesh, report) = read_mesh_with(wild_file(name), &ReadOptions::DEFAULT)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let kinds: Vec<WarningKind> = report.warnings.iter().map(|w| w.kind).collect();
        assert_eq!(kinds, warnings, "{name}");
        let seg = segment(&mesh, &Params::DEFAULT).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(seg.labels.len(), mesh.num_faces());
        assert_eq!(
            assert_no_tiny_segments(&mesh, &seg.labels, name),
            pieces,
            "{name}"
        );
        if strict_splits {
            let (strict, _) = read_mesh_with(wild_file(name), &ReadOptions::STRICT).unwrap();
            let t = Topology::with_options(&strict, TopologyOptions::LENIENT).unwrap();
            assert!(t.num_components() > 1, "{name}: strict read");
        }
    }
    // The slab's two sides 1e-6 apart are not merged: 8 corners, closed.
    let (slab, _) = read_mesh_with(wild_file("thin-slab.stl"), &ReadOptions::DEFAULT).unwrap();
    let t = Topology::new(&slab).unwrap();
    assert!(t.is_closed());
    let zs: std::collections::BTreeSet<u64> = slab
        .positions()
        .iter()
        .map(|p| (p.z * 1e9).round() as u64)
        .collect();
    assert_eq!(zs.into_iter().collect::<Vec<_>>(), [0, 1000]);
    // Every quad of the polygons is one segment.
    let (quads, _) = read_mesh_with(wild_file("polygons.ply"), &ReadOptions::DEFAULT).unwrap();
    let l = labels(&quads);
    for q in l.chunks(2) {
        assert_eq!(q[0], q[1]);
    }
}

#[test]
fn strict_refuses_a_missing_material_library() {
    let file = wild_file("obj_missing_material.obj");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.seg");
    let o = run("segment", &[&file, &"--strict", &"-o", &out]);
    assert_fails_with(&o, &["obj_missing_material.obj", "line 2", "not found"]);
    assert!(!out.exists());
    let o = run_ok("segment", &[&file, &"-o", &out]);
    assert!(
        stderr(&o).contains("skipped (materials are not read)"),
        "{}",
        stderr(&o)
    );
    assert!(out.exists());
}

/// `mesh` with about `fraction` of its edges collapsed (one end renamed to the other in every
/// face, chosen by a seeded splitmix64): faces repeat a vertex, edges become non-manifold.
fn collapse_edges(mesh: &TriMesh, fraction: f64, seed: u64) -> TriMesh {
    let topo = Topology::new(mesh).unwrap();
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    let mut to: Vec<u32> = (0..mesh.num_vertices() as u32).collect();
    fn root(to: &[u32], mut v: u32) -> u32 {
        while to[v as usize] != v {
            v = to[v as usize];
        }
        v
    }
    let ne = topo.num_edges();
    for _ in 0..(fraction * ne as f64) as usize {
        let [a, b] = topo.edges()[(next() % ne as u64) as usize];
        let (ra, rb) = (root(&to, a), root(&to, b));
        if ra != rb {
            to[rb as usize] = ra;
        }
    }
    let p: Vec<[f64; 3]> = mesh.positions().iter().map(|v| v.to_array()).collect();
    let f: Vec<[u32; 3]> = mesh
        .faces()
        .iter()
        .map(|t| t.map(|v| root(&to, v)))
        .collect();
    TriMesh::from_arrays(&p, &f).unwrap()
}

/// Issue 26: collapsing 2 % of a mesh's edges made the march panic on a face id of
/// `u32::MAX`. Now the damaged meshes segment, one label per face.
#[test]
fn meshes_with_collapsed_edges_segment() {
    for (name, seed) in [
        ("stick-coarse.off", 1),
        ("plier-coarse.off", 2),
        ("mug-coarse.off", 3),
        ("vase-coarse.off", 4),
    ] {
        let damaged = collapse_edges(&fixture(name), 0.02, seed);
        let seg = segment(&damaged, &Params::DEFAULT).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(seg.labels.len(), damaged.num_faces(), "{name}");
        assert!(seg.labels.iter().all(|&l| l < seg.num_labels), "{name}");
    }
}

/// `meshseg info --json` of `file` (with `--strict` when `strict`).
fn info_json(file: &std::path::Path, strict: bool) -> serde_json::Value {
    let o = if strict {
        run_ok("info", &[&file, &"--json", &"--strict"])
    } else {
        run_ok("info", &[&file, &"--json"])
    };
    serde_json::from_slice(&o.stdout).unwrap()
}

/// The labels `meshseg segment` writes for `file`.
fn segment_cli(file: &std::path::Path) -> Vec<u32> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.seg");
    run_ok("segment", &[&file, &"-o", &out]);
    meshseg::mesh::read_seg(&out, None).unwrap()
}

/// The count after `element vertex` in a PLY header.
fn ply_vertex_count(file: &std::path::Path) -> u64 {
    let bytes = std::fs::read(file).unwrap();
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(1000)]).into_owned();
    head.lines()
        .find_map(|l| l.strip_prefix("element vertex ")?.trim().parse().ok())
        .unwrap()
}

/// `mesh` written with shared vertices, built here independently of the reader's weld: one
/// vertex per distinct position, numbered in the order of the positions' bit patterns (not
/// the file's), the faces in order.
fn shared_vertices(mesh: &TriMesh) -> TriMesh {
    let bits = |p: DVec3| [p.x + 0.0, p.y + 0.0, p.z + 0.0].map(f64::to_bits);
    let ids: std::collections::BTreeMap<[u64; 3], u32> = mesh
        .positions()
        .iter()
        .map(|&p| (bits(p), 0))
        .collect::<std::collections::BTreeMap<_, _>>()
        .into_keys()
        .zip(0..)
        .collect();
    let positions: Vec<[f64; 3]> = ids.keys().map(|k| k.map(f64::from_bits)).collect();
    let faces: Vec<[u32; 3]> = mesh
        .faces()
        .iter()
        .map(|t| t.map(|v| ids[&bits(mesh.positions()[v as usize])]))
        .collect();
    TriMesh::from_arrays(&positions, &faces).unwrap()
}

/// Issue 37: files whose vertices an exporter wrote twice (per corner of a polygon soup with
/// normals and texture coordinates, at split normal seams, at the seams of CAD faces) read
/// as one piece, segment exactly as the same mesh written with shared vertices (and as the
/// committed fixture they were made from) without a segment of 1 to 3 faces, and keep their
/// vertices as written under `--strict`.
#[test]
fn split_vertices_read_as_one_piece_unless_strict() {
    use meshseg::mesh::read_mesh_with;
    // (file, the fixture it was made from, pieces as written: every polygon of the soup on
    // its own, the riser's 10 planar faces; the vase's creases cut loops around its parts)
    let cases = [
        (
            "quad-soup.ply",
            Some("starfish-coarse.off"),
            Some("polygons"),
        ),
        ("split-normals.ply", Some("vase-coarse.off"), None),
        ("cad-seams.ply", None, Some("10")),
    ];
    for (name, source, pieces) in cases {
        let file = wild_file(name);
        let v = info_json(&file, false);
        assert_eq!(v["components"], 1, "{name}");
        assert_eq!(v["boundary_edges"], 0, "{name}: closed once welded");
        let merged = v["welded_vertices"].as_u64().unwrap();
        assert!(merged > 0, "{name}");
        assert_eq!(v["read_warnings"].as_array().unwrap().len(), 1, "{name}");
        let w = &v["read_warnings"][0];
        assert_eq!(w["kind"], "duplicate-positions-welded", "{name}");
        assert_eq!(w["count"], merged, "{name}");
        assert_eq!(
            v["vertices"].as_u64().unwrap() + merged,
            ply_vertex_count(&file),
            "{name}"
        );
        // Strict: the file's vertices as written, its seams open.
        let s = info_json(&file, true);
        assert_eq!(s["vertices"], ply_vertex_count(&file), "{name}");
        assert_eq!(s["welded_vertices"], 0, "{name}");
        assert!(s["read_warnings"].as_array().unwrap().is_empty(), "{name}");
        assert!(s["boundary_edges"].as_u64().unwrap() > 0, "{name}");
        let pieces_as_written = s["components"].as_u64().unwrap();
        match pieces {
            Some("polygons") => assert_eq!(s["components"], s["polygons_in_file"], "{name}"),
            Some(n) => assert_eq!(pieces_as_written.to_string(), n, "{name}"),
            None => assert!(pieces_as_written > 1, "{name}"),
        }
        // The labels: the same as the mesh with shared vertices, renumbered.
        let labels = segment_cli(&file);
        let (raw, _) = read_mesh_with(&file, &ReadOptions::STRICT).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let shared = dir.path().join("shared.off");
        meshseg::mesh::write_mesh(&shared, &shared_vertices(&raw)).unwrap();
        assert_eq!(
            ri_error(&labels, &segment_cli(&shared)),
            0.0,
            "{name}: against the mesh with shared vertices"
        );
        if let Some(src) = source {
            let src = meshseg_tests::fixture(src);
            assert_eq!(ri_error(&labels, &segment_cli(&src)), 0.0, "{name}");
        }
        let (mesh, _) = read_mesh_with(&file, &ReadOptions::DEFAULT).unwrap();
        assert_eq!(assert_no_tiny_segments(&mesh, &labels, name), 1, "{name}");
    }
}
