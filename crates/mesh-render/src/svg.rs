//! SVG documents drawn to images, text included, with a font that ships in this crate.
//!
//! [`svg_to_image`] parses an SVG with `usvg` and draws it with `resvg` (the linebender SVG
//! renderer: pure Rust, no system libraries, the most complete static-SVG support among
//! Rust crates), onto an opaque background. Text is shaped with the bundled DejaVu Sans
//! ([`FONT_FAMILY`], `fonts/DejaVuSans.ttf`, Bitstream Vera licence in
//! `fonts/LICENSE-DejaVu`), which is also what every generic family (`sans-serif`, `serif`,
//! `monospace`, …) and an unknown family fall back to; no system fonts are read, so the
//! same SVG gives the same pixels on every machine for given crate versions.
//!
//! ```
//! let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="120" height="40">
//!   <text x="10" y="28" font-family="sans-serif" font-size="20" fill="rgb(200,0,0)">Hello</text>
//! </svg>"#;
//! let img = meshseg_mesh_render::svg_to_image(svg, 1.0, [255, 255, 255])?;
//! assert_eq!((img.width(), img.height()), (120, 40));
//! // The text is drawn: some pixels are red.
//! let red = (0..40).flat_map(|y| (0..120).map(move |x| (x, y)))
//!     .filter(|&(x, y)| img.get(x, y) == Some([200, 0, 0]))
//!     .count();
//! assert!(red > 20);
//! # Ok::<(), meshseg_mesh_render::RenderError>(())
//! ```

use std::sync::{Arc, OnceLock};

use resvg::{tiny_skia, usvg};

use crate::{RenderError, RgbImage};

/// The bundled font's family name.
pub const FONT_FAMILY: &str = "DejaVu Sans";

static FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// The font database: the bundled font only, for every generic family.
fn fontdb() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT.to_vec());
        db.set_sans_serif_family(FONT_FAMILY);
        db.set_serif_family(FONT_FAMILY);
        db.set_monospace_family(FONT_FAMILY);
        db.set_cursive_family(FONT_FAMILY);
        db.set_fantasy_family(FONT_FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// Draws an SVG document at `scale` (1.0: one pixel per SVG user unit of its `width` and
/// `height`) over an opaque `background`.
///
/// # Errors
/// [`RenderError::Svg`] when the document does not parse, [`RenderError::BadSize`] when the
/// scaled size is empty or larger than 16384 pixels a side.
pub fn svg_to_image(svg: &str, scale: f32, background: [u8; 3]) -> Result<RgbImage, RenderError> {
    let options = usvg::Options {
        font_family: FONT_FAMILY.to_owned(),
        fontdb: fontdb(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options)?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).ceil(),
        (size.height() * scale).ceil(),
    );
    let bad = RenderError::BadSize {
        width: w as u32,
        height: h as u32,
        views: 1,
    };
    if !(scale.is_finite() && w >= 1.0 && h >= 1.0 && w <= 16384.0 && h <= 16384.0) {
        return Err(bad);
    }
    let (w, h) = (w as u32, h as u32);
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or(bad)?;
    pixmap.fill(tiny_skia::Color::from_rgba8(
        background[0],
        background[1],
        background[2],
        255,
    ));
    tracing::debug!(width = w, height = h, "drawing SVG");
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    // Opaque background: the premultiplied RGBA is the RGB.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok(RgbImage::from_raw(w, h, rgb).expect("pixmap has w*h pixels"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_svg_is_an_error_and_huge_scale_is_refused() {
        assert!(matches!(
            svg_to_image("<svg", 1.0, [255; 3]),
            Err(RenderError::Svg(_))
        ));
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"/>"#;
        assert!(matches!(
            svg_to_image(svg, 1e4, [255; 3]),
            Err(RenderError::BadSize { .. })
        ));
        let img = svg_to_image(svg, 2.0, [1, 2, 3]).unwrap();
        assert_eq!(
            (img.width(), img.height(), img.get(5, 5)),
            (20, 20, Some([1, 2, 3]))
        );
    }

    #[test]
    fn unknown_font_family_falls_back_to_the_bundled_font() {
        let svg = |family: &str| {
            format!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="30"><text x="5" y="22" font-family="{family}" font-size="18">Abc</text></svg>"#
            )
        };
        let a = svg_to_image(&svg("sans-serif"), 1.0, [255; 3]).unwrap();
        let b = svg_to_image(&svg("No Such Font"), 1.0, [255; 3]).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, RgbImage::new(100, 30, [255; 3]));
    }
}
