//! `meshseg render` and `meshseg plot` end to end, on a box written in the test.

mod common;

use std::path::Path;

use common::{Arg, assert_fails_with, fixture, run, run_ok, write};
use meshseg::mesh::DVec3;
use meshseg::render::RgbImage;

/// A 2 x 1 x 4 box as OFF (12 faces); faces 0..6 get label 0, the rest label 1.
fn write_box(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let cuboid = test_meshes::shapes::cuboid(DVec3::ZERO, DVec3::new(2.0, 1.0, 4.0));
    let mesh = dir.join("box.off");
    meshseg::mesh::io::write_mesh(&mesh, &cuboid).unwrap();
    let seg = write(dir, "box.seg", "0\n0\n0\n0\n0\n0\n1\n1\n1\n1\n1\n1\n");
    (mesh, seg)
}

/// An explain file in the shape of `meshseg segment --explain` (`meshseg::explain::Explain`): a feature on the top
/// front face (y = 0, which faces the front view once the box stands on its long z axis), a
/// marching path down the box with a contour ring at z = 2, and a skipped path.
const EXPLAIN: &str = r#"{
  "mesh": "box.off", "preset": "default", "area": 28.0, "faces": 12, "step": 0.5,
  "threshold": 1.0,
  "features": [{"vertex": 7, "position": [1.0, 0.0, 3.5], "score": 1.0}],
  "paths": [
    {"feature": 0, "vertex": 7, "round": 0, "target": null, "candidates": [],
     "points": [[1,0.5,4],[1,0.5,3.5],[1,0.5,3],[1,0.5,2.5],[1,0.5,2],[1,0.5,1.5]],
     "normals": [[0,0,1],[0,0,1],[0,0,1],[0,0,1],[0,0,1],[0,0,1]],
     "areas": [0.2, 0.4, 0.5, 0.55, 2.0, null],
     "ratios": [null, 0.3, 0.5, 0.8, 1.6, null],
     "threshold": 1.0, "boundary": 4, "skipped": null,
     "contour": [[0,0,2],[2,0,2],[2,1,2],[0,1,2]], "contour_closed": true,
     "outcome": "separated", "dropped": null, "label": 1},
    {"feature": 0, "vertex": 7, "round": 1, "target": null, "candidates": [],
     "points": [], "normals": [], "areas": [5.0], "ratios": [null],
     "threshold": 1.0, "boundary": null, "skipped": "first-area-too-large",
     "contour": [], "contour_closed": null,
     "outcome": "separated", "dropped": null, "label": 1}
  ],
  "unmarched": [],
  "labels_count": 2
}"#;

#[test]
fn render_writes_a_png_and_names_bad_files() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, seg) = write_box(dir.path());
    let out = dir.path().join("box.png");
    run_ok(
        "render",
        &[&mesh, &"--seg", &seg, &"--size", &"120x80", &"-o", &out],
    );
    let img = RgbImage::from_png(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (120, 80));
    // Both labels are drawn, each in a shade of its palette colour (the renderer's flat
    // shading scales the colour by 0.3 to 1: mesh-render's `is_shade_of` test).
    let is_shade_of = |c: [u8; 3], base: [u8; 3]| {
        let s = f64::from(c[0].max(c[1]).max(c[2])) / f64::from(base[0].max(base[1]).max(base[2]));
        (0.3..=1.01).contains(&s)
            && c.iter()
                .zip(base)
                .all(|(&ch, b)| (f64::from(ch) - f64::from(b) * s).abs() <= 2.0)
    };
    let count = |base: [u8; 3]| {
        (0..80)
            .flat_map(|y| (0..120).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let c = img.get(x, y).unwrap();
                c != [255, 255, 255] && is_shade_of(c, base)
            })
            .count()
    };
    let palette = meshseg::mesh::palette::label_color;
    let (body, part) = (count(palette(0)), count(palette(1)));
    assert!(
        body > 100 && part > 100,
        "{body} body pixels, {part} part pixels"
    );

    // Wrong label count: the error names the .seg file and nothing is written.
    let bad = write(dir.path(), "bad.seg", "0\n1\n");
    let out2 = dir.path().join("bad.png");
    let st = run("render", &[&mesh, &"--seg", &bad, &"-o", &out2]);
    assert_fails_with(&st, &["bad.seg", "2 labels", "12 faces"]);
    assert!(!out2.exists());

    // Bad size.
    let st = run("render", &[&mesh, &"--size", &"0x5"]);
    assert_fails_with(&st, &["bad size"]);
}

#[test]
fn render_draws_explain_overlays() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = write_box(dir.path());
    let explain = write(dir.path(), "box.json", EXPLAIN);
    let plain = dir.path().join("plain.png");
    let over = dir.path().join("over.png");
    for (out, with) in [(&plain, false), (&over, true)] {
        let mut args: Vec<Arg> = vec![&mesh, &"--size", &"200x100", &"--views", &"1", &"-o", out];
        if with {
            args.push(&"--explain");
            args.push(&explain);
        }
        run_ok("render", &args);
    }
    let a = RgbImage::from_png(&std::fs::read(&plain).unwrap()).unwrap();
    let b = RgbImage::from_png(&std::fs::read(&over).unwrap()).unwrap();
    let count = |img: &RgbImage, f: &dyn Fn([u8; 3]) -> bool| {
        (0..img.height())
            .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| f(img.get(x, y).unwrap()))
            .count()
    };
    let red = |c: [u8; 3]| c == [220, 30, 30];
    let black = |c: [u8; 3]| c == [20, 20, 20];
    assert_eq!(count(&a, &red), 0);
    assert!(count(&b, &red) > 5, "the feature point is drawn");
    assert!(count(&b, &black) > 20, "the contour is drawn");

    // A broken explain file: the error names it.
    let broken = write(dir.path(), "broken.json", "{\"paths\": [");
    let st = run("render", &[&mesh, &"--explain", &broken]);
    assert_fails_with(&st, &["broken.json"]);
}

/// The cuts made without a feature point: a handle's cut contour (a ring at z = 2) and a
/// crease-loop part's edges (the outline of the front face, y = 0), each alone.
#[test]
fn render_draws_handle_and_crease_cuts() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _) = write_box(dir.path());
    let head = r#"{"mesh": "box.off", "preset": "default", "area": 28.0, "faces": 12,
        "step": 0.5, "threshold": 1.0, "features": [], "paths": [], "unmarched": [],
        "labels_count": 2, "#;
    let handle = r#""handles": [{"start": 0, "target": 7, "cycle": [0, 1, 3, 2],
        "length": 6.0, "boundaries": [4, 4],
        "contours": [[[0,0,2],[2,0,2],[2,1,2],[0,1,2]]], "label": 1, "dropped": null}],
        "creases": []}"#;
    let crease = r#""handles": [], "creases": [{"faces": 2, "area": 8.0,
        "edges": [[0, 1], [1, 5], [4, 5], [0, 4]], "label": 1, "dropped": null}]}"#;
    let black = |c: [u8; 3]| c == [20, 20, 20];
    for (name, tail) in [
        ("handle", handle),
        ("crease", crease),
        ("none", r#""handles": []}"#),
    ] {
        let explain = write(
            dir.path(),
            &format!("{name}.json"),
            &format!("{head}{tail}"),
        );
        let out = dir.path().join(format!("{name}.png"));
        run_ok(
            "render",
            &[
                &mesh,
                &"--size",
                &"200x100",
                &"--views",
                &"1",
                &"--explain",
                &explain,
                &"-o",
                &out,
            ],
        );
        let img = RgbImage::from_png(&std::fs::read(&out).unwrap()).unwrap();
        let n = (0..img.height())
            .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| black(img.get(x, y).unwrap()))
            .count();
        if name == "none" {
            assert_eq!(n, 0, "nothing to draw");
        } else {
            assert!(n > 20, "the {name}'s cut is drawn ({n} pixels)");
        }
    }
}

#[test]
fn plot_marks_threshold_and_boundary() {
    let dir = tempfile::tempdir().unwrap();
    let explain = write(dir.path(), "e.json", EXPLAIN);
    let svg = dir.path().join("e.svg");
    run_ok("plot", &[&explain, &"-o", &svg]);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    assert!(text.contains("boundary k = 4"));
    assert!(text.contains("T_c = 1"));
    assert!(text.contains("skipped, first-area-too-large"));
    // Two panels per path: path 0 has 5 defined areas (one null) and 4 defined ratios, path 1
    // one area.
    assert_eq!(text.matches("cross-section area a_k").count(), 3); // title + 2 panels
    let dots = text.matches("<circle").count();
    assert_eq!(dots, 5 + 4 + 1);

    let png = dir.path().join("e.png");
    run_ok("plot", &[&explain, &"-o", &png]);
    let img = RgbImage::from_png(&std::fs::read(&png).unwrap()).unwrap();
    assert_eq!(img.width(), 960);
    let green = meshseg::mesh::palette::label_color(3);
    let has_green =
        (0..img.height()).any(|y| (0..img.width()).any(|x| img.get(x, y) == Some(green)));
    assert!(has_green, "the boundary line is drawn");
    // The PNG has the SVG's words: the title (rgb(60,60,60), 15 px, centred on y = 24) draws
    // dark pixels in its band and nowhere above it, and the right panel's label
    // "R_k (eq. 3)" (orange, centred over the panel at y = 84) is there too.
    let count = |x0: u32, x1: u32, y0: u32, y1: u32, f: &dyn Fn([u8; 3]) -> bool| {
        (y0..y1)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .filter(|&(x, y)| f(img.get(x, y).unwrap()))
            .count()
    };
    let title_ink = |c: [u8; 3]| c.iter().all(|&v| (50..=75).contains(&v));
    let title = count(200, 760, 10, 30, &title_ink);
    assert!(
        title > 150,
        "{title} title-coloured pixels in the title band"
    );
    assert_eq!(count(0, 960, 0, 8, &|c| c != [255; 3]), 0, "nothing above");
    let orange = |c: [u8; 3]| c[0] > 200 && c[1] > 90 && c[1] < 170 && c[2] < 90;
    let label = count(700, 790, 72, 90, &orange);
    assert!(label > 20, "{label} orange pixels of the R_k label");

    let st = run("plot", &[&explain, &"-o", &dir.path().join("e.txt")]);
    assert_fails_with(&st, &[]);
}

/// The real `meshseg segment --explain` output plots and overlays, and `--png` writes the
/// preview (on the stick-figure fixture).
#[test]
fn segment_explain_plots_and_png() {
    let fixture = common::fixture("stick.off");
    if !fixture.is_file() {
        eprintln!("skipping: no fixtures/stick.off (generated by `cargo xtask fixtures`)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (seg, ex, png) = (
        dir.path().join("s.seg"),
        dir.path().join("s.json"),
        dir.path().join("s.png"),
    );
    run_ok(
        "segment",
        &[&fixture, &"-o", &seg, &"--explain", &ex, &"--png", &png],
    );
    let img = RgbImage::from_png(&std::fs::read(&png).unwrap()).unwrap();
    assert_eq!((img.width(), img.height()), (512, 512));
    let red = (0..512)
        .flat_map(|y| (0..512).map(move |x| (x, y)))
        .filter(|&(x, y)| img.get(x, y) == Some([220, 30, 30]))
        .count();
    assert!(red > 20, "feature points are drawn");
    // The same picture from `meshseg render --seg --explain`.
    let png2 = dir.path().join("r.png");
    run_ok(
        "render",
        &[&fixture, &"--seg", &seg, &"--explain", &ex, &"-o", &png2],
    );
    // (Equal up to overlay pixels moved by the JSON round trip of the positions.)
    let img2 = RgbImage::from_png(&std::fs::read(&png2).unwrap()).unwrap();
    let differ = img
        .as_raw()
        .chunks_exact(3)
        .zip(img2.as_raw().chunks_exact(3))
        .filter(|(a, b)| a != b)
        .count();
    assert!(differ < 512 * 512 / 200, "{differ} pixels differ");
    let svg = dir.path().join("s.svg");
    run_ok("plot", &[&ex, &"-o", &svg]);
    let text = std::fs::read_to_string(&svg).unwrap();
    let explain: meshseg::explain::Explain =
        serde_json::from_str(&std::fs::read_to_string(&ex).unwrap()).unwrap();
    assert!(!explain.paths.is_empty());
    assert_eq!(text.matches("R_k (eq. 3)").count(), explain.paths.len());
    for p in &explain.paths {
        if let Some(k) = p.boundary {
            assert!(text.contains(&format!("boundary k = {k}")));
        }
    }
}

/// `meshseg segment --html` writes one self-contained 3D view page (viewer inline), with the
/// `--reference` segmentation beside ours and the explain layers' toggles; a reference of the
/// wrong length is refused, naming the file, and no page is written.
#[test]
fn segment_html_writes_the_3d_view() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, seg) = write_box(dir.path());
    let html = dir.path().join("box.html");
    run_ok("segment", &[&mesh, &"--html", &html, &"--reference", &seg]);
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("id=\"meshseg-data\""));
    assert!(
        page.contains(meshseg::render::VIEWER_SCRIPT),
        "viewer inline"
    );
    assert!(page.contains("<b>box.seg</b>"), "the reference pane");
    assert!(page.contains("data-layer=\"feature points\""));
    assert!(page.contains("data-layer=\"cut contours\""));

    let bad = write(dir.path(), "bad.seg", "0\n1\n");
    let html2 = dir.path().join("bad.html");
    let st = run("segment", &[&mesh, &"--html", &html2, &"--reference", &bad]);
    assert_fails_with(&st, &["bad.seg"]);
    assert!(!html2.exists());
}

/// The `<body>` attributes after headless Chromium ran the page at `url` (`--dump-dom`, the
/// flags of mesh-render's viewer tests: software WebGL, a fresh profile, 10 s of virtual time).
fn dump_dom(exe: &Path, url: &str) -> String {
    let profile = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(exe)
        .args(test_meshes::HEADLESS_FLAGS)
        .arg("--dump-dom")
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(url)
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&out.stdout).into_owned();
    let body = dom.find("<body").map_or("", |at| {
        let rest = &dom[at..];
        &rest[..rest.find('>').unwrap_or(rest.len())]
    });
    body.to_string()
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    let end = tag[at..].find('"')?;
    Some(&tag[at..at + end])
}

/// FNV-1a, 32 bits, over the labels as `u32` little-endian, in lowercase hex (the page's
/// `data-labels-hash`).
fn labels_hash(labels: &[u32]) -> String {
    let mut h: u32 = 0x811c_9dc5;
    for l in labels {
        for b in l.to_le_bytes() {
            h = (h ^ u32::from(b)).wrapping_mul(0x0100_0193);
        }
    }
    format!("{h:08x}")
}

fn distinct(labels: &[u32]) -> usize {
    labels
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len()
}

/// `meshseg segment --html` puts the part tree on the page: a slider from the tree's fewest
/// to most parts that opens at the automatic count (or `--parts N`), the automatic count
/// marked, and one row per node, those in at the opening count highlighted.
#[test]
fn segment_html_has_the_part_count_slider_and_the_node_list() {
    let dir = tempfile::tempdir().unwrap();
    let mesh_path = fixture("vase.off");
    let mesh = meshseg::mesh::read_mesh(&mesh_path).unwrap();
    let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT).unwrap();
    let tree = seg.tree();
    assert_eq!(
        tree.auto_labels(),
        &seg.labels[..],
        "the pane shows seg.labels"
    );
    let (lo, auto, hi) = (tree.min_parts(), tree.auto_parts(), tree.max_parts());
    assert!(
        hi > auto,
        "vase has dropped candidates above the automatic level"
    );
    for (parts, start) in [(None, auto), (Some(lo), lo)] {
        let html = dir.path().join("vase.html");
        let mut args: Vec<Arg> = vec![&mesh_path, &"--html", &html];
        let n = parts.map(|n: usize| n.to_string());
        if let Some(n) = &n {
            args.extend([&"--parts" as Arg, n]);
        }
        run_ok("segment", &args);
        let page = std::fs::read_to_string(&html).unwrap();
        assert!(page.contains(&format!(
            "id=\"meshseg-parts\" data-pane=\"0\" min=\"{lo}\" max=\"{hi}\" value=\"{start}\""
        )));
        assert!(page.contains(&format!(
            "<option value=\"{auto}\" label=\"automatic\"></option>"
        )));
        assert_eq!(page.matches("<tr data-node=").count(), tree.nodes().len());
        let in_rows = tree
            .nodes()
            .iter()
            .filter(|n| n.level.is_some_and(|l| l <= start))
            .count();
        assert_eq!(in_rows, start);
        assert_eq!(page.matches(" class=\"in\"").count(), in_rows);
    }
}

/// The slider's labellings in a real browser: the page opened at `#parts=N` colours the
/// labelling with `N` segments that `Segmentation::labels_with_parts` cuts in Rust (same
/// count, same distinct labels, same FNV-1a hash of the labels), and opened without a count
/// it shows the automatic labelling. Starfish (arms, below the automatic level) and vase
/// (dropped candidates, above it). Skips when no Chromium is on `PATH`.
#[test]
fn segment_html_slider_cuts_the_tree_in_headless_chromium() {
    let Some(exe) = test_meshes::chromium() else {
        eprintln!(
            "skipping segment_html_slider_cuts_the_tree_in_headless_chromium: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    for name in ["starfish", "vase"] {
        let mesh_path = fixture(&format!("{name}.off"));
        let mesh = meshseg::mesh::read_mesh(&mesh_path).unwrap();
        let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT).unwrap();
        let tree = seg.tree();
        let html = dir.path().join(format!("{name}.html"));
        run_ok("segment", &[&mesh_path, &"--html", &html]);
        let url = format!("file://{}", html.display());
        let auto = tree.auto_parts();
        let mut counts = vec![(None, auto), (Some(2), 2), (Some(auto), auto)];
        if tree.max_parts() > auto {
            counts.push((Some(tree.max_parts()), tree.max_parts()));
        }
        // A count beyond the tree is held at its most parts, as `--parts` does.
        counts.push((Some(tree.max_parts() + 3), tree.max_parts()));
        for (ask, n) in counts {
            let at = ask.map_or(url.clone(), |k| format!("{url}#parts={k}"));
            let body = dump_dom(&exe, &at);
            assert_eq!(
                attr(&body, "data-viewer-status"),
                Some("ok"),
                "{name} {ask:?}: {body}"
            );
            let want = seg.labels_with_parts(n);
            if ask.is_none() {
                assert_eq!(want, seg.labels);
            }
            let parts = n.to_string();
            let segments = distinct(&want).to_string();
            assert_eq!(
                (
                    attr(&body, "data-parts"),
                    attr(&body, "data-segments"),
                    attr(&body, "data-labels-hash")
                ),
                (
                    Some(parts.as_str()),
                    Some(segments.as_str()),
                    Some(labels_hash(&want).as_str())
                ),
                "{name} at {ask:?}"
            );
        }
    }
}
