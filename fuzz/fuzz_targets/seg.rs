#![no_main]
//! Fuzzes the `.seg` label parser.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = meshseg_mesh_core::seg::parse_seg(data, None);
    let _ = meshseg_mesh_core::seg::parse_seg(data, Some(8));
});
