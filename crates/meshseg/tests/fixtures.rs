//! The fixtures' ground truths: every fixture's segmentation has a Rand Index error under
//! 0.05 against its `.seg`, in every pose, tessellation and with noise.

use meshseg::mesh::{read_mesh, read_seg};
use meshseg::{Params, segment};
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

fn ri_error(name: &str, params: &Params) -> (f64, u32) {
    let dir = fixtures();
    let mesh = read_mesh(dir.join(format!("{name}.off"))).unwrap();
    let truth = read_seg(dir.join(format!("{name}.seg")), Some(mesh.num_faces())).unwrap();
    let seg = segment(&mesh, params).unwrap();
    let ri = benchmark_eval::rand_index(&seg.labels, &truth).unwrap();
    (ri, seg.num_labels)
}

#[test]
fn fixtures_match_their_ground_truth() {
    let mut bad = Vec::new();
    for shape in ["starfish", "stick", "mug", "plier"] {
        for variant in ["", "-pose", "-noise", "-coarse", "-fine"] {
            let name = format!("{shape}{variant}");
            let (e, n) = ri_error(&name, &Params::DEFAULT);
            eprintln!("{name:16} RI error {e:.4} labels {n}");
            if e >= 0.05 {
                bad.push(name);
            }
        }
    }
    assert!(bad.is_empty(), "RI error >= 0.05 on {bad:?}");
}
