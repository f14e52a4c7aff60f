//! Points and sources named in the input's own indexing.

/// A point of a face: the index of the face in the input and the weights of its three
/// vertices, in the order the face lists them (finite, non-negative, summing to 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FacePoint<T> {
    /// Index of the face (of the input's triangles).
    pub face: usize,
    /// Barycentric weights of the face's vertices.
    pub bary: [T; 3],
}

impl<T> FacePoint<T> {
    /// The point of `face` with weights `bary`.
    pub fn new(face: usize, bary: [T; 3]) -> Self {
        Self { face, bary }
    }
}

/// A source of geodesic distances, in the input's indexing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Source<T> {
    /// An input vertex.
    Vertex(usize),
    /// A point inside (or on the boundary of) an input face.
    Point(FacePoint<T>),
}
