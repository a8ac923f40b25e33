//! No parser panics on any input: random bytes and mutated valid files for every format.
//! (Errors are fine; what is checked is that parsing returns.)

use meshseg_mesh_core::TriMesh;
use meshseg_mesh_core::io::{
    Format, ReadOptions, parse_mesh, write_glb, write_gltf, write_obj, write_off, write_ply,
    write_stl,
};
use meshseg_mesh_core::seg::parse_seg;
use proptest::prelude::*;

fn sample() -> TriMesh {
    TriMesh::from_arrays(
        &[
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ],
        &[
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ],
    )
    .unwrap()
}

const LABELS: [u32; 8] = [0, 1, 1, 2, 2, 0, 3, 3];

const ASCII_PLY: &[u8] = b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 1\n";

const ASCII_STL: &[u8] = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";

/// A valid file of each format.
fn seeds() -> Vec<(Format, Vec<u8>)> {
    let m = sample();
    let mut out = Vec::new();
    let mut push = |f: Format, w: &dyn Fn(&mut Vec<u8>)| {
        let mut b = Vec::new();
        w(&mut b);
        out.push((f, b));
    };
    push(Format::Off, &|b| write_off(b, &m).unwrap());
    push(Format::Obj, &|b| write_obj(b, &m, Some(&LABELS)).unwrap());
    push(Format::Ply, &|b| write_ply(b, &m, Some(&LABELS)).unwrap());
    push(Format::Ply, &|b| b.extend_from_slice(ASCII_PLY));
    push(Format::Stl, &|b| write_stl(b, &m).unwrap());
    push(Format::Stl, &|b| b.extend_from_slice(ASCII_STL));
    push(Format::Glb, &|b| write_glb(b, &m, Some(&LABELS)).unwrap());
    push(Format::Gltf, &|b| write_gltf(b, &m, None).unwrap());
    out
}

/// The files of `fixtures/wild/` (each loads only leniently).
/// The small files of `fixtures/wild/` (the hand-made ones; the generated meshes of issue 26
/// are larger than 16 KB).
fn wild() -> Vec<(Format, Vec<u8>)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/wild");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.metadata().unwrap().len() <= 16 * 1024)
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|p| (Format::from_path(&p).unwrap(), std::fs::read(&p).unwrap()))
        .collect()
}

#[derive(Debug, Clone)]
enum Mutation {
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Truncate(usize),
    /// Replace a byte by an ASCII digit or sign (keeps text formats parseable longer).
    Digit(usize, u8),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1u8..=255).prop_map(|(i, x)| Mutation::Flip(i, x)),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(i, v)| Mutation::Insert(i, v)),
        (any::<usize>(), 1usize..16).prop_map(|(i, n)| Mutation::Delete(i, n)),
        any::<usize>().prop_map(Mutation::Truncate),
        (
            any::<usize>(),
            prop::sample::select(b"0123456789-+.e9".to_vec())
        )
            .prop_map(|(i, c)| Mutation::Digit(i, c)),
    ]
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    let n = bytes.len();
    match m {
        Mutation::Flip(i, x) => bytes[i % n] ^= x,
        Mutation::Insert(i, v) => {
            let at = i % (n + 1);
            bytes.splice(at..at, v.iter().copied());
        }
        Mutation::Delete(i, k) => {
            let at = i % n;
            bytes.drain(at..(at + k).min(n));
        }
        Mutation::Truncate(i) => bytes.truncate(i % n),
        Mutation::Digit(i, c) => bytes[i % n] = *c,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        for f in Format::ALL {
            let _ = parse_mesh(&bytes, f, &ReadOptions::DEFAULT);
        }
        let _ = parse_seg(&bytes, Some(3));
    }

    #[test]
    fn mutated_files_never_panic(
        seed in 0usize..8,
        muts in prop::collection::vec(mutation(), 1..6),
    ) {
        let (format, mut bytes) = seeds().swap_remove(seed);
        for m in &muts {
            apply(&mut bytes, m);
        }
        let _ = parse_mesh(&bytes, format, &ReadOptions::DEFAULT);
    }

    #[test]
    fn mutated_wild_files_never_panic_in_any_reader(
        seed in 0usize..64,
        muts in prop::collection::vec(mutation(), 1..6),
    ) {
        let mut w = wild();
        let (_, mut bytes) = w.swap_remove(seed % w.len());
        for m in &muts {
            apply(&mut bytes, m);
        }
        for f in Format::ALL {
            for o in [ReadOptions::DEFAULT, ReadOptions::STRICT] {
                let _ = parse_mesh(&bytes, f, &o);
            }
        }
    }
}

#[test]
fn wild_seeds_load() {
    let w = wild();
    assert!(w.len() >= 8, "{} small wild files", w.len());
    // Their warnings are checked against the fixtures' README (xtask/tests/fixtures.rs).
    for (f, b) in w {
        parse_mesh(&b, f, &ReadOptions::DEFAULT).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}

#[test]
fn seeds_are_valid() {
    // The mutation test starts from files that parse.
    for (f, b) in seeds() {
        parse_mesh(&b, f, &ReadOptions::DEFAULT).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}
