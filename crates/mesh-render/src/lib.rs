//! # mesh-render
//!
//! Pictures of segmented meshes: a small deterministic software z-buffer rasterizer that draws
//! a [`TriMesh`] coloured by segment label from a few fixed views, tiled into one 8-bit RGB
//! image, optionally with feature points and cut contours drawn on top, and writes PNG.
//!
//! ```
//! use meshseg_mesh_core::{TriMesh, DVec3};
//! use meshseg_mesh_render::{render, Overlay, OverlayPoint, RenderOptions, View};
//!
//! // A tetrahedron with two segments.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
//!     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
//! )?;
//! let labels = [0, 0, 1, 1];
//! let mut overlay = Overlay::default();
//! overlay.points.push(OverlayPoint::new(DVec3::new(0.0, 0.0, 1.0), [220, 20, 20]));
//! let options = RenderOptions::DEFAULT.with_size(96, 64);
//! let image = render(&mesh, Some(&labels), &overlay, &View::standard(3), &options)?;
//! assert_eq!((image.width(), image.height()), (96, 64));
//! let png = image.to_png()?;
//! assert_eq!(&png[1..4], b"PNG");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## What is drawn
//! - **Projection:** orthographic, one camera per [`View`] (azimuth and elevation around the
//!   bounding-box centre, in a frame chosen by [`Orientation`]: by default the bounding box's
//!   longest axis is up and its shortest points at the front camera). All views share one scale, the largest at which every
//!   view's projected vertices fit its tile with [`RenderOptions::margin`] to spare, so sizes
//!   compare across views.
//! - **Tiles:** the views are laid out row-major in the grid of `cols x rows` cells that
//!   gives the largest square-ish tile for the requested image size (3 views in 512x512: a
//!   2x2 grid with the last cell empty; in 384x128: a 3x1 row).
//! - **Shading:** flat per face, `ambient + (1 - ambient) * |n . l|` with `l` a directional
//!   light in camera space ([`RenderOptions::light`]); two-sided, so inconsistently oriented
//!   meshes still read. The base colour is [`meshseg_mesh_core::palette::label_color`] of the face's
//!   label (label 0, the body, is a neutral grey), or the body grey without labels.
//! - **Outlines** (optional, on by default): a pixel is darkened where its right or lower
//!   neighbour shows another label, the background, or a surface more than
//!   [`RenderOptions::depth_jump`] (fraction of the bounding-box diagonal) farther away, so
//!   segment boundaries and silhouettes read at thumbnail size.
//! - **Overlays** ([`Overlay`]): discs at points and polylines of a given pixel width, either
//!   depth-tested against the surface with a tolerance or always on top ([`OverlayDepth`]).
//!
//! ## Determinism
//! One thread, faces in id order, a strict depth test (the lower face id wins a tie),
//! triangle coverage from integer edge functions on a 1/256-pixel grid: the same input gives
//! the same pixels, and [`RgbImage::write_png`] the same bytes for a given `png` version.
//!
//! ## Also here
//! - [`svg_to_image`]: an SVG document (charts with titles, ticks and legends) drawn to an
//!   [`RgbImage`] with `resvg` and the bundled DejaVu Sans, so a PNG says what the SVG says.
//! - [`viewer_html`]: an interactive 3D page of a segmented mesh (three.js, bundled; orbit,
//!   zoom, segmentations side by side, overlay layers switched on and off), see [`ViewerPage`].
//!
//! ## Dependencies
//! - `png`: the reference pure-Rust PNG codec (used by the `image` crate), small and without
//!   system libraries; only encoding and decoding are needed here.
//! - `resvg` (with `usvg`, `tiny-skia`, `fontdb`; only its `text` feature): the maintained
//!   pure-Rust SVG renderer with the widest static-SVG support; drawing text ourselves would
//!   mean a font rasteriser and shaping.
//! - `serde`, `serde_json`, `base64`: the viewer page's inline data.
//! - `mesh-core`: the mesh type and the shared segment palette.
//!
//! Speed: a median benchmark mesh (18k faces) at 512x512 renders in a few milliseconds (see
//! `benches/render.rs`).

mod error;
mod image;
mod raster;
mod svg;
mod viewer;

use meshseg_mesh_core::palette::label_color;
use meshseg_mesh_core::{DVec3, TriMesh};

pub use error::RenderError;
pub use image::RgbImage;
use raster::Rect;
pub use svg::{FONT_FAMILY, svg_to_image};
pub use viewer::{
    VIEWER_SCRIPT, VIEWER_SCRIPT_NAME, ViewerLayer, ViewerPage, ViewerPane, ViewerScript,
    ViewerTree, ViewerTreeNode, viewer_html,
};

/// The body colour used when no labels are given (the palette's label 0).
pub fn body_color() -> [u8; 3] {
    label_color(0)
}

/// A camera direction: the camera looks at the bounding-box centre from `azimuth` degrees
/// around the vertical (`+y`) axis (0 = from `+z`, 90 = from `+x`) and `elevation` degrees
/// above the horizontal plane (90 = from above, with `-z` pointing up in the picture).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct View {
    /// Degrees around `+y`, from `+z` towards `+x`.
    pub azimuth: f64,
    /// Degrees above the `xz` plane.
    pub elevation: f64,
}

impl View {
    /// From the front (`+z`).
    pub const FRONT: Self = Self::new(0.0, 0.0);
    /// From the side (`+x`).
    pub const SIDE: Self = Self::new(90.0, 0.0);
    /// From above (`+y`).
    pub const TOP: Self = Self::new(0.0, 90.0);

    /// A view from `azimuth` and `elevation` degrees.
    pub const fn new(azimuth: f64, elevation: f64) -> Self {
        Self { azimuth, elevation }
    }

    /// The standard set of `n` views: front, side, top for `n <= 3` (a prefix of them), then
    /// `n - 3` more from 30 degrees above, evenly spaced in azimuth starting at 45 degrees.
    pub fn standard(n: usize) -> Vec<View> {
        let mut v: Vec<View> = [Self::FRONT, Self::SIDE, Self::TOP]
            .into_iter()
            .take(n)
            .collect();
        let extra = n.saturating_sub(3);
        for i in 0..extra {
            v.push(View::new(45.0 + 360.0 * i as f64 / extra as f64, 30.0));
        }
        v
    }

    /// Camera basis in the frame `axes` (right, up, towards the camera), orthonormal, in
    /// model coordinates.
    fn basis(&self, axes: [DVec3; 3]) -> (DVec3, DVec3, DVec3) {
        let (sa, ca) = sin_cos_deg(self.azimuth);
        let (se, ce) = sin_cos_deg(self.elevation);
        let toward = DVec3::new(sa * ce, se, ca * ce);
        let right = DVec3::new(ca, 0.0, -sa);
        let up = right.cross(-toward);
        let to_model = |v: DVec3| axes[0] * v.x + axes[1] * v.y + axes[2] * v.z;
        (to_model(right), to_model(up), to_model(toward))
    }
}

/// `(sin, cos)` of an angle in degrees, exact for multiples of 90 degrees (so the standard
/// views do not depend on the platform's `sin` and `cos` rounding).
fn sin_cos_deg(deg: f64) -> (f64, f64) {
    let q = deg / 90.0;
    if q == q.round() && q.abs() < 1e9 {
        return match (q as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        };
    }
    deg.to_radians().sin_cos()
}

/// Which model axes the views' `x` (right), `y` (up) and `z` (front) are.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// The model's own axes: `+y` up, `+z` towards the front camera.
    AsIs,
    /// From the bounding box: up is the axis of largest extent, right the second largest,
    /// front the smallest (ties go to the lower axis, x before y before z; the frame is kept
    /// right-handed). The benchmark's meshes come in mixed orientations (the humans lie along
    /// `z`); this shows every one upright with its broad side to the front view.
    Auto,
}

impl Orientation {
    /// The frame's right, up and front axes in model coordinates.
    pub fn axes(self, mesh: &TriMesh) -> [DVec3; 3] {
        match self {
            Orientation::AsIs => [DVec3::X, DVec3::Y, DVec3::Z],
            Orientation::Auto => {
                let bb = mesh.bounding_box();
                let ext = (bb.max - bb.min).to_array();
                let mut order = [0usize, 1, 2];
                // Largest first; stable sort keeps x < y < z on ties.
                order.sort_by(|&a, &b| ext[b].total_cmp(&ext[a]));
                let unit = |i: usize| {
                    DVec3::from_array(std::array::from_fn(|k| f64::from(u8::from(k == i))))
                };
                let up = unit(order[0]);
                let right = unit(order[1]);
                [right, up, right.cross(up)]
            }
        }
    }
}

/// How overlays are drawn against the surface.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum OverlayDepth {
    /// Drawn where they are not behind the surface by more than `tolerance` (a fraction of
    /// the bounding-box diagonal), so contours on the far side stay hidden.
    Tested {
        /// Fraction of the bounding-box diagonal.
        tolerance: f64,
    },
    /// Drawn over everything.
    OnTop,
}

/// A dot drawn at a 3D point.
#[derive(Clone, Debug, PartialEq)]
pub struct OverlayPoint {
    /// Where (model coordinates).
    pub position: DVec3,
    /// Fill colour.
    pub color: [u8; 3],
    /// Radius in pixels. Default value: 3.
    pub radius: f64,
    /// Colour of a one-pixel ring around the dot, if any. Default value: white.
    pub outline: Option<[u8; 3]>,
}

impl OverlayPoint {
    /// A dot of radius 3 pixels with a white ring.
    pub fn new(position: DVec3, color: [u8; 3]) -> Self {
        Self {
            position,
            color,
            radius: 3.0,
            outline: Some([255, 255, 255]),
        }
    }

    /// Sets the radius in pixels.
    pub fn with_radius(mut self, radius: f64) -> Self {
        self.radius = radius;
        self
    }
}

/// A polyline through 3D points.
#[derive(Clone, Debug, PartialEq)]
pub struct OverlayPolyline {
    /// The points (model coordinates), in order.
    pub points: Vec<DVec3>,
    /// Line colour.
    pub color: [u8; 3],
    /// Width in pixels. Default value: 2.
    pub width: f64,
    /// Whether the last point joins the first (a closed contour). Default value: false.
    pub closed: bool,
}

impl OverlayPolyline {
    /// An open polyline of width 2 pixels.
    pub fn new(points: Vec<DVec3>, color: [u8; 3]) -> Self {
        Self {
            points,
            color,
            width: 2.0,
            closed: false,
        }
    }

    /// Sets the width in pixels.
    pub fn with_width(mut self, width: f64) -> Self {
        self.width = width;
        self
    }

    /// Closes (or opens) the polyline.
    pub fn with_closed(mut self, closed: bool) -> Self {
        self.closed = closed;
        self
    }
}

/// Things drawn over the shaded mesh: polylines first (in order), then points (in order).
#[derive(Clone, Debug, PartialEq)]
pub struct Overlay {
    /// Dots (e.g. feature points).
    pub points: Vec<OverlayPoint>,
    /// Polylines (e.g. cut contours, marching paths).
    pub polylines: Vec<OverlayPolyline>,
    /// Depth handling. Default value: `Tested { tolerance: 0.02 }`.
    pub depth: OverlayDepth,
}

impl Default for Overlay {
    fn default() -> Self {
        Self {
            points: Vec::new(),
            polylines: Vec::new(),
            depth: OverlayDepth::Tested { tolerance: 0.02 },
        }
    }
}

/// Rendering options.
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct RenderOptions {
    /// Width of the whole image (all views) in pixels. Default value: 512.
    pub width: u32,
    /// Height of the whole image in pixels. Default value: 512.
    pub height: u32,
    /// Background colour. Default value: white.
    pub background: [u8; 3],
    /// Ambient light fraction in `0..=1`; the rest is the directional light. Default value: 0.35.
    pub ambient: f64,
    /// Direction towards the light in camera space (x right, y up, z towards the viewer);
    /// need not be normalised. Default value: `[-0.4, 0.6, 1.0]` (upper left, in front).
    pub light: [f64; 3],
    /// Darken segment boundaries, silhouettes and depth jumps. Default value: true.
    pub outlines: bool,
    /// A depth difference between neighbouring pixels larger than this fraction of the
    /// bounding-box diagonal is outlined. Default value: 0.03.
    pub depth_jump: f64,
    /// Fraction of each tile's width and height left free on each side. Default value: 0.05.
    pub margin: f64,
    /// How the views are oriented on the model. Default value: [`Orientation::Auto`].
    pub orientation: Orientation,
}

impl RenderOptions {
    /// The defaults listed on each field.
    pub const DEFAULT: Self = Self {
        width: 512,
        height: 512,
        background: [255, 255, 255],
        ambient: 0.35,
        light: [-0.4, 0.6, 1.0],
        outlines: true,
        depth_jump: 0.03,
        margin: 0.05,
        orientation: Orientation::Auto,
    };

    /// Sets the image size in pixels.
    pub const fn with_size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }

    /// Turns outlines on or off.
    pub const fn with_outlines(mut self, outlines: bool) -> Self {
        self.outlines = outlines;
        self
    }

    /// Sets the orientation of the views on the model.
    pub const fn with_orientation(mut self, orientation: Orientation) -> Self {
        self.orientation = orientation;
        self
    }
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Largest side accepted by [`render`].
pub const MAX_SIDE: u32 = 16384;

/// The grid `(cols, rows)` used for `n` views in a `width x height` image: the one whose
/// smaller tile side is largest, ties going to fewer cells, then to more columns.
pub fn tile_grid(n: usize, width: u32, height: u32) -> (u32, u32) {
    let n = n.max(1) as u32;
    let mut best = (n, 1);
    let mut best_key = (0u32, u32::MAX);
    for cols in 1..=n {
        let rows = n.div_ceil(cols);
        let side = (width / cols).min(height / rows);
        let key = (side, cols * rows);
        if key.0 > best_key.0 || (key.0 == best_key.0 && key.1 < best_key.1) {
            best_key = key;
            best = (cols, rows);
        }
    }
    best
}

/// The pixel rectangles of the views' tiles, row-major (see [`tile_grid`]).
fn tiles(n: usize, width: u32, height: u32) -> Vec<Rect> {
    let (cols, rows) = tile_grid(n, width, height);
    let (w, h) = (i64::from(width), i64::from(height));
    (0..n as i64)
        .map(|i| {
            let (c, r) = (i % i64::from(cols), i / i64::from(cols));
            Rect {
                x0: c * w / i64::from(cols),
                x1: (c + 1) * w / i64::from(cols),
                y0: r * h / i64::from(rows),
                y1: (r + 1) * h / i64::from(rows),
            }
        })
        .collect()
}

/// One view's projection: camera basis, the centre of the projected extent and the tile.
struct Camera {
    right: DVec3,
    up: DVec3,
    toward: DVec3,
    mid: [f64; 2],
    scale: f64,
    tile: Rect,
}

impl Camera {
    /// Pixel position (x right, y down) and depth (larger is nearer the camera).
    fn project(&self, p: DVec3) -> ([f64; 2], f64) {
        let sx = p.dot(self.right);
        let sy = p.dot(self.up);
        let cx = (self.tile.x0 + self.tile.x1) as f64 * 0.5;
        let cy = (self.tile.y0 + self.tile.y1) as f64 * 0.5;
        (
            [
                cx + (sx - self.mid[0]) * self.scale,
                cy - (sy - self.mid[1]) * self.scale,
            ],
            p.dot(self.toward),
        )
    }
}

/// Renders `mesh` from `views` into one image of `options.width x options.height`.
///
/// `labels` gives one segment label per face (colours from
/// [`meshseg_mesh_core::palette::label_color`]); without it every face has the body colour.
///
/// # Errors
/// [`RenderError::LabelCount`] when `labels` does not have one entry per face,
/// [`RenderError::BadSize`] for an empty or oversized image, [`RenderError::NoViews`],
/// [`RenderError::BadView`] for a non-finite view angle, and
/// [`RenderError::NonFiniteOverlay`] for an overlay with a NaN or infinite coordinate.
pub fn render(
    mesh: &TriMesh,
    labels: Option<&[u32]>,
    overlay: &Overlay,
    views: &[View],
    options: &RenderOptions,
) -> Result<RgbImage, RenderError> {
    let nf = mesh.num_faces();
    if let Some(l) = labels
        && l.len() != nf
    {
        return Err(RenderError::LabelCount {
            expected: nf,
            found: l.len(),
        });
    }
    if views.is_empty() {
        return Err(RenderError::NoViews);
    }
    if let Some(i) = views
        .iter()
        .position(|v| !(v.azimuth.is_finite() && v.elevation.is_finite()))
    {
        return Err(RenderError::BadView { index: i });
    }
    let (width, height) = (options.width, options.height);
    let (cols, rows) = tile_grid(views.len(), width, height);
    if width == 0
        || height == 0
        || width > MAX_SIDE
        || height > MAX_SIDE
        || width < cols
        || height < rows
    {
        return Err(RenderError::BadSize {
            width,
            height,
            views: views.len(),
        });
    }
    if let Some(i) = overlay.points.iter().position(|p| !p.position.is_finite()) {
        return Err(RenderError::NonFiniteOverlay {
            what: "point",
            index: i,
        });
    }
    if let Some(i) = overlay
        .polylines
        .iter()
        .position(|l| l.points.iter().any(|p| !p.is_finite()))
    {
        return Err(RenderError::NonFiniteOverlay {
            what: "polyline",
            index: i,
        });
    }

    let mut image = RgbImage::new(width, height, options.background);
    if mesh.num_vertices() == 0 {
        return Ok(image);
    }
    let bb = mesh.bounding_box();
    let diag = bb.diagonal();
    let center = bb.center();
    let rects = tiles(views.len(), width, height);

    // Cameras: per-view extents, then one common scale.
    let margin = options.margin.clamp(0.0, 0.45);
    let mut cams = Vec::with_capacity(views.len());
    let mut scale = f64::INFINITY;
    let axes = options.orientation.axes(mesh);
    for (view, &tile) in views.iter().zip(&rects) {
        let (right, up, toward) = view.basis(axes);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for &p in mesh.positions() {
            let q = p - center;
            let s = [q.dot(right), q.dot(up)];
            for k in 0..2 {
                lo[k] = lo[k].min(s[k]);
                hi[k] = hi[k].max(s[k]);
            }
        }
        let tw = (tile.x1 - tile.x0) as f64 * (1.0 - 2.0 * margin);
        let th = (tile.y1 - tile.y0) as f64 * (1.0 - 2.0 * margin);
        let ex = (hi[0] - lo[0]).max(1e-9 * diag);
        let ey = (hi[1] - lo[1]).max(1e-9 * diag);
        scale = scale.min((tw / ex).min(th / ey));
        cams.push(Camera {
            right,
            up,
            toward,
            mid: [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5],
            scale: 0.0,
            tile,
        });
    }
    if !scale.is_finite() || scale <= 0.0 {
        // A single point (zero diagonal): nothing with area to draw.
        scale = 1.0;
    }

    let light = DVec3::from_array(options.light).normalize_or(DVec3::Z);
    let ambient = options.ambient.clamp(0.0, 1.0);
    let normals = mesh.face_normals();
    let base: Vec<[u8; 3]> = match labels {
        Some(l) => l.iter().map(|&x| label_color(x)).collect(),
        None => vec![body_color(); nf],
    };
    let key: Vec<u32> = match labels {
        Some(l) => l.to_vec(),
        None => vec![0; nf],
    };

    let (w, h) = (width as usize, height as usize);
    let mut depth = vec![f64::NEG_INFINITY; w * h];
    let mut face = vec![u32::MAX; w * h];
    let mut proj = vec![([0.0; 2], 0.0); mesh.num_vertices()];
    let mut shade = vec![0.0f64; nf];

    for cam in &mut cams {
        cam.scale = scale;
        for (out, &p) in proj.iter_mut().zip(mesh.positions()) {
            *out = cam.project(p - center);
        }
        for (f, tri) in mesh.faces().iter().enumerate() {
            let [a, b, c] = tri.map(|v| proj[v as usize]);
            let fu = f as u32;
            raster::triangle([a.0, b.0, c.0], [a.1, b.1, c.1], cam.tile, |x, y, d| {
                let i = y as usize * w + x as usize;
                if d > depth[i] {
                    depth[i] = d;
                    face[i] = fu;
                }
            });
        }
        for (s, n) in shade.iter_mut().zip(&normals) {
            let nv = DVec3::new(n.dot(cam.right), n.dot(cam.up), n.dot(cam.toward));
            *s = ambient + (1.0 - ambient) * nv.dot(light).abs();
        }
        let t = cam.tile;
        for y in t.y0..t.y1 {
            for x in t.x0..t.x1 {
                let i = y as usize * w + x as usize;
                let f = face[i];
                if f != u32::MAX {
                    let s = shade[f as usize];
                    let c = base[f as usize]
                        .map(|ch| (f64::from(ch) * s).round().clamp(0.0, 255.0) as u8);
                    image.set(x as u32, y as u32, c);
                }
            }
        }
        if options.outlines {
            outline_tile(
                &mut image,
                &face,
                &depth,
                &key,
                w,
                t,
                options.depth_jump * diag,
            );
        }
        draw_overlay(&mut image, &depth, &face, w, cam, center, overlay, diag);
    }
    tracing::debug!(faces = nf, width, height, views = views.len(), "rendered");
    Ok(image)
}

/// Darkens the nearer pixel of each neighbouring pair (right, down) that differs in label,
/// in coverage, or in depth by more than `jump`.
fn outline_tile(
    image: &mut RgbImage,
    face: &[u32],
    depth: &[f64],
    key: &[u32],
    w: usize,
    t: Rect,
    jump: f64,
) {
    let label = |i: usize| match face[i] {
        u32::MAX => None,
        f => Some(key[f as usize]),
    };
    let mut mark = Vec::new();
    for y in t.y0..t.y1 {
        for x in t.x0..t.x1 {
            let i = y as usize * w + x as usize;
            for (nx, ny) in [(x + 1, y), (x, y + 1)] {
                if nx >= t.x1 || ny >= t.y1 {
                    continue;
                }
                let j = ny as usize * w + nx as usize;
                let (a, b) = (label(i), label(j));
                let differ = match (a, b) {
                    (None, None) => false,
                    (Some(la), Some(lb)) => la != lb || (depth[i] - depth[j]).abs() > jump,
                    _ => true,
                };
                if differ {
                    // The nearer one (the covered one against the background).
                    let (px, py) = if depth[i] >= depth[j] {
                        (x, y)
                    } else {
                        (nx, ny)
                    };
                    mark.push((px as u32, py as u32));
                }
            }
        }
    }
    for (x, y) in mark {
        if let Some(c) = image.get(x, y) {
            image.set(x, y, c.map(|ch| (u16::from(ch) * 2 / 5) as u8));
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn draw_overlay(
    image: &mut RgbImage,
    depth: &[f64],
    face: &[u32],
    w: usize,
    cam: &Camera,
    center: DVec3,
    overlay: &Overlay,
    diag: f64,
) {
    let t = cam.tile;
    let tol = match overlay.depth {
        OverlayDepth::Tested { tolerance } => Some(tolerance * diag),
        OverlayDepth::OnTop => None,
    };
    let visible = |x: i64, y: i64, d: f64| -> bool {
        if x < t.x0 || x >= t.x1 || y < t.y0 || y >= t.y1 {
            return false;
        }
        let i = y as usize * w + x as usize;
        match tol {
            None => true,
            Some(tol) => face[i] == u32::MAX || d >= depth[i] - tol,
        }
    };
    for line in &overlay.polylines {
        let pts: Vec<([f64; 2], f64)> = line
            .points
            .iter()
            .map(|&p| cam.project(p - center))
            .collect();
        let n = pts.len();
        let segs = if line.closed && n > 2 {
            n
        } else {
            n.saturating_sub(1)
        };
        if n == 1 {
            let (p, d) = pts[0];
            raster::stamp_disc(p, line.width / 2.0, |x, y, _| {
                if visible(x, y, d) {
                    image.set(x as u32, y as u32, line.color);
                }
            });
        }
        for s in 0..segs {
            let (a, da) = pts[s];
            let (b, db) = pts[(s + 1) % n];
            raster::stamp_line(a, b, line.width, |x, y, u| {
                if visible(x, y, da + (db - da) * u) {
                    image.set(x as u32, y as u32, line.color);
                }
            });
        }
    }
    for p in &overlay.points {
        let (c, d) = cam.project(p.position - center);
        // A dot is shown or hidden whole, by the depth at its centre.
        let (cx, cy) = (c[0].floor() as i64, c[1].floor() as i64);
        if !visible(cx, cy, d) {
            continue;
        }
        raster::stamp_disc(c, p.radius, |x, y, inner| {
            if x < t.x0 || x >= t.x1 || y < t.y0 || y >= t.y1 {
                return;
            }
            let col = match (inner, p.outline) {
                (false, Some(o)) => o,
                _ => p.color,
            };
            image.set(x as u32, y as u32, col);
        });
    }
}
