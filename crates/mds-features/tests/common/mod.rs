//! Synthetic test meshes (from `test-meshes`): an icosphere, optionally pushed out along a few
//! directions into arms.
#![allow(dead_code)] // Each test file uses a different subset.

use meshseg_mesh_core::DVec3;

#[allow(unused_imports)]
pub use test_meshes::{concat, star_directions, starfish};

/// A unit icosphere with `level` subdivisions (`10 * 4^level + 2` vertices), as positions and
/// faces.
pub fn icosphere(level: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    test_meshes::icosphere(level as usize).into_parts()
}
