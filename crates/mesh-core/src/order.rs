//! A vertex order for memory locality: vertices sorted along a Morton (Z-order) curve of their
//! positions, so that vertices near each other on the surface are near each other in memory.
//!
//! Loops that visit vertices one after the other and read their neighbours' rows (a fast
//! marching front, which freezes vertices close in space one after the other; a smoothing
//! pass over the vertex graph) then share cache lines whatever order the mesh file lists the
//! vertices in. Their users translate ids at their borders, so their results do not depend
//! on it (`geodesic`'s fast marching breaks ties by the original id).

use glam::DVec3;

/// Spreads the low 21 bits of `x` to every third bit.
fn spread(x: u64) -> u64 {
    let mut x = x & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

/// The vertex permutation: `(old_of_new, new_of_old)`. Ties (equal codes) keep the original
/// order, so the permutation is a function of the positions alone.
pub fn morton_order(pos: &[DVec3]) -> (Vec<u32>, Vec<u32>) {
    let n = pos.len();
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for p in pos.iter().filter(|p| p.is_finite()) {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let extent = (hi - lo).max_element();
    let scale = if extent.is_finite() && extent > 0.0 {
        ((1u64 << 21) - 1) as f64 / extent
    } else {
        0.0
    };
    let q = |x: f64| ((x * scale) as u64).min((1 << 21) - 1); // NaN and negatives give 0
    let mut keyed: Vec<(u64, u32)> = pos
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let d = *p - lo;
            let code = spread(q(d.x)) | spread(q(d.y)) << 1 | spread(q(d.z)) << 2;
            (code, i as u32)
        })
        .collect();
    keyed.sort_unstable();
    let old_of_new: Vec<u32> = keyed.into_iter().map(|(_, i)| i).collect();
    let mut new_of_old = vec![0u32; n];
    for (new, &old) in old_of_new.iter().enumerate() {
        new_of_old[old as usize] = new as u32;
    }
    (old_of_new, new_of_old)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn is_a_permutation_along_the_curve() {
        let pos: Vec<DVec3> = (0..100)
            .map(|i| DVec3::new((i % 10) as f64, (i / 10) as f64, 0.0))
            .chain([DVec3::new(f64::NAN, 0.0, 0.0)])
            .collect();
        let (old_of_new, new_of_old) = morton_order(&pos);
        assert_eq!(old_of_new.len(), 101);
        for (new, &old) in old_of_new.iter().enumerate() {
            assert_eq!(new_of_old[old as usize] as usize, new);
        }
        // The first four along a Z curve of a grid are the 2x2 block at the corner.
        let mut first: Vec<u32> = old_of_new[..5].to_vec();
        first.sort();
        assert_eq!(first, vec![0, 1, 10, 11, 100]);
        assert_eq!(spread(0b111), 0b1001001);
    }
}
