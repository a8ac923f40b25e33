//! Geodesic paths traced down distance fields, and resampling.

mod common;

use common::*;
use meshseg_geodesic::{GeodesicError, Location, dijkstra, fmm, resample, trace_path};
use meshseg_mesh_core::{DVec3, Topology, TriMesh, VertexId};

/// The distance field's interpolated value at a path point.
fn value_at(m: &TriMesh, t: &Topology, d: &[f64], loc: Location) -> f64 {
    match loc {
        Location::Vertex(v) => d[v.to_usize()],
        Location::Edge { edge, t: s } => {
            let [a, b] = t.edge_vertices(edge);
            (1.0 - s) * d[a.to_usize()] + s * d[b.to_usize()]
        }
        Location::Face { face, barycentric } => m.faces()[face.to_usize()]
            .iter()
            .zip(barycentric)
            .map(|(&v, w)| w * d[v as usize])
            .sum(),
    }
}

/// Structural checks: starts at `from`, ends at a source, values strictly decrease, positions
/// agree with locations.
fn check_path(
    m: &TriMesh,
    t: &Topology,
    d: &[f64],
    from: VertexId,
    path: &meshseg_geodesic::GeodesicPath,
) {
    let pts = &path.points;
    assert_eq!(pts[0].location, Location::Vertex(from));
    let last = pts.last().unwrap();
    let Location::Vertex(end) = last.location else {
        panic!("path ends at {:?}", last.location);
    };
    assert_eq!(d[end.to_usize()], 0.0, "path ends at {end:?}, not a source");
    // The traced path descends strictly; straightening it within its strip may raise the
    // interpolated value slightly between vertices, never by more than an edge length.
    let h = m.mean_edge_length();
    let mut prev = f64::INFINITY;
    for p in pts {
        let v = value_at(m, t, d, p.location);
        assert!(v < prev + 0.5 * h, "path climbs: {v} after {prev}");
        prev = prev.min(v);
        let pos = match p.location {
            Location::Vertex(v) => m.position(v),
            Location::Edge { edge, t: s } => {
                let [a, b] = t.edge_vertices(edge);
                m.position(a).lerp(m.position(b), s)
            }
            Location::Face { .. } => unreachable!("trace_path gives vertices and edge points"),
        };
        assert!((pos - p.position).length() < 1e-12);
    }
    assert_eq!(path.positions().len(), pts.len());
}

/// How many of `sphere_paths_follow_great_circles`' 39 paths start between 0.3 and 0.8 π from
/// the source: 28 on the icosphere of level 4 (counted from the vertex positions alone).
const CHECKED_PATHS: usize = 28;

#[test]
fn sphere_paths_follow_great_circles() {
    let m = icosphere(4);
    let t = topo(&m);
    let src = VertexId(0);
    let s = m.position(src);
    let d = fmm(&m, &t, &[src]);
    let mut worst_off: f64 = 0.0;
    let mut worst_len: f64 = 0.0;
    let mut checked = 0;
    for k in 1..40 {
        let from = VertexId(k * 61);
        let f = m.position(from);
        let gc = great_circle(f, s);
        if !(0.3..=0.8 * std::f64::consts::PI).contains(&gc) {
            // Towards the antipode the great circle is ill-conditioned (unique only in the
            // limit): a tiny distance error moves it far.
            continue;
        }
        let path = trace_path(&m, &t, &d, from).unwrap();
        check_path(&m, &t, &d, from, &path);
        // Distance of every point from the plane of the great circle through both ends.
        let normal = f.cross(s).normalize();
        let off = path
            .points
            .iter()
            .map(|p| p.position.dot(normal).abs())
            .fold(0.0, f64::max);
        worst_off = worst_off.max(off);
        worst_len = worst_len.max((path.length() - gc).abs() / gc);
        checked += 1;
    }
    eprintln!(
        "{checked} paths: great-circle plane offset {worst_off:.4}, length error {worst_len:.4}"
    );
    // The bounds below say something only if the paths were traced: all CHECKED_PATHS of
    // them.
    assert_eq!(checked, CHECKED_PATHS, "paths checked");
    // Edge length at this resolution is about 0.06: paths stay within a third of it of the
    // great circle (measured 0.009), and their length within 0.1 % (measured 0.06 %).
    assert!(worst_off < 0.02, "{worst_off}");
    assert!(worst_len < 1e-3, "{worst_len}");
}

#[test]
fn flat_paths_are_straight() {
    let (m, src) = flat_irregular(24, 3);
    let t = topo(&m);
    let d = fmm(&m, &t, &[src]);
    let s = m.position(src);
    for from in [0u32, 24, 300, 600] {
        let from = VertexId(from);
        let path = trace_path(&m, &t, &d, from).unwrap();
        check_path(&m, &t, &d, from, &path);
        let f = m.position(from);
        let dir = (s - f).normalize();
        let off = path
            .positions()
            .iter()
            .map(|p| (*p - f - dir * (*p - f).dot(dir)).length())
            .fold(0.0, f64::max);
        // Edge length 0.083. The straightened runs are exactly straight; near the source,
        // where the interpolated field bends most, the descent can step along an edge
        // (measured worst: offset 0.044, length 0.7 % too long, on the path from the corner).
        assert!(off < 0.05, "path from {from:?} leaves the segment by {off}");
        let rel = (path.length() - (s - f).length()).abs() / (s - f).length();
        eprintln!("flat path from {from:?}: offset {off:.4}, length error {rel:.4}");
        assert!(rel < 0.01, "{rel}");
    }
}

#[test]
fn paths_on_edge_fields_and_boundaries_end_at_sources() {
    // A Dijkstra field: its gradient is often degenerate; the tracer falls back to edges.
    let m = cylinder(24, 10, 1.5);
    let t = topo(&m);
    let sources = [VertexId(3), VertexId(200)];
    for d in [dijkstra(&m, &t, &sources), fmm(&m, &t, &sources)] {
        for from in (0..m.num_vertices()).step_by(7) {
            let path = trace_path(&m, &t, &d, VertexId::new(from)).unwrap();
            check_path(&m, &t, &d, VertexId::new(from), &path);
        }
    }
    // From a source: the single point.
    let d = fmm(&m, &t, &sources);
    let p = trace_path(&m, &t, &d, sources[0]).unwrap();
    assert_eq!(p.points.len(), 1);
    assert_eq!(p.length(), 0.0);
}

#[test]
fn path_errors() {
    let m = icosphere(1);
    let t = topo(&m);
    let mut d = fmm(&m, &t, &[VertexId(0)]);
    assert!(matches!(
        trace_path(&m, &t, &d[1..], VertexId(1)),
        Err(GeodesicError::DistancesLength { .. })
    ));
    assert!(matches!(
        trace_path(&m, &t, &d, VertexId(1000)),
        Err(GeodesicError::VertexOutOfRange { .. })
    ));
    d[5] = f64::INFINITY;
    let e = trace_path(&m, &t, &d, VertexId(5)).unwrap_err();
    assert!(matches!(e, GeodesicError::Unreachable { .. }));
    assert!(e.to_string().contains('5'));
}

#[test]
fn resampling_is_uniform_and_keeps_the_ends() {
    let pts = vec![
        DVec3::ZERO,
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 2.5, 0.0),
        DVec3::new(1.0, 2.5, 0.25),
    ];
    let r = resample(&pts, 0.5);
    // Total length 3.75: samples at 0, 0.5, ..., 3.5, then the end.
    assert_eq!(r.len(), 9);
    assert_eq!(r[0], pts[0]);
    assert_eq!(*r.last().unwrap(), pts[3]);
    // Consecutive samples on the same segment are exactly one step apart.
    assert!((r[1] - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-15);
    assert!((r[3] - DVec3::new(1.0, 0.5, 0.0)).length() < 1e-15);
    assert!((r[7] - DVec3::new(1.0, 2.5, 0.0)).length() < 1e-12);
    // A step that divides the length: no duplicate end point.
    let r = resample(&pts, 0.75);
    assert_eq!(r.len(), 6);
    assert!((r[4] - DVec3::new(1.0, 2.0, 0.0)).length() < 1e-12);
    // Degenerate inputs are returned unchanged.
    assert_eq!(resample(&pts, 0.0), pts);
    assert_eq!(resample(&pts, f64::NAN), pts);
    assert_eq!(resample(&pts[..1], 0.1), &pts[..1]);
    assert!(resample(&[], 0.1).is_empty());
}
