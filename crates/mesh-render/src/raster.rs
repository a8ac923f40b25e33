//! Rasterization primitives: fixed-point triangles, stamped lines and discs.
//!
//! Triangles are scan-converted with integer edge functions on a 1/256-pixel grid and the
//! top-left fill rule, so coverage is exact and the same on every machine; depth is
//! interpolated from the integer barycentric weights. Lines are stamped as squares at
//! half-pixel steps; discs cover the pixels whose centres lie within the radius.

/// Sub-pixel steps per pixel for triangle vertices.
const SUB: i64 = 256;

/// A pixel rectangle `[x0, x1) x [y0, y1)`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) struct Rect {
    pub x0: i64,
    pub y0: i64,
    pub x1: i64,
    pub y1: i64,
}

/// Calls `f(x, y, depth)` for every pixel of `rect` whose centre is covered by the triangle
/// with pixel-space corners `p` (x right, y down) and depths `z`.
pub(crate) fn triangle(
    p: [[f64; 2]; 3],
    z: [f64; 3],
    rect: Rect,
    mut f: impl FnMut(i64, i64, f64),
) {
    let fix = |v: f64| (v * SUB as f64).round() as i64;
    let mut v = p.map(|q| [fix(q[0]), fix(q[1])]);
    let mut z = z;
    let edge = |a: [i64; 2], b: [i64; 2], q: [i64; 2]| {
        (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])
    };
    let mut area = edge(v[0], v[1], v[2]);
    if area == 0 {
        return;
    }
    if area < 0 {
        v.swap(1, 2);
        z.swap(1, 2);
        area = -area;
    }
    let min_x = v.iter().map(|q| q[0]).min().unwrap_or(0);
    let max_x = v.iter().map(|q| q[0]).max().unwrap_or(0);
    let min_y = v.iter().map(|q| q[1]).min().unwrap_or(0);
    let max_y = v.iter().map(|q| q[1]).max().unwrap_or(0);
    // Pixel x has its centre at x * SUB + SUB / 2.
    let px0 = (min_x - SUB / 2).div_euclid(SUB) + 1;
    let px1 = (max_x - SUB / 2).div_euclid(SUB);
    let py0 = (min_y - SUB / 2).div_euclid(SUB) + 1;
    let py1 = (max_y - SUB / 2).div_euclid(SUB);
    let (px0, px1) = ((px0 - 1).max(rect.x0), px1.min(rect.x1 - 1));
    let (py0, py1) = ((py0 - 1).max(rect.y0), py1.min(rect.y1 - 1));
    if px0 > px1 || py0 > py1 {
        return;
    }
    // Edge i is opposite corner i: from v[i+1] to v[i+2]. Its weight belongs to corner i.
    let edges = [(v[1], v[2]), (v[2], v[0]), (v[0], v[1])];
    let bias = edges.map(|(a, b)| {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        // With y down and positive area, the interior is to the right of a -> b in screen
        // terms; top edges run in +x with dy == 0, left edges run upwards (dy < 0).
        if (dy == 0 && dx > 0) || dy < 0 { 0 } else { 1 }
    });
    let inv_area = 1.0 / area as f64;
    for y in py0..=py1 {
        let qy = y * SUB + SUB / 2;
        let q0 = [px0 * SUB + SUB / 2, qy];
        let mut w = [0i64; 3];
        let mut step = [0i64; 3];
        for i in 0..3 {
            let (a, b) = edges[i];
            w[i] = edge(a, b, q0);
            step[i] = -(b[1] - a[1]) * SUB;
        }
        for x in px0..=px1 {
            if w[0] - bias[0] >= 0 && w[1] - bias[1] >= 0 && w[2] - bias[2] >= 0 {
                let d = (w[0] as f64 * z[0] + w[1] as f64 * z[1] + w[2] as f64 * z[2]) * inv_area;
                f(x, y, d);
            }
            for i in 0..3 {
                w[i] += step[i];
            }
        }
    }
}

/// Calls `f(x, y, t)` for the pixels of a line of `width` pixels from `a` to `b`, `t` in
/// `0..=1` being the position along the line (pixels may be visited more than once).
pub(crate) fn stamp_line(a: [f64; 2], b: [f64; 2], width: f64, mut f: impl FnMut(i64, i64, f64)) {
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    if !len.is_finite() || len > 1e6 {
        return;
    }
    let steps = (len * 2.0).ceil().max(1.0) as u64;
    let h = width.max(1.0) / 2.0;
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let cx = a[0] + (b[0] - a[0]) * t;
        let cy = a[1] + (b[1] - a[1]) * t;
        let x0 = (cx - h - 0.5).ceil() as i64;
        let x1 = (cx + h - 0.5).ceil() as i64;
        let y0 = (cy - h - 0.5).ceil() as i64;
        let y1 = (cy + h - 0.5).ceil() as i64;
        for y in y0..y1 {
            for x in x0..x1 {
                f(x, y, t);
            }
        }
    }
}

/// Calls `f(x, y, inner)` for the pixels whose centres lie within `radius` of `c`; `inner` is
/// false for the outermost pixel ring (within one pixel of the rim), for drawing an outline.
pub(crate) fn stamp_disc(c: [f64; 2], radius: f64, mut f: impl FnMut(i64, i64, bool)) {
    if !(radius.is_finite() && c[0].is_finite() && c[1].is_finite()) || radius > 1e4 {
        return;
    }
    let r = radius.max(0.5);
    let x0 = (c[0] - r - 0.5).ceil() as i64;
    let x1 = (c[0] + r - 0.5).floor() as i64;
    let y0 = (c[1] - r - 0.5).ceil() as i64;
    let y1 = (c[1] + r - 0.5).floor() as i64;
    let inner = (r - 1.0).max(0.0);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let dx = x as f64 + 0.5 - c[0];
            let dy = y as f64 + 0.5 - c[1];
            let d2 = dx * dx + dy * dy;
            if d2 <= r * r {
                f(x, y, d2 < inner * inner);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BIG: Rect = Rect {
        x0: 0,
        y0: 0,
        x1: 100,
        y1: 100,
    };

    fn cover(p: [[f64; 2]; 3]) -> Vec<(i64, i64)> {
        let mut v = Vec::new();
        triangle(p, [0.0; 3], BIG, |x, y, _| v.push((x, y)));
        v
    }

    #[test]
    fn square_of_two_triangles_covers_each_pixel_once() {
        // The square [2, 12] x [3, 9]: 10 x 6 pixel centres, split along a diagonal.
        let (a, b, c, d) = ([2.0, 3.0], [12.0, 3.0], [12.0, 9.0], [2.0, 9.0]);
        let mut all = cover([a, b, c]);
        let second = cover([a, c, d]);
        // Orientation does not matter.
        assert_eq!(cover([a, c, b]).len(), all.len());
        all.extend(second);
        all.sort();
        let n = all.len();
        all.dedup();
        assert_eq!(n, all.len(), "a pixel was covered twice");
        assert_eq!(n, 60);
        assert!(
            all.iter()
                .all(|&(x, y)| (2..12).contains(&x) && (3..9).contains(&y))
        );
    }

    #[test]
    fn depth_is_interpolated_and_clipped() {
        let mut seen = Vec::new();
        let rect = Rect {
            x0: 0,
            y0: 0,
            x1: 5,
            y1: 100,
        };
        triangle(
            [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]],
            [0.0, 10.0, 0.0],
            rect,
            |x, y, d| seen.push((x, y, d)),
        );
        assert!(seen.iter().all(|&(x, _, _)| x < 5));
        // Depth grows with x as the corner depths do: at pixel centre x + 0.5 it is x + 0.5.
        for &(x, _, d) in &seen {
            assert!((d - (x as f64 + 0.5)).abs() < 1e-9, "x {x} depth {d}");
        }
        assert!(cover([[1.0, 1.0], [5.0, 5.0], [9.0, 9.0]]).is_empty());
    }

    #[test]
    fn disc_is_round() {
        let mut v = Vec::new();
        stamp_disc([10.0, 10.0], 3.0, |x, y, _| v.push((x, y)));
        // Pixel centres within 3 of (10, 10): a symmetric blob of 32 pixels.
        assert_eq!(v.len(), 32);
        assert!(v.contains(&(9, 9)) && v.contains(&(7, 9)) && !v.contains(&(6, 9)));
    }
}
