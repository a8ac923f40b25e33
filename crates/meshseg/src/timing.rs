//! Where a segmentation's time went: the wall seconds of each step of
//! [`crate::segment`](mod@crate::segment) ([`StageTimes`], kept in
//! [`crate::Segmentation::times`]).
//!
//! The times are measured with [`std::time::Instant`] around the stage calls of the pipeline;
//! they describe one run on one machine and vary from run to run. They are therefore **not**
//! part of what a segmentation is: [`StageTimes`] compares equal to any other (two
//! segmentations of the same input are equal whatever their times), the labels never depend
//! on them, and the reports that print them (`meshseg segment --json` and `--explain`) put
//! them under a key of their own (`timings`), apart from the deterministic fields.
//!
//! The stages, in pipeline order:
//!
//! | field | what |
//! |---|---|
//! | `topology` | the mesh's [`meshseg_mesh_core::Topology`] ([`crate::segment()`] only; 0 when given) |
//! | `sheets` | the split into manifold sheets ([`meshseg_mesh_core::sheets`]) and the split mesh's topology, the extent check |
//! | `features` | the global stages: feature points (on a proxy for a large mesh) ([`crate::global_stages`]) |
//! | `solver` | the fast-marching solver's set-up ([`meshseg_geodesic::FmmSolver::new`]) |
//! | `global` | the global stages and the solver's set-up together (they run side by side, so this can be less than their sum) |
//! | `handles` | the handles found from the topology and cut ([`crate::segment::find_handles`]) |
//! | `creases` | the pieces closed loops of concave creases cut off ([`crate::segment::find_creases`]) |
//! | `marches` | per feature point, in parallel: the distance field, the paths and the target, the marches and cuts of the §3.6 loop, the outer parts ([`crate::march_feature`]) |
//! | `marches_summed` | the same per-feature work summed over the feature points (what it would take on one thread) |
//! | `labels` | the label rules, the crease parts, the axis marches and the boundary refinement ([`crate::assign_labels`]) |
//! | `tidy` | the labels back on the given mesh's faces, crumbs merged |
//! | `tree` | the part tree |
//! | `total` | the whole call |

use std::time::Instant;

/// The wall seconds of each stage of one segmentation (module docs). Compares equal to any
/// other `StageTimes`: times are not part of a result.
#[derive(Copy, Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct StageTimes {
    /// The mesh's topology (0 when it was given).
    pub topology: f64,
    /// The sheets: split, split mesh's topology, extent check.
    pub sheets: f64,
    /// The global stages (feature points).
    pub features: f64,
    /// The fast-marching solver's set-up.
    pub solver: f64,
    /// The global stages and the solver's set-up, side by side.
    pub global: f64,
    /// The handles.
    pub handles: f64,
    /// The crease-loop parts.
    pub creases: f64,
    /// The per-feature marches, in parallel (wall time of the whole stage).
    pub marches: f64,
    /// The per-feature marches, summed over the feature points.
    pub marches_summed: f64,
    /// The labels (rules, crease parts, axis marches, refinement).
    pub labels: f64,
    /// Labels on the given mesh, crumbs merged.
    pub tidy: f64,
    /// The part tree.
    pub tree: f64,
    /// The whole segmentation.
    pub total: f64,
}

impl PartialEq for StageTimes {
    /// Always `true`: times describe a run, not its result (module docs).
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl StageTimes {
    /// The stages as `(name, seconds)` in pipeline order, `total` last.
    pub fn stages(&self) -> [(&'static str, f64); 13] {
        [
            ("topology", self.topology),
            ("sheets", self.sheets),
            ("features", self.features),
            ("solver", self.solver),
            ("global", self.global),
            ("handles", self.handles),
            ("creases", self.creases),
            ("marches", self.marches),
            ("marches_summed", self.marches_summed),
            ("labels", self.labels),
            ("tidy", self.tidy),
            ("tree", self.tree),
            ("total", self.total),
        ]
    }
}

/// `f()` and the wall seconds it took.
pub(crate) fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let out = f();
    (out, t.elapsed().as_secs_f64())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_never_make_two_results_differ() {
        let a = StageTimes {
            total: 1.0,
            ..StageTimes::default()
        };
        assert_eq!(a, StageTimes::default());
        assert_eq!(a.stages().last(), Some(&("total", 1.0)));
        assert_eq!(a.stages()[0], ("topology", 0.0));
    }
}
