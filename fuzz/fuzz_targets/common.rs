//! What every mesh target does with its input: the lenient read (the default) and the strict
//! one; whatever parses is validated (the topology with non-manifold edges, the validation
//! report), and the lenient mesh also goes through the label post-processing the pipeline
//! runs on wild meshes (duplicate faces, crumbs over the objects joined at non-manifold edges),
//! with a labelling derived from the face indices.

use meshseg_mesh_core::io::{Format, ReadOptions, parse_mesh};
use meshseg_mesh_core::labels::{CrumbOptions, tidy};
use meshseg_mesh_core::{Topology, TopologyOptions};

pub fn check(data: &[u8], format: Format) {
    if let Ok((mesh, _)) = parse_mesh(data, format, &ReadOptions::DEFAULT) {
        let _ = meshseg_mesh_core::validate(&mesh);
        if let Ok(topo) = Topology::with_options(&mesh, TopologyOptions::LENIENT) {
            let mut labels: Vec<u32> = (0..mesh.num_faces() as u32).map(|f| f % 3).collect();
            let n = labels.iter().max().map_or(0, |m| m + 1);
            let opts = CrumbOptions::DEFAULT.with_min_fraction(0.3);
            let report = tidy(&mesh, &topo, &mut labels, n, &opts);
            assert!(labels.iter().all(|&l| l < report.num_labels.max(1)));
        }
    }
    if let Ok((mesh, _)) = parse_mesh(data, format, &ReadOptions::STRICT) {
        let _ = meshseg_mesh_core::validate(&mesh);
    }
}
