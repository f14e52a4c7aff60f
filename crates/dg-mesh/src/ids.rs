//! Typed element ids and per-element containers.

use std::fmt;
use std::ops::{Index, IndexMut};

macro_rules! define_id {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
        pub struct $name(pub u32);

        impl $name {
            /// The id as an index into the per-element arrays.
            #[inline(always)]
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl From<u32> for $name {
            #[inline(always)]
            fn from(value: u32) -> Self {
                Self(value)
            }
        }

        impl From<$name> for u32 {
            #[inline(always)]
            fn from(value: $name) -> Self {
                value.0
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, concat!($prefix, "{}"), self.0)
            }
        }
    };
}

define_id!(
    /// Id of a vertex: the row of [`TriMesh::positions`](crate::TriMesh::positions).
    ///
    /// ```
    /// use dg_mesh::VertexId;
    /// let v = VertexId::from(7);
    /// assert_eq!(v.index(), 7);
    /// assert_eq!(v.to_string(), "vertex 7");
    /// ```
    VertexId,
    "vertex "
);
define_id!(
    /// Id of a face: the row of [`TriMesh::faces`](crate::TriMesh::faces).
    FaceId,
    "face "
);
define_id!(
    /// Id of an undirected edge (see [`Topology::edge_vertices`](crate::Topology::edge_vertices)).
    EdgeId,
    "edge "
);
define_id!(
    /// Id of a half-edge: `3f + k` runs from corner `k` to corner `k + 1 (mod 3)` of face `f`,
    /// with the face on its left. Next, previous and face are arithmetic
    /// ([`HalfEdgeId::next`], [`HalfEdgeId::face`]); the twin is in the
    /// [`Topology`](crate::Topology).
    ///
    /// ```
    /// use dg_mesh::{FaceId, HalfEdgeId};
    /// let h = HalfEdgeId::of_face(FaceId(4), 2);
    /// assert_eq!((h.index(), h.face(), h.corner()), (14, FaceId(4), 2));
    /// assert_eq!(h.next(), HalfEdgeId(12));
    /// assert_eq!(h.prev(), HalfEdgeId(13));
    /// ```
    HalfEdgeId,
    "half-edge "
);

impl HalfEdgeId {
    /// The half-edge of face `f` leaving its corner `k` (`k < 3`).
    #[inline(always)]
    pub fn of_face(f: FaceId, k: usize) -> Self {
        debug_assert!(k < 3, "corner {k} out of range 0..3");
        Self(3 * f.0 + k as u32)
    }

    /// The face on the left of the half-edge.
    #[inline(always)]
    pub fn face(self) -> FaceId {
        FaceId(self.0 / 3)
    }

    /// The corner of [`face`](Self::face) the half-edge leaves (0, 1 or 2).
    #[inline(always)]
    pub fn corner(self) -> usize {
        (self.0 % 3) as usize
    }

    /// The next half-edge of the same face (counter-clockwise).
    #[inline(always)]
    pub fn next(self) -> Self {
        if self.0 % 3 == 2 {
            Self(self.0 - 2)
        } else {
            Self(self.0 + 1)
        }
    }

    /// The previous half-edge of the same face.
    #[inline(always)]
    pub fn prev(self) -> Self {
        if self.0.is_multiple_of(3) {
            Self(self.0 + 2)
        } else {
            Self(self.0 - 1)
        }
    }
}

macro_rules! define_container {
    ($(#[$doc:meta])* $name:ident, $id:ident) => {
        $(#[$doc])*
        #[derive(Clone, Debug, PartialEq, Default)]
        pub struct $name<X>(Vec<X>);

        impl<X> $name<X> {
            /// Wraps one value per element (index = id).
            pub fn from_vec(values: Vec<X>) -> Self {
                Self(values)
            }
            /// `n` copies of `value`.
            pub fn filled(n: usize, value: X) -> Self
            where
                X: Clone,
            {
                Self(vec![value; n])
            }
            /// Number of elements.
            pub fn len(&self) -> usize {
                self.0.len()
            }
            /// Whether there are no elements.
            pub fn is_empty(&self) -> bool {
                self.0.is_empty()
            }
            /// The values as a slice (index = id).
            pub fn as_slice(&self) -> &[X] {
                &self.0
            }
            /// The values as a mutable slice (index = id).
            pub fn as_mut_slice(&mut self) -> &mut [X] {
                &mut self.0
            }
            /// Unwraps into the plain vector.
            pub fn into_vec(self) -> Vec<X> {
                self.0
            }
            /// Iterates over `(id, value)` pairs.
            pub fn iter(&self) -> impl Iterator<Item = ($id, &X)> {
                self.0.iter().enumerate().map(|(i, x)| ($id(i as u32), x))
            }
        }

        impl<X> Index<$id> for $name<X> {
            type Output = X;
            /// # Panics
            /// If the id is out of range (a contract breach).
            fn index(&self, id: $id) -> &X {
                &self.0[id.index()]
            }
        }

        impl<X> IndexMut<$id> for $name<X> {
            fn index_mut(&mut self, id: $id) -> &mut X {
                &mut self.0[id.index()]
            }
        }
    };
}

define_container!(
    /// One value per vertex, indexed by [`VertexId`].
    ///
    /// ```
    /// use dg_mesh::{VertexData, VertexId};
    /// let mut d = VertexData::filled(3, 0.0);
    /// d[VertexId(1)] = 2.5;
    /// assert_eq!(d.as_slice(), &[0.0, 2.5, 0.0]);
    /// ```
    VertexData,
    VertexId
);
define_container!(
    /// One value per face, indexed by [`FaceId`].
    FaceData,
    FaceId
);
