//! The crate's error type.

/// Everything that can go wrong rendering or encoding an image.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The label array does not have one label per face. Pass the labels of this mesh.
    #[error("{found} labels given for a mesh of {expected} faces")]
    LabelCount {
        /// Number of faces in the mesh.
        expected: usize,
        /// Number of labels given.
        found: usize,
    },

    /// The requested image size is empty or too large (each side must be 1..=16384 pixels,
    /// and every view must get a tile of at least 1 pixel).
    #[error(
        "bad image size {width}x{height} for {views} view(s): each side must be 1..=16384 and leave every view at least one pixel"
    )]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Number of views to tile.
        views: usize,
    },

    /// No view was requested.
    #[error("at least one view is needed")]
    NoViews,

    /// An overlay point or polyline vertex has a NaN or infinite coordinate.
    #[error("overlay {what} {index} has a non-finite coordinate")]
    NonFiniteOverlay {
        /// `"point"` or `"polyline"`.
        what: &'static str,
        /// Index of the point or polyline in the overlay.
        index: usize,
    },

    /// A view has a NaN or infinite angle.
    #[error("view {index} has a non-finite angle")]
    BadView {
        /// Index of the view.
        index: usize,
    },

    /// A viewer pane's part tree does not fit its labels or the mesh (a node id, a label or a
    /// face out of range, or a pane without labels).
    #[error("viewer part tree: {0}")]
    BadTree(String),

    /// PNG encoding failed (in practice: the writer failed).
    #[error("PNG encoding: {0}")]
    PngEncode(#[from] png::EncodingError),

    /// PNG decoding failed: the bytes are not a PNG this crate reads.
    #[error("PNG decoding: {0}")]
    PngDecode(#[from] png::DecodingError),

    /// The PNG is valid but has a pixel format other than 8-bit grey, grey+alpha, RGB or RGBA.
    #[error("unsupported PNG pixel format {color:?} at {depth:?} bits")]
    PngFormat {
        /// The PNG colour type.
        color: png::ColorType,
        /// The PNG bit depth.
        depth: png::BitDepth,
    },

    /// The SVG document does not parse.
    #[error("SVG: {0}")]
    Svg(#[from] resvg::usvg::Error),
}
