//! What to draw: positions, triangles, and optional values, normals and glyphs.

use crate::RenderError;
use crate::glyphs::Glyph;

/// Scalar values to colour the surface with.
#[derive(Clone, Copy, Debug, Default)]
pub enum Values<'a> {
    /// No scalar: the surface is drawn in [`SURFACE_GREY`](crate::SURFACE_GREY).
    #[default]
    None,
    /// One value per vertex, interpolated linearly inside each triangle.
    PerVertex(&'a [f64]),
    /// Three values per triangle, one per corner in the triangle's vertex order (for fields that
    /// are discontinuous across edges, or evaluated at the vertices of a refined mesh).
    PerCorner(&'a [[f64; 3]]),
}

/// Surface normals for shading.
///
/// Given normals are interpolated inside each triangle and normalised at every pixel before
/// lighting (Phong shading), so a tessellation of a smooth surface drawn with the surface's
/// own normals looks smooth. Their length and orientation do not matter: they are normalised,
/// and each triangle turns its corner normals to the side of its face that faces the eye.
#[derive(Clone, Copy, Debug, Default)]
pub enum Normals<'a> {
    /// Each triangle's own (flat) normal: the facets show.
    #[default]
    Faces,
    /// One normal per vertex, shared by the triangles around it.
    PerVertex(&'a [[f64; 3]]),
    /// Three normals per triangle, one per corner in the triangle's vertex order (for surfaces
    /// whose normal jumps across edges).
    PerCorner(&'a [[[f64; 3]; 3]]),
}

/// What to draw: a triangle mesh with optional values, normals and glyphs.
///
/// Build it with [`Scene::new`] and the `with_*` setters; nothing is copied.
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub struct Scene<'a> {
    /// Vertex positions.
    pub positions: &'a [[f64; 3]],
    /// Triangles as vertex indices (any orientation: shading is two-sided).
    pub triangles: &'a [[u32; 3]],
    /// Scalar values to colour-map; default none.
    pub values: Values<'a>,
    /// Normals to shade with; default the triangles' own.
    pub normals: Normals<'a>,
    /// Glyphs to draw on top; default none.
    pub glyphs: &'a [Glyph],
}

impl<'a> Scene<'a> {
    /// A grey, flat-shaded mesh.
    pub fn new(positions: &'a [[f64; 3]], triangles: &'a [[u32; 3]]) -> Self {
        Self {
            positions,
            triangles,
            values: Values::None,
            normals: Normals::Faces,
            glyphs: &[],
        }
    }

    /// Sets the positions.
    #[must_use]
    pub fn with_positions(mut self, positions: &'a [[f64; 3]]) -> Self {
        self.positions = positions;
        self
    }

    /// Sets the triangles.
    #[must_use]
    pub fn with_triangles(mut self, triangles: &'a [[u32; 3]]) -> Self {
        self.triangles = triangles;
        self
    }

    /// Sets the values to colour-map.
    #[must_use]
    pub fn with_values(mut self, values: Values<'a>) -> Self {
        self.values = values;
        self
    }

    /// Sets the normals to shade with.
    #[must_use]
    pub fn with_normals(mut self, normals: Normals<'a>) -> Self {
        self.normals = normals;
        self
    }

    /// Sets the glyphs.
    #[must_use]
    pub fn with_glyphs(mut self, glyphs: &'a [Glyph]) -> Self {
        self.glyphs = glyphs;
        self
    }

    /// Checks indices, lengths and coordinates.
    pub(crate) fn validate(&self) -> Result<(), RenderError> {
        if self.triangles.is_empty() {
            return Err(RenderError::EmptyMesh);
        }
        let n = self.positions.len();
        for (triangle, tri) in self.triangles.iter().enumerate() {
            if let Some(&vertex) = tri.iter().find(|&&v| v as usize >= n) {
                return Err(RenderError::VertexOutOfRange {
                    triangle,
                    vertex,
                    n_vertices: n,
                });
            }
        }
        if let Some(vertex) = self
            .positions
            .iter()
            .position(|p| !p.iter().all(|x| x.is_finite()))
        {
            return Err(RenderError::NonFinitePosition { vertex });
        }
        let t = self.triangles.len();
        let lengths = [
            match self.values {
                Values::None => None,
                Values::PerVertex(v) => Some(("per-vertex values", n, v.len())),
                Values::PerCorner(v) => Some(("per-corner values", t, v.len())),
            },
            match self.normals {
                Normals::Faces => None,
                Normals::PerVertex(v) => Some(("per-vertex normals", n, v.len())),
                Normals::PerCorner(v) => Some(("per-corner normals", t, v.len())),
            },
        ];
        for (what, expected, found) in lengths.into_iter().flatten() {
            if expected != found {
                return Err(RenderError::LengthMismatch {
                    what,
                    expected,
                    found,
                });
            }
        }
        match self.glyphs.iter().position(|g| !g.is_finite()) {
            Some(glyph) => Err(RenderError::NonFiniteGlyph { glyph }),
            None => Ok(()),
        }
    }

    /// Corner positions of triangle `t`.
    pub(crate) fn corners(&self, t: usize) -> [[f64; 3]; 3] {
        self.triangles[t].map(|v| self.positions[v as usize])
    }

    /// Corner values of triangle `t`, if the scene has values.
    pub(crate) fn corner_values(&self, t: usize) -> Option<[f64; 3]> {
        match self.values {
            Values::None => None,
            Values::PerVertex(v) => Some(self.triangles[t].map(|i| v[i as usize])),
            Values::PerCorner(v) => Some(v[t]),
        }
    }

    /// Corner normals of triangle `t`, if the scene has normals.
    pub(crate) fn corner_normals(&self, t: usize) -> Option<[[f64; 3]; 3]> {
        match self.normals {
            Normals::Faces => None,
            Normals::PerVertex(n) => Some(self.triangles[t].map(|i| n[i as usize])),
            Normals::PerCorner(n) => Some(n[t]),
        }
    }
}
