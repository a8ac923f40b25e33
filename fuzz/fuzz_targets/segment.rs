#![no_main]
//! Fuzzes the whole pipeline: the first byte picks a reader (OFF, OBJ, PLY or STL), the rest
//! is the file; a mesh the lenient reader accepts with at most `MAX_FACES` faces and
//! `MAX_VERTICES` vertices (the size budget that keeps one run to milliseconds) is segmented
//! with the default and the paper presets (`meshseg::segment`). A segmentation may fail with
//! an error (no face, a feature stage that finds nothing), never panic; when it succeeds it
//! has one label per face, each below its label count, and the same labels a second time.

use libfuzzer_sys::fuzz_target;
use meshseg::mesh::io::{Format, ReadOptions, parse_mesh};
use meshseg::{Params, segment};

const MAX_FACES: usize = 400;
const MAX_VERTICES: usize = 400;

fuzz_target!(|data: &[u8]| {
    let Some((&which, file)) = data.split_first() else {
        return;
    };
    let format = [Format::Off, Format::Obj, Format::Ply, Format::Stl][usize::from(which % 4)];
    let Ok((mesh, _)) = parse_mesh(file, format, &ReadOptions::DEFAULT) else {
        return;
    };
    if mesh.num_faces() > MAX_FACES || mesh.num_vertices() > MAX_VERTICES {
        return;
    }
    for params in [Params::DEFAULT, Params::PAPER] {
        if let Ok(seg) = segment(&mesh, &params) {
            assert_eq!(seg.labels.len(), mesh.num_faces());
            assert!(seg.labels.iter().all(|&l| l < seg.num_labels));
            let again = segment(&mesh, &params).expect("the same mesh segments again");
            assert_eq!(again.labels, seg.labels);
        }
    }
});
