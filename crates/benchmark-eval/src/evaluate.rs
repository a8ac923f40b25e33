//! Per-mesh precomputation and the full set of scores of one segmentation against one
//! reference.

use meshseg_mesh_core::{Topology, TriMesh, VertexId};

use crate::contingency::{Contingency, Marginals};
use crate::cut::{average_radius, cut_vertices, pooled};
use crate::error::EvalError;
use crate::normalize::{compact_labels, normalize_segmentation};

/// One of the benchmark's scores. Lower is better for all of them; all but CD lie in `[0, 1]`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Metric {
    /// Cut Discrepancy (pooled, in units of the mesh's average radius; may be undefined).
    Cd,
    /// Hamming distance by area.
    Hd,
    /// Hamming missing rate.
    Rm,
    /// Hamming false-alarm rate.
    Rf,
    /// Rand Index complement (with the evaluator's integer division).
    Ri,
    /// Global Consistency Error by area.
    Gce,
    /// Local Consistency Error by area.
    Lce,
    /// Global Consistency Error by face count.
    Gcef,
    /// Local Consistency Error by face count.
    Lcef,
}

impl Metric {
    /// All metrics, in the order used for tables.
    pub const ALL: [Metric; 9] = [
        Metric::Cd,
        Metric::Hd,
        Metric::Rm,
        Metric::Rf,
        Metric::Ri,
        Metric::Gce,
        Metric::Lce,
        Metric::Gcef,
        Metric::Lcef,
    ];

    /// The lower-case key used in JSON and CSV (`"cd"`, `"hd"`, `"rm"`, ...).
    pub const fn key(self) -> &'static str {
        match self {
            Metric::Cd => "cd",
            Metric::Hd => "hd",
            Metric::Rm => "rm",
            Metric::Rf => "rf",
            Metric::Ri => "ri",
            Metric::Gce => "gce",
            Metric::Lce => "lce",
            Metric::Gcef => "gcef",
            Metric::Lcef => "lcef",
        }
    }

    /// The name used in the benchmark paper's tables (`"CD"`, `"HD"`, `"Rm"`, ...).
    pub const fn label(self) -> &'static str {
        match self {
            Metric::Cd => "CD",
            Metric::Hd => "HD",
            Metric::Rm => "Rm",
            Metric::Rf => "Rf",
            Metric::Ri => "RI",
            Metric::Gce => "GCE",
            Metric::Lce => "LCE",
            Metric::Gcef => "GCEf",
            Metric::Lcef => "LCEf",
        }
    }
}

/// All scores of one segmentation against one reference (or a mean of such).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Scores {
    /// Cut Discrepancy; `None` when undefined (a segmentation without cut edges).
    pub cd: Option<f64>,
    /// Hamming distance `(Rm + Rf) / 2`.
    pub hd: f64,
    /// Hamming missing rate.
    pub rm: f64,
    /// Hamming false-alarm rate.
    pub rf: f64,
    /// Rand Index complement.
    pub ri: f64,
    /// Global Consistency Error by area.
    pub gce: f64,
    /// Local Consistency Error by area.
    pub lce: f64,
    /// Global Consistency Error by face count.
    pub gcef: f64,
    /// Local Consistency Error by face count.
    pub lcef: f64,
}

impl Scores {
    /// The value of one metric (`None` only for an undefined CD).
    pub fn get(&self, m: Metric) -> Option<f64> {
        match m {
            Metric::Cd => self.cd,
            Metric::Hd => Some(self.hd),
            Metric::Rm => Some(self.rm),
            Metric::Rf => Some(self.rf),
            Metric::Ri => Some(self.ri),
            Metric::Gce => Some(self.gce),
            Metric::Lce => Some(self.lce),
            Metric::Gcef => Some(self.gcef),
            Metric::Lcef => Some(self.lcef),
        }
    }

    /// `(metric, value)` for every metric in [`Metric::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Metric, Option<f64>)> + '_ {
        Metric::ALL.into_iter().map(|m| (m, self.get(m)))
    }

    /// The benchmark's mean: every metric averaged over `scores` (summed in the given order),
    /// CD over the entries where it is defined (`None` if it is defined for none). `None` for
    /// an empty slice.
    pub fn mean(scores: &[Scores]) -> Option<Scores> {
        if scores.is_empty() {
            return None;
        }
        let n = scores.len() as f64;
        let avg = |f: fn(&Scores) -> f64| scores.iter().map(f).sum::<f64>() / n;
        let cds: Vec<f64> = scores.iter().filter_map(|s| s.cd).collect();
        Some(Scores {
            cd: (!cds.is_empty()).then(|| cds.iter().sum::<f64>() / cds.len() as f64),
            hd: avg(|s| s.hd),
            rm: avg(|s| s.rm),
            rf: avg(|s| s.rf),
            ri: avg(|s| s.ri),
            gce: avg(|s| s.gce),
            lce: avg(|s| s.lce),
            gcef: avg(|s| s.gcef),
            lcef: avg(|s| s.lcef),
        })
    }
}

/// What every evaluation on one mesh shares, computed once: the mesh and its topology, face
/// areas, total area and average radius.
///
/// Evaluating many segmentations against many references of one mesh is fastest through
/// [`EvalMesh::prepare`] (each segmentation's labels, cut vertices and cut distance field are
/// computed once) and [`EvalMesh::evaluate`] (one pass over the faces per pair).
#[derive(Clone, Debug)]
pub struct EvalMesh<'a> {
    mesh: &'a TriMesh,
    topo: &'a Topology,
    areas: Vec<f64>,
    total_area: f64,
    average_radius: f64,
}

/// A segmentation prepared for evaluation on one [`EvalMesh`]: labels renumbered `0..k`, its
/// cut vertices and the Dijkstra distance of every vertex to them.
#[derive(Clone, Debug)]
pub struct Segmentation {
    labels: Vec<u32>,
    num_segments: usize,
    marginals: Marginals,
    cut_vertices: Vec<VertexId>,
    cut_distances: Vec<f64>,
}

impl Segmentation {
    /// The labels, renumbered `0..k` by first appearance.
    pub fn labels(&self) -> &[u32] {
        &self.labels
    }

    /// Number of segments `k`.
    pub fn num_segments(&self) -> usize {
        self.num_segments
    }

    /// The cut vertices, ascending (empty for a single segment).
    pub fn cut_vertices(&self) -> &[VertexId] {
        &self.cut_vertices
    }

    /// Dijkstra distance along edges from every vertex to the nearest cut vertex (empty when
    /// there is no cut vertex).
    pub fn cut_distances(&self) -> &[f64] {
        &self.cut_distances
    }
}

impl<'a> EvalMesh<'a> {
    /// Precomputes areas and the average radius.
    ///
    /// # Errors
    /// [`EvalError::TopologyMismatch`] if `topo` was built for another mesh,
    /// [`EvalError::DegenerateMesh`] for a mesh without faces or of zero total area.
    pub fn new(mesh: &'a TriMesh, topo: &'a Topology) -> Result<Self, EvalError> {
        if topo.num_faces() != mesh.num_faces() || topo.num_vertices() != mesh.num_vertices() {
            return Err(EvalError::TopologyMismatch {
                mesh_faces: mesh.num_faces(),
                mesh_vertices: mesh.num_vertices(),
                topology_faces: topo.num_faces(),
                topology_vertices: topo.num_vertices(),
            });
        }
        let areas = mesh.face_areas();
        let total_area: f64 = areas.iter().sum();
        let average_radius = average_radius(mesh, &areas);
        if !(total_area > 0.0 && total_area.is_finite() && average_radius > 0.0) {
            return Err(EvalError::DegenerateMesh {
                faces: mesh.num_faces(),
                area: total_area,
            });
        }
        Ok(Self {
            mesh,
            topo,
            areas,
            total_area,
            average_radius,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &'a TriMesh {
        self.mesh
    }

    /// Its topology.
    pub fn topology(&self) -> &'a Topology {
        self.topo
    }

    /// Face areas, in face order.
    pub fn areas(&self) -> &[f64] {
        &self.areas
    }

    /// Total area `A` (summed in face order).
    pub fn total_area(&self) -> f64 {
        self.total_area
    }

    /// The average radius `R̄` (see [`crate::average_radius`]).
    pub fn average_radius(&self) -> f64 {
        self.average_radius
    }

    /// The protocol's normalisation ([`normalize_segmentation`]) on this mesh.
    ///
    /// # Errors
    /// [`EvalError::LabelCount`].
    pub fn normalize(&self, labels: &[u32]) -> Result<Vec<u32>, EvalError> {
        normalize_segmentation(self.topo, labels)
    }

    /// Prepares a segmentation as given (label classes unchanged; use this for references and
    /// for `--raw` evaluation).
    ///
    /// # Errors
    /// [`EvalError::LabelCount`] if `labels` does not have one label per face.
    pub fn prepare(&self, labels: &[u32]) -> Result<Segmentation, EvalError> {
        let cut_vertices = cut_vertices(self.topo, labels)?;
        let cut_distances = if cut_vertices.is_empty() {
            Vec::new()
        } else {
            meshseg_geodesic::dijkstra(self.mesh, self.topo, &cut_vertices)
        };
        let (labels, num_segments) = compact_labels(labels);
        let marginals = Marginals::new(&self.areas, &labels, num_segments);
        Ok(Segmentation {
            labels,
            num_segments,
            marginals,
            cut_vertices,
            cut_distances,
        })
    }

    /// Normalises, then prepares, a segmentation to be evaluated (the protocol's treatment of
    /// an algorithm's output).
    ///
    /// # Errors
    /// [`EvalError::LabelCount`].
    pub fn prepare_normalized(&self, labels: &[u32]) -> Result<Segmentation, EvalError> {
        self.prepare(&self.normalize(labels)?)
    }

    /// Re-labels a prepared segmentation with the protocol's normalisation, keeping its cut
    /// vertices and distances (normalisation never changes which edges are cut).
    pub fn normalized(&self, seg: &Segmentation) -> Segmentation {
        // The labels have the right length by construction, so this cannot fail.
        let labels = normalize_segmentation(self.topo, &seg.labels).unwrap_or_default();
        let num_segments = labels.iter().max().map_or(0, |&m| m as usize + 1);
        let marginals = Marginals::new(&self.areas, &labels, num_segments);
        Segmentation {
            labels,
            num_segments,
            marginals,
            cut_vertices: seg.cut_vertices.clone(),
            cut_distances: seg.cut_distances.clone(),
        }
    }

    /// The contingency table of two prepared segmentations.
    ///
    /// # Errors
    /// [`EvalError::LengthMismatch`] if they do not label this mesh's faces.
    pub fn contingency(
        &self,
        seg: &Segmentation,
        reference: &Segmentation,
    ) -> Result<Contingency, EvalError> {
        for s in [seg, reference] {
            if s.labels.len() != self.areas.len() {
                return Err(EvalError::LengthMismatch {
                    first: self.areas.len(),
                    second: s.labels.len(),
                });
            }
        }
        Ok(Contingency::from_parts(
            &self.areas,
            self.total_area,
            &seg.labels,
            &seg.marginals,
            &reference.labels,
            &reference.marginals,
        ))
    }

    /// All scores of `seg` (S1) against `reference` (S2).
    ///
    /// # Errors
    /// [`EvalError::LengthMismatch`] if they do not label this mesh's faces.
    pub fn evaluate(
        &self,
        seg: &Segmentation,
        reference: &Segmentation,
    ) -> Result<Scores, EvalError> {
        let t = self.contingency(seg, reference)?;
        let h = t.hamming();
        let c = t.consistency();
        let cd = pooled(
            &seg.cut_vertices,
            &seg.cut_distances,
            &reference.cut_vertices,
            &reference.cut_distances,
            self.average_radius,
        );
        Ok(Scores {
            cd,
            hd: h.distance,
            rm: h.missing_rate,
            rf: h.false_alarm_rate,
            ri: t.rand_index(),
            gce: c.gce,
            lce: c.lce,
            gcef: c.gcef,
            lcef: c.lcef,
        })
    }
}

/// All scores of `seg` (S1) against `reference` (S2) on a mesh, in one call.
///
/// The labels are taken as given (label classes); apply [`normalize_segmentation`] first to
/// follow the benchmark protocol. To evaluate many segmentations of one mesh, use
/// [`EvalMesh`] so per-mesh and per-reference work is done once.
///
/// # Errors
/// [`EvalError::LabelCount`] for a label array of the wrong length,
/// [`EvalError::TopologyMismatch`], [`EvalError::DegenerateMesh`].
pub fn evaluate(
    mesh: &TriMesh,
    topo: &Topology,
    seg: &[u32],
    reference: &[u32],
) -> Result<Scores, EvalError> {
    let em = EvalMesh::new(mesh, topo)?;
    let s = em.prepare(seg)?;
    let r = em.prepare(reference).map_err(|e| match e {
        EvalError::LabelCount {
            expected, found, ..
        } => EvalError::LabelCount {
            what: "reference",
            expected,
            found,
        },
        e => e,
    })?;
    em.evaluate(&s, &r)
}
