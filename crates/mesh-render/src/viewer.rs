//! Interactive 3D views of segmented meshes: one self-contained HTML page per mesh.
//!
//! [`viewer_html`] writes a page that shows the mesh with one colour per segment (the palette
//! of the PNG previews, [`mesh_core::palette::label_color`]), orbit (left drag), zoom (wheel),
//! pan (right drag), one or more segmentations side by side that turn together (ours and the
//! human one), and overlay layers (feature points, cut contours) that checkboxes switch on
//! and off.
//!
//! ```
//! use mesh_core::{DVec3, TriMesh};
//! use mesh_render::{OverlayPoint, ViewerLayer, ViewerPage, ViewerPane, ViewerScript, viewer_html};
//!
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let ours = [0, 0, 1, 1];
//! let human = [0, 1, 1, 1];
//! let mut features = ViewerLayer::new("feature points");
//! features.points.push(OverlayPoint::new(DVec3::new(0.0, 0.0, 1.0), [220, 30, 30]));
//! let page = ViewerPage::new("tetrahedron", &mesh)
//!     .with_pane(ViewerPane::new("ours", Some(&ours)).with_layer(features))
//!     .with_pane(ViewerPane::new("human", Some(&human)))
//!     .with_script(ViewerScript::Beside("meshseg-viewer.js".into()));
//! let html = viewer_html(&page)?;
//! assert!(html.contains("<canvas id=\"meshseg-canvas\""));
//! // The page loads the shared bundle from beside it: write it there once.
//! let dir = std::env::temp_dir();
//! std::fs::write(dir.join("meshseg-viewer.js"), mesh_render::VIEWER_SCRIPT)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## The viewer
//! three.js (the most used WebGL library on npm, MIT) with its `OrbitControls`, bundled once
//! by `viewer/build.sh` (esbuild, from the versions pinned in `viewer/package-lock.json`) into
//! one minified classic script, [`VIEWER_SCRIPT`] (about 560 kB), vendored in
//! `viewer/dist/` with three.js's licence, so that the Rust build needs neither npm nor the
//! network. A page opened from `file://` cannot import ES modules or `fetch()` local files in
//! Chromium, so the page carries its mesh inline and loads the viewer either inline
//! ([`ViewerScript::Inline`], one file) or as a classic `<script src>` beside it
//! ([`ViewerScript::Beside`], one shared copy for many pages).
//!
//! ## The data in the page
//! `<script type="application/json" id="meshseg-data">` holds: `positions` (vertex positions
//! quantised to `u16` over the bounding box `min`..`max`, little-endian, base64: an error of
//! at most 1/131070 of the box per axis), `index` (the triangles as `u16` or `u32`, the
//! smallest that holds the vertex count), per pane its `labels` (`u8`, `u16` or `u32` per
//! face), `colors` (one RGB per label) and `layers` (points with colour and pixel radius,
//! polylines with colour and closedness), and the camera frame `up` and `front`
//! ([`crate::Orientation::Auto`]: the longest bounding-box axis up, as in the PNG previews).
//! Measured: benchmark model 1 (4,706 vertices, 9,408 faces, ours and one human
//! segmentation, via `meshseg segment --html`) makes a page of 826 kB with the viewer
//! inline, so about 256 kB with [`ViewerScript::Beside`].
//!
//! ## Checking that it drew
//! After the first frame the page reads its pixels back (`preserveDrawingBuffer`) and writes
//! `data-viewer-status="ok"` (or `"error: …"`, also for script errors and a missing viewer
//! script), `data-drawn-pixels` (pixels that differ from the background) and
//! `data-canvas-size` (CSS and drawing-buffer sizes) on `<body>`;
//! a headless browser's `--dump-dom` shows them.

use base64::Engine as _;
use base64::engine::general_purpose::STANDARD as B64;
use mesh_core::TriMesh;
use mesh_core::palette::label_color;
use serde::Serialize;

use crate::{Orientation, OverlayPoint, OverlayPolyline, RenderError};

/// The bundled viewer (three.js and OrbitControls, minified classic script).
pub const VIEWER_SCRIPT: &str = include_str!("../viewer/dist/meshseg-viewer.js");

/// The file name under which [`ViewerScript::Beside`] pages usually find [`VIEWER_SCRIPT`].
pub const VIEWER_SCRIPT_NAME: &str = "meshseg-viewer.js";

/// How a page gets the viewer script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ViewerScript {
    /// Inside the page (one file of about 560 kB plus the mesh).
    Inline,
    /// A classic `<script src="…">` with this relative URL; write [`VIEWER_SCRIPT`] there.
    Beside(String),
}

/// A set of overlays that one checkbox switches on and off.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerLayer {
    /// Name on the checkbox; panes' layers of the same name switch together.
    pub name: String,
    /// Dots (radius in pixels).
    pub points: Vec<OverlayPoint>,
    /// Lines (drawn one pixel wide: WebGL lines have no width).
    pub polylines: Vec<OverlayPolyline>,
    /// Shown when the page opens. Default value: true.
    pub visible: bool,
}

impl ViewerLayer {
    /// An empty, visible layer.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            points: Vec::new(),
            polylines: Vec::new(),
            visible: true,
        }
    }

    /// Sets whether the layer shows when the page opens.
    pub fn with_visible(mut self, visible: bool) -> Self {
        self.visible = visible;
        self
    }
}

/// One view of the mesh: a segmentation and its layers.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerPane<'a> {
    /// Caption (e.g. "ours", "human").
    pub name: String,
    /// One label per face, or `None` for the plain body colour.
    pub labels: Option<&'a [u32]>,
    /// Overlays.
    pub layers: Vec<ViewerLayer>,
}

impl<'a> ViewerPane<'a> {
    /// A pane without layers.
    pub fn new(name: impl Into<String>, labels: Option<&'a [u32]>) -> Self {
        Self {
            name: name.into(),
            labels,
            layers: Vec::new(),
        }
    }

    /// Adds a layer.
    pub fn with_layer(mut self, layer: ViewerLayer) -> Self {
        self.layers.push(layer);
        self
    }
}

/// Everything on one page.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerPage<'a> {
    /// Page title and heading.
    pub title: String,
    /// The mesh.
    pub mesh: &'a TriMesh,
    /// Side-by-side views (at least one; none is taken as one unlabelled pane).
    pub panes: Vec<ViewerPane<'a>>,
    /// Where the viewer script comes from. Default value: [`ViewerScript::Inline`].
    pub script: ViewerScript,
    /// Background colour. Default value: white.
    pub background: [u8; 3],
}

impl<'a> ViewerPage<'a> {
    /// A page without panes, the viewer inline, on white.
    pub fn new(title: impl Into<String>, mesh: &'a TriMesh) -> Self {
        Self {
            title: title.into(),
            mesh,
            panes: Vec::new(),
            script: ViewerScript::Inline,
            background: [255, 255, 255],
        }
    }

    /// Adds a pane.
    pub fn with_pane(mut self, pane: ViewerPane<'a>) -> Self {
        self.panes.push(pane);
        self
    }

    /// Sets where the viewer script comes from.
    pub fn with_script(mut self, script: ViewerScript) -> Self {
        self.script = script;
        self
    }
}

#[derive(Serialize)]
struct Data<'a> {
    title: &'a str,
    background: [u8; 3],
    up: [f64; 3],
    front: [f64; 3],
    positions: Positions,
    index: Packed,
    panes: Vec<PaneData>,
}

#[derive(Serialize)]
struct Positions {
    min: [f64; 3],
    max: [f64; 3],
    data: String,
}

#[derive(Serialize)]
struct Packed {
    #[serde(rename = "type")]
    kind: &'static str,
    data: String,
}

#[derive(Serialize)]
struct PaneData {
    name: String,
    labels: Option<Packed>,
    colors: Vec<[u8; 3]>,
    layers: Vec<LayerData>,
}

#[derive(Serialize)]
struct LayerData {
    name: String,
    visible: bool,
    points: Vec<PointData>,
    polylines: Vec<LineData>,
}

#[derive(Serialize)]
struct PointData {
    position: [f64; 3],
    color: [u8; 3],
    radius: f64,
}

#[derive(Serialize)]
struct LineData {
    points: Vec<[f64; 3]>,
    color: [u8; 3],
    closed: bool,
}

/// Packs integers in the smallest of `u8`/`u16`/`u32` that holds `max`, little-endian, base64.
fn pack(values: impl Iterator<Item = u32>, max: u32) -> Packed {
    let mut bytes = Vec::new();
    let kind = if max <= u32::from(u8::MAX) {
        bytes.extend(values.map(|v| v as u8));
        "u8"
    } else if max <= u32::from(u16::MAX) {
        values.for_each(|v| bytes.extend_from_slice(&(v as u16).to_le_bytes()));
        "u16"
    } else {
        values.for_each(|v| bytes.extend_from_slice(&v.to_le_bytes()));
        "u32"
    };
    Packed {
        kind,
        data: B64.encode(bytes),
    }
}

/// Packs with at least `u16` (the index buffer: WebGL has no `u8` triangle indices here).
fn pack_index(mesh: &TriMesh) -> Packed {
    let max = (mesh.num_vertices() as u32).saturating_sub(1).max(256);
    pack(mesh.faces().iter().flatten().copied(), max)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page as HTML.
///
/// # Errors
/// [`RenderError::LabelCount`] when a pane's labels are not one per face,
/// [`RenderError::NonFiniteOverlay`] when a layer's point or polyline is not finite.
pub fn viewer_html(page: &ViewerPage) -> Result<String, RenderError> {
    let mesh = page.mesh;
    let bb = mesh.bounding_box();
    let (min, max) = if mesh.num_vertices() == 0 {
        ([0.0; 3], [0.0; 3])
    } else {
        (bb.min.to_array(), bb.max.to_array())
    };
    let mut q = Vec::with_capacity(mesh.num_vertices() * 6);
    for p in mesh.positions() {
        for k in 0..3 {
            let span = max[k] - min[k];
            let t = if span > 0.0 {
                (p[k] - min[k]) / span
            } else {
                0.0
            };
            q.extend_from_slice(&((t.clamp(0.0, 1.0) * 65535.0).round() as u16).to_le_bytes());
        }
    }
    let axes = Orientation::Auto.axes(mesh);
    let default_pane = [ViewerPane::new("", None)];
    let panes: &[ViewerPane] = if page.panes.is_empty() {
        &default_pane
    } else {
        &page.panes
    };
    let mut pane_data = Vec::new();
    for pane in panes {
        pane_data.push(pane_of(pane, mesh.num_faces())?);
    }
    let data = Data {
        title: &page.title,
        background: page.background,
        up: axes[1].to_array(),
        front: axes[2].to_array(),
        positions: Positions {
            min,
            max,
            data: B64.encode(q),
        },
        index: pack_index(mesh),
        panes: pane_data,
    };
    // `<` only occurs inside JSON strings, where `\u003c` means the same; no `</script>` then.
    let json = serde_json::to_string(&data)
        .expect("viewer data serialises")
        .replace('<', "\\u003c");

    let title = html_escape(&page.title);
    let bg = page.background;
    let mut layer_names: Vec<(&str, bool)> = Vec::new();
    for layer in panes.iter().flat_map(|p| &p.layers) {
        if !layer_names.iter().any(|(n, _)| *n == layer.name) {
            layer_names.push((&layer.name, layer.visible));
        }
    }
    let toggles: String = layer_names
        .iter()
        .map(|(n, on)| {
            format!(
                "<label><input type=\"checkbox\" data-layer=\"{}\"{}> {}</label>\n",
                html_escape(n),
                if *on { " checked" } else { "" },
                html_escape(n)
            )
        })
        .collect();
    let captions: String = panes
        .iter()
        .map(|p| {
            let mut legend = String::new();
            if let Some(labels) = p.labels {
                let n = labels.iter().max().map_or(0, |&m| m as usize + 1);
                let mut count = vec![0usize; n];
                for &l in labels {
                    count[l as usize] += 1;
                }
                for (l, c) in count.iter().enumerate().filter(|(_, c)| **c > 0) {
                    let [r, g, b] = label_color(l as u32);
                    legend.push_str(&format!(
                        "<span class=\"sw\" style=\"background:rgb({r},{g},{b})\" title=\"label {l}: {c} faces\"></span>"
                    ));
                }
                legend = format!(
                    " <small>{} segment(s)</small> {legend}",
                    count.iter().filter(|&&c| c > 0).count()
                );
            }
            format!(
                "<div class=\"pane\"><b>{}</b>{legend}</div>",
                html_escape(&p.name)
            )
        })
        .collect();
    let script = match &page.script {
        ViewerScript::Inline => format!("<script>\n{}\n</script>", VIEWER_SCRIPT),
        ViewerScript::Beside(src) => format!("<script src=\"{}\"></script>", html_escape(src)),
    };
    let missing = match &page.script {
        ViewerScript::Inline => "the viewer script".to_string(),
        ViewerScript::Beside(src) => html_escape(src).replace('\'', "\\'"),
    };
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; font: 14px sans-serif; background: rgb({r},{g},{b}); color: #222; }}
body {{ display: flex; flex-direction: column; }}
#bar {{ padding: 6px 10px; display: flex; gap: 14px; align-items: center; flex-wrap: wrap; border-bottom: 1px solid #ddd; }}
#names {{ display: flex; }}
.pane {{ flex: 1; padding: 4px 10px; }}
.sw {{ display: inline-block; width: 10px; height: 10px; margin-right: 2px; border: 1px solid #0003; }}
#meshseg-canvas {{ flex: 1; width: 100%; min-height: 0; display: block; touch-action: none; }}
#meshseg-status {{ color: #b00; }}
</style>
</head>
<body>
<div id="bar"><b>{title}</b>
{toggles}<button id="meshseg-reset" type="button">reset view</button>
<span>drag: orbit, wheel: zoom, right drag: pan</span>
<span id="meshseg-status">loading…</span></div>
<div id="names">{captions}</div>
<canvas id="meshseg-canvas"></canvas>
<script type="application/json" id="meshseg-data">{json}</script>
{script}
<script>
if (window.MeshsegViewer) {{ window.MeshsegViewer.start(); }} else {{
  document.body.setAttribute("data-viewer-status", "error: {missing} did not load");
  document.getElementById("meshseg-status").textContent = "error: {missing} did not load";
}}
</script>
</body>
</html>
"#,
        r = bg[0],
        g = bg[1],
        b = bg[2],
    ))
}

fn pane_of(pane: &ViewerPane, faces: usize) -> Result<PaneData, RenderError> {
    let (labels, colors) = match pane.labels {
        Some(l) => {
            if l.len() != faces {
                return Err(RenderError::LabelCount {
                    expected: faces,
                    found: l.len(),
                });
            }
            let max = l.iter().copied().max().unwrap_or(0);
            (
                Some(pack(l.iter().copied(), max)),
                (0..=max).map(label_color).collect(),
            )
        }
        None => (None, vec![label_color(0)]),
    };
    let mut layers = Vec::new();
    for layer in &pane.layers {
        let mut points = Vec::new();
        for (i, p) in layer.points.iter().enumerate() {
            if !p.position.is_finite() || !p.radius.is_finite() {
                return Err(RenderError::NonFiniteOverlay {
                    what: "point",
                    index: i,
                });
            }
            points.push(PointData {
                position: p.position.to_array(),
                color: p.color,
                radius: p.radius,
            });
        }
        let mut polylines = Vec::new();
        for (i, l) in layer.polylines.iter().enumerate() {
            if l.points.iter().any(|p| !p.is_finite()) {
                return Err(RenderError::NonFiniteOverlay {
                    what: "polyline",
                    index: i,
                });
            }
            polylines.push(LineData {
                points: l.points.iter().map(|p| p.to_array()).collect(),
                color: l.color,
                closed: l.closed,
            });
        }
        layers.push(LayerData {
            name: layer.name.clone(),
            visible: layer.visible,
            points,
            polylines,
        });
    }
    Ok(PaneData {
        name: pane.name.clone(),
        labels,
        colors,
        layers,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundle_is_a_classic_script_safe_to_inline() {
        assert!(VIEWER_SCRIPT.contains("MeshsegViewer"));
        assert!(!VIEWER_SCRIPT.to_ascii_lowercase().contains("</script"));
        assert!(!VIEWER_SCRIPT.contains("import.meta"));
    }

    #[test]
    fn packing_picks_the_smallest_type() {
        let p = pack([1u32, 255].into_iter(), 255);
        assert_eq!((p.kind, B64.decode(&p.data).unwrap()), ("u8", vec![1, 255]));
        let p = pack([1u32, 256].into_iter(), 256);
        assert_eq!(
            (p.kind, B64.decode(&p.data).unwrap()),
            ("u16", vec![1, 0, 0, 1])
        );
        let p = pack([70000u32].into_iter(), 70000);
        assert_eq!(
            (p.kind, B64.decode(&p.data).unwrap()),
            ("u32", 70000u32.to_le_bytes().to_vec())
        );
    }
}
