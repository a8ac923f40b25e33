//! glTF 2.0 (`.gltf` and `.glb`): read with the `gltf` crate, written as JSON with
//! `serde_json`.
//!
//! **Reading.** `gltf` parses and validates the document (JSON or GLB container) and gives the
//! scene graph and node transforms. Every triangle primitive (modes `TRIANGLES`,
//! `TRIANGLE_STRIP`, `TRIANGLE_FAN`; points and lines are skipped) of every node of the default
//! scene (the first scene when none is marked default; all root nodes when there is no scene)
//! is appended in depth-first node order, with the node's world transform applied to its
//! positions (a mirroring transform also flips the winding, so outward stays outward). Buffers
//! come from the GLB binary chunk, base64 `data:` URIs, or files next to the `.gltf`. Accessors
//! are read here rather than through `gltf`'s reader, after checking that every byte they
//! address exists, so a lying accessor is an error naming it instead of a panic. Sparse and
//! quantised (non-`FLOAT`) position accessors are rejected with a clear error.
//!
//! **Writing.** One node, one mesh and one material per segment label (ascending), each mesh
//! holding its label's faces in face order and the vertices they use (ascending id), with
//! `f32` positions (glTF's only unquantised position type) and `u32` indices; the material's
//! `baseColorFactor` is the label's palette colour in linear light
//! ([`crate::palette::label_color_linear`]). Without labels there is one node with every vertex
//! and face in order, so a write-read round trip gives the same mesh (up to `f32` rounding of
//! the coordinates).

use std::collections::BTreeMap;
use std::io::{self, Write};
use std::path::Path;

use base64::Engine as _;
use glam::{DMat4, DVec3};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::Mode;
use serde_json::json;

use crate::error::MeshError;
use crate::io::Parsed;
use crate::mesh::TriMesh;
use crate::palette::label_color_linear;

fn gerr(message: impl Into<String>) -> MeshError {
    MeshError::Gltf {
        message: message.into(),
    }
}

/// Parses a glTF or GLB file's bytes. `base` is the folder that relative buffer URIs are
/// resolved against (`None`: external buffers are an error).
///
/// # Errors
/// [`MeshError::Gltf`] naming the JSON element at fault.
pub fn parse_gltf(bytes: &[u8], base: Option<&Path>) -> Result<TriMesh, MeshError> {
    parse_gltf_counted(bytes, base).map(|p| p.mesh)
}

fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%'
            && i + 2 < b.len()
            && let Some(v) = std::str::from_utf8(&b[i + 1..i + 3])
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok())
        {
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn load_buffers(
    doc: &gltf::Document,
    blob: Option<Vec<u8>>,
    base: Option<&Path>,
) -> Result<Vec<Vec<u8>>, MeshError> {
    let mut blob = blob;
    let mut out = Vec::new();
    for b in doc.buffers() {
        let i = b.index();
        let data = match b.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                gerr(format!("buffers[{i}] refers to a missing GLB binary chunk"))
            })?,
            gltf::buffer::Source::Uri(uri) => {
                if let Some(rest) = uri.strip_prefix("data:") {
                    let (meta, payload) = rest
                        .split_once(',')
                        .ok_or_else(|| gerr(format!("buffers[{i}]: malformed data URI")))?;
                    if !meta.ends_with(";base64") {
                        return Err(gerr(format!(
                            "buffers[{i}]: data URI is not base64-encoded"
                        )));
                    }
                    base64::engine::general_purpose::STANDARD
                        .decode(payload)
                        .map_err(|e| gerr(format!("buffers[{i}]: bad base64 data: {e}")))?
                } else {
                    let Some(dir) = base else {
                        return Err(gerr(format!(
                            "buffers[{i}] is the external file {uri:?}, which cannot be read from memory"
                        )));
                    };
                    let p = dir.join(percent_decode(uri));
                    std::fs::read(&p).map_err(|e| {
                        gerr(format!("buffers[{i}]: cannot read {}: {e}", p.display()))
                    })?
                }
            }
        };
        if data.len() < b.length() {
            return Err(gerr(format!(
                "buffers[{i}] has {} bytes but declares byteLength {}",
                data.len(),
                b.length()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

/// The bytes an accessor addresses, with their stride, after checking they exist.
fn accessor_bytes<'a>(
    acc: &gltf::Accessor<'_>,
    buffers: &'a [Vec<u8>],
    elem: usize,
) -> Result<(&'a [u8], usize), MeshError> {
    let ai = acc.index();
    if acc.sparse().is_some() {
        return Err(gerr(format!(
            "accessors[{ai}] is sparse, which is not supported"
        )));
    }
    let Some(view) = acc.view() else {
        return Err(gerr(format!("accessors[{ai}] has no bufferView")));
    };
    let data = buffers
        .get(view.buffer().index())
        .ok_or_else(|| gerr(format!("accessors[{ai}]: missing buffer")))?;
    let vi = view.index();
    let view_end = view.offset().checked_add(view.length());
    let Some(vbytes) = view_end.and_then(|e| data.get(view.offset()..e)) else {
        return Err(gerr(format!(
            "bufferViews[{vi}] (offset {}, length {}) runs past its buffer ({} bytes)",
            view.offset(),
            view.length(),
            data.len()
        )));
    };
    let stride = view.stride().unwrap_or(elem);
    if stride < elem {
        return Err(gerr(format!(
            "bufferViews[{vi}] has byteStride {stride}, smaller than accessors[{ai}]'s element ({elem} bytes)"
        )));
    }
    let count = acc.count();
    if count == 0 {
        return Ok((&[], stride));
    }
    let end = (count - 1)
        .checked_mul(stride)
        .and_then(|x| x.checked_add(elem))
        .and_then(|x| x.checked_add(acc.offset()));
    match end.and_then(|e| vbytes.get(acc.offset()..e)) {
        Some(b) => Ok((b, stride)),
        None => Err(gerr(format!(
            "accessors[{ai}] ({count} elements from offset {}) runs past bufferViews[{vi}] ({} bytes)",
            acc.offset(),
            vbytes.len()
        ))),
    }
}

fn read_positions(acc: &gltf::Accessor<'_>, buffers: &[Vec<u8>]) -> Result<Vec<DVec3>, MeshError> {
    let ai = acc.index();
    if acc.data_type() != DataType::F32 || acc.dimensions() != Dimensions::Vec3 {
        return Err(gerr(format!(
            "accessors[{ai}]: POSITION must be FLOAT VEC3 (quantised positions are not supported)"
        )));
    }
    let (b, stride) = accessor_bytes(acc, buffers, 12)?;
    let f = |o: usize| f64::from(f32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]));
    Ok((0..acc.count())
        .map(|i| {
            let o = i * stride;
            DVec3::new(f(o), f(o + 4), f(o + 8))
        })
        .collect())
}

fn read_indices(acc: &gltf::Accessor<'_>, buffers: &[Vec<u8>]) -> Result<Vec<u32>, MeshError> {
    let ai = acc.index();
    let size = match (acc.data_type(), acc.dimensions()) {
        (DataType::U8, Dimensions::Scalar) => 1,
        (DataType::U16, Dimensions::Scalar) => 2,
        (DataType::U32, Dimensions::Scalar) => 4,
        _ => {
            return Err(gerr(format!(
                "accessors[{ai}]: indices must be unsigned byte, short or int scalars"
            )));
        }
    };
    let (b, stride) = accessor_bytes(acc, buffers, size)?;
    Ok((0..acc.count())
        .map(|i| {
            let o = i * stride;
            match size {
                1 => u32::from(b[o]),
                2 => u32::from(u16::from_le_bytes([b[o], b[o + 1]])),
                _ => u32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]),
            }
        })
        .collect())
}

pub(crate) fn parse_gltf_counted(bytes: &[u8], base: Option<&Path>) -> Result<Parsed, MeshError> {
    let g = gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| gerr(e.to_string()))?;
    let gltf::Gltf { document, blob } = g;
    let json = document.into_json();
    // gltf-json 1.4's validation indexes the POSITION accessor without a bounds check (found by
    // fuzzing): check it first.
    for (mi, m) in json.meshes.iter().enumerate() {
        for (pi, p) in m.primitives.iter().enumerate() {
            for (sem, acc) in &p.attributes {
                if acc.value() >= json.accessors.len() {
                    return Err(gerr(format!(
                        "meshes[{mi}].primitives[{pi}].attributes[{sem:?}] names accessor {}, but there are {} accessors",
                        acc.value(),
                        json.accessors.len()
                    )));
                }
            }
        }
    }
    let doc = gltf::Document::from_json(json).map_err(|e| gerr(e.to_string()))?;
    let buffers = load_buffers(&doc, blob, base)?;

    // Roots to walk.
    let roots: Vec<gltf::Node<'_>> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => {
            let mut is_child = vec![false; doc.nodes().len()];
            for n in doc.nodes() {
                for c in n.children() {
                    is_child[c.index()] = true;
                }
            }
            doc.nodes().filter(|n| !is_child[n.index()]).collect()
        }
    };
    let mut positions: Vec<DVec3> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut visited = vec![false; doc.nodes().len()];
    let mut stack: Vec<(gltf::Node<'_>, DMat4)> = roots
        .into_iter()
        .rev()
        .map(|n| (n, DMat4::IDENTITY))
        .collect();
    while let Some((node, parent)) = stack.pop() {
        let ni = node.index();
        if std::mem::replace(&mut visited[ni], true) {
            return Err(gerr(format!(
                "nodes[{ni}] is reached twice (the node hierarchy must be a tree)"
            )));
        }
        let local = node.transform().matrix().map(|c| c.map(f64::from));
        let world = parent * DMat4::from_cols_array_2d(&local);
        if !world.is_finite() {
            return Err(gerr(format!("nodes[{ni}] has a non-finite transform")));
        }
        let flip = world.determinant() < 0.0;
        if let Some(mesh) = node.mesh() {
            let mi = mesh.index();
            for prim in mesh.primitives() {
                let pi = prim.index();
                let mode = prim.mode();
                if !matches!(
                    mode,
                    Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
                ) {
                    tracing::debug!(
                        mesh = mi,
                        primitive = pi,
                        ?mode,
                        "skipping non-triangle primitive"
                    );
                    continue;
                }
                let Some(pacc) = prim.get(&gltf::Semantic::Positions) else {
                    return Err(gerr(format!(
                        "meshes[{mi}].primitives[{pi}] has no POSITION attribute"
                    )));
                };
                let local_pos = read_positions(&pacc, &buffers)?;
                let n = local_pos.len();
                let idx: Vec<u32> = match prim.indices() {
                    Some(a) => read_indices(&a, &buffers)?,
                    None => (0..n as u32).collect(),
                };
                if let Some((k, &bad)) = idx.iter().enumerate().find(|&(_, &i)| i as usize >= n) {
                    return Err(gerr(format!(
                        "meshes[{mi}].primitives[{pi}]: index {k} is {bad}, out of range ({n} vertices)"
                    )));
                }
                let base_v = positions.len();
                if base_v + n >= u32::MAX as usize {
                    return Err(MeshError::TooLarge {
                        vertices: base_v + n,
                        faces: faces.len(),
                    });
                }
                for (k, p) in local_pos.into_iter().enumerate() {
                    let q = world.transform_point3(p);
                    if !q.is_finite() {
                        return Err(gerr(format!(
                            "meshes[{mi}].primitives[{pi}]: vertex {k} has a non-finite position"
                        )));
                    }
                    positions.push(q);
                }
                let tri = |a: u32, b: u32, c: u32| {
                    let (a, b, c) = (a + base_v as u32, b + base_v as u32, c + base_v as u32);
                    if flip { [a, c, b] } else { [a, b, c] }
                };
                match mode {
                    Mode::Triangles => {
                        for t in idx.chunks_exact(3) {
                            faces.push(tri(t[0], t[1], t[2]));
                        }
                    }
                    Mode::TriangleStrip => {
                        for i in 0..idx.len().saturating_sub(2) {
                            if i % 2 == 0 {
                                faces.push(tri(idx[i], idx[i + 1], idx[i + 2]));
                            } else {
                                faces.push(tri(idx[i + 1], idx[i], idx[i + 2]));
                            }
                        }
                    }
                    _ => {
                        for i in 1..idx.len().saturating_sub(1) {
                            faces.push(tri(idx[0], idx[i], idx[i + 1]));
                        }
                    }
                }
            }
        }
        for c in node.children().collect::<Vec<_>>().into_iter().rev() {
            stack.push((c, world));
        }
    }
    let polygons = faces.len();
    Ok(Parsed {
        mesh: TriMesh::new(positions, faces)?,
        polygons,
        soup: false,
    })
}

/// The JSON document and binary buffer of a mesh split by label.
fn build(mesh: &TriMesh, labels: Option<&[u32]>) -> (serde_json::Value, Vec<u8>) {
    // Groups: label -> faces (in face order).
    let mut groups: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    match labels {
        Some(l) => {
            for (f, &lab) in l.iter().enumerate().take(mesh.num_faces()) {
                groups.entry(lab).or_default().push(f as u32);
            }
        }
        None if mesh.num_faces() > 0 => {
            groups.insert(0, (0..mesh.num_faces() as u32).collect());
        }
        None => {}
    }
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors, mut meshes, mut nodes, mut materials) =
        (vec![], vec![], vec![], vec![], vec![]);
    let mut local = vec![u32::MAX; mesh.num_vertices()];
    for (gi, (&label, group)) in groups.iter().enumerate() {
        // The group's vertices, ascending (all of them without labels).
        let verts: Vec<u32> = if labels.is_none() {
            (0..mesh.num_vertices() as u32).collect()
        } else {
            let mut used = vec![false; mesh.num_vertices()];
            for &f in group {
                for &v in &mesh.faces()[f as usize] {
                    used[v as usize] = true;
                }
            }
            (0..mesh.num_vertices() as u32)
                .filter(|&v| used[v as usize])
                .collect()
        };
        for (k, &v) in verts.iter().enumerate() {
            local[v as usize] = k as u32;
        }
        let pos_off = bin.len();
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for &v in &verts {
            let p = mesh.positions()[v as usize].as_vec3().to_array();
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
                bin.extend_from_slice(&p[k].to_le_bytes());
            }
        }
        let pos_len = bin.len() - pos_off;
        let idx_off = bin.len();
        for &f in group {
            for &v in &mesh.faces()[f as usize] {
                bin.extend_from_slice(&local[v as usize].to_le_bytes());
            }
        }
        let idx_len = bin.len() - idx_off;
        let (pv, iv) = (views.len(), views.len() + 1);
        views.push(
            json!({"buffer": 0, "byteOffset": pos_off, "byteLength": pos_len, "target": 34962}),
        );
        views.push(
            json!({"buffer": 0, "byteOffset": idx_off, "byteLength": idx_len, "target": 34963}),
        );
        let (pa, ia) = (accessors.len(), accessors.len() + 1);
        accessors.push(json!({
            "bufferView": pv, "componentType": 5126, "count": verts.len(), "type": "VEC3",
            "min": lo, "max": hi,
        }));
        accessors.push(json!({
            "bufferView": iv, "componentType": 5125, "count": 3 * group.len(), "type": "SCALAR",
        }));
        let name = if labels.is_some() {
            format!("segment {label}")
        } else {
            "mesh".to_string()
        };
        let [r, g, b] = label_color_linear(if labels.is_some() { label } else { 0 });
        materials.push(json!({
            "name": name,
            "pbrMetallicRoughness": {
                "baseColorFactor": [r, g, b, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8,
            },
            "doubleSided": true,
        }));
        meshes.push(json!({
            "name": name,
            "primitives": [{"attributes": {"POSITION": pa}, "indices": ia, "material": gi, "mode": 4}],
        }));
        let mut node = json!({"name": name, "mesh": gi});
        if labels.is_some() {
            node["extras"] = json!({"label": label});
        }
        nodes.push(node);
    }
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": "meshseg"},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
    });
    if !nodes.is_empty() {
        doc["nodes"] = nodes.into();
        doc["meshes"] = meshes.into();
        doc["materials"] = materials.into();
        doc["accessors"] = accessors.into();
        doc["bufferViews"] = views.into();
        doc["buffers"] = json!([{"byteLength": bin.len()}]);
    }
    (doc, bin)
}

/// Writes a binary glTF (GLB) file; see the module docs for the layout.
///
/// # Errors
/// I/O errors from `w`. `labels` must have one entry per face (checked by the caller).
pub fn write_glb(w: &mut dyn Write, mesh: &TriMesh, labels: Option<&[u32]>) -> io::Result<()> {
    let (doc, mut bin) = build(mesh, labels);
    let mut json = serde_json::to_vec(&doc).map_err(io::Error::other)?;
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let has_bin = doc.get("buffers").is_some();
    let total = 12 + 8 + json.len() + if has_bin { 8 + bin.len() } else { 0 };
    let total = u32::try_from(total).map_err(|_| io::Error::other("mesh too large for GLB"))?;
    w.write_all(b"glTF")?;
    w.write_all(&2u32.to_le_bytes())?;
    w.write_all(&total.to_le_bytes())?;
    w.write_all(&(json.len() as u32).to_le_bytes())?;
    w.write_all(b"JSON")?;
    w.write_all(&json)?;
    if has_bin {
        w.write_all(&(bin.len() as u32).to_le_bytes())?;
        w.write_all(b"BIN\0")?;
        w.write_all(&bin)?;
    }
    Ok(())
}

/// Writes a glTF JSON file with its buffer embedded as a base64 data URI.
///
/// # Errors
/// I/O errors from `w`. `labels` must have one entry per face (checked by the caller).
pub fn write_gltf(w: &mut dyn Write, mesh: &TriMesh, labels: Option<&[u32]>) -> io::Result<()> {
    let (mut doc, bin) = build(mesh, labels);
    if doc.get("buffers").is_some() {
        doc["buffers"][0]["uri"] = format!(
            "data:application/octet-stream;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(&bin)
        )
        .into();
    }
    serde_json::to_writer_pretty(&mut *w, &doc).map_err(io::Error::other)?;
    writeln!(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> TriMesh {
        TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.5],
                [0.0, 1.0, 0.25],
            ],
            &[[0, 1, 2], [0, 2, 3]],
        )
        .unwrap()
    }

    #[test]
    fn glb_and_gltf_round_trip() {
        let m = quad();
        for glb in [true, false] {
            let mut out = Vec::new();
            if glb {
                write_glb(&mut out, &m, None).unwrap();
            } else {
                write_gltf(&mut out, &m, None).unwrap();
            }
            assert_eq!(parse_gltf(&out, None).unwrap(), m, "glb={glb}");
        }
    }

    #[test]
    fn labels_become_nodes_with_materials() {
        let m = quad();
        let mut out = Vec::new();
        write_glb(&mut out, &m, Some(&[3, 1])).unwrap();
        let g = gltf::Gltf::from_slice(&out).unwrap();
        let names: Vec<_> = g.nodes().map(|n| n.name().unwrap().to_string()).collect();
        assert_eq!(names, ["segment 1", "segment 3"]);
        let c = g
            .materials()
            .nth(1)
            .unwrap()
            .pbr_metallic_roughness()
            .base_color_factor();
        let want = label_color_linear(3);
        assert!((c[0] - want[0]).abs() < 1e-6 && (c[2] - want[2]).abs() < 1e-6);
        // Faces grouped by label: face 1 (label 1) first.
        let r = parse_gltf(&out, None).unwrap();
        assert_eq!(r.num_faces(), 2);
        assert_eq!(r.triangle(crate::FaceId(0)), m.triangle(crate::FaceId(1)));
        assert_eq!(r.triangle(crate::FaceId(1)), m.triangle(crate::FaceId(0)));
    }

    #[test]
    fn node_transforms_and_errors() {
        let m = quad();
        let mut out = Vec::new();
        write_gltf(&mut out, &m, None).unwrap();
        let mut doc: serde_json::Value = serde_json::from_slice(&out).unwrap();
        // Mirror in x and translate: positions move, winding flips back to outward.
        doc["nodes"][0]["matrix"] = json!([-1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]);
        let r = parse_gltf(&serde_json::to_vec(&doc).unwrap(), None).unwrap();
        assert_eq!(r.positions()[1], DVec3::new(4.0, 0.0, 0.0));
        assert_eq!(r.faces()[0], [0, 2, 1]);
        // An accessor that runs past its view.
        doc["accessors"][0]["count"] = json!(400);
        let e = parse_gltf(&serde_json::to_vec(&doc).unwrap(), None).unwrap_err();
        assert!(e.to_string().contains("accessors[0]"), "{e}");
        let e = parse_gltf(b"{not json", None).unwrap_err();
        assert!(matches!(e, MeshError::Gltf { .. }), "{e}");
    }
}
