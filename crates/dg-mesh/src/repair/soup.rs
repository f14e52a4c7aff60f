//! [`PolygonSoup`]: positions and polygons as a file holds them, before any validation.

use dg_core::Vector3;

/// Vertex positions and polygon faces of any size, exactly as read from a file: no welding,
/// no validation of the faces (indices may be out of range, repeated, non-manifold).
///
/// Polygons are stored flat (one index array and one offset array); polygon `p` is
/// `indices[offsets[p]..offsets[p + 1]]`.
///
/// ```
/// use dg_core::Vector3;
/// use dg_mesh::PolygonSoup;
/// let mut soup = PolygonSoup::new(vec![Vector3::new(0.0, 0.0, 0.0); 4]);
/// soup.push_polygon(&[0, 1, 2, 3]);
/// soup.push_polygon(&[0, 2, 3]);
/// assert_eq!((soup.n_polygons(), soup.polygon(0).len()), (2, 4));
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PolygonSoup<T> {
    positions: Vec<Vector3<T>>,
    offsets: Vec<usize>,
    indices: Vec<u32>,
}

impl<T> PolygonSoup<T> {
    /// A soup with these vertices and no polygon yet.
    pub fn new(positions: Vec<Vector3<T>>) -> Self {
        PolygonSoup {
            positions,
            offsets: vec![0],
            indices: Vec::new(),
        }
    }

    /// A soup from its flat arrays (as [`into_parts`](Self::into_parts) returns them).
    /// `offsets` must start at 0, be non-decreasing and end at `indices.len()`; a malformed
    /// offset array is replaced by one polygon holding all indices (never a panic later).
    pub fn from_parts(positions: Vec<Vector3<T>>, offsets: Vec<usize>, indices: Vec<u32>) -> Self {
        let valid = offsets.first() == Some(&0)
            && offsets.last() == Some(&indices.len())
            && offsets.windows(2).all(|w| w[0] <= w[1]);
        let offsets = if valid {
            offsets
        } else {
            vec![0, indices.len()]
        };
        PolygonSoup {
            positions,
            offsets,
            indices,
        }
    }

    /// A soup of triangles.
    pub fn from_triangles(positions: Vec<Vector3<T>>, triangles: &[[u32; 3]]) -> Self {
        let mut soup = Self::new(positions);
        soup.indices.reserve(3 * triangles.len());
        soup.offsets.reserve(triangles.len());
        for t in triangles {
            soup.push_polygon(t);
        }
        soup
    }

    /// Appends a polygon (its corners in order).
    pub fn push_polygon(&mut self, corners: &[u32]) {
        self.indices.extend_from_slice(corners);
        self.offsets.push(self.indices.len());
    }

    /// Appends a vertex and returns its index.
    pub fn push_vertex(&mut self, position: Vector3<T>) -> usize {
        self.positions.push(position);
        self.positions.len() - 1
    }

    /// The vertex positions.
    pub fn positions(&self) -> &[Vector3<T>] {
        &self.positions
    }

    /// Mutable vertex positions (e.g. to scale a soup before repairing it).
    pub fn positions_mut(&mut self) -> &mut [Vector3<T>] {
        &mut self.positions
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.positions.len()
    }

    /// Number of polygons.
    pub fn n_polygons(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Total number of polygon corners.
    pub fn n_corners(&self) -> usize {
        self.indices.len()
    }

    /// The corners of polygon `p`.
    ///
    /// # Panics
    /// If `p >= self.n_polygons()`.
    pub fn polygon(&self, p: usize) -> &[u32] {
        &self.indices[self.offsets[p]..self.offsets[p + 1]]
    }

    /// The polygons in order.
    pub fn polygons(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        self.offsets.windows(2).map(|w| &self.indices[w[0]..w[1]])
    }

    /// The vertices and the polygons' flat index and offset arrays (`offsets[0] = 0`,
    /// `offsets.len() = n_polygons + 1`).
    pub fn into_parts(self) -> (Vec<Vector3<T>>, Vec<usize>, Vec<u32>) {
        (self.positions, self.offsets, self.indices)
    }
}
