//! An 8-bit RGB image with PNG encoding and decoding.

use std::io::Write;

use crate::error::RenderError;

/// An 8-bit sRGB image, rows top to bottom, three bytes per pixel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbImage {
    width: u32,
    height: u32,
    data: Vec<u8>,
}

impl RgbImage {
    /// An image filled with one colour.
    pub fn new(width: u32, height: u32, fill: [u8; 3]) -> Self {
        let n = width as usize * height as usize;
        let mut data = Vec::with_capacity(3 * n);
        for _ in 0..n {
            data.extend_from_slice(&fill);
        }
        Self {
            width,
            height,
            data,
        }
    }

    /// Wraps raw RGB bytes; `None` when `data.len() != 3 * width * height`.
    pub fn from_raw(width: u32, height: u32, data: Vec<u8>) -> Option<Self> {
        (data.len() == 3 * width as usize * height as usize).then_some(Self {
            width,
            height,
            data,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The raw RGB bytes, row-major, top row first.
    pub fn as_raw(&self) -> &[u8] {
        &self.data
    }

    /// The colour at `(x, y)`; `None` outside the image.
    pub fn get(&self, x: u32, y: u32) -> Option<[u8; 3]> {
        (x < self.width && y < self.height).then(|| {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            [self.data[i], self.data[i + 1], self.data[i + 2]]
        })
    }

    /// Sets the colour at `(x, y)`; does nothing outside the image.
    pub fn set(&mut self, x: u32, y: u32, c: [u8; 3]) {
        if x < self.width && y < self.height {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            self.data[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Fills the rectangle `[x0, x1) x [y0, y1)` (clipped to the image).
    pub fn fill_rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: [u8; 3]) {
        let (x0, x1) = (x0.max(0), x1.min(i64::from(self.width)));
        let (y0, y1) = (y0.max(0), y1.min(i64::from(self.height)));
        for y in y0..y1 {
            for x in x0..x1 {
                self.set(x as u32, y as u32, c);
            }
        }
    }

    /// Draws a straight line of `width` pixels from `a` to `b` (pixel coordinates, clipped).
    pub fn draw_line(&mut self, a: [f64; 2], b: [f64; 2], width: f64, c: [u8; 3]) {
        crate::raster::stamp_line(a, b, width, |x, y, _| {
            if x >= 0 && y >= 0 {
                self.set(x as u32, y as u32, c);
            }
        });
    }

    /// Largest absolute difference of any channel of any pixel between two images of the same
    /// size; `None` when the sizes differ.
    pub fn max_channel_diff(&self, other: &RgbImage) -> Option<u8> {
        (self.width == other.width && self.height == other.height).then(|| {
            self.data
                .iter()
                .zip(&other.data)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap_or(0)
        })
    }

    /// Encodes the image as PNG (8-bit RGB, no metadata, so the bytes depend only on the
    /// pixels and the `png` crate's version).
    ///
    /// # Errors
    /// [`RenderError::PngEncode`] when `w` fails.
    pub fn write_png(&self, w: &mut dyn Write) -> Result<(), RenderError> {
        let mut enc = png::Encoder::new(w, self.width, self.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Balanced);
        let mut writer = enc.write_header()?;
        writer.write_image_data(&self.data)?;
        writer.finish()?;
        Ok(())
    }

    /// The PNG encoding as bytes (see [`RgbImage::write_png`]).
    ///
    /// # Errors
    /// Never in practice (writing to memory does not fail); the `Result` mirrors
    /// [`RgbImage::write_png`].
    pub fn to_png(&self) -> Result<Vec<u8>, RenderError> {
        let mut out = Vec::new();
        self.write_png(&mut out)?;
        Ok(out)
    }

    /// Decodes a PNG of 8-bit grey, grey+alpha, RGB or RGBA pixels (palette images are
    /// expanded) into RGB; alpha is dropped.
    ///
    /// # Errors
    /// [`RenderError::PngDecode`] for bytes that are not a valid PNG,
    /// [`RenderError::PngFormat`] for 16-bit images.
    pub fn from_png(bytes: &[u8]) -> Result<Self, RenderError> {
        let mut dec = png::Decoder::new(std::io::Cursor::new(bytes));
        dec.set_transformations(png::Transformations::EXPAND);
        let mut reader = dec.read_info()?;
        let size = reader.output_buffer_size().ok_or(RenderError::PngFormat {
            color: reader.info().color_type,
            depth: reader.info().bit_depth,
        })?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf)?;
        buf.truncate(info.buffer_size());
        if info.bit_depth != png::BitDepth::Eight {
            return Err(RenderError::PngFormat {
                color: info.color_type,
                depth: info.bit_depth,
            });
        }
        let data: Vec<u8> = match info.color_type {
            png::ColorType::Rgb => buf,
            png::ColorType::Rgba => buf
                .chunks_exact(4)
                .flat_map(|p| [p[0], p[1], p[2]])
                .collect(),
            png::ColorType::Grayscale => buf.iter().flat_map(|&g| [g, g, g]).collect(),
            png::ColorType::GrayscaleAlpha => buf
                .chunks_exact(2)
                .flat_map(|p| [p[0], p[0], p[0]])
                .collect(),
            color => {
                return Err(RenderError::PngFormat {
                    color,
                    depth: info.bit_depth,
                });
            }
        };
        Ok(Self {
            width: info.width,
            height: info.height,
            data,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_round_trip() {
        let mut img = RgbImage::new(7, 5, [10, 20, 30]);
        img.set(3, 2, [255, 0, 128]);
        img.fill_rect(0, 0, 2, 1, [1, 2, 3]);
        let bytes = img.to_png().unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let back = RgbImage::from_png(&bytes).unwrap();
        assert_eq!(back, img);
        assert_eq!(back.get(3, 2), Some([255, 0, 128]));
        assert_eq!(back.get(1, 0), Some([1, 2, 3]));
        assert_eq!(back.get(2, 0), Some([10, 20, 30]));
        assert_eq!(back.get(7, 0), None);
        assert!(RgbImage::from_png(b"not a png").is_err());
    }

    #[test]
    fn line_is_drawn_between_its_ends() {
        let mut img = RgbImage::new(20, 20, [0, 0, 0]);
        img.draw_line([2.5, 2.5], [17.5, 2.5], 1.0, [255, 255, 255]);
        for x in 2..=17 {
            assert_eq!(img.get(x, 2), Some([255, 255, 255]), "x = {x}");
        }
        assert_eq!(img.get(0, 2), Some([0, 0, 0]));
        assert_eq!(img.get(19, 2), Some([0, 0, 0]));
        assert_eq!(img.get(10, 5), Some([0, 0, 0]));
    }
}
