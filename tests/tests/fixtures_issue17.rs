//! The fixtures of issue 17 (parts without tips, sharp concave creases): RI error against
//! their ground truth under 0.05 for shaft, goblet, vase and plate. The coarse vase and the
//! chair do not meet the targets (0.08 and 0.05; `docs/tuning-log.md`).
//!
//! Measured with `Params::DEFAULT` when the issue was done (`cargo test -p meshseg-tests --test
//! fixtures_issue17 -- --nocapture` prints the values of the fixtures tested):
//!
//! | fixture | default | without `axis-march` | paper |
//! |---|---:|---:|---:|
//! | shaft | 0.0100 | 0.0100 | 0.6792 |
//! | goblet | 0.0060 | 0.1213 | 0.4982 |
//! | vase | 0.0447 | 0.0447 | 0.4477 |
//! | vase-coarse | 0.1759 | 0.1759 | 0.5680 |
//! | plate | 0.0112 | 0.0112 | 0.1931 |
//! | chair | 0.0711 | 0.0711 | 0.2494 |

use meshseg::mesh::{read_mesh, read_seg};
use meshseg::{Extension, Params, segment};
use std::path::PathBuf;

fn ri_error(name: &str, params: &Params) -> (f64, u32) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fixtures");
    let mesh = read_mesh(dir.join(format!("{name}.off"))).unwrap();
    let truth = read_seg(dir.join(format!("{name}.seg")), Some(mesh.num_faces())).unwrap();
    let seg = segment(&mesh, params).unwrap();
    let ri = meshseg_benchmark_eval::rand_index(&seg.labels, &truth).unwrap();
    eprintln!("{name:12} RI error {ri:.4} labels {}", seg.num_labels);
    (ri, seg.num_labels)
}

#[test]
fn shaft_goblet_vase_and_plate_match_their_ground_truth() {
    let bad: Vec<(&str, f64)> = ["shaft", "goblet", "vase", "plate"]
        .into_iter()
        .map(|n| (n, ri_error(n, &Params::DEFAULT).0))
        .filter(|&(_, e)| e >= 0.05)
        .collect();
    assert!(bad.is_empty(), "RI error >= 0.05 on {bad:?}");
}

/// The goblet's bowl and stem are one feature point's part (cut from the foot at the stem's
/// foot); only the axis march splits them where the section steps.
#[test]
fn the_axis_march_splits_the_goblets_stem_from_its_bowl() {
    let (with, n) = ri_error("goblet", &Params::DEFAULT);
    let (without, m) = ri_error("goblet", &Params::DEFAULT.without(Extension::AxisMarch));
    assert_eq!(
        (n, m),
        (3, 2),
        "bowl, stem and foot with it; two parts without"
    );
    assert!(
        with < 0.05 && without > 0.1,
        "{with:.4} against {without:.4}"
    );
}
