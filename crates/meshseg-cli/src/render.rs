//! `meshseg render`: a PNG preview of a mesh coloured by segment.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use meshseg::mesh::{DVec3, TriMesh, io::write_atomic, read_mesh, read_seg};
use meshseg::render::{
    Orientation, Overlay, OverlayDepth, OverlayPoint, OverlayPolyline, RenderOptions, View, render,
    tile_grid,
};

use meshseg::explain::Explain;

use crate::plot::read_explain;

/// Arguments of `meshseg render`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file.
    mesh: PathBuf,
    /// Segment labels (.seg: one label per face); without it the mesh is drawn in body grey.
    #[arg(long)]
    seg: Option<PathBuf>,
    /// Output PNG (default: the mesh's file name with extension .png, in the current folder).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Number of views (1: front; 2: +side; 3: +top; more: extra views from 30 degrees up).
    #[arg(long, default_value_t = 3)]
    views: usize,
    /// Image size in pixels, WIDTHxHEIGHT, for all views together.
    #[arg(long, default_value = "512x512", value_parser = parse_size)]
    size: (u32, u32),
    /// Draw the feature points, marching paths and cut contours of `meshseg segment --explain`.
    #[arg(long)]
    explain: Option<PathBuf>,
    /// Draw overlays over everything instead of hiding what is behind the surface.
    #[arg(long)]
    on_top: bool,
    /// Keep the model's axes (+y up, front from +z) instead of standing the bounding box's
    /// longest axis up with its shortest towards the front view.
    #[arg(long)]
    as_is: bool,
}

/// Parses `WIDTHxHEIGHT`.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WIDTHxHEIGHT, e.g. 512x512, found {s:?}"))?;
    let parse = |t: &str| {
        t.trim()
            .parse::<u32>()
            .ok()
            .filter(|&v| (1..=meshseg::render::MAX_SIDE).contains(&v))
            .ok_or_else(|| {
                format!(
                    "bad size {s:?}: each side must be an integer in 1..={}",
                    meshseg::render::MAX_SIDE
                )
            })
    };
    Ok((parse(w)?, parse(h)?))
}

pub fn run(args: Args) -> Result<()> {
    let mesh = read_mesh(&args.mesh)?;
    let labels = match &args.seg {
        Some(p) => Some(read_seg(p, Some(mesh.num_faces()))?),
        None => None,
    };
    let explain = match &args.explain {
        Some(p) => Some(read_explain(p)?),
        None => None,
    };
    let output = args.output.clone().unwrap_or_else(|| {
        let stem = args.mesh.file_stem().unwrap_or_default();
        PathBuf::from(stem).with_extension("png")
    });
    write_png(
        &mesh,
        labels.as_deref(),
        explain.as_ref(),
        args.views,
        args.size,
        args.on_top,
        args.as_is,
        &output,
    )
    .with_context(|| format!("rendering {}", args.mesh.display()))?;
    eprintln!("wrote {}", output.display());
    Ok(())
}

/// Renders and writes `output` atomically (shared with `meshseg segment --png`).
#[allow(clippy::too_many_arguments)]
pub fn write_png(
    mesh: &TriMesh,
    labels: Option<&[u32]>,
    explain: Option<&Explain>,
    views: usize,
    (width, height): (u32, u32),
    on_top: bool,
    as_is: bool,
    output: &Path,
) -> Result<()> {
    if views == 0 {
        bail!("--views must be at least 1");
    }
    let (cols, rows) = tile_grid(views, width, height);
    let tile = (width / cols).min(height / rows) as f64;
    let mut overlay = explain
        .map(|e| overlay_of(mesh, e, tile))
        .unwrap_or_default();
    if on_top {
        overlay.depth = OverlayDepth::OnTop;
    }
    let orientation = if as_is {
        Orientation::AsIs
    } else {
        Orientation::Auto
    };
    let opts = RenderOptions::DEFAULT
        .with_size(width, height)
        .with_orientation(orientation);
    let img = render(mesh, labels, &overlay, &View::standard(views), &opts)?;
    write_atomic(output, |w| img.write_png(w).map_err(std::io::Error::other))?;
    Ok(())
}

/// The cuts made without a feature point: each handle's cut contours (closed) and each
/// crease-loop part's crease edges (as two-point lines).
fn other_cuts(mesh: &TriMesh, e: &Explain) -> Vec<(Vec<DVec3>, bool)> {
    let v = |p: &[f64; 3]| DVec3::from_array(*p);
    let n = mesh.num_vertices();
    let mut out: Vec<(Vec<DVec3>, bool)> = e
        .handles
        .iter()
        .flat_map(|h| h.contours.iter())
        .filter(|c| !c.is_empty())
        .map(|c| (c.iter().map(v).collect(), true))
        .collect();
    for c in &e.creases {
        for &[a, b] in &c.edges {
            // An explain file of another mesh may name vertices this one lacks.
            if (a as usize) < n && (b as usize) < n {
                let p = |i: u32| mesh.position(meshseg::mesh::VertexId(i));
                out.push((vec![p(a), p(b)], false));
            }
        }
    }
    out
}

/// Feature points as red dots, marching paths as thin dark lines, cut contours (those of the
/// feature points' marches, the handles' and the crease loops) as black lines; sizes scale
/// with the tile.
fn overlay_of(mesh: &TriMesh, e: &Explain, tile: f64) -> Overlay {
    let v = |p: &[f64; 3]| DVec3::from_array(*p);
    let mut o = Overlay::default();
    for (points, closed) in other_cuts(mesh, e) {
        o.polylines.push(
            OverlayPolyline::new(points, [20, 20, 20])
                .with_width((tile / 128.0).max(1.5))
                .with_closed(closed),
        );
    }
    for path in &e.paths {
        if path.points.len() > 1 {
            o.polylines.push(
                OverlayPolyline::new(path.points.iter().map(v).collect(), [90, 90, 90])
                    .with_width((tile / 256.0).max(1.0)),
            );
        }
        if !path.contour.is_empty() {
            o.polylines.push(
                OverlayPolyline::new(path.contour.iter().map(v).collect(), [20, 20, 20])
                    .with_width((tile / 128.0).max(1.5))
                    .with_closed(path.contour_closed.unwrap_or(true)),
            );
        }
    }
    for f in &e.features {
        o.points.push(
            OverlayPoint::new(v(&f.position), [220, 30, 30]).with_radius((tile / 48.0).max(3.0)),
        );
    }
    o
}

/// The part tree as the viewer's slider takes it, opening at `start` segments.
pub fn viewer_tree(tree: &meshseg::PartTree, start: usize) -> meshseg::render::ViewerTree {
    use meshseg::render::{ViewerTree, ViewerTreeNode};
    ViewerTree {
        nodes: tree
            .nodes()
            .iter()
            .enumerate()
            .map(|(id, n)| ViewerTreeNode {
                parent: n.parent,
                kind: n.kind.name().to_string(),
                score: n.score,
                faces: n.faces,
                area: n.area,
                level: n.level,
                reason: n.reason.map(|r| r.name().to_string()),
                auto_label: n.auto_label,
                taken: tree.taken_faces(id).iter().map(|f| f.0).collect(),
            })
            .collect(),
        order: tree.level_order().to_vec(),
        min_parts: tree.min_parts(),
        auto_parts: tree.auto_parts(),
        start,
    }
}

/// Writes the interactive 3D page of `meshseg segment --html` atomically: ours (with the
/// explain file's feature points, cut contours and, hidden at first, marching paths) and, if
/// given, a reference segmentation beside it; the viewer script inline, so the page is one
/// file that works offline. With `tree` (the part tree and the count to open at), ours shows
/// the tree's automatic labelling with a part-count slider and the list of the nodes, and
/// `labels` is not used.
pub fn write_html(
    mesh: &TriMesh,
    labels: &[u32],
    tree: Option<(&meshseg::PartTree, usize)>,
    reference: Option<(&str, &[u32])>,
    explain: Option<&Explain>,
    title: &str,
    output: &Path,
) -> Result<()> {
    use meshseg::render::{ViewerLayer, ViewerPage, ViewerPane, viewer_html};
    let tree = tree.filter(|(t, _)| t.auto_labels().len() == mesh.num_faces() && t.max_parts() > 0);
    let mut ours = match tree {
        Some((t, start)) => {
            ViewerPane::new("ours", Some(t.auto_labels())).with_tree(viewer_tree(t, start))
        }
        None => ViewerPane::new("ours", Some(labels)),
    };
    if let Some(e) = explain {
        let v = |p: &[f64; 3]| DVec3::from_array(*p);
        let mut features = ViewerLayer::new("feature points");
        features.points = e
            .features
            .iter()
            .map(|f| OverlayPoint::new(v(&f.position), [220, 30, 30]).with_radius(5.0))
            .collect();
        let mut contours = ViewerLayer::new("cut contours");
        let mut paths = ViewerLayer::new("marching paths").with_visible(false);
        for (points, closed) in other_cuts(mesh, e) {
            contours
                .polylines
                .push(OverlayPolyline::new(points, [20, 20, 20]).with_closed(closed));
        }
        for path in &e.paths {
            if !path.contour.is_empty() {
                contours.polylines.push(
                    OverlayPolyline::new(path.contour.iter().map(v).collect(), [20, 20, 20])
                        .with_closed(path.contour_closed.unwrap_or(true)),
                );
            }
            if path.points.len() > 1 {
                paths.polylines.push(OverlayPolyline::new(
                    path.points.iter().map(v).collect(),
                    [90, 90, 90],
                ));
            }
        }
        ours = ours
            .with_layer(features)
            .with_layer(contours)
            .with_layer(paths);
    }
    let mut page = ViewerPage::new(title, mesh).with_pane(ours);
    if let Some((name, r)) = reference {
        page = page.with_pane(ViewerPane::new(name, Some(r)));
    }
    let html = viewer_html(&page)?;
    write_atomic(output, |w| w.write_all(html.as_bytes()))?;
    Ok(())
}
