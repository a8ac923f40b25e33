//! Behaviour of the renderer on small meshes built in code.

use meshseg_mesh_core::{DVec3, TriMesh, palette::label_color};
use meshseg_mesh_render::{
    Orientation, Overlay, OverlayDepth, OverlayPoint, OverlayPolyline, RenderError, RenderOptions,
    RgbImage, View, render, tile_grid,
};

/// A UV sphere of radius `r` at `c` with `2 n n` faces; faces in the upper half (y > c.y)
/// get label 1, the rest label 0.
fn sphere(n: usize, r: f64, c: [f64; 3]) -> (TriMesh, Vec<u32>) {
    let mut pos = Vec::new();
    let mut faces = Vec::new();
    let mut labels = Vec::new();
    for i in 0..=n {
        let th = std::f64::consts::PI * i as f64 / n as f64;
        for j in 0..n {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
            pos.push([
                c[0] + r * th.sin() * ph.cos(),
                c[1] + r * th.cos(),
                c[2] + r * th.sin() * ph.sin(),
            ]);
        }
    }
    for i in 0..n {
        for j in 0..n {
            let a = (i * n + j) as u32;
            let b = (i * n + (j + 1) % n) as u32;
            let (cc, d) = (a + n as u32, b + n as u32);
            let l = u32::from(i < n / 2);
            faces.push([a, cc, b]);
            faces.push([b, cc, d]);
            labels.extend([l, l]);
        }
    }
    (TriMesh::from_arrays(&pos, &faces).unwrap(), labels)
}

fn count(img: &RgbImage, pred: impl Fn([u8; 3]) -> bool) -> usize {
    (0..img.height())
        .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| pred(img.get(x, y).unwrap()))
        .count()
}

/// Whether `c` is `base` scaled by some shading factor in `0.3..=1` (the flat-shading model).
fn is_shade_of(c: [u8; 3], base: [u8; 3]) -> bool {
    let s = f64::from(c[0].max(c[1]).max(c[2])) / f64::from(base[0].max(base[1]).max(base[2]));
    (0.3..=1.01).contains(&s)
        && c.iter()
            .zip(base)
            .all(|(&ch, b)| (f64::from(ch) - f64::from(b) * s).abs() <= 2.0)
}

#[test]
fn same_input_same_bytes_and_labels_coloured() {
    let (mesh, labels) = sphere(24, 1.0, [0.0; 3]);
    let opts = RenderOptions::DEFAULT
        .with_orientation(Orientation::AsIs)
        .with_size(160, 120);
    let views = View::standard(3);
    let a = render(&mesh, Some(&labels), &Overlay::default(), &views, &opts).unwrap();
    let b = render(&mesh, Some(&labels), &Overlay::default(), &views, &opts).unwrap();
    assert_eq!(a.to_png().unwrap(), b.to_png().unwrap());
    // Both segment colours appear as shades, and the background stays white around.
    let blue = count(&a, |c| is_shade_of(c, label_color(1)));
    let grey = count(&a, |c| {
        is_shade_of(c, label_color(0)) && c != [255, 255, 255]
    });
    assert!(blue > 500 && grey > 500, "blue {blue} grey {grey}");
    assert_eq!(a.get(0, 0), Some([255, 255, 255]));
    // Front view (top-left tile): the upper half is label 1, the lower half label 0.
    let (cols, rows) = tile_grid(3, 160, 120);
    assert_eq!((cols, rows), (2, 2));
    let (cx, cy) = (40, 30);
    assert!(is_shade_of(a.get(cx, cy - 12).unwrap(), label_color(1)));
    assert!(is_shade_of(a.get(cx, cy + 12).unwrap(), label_color(0)));
    // The fourth cell is empty.
    for y in 60..120 {
        for x in 80..160 {
            assert_eq!(a.get(x, y), Some([255, 255, 255]), "({x}, {y})");
        }
    }
}

#[test]
fn without_labels_the_body_is_grey_and_lit_from_the_upper_left() {
    let (mesh, _) = sphere(32, 1.0, [0.0; 3]);
    let opts = RenderOptions::DEFAULT
        .with_orientation(Orientation::AsIs)
        .with_size(100, 100)
        .with_outlines(false);
    let img = render(&mesh, None, &Overlay::default(), &[View::FRONT], &opts).unwrap();
    let grey = label_color(0);
    assert_eq!(
        count(&img, |c| c != [255, 255, 255] && !is_shade_of(c, grey)),
        0
    );
    // Upper-left is brighter than lower-right.
    let ul = img.get(35, 35).unwrap()[0];
    let lr = img.get(65, 65).unwrap()[0];
    assert!(ul > lr + 30, "upper left {ul}, lower right {lr}");
    // The disc fills about pi r^2 with r = 45 px (margin 5 %).
    let covered = count(&img, |c| c != [255, 255, 255]) as f64;
    let expect = std::f64::consts::PI * 45.0 * 45.0;
    assert!(
        (covered - expect).abs() / expect < 0.05,
        "covered {covered}"
    );
}

#[test]
fn nearer_surface_hides_farther_one() {
    // Two spheres along the view axis: the front one (label 1 everywhere via override) hides
    // the back one from the front, and both show from the side.
    let (a, _) = sphere(16, 1.0, [0.0, 0.0, 3.0]);
    let (b, _) = sphere(16, 1.0, [0.0, 0.0, -3.0]);
    let (pa, fa) = a.into_parts();
    let (pb, fb) = b.into_parts();
    let off = pa.len() as u32;
    let nfa = fa.len();
    let pos: Vec<DVec3> = pa.into_iter().chain(pb).collect();
    let faces: Vec<[u32; 3]> = fa
        .into_iter()
        .chain(fb.into_iter().map(|t| t.map(|v| v + off)))
        .collect();
    let mesh = TriMesh::new(pos, faces).unwrap();
    let labels: Vec<u32> = (0..mesh.num_faces())
        .map(|f| if f < nfa { 2 } else { 3 })
        .collect();
    let opts = RenderOptions::DEFAULT
        .with_orientation(Orientation::AsIs)
        .with_size(200, 100);
    let img = render(
        &mesh,
        Some(&labels),
        &Overlay::default(),
        &[View::FRONT, View::SIDE],
        &opts,
    )
    .unwrap();
    let in_tile = |x0: u32, x1: u32, base: [u8; 3]| {
        (0..100)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .filter(|&(x, y)| is_shade_of(img.get(x, y).unwrap(), base))
            .count()
    };
    // Front (+z camera): only the sphere at z = 3 (label 2).
    assert!(in_tile(0, 100, label_color(2)) > 300);
    assert_eq!(in_tile(0, 100, label_color(3)), 0);
    // Side: both.
    assert!(in_tile(100, 200, label_color(2)) > 100);
    assert!(in_tile(100, 200, label_color(3)) > 100);
}

#[test]
fn overlays_are_depth_tested_or_on_top() {
    let (mesh, _) = sphere(24, 1.0, [0.0; 3]);
    let opts = RenderOptions::DEFAULT
        .with_orientation(Orientation::AsIs)
        .with_size(100, 100);
    let red = [230, 10, 10];
    let green = [10, 200, 10];
    let front = OverlayPoint::new(DVec3::new(0.5, 0.0, 0.866), red).with_radius(4.0);
    let back = OverlayPoint::new(DVec3::new(-0.5, 0.0, -0.866), green).with_radius(4.0);
    let ring: Vec<DVec3> = (0..32)
        .map(|i| {
            let a = i as f64 / 32.0 * std::f64::consts::TAU;
            DVec3::new(a.cos(), 0.0, a.sin())
        })
        .collect();
    let blue = [0, 0, 255];
    let mut overlay = Overlay {
        points: vec![front, back],
        polylines: vec![OverlayPolyline::new(ring, blue).with_closed(true)],
        ..Overlay::default()
    };
    let tested = render(&mesh, None, &overlay, &[View::FRONT], &opts).unwrap();
    overlay.depth = OverlayDepth::OnTop;
    let on_top = render(&mesh, None, &overlay, &[View::FRONT], &opts).unwrap();
    let n = |img: &RgbImage, c| count(img, |p| p == c);
    assert!(n(&tested, red) >= 20);
    assert_eq!(n(&tested, green), 0, "the back point is hidden");
    assert!(n(&on_top, green) >= 20, "on top, the back point shows");
    // The equator seen edge-on is a horizontal line across the disc, visible in both.
    assert!(n(&tested, blue) >= 2 * 80);
    assert!(tested.get(20, 50) == Some(blue) || tested.get(20, 49) == Some(blue));
}

#[test]
fn bad_input_is_an_error() {
    let (mesh, labels) = sphere(8, 1.0, [0.0; 3]);
    let o = Overlay::default();
    let v = View::standard(3);
    let opts = RenderOptions::DEFAULT;
    assert!(matches!(
        render(&mesh, Some(&labels[1..]), &o, &v, &opts),
        Err(RenderError::LabelCount {
            expected: 128,
            found: 127
        })
    ));
    assert!(matches!(
        render(&mesh, None, &o, &v, &opts.with_size(0, 10)),
        Err(RenderError::BadSize { .. })
    ));
    assert!(matches!(
        render(&mesh, None, &o, &[], &opts),
        Err(RenderError::NoViews)
    ));
    let bad = Overlay {
        points: vec![OverlayPoint::new(DVec3::new(f64::NAN, 0.0, 0.0), [0, 0, 0])],
        ..Overlay::default()
    };
    assert!(matches!(
        render(&mesh, None, &bad, &v, &opts),
        Err(RenderError::NonFiniteOverlay {
            what: "point",
            index: 0
        })
    ));
    // An empty mesh is just the background.
    let empty = TriMesh::default();
    let img = render(&empty, Some(&[]), &o, &v, &opts.with_size(8, 8)).unwrap();
    assert_eq!(count(&img, |c| c != [255, 255, 255]), 0);
}

#[test]
fn standard_views_and_grids() {
    assert_eq!(View::standard(1), vec![View::FRONT]);
    assert_eq!(View::standard(3), vec![View::FRONT, View::SIDE, View::TOP]);
    let six = View::standard(6);
    assert_eq!(six.len(), 6);
    assert_eq!(six[3], View::new(45.0, 30.0));
    assert_eq!(six[4], View::new(165.0, 30.0));
    assert_eq!(tile_grid(3, 384, 128), (3, 1));
    assert_eq!(tile_grid(3, 128, 384), (1, 3));
    assert_eq!(tile_grid(1, 10, 10), (1, 1));
    assert_eq!(tile_grid(4, 100, 100), (2, 2));
}

/// An axis-aligned box mesh `[0, sx] x [0, sy] x [0, sz]` (12 faces).
fn cuboid(sx: f64, sy: f64, sz: f64) -> TriMesh {
    test_meshes::shapes::cuboid(DVec3::ZERO, DVec3::new(sx, sy, sz))
}

/// Width and height of the non-background pixels' bounding box.
fn extent(img: &RgbImage) -> (u32, u32) {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for y in 0..img.height() {
        for x in 0..img.width() {
            if img.get(x, y) != Some([255, 255, 255]) {
                (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            }
        }
    }
    (x1 + 1 - x0, y1 + 1 - y0)
}

#[test]
fn auto_orientation_stands_the_longest_axis_up() {
    // Long along z, medium along x, thin along y.
    let mesh = cuboid(2.0, 0.5, 4.0);
    let o = Overlay::default();
    let opts = RenderOptions::DEFAULT.with_size(100, 100);
    let auto = render(&mesh, None, &o, &[View::FRONT], &opts).unwrap();
    let (w, h) = extent(&auto);
    // Height fills 90 px; the width is half of it (x extent 2 against 4).
    assert_eq!(h, 90);
    assert!((44..=46).contains(&w), "width {w}");
    let as_is = render(
        &mesh,
        None,
        &o,
        &[View::FRONT],
        &opts.with_orientation(Orientation::AsIs),
    )
    .unwrap();
    // From +z as is: x across (2), y up (0.5).
    let (w, h) = extent(&as_is);
    assert_eq!(w, 90);
    assert!((22..=23).contains(&h), "height {h}");
}
