//! Marching along a path (§3.3–3.5): a plane at every sample, its cross-section, the areas,
//! `R_k` and the boundary.
//!
//! One file a job:
//! - `options.rs`: [`MarchOptions`], [`CircleNormals`] and the sampling step of §4
//!   ([`marching_step`]).
//! - `marcher.rs`: the march itself ([`Marcher`]).
//! - `result.rs`: what it returns ([`March`], its [`Sample`]s, why it found no boundary:
//!   [`Skip`]).
//! - `tip.rs`: the plane normals from the geodesic circles at blunt tips ([`CircleNormals`]).
//! - `locate.rs`: the face and vertex a path point lies on ([`locate`]).
//!
//! The point-to-triangle distance they use is [`meshseg_mesh_core::geometry::point_triangle_distance`],
//! re-exported here.

mod locate;
mod marcher;
mod options;
mod result;
mod tip;

pub use locate::locate;
pub use marcher::Marcher;
pub use meshseg_mesh_core::geometry::point_triangle_distance;
pub use options::{CircleNormals, MarchOptions, marching_step};
pub use result::{March, Sample, Skip};
