//! Per-stage timings and counts of the feature stage on one mesh:
//! `cargo run --release -p meshseg-mds-features --example stages -- MESH.off [paper]`.

use std::time::Instant;

use meshseg_mds_features::{FeatureOptions, coarse_points, embed, filter, landmark_fields};
use meshseg_mesh_core::{Topology, read_mesh};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: stages MESH [paper]")?;
    let o = match args.next().as_deref() {
        Some("paper") => FeatureOptions::PAPER,
        _ => FeatureOptions::DEFAULT,
    };
    let mesh = read_mesh(&path)?;
    let topo = Topology::new(&mesh)?;
    let t = Instant::now();
    let fields = landmark_fields(&mesh, &topo, &o);
    let t1 = t.elapsed();
    let emb = embed(&fields, o.mds_dimension);
    let t2 = t.elapsed();
    let coarse = coarse_points(&fields, &emb);
    let t3 = t.elapsed();
    let points = filter(&mesh, &topo, &fields, &coarse, &o);
    let t4 = t.elapsed();
    println!(
        "{path}: {} vertices, {} components; fields {:?}, mds {:?}, hull {:?}, filter {:?}",
        mesh.num_vertices(),
        fields.components.len(),
        t1,
        t2 - t1,
        t3 - t2,
        t4 - t3
    );
    for e in &emb.components {
        println!("component {}: eigenvalues {:?}", e.component, e.eigenvalues);
    }
    println!("{} coarse points, {} features", coarse.len(), points.len());
    if std::env::var_os("VERBOSE").is_some() {
        for (c, pts) in fields.components.iter().zip(&coarse.components) {
            let r = meshseg_mds_features::filter_radius(c.area, &o);
            println!(
                "component {}: area {:.4}, radius {:.4}",
                c.component, c.area, r
            );
            for v in pts {
                let i = c.local(*v).unwrap_or(0);
                // Steepest ascent, as the filter's snapping does.
                let mut cur = i;
                loop {
                    let mut best = cur;
                    for &w in topo.vertex_neighbors(c.vertices[cur]) {
                        if let Some(lw) = c.local(meshseg_mesh_core::VertexId(w)) {
                            if c.mean_distance[lw] > c.mean_distance[best] {
                                best = lw;
                            }
                        }
                    }
                    if best == cur {
                        break;
                    }
                    cur = best;
                }
                println!(
                    "  coarse {v} at {:?} score {:.4} climbs to {} at {:?} score {:.4}",
                    mesh.position(*v),
                    c.mean_distance[i],
                    c.vertices[cur],
                    mesh.position(c.vertices[cur]),
                    c.mean_distance[cur]
                );
            }
        }
    }
    for p in &points {
        println!(
            "  {} score {:.4} protrusion {:.3} from {}",
            p.vertex, p.score, p.protrusion, p.coarse
        );
    }
    Ok(())
}
