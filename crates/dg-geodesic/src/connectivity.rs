//! Internal intrinsic connectivity: half-edges, twins, edge lengths, local 2D frames and
//! vertex angle sums, built from raw positions and faces.
//!
//! Half-edge `h = 3 f + i` runs from corner `i` to corner `i + 1 (mod 3)` of face `f`; the face
//! lies on its left. The *frame* of `h` puts its start at `(0, 0)`, its end at `(L, 0)` and the
//! opposite corner at `(cx, cy)` with `cy >= 0`. Only edge lengths enter the frames: the
//! algorithm is intrinsic.

use std::collections::HashMap;

use dg_core::{Real, Vector3, lit};

use crate::error::GeodesicError;

/// Marker for "no twin" (boundary half-edge).
pub(crate) const NONE: u32 = u32::MAX;

/// One half-edge: its length, the opposite corner in its frame, twin and vertices.
#[derive(Clone, Copy, Debug)]
pub(crate) struct HalfEdge<T> {
    /// Length.
    pub len: T,
    /// Opposite corner x in the frame.
    pub cx: T,
    /// Opposite corner y in the frame (`>= 0`).
    pub cy: T,
    /// Distance from the start to the opposite corner in the frame, `|(cx, cy)|`.
    pub n_prev: T,
    /// Distance from the end to the opposite corner in the frame, `|(cx - L, cy)|`.
    pub n_next: T,
    /// Twin half-edge or [`NONE`].
    pub twin: u32,
    /// Start vertex.
    pub start: u32,
    /// End vertex.
    pub end: u32,
    /// Opposite vertex.
    pub opp: u32,
}

/// Half-edge connectivity with intrinsic geometry.
#[derive(Clone, Debug)]
pub(crate) struct Connectivity<T> {
    /// Number of vertices.
    pub n_vertices: usize,
    /// Corners of every face.
    pub faces: Vec<[u32; 3]>,
    /// Every half-edge, packed for locality.
    pub he: Vec<HalfEdge<T>>,
    /// CSR offsets of the incident corners of every vertex.
    pub vstart: Vec<u32>,
    /// Incident corners `3 f + i` (vertex is corner `i` of face `f`).
    pub vcorner: Vec<u32>,
    /// True for vertices that emit pseudo-sources: saddles (angle sum > 2π) and boundary.
    pub pseudo: Vec<bool>,
    /// Smallest incident edge length of every vertex (scale for its tolerances).
    pub vscale: Vec<T>,
}

/// Relative tolerance used everywhere: `0.01 √ε` (≈1.5e-10 for f64, ≈3.5e-6 for f32).
pub(crate) fn rel_tol<T: Real>() -> T {
    dg_core::epsilon::<T>().sqrt() * lit::<T>(0.01)
}

impl<T: Real> Connectivity<T> {
    /// A mesh without vertices.
    pub fn empty() -> Self {
        Self {
            n_vertices: 0,
            faces: Vec::new(),
            he: Vec::new(),
            vstart: vec![0],
            vcorner: Vec::new(),
            pseudo: Vec::new(),
            vscale: Vec::new(),
        }
    }

    /// Validates the arrays and builds the connectivity. With `strict == false` a directed
    /// edge used twice is not an error: its second use gets no twin (a cut).
    pub fn build(
        positions: &[Vector3<T>],
        faces: &[[u32; 3]],
        strict: bool,
    ) -> Result<Self, GeodesicError> {
        let n_vertices = positions.len();
        for (vertex, p) in positions.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                return Err(GeodesicError::NonFiniteCoordinate { vertex });
            }
        }
        for (face, f) in faces.iter().enumerate() {
            for &v in f {
                if v as usize >= n_vertices {
                    return Err(GeodesicError::FaceIndexOutOfRange {
                        face,
                        vertex: v,
                        n_vertices,
                    });
                }
            }
            if f[0] == f[1] || f[0] == f[2] {
                return Err(GeodesicError::RepeatedVertexInFace { face, vertex: f[0] });
            }
            if f[1] == f[2] {
                return Err(GeodesicError::RepeatedVertexInFace { face, vertex: f[1] });
            }
        }
        let nh = faces.len() * 3;
        let mut twin = vec![NONE; nh];
        let mut directed: HashMap<(u32, u32), u32> = HashMap::with_capacity(nh);
        for (face, f) in faces.iter().enumerate() {
            for i in 0..3 {
                let (a, b) = (f[i], f[(i + 1) % 3]);
                let h = (3 * face + i) as u32;
                match directed.entry((a, b)) {
                    std::collections::hash_map::Entry::Occupied(_) => {
                        if strict {
                            return Err(GeodesicError::NonManifoldEdge { a, b, face });
                        }
                    }
                    std::collections::hash_map::Entry::Vacant(e) => {
                        e.insert(h);
                    }
                }
            }
        }
        for (face, f) in faces.iter().enumerate() {
            for i in 0..3 {
                let (a, b) = (f[i], f[(i + 1) % 3]);
                let h = (3 * face + i) as u32;
                if directed.get(&(a, b)) == Some(&h)
                    && let Some(&t) = directed.get(&(b, a))
                {
                    twin[3 * face + i] = t;
                }
            }
        }
        let mut len = Vec::with_capacity(nh);
        for f in faces {
            for i in 0..3 {
                let d = positions[f[(i + 1) % 3] as usize] - positions[f[i] as usize];
                len.push(d.norm());
            }
        }
        let mut opp = Vec::with_capacity(nh);
        for face in 0..faces.len() {
            for i in 0..3 {
                let l = len[3 * face + i];
                let lb = len[3 * face + (i + 1) % 3]; // end -> opposite
                let la = len[3 * face + (i + 2) % 3]; // opposite -> start
                let cx = if l > T::zero() {
                    (l * l + la * la - lb * lb) / (l + l)
                } else {
                    T::zero()
                };
                let cy = (la * la - cx * cx).max(T::zero()).sqrt();
                opp.push([cx, cy]);
            }
        }
        // Vertex -> incident corners (CSR).
        let mut count = vec![0u32; n_vertices + 1];
        for f in faces {
            for &v in f {
                count[v as usize + 1] += 1;
            }
        }
        for i in 0..n_vertices {
            count[i + 1] += count[i];
        }
        let vstart = count.clone();
        let mut fill = count;
        let mut vcorner = vec![0u32; 3 * faces.len()];
        for (face, f) in faces.iter().enumerate() {
            for i in 0..3 {
                let v = f[i] as usize;
                vcorner[fill[v] as usize] = (3 * face + i) as u32;
                fill[v] += 1;
            }
        }
        // Angle sums, boundary flags, scales.
        let mut angle = vec![T::zero(); n_vertices];
        let mut boundary = vec![false; n_vertices];
        let mut vscale = vec![T::max_value().unwrap_or(T::one()); n_vertices];
        for face in 0..faces.len() {
            let f = faces[face];
            for i in 0..3 {
                let h = 3 * face + i;
                // angle at corner i between edges (i -> i+1) and (i+2 -> i)
                let b = len[h];
                let c = len[3 * face + (i + 2) % 3];
                let a = len[3 * face + (i + 1) % 3];
                let denom = b * c * lit::<T>(2.0);
                let cos = if denom > T::zero() {
                    ((b * b + c * c - a * a) / denom).clamp(-T::one(), T::one())
                } else {
                    T::one()
                };
                angle[f[i] as usize] += cos.acos();
                if twin[h] == NONE {
                    boundary[f[i] as usize] = true;
                    boundary[f[(i + 1) % 3] as usize] = true;
                }
                let s = &mut vscale[f[i] as usize];
                *s = s.min(b).min(c);
            }
        }
        let limit = T::two_pi() * (T::one() + rel_tol::<T>());
        let pseudo = (0..n_vertices)
            .map(|v| boundary[v] || angle[v] > limit)
            .collect();
        for s in vscale.iter_mut() {
            if *s == T::max_value().unwrap_or(T::one()) || *s <= T::zero() {
                *s = T::one();
            }
        }
        let he = (0..nh)
            .map(|h| {
                let f = faces[h / 3];
                let i = h % 3;
                HalfEdge {
                    len: len[h],
                    cx: opp[h][0],
                    cy: opp[h][1],
                    n_prev: (opp[h][0] * opp[h][0] + opp[h][1] * opp[h][1]).sqrt(),
                    n_next: ((opp[h][0] - len[h]) * (opp[h][0] - len[h]) + opp[h][1] * opp[h][1])
                        .sqrt(),
                    twin: twin[h],
                    start: f[i],
                    end: f[(i + 1) % 3],
                    opp: f[(i + 2) % 3],
                }
            })
            .collect();
        Ok(Self {
            n_vertices,
            faces: faces.to_vec(),
            he,
            vstart,
            vcorner,
            pseudo,
            vscale,
        })
    }

    /// Start vertex of half-edge `h`.
    #[inline(always)]
    pub fn start(&self, h: u32) -> u32 {
        self.he[h as usize].start
    }

    /// End vertex of half-edge `h`.
    #[inline(always)]
    pub fn end(&self, h: u32) -> u32 {
        self.he[h as usize].end
    }

    /// Vertex opposite half-edge `h` in its face.
    #[inline(always)]
    pub fn opposite(&self, h: u32) -> u32 {
        self.he[h as usize].opp
    }

    /// Next half-edge in the face (end -> opposite).
    #[inline(always)]
    pub fn next(h: u32) -> u32 {
        3 * (h / 3) + (h + 1) % 3
    }

    /// Previous half-edge in the face (opposite -> start).
    #[inline(always)]
    pub fn prev(h: u32) -> u32 {
        3 * (h / 3) + (h + 2) % 3
    }

    /// Incident corners of vertex `v`.
    #[inline(always)]
    pub fn corners(&self, v: usize) -> &[u32] {
        &self.vcorner[self.vstart[v] as usize..self.vstart[v + 1] as usize]
    }
}
