//! Segmenting many meshes into one output folder: the loop every front end shares (`meshseg
//! batch`, Python's `meshseg.batch`, and through it `meshseg.ray`).
//!
//! 1. [`mesh_files`]: files as given, folders expanded to their mesh files (the extensions of
//!    [`mesh_extensions`], not in subfolders) in name order.
//! 2. [`jobs`]: one output name per mesh, `<out_dir>/<stem>.seg` (two meshes with one stem
//!    are refused: they would overwrite each other); [`check_outputs`] refuses outputs that
//!    would overwrite an input mesh.
//! 3. [`run`]: the meshes in parallel on [`BatchOptions::threads`] threads, each by the
//!    caller's work function (typically [`read_and_segment`], then the front end's files, the
//!    labels last so that a `.seg` present means all the mesh's files are), leaving out those
//!    whose `.seg` exists with [`BatchOptions::skip_existing`]. A mesh that fails is recorded
//!    with its message and the others go on; the outcomes come back in input order, and a
//!    progress callback sees each as it finishes.
//!
//! The labels are those of [`crate::segment()`], bit for bit, whatever the thread count.
//!
//! ```
//! use meshseg::batch::{self, BatchOptions, Done};
//!
//! let dir = std::env::temp_dir().join(format!("meshseg-batch-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let mesh = dir.join("tri.off");
//! std::fs::write(&mesh, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")?;
//! let files = batch::mesh_files(&[&dir])?;
//! let jobs = batch::jobs(&files, &dir.join("out"))?;
//! assert!(jobs[0].seg.ends_with("out/tri.seg"));
//! let outcomes = batch::run(
//!     jobs,
//!     &BatchOptions::DEFAULT,
//!     |_job| Ok(Done::Segmented { faces: 1, labels: 1, seconds: 0.0 }),
//!     |_progress| {},
//! )?;
//! assert!(outcomes[0].result.is_ok());
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use meshseg_mesh_core::io::Format;
use meshseg_mesh_core::{ReadOptions, TriMesh};
use rayon::prelude::*;

use crate::params::Params;
use crate::segment::{SegmentError, Segmentation};

/// A batch that cannot start (nothing is written when one of these is returned).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BatchError {
    /// A folder given as input cannot be listed.
    #[error("reading folder {}", path.display())]
    ReadFolder {
        /// The folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A folder given as input holds no mesh file.
    #[error("folder {} holds no mesh file", path.display())]
    EmptyFolder {
        /// The folder.
        path: PathBuf,
    },
    /// An input path has no file name to name its outputs by.
    #[error("{} has no file name", path.display())]
    NoFileName {
        /// The path.
        path: PathBuf,
    },
    /// Two inputs have the same stem, so would write the same output.
    #[error("{} and {} would both write {stem}.seg into {}", first.display(), second.display(), out_dir.display())]
    SameStem {
        /// The first input with the stem.
        first: PathBuf,
        /// The second.
        second: PathBuf,
        /// The stem.
        stem: String,
        /// The output folder.
        out_dir: PathBuf,
    },
    /// An output file would be an input mesh.
    #[error("the .{extension} output would overwrite the input mesh {}: choose another output folder", mesh.display())]
    OverwritesInput {
        /// The output's extension.
        extension: String,
        /// The input mesh.
        mesh: PathBuf,
    },
    /// The output folder cannot be created.
    #[error("creating {}", path.display())]
    CreateFolder {
        /// The folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The worker threads cannot be started.
    #[error("starting the worker threads")]
    Threads(#[from] rayon::ThreadPoolBuildError),
}

/// Why one mesh of a batch was not segmented ([`read_and_segment`]).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FileError {
    /// The mesh cannot be read (the message names the file and the line or element).
    #[error(transparent)]
    Read(#[from] meshseg_mesh_core::MeshError),
    /// The mesh was read but cannot be segmented.
    #[error("segmenting {}", path.display())]
    Segment {
        /// The mesh file.
        path: PathBuf,
        /// Why.
        source: SegmentError,
    },
}

/// The file extensions a folder is searched for (lower case, no dot): those of every format
/// [`meshseg_mesh_core::read_mesh`] reads (`off`, `obj`, `ply`, `stl`, `gltf`, `glb`).
pub fn mesh_extensions() -> Vec<&'static str> {
    Format::ALL.iter().map(|f| f.extension()).collect()
}

/// Whether `path`'s extension (any case) is one of [`mesh_extensions`].
pub fn is_mesh_path(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .and_then(Format::from_extension)
        .is_some()
}

/// The mesh files of `inputs`: files as given (whatever their extension, so that a bad one is
/// reported for that file), folders expanded to their mesh files in name order (not in
/// subfolders).
///
/// # Errors
/// [`BatchError::ReadFolder`], [`BatchError::EmptyFolder`].
pub fn mesh_files<P: AsRef<Path>>(inputs: &[P]) -> Result<Vec<PathBuf>, BatchError> {
    let mut files = Vec::new();
    for input in inputs {
        let input = input.as_ref();
        if input.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(input)
                .map_err(|source| BatchError::ReadFolder {
                    path: input.to_path_buf(),
                    source,
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && is_mesh_path(p))
                .collect();
            found.sort();
            if found.is_empty() {
                return Err(BatchError::EmptyFolder {
                    path: input.to_path_buf(),
                });
            }
            files.extend(found);
        } else {
            files.push(input.to_path_buf());
        }
    }
    Ok(files)
}

/// One mesh of a batch and its output names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Job {
    /// The mesh file.
    pub mesh: PathBuf,
    /// Its file stem, which names its outputs.
    pub stem: String,
    /// Its labels, `<out_dir>/<stem>.seg`.
    pub seg: PathBuf,
}

impl Job {
    /// The output beside the labels with extension `ext` (`"ply"`, `"tree.json"`, ...).
    pub fn output(&self, ext: &str) -> PathBuf {
        self.seg.with_extension(ext)
    }
}

/// The jobs of `files` writing into `out_dir`, in the order given.
///
/// # Errors
/// [`BatchError::NoFileName`], [`BatchError::SameStem`].
pub fn jobs(files: &[PathBuf], out_dir: &Path) -> Result<Vec<Job>, BatchError> {
    let mut stems: BTreeMap<String, &Path> = BTreeMap::new();
    let mut jobs = Vec::with_capacity(files.len());
    for f in files {
        let stem = f
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .ok_or_else(|| BatchError::NoFileName { path: f.clone() })?;
        if let Some(other) = stems.insert(stem.clone(), f) {
            return Err(BatchError::SameStem {
                first: other.to_path_buf(),
                second: f.clone(),
                stem,
                out_dir: out_dir.to_path_buf(),
            });
        }
        jobs.push(Job {
            mesh: f.clone(),
            seg: out_dir.join(format!("{stem}.seg")),
            stem,
        });
    }
    Ok(jobs)
}

/// Refuses outputs with these `extensions` beside the labels that would be one of the input
/// meshes (`ply` output into the folder of the PLY meshes). Outputs whose folder does not
/// exist yet cannot be inputs.
///
/// # Errors
/// [`BatchError::OverwritesInput`].
pub fn check_outputs(jobs: &[Job], extensions: &[&str]) -> Result<(), BatchError> {
    for job in jobs {
        let Ok(mesh) = std::fs::canonicalize(&job.mesh) else {
            continue;
        };
        for ext in extensions {
            let out = job.output(ext);
            let (Some(dir), Some(name)) = (out.parent(), out.file_name()) else {
                continue;
            };
            if std::fs::canonicalize(dir).is_ok_and(|d| d.join(name) == mesh) {
                return Err(BatchError::OverwritesInput {
                    extension: (*ext).to_owned(),
                    mesh: job.mesh.clone(),
                });
            }
        }
    }
    Ok(())
}

/// How [`run`] runs.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct BatchOptions {
    /// Leave out meshes whose `.seg` exists (to resume an interrupted batch).
    ///
    /// Default value: `false`.
    pub skip_existing: bool,
    /// Worker threads; `None` for one per core. The labels do not depend on it.
    ///
    /// Default value: `None`.
    pub threads: Option<usize>,
}

impl BatchOptions {
    /// Every mesh, one thread per core.
    pub const DEFAULT: Self = Self {
        skip_existing: false,
        threads: None,
    };

    /// Sets [`Self::skip_existing`].
    pub const fn with_skip_existing(mut self, skip: bool) -> Self {
        self.skip_existing = skip;
        self
    }

    /// Sets [`Self::threads`].
    pub const fn with_threads(mut self, threads: Option<usize>) -> Self {
        self.threads = threads;
        self
    }
}

impl Default for BatchOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A mesh done: segmented, or left out because its labels were there.
#[derive(Clone, Debug, PartialEq)]
pub enum Done {
    /// Left out by [`BatchOptions::skip_existing`].
    Skipped,
    /// Segmented and written.
    Segmented {
        /// Its faces.
        faces: usize,
        /// The labels written.
        labels: u32,
        /// The time to read and segment it.
        seconds: f64,
    },
}

/// What became of one mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The mesh file.
    pub mesh: PathBuf,
    /// Its labels file.
    pub seg: PathBuf,
    /// Done, or the message of why not (the error and its causes, joined by `": "`).
    pub result: Result<Done, String>,
}

/// One mesh finished, as the progress callback of [`run`] sees it.
#[derive(Copy, Clone, Debug)]
pub struct Progress<'a> {
    /// Meshes finished so far, this one included.
    pub finished: usize,
    /// Meshes in the batch.
    pub total: usize,
    /// Seconds since the batch started.
    pub elapsed: f64,
    /// This mesh's outcome.
    pub outcome: &'a Outcome,
}

/// Runs `work` on every job in parallel (the jobs whose labels exist are left out with
/// [`BatchOptions::skip_existing`]), calls `progress` as each finishes (in the order they
/// finish, from the worker threads), and returns the outcomes in the order of `jobs`.
///
/// # Errors
/// [`BatchError::Threads`]; the meshes' own failures are in their [`Outcome`]s.
pub fn run<W, P>(
    jobs: Vec<Job>,
    options: &BatchOptions,
    work: W,
    progress: P,
) -> Result<Vec<Outcome>, BatchError>
where
    W: Fn(&Job) -> Result<Done, String> + Sync,
    P: Fn(&Progress<'_>) + Sync,
{
    let t0 = Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads.unwrap_or(0))
        .build()?;
    let total = jobs.len();
    let finished = AtomicUsize::new(0);
    Ok(pool.install(|| {
        jobs.into_par_iter()
            .map(|job| {
                let result = if options.skip_existing && job.seg.is_file() {
                    Ok(Done::Skipped)
                } else {
                    work(&job)
                };
                let outcome = Outcome {
                    mesh: job.mesh,
                    seg: job.seg,
                    result,
                };
                progress(&Progress {
                    finished: finished.fetch_add(1, Ordering::Relaxed) + 1,
                    total,
                    elapsed: t0.elapsed().as_secs_f64(),
                    outcome: &outcome,
                });
                outcome
            })
            .collect()
    }))
}

/// Creates the output folder of a batch.
///
/// # Errors
/// [`BatchError::CreateFolder`].
pub fn create_out_dir(out_dir: &Path) -> Result<(), BatchError> {
    std::fs::create_dir_all(out_dir).map_err(|source| BatchError::CreateFolder {
        path: out_dir.to_path_buf(),
        source,
    })
}

/// A mesh read and segmented by [`read_and_segment`].
pub struct Segmented {
    /// The mesh as read.
    pub mesh: TriMesh,
    /// Its segmentation.
    pub segmentation: Segmentation,
    /// The time to read and segment it.
    pub seconds: f64,
}

/// Reads `job`'s mesh (with [`ReadOptions::strict`] as `strict`) and segments it with
/// `params`, as `meshseg segment` does.
///
/// # Errors
/// [`FileError`].
pub fn read_and_segment(job: &Job, params: &Params, strict: bool) -> Result<Segmented, FileError> {
    let t = Instant::now();
    let mesh =
        meshseg_mesh_core::read_mesh_with(&job.mesh, &ReadOptions::DEFAULT.with_strict(strict))?.0;
    let segmentation = crate::segment(&mesh, params).map_err(|source| FileError::Segment {
        path: job.mesh.clone(),
        source,
    })?;
    Ok(Segmented {
        mesh,
        segmentation,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// The message of an error and its causes, joined by `": "` (as [`Outcome::result`] holds
/// them, and as the command line prints them).
pub fn message(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cause = c.source();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("meshseg-batch-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn folders_expand_to_mesh_files_in_name_order_and_stems_must_differ() {
        let d = temp("expand");
        for n in ["b.OFF", "a.ply", "notes.txt", "c.glb"] {
            std::fs::write(d.join(n), "x").unwrap();
        }
        std::fs::create_dir(d.join("sub")).unwrap();
        std::fs::write(d.join("sub/d.off"), "x").unwrap();
        let files = mesh_files(&[&d]).unwrap();
        let names: Vec<_> = files.iter().map(|f| f.file_name().unwrap()).collect();
        assert_eq!(names, ["a.ply", "b.OFF", "c.glb"]);
        let out = d.join("out");
        let j = jobs(&files, &out).unwrap();
        assert_eq!(j[1].seg, out.join("b.seg"));
        assert_eq!(j[1].output("ply"), out.join("b.ply"));
        let mut twice = files.clone();
        twice.push(d.join("sub/a.obj"));
        let e = jobs(&twice, &out).unwrap_err();
        assert!(e.to_string().contains("would both write a.seg"), "{e}");
        assert!(matches!(
            mesh_files(&[d.join("sub/sub")]).map(|f| f.len()),
            Ok(1)
        ));
        std::fs::create_dir(d.join("empty")).unwrap();
        let e = mesh_files(&[d.join("empty")]).unwrap_err();
        assert!(e.to_string().contains("holds no mesh file"), "{e}");
        // `ply` outputs into the folder of `a.ply` would overwrite it.
        let e = check_outputs(&jobs(&files, &d).unwrap(), &["ply"]).unwrap_err();
        assert!(e.to_string().contains("a.ply"), "{e}");
        assert!(check_outputs(&jobs(&files, &d).unwrap(), &["tree.json"]).is_ok());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn outcomes_in_input_order_with_skips_and_errors() {
        let d = temp("run");
        let files: Vec<PathBuf> = (0..20).map(|i| d.join(format!("m{i:02}.off"))).collect();
        let jobs = jobs(&files, &d).unwrap();
        std::fs::write(&jobs[3].seg, "0\n").unwrap();
        let seen = AtomicUsize::new(0);
        let options = BatchOptions::DEFAULT
            .with_skip_existing(true)
            .with_threads(Some(3));
        let out = run(
            jobs.clone(),
            &options,
            |j| {
                if j.stem == "m05" {
                    Err(format!("{}: broken", j.mesh.display()))
                } else {
                    Ok(Done::Segmented {
                        faces: j.stem.len(),
                        labels: 1,
                        seconds: 0.0,
                    })
                }
            },
            |p| {
                assert_eq!(p.total, 20);
                seen.fetch_add(1, Ordering::Relaxed);
            },
        )
        .unwrap();
        assert_eq!(seen.into_inner(), 20);
        let meshes: Vec<_> = out.iter().map(|o| o.mesh.clone()).collect();
        assert_eq!(meshes, files);
        assert_eq!(out[3].result, Ok(Done::Skipped));
        assert!(
            out[5]
                .result
                .as_ref()
                .unwrap_err()
                .ends_with("m05.off: broken")
        );
        assert!(matches!(out[6].result, Ok(Done::Segmented { .. })));
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_mesh_that_cannot_be_read_is_an_error_naming_the_file() {
        let d = temp("read");
        std::fs::write(d.join("bad.off"), "OFF\n3 1 0\n0 0\n").unwrap();
        let j = &jobs(&[d.join("bad.off")], &d).unwrap()[0];
        let e = read_and_segment(j, &Params::DEFAULT, false).err().unwrap();
        assert!(message(&e).contains("bad.off"), "{}", message(&e));
        std::fs::remove_dir_all(&d).unwrap();
    }
}
