//! # part-labels
//!
//! From the parts cut along the marches to one label per face: the label rules that the
//! paper leaves open ([`labels`]: nesting, size limits, flat sections, merged parts, several
//! components, fragments, the body is 0) and the boundary refinement that moves every
//! boundary between two labels onto the concave crease next to it ([`refine`], by a minimum
//! cut with this crate's own Boykov-Kolmogorov maximum flow), and the parts that closed loops
//! of sharp concave creases cut off without any feature point ([`creases`]). None of this is
//! in the paper;
//! each rule is switchable, and [`LabelOptions::PAPER`] switches them off.
//!
//! The crate depends on `mesh-core` only: parts come in as face lists with their areas and
//! the areas and isoperimetric quotients of the sections they were cut along, however they
//! were found.
//!
//! ```
//! use meshseg_mesh_core::{FaceId, Topology, TriMesh};
//! use meshseg_part_labels::{Candidate, LabelOptions, Proposal, assign_labels};
//!
//! // Two triangles sharing an edge; a part made of the first one.
//! let mesh = TriMesh::from_arrays(
//!     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
//!     &[[0, 1, 2], [1, 3, 2]],
//! )?;
//! let topo = Topology::new(&mesh)?;
//! let faces = [FaceId(0)];
//! let part = Candidate { faces: &faces, area: 0.5, section_area: 0.0, section_compactness: 1.0 };
//! let proposals = [Proposal { own: Some(part), outer: Vec::new() }];
//! let labelling = assign_labels(&mesh, &topo, &proposals, &LabelOptions::PAPER);
//! // Half the mesh is not more than half of it: the part is kept, the rest is the body.
//! assert_eq!(labelling.labels, [1, 0]);
//! assert_eq!(labelling.verdicts[0].own.label, Some(1));
//! # Ok::<(), meshseg_mesh_core::MeshError>(())
//! ```

pub mod creases;
pub mod labels;
pub mod laid;
mod maxflow;
pub mod refine;
pub mod tree;

pub use creases::{CreaseOptions, CreasePart, crease_parts};
pub use labels::{
    Candidate, LabelOptions, Labelling, Laying, Proposal, ProposalVerdict, Verdict, assign_labels,
    lay_parts, merge_fragments,
};
pub use laid::{Laid, Origin, Reason};
pub use refine::{Refine, refine_labels};
pub use tree::{Cut, DroppedPart, NodeKind, PartNode, PartTree};
