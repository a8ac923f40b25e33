//! The segment colour palette shared by every writer and renderer, so that a label has the same
//! colour in a PLY file, a GLB file and a preview image.
//!
//! Label 0 (the body, by the segmentation's convention) is a neutral light grey; labels 1..=12
//! use a fixed set of well-separated hues (Tableau-like, readable on white); higher labels cycle
//! through golden-angle hues at two lightness levels, so nearby labels stay distinguishable.

/// The first colours: body grey, then distinguishable hues.
const BASE: [[u8; 3]; 13] = [
    [200, 200, 200],
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [188, 189, 34],
    [23, 190, 207],
    [174, 199, 232],
    [255, 187, 120],
    [152, 223, 138],
];

/// The sRGB colour of a segment label.
pub fn label_color(label: u32) -> [u8; 3] {
    if let Some(c) = BASE.get(label as usize) {
        return *c;
    }
    let k = f64::from(label - BASE.len() as u32);
    let hue = (k * 137.507_764).rem_euclid(360.0);
    let light = if label % 2 == 0 { 0.45 } else { 0.62 };
    hsl_to_rgb(hue, 0.65, light)
}

/// Linear-light RGB in `0..=1` (what glTF's `baseColorFactor` expects) of a label's colour.
pub fn label_color_linear(label: u32) -> [f32; 3] {
    label_color(label).map(|c| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    })
}

fn hsl_to_rgb(h: f64, s: f64, l: f64) -> [u8; 3] {
    let c = (1.0 - (2.0 * l - 1.0).abs()) * s;
    let hp = h / 60.0;
    let x = c * (1.0 - (hp.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match hp as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - c / 2.0;
    [r, g, b].map(|v| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distinct_and_stable() {
        let colours: Vec<_> = (0..64).map(label_color).collect();
        for i in 0..colours.len() {
            for j in 0..i {
                assert_ne!(colours[i], colours[j], "labels {i} and {j} share a colour");
            }
        }
        assert_eq!(label_color(0), [200, 200, 200]);
        let lin = label_color_linear(0);
        assert!((lin[0] - 0.578).abs() < 0.01);
    }
}
