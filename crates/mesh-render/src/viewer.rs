//! Interactive 3D views of segmented meshes: one self-contained HTML page per mesh.
//!
//! [`viewer_html`] writes a page that shows the mesh with one colour per segment (the palette
//! of the PNG previews, [`meshseg_mesh_core::palette::label_color`]), orbit (left drag), zoom (wheel),
//! pan (right drag), one or more segmentations side by side that turn together (ours and the
//! human one), and overlay layers (feature points, cut contours) that checkboxes switch on
//! and off.
//!
//! ```
//! use meshseg_mesh_core::{DVec3, TriMesh};
//! use meshseg_mesh_render::{OverlayPoint, ViewerLayer, ViewerPage, ViewerPane, ViewerScript, viewer_html};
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
//! std::fs::write(dir.join("meshseg-viewer.js"), meshseg_mesh_render::VIEWER_SCRIPT)?;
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
//! ([`crate::Orientation::Auto`]: the longest bounding-box axis up, as in the PNG previews),
//! and, for a pane with a part tree ([`ViewerPane::with_tree`]), its `tree` (below).
//! Measured: benchmark model 1 (4,706 vertices, 9,408 faces, ours and one human
//! segmentation, via `meshseg segment --html`) makes a page of 826 kB with the viewer
//! inline, so about 256 kB with [`ViewerScript::Beside`]; with its part tree (63 nodes, 1 to
//! 27 parts, the taken faces and the node list) 881 kB (2026-12-22, `meshseg segment
//! ../shared/psb/off/1.off --html 1.html --reference ../shared/psb/seg/1/1_0.seg`).
//!
//! ## The part-count slider
//! A pane may carry a part tree ([`ViewerTree`], from `meshseg_part_labels::PartTree`) whose automatic
//! labelling is the pane's `labels` (node `l` is label `l`). The page then has a slider from
//! the tree's fewest to most parts, opening at [`ViewerTree::start`] (or at the `N` of a
//! `#parts=N` in its URL; moving the slider writes it there), with the automatic count marked,
//! and a list of the nodes (id, parent, kind, score, faces, area, level, reason; the
//! automatic level's nodes first, then the others in level order), the nodes in at the
//! slider's count highlighted. The slider recolours the pane.
//!
//! The tree is shipped compactly, not as one labelling per count: `tree` holds `min_parts`,
//! `max_parts`, `auto_parts`, `start`, `order` (node ids in level order) and per node its
//! `parent`, `level`, `auto` (a segment of the automatic labelling), the list's fields, and
//! for a dropped candidate `taken`, the faces it takes at its level (packed as the labels).
//! The page cuts the labelling with `n` segments by the rule of `PartTree::labels`: `n` is
//! clamped to `min_parts..=max_parts`; the first `n` nodes of `order` are in; each face is
//! held by its automatic segment, or by the last dropped candidate in (in level order) that
//! takes it; it gets the label of the nearest ancestor-or-self of its holder that is in;
//! labels number the automatic segments that are in by id, then the dropped candidates that
//! are in by level order. A tree that does not fit the labels or the mesh is refused
//! ([`RenderError::BadTree`]).
//!
//! ## Checking that it drew
//! After the first frame the page reads its pixels back (`preserveDrawingBuffer`) and writes
//! `data-viewer-status="ok"` (or `"error: …"`, also for script errors and a missing viewer
//! script), `data-drawn-pixels` (pixels that differ from the background) and
//! `data-canvas-size` (CSS and drawing-buffer sizes) on `<body>`; with a part tree also
//! `data-parts` (the count shown), `data-segments` (the distinct labels coloured) and
//! `data-labels-hash` (FNV-1a, 32 bits, over the labels as `u32` little-endian, 8 lowercase
//! hex digits). A headless browser's `--dump-dom` shows them.

use base64::Engine as _;
use base64::engine::general_purpose::STANDARD as B64;
use meshseg_mesh_core::TriMesh;
use meshseg_mesh_core::palette::label_color;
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

/// One node of a [`ViewerTree`] (a part tree's node, as `meshseg_part_labels::PartTree` has it).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerTreeNode {
    /// Its parent's id (`None` for a root).
    pub parent: Option<usize>,
    /// The kind of rule that found it (`"body"`, `"feature"`, …), for the list.
    pub kind: String,
    /// Its score (higher is stronger), for the list.
    pub score: f64,
    /// Its region's face count at its level, for the list.
    pub faces: usize,
    /// Its region's share of the mesh's area at its level, for the list.
    pub area: f64,
    /// The segment count at which it first appears (`None`: it adds no segment).
    pub level: Option<usize>,
    /// Why the automatic labelling leaves it out (`None` for its segments).
    pub reason: Option<String>,
    /// Its label in the automatic labelling, which must equal its id (`None` for a dropped
    /// candidate).
    pub auto_label: Option<u32>,
    /// For a dropped candidate with a level: the faces it takes from its holder at its level.
    pub taken: Vec<u32>,
}

/// A part tree for a pane's slider: the pane's labels are its automatic labelling (node `l`
/// is label `l`), and the page cuts the labelling with `n` segments from it by the rule of
/// `meshseg_part_labels::PartTree::labels` (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerTree {
    /// The nodes, by id: the automatic labelling's segments first, then the dropped candidates.
    pub nodes: Vec<ViewerTreeNode>,
    /// Node ids in the order they are added (the first `n` are in at `n` segments).
    pub order: Vec<usize>,
    /// The fewest segments (the roots).
    pub min_parts: usize,
    /// The automatic labelling's segment count (marked on the slider).
    pub auto_parts: usize,
    /// The count the page opens at (unless its URL says `#parts=N`).
    pub start: usize,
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
    /// A part tree whose automatic labelling is `labels`: the page gets a part-count slider
    /// and a list of the nodes (at most one pane per page has one; the first is used).
    pub tree: Option<ViewerTree>,
}

impl<'a> ViewerPane<'a> {
    /// A pane without layers.
    pub fn new(name: impl Into<String>, labels: Option<&'a [u32]>) -> Self {
        Self {
            name: name.into(),
            labels,
            layers: Vec::new(),
            tree: None,
        }
    }

    /// Gives the pane a part tree (its labels must be the tree's automatic labelling).
    pub fn with_tree(mut self, tree: ViewerTree) -> Self {
        self.tree = Some(tree);
        self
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
    #[serde(skip_serializing_if = "Option::is_none")]
    tree: Option<TreeData>,
}

#[derive(Serialize)]
struct TreeData {
    min_parts: usize,
    max_parts: usize,
    auto_parts: usize,
    start: usize,
    order: Vec<usize>,
    nodes: Vec<TreeNodeData>,
}

#[derive(Serialize)]
struct TreeNodeData {
    parent: Option<usize>,
    kind: String,
    score: f64,
    faces: usize,
    area: f64,
    level: Option<usize>,
    reason: Option<String>,
    auto: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    taken: Option<Packed>,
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
/// [`RenderError::NonFiniteOverlay`] when a layer's point or polyline is not finite,
/// [`RenderError::BadTree`] when a pane's part tree does not fit its labels or the mesh.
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
    let (slider, tree_list) = panes
        .iter()
        .enumerate()
        .find_map(|(i, p)| p.tree.as_ref().map(|t| tree_html(t, i)))
        .unwrap_or_default();
    let captions: String = panes
        .iter()
        .enumerate()
        .map(|(i, p)| {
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
                "<div class=\"pane\"><b>{}</b><span class=\"legend\" id=\"meshseg-legend-{i}\">{legend}</span></div>",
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
    let (r, g, b) = (bg[0].to_string(), bg[1].to_string(), bg[2].to_string());
    Ok(fill_template(
        PAGE_TEMPLATE,
        &[
            ("title", &title),
            ("r", &r),
            ("g", &g),
            ("b", &b),
            ("slider", &slider),
            ("toggles", &toggles),
            ("captions", &captions),
            ("tree_list", &tree_list),
            ("json", &json),
            ("script", &script),
            ("missing", &missing),
        ],
    ))
}

/// The page around the viewer (`viewer/page.html`): its `@name@` markers are filled by
/// [`fill_template`].
const PAGE_TEMPLATE: &str = include_str!("../viewer/page.html");

/// `template` with every `@name@` marker replaced by its value from `values`, in one pass (a
/// value is never searched for markers). An unknown marker is left as it is.
fn fill_template(template: &str, values: &[(&str, &str)]) -> String {
    let mut out =
        String::with_capacity(template.len() + values.iter().map(|v| v.1.len()).sum::<usize>());
    let mut rest = template;
    while let Some(i) = rest.find('@') {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        let value = after.find('@').and_then(|j| {
            let name = &after[..j];
            values.iter().find(|v| v.0 == name).map(|v| (v.1, j))
        });
        match value {
            Some((v, j)) => {
                out.push_str(v);
                rest = &after[j + 1..];
            }
            None => {
                out.push('@');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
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
            // A tree's labellings number up to its most segments.
            let top = pane
                .tree
                .as_ref()
                .map_or(0, |t| t.max_parts().saturating_sub(1) as u32)
                .max(max);
            (
                Some(pack(l.iter().copied(), max)),
                (0..=top).map(label_color).collect(),
            )
        }
        None => (None, vec![label_color(0)]),
    };
    let tree = match &pane.tree {
        Some(t) => Some(tree_of(t, pane.labels, faces)?),
        None => None,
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
        tree,
    })
}

impl ViewerTree {
    /// The most segments a labelling of the tree has (every node in [`Self::order`]).
    pub fn max_parts(&self) -> usize {
        self.order.len()
    }

    /// `n` clamped to the counts the tree holds, as `meshseg_part_labels::PartTree::labels` does.
    pub fn clamp(&self, n: usize) -> usize {
        n.clamp(self.min_parts, self.max_parts().max(self.min_parts))
    }
}

/// Checks a pane's tree against its labels and the mesh, and packs it.
fn tree_of(t: &ViewerTree, labels: Option<&[u32]>, faces: usize) -> Result<TreeData, RenderError> {
    let bad = |s: String| Err(RenderError::BadTree(s));
    let Some(labels) = labels else {
        return bad("a pane with a tree needs labels".into());
    };
    let n = t.nodes.len();
    for (id, node) in t.nodes.iter().enumerate() {
        if let Some(l) = node.auto_label
            && l as usize != id
        {
            return bad(format!(
                "node {id} has automatic label {l}: it must be its id"
            ));
        }
        if let Some(p) = node.parent.filter(|&p| p >= n) {
            return bad(format!("node {id}'s parent {p} is not a node"));
        }
        if let Some(&f) = node.taken.iter().find(|&&f| f as usize >= faces) {
            return bad(format!(
                "node {id} takes face {f} of a mesh of {faces} faces"
            ));
        }
        // A parent chain longer than the tree is a cycle.
        let mut a = node.parent;
        let mut steps = 0;
        while let Some(p) = a {
            steps += 1;
            if steps > n {
                return bad(format!("node {id}'s parents form a cycle"));
            }
            a = t.nodes[p].parent;
        }
    }
    if let Some(&l) = labels
        .iter()
        .find(|&&l| t.nodes.get(l as usize).and_then(|x| x.auto_label) != Some(l))
    {
        return bad(format!("label {l} is not an automatic segment of the tree"));
    }
    let mut seen = vec![false; n];
    for &id in &t.order {
        if id >= n || std::mem::replace(&mut seen[id], true) {
            return bad(format!("level order holds node {id} twice or out of range"));
        }
    }
    if t.min_parts > t.order.len() {
        return bad(format!(
            "{} roots but {} nodes in level order",
            t.min_parts,
            t.order.len()
        ));
    }
    let nodes = t
        .nodes
        .iter()
        .map(|node| TreeNodeData {
            parent: node.parent,
            kind: node.kind.clone(),
            score: node.score,
            faces: node.faces,
            area: node.area,
            level: node.level,
            reason: node.reason.clone(),
            auto: node.auto_label.is_some(),
            taken: (!node.taken.is_empty()).then(|| {
                let max = node.taken.iter().copied().max().unwrap_or(0);
                pack(node.taken.iter().copied(), max)
            }),
        })
        .collect();
    Ok(TreeData {
        min_parts: t.min_parts,
        max_parts: t.max_parts(),
        auto_parts: t.clamp(t.auto_parts),
        start: t.clamp(t.start),
        order: t.order.clone(),
        nodes,
    })
}

/// The slider and the node list of a pane's tree (`pane` is its index).
fn tree_html(t: &ViewerTree, pane: usize) -> (String, String) {
    let (lo, hi) = (t.min_parts, t.max_parts().max(t.min_parts));
    let auto = t.clamp(t.auto_parts);
    let start = t.clamp(t.start);
    let slider = format!(
        r#"<label title="the labelling with this many segments, cut from the part tree">parts <input type="range" id="meshseg-parts" data-pane="{pane}" min="{lo}" max="{hi}" value="{start}" step="1" list="meshseg-parts-marks"> <output id="meshseg-parts-value">{start}</output> <small>({lo}–{hi}, automatic {auto})</small></label>
<datalist id="meshseg-parts-marks"><option value="{auto}" label="automatic"></option></datalist>
"#
    );
    // Rank in level order; the automatic level's nodes first, then the other nodes that add a
    // segment, then those that add none.
    let mut rank: Vec<Option<usize>> = vec![None; t.nodes.len()];
    for (i, &id) in t.order.iter().enumerate() {
        rank[id] = Some(i);
    }
    let mut ids: Vec<usize> = (0..t.nodes.len()).collect();
    ids.sort_by_key(|&id| {
        (
            t.nodes[id].auto_label.is_none(),
            rank[id].is_none(),
            rank[id],
            id,
        )
    });
    let mut rows = String::new();
    for id in ids {
        let n = &t.nodes[id];
        let level = n.level.map_or(String::new(), |l| l.to_string());
        rows.push_str(&format!(
            r#"<tr data-node="{id}" data-level="{lv}"{cls}><td>{id}</td><td>{parent}</td><td>{kind}</td><td>{score:.3}</td><td>{faces}</td><td>{area:.1}%</td><td>{level}</td><td>{reason}</td></tr>
"#,
            lv = n.level.unwrap_or(0),
            cls = if n.level.is_some_and(|l| l <= start) {
                " class=\"in\""
            } else {
                ""
            },
            parent = n.parent.map_or("–".into(), |p| p.to_string()),
            kind = html_escape(&n.kind),
            score = n.score,
            faces = n.faces,
            area = 100.0 * n.area,
            reason = n.reason.as_deref().map(html_escape).unwrap_or_default(),
        ));
    }
    let list = format!(
        "<aside id=\"meshseg-tree\"><b>part tree</b> <small>({nodes} nodes; highlighted: in at <span id=\"meshseg-tree-count\">{start}</span> parts)</small>\n<table>\n<thead><tr><th>id</th><th>parent</th><th>kind</th><th>score</th><th>faces</th><th>area</th><th>level</th><th>reason</th></tr></thead>\n<tbody>\n{rows}</tbody></table></aside>\n",
        nodes = t.nodes.len()
    );
    (slider, list)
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

    fn tetrahedron() -> TriMesh {
        TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
        .unwrap()
    }

    /// Body 0 (faces 0, 1) holding part 1 (face 2) holding part 2 (face 3), and a dropped
    /// candidate 3 that takes face 1 from the body at level 4.
    fn small_tree(start: usize) -> ViewerTree {
        let node = |parent, level, auto_label: Option<u32>, taken: Vec<u32>| ViewerTreeNode {
            parent,
            kind: if parent.is_none() { "body" } else { "feature" }.into(),
            score: if auto_label.is_some() { 1.5 } else { 0.25 },
            faces: 1,
            area: 0.25,
            level,
            reason: auto_label.is_none().then(|| "merged".to_string()),
            auto_label,
            taken,
        };
        ViewerTree {
            nodes: vec![
                node(None, Some(1), Some(0), vec![]),
                node(Some(0), Some(2), Some(1), vec![]),
                node(Some(1), Some(3), Some(2), vec![]),
                node(Some(0), Some(4), None, vec![1]),
            ],
            order: vec![0, 1, 2, 3],
            min_parts: 1,
            auto_parts: 3,
            start,
        }
    }

    fn page_data(html: &str) -> serde_json::Value {
        let open = "<script type=\"application/json\" id=\"meshseg-data\">";
        let at = html.find(open).unwrap() + open.len();
        let end = at + html[at..].find("</script>").unwrap();
        serde_json::from_str(&html[at..end]).unwrap()
    }

    #[test]
    fn a_tree_writes_its_nodes_the_slider_and_the_list() {
        let mesh = tetrahedron();
        let labels = [0, 0, 1, 2];
        let page = ViewerPage::new("t", &mesh)
            .with_pane(ViewerPane::new("ours", Some(&labels)).with_tree(small_tree(2)));
        let html = viewer_html(&page).unwrap();
        let data = page_data(&html);
        let tree = &data["panes"][0]["tree"];
        assert_eq!(
            [
                &tree["min_parts"],
                &tree["max_parts"],
                &tree["auto_parts"],
                &tree["start"]
            ],
            [1, 4, 3, 2]
        );
        assert_eq!(tree["order"], serde_json::json!([0, 1, 2, 3]));
        let nodes = tree["nodes"].as_array().unwrap();
        assert_eq!(nodes.len(), 4);
        assert!(nodes[0]["parent"].is_null() && nodes[2]["parent"] == 1);
        let autos: Vec<bool> = nodes.iter().map(|n| n["auto"].as_bool().unwrap()).collect();
        assert_eq!(autos, [true, true, true, false]);
        assert!(nodes[..3].iter().all(|n| n.get("taken").is_none()));
        assert_eq!(nodes[3]["taken"]["type"], "u8");
        assert_eq!(
            B64.decode(nodes[3]["taken"]["data"].as_str().unwrap())
                .unwrap(),
            [1]
        );
        assert_eq!(nodes[3]["reason"], "merged");
        // Colours for every label of the finest labelling (4 segments), not only the pane's 3.
        assert_eq!(data["panes"][0]["colors"].as_array().unwrap().len(), 4);
        assert!(
            html.contains("id=\"meshseg-parts\" data-pane=\"0\" min=\"1\" max=\"4\" value=\"2\"")
        );
        assert!(html.contains("<option value=\"3\" label=\"automatic\"></option>"));
        // The rows: the automatic level's nodes first; those in at 2 parts highlighted.
        let rows: Vec<&str> = html
            .match_indices("<tr data-node=\"")
            .map(|(i, m)| &html[i + m.len()..i + m.len() + 1])
            .collect();
        assert_eq!(rows, ["0", "1", "2", "3"]);
        assert_eq!(html.matches(" class=\"in\"").count(), 2);
        // A start outside the tree is held at its ends; a page without a tree has no slider.
        let page = ViewerPage::new("t", &mesh)
            .with_pane(ViewerPane::new("ours", Some(&labels)).with_tree(small_tree(9)));
        assert_eq!(
            page_data(&viewer_html(&page).unwrap())["panes"][0]["tree"]["start"],
            4
        );
        let page = ViewerPage::new("t", &mesh)
            .with_pane(ViewerPane::new("ours", Some(&labels)))
            .with_script(ViewerScript::Beside("v.js".into()));
        let html = viewer_html(&page).unwrap();
        assert!(!html.contains("id=\"meshseg-parts\"") && !html.contains("<aside"));
        assert!(page_data(&html)["panes"][0].get("tree").is_none());
    }

    #[test]
    fn a_tree_that_does_not_fit_its_labels_or_mesh_is_refused() {
        let mesh = tetrahedron();
        let labels = [0, 0, 1, 2];
        let refused = |tree: ViewerTree, labels: Option<&[u32]>| {
            let page = ViewerPage::new("t", &mesh)
                .with_pane(ViewerPane::new("ours", labels).with_tree(tree));
            matches!(viewer_html(&page), Err(RenderError::BadTree(_)))
        };
        assert!(!refused(small_tree(2), Some(&labels)));
        assert!(refused(small_tree(2), None));
        assert!(
            refused(small_tree(2), Some(&[0, 0, 1, 3])),
            "label 3 is a dropped node"
        );
        let mut t = small_tree(2);
        t.nodes[3].taken = vec![4];
        assert!(refused(t, Some(&labels)), "face 4 of 4");
        let mut t = small_tree(2);
        t.nodes[0].parent = Some(2);
        assert!(refused(t, Some(&labels)), "a cycle");
        let mut t = small_tree(2);
        t.nodes[1].auto_label = Some(2);
        assert!(refused(t, Some(&labels)), "node 1 as label 2");
        let mut t = small_tree(2);
        t.order = vec![0, 1, 1];
        assert!(refused(t, Some(&labels)), "a node twice");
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
