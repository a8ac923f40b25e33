//! Segments a mesh with `meshseg::segment` and prints each segment's share of the area.
//!
//! `cargo run --release -p meshseg --example segment_mug [MESH]` (default: the mug fixture).

use std::error::Error;

fn main() -> Result<(), Box<dyn Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/mug.off").to_owned()
    });
    let mesh = meshseg::mesh::read_mesh(&path)?;
    let seg = meshseg::segment(&mesh, &meshseg::Params::DEFAULT)?;
    let face_area = mesh.face_areas();
    let mut area = vec![0.0; seg.num_labels as usize];
    for (f, &l) in seg.labels.iter().enumerate() {
        area[l as usize] += face_area[f];
    }
    println!(
        "{path}: {} faces, {} feature points, {} segments",
        mesh.num_faces(),
        seg.features.len(),
        seg.num_labels
    );
    for (l, a) in area.iter().enumerate() {
        let what = if l == 0 { " (body)" } else { "" };
        println!(
            "segment {l}{what}: {:.1} % of the area",
            100.0 * a / seg.area
        );
    }
    Ok(())
}
