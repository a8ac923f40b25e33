//! The report's pictures: a thumbnail per model (three views) and a viewer page per model.

use std::path::Path;

use anyhow::Result;
use meshseg_mesh_core::io::write_atomic;
use meshseg_mesh_core::{TriMesh, read_seg};
use meshseg_mesh_render::{Overlay, RenderOptions, View, render};

use super::{ModelEntry, THUMB};

pub(super) fn thumbnail(mesh: &TriMesh, labels: &[u32], path: &Path) -> Result<()> {
    let opts = RenderOptions::DEFAULT.with_size(THUMB.0, THUMB.1);
    let img = render(
        mesh,
        Some(labels),
        &Overlay::default(),
        &View::standard(3),
        &opts,
    )?;
    write_atomic(path, |w| img.write_png(w).map_err(std::io::Error::other))?;
    Ok(())
}

/// File name of a model's 3D view page in [`FILES_DIR`](super::FILES_DIR).
pub(super) fn view_name(id: u32) -> String {
    format!("{id}-view.html")
}

/// Writes a model's 3D view: the result and the human segmentation side by side, the shared
/// viewer script from beside `report.html`.
pub(super) fn view_page(mesh: &TriMesh, m: &ModelEntry, path: &Path) -> Result<()> {
    use meshseg_mesh_render::{ViewerPage, ViewerPane, ViewerScript, viewer_html};
    let human = match &m.human {
        Some(seg) => Some(read_seg(seg, Some(mesh.num_faces()))?),
        None => None,
    };
    let mut page = ViewerPage::new(format!("model {} ({})", m.id, m.category), mesh).with_script(
        ViewerScript::Beside(format!("../{}", meshseg_mesh_render::VIEWER_SCRIPT_NAME)),
    );
    if let Some(r) = &m.result {
        page = page.with_pane(ViewerPane::new("result", Some(r)));
    }
    if let Some(h) = &human {
        page = page.with_pane(ViewerPane::new("human", Some(h)));
    }
    let html = viewer_html(&page)?;
    write_atomic(path, |w| w.write_all(html.as_bytes()))?;
    Ok(())
}
