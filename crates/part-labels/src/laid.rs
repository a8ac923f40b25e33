//! The record of a candidate part's fate, shared by the label rules ([`crate::labels`]) and
//! the part tree ([`crate::tree`]): where a laid label came from ([`Origin`]), the labels as
//! the rules laid them ([`Laid`]), and why a candidate has no label of its own ([`Reason`]).
//! A leaf module: both the rules and the tree import it, and it imports neither.

/// Where a label laid by the rules came from.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Origin {
    /// The body of connected component `component`.
    Body {
        /// The component (in [`meshseg_mesh_core::Topology::face_components`]'s numbering).
        component: u32,
    },
    /// Proposal `index`'s own part (`outer: None`) or its outer part `outer`.
    Proposal {
        /// Index of the proposal (the feature point).
        index: usize,
        /// Index of the outer part, `None` for the own part.
        outer: Option<usize>,
    },
    /// Part `index` of [`crate::lay_parts`]' `extra` (a handle).
    Extra(usize),
    /// Crease-loop part `index` (of [`crate::lay_parts`]' `creases`).
    Crease(usize),
    /// A step split off laid label `from` by the axis march.
    Axis {
        /// The laid label it was split from.
        from: u32,
    },
    /// Neck candidate `neck` of proposal `index`'s march (never laid: a dropped candidate).
    Neck {
        /// Index of the proposal (the feature point).
        index: usize,
        /// Index of the neck along its march.
        neck: usize,
    },
}

/// The labels as the rules laid them, before fragments merged and boundaries were refined:
/// the skeleton of the part tree.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Laid {
    /// One laid label per face.
    pub labels: Vec<u32>,
    /// The origin of each laid label (`None` for a label no face holds).
    pub origins: Vec<Option<Origin>>,
    /// The laid label each one lies in (the smallest part holding most of it, or its
    /// component's body); `None` for a body.
    pub parents: Vec<Option<u32>>,
}

/// Why a node is not in the automatic labelling.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Reason {
    /// Larger than the size rules allow.
    TooLarge,
    /// Cut along a flat section.
    FlatSection,
    /// Most of it lay in smaller parts; it merged into one of them.
    Merged,
    /// A neck of a march's area profile that no boundary rule cut.
    Neck,
}

impl Reason {
    /// Every reason, in declaration order.
    pub const ALL: [Reason; 4] = [
        Reason::TooLarge,
        Reason::FlatSection,
        Reason::Merged,
        Reason::Neck,
    ];

    /// A short lowercase name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Reason::TooLarge => "part-too-large",
            Reason::FlatSection => "flat-section",
            Reason::Merged => "merged",
            Reason::Neck => "uncut-neck",
        }
    }
}
