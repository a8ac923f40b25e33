//! Marching paths (paper §3.2) and marching-plane normals (§3.3).
//!
//! §3.2: from each feature point, the geodesic paths to the other feature points of its
//! component are candidates, and the straightest by eq. (1) ([`straightness`], on paths
//! [`resample`]d every step) is the marching path ([`crate::select_path`]). Two choices go
//! beyond the paper ([`TargetOptions`]): only far feature points are targets
//! ([`far_targets`]), and a feature point alone on its component marches to the vertex
//! farthest from it ([`farthest_vertex`]). [`choose_target`] is the whole choice, given the
//! feature point's distance field and a way to trace paths down it.

use meshseg_mesh_core::{DVec3, VertexId};

/// Options of the marching-target choice (§3.2).
#[derive(Copy, Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct TargetOptions {
    /// Only feature points at least this fraction of the farthest one's geodesic distance
    /// are marching targets (eq. 1 chooses among them). The paper takes every other feature
    /// point; the straightest path is then often the short one to a second tip of the same
    /// part (a fish tail's two lobes, two fingers), which never reaches the body.
    ///
    /// Default value: `0.75` (in [`TargetOptions::PAPER`]: `0`).
    pub min_fraction: f64,
    /// A feature point alone on its connected component marches towards the vertex farthest
    /// from it. The paper marches only towards other feature points, so such a part (a vase
    /// whose only feature point is on its handle) is never cut.
    ///
    /// Default value: `true` (in [`TargetOptions::PAPER`]: `false`).
    pub lone_target: bool,
}

impl TargetOptions {
    /// The paper's: every other feature point of the component is a target.
    pub const PAPER: Self = Self {
        min_fraction: 0.0,
        lone_target: false,
    };
    /// The recommended values.
    pub const DEFAULT: Self = Self {
        min_fraction: 0.75,
        lone_target: true,
    };
}

impl Default for TargetOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Which candidate targets, at geodesic distances `dists` from the feature point, are far
/// enough: at least `min_fraction` times the farthest. Every one is when `min_fraction` is 0.
pub fn far_targets(dists: &[f64], min_fraction: f64) -> Vec<bool> {
    if min_fraction <= 0.0 {
        return vec![true; dists.len()];
    }
    let far = dists.iter().copied().fold(0.0, f64::max);
    dists.iter().map(|&d| d >= min_fraction * far).collect()
}

/// The vertex farthest from `src` by the distance field `dist` (ties: the lowest id), other
/// than `src`; `None` when no other vertex is reachable.
pub fn farthest_vertex(dist: &[f64], src: VertexId) -> Option<VertexId> {
    let mut best: Option<(f64, usize)> = None;
    for (v, &d) in dist.iter().enumerate() {
        if v != src.to_usize() && d.is_finite() && best.is_none_or(|(b, _)| d > b) {
            best = Some((d, v));
        }
    }
    best.map(|(_, v)| VertexId::new(v))
}

/// The marching target of a feature point (§3.2), chosen by [`choose_target`].
#[derive(Clone, Debug, PartialEq)]
pub struct TargetChoice {
    /// The other feature point (its index in the list given) the marching path leads to, if
    /// there is one.
    pub target: Option<usize>,
    /// The vertex the path leads to: the target feature point's, or the farthest vertex for a
    /// lone feature point; `None` when there is no marching path.
    pub target_vertex: Option<VertexId>,
    /// Eq. (1) straightness `D` of the path to each other (far enough) feature point of the
    /// component, in feature order.
    pub candidates: Vec<(usize, f64)>,
}

/// §3.2 for feature point `i` of `features` (their vertices), from its geodesic distance field
/// `dist`: the paths to the other feature points of its component (those `dist` reaches;
/// `path_to(v)` traces the path from the feature point to `v` down `dist`), the far ones kept
/// ([`far_targets`]), the straightest of them by eq. (1) on paths resampled every `step`
/// ([`crate::select_path`]); or, for a feature point alone on its component and with
/// [`TargetOptions::lone_target`], the path to the farthest vertex ([`farthest_vertex`]).
/// Returns the choice and the path to the target, `None` when there is no marching path.
pub fn choose_target(
    dist: &[f64],
    features: &[VertexId],
    i: usize,
    mut path_to: impl FnMut(VertexId) -> Option<Vec<DVec3>>,
    step: f64,
    options: &TargetOptions,
) -> (TargetChoice, Option<Vec<DVec3>>) {
    let src = features[i];
    let mut cands: Vec<(usize, Vec<DVec3>)> = Vec::new();
    for (j, &g) in features.iter().enumerate() {
        if j == i || g == src || !dist[g.to_usize()].is_finite() {
            continue;
        }
        if let Some(p) = path_to(g) {
            cands.push((j, p));
        }
    }
    let target_dist: Vec<f64> = cands
        .iter()
        .map(|(j, _)| dist[features[*j].to_usize()])
        .collect();
    let mut far = far_targets(&target_dist, options.min_fraction).into_iter();
    cands.retain(|_| far.next().unwrap_or(false));
    let candidates: Vec<(usize, f64)> = cands
        .iter()
        .map(|(j, p)| (*j, straightness(&resample(p, step))))
        .collect();
    let paths: Vec<&[DVec3]> = cands.iter().map(|(_, p)| p.as_slice()).collect();
    let (target, target_vertex, path) = match crate::select_path(&paths, step) {
        Some(best) => {
            let (j, path) = &cands[best];
            (Some(*j), Some(features[*j]), Some(path.clone()))
        }
        None => {
            let lone = (options.lone_target && cands.is_empty())
                .then(|| farthest_vertex(dist, src))
                .flatten()
                .and_then(|far| Some((far, path_to(far)?)))
                .filter(|(_, p)| p.len() >= 2);
            match lone {
                Some((far, p)) => (None, Some(far), Some(p)),
                None => (None, None, None),
            }
        }
    };
    let choice = TargetChoice {
        target,
        target_vertex,
        candidates,
    };
    (choice, path)
}

/// Straightness `D` of a path (eq. 1): the mean distance of the path's points from the straight
/// line through its two end points. Smaller is straighter.
///
/// `l` is the first point and `s` the direction from the first to the last point. When the two
/// ends coincide (a closed path) the line is undefined and `D` is the mean distance from the
/// first point. Fewer than two points give 0.
///
/// Eq. (1) averages over the path's points, so it depends on how the path is sampled; call it
/// on evenly [`resample`]d paths so that candidates are compared fairly.
pub fn straightness(points: &[DVec3]) -> f64 {
    let (Some(&l), Some(&last)) = (points.first(), points.last()) else {
        return 0.0;
    };
    if points.len() < 2 {
        return 0.0;
    }
    let s = last - l;
    let len = s.length();
    let sum: f64 = if len > 0.0 {
        points
            .iter()
            .map(|&m| (m - l).cross(s).length() / len)
            .sum()
    } else {
        points.iter().map(|&m| (m - l).length()).sum()
    };
    sum / points.len() as f64
}

/// Length of a polyline.
pub fn polyline_length(points: &[DVec3]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}

/// Points every `step` of arc length along a polyline, starting with its first point (the
/// paper's path sampling, §4: `step = 0.25 * sqrt(0.005 * area)`).
///
/// The last sample is the last point at a multiple of `step`; the polyline's end point is not
/// added unless it falls there. A non-positive or non-finite `step`, or an empty polyline,
/// gives the polyline's first point only (or nothing).
pub fn resample(points: &[DVec3], step: f64) -> Vec<DVec3> {
    let Some(&first) = points.first() else {
        return Vec::new();
    };
    let mut out = vec![first];
    if !(step > 0.0 && step.is_finite()) {
        return out;
    }
    // Distance still to travel from the current point before the next sample.
    let mut need = step;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let seg = (b - a).length();
        let mut at = 0.0;
        while seg - at >= need {
            at += need;
            out.push(a + (b - a) * (at / seg));
            need = step;
        }
        need -= seg - at;
    }
    out
}

/// Marching-plane normals `n_k` (eq. 2) for evenly sampled path points.
///
/// The printed eq. (2) is garbled; it is read as the normalised difference between the mean
/// of the next `t` points and the mean of the previous `t` points:
///
/// ```text
/// n_k = normalize(mean(p_{k+1} ..= p_{k+t}) - mean(p_{k-t} ..= p_{k-1}))
/// ```
///
/// one-sided at the ends: near the start the previous mean runs over the points that exist
/// (`p_0` itself at `k = 0`), near the end the next mean likewise (`p_{N-1}` at the last
/// point). Where this difference vanishes (a path folding back on itself), the normal of the
/// nearest sample with a defined one is used, and `+x` for a path with a single point.
pub fn marching_normals(points: &[DVec3], t: usize) -> Vec<DVec3> {
    let n = points.len();
    let t = t.max(1);
    let mean = |r: std::ops::Range<usize>| {
        let len = r.len() as f64;
        points[r].iter().copied().sum::<DVec3>() / len
    };
    let mut out: Vec<Option<DVec3>> = (0..n)
        .map(|k| {
            let prev = if k == 0 {
                points[0]
            } else {
                mean(k.saturating_sub(t)..k)
            };
            let next = if k + 1 >= n {
                points[n - 1]
            } else {
                mean(k + 1..(k + 1 + t).min(n))
            };
            (next - prev).try_normalize()
        })
        .collect();
    // Fill gaps from the nearest defined normal (earlier ones first).
    for k in 1..n {
        if out[k].is_none() {
            out[k] = out[k - 1];
        }
    }
    for k in (0..n.saturating_sub(1)).rev() {
        if out[k].is_none() {
            out[k] = out[k + 1];
        }
    }
    out.into_iter().map(|v| v.unwrap_or(DVec3::X)).collect()
}

/// How the marching-plane normal `n_k` is estimated from the path points.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum NormalMode {
    /// Eq. (2) as read in [`marching_normals`]: next `t` points' mean minus previous `t`
    /// points' mean (the paper).
    Centered,
    /// `normalize(p_k - mean(p_{k-t} ..= p_{k-1}))`: only the points already marched over, so
    /// that the plane at the last section before the body stays perpendicular to the part
    /// rather than tilting towards where the path turns onto the body. Forward at `k = 0`.
    Backward,
}

/// Plane normals for `points` with the given mode (see [`NormalMode`]).
pub fn normals_with(points: &[DVec3], t: usize, mode: NormalMode) -> Vec<DVec3> {
    match mode {
        NormalMode::Centered => marching_normals(points, t),
        NormalMode::Backward => {
            let t = t.max(1);
            let central = marching_normals(points, t);
            (0..points.len())
                .map(|k| {
                    if k == 0 {
                        return central[0];
                    }
                    let lo = k.saturating_sub(t);
                    let prev = points[lo..k].iter().copied().sum::<DVec3>() / (k - lo) as f64;
                    (points[k] - prev).try_normalize().unwrap_or(central[k])
                })
                .collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_targets_and_the_farthest_vertex() {
        assert_eq!(far_targets(&[1.0, 4.0, 3.0], 0.75), [false, true, true]);
        assert_eq!(far_targets(&[1.0, 4.0], 0.0), [true, true]);
        let dist = [0.0, 2.0, f64::INFINITY, 2.0, 1.0];
        assert_eq!(
            farthest_vertex(&dist, VertexId::new(0)),
            Some(VertexId::new(1))
        );
        assert_eq!(farthest_vertex(&[0.0], VertexId::new(0)), None);
    }

    #[test]
    fn choose_target_takes_the_straightest_far_path_or_the_farthest_vertex() {
        // Vertices 0..5; feature points at 0 (the source), 1 (near), 2 (far, bent path),
        // 3 (far, straight path), 4 (unreachable).
        let dist = [0.0, 1.0, 4.0, 3.5, f64::INFINITY];
        let v = VertexId::new;
        let features = [v(0), v(1), v(2), v(3), v(4)];
        let straight =
            |n: usize| -> Vec<DVec3> { (0..=n).map(|k| DVec3::new(k as f64, 0.0, 0.0)).collect() };
        let mut traced = Vec::new();
        let mut path_to = |t: VertexId| {
            traced.push(t.to_usize());
            Some(match t.to_usize() {
                2 => vec![
                    DVec3::ZERO,
                    DVec3::new(2.0, 2.0, 0.0),
                    DVec3::new(4.0, 0.0, 0.0),
                ],
                k => straight(k),
            })
        };
        let options = TargetOptions::DEFAULT;
        let (c, path) = choose_target(&dist, &features, 0, &mut path_to, 0.5, &options);
        // The near feature point 1 is below 0.75 of the farthest (4.0); 4 is not reached.
        assert_eq!(traced, [1, 2, 3]);
        assert_eq!(c.target, Some(3));
        assert_eq!(c.target_vertex, Some(v(3)));
        assert_eq!(c.candidates.iter().map(|c| c.0).collect::<Vec<_>>(), [2, 3]);
        assert!(c.candidates[1].1 < c.candidates[0].1);
        assert_eq!(path, Some(straight(3)));
        // Alone on its component (nothing else reached): the farthest vertex, if asked for.
        let alone = [0.0, 1.0, 2.0];
        let (c, path) = choose_target(
            &alone,
            &[v(0)],
            0,
            |t| Some(straight(t.to_usize())),
            0.5,
            &options,
        );
        assert_eq!((c.target, c.target_vertex), (None, Some(v(2))));
        assert_eq!(path, Some(straight(2)));
        let (c, path) = choose_target(
            &alone,
            &[v(0)],
            0,
            |t| Some(straight(t.to_usize())),
            0.5,
            &TargetOptions::PAPER,
        );
        assert_eq!((c.target, c.target_vertex, path), (None, None, None));
    }

    #[test]
    fn straight_and_bent() {
        let line: Vec<DVec3> = (0..5).map(|i| DVec3::new(i as f64, 0.0, 0.0)).collect();
        assert_eq!(straightness(&line), 0.0);
        // An L: (0,0) (1,0) (2,0) (2,1) (2,2): the chord is the diagonal.
        let l = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, 2.0, 0.0),
        ];
        let h = 2f64.sqrt();
        let expected = (0.0 + 0.5 * h + h + 0.5 * h + 0.0) / 5.0;
        assert!((straightness(&l) - expected).abs() < 1e-12);
        assert!(straightness(&l) > straightness(&line));
    }

    #[test]
    fn resample_steps() {
        let p = [
            DVec3::ZERO,
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.5, 0.0),
        ];
        let r = resample(&p, 0.5);
        assert_eq!(r.len(), 6);
        for w in r.windows(2) {
            // Consecutive samples are `step` apart along the path (chords are shorter only
            // across the corner).
            assert!((w[1] - w[0]).length() <= 0.5 + 1e-12);
        }
        assert!((r[5] - DVec3::new(1.0, 1.5, 0.0)).length() < 1e-12);
        assert!((r[3] - DVec3::new(1.0, 0.5, 0.0)).length() < 1e-12);
        assert_eq!(resample(&p, 0.0), vec![DVec3::ZERO]);
        assert!(resample(&[], 1.0).is_empty());
    }

    #[test]
    fn normals_follow_the_path() {
        // A quarter circle: the normal at each interior point is close to the tangent.
        let pts: Vec<DVec3> = (0..=40)
            .map(|i| {
                let a = std::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
                DVec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let n = marching_normals(&pts, 3);
        assert_eq!(n.len(), pts.len());
        for (k, nk) in n.iter().enumerate() {
            let a = std::f64::consts::FRAC_PI_2 * k as f64 / 40.0;
            let tangent = DVec3::new(-a.sin(), a.cos(), 0.0);
            assert!((nk.length() - 1.0).abs() < 1e-12);
            assert!(nk.dot(tangent) > 0.99, "k {k}: {nk:?}");
        }
        // Ends are one-sided: along a line the first normal points forward.
        let line: Vec<DVec3> = (0..4).map(|i| DVec3::new(0.0, 0.0, i as f64)).collect();
        let n = marching_normals(&line, 3);
        assert!(n.iter().all(|v| (*v - DVec3::Z).length() < 1e-12));
        assert_eq!(marching_normals(&[DVec3::ONE], 3), vec![DVec3::X]);
        // Backward normals along a line are the line's direction too; at a corner they keep
        // the incoming direction.
        let n = normals_with(&line, 3, NormalMode::Backward);
        assert!(n.iter().all(|v| (*v - DVec3::Z).length() < 1e-12));
        let corner = [
            DVec3::ZERO,
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
        ];
        let b = normals_with(&corner, 3, NormalMode::Backward);
        let c = marching_normals(&corner, 3);
        assert!((b[2] - DVec3::X).length() < 1e-12);
        assert!(c[2].y > 0.5, "the centred normal turns early: {:?}", c[2]);
        // A repeated point does not give a NaN.
        let n = marching_normals(&[DVec3::ONE, DVec3::ONE], 3);
        assert!(n.iter().all(|v| v.is_finite()));
    }
}
