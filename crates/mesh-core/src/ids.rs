//! Typed element ids.
//!
//! Vertices, faces and edges are numbered with `u32` newtypes so that a face index can never be
//! passed where a vertex index is expected. `u32::MAX` is reserved as "none" ([`VertexId::NONE`]
//! and friends); meshes therefore hold fewer than `u32::MAX` elements of each kind.

use std::fmt;

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
        #[repr(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The reserved "no element" value (`u32::MAX`).
            pub const NONE: Self = Self(u32::MAX);

            /// Creates an id from a `usize` index.
            ///
            /// # Panics
            /// If `index` does not fit in a `u32` (meshes are limited to `u32::MAX - 1` elements).
            #[inline]
            pub fn new(index: usize) -> Self {
                Self(u32::try_from(index).expect("element index exceeds u32"))
            }

            /// The id as a `usize`, for indexing slices.
            #[inline]
            pub const fn to_usize(self) -> usize {
                self.0 as usize
            }

            /// Whether this is a real element (not [`Self::NONE`]).
            #[inline]
            pub const fn is_some(self) -> bool {
                self.0 != u32::MAX
            }
        }

        impl fmt::Debug for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                if self.is_some() {
                    write!(f, concat!($prefix, "#{}"), self.0)
                } else {
                    write!(f, concat!($prefix, "#none"))
                }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Display::fmt(&self.0, f)
            }
        }

        impl From<$name> for usize {
            #[inline]
            fn from(id: $name) -> usize {
                id.to_usize()
            }
        }
    };
}

id_type!(
    /// Index of a vertex in [`crate::TriMesh::positions`].
    VertexId,
    "v"
);
id_type!(
    /// Index of a face in [`crate::TriMesh::faces`] (file order is kept by every reader).
    FaceId,
    "f"
);
id_type!(
    /// Index of an undirected edge in [`crate::Topology::edges`].
    EdgeId,
    "e"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn debug_is_short() {
        assert_eq!(format!("{:?}", VertexId(12)), "v#12");
        assert_eq!(format!("{:?}", FaceId::NONE), "f#none");
        assert_eq!(EdgeId::new(7).to_usize(), 7);
        assert!(!EdgeId::NONE.is_some());
    }
}
