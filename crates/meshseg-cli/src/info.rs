//! `meshseg info`.

use std::path::PathBuf;

use anyhow::Result;
use meshseg::mesh::io::{ReadOptions, read_mesh_with};
use meshseg::mesh::{Issue, Severity, ValidationOptions, validate_with};
use serde_json::json;

/// Arguments of `meshseg info`.
#[derive(clap::Args)]
pub struct Args {
    /// The mesh file (off, obj, ply, stl, gltf, glb).
    mesh: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// List at most this many issues of each kind (text output; JSON lists them all).
    #[arg(long, default_value_t = 5)]
    max_issues: usize,
    /// Refuse files with harmless deviations that are otherwise read with a warning (see
    /// `meshseg info`), and keep the vertices as written: OFF and PLY unwelded, STL, OBJ and
    /// glTF with exact copies merged only (no near-coincident vertices).
    #[arg(long)]
    strict: bool,
}

fn kind(i: &Issue) -> &'static str {
    match i {
        Issue::DegenerateFace { .. } => "degenerate_face",
        Issue::DuplicateFace { .. } => "duplicate_face",
        Issue::NonManifoldEdge { .. } => "non_manifold_edge",
        Issue::InconsistentOrientation { .. } => "inconsistent_orientation",
        Issue::Boundary { .. } => "boundary",
        Issue::Components { .. } => "components",
        Issue::IsolatedVertices { .. } => "isolated_vertices",
        _ => "other",
    }
}

fn severity(s: Severity) -> &'static str {
    match s {
        Severity::Info => "info",
        Severity::Warning => "warning",
        Severity::Error => "error",
    }
}

pub fn run(args: Args) -> Result<()> {
    let (mesh, read) = read_mesh_with(&args.mesh, &ReadOptions::DEFAULT.with_strict(args.strict))?;
    // `info` describes the mesh as it is: non-manifold edges are reported, not refused.
    let report = validate_with(&mesh, &ValidationOptions::LENIENT);
    let bb = mesh.bounding_box();
    let merged = read.weld.map_or(0, |w| w.merged);
    if args.json {
        let issues: Vec<_> = report
            .issues
            .iter()
            .map(|i| {
                let mut v = match i {
                    Issue::DegenerateFace { face, area } => json!({"face": face.0, "area": area}),
                    Issue::DuplicateFace { face, first } => {
                        json!({"face": face.0, "first": first.0})
                    }
                    Issue::NonManifoldEdge { vertices, faces } => json!({
                        "vertices": [vertices[0].0, vertices[1].0],
                        "faces": faces.iter().map(|f| f.0).collect::<Vec<_>>(),
                    }),
                    Issue::InconsistentOrientation { edge, faces } => {
                        json!({"edge": edge.0, "faces": [faces[0].0, faces[1].0]})
                    }
                    Issue::Boundary { edges, loops } => json!({"edges": edges, "loops": loops}),
                    Issue::Components { count } | Issue::IsolatedVertices { count } => {
                        json!({"count": count})
                    }
                    _ => json!({}),
                };
                v["kind"] = kind(i).into();
                v["severity"] = severity(i.severity()).into();
                v["message"] = i.to_string().into();
                v
            })
            .collect();
        let read_warnings: Vec<_> = read
            .warnings
            .iter()
            .map(|w| {
                json!({
                    "kind": w.kind.name(),
                    "count": w.count,
                    "first_line": w.first_line,
                    "first_face": w.first_face,
                    "message": w.to_string(),
                })
            })
            .collect();
        let v = json!({
            "mesh": args.mesh.display().to_string(),
            "format": read.format.to_string(),
            "vertices": mesh.num_vertices(),
            "faces": mesh.num_faces(),
            "polygons_in_file": read.polygons,
            "welded_vertices": merged,
            "edges": report.num_edges,
            "area": mesh.total_area(),
            "bbox": {"min": bb.min.to_array(), "max": bb.max.to_array()},
            "components": report.components,
            "boundary_edges": report.boundary_edges,
            "boundary_loops": report.boundary_loops,
            "closed": report.is_closed(),
            "edge_manifold": report.is_edge_manifold(),
            "non_manifold_edges": report.non_manifold_edges(),
            "inconsistently_oriented_edges": report.inconsistent_edges(),
            "degenerate_faces": report.degenerate_faces().len(),
            "duplicate_faces": report.duplicate_faces(),
            "euler_characteristic": report.euler_characteristic,
            "issues": issues,
            "read_warnings": read_warnings,
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!("mesh:          {} ({})", args.mesh.display(), read.format);
    println!("vertices:      {}", mesh.num_vertices());
    println!(
        "faces:         {} (from {} polygons in the file)",
        mesh.num_faces(),
        read.polygons
    );
    if merged > 0 {
        println!("welded:        {merged} coincident vertices merged");
    }
    println!("edges:         {}", report.num_edges);
    println!("area:          {}", mesh.total_area());
    println!(
        "bbox:          [{}, {}, {}] .. [{}, {}, {}]",
        bb.min.x, bb.min.y, bb.min.z, bb.max.x, bb.max.y, bb.max.z
    );
    println!("components:    {}", report.components);
    println!(
        "boundary:      {} edges in {} loops{}",
        report.boundary_edges,
        report.boundary_loops,
        if report.is_closed() { " (closed)" } else { "" }
    );
    println!(
        "manifold:      {}",
        if report.is_edge_manifold() {
            "edge-manifold".to_string()
        } else {
            format!(
                "{} non-manifold edges (segmented as the manifold sheets they join, one object \
                 for the crumbs rule)",
                report.non_manifold_edges()
            )
        }
    );
    println!(
        "orientation:   {}",
        match report.inconsistent_edges() {
            0 => "consistent".to_string(),
            n => format!("{n} inconsistently oriented edges"),
        }
    );
    println!("degenerate:    {} faces", report.degenerate_faces().len());
    println!(
        "duplicates:    {} faces{}",
        report.duplicate_faces(),
        if report.duplicate_faces() > 0 {
            " (segmented without them; each takes its twin's label)"
        } else {
            ""
        }
    );
    println!("euler char.:   {}", report.euler_characteristic);
    for w in &read.warnings {
        println!("read warning:  {w}");
    }
    let mut shown: std::collections::BTreeMap<&str, usize> = Default::default();
    let mut header = false;
    for i in report
        .issues
        .iter()
        .filter(|i| i.severity() > Severity::Info)
    {
        let n = shown.entry(kind(i)).or_default();
        *n += 1;
        if *n > args.max_issues {
            continue;
        }
        if !header {
            println!("issues:");
            header = true;
        }
        println!("  {}: {i}", severity(i.severity()));
    }
    for (k, n) in shown {
        if n > args.max_issues {
            println!("  ... and {} more {k} issues", n - args.max_issues);
        }
    }
    Ok(())
}
