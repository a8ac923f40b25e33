#![no_main]
//! Fuzzes the off reader; whatever parses is also validated (topology, validation report).

use libfuzzer_sys::fuzz_target;
use mesh_core::io::{Format, ReadOptions, parse_mesh};

fuzz_target!(|data: &[u8]| {
    if let Ok((mesh, _)) = parse_mesh(data, Format::Off, &ReadOptions::DEFAULT) {
        let _ = mesh_core::validate(&mesh);
    }
});
