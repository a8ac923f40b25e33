//! Reading the benchmark's folder, in either of two layouts:
//! - the archive as the benchmark's site distributes it (<https://segeval.cs.princeton.edu/>):
//!   `data/off/<id>.off` meshes and `data/seg/Benchmark/<id>/<id>_<k>.seg` human
//!   segmentations (the other folders of `data/seg/` hold the 2009 algorithms' results and are
//!   not read). The folder given may be the archive's root or its `data/` folder.
//! - a flat one: `off/<id>.off` and `seg/<id>/<id>_<k>.seg` (the development half in
//!   `../shared/psb` is laid out so).

use std::path::{Path, PathBuf};

use meshseg_mesh_core::{Topology, TopologyOptions, TriMesh, read_mesh, read_seg};

use crate::error::EvalError;

/// A benchmark folder (for example the development half in `../shared/psb`).
#[derive(Clone, Debug)]
pub struct PsbDataset {
    root: PathBuf,
    /// The folder of `<id>.off` meshes.
    off: PathBuf,
    /// The folder of the `<id>/` folders of human segmentations.
    seg: PathBuf,
    models: Vec<u32>,
}

/// One model of the benchmark, loaded: the mesh, its topology and the human segmentations.
#[derive(Clone, Debug)]
pub struct PsbModel {
    /// The model id.
    pub id: u32,
    /// The mesh.
    pub mesh: TriMesh,
    /// Its topology (non-manifold edges tolerated; the benchmark's meshes have none).
    pub topology: Topology,
    /// The human segmentations: `(path, labels)`, in [`PsbDataset::reference_paths`] order.
    pub references: Vec<(PathBuf, Vec<u32>)>,
}

impl PsbDataset {
    /// Opens a benchmark folder and lists its models: every `<id>.off` with a numeric id,
    /// ascending. The layout is detected (see the module docs): the meshes are in `root/off`
    /// or `root/data/off`; the human segmentations in `seg/Benchmark/` beside that `off/`
    /// folder when it exists, else in `seg/`.
    ///
    /// # Errors
    /// [`EvalError::NotADataset`] if neither `root/off` nor `root/data/off` is a folder,
    /// [`EvalError::Io`] if it cannot be listed.
    pub fn open(root: impl AsRef<Path>) -> Result<Self, EvalError> {
        let root = root.as_ref().to_path_buf();
        let Some(base) = [root.clone(), root.join("data")]
            .into_iter()
            .find(|b| b.join("off").is_dir())
        else {
            return Err(EvalError::NotADataset { path: root });
        };
        let off = base.join("off");
        let archive = base.join("seg").join("Benchmark");
        let seg = if archive.is_dir() {
            archive
        } else {
            base.join("seg")
        };
        let io = |error| EvalError::Io {
            path: off.clone(),
            error,
        };
        let mut models = Vec::new();
        for entry in std::fs::read_dir(&off).map_err(io)? {
            let path = entry.map_err(io)?.path();
            if path.extension().is_some_and(|e| e == "off")
                && let Some(id) = path
                    .file_stem()
                    .and_then(|s| s.to_str())
                    .and_then(|s| s.parse::<u32>().ok())
            {
                models.push(id);
            }
        }
        models.sort_unstable();
        Ok(Self {
            root,
            off,
            seg,
            models,
        })
    }

    /// The folder given to [`PsbDataset::open`].
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The folder of the meshes (`off/` or `data/off/`).
    pub fn mesh_dir(&self) -> &Path {
        &self.off
    }

    /// The folder holding one folder of human segmentations per model (`seg/`, or
    /// `data/seg/Benchmark/` in the archive).
    pub fn segmentation_dir(&self) -> &Path {
        &self.seg
    }

    /// The model ids, ascending.
    pub fn models(&self) -> &[u32] {
        &self.models
    }

    /// `off/<id>.off` (or `data/off/<id>.off`).
    pub fn mesh_path(&self, id: u32) -> PathBuf {
        self.off.join(format!("{id}.off"))
    }

    /// `seg/<id>` (or `data/seg/Benchmark/<id>`).
    pub fn reference_dir(&self, id: u32) -> PathBuf {
        self.seg.join(id.to_string())
    }

    /// The `.seg` files of model `id`, in natural order (`<id>_0`, `<id>_1`, ..., `<id>_10`).
    ///
    /// # Errors
    /// [`EvalError::MissingReferences`] if the folder does not exist,
    /// [`EvalError::NoReferences`] if it holds no `.seg` file, [`EvalError::Io`].
    pub fn reference_paths(&self, id: u32) -> Result<Vec<PathBuf>, EvalError> {
        let dir = self.reference_dir(id);
        if !dir.is_dir() {
            return Err(EvalError::MissingReferences {
                model: id,
                path: dir,
            });
        }
        let paths = seg_files(&dir)?;
        if paths.is_empty() {
            return Err(EvalError::NoReferences {
                model: id,
                path: dir,
            });
        }
        Ok(paths)
    }

    /// Reads model `id`: its mesh, topology and human segmentations (each checked to have one
    /// label per face).
    ///
    /// # Errors
    /// Mesh or `.seg` errors naming the file ([`EvalError::Mesh`]), and those of
    /// [`PsbDataset::reference_paths`].
    pub fn load_model(&self, id: u32) -> Result<PsbModel, EvalError> {
        let path = self.mesh_path(id);
        let mesh = read_mesh(&path)?;
        let topology = Topology::with_options(&mesh, TopologyOptions::LENIENT)
            .map_err(|e| e.in_file(&path))?;
        let references = self
            .reference_paths(id)?
            .into_iter()
            .map(|p| {
                let labels = read_seg(&p, Some(mesh.num_faces()))?;
                Ok((p, labels))
            })
            .collect::<Result<Vec<_>, EvalError>>()?;
        Ok(PsbModel {
            id,
            mesh,
            topology,
            references,
        })
    }

    /// Number of faces of model `id`, read from the OFF header only (cheap; used to find the
    /// largest mesh).
    ///
    /// # Errors
    /// [`EvalError::Io`], or [`EvalError::Mesh`] for a header that is not `OFF` + counts.
    pub fn face_count(&self, id: u32) -> Result<usize, EvalError> {
        use std::io::{BufRead, BufReader};
        let path = self.mesh_path(id);
        let file = std::fs::File::open(&path).map_err(|error| EvalError::Io {
            path: path.clone(),
            error,
        })?;
        let mut tokens = Vec::new();
        for (i, line) in BufReader::new(file).lines().enumerate() {
            let line = line.map_err(|error| EvalError::Io {
                path: path.clone(),
                error,
            })?;
            let line = line.split('#').next().unwrap_or("");
            tokens.extend(line.split_whitespace().map(str::to_owned));
            if tokens.len() >= 3 || i > 64 {
                break;
            }
        }
        let bad = || {
            EvalError::Mesh(
                meshseg_mesh_core::MeshError::Parse {
                    line: 1,
                    message: "expected an OFF header (OFF nv nf ne)".into(),
                }
                .in_file(&path),
            )
        };
        let rest: Vec<&str> = match tokens.first().map(String::as_str) {
            Some("OFF") => tokens[1..].iter().map(String::as_str).collect(),
            Some(t) if t.starts_with("OFF") => {
                let mut v = vec![&t[3..]];
                v.extend(tokens[1..].iter().map(String::as_str));
                v.retain(|s| !s.is_empty());
                v
            }
            _ => return Err(bad()),
        };
        rest.get(1).and_then(|s| s.parse().ok()).ok_or_else(bad)
    }
}

/// The `.seg` files in a folder, in natural order (numbers inside names compared as numbers).
///
/// # Errors
/// [`EvalError::Io`] if the folder cannot be listed.
pub fn seg_files(dir: &Path) -> Result<Vec<PathBuf>, EvalError> {
    let io = |error| EvalError::Io {
        path: dir.to_path_buf(),
        error,
    };
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(io)? {
        let p = entry.map_err(io)?.path();
        if p.is_file() && p.extension().is_some_and(|e| e == "seg") {
            paths.push(p);
        }
    }
    paths.sort_by_key(|p| natural_key(&p.file_name().unwrap_or_default().to_string_lossy()));
    Ok(paths)
}

/// Splits a name into text and number runs so that `1_10` sorts after `1_9`.
pub(crate) fn natural_key(name: &str) -> Vec<(String, u64)> {
    let mut key = Vec::new();
    let mut text = String::new();
    let mut chars = name.chars().peekable();
    while let Some(c) = chars.next() {
        if c.is_ascii_digit() {
            let mut num = c.to_digit(10).unwrap_or(0) as u64;
            while let Some(d) = chars.peek().and_then(|d| d.to_digit(10)) {
                num = num.saturating_mul(10).saturating_add(d as u64);
                chars.next();
            }
            key.push((std::mem::take(&mut text), num));
        } else {
            text.push(c);
        }
    }
    key.push((text, u64::MAX));
    key
}
