//! The global stages on a proxy ([`meshseg::proxy`]): a proxied segmentation finds the same
//! parts as the ground truth, its feature points are vertices of the full mesh, and no
//! benchmark development mesh is large enough to use the proxy.

use meshseg::mesh::{read_mesh, read_seg};
use meshseg::proxy::ProxyOptions;
use meshseg::{Extension, Params, global_stages, segment, segment_with_global};
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../fixtures/{name}"))
}

/// The default with a bound below the fixture's size, so that the fixture uses a proxy of
/// `target` faces.
fn proxied(target: usize) -> Params {
    let mut p = Params::DEFAULT;
    p.proxy = Some(ProxyOptions {
        max_faces: target,
        target_faces: target,
    });
    p
}

#[test]
fn a_proxied_segmentation_finds_the_ground_truths_parts() {
    for name in ["mug", "plier", "starfish"] {
        let mesh = read_mesh(fixture(&format!("{name}.off"))).unwrap();
        let truth = read_seg(fixture(&format!("{name}.seg")), Some(mesh.num_faces())).unwrap();
        let params = proxied(mesh.num_faces() / 3);
        let topo = meshseg::segment::topology(&mesh).unwrap();
        let global = global_stages(&mesh, &topo, &params).unwrap();
        let proxy_faces = global.proxy_faces.expect("the mesh is above the bound");
        assert!(
            proxy_faces < mesh.num_faces() / 2,
            "{name}: {proxy_faces} faces"
        );
        // Feature points are the full mesh's vertices, at their positions; targets too.
        for f in &global.features {
            assert_eq!(mesh.position(f.vertex), f.position, "{name}");
        }
        let targets = global.targets.as_ref().expect("chosen on the proxy");
        assert_eq!(targets.len(), global.features.len());
        for t in targets {
            if let Some(v) = t.target_vertex {
                assert!(v.to_usize() < mesh.num_vertices(), "{name}");
            }
            if let Some(j) = t.target {
                assert_eq!(t.target_vertex, Some(global.features[j].vertex), "{name}");
            }
        }
        let seg = segment_with_global(&mesh, &topo, &global, &params).unwrap();
        assert_eq!(seg, segment(&mesh, &params).unwrap(), "{name}");
        let e = meshseg_benchmark_eval::rand_index(&seg.labels, &truth).unwrap();
        eprintln!("{name}: proxy of {proxy_faces} faces, RI error {e:.4}");
        assert!(e < 0.05, "{name}: RI error {e:.4} on a proxy");
    }
}

#[test]
fn below_the_bound_or_switched_off_the_full_mesh_is_used() {
    let mesh = read_mesh(fixture("mug.off")).unwrap();
    let topo = meshseg::segment::topology(&mesh).unwrap();
    let off = Params::DEFAULT.without(Extension::Proxy);
    assert_eq!(off.proxy, None);
    let big = proxied(mesh.num_faces() / 3);
    for p in [Params::DEFAULT, big.clone().without(Extension::Proxy)] {
        let g = global_stages(&mesh, &topo, &p).unwrap();
        assert_eq!((g.proxy_faces, g.targets.is_none()), (None, true));
    }
    // Switching the proxy off gives the full-mesh segmentation.
    assert_eq!(
        segment(&mesh, &Params::DEFAULT).unwrap(),
        segment(&mesh, &big.without(Extension::Proxy)).unwrap()
    );
}

#[test]
fn no_benchmark_development_mesh_uses_the_proxy() {
    let Some(dir) = test_meshes::psb_or_skip("no_benchmark_development_mesh_uses_the_proxy") else {
        return;
    };
    let off = [dir.join("off"), dir.join("data/off")]
        .into_iter()
        .find(|d| d.is_dir())
        .expect("psb_or_skip found an off folder");
    let bound = ProxyOptions::DEFAULT;
    let mut largest = (0, String::new());
    let mut count = 0;
    for entry in std::fs::read_dir(&off).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "off") {
            continue;
        }
        let mesh = read_mesh(&path).unwrap();
        count += 1;
        if mesh.num_faces() > largest.0 {
            largest = (mesh.num_faces(), path.display().to_string());
        }
    }
    assert!(count > 0, "no mesh in {}", off.display());
    eprintln!(
        "{count} meshes, the largest {} with {} faces",
        largest.1, largest.0
    );
    assert!(
        !bound.applies(largest.0),
        "{} has {} faces, above the proxy's bound {}",
        largest.1,
        largest.0,
        bound.max_faces
    );
}
