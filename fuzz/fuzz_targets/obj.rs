#![no_main]
//! Fuzzes the obj reader (lenient and strict); whatever parses is also validated and its labels
//! tidied (see `common.rs`).

use libfuzzer_sys::fuzz_target;
use meshseg_mesh_core::io::Format;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::check(data, Format::Obj));
