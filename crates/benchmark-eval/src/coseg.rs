//! Reading a COSEG folder (Wang et al., "Active Co-Analysis of a Set of Shapes", SIGGRAPH
//! Asia 2012, as MeshCNN distributes its decimated sets): one folder per set (`aliens/`,
//! `chairs/`, `vases/`, ...), each holding `NAME.obj` meshes with `NAME.seg` beside them, one
//! label per line in face order.
//!
//! COSEG's labels are semantic (all four legs of a chair share one label) and each shape has
//! one reference. [`CosegDataset::load_shape`] splits every reference label into its
//! edge-connected parts ([`normalize_segmentation`], the protocol's own normalisation of an
//! evaluated segmentation), so that a chair's four legs are four segments, as a
//! part-segmentation method is meant to find them.

use std::path::{Path, PathBuf};

use meshseg_mesh_core::{Topology, TopologyOptions, TriMesh, read_mesh, read_seg};

use crate::error::EvalError;
use crate::normalize::normalize_segmentation;
use crate::psb::natural_key;

/// A COSEG folder: its sets (sub-folders, by name) and their shapes.
#[derive(Clone, Debug)]
pub struct CosegDataset {
    root: PathBuf,
    sets: Vec<String>,
    /// `(set index, shape name)`, by set then in natural name order.
    shapes: Vec<(usize, String)>,
}

/// One shape, loaded: the mesh, its topology and its reference split into connected parts.
#[derive(Clone, Debug)]
pub struct CosegShape {
    /// The set's name (its folder).
    pub set: String,
    /// The shape's name (the file stem).
    pub name: String,
    /// The mesh.
    pub mesh: TriMesh,
    /// Its topology (non-manifold edges tolerated).
    pub topology: Topology,
    /// The reference as the `.seg` file gives it, one label per face.
    pub labels: Vec<u32>,
    /// The reference with every label split into its edge-connected parts.
    pub reference: Vec<u32>,
}

impl CosegDataset {
    /// Opens a COSEG folder: every sub-folder holding at least one `NAME.obj` with a
    /// `NAME.seg` beside it is a set (sets in name order, shapes in natural name order); an
    /// `.obj` without its `.seg` is skipped with a warning.
    ///
    /// # Errors
    /// [`EvalError::NotACoseg`] when no sub-folder holds such a pair, [`EvalError::Io`] when a
    /// folder cannot be listed.
    pub fn open(root: impl AsRef<Path>) -> Result<Self, EvalError> {
        let root = root.as_ref().to_path_buf();
        let list = |dir: &Path| -> Result<Vec<PathBuf>, EvalError> {
            let io = |error| EvalError::Io {
                path: dir.to_path_buf(),
                error,
            };
            let mut paths = Vec::new();
            for entry in std::fs::read_dir(dir).map_err(io)? {
                paths.push(entry.map_err(io)?.path());
            }
            paths
                .sort_by_key(|p| natural_key(&p.file_name().unwrap_or_default().to_string_lossy()));
            Ok(paths)
        };
        let mut sets = Vec::new();
        let mut shapes = Vec::new();
        for dir in list(&root)?.into_iter().filter(|p| p.is_dir()) {
            let mut names = Vec::new();
            for p in list(&dir)? {
                if !(p.is_file() && p.extension().is_some_and(|e| e == "obj")) {
                    continue;
                }
                let Some(stem) = p.file_stem().and_then(|s| s.to_str()) else {
                    continue;
                };
                if p.with_extension("seg").is_file() {
                    names.push(stem.to_string());
                } else {
                    tracing::warn!(mesh = %p.display(), "no .seg beside the mesh; skipped");
                }
            }
            if names.is_empty() {
                continue;
            }
            let set = sets.len();
            sets.push(
                dir.file_name()
                    .unwrap_or_default()
                    .to_string_lossy()
                    .into_owned(),
            );
            shapes.extend(names.into_iter().map(|n| (set, n)));
        }
        if shapes.is_empty() {
            return Err(EvalError::NotACoseg { path: root });
        }
        Ok(Self { root, sets, shapes })
    }

    /// Whether `root` looks like a COSEG folder rather than a benchmark one: no `off/` nor
    /// `data/off/` folder, and [`CosegDataset::open`] finds shapes.
    pub fn detect(root: impl AsRef<Path>) -> bool {
        let root = root.as_ref();
        !root.join("off").is_dir() && !root.join("data/off").is_dir() && Self::open(root).is_ok()
    }

    /// The folder given to [`CosegDataset::open`].
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The sets' names, in order.
    pub fn sets(&self) -> &[String] {
        &self.sets
    }

    /// The number of shapes over all sets.
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// Whether there are no shapes ([`CosegDataset::open`] never returns such a dataset).
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// Shape `i` (`0..len()`): its set's index and its name.
    pub fn shape(&self, i: usize) -> (usize, &str) {
        let (set, name) = &self.shapes[i];
        (*set, name)
    }

    /// `SET/NAME.obj` of shape `i`.
    pub fn mesh_path(&self, i: usize) -> PathBuf {
        let (set, name) = &self.shapes[i];
        self.root.join(&self.sets[*set]).join(format!("{name}.obj"))
    }

    /// Reads shape `i`: its mesh, topology and reference (checked to have one label per face),
    /// the reference split into connected parts.
    ///
    /// # Errors
    /// Mesh or `.seg` errors naming the file ([`EvalError::Mesh`]).
    pub fn load_shape(&self, i: usize) -> Result<CosegShape, EvalError> {
        let path = self.mesh_path(i);
        let mesh = read_mesh(&path)?;
        let topology = Topology::with_options(&mesh, TopologyOptions::LENIENT)
            .map_err(|e| e.in_file(&path))?;
        let labels = read_seg(path.with_extension("seg"), Some(mesh.num_faces()))?;
        let reference = normalize_segmentation(&topology, &labels)?;
        let (set, name) = &self.shapes[i];
        Ok(CosegShape {
            set: self.sets[*set].clone(),
            name: name.clone(),
            mesh,
            topology,
            labels,
            reference,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A strip of three unit squares, two faces each, in a row along x.
    const STRIP: &str = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\n\
f 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n";

    #[test]
    fn sets_from_folders_and_labels_split_into_connected_parts() {
        let dir = tempfile::tempdir().unwrap();
        for set in ["vases", "chairs"] {
            std::fs::create_dir_all(dir.path().join(set)).unwrap();
        }
        std::fs::write(dir.path().join("chairs/10.obj"), STRIP).unwrap();
        std::fs::write(dir.path().join("chairs/10.seg"), "1\n1\n0\n0\n1\n1\n").unwrap();
        std::fs::write(dir.path().join("chairs/9.obj"), STRIP).unwrap();
        std::fs::write(dir.path().join("chairs/9.seg"), "0\n0\n0\n0\n0\n0\n").unwrap();
        std::fs::write(dir.path().join("vases/1.obj"), STRIP).unwrap();
        std::fs::write(dir.path().join("vases/1.seg"), "2\n2\n2\n2\n5\n5\n").unwrap();
        // A mesh without its labels is skipped, a folder without shapes is no set.
        std::fs::write(dir.path().join("vases/2.obj"), STRIP).unwrap();
        std::fs::create_dir_all(dir.path().join("empty")).unwrap();
        assert!(CosegDataset::detect(dir.path()));
        let data = CosegDataset::open(dir.path()).unwrap();
        assert_eq!(data.sets(), ["chairs", "vases"]);
        assert_eq!(data.len(), 3);
        assert_eq!(data.shape(0), (0, "9"));
        assert_eq!(data.shape(1), (0, "10"));
        assert_eq!(data.shape(2), (1, "1"));
        let s = data.load_shape(1).unwrap();
        assert_eq!((s.set.as_str(), s.name.as_str()), ("chairs", "10"));
        assert_eq!(s.labels, [1, 1, 0, 0, 1, 1]);
        // The two ends share label 1 but no edge: two parts.
        assert_eq!(s.reference, [0, 0, 1, 1, 2, 2]);
        let v = data.load_shape(2).unwrap();
        assert_eq!(v.reference, [0, 0, 0, 0, 1, 1]);
    }

    #[test]
    fn errors_name_the_folder_and_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let e = CosegDataset::open(dir.path()).unwrap_err();
        assert!(matches!(e, EvalError::NotACoseg { .. }), "{e}");
        assert!(!CosegDataset::detect(dir.path()));
        std::fs::create_dir_all(dir.path().join("aliens")).unwrap();
        std::fs::write(dir.path().join("aliens/1.obj"), STRIP).unwrap();
        std::fs::write(dir.path().join("aliens/1.seg"), "0\n0\n0\n").unwrap();
        let data = CosegDataset::open(dir.path()).unwrap();
        let e = data.load_shape(0).unwrap_err().to_string();
        assert!(e.contains("1.seg"), "{e}");
        // A PSB folder is not taken for a COSEG one.
        std::fs::create_dir_all(dir.path().join("off")).unwrap();
        assert!(!CosegDataset::detect(dir.path()));
    }
}
