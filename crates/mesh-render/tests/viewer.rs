//! The 3D view in a real browser: headless Chromium opens the page from `file://`, and the
//! page must report that the model drew (`data-viewer-status="ok"`, enough non-background
//! pixels), with no console error; a screenshot must show the segment colours.
//!
//! Skips (with a message on stderr) only when no Chromium is on `PATH`
//! (`apt-get install -y chromium`). `MESHSEG_KEEP_SCREENSHOT=FILE.png` keeps the screenshot.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use meshseg_mesh_core::palette::label_color;
use meshseg_mesh_core::{DVec3, TriMesh, read_mesh, read_seg};
use meshseg_mesh_render::{
    OverlayPoint, OverlayPolyline, RgbImage, VIEWER_SCRIPT, VIEWER_SCRIPT_NAME, ViewerLayer,
    ViewerPage, ViewerPane, ViewerScript, viewer_html,
};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// Runs headless Chromium on `url`; returns (stdout, stderr), or panics after 120 s.
fn run_chromium(exe: &Path, args: &[String], url: &str) -> (String, String) {
    let profile = tempfile::tempdir().unwrap();
    let mut child = std::process::Command::new(exe)
        .args(test_meshes::HEADLESS_FLAGS)
        .args(["--enable-logging=stderr", "--v=0"])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(args)
        .arg(url)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let read = |mut r: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            r.read_to_string(&mut s).ok();
            s
        })
    };
    let out = read(Box::new(child.stdout.take().unwrap()));
    let err = read(Box::new(child.stderr.take().unwrap()));
    let deadline = Instant::now() + Duration::from_secs(120);
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            child.kill().ok();
            panic!("chromium did not finish within 120 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    (out.join().unwrap(), err.join().unwrap())
}

/// The console messages of the page (Chromium logs them as `CONSOLE` entries), less the
/// software GL's performance notes ("GPU stall due to ReadPixels": the pixel check's read).
fn console_lines(stderr: &str) -> Vec<&str> {
    stderr
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .filter(|l| !(l.contains("GL Driver Message") && l.contains("Performance")))
        .collect()
}

fn attr<'a>(dom: &'a str, name: &str) -> Option<&'a str> {
    let at = dom.find(&format!("{name}=\""))? + name.len() + 2;
    let end = dom[at..].find('"')?;
    Some(&dom[at..at + end])
}

/// The plier fixture with its reference labels and a second labelling (halves by x), the
/// vertices of the reference's first segment as feature points and one contour.
fn page_files(dir: &Path, script: ViewerScript) -> (PathBuf, TriMesh) {
    let mesh = read_mesh(fixtures().join("plier.off")).unwrap();
    let human = read_seg(fixtures().join("plier.seg"), Some(mesh.num_faces())).unwrap();
    let cx = mesh.bounding_box().center().x;
    let ours: Vec<u32> = mesh
        .faces()
        .iter()
        .map(|t| u32::from(mesh.positions()[t[0] as usize].x > cx) + 1)
        .collect();
    let bb = mesh.bounding_box();
    let mut features = ViewerLayer::new("feature points");
    features
        .points
        .push(OverlayPoint::new(bb.max, [220, 30, 30]).with_radius(5.0));
    features
        .points
        .push(OverlayPoint::new(bb.min, [220, 30, 30]).with_radius(5.0));
    let mut contours = ViewerLayer::new("cut contours");
    let c = bb.center();
    let r = (bb.max - bb.min).length() * 0.2;
    contours.polylines.push(
        OverlayPolyline::new(
            (0..32)
                .map(|i| {
                    let a = i as f64 / 32.0 * std::f64::consts::TAU;
                    c + DVec3::new(0.0, a.cos() * r, a.sin() * r)
                })
                .collect(),
            [20, 20, 20],
        )
        .with_closed(true),
    );
    let page = ViewerPage::new("plier: ours and human", &mesh)
        .with_pane(
            ViewerPane::new("ours", Some(&ours))
                .with_layer(features)
                .with_layer(contours),
        )
        .with_pane(ViewerPane::new("human", Some(&human)))
        .with_script(script);
    let html = viewer_html(&page).unwrap();
    let path = dir.join("view.html");
    std::fs::write(&path, html).unwrap();
    std::fs::write(dir.join(VIEWER_SCRIPT_NAME), VIEWER_SCRIPT).unwrap();
    (path, mesh)
}

#[test]
fn page_is_small_and_refuses_bad_labels() {
    let dir = tempfile::tempdir().unwrap();
    let (path, mesh) = page_files(dir.path(), ViewerScript::Beside(VIEWER_SCRIPT_NAME.into()));
    let len = std::fs::metadata(&path).unwrap().len() as usize;
    // u16 positions (6 B/vertex), u16 indices (6 B/face), u8 labels for two panes, base64.
    let raw = 6 * mesh.num_vertices() + 6 * mesh.num_faces() + 2 * mesh.num_faces();
    assert!(
        len < raw * 4 / 3 + 8000,
        "page of {len} B for {raw} B of data"
    );
    let labels = vec![0; mesh.num_faces() + 1];
    let page = ViewerPage::new("x", &mesh).with_pane(ViewerPane::new("bad", Some(&labels)));
    assert!(matches!(
        viewer_html(&page),
        Err(meshseg_mesh_render::RenderError::LabelCount { .. })
    ));
}

#[test]
fn view_draws_in_headless_chromium() {
    let Some(exe) = test_meshes::chromium_or_skip("view_draws_in_headless_chromium") else {
        return;
    };
    for script in [
        ViewerScript::Beside(VIEWER_SCRIPT_NAME.into()),
        ViewerScript::Inline,
    ] {
        let dir = tempfile::tempdir().unwrap();
        let (path, _) = page_files(dir.path(), script.clone());
        if script == ViewerScript::Inline {
            std::fs::remove_file(dir.path().join(VIEWER_SCRIPT_NAME)).unwrap();
        }
        let url = format!("file://{}", path.display());
        let (dom, log) = run_chromium(&exe, &["--dump-dom".into()], &url);
        assert_eq!(
            attr(&dom, "data-viewer-status"),
            Some("ok"),
            "{script:?}: the viewer ran; DOM starts {:.400}; console: {:?}",
            dom,
            console_lines(&log)
        );
        let drawn: usize = attr(&dom, "data-drawn-pixels").unwrap().parse().unwrap();
        assert!(drawn > 5000, "{script:?}: {drawn} pixels drawn");
        let console = console_lines(&log);
        assert!(
            console.is_empty(),
            "{script:?}: console messages {console:?}"
        );

        let shot = dir.path().join("shot.png");
        run_chromium(
            &exe,
            &[
                format!("--screenshot={}", shot.display()),
                "--window-size=1000,600".into(),
            ],
            &url,
        );
        if let Ok(keep) = std::env::var("MESHSEG_KEEP_SCREENSHOT") {
            std::fs::copy(&shot, keep).unwrap();
        }
        let img = RgbImage::from_png(&std::fs::read(&shot).unwrap()).unwrap();
        // The segment colours show (shaded): ours (label 1 blue, label 2 orange) on the left
        // half of the canvas, the human labels (also blue and orange among them) on the right.
        let [b1, o2] = [label_color(1), label_color(2)];
        assert!(
            b1[2] > b1[0] + 100 && o2[0] > o2[2] + 200,
            "the palette's blue and orange"
        );
        let blue = |c: [u8; 3]| i32::from(c[2]) > i32::from(c[0]) + 60;
        let orange = |c: [u8; 3]| i32::from(c[0]) > i32::from(c[2]) + 100 && c[1] > 60;
        let count = |x0: u32, x1: u32, f: &dyn Fn([u8; 3]) -> bool| {
            (60..img.height())
                .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                .filter(|&(x, y)| f(img.get(x, y).unwrap()))
                .count()
        };
        let w = img.width();
        for (half, x0) in [("left", 0), ("right", w / 2)] {
            let (b, o) = (count(x0, x0 + w / 2, &blue), count(x0, x0 + w / 2, &orange));
            assert!(
                b > 2000 && o > 2000,
                "{script:?}: {b} blue and {o} orange pixels in the {half} pane"
            );
        }
        let bg = count(0, w, &|c| c == [255, 255, 255]);
        assert!(
            bg < (w * img.height()) as usize * 9 / 10,
            "not a blank page"
        );
    }
}
