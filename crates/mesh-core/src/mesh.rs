//! The indexed triangle mesh.

use std::sync::OnceLock;

use glam::DVec3;

use crate::error::MeshError;
use crate::ids::{FaceId, VertexId};

/// An axis-aligned bounding box.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: DVec3,
    /// Largest corner.
    pub max: DVec3,
}

impl Aabb {
    /// The box's diagonal length (0 for an empty mesh).
    pub fn diagonal(&self) -> f64 {
        (self.max - self.min).length()
    }

    /// The box's centre.
    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }
}

/// The order of a [`Submesh`]'s vertices.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum VertexOrder {
    /// In the order the triangles first use them.
    FirstUse,
    /// In the order of their ids in the whole mesh.
    Ascending,
}

/// A mesh made of some triangles over the vertices of another ([`TriMesh::submesh`]), with
/// only the vertices they use.
#[derive(Clone, Debug, PartialEq)]
pub struct Submesh {
    /// The triangles over the renumbered vertices.
    pub mesh: TriMesh,
    /// For each vertex of [`Self::mesh`], the vertex of the whole mesh it is.
    pub to_full: Vec<VertexId>,
}

/// An indexed triangle mesh: `f64` positions and `u32` corner indices, in file order.
///
/// The indexed face set is the source of truth; adjacency is derived from it once by
/// [`crate::Topology::new`]. A `TriMesh` always has finite coordinates and in-range indices
/// (checked by [`TriMesh::new`]); it may have degenerate, duplicate or non-manifold faces, which
/// [`crate::validate()`] reports.
#[derive(Clone, Debug, Default)]
pub struct TriMesh {
    positions: Vec<DVec3>,
    faces: Vec<[u32; 3]>,
    /// [`Self::total_area`], summed on its first call (the stages ask for it once per march,
    /// target and tilted cut); [`Self::positions_mut`] forgets it.
    area: OnceLock<f64>,
}

/// Two meshes are equal when their positions and faces are (whether their area has been
/// summed yet does not matter).
impl PartialEq for TriMesh {
    fn eq(&self, other: &Self) -> bool {
        self.positions == other.positions && self.faces == other.faces
    }
}

impl TriMesh {
    /// Builds a mesh, checking that every coordinate is finite and every index is in range.
    ///
    /// # Errors
    /// [`MeshError::NonFinite`] for the first vertex with a NaN or infinite coordinate,
    /// [`MeshError::IndexOutOfRange`] for the first face corner that names no vertex.
    pub fn new(positions: Vec<DVec3>, faces: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        if positions.len() >= u32::MAX as usize || faces.len() >= u32::MAX as usize {
            return Err(MeshError::TooLarge {
                vertices: positions.len(),
                faces: faces.len(),
            });
        }
        if let Some(v) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NonFinite {
                vertex: VertexId::new(v),
            });
        }
        let n = positions.len() as u32;
        for (f, tri) in faces.iter().enumerate() {
            if let Some(&i) = tri.iter().find(|&&i| i >= n) {
                return Err(MeshError::IndexOutOfRange {
                    face: FaceId::new(f),
                    index: i as u64,
                    num_vertices: positions.len(),
                });
            }
        }
        Ok(Self {
            positions,
            faces,
            area: OnceLock::new(),
        })
    }

    /// Builds a mesh from plain arrays (convenience for tests and examples).
    ///
    /// # Errors
    /// As [`TriMesh::new`].
    pub fn from_arrays(positions: &[[f64; 3]], faces: &[[u32; 3]]) -> Result<Self, MeshError> {
        Self::new(
            positions.iter().map(|&p| DVec3::from_array(p)).collect(),
            faces.to_vec(),
        )
    }

    /// Vertex positions, indexed by [`VertexId`].
    #[inline]
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// Faces as three vertex indices each, counter-clockwise seen from outside, in file order.
    #[inline]
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// Number of vertices.
    #[inline]
    pub fn num_vertices(&self) -> usize {
        self.positions.len()
    }

    /// Number of faces.
    #[inline]
    pub fn num_faces(&self) -> usize {
        self.faces.len()
    }

    /// Position of vertex `v`.
    #[inline]
    pub fn position(&self, v: VertexId) -> DVec3 {
        self.positions[v.to_usize()]
    }

    /// The three vertex ids of face `f`.
    #[inline]
    pub fn face(&self, f: FaceId) -> [VertexId; 3] {
        let [a, b, c] = self.faces[f.to_usize()];
        [VertexId(a), VertexId(b), VertexId(c)]
    }

    /// The three corner positions of face `f`.
    #[inline]
    pub fn triangle(&self, f: FaceId) -> [DVec3; 3] {
        let [a, b, c] = self.faces[f.to_usize()];
        [
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        ]
    }

    /// Mutable access to positions (e.g. to add noise or transform); indices cannot change.
    ///
    /// The caller must keep coordinates finite.
    pub fn positions_mut(&mut self) -> &mut [DVec3] {
        self.area = OnceLock::new();
        &mut self.positions
    }

    /// The mesh of `triangles` (corners given by this mesh's vertex ids: its own faces, a
    /// selection of them, or new triangles over its vertices, as a simplifier makes), with only
    /// the vertices they use, renumbered in `order`, and the map back to this mesh's vertices.
    ///
    /// ```
    /// use meshseg_mesh_core::{TriMesh, VertexId, VertexOrder};
    ///
    /// let mesh = TriMesh::from_arrays(
    ///     &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ///     &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    /// )?;
    /// let last = mesh.submesh([mesh.faces()[3]], VertexOrder::FirstUse)?;
    /// assert_eq!(last.mesh.faces(), &[[0, 1, 2]]);
    /// assert_eq!(last.to_full, [VertexId(1), VertexId(2), VertexId(3)]);
    /// let last = mesh.submesh([[3, 1, 2]], VertexOrder::Ascending)?;
    /// assert_eq!(last.mesh.faces(), &[[2, 0, 1]]);
    /// # Ok::<(), meshseg_mesh_core::MeshError>(())
    /// ```
    ///
    /// # Errors
    /// [`MeshError::IndexOutOfRange`] for the first triangle (numbered in the order given)
    /// with a corner that names no vertex of this mesh.
    pub fn submesh(
        &self,
        triangles: impl IntoIterator<Item = [u32; 3]>,
        order: VertexOrder,
    ) -> Result<Submesh, MeshError> {
        let n = self.positions.len();
        let triangles = triangles.into_iter();
        let mut faces = Vec::with_capacity(triangles.size_hint().0);
        for (f, tri) in triangles.enumerate() {
            if let Some(&i) = tri.iter().find(|&&i| i as usize >= n) {
                return Err(MeshError::IndexOutOfRange {
                    face: FaceId::new(f),
                    index: i as u64,
                    num_vertices: n,
                });
            }
            faces.push(tri);
        }
        // The new number of each vertex, given when it is first asked for.
        let mut map: Vec<Option<u32>> = vec![None; n];
        let mut to_full = Vec::new();
        let mut number = |v: u32| -> u32 {
            *map[v as usize].get_or_insert_with(|| {
                to_full.push(VertexId(v));
                (to_full.len() - 1) as u32
            })
        };
        if matches!(order, VertexOrder::Ascending) {
            let mut used = vec![false; n];
            for &v in faces.as_flattened() {
                used[v as usize] = true;
            }
            for v in (0..n as u32).filter(|&v| used[v as usize]) {
                number(v);
            }
        }
        for tri in &mut faces {
            *tri = tri.map(&mut number);
        }
        let positions = to_full
            .iter()
            .map(|&v| self.positions[v.to_usize()])
            .collect();
        let mesh = TriMesh::new(positions, faces)?;
        Ok(Submesh { mesh, to_full })
    }

    /// Splits the mesh into its position and face arrays.
    pub fn into_parts(self) -> (Vec<DVec3>, Vec<[u32; 3]>) {
        (self.positions, self.faces)
    }

    /// Twice the area vector (cross product of two edges) of face `f`.
    #[inline]
    fn cross(&self, f: FaceId) -> DVec3 {
        let [a, b, c] = self.triangle(f);
        (b - a).cross(c - a)
    }

    /// Area of face `f` (half the cross product norm).
    #[inline]
    pub fn face_area(&self, f: FaceId) -> f64 {
        0.5 * self.cross(f).length()
    }

    /// Areas of all faces, in face order.
    pub fn face_areas(&self) -> Vec<f64> {
        (0..self.num_faces())
            .map(|f| self.face_area(FaceId::new(f)))
            .collect()
    }

    /// Total surface area (summed over the faces in order on the first call, then kept).
    pub fn total_area(&self) -> f64 {
        *self.area.get_or_init(|| {
            (0..self.num_faces())
                .map(|f| self.face_area(FaceId::new(f)))
                .sum()
        })
    }

    /// Unit normal of face `f` (right-hand rule over its corners), or zero for a degenerate face.
    #[inline]
    pub fn face_normal(&self, f: FaceId) -> DVec3 {
        self.cross(f).normalize_or_zero()
    }

    /// Unit normals of all faces (zero for degenerate faces).
    pub fn face_normals(&self) -> Vec<DVec3> {
        (0..self.num_faces())
            .map(|f| self.face_normal(FaceId::new(f)))
            .collect()
    }

    /// Area-weighted vertex normals (zero for isolated vertices).
    pub fn vertex_normals(&self) -> Vec<DVec3> {
        let mut n = vec![DVec3::ZERO; self.num_vertices()];
        for (f, tri) in self.faces.iter().enumerate() {
            // The cross product's length is twice the area: it weights by area already.
            let c = self.cross(FaceId::new(f));
            for &v in tri {
                n[v as usize] += c;
            }
        }
        n.iter_mut().for_each(|v| *v = v.normalize_or_zero());
        n
    }

    /// Centroid of face `f`.
    #[inline]
    pub fn face_centroid(&self, f: FaceId) -> DVec3 {
        let [a, b, c] = self.triangle(f);
        (a + b + c) / 3.0
    }

    /// Centroids of all faces.
    pub fn face_centroids(&self) -> Vec<DVec3> {
        (0..self.num_faces())
            .map(|f| self.face_centroid(FaceId::new(f)))
            .collect()
    }

    /// Bounding box of the vertices (a zero box at the origin for an empty mesh).
    pub fn bounding_box(&self) -> Aabb {
        let mut it = self.positions.iter();
        let Some(&first) = it.next() else {
            return Aabb {
                min: DVec3::ZERO,
                max: DVec3::ZERO,
            };
        };
        let (min, max) = it.fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        Aabb { min, max }
    }

    /// Mean edge length over face corners (each interior edge counted twice); 0 if no faces.
    ///
    /// Used as the scale for relative epsilons.
    pub fn mean_edge_length(&self) -> f64 {
        if self.faces.is_empty() {
            return 0.0;
        }
        let mut s = 0.0;
        for tri in &self.faces {
            for i in 0..3 {
                let a = self.positions[tri[i] as usize];
                let b = self.positions[tri[(i + 1) % 3] as usize];
                s += (b - a).length();
            }
        }
        s / (3 * self.faces.len()) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> TriMesh {
        TriMesh::from_arrays(
            &[
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
        .unwrap()
    }

    #[test]
    fn areas_normals_bbox() {
        let m = tetra();
        assert!((m.face_area(FaceId(0)) - 0.5).abs() < 1e-12);
        let total = 1.5 + 3f64.sqrt() / 2.0;
        assert!((m.total_area() - total).abs() < 1e-12);
        assert_eq!(m.face_normal(FaceId(0)), DVec3::new(0.0, 0.0, -1.0));
        let bb = m.bounding_box();
        assert_eq!(bb.min, DVec3::ZERO);
        assert_eq!(bb.max, DVec3::ONE);
        // Outward normals at the origin corner point away from the tetrahedron.
        let n = m.vertex_normals()[0];
        assert!(n.x < 0.0 && n.y < 0.0 && n.z < 0.0);
        assert!((m.face_centroid(FaceId(3)) - DVec3::splat(1.0 / 3.0)).length() < 1e-12);
    }

    /// The kept area follows the positions: moving them forgets it, and a clone equals its
    /// original whether or not either has summed its area.
    #[test]
    fn the_kept_area_follows_the_positions() {
        let mut m = tetra();
        let fresh = m.clone();
        let a = m.total_area();
        assert_eq!(m, fresh);
        for p in m.positions_mut() {
            *p *= 2.0;
        }
        assert!((m.total_area() - 4.0 * a).abs() < 1e-12 * a);
    }

    #[test]
    fn rejects_bad_input() {
        let e = TriMesh::from_arrays(&[[0.0, f64::NAN, 0.0]], &[]).unwrap_err();
        assert!(matches!(e, MeshError::NonFinite { vertex } if vertex == VertexId(0)));
        let e = TriMesh::from_arrays(&[[0.0; 3]; 3], &[[0, 1, 2], [0, 1, 3]]).unwrap_err();
        assert!(
            matches!(e, MeshError::IndexOutOfRange { face, index: 3, .. } if face == FaceId(1))
        );
    }
}
