//! Seeded jitter within a surface, with fold repair.

use crate::MeshError;
#[cfg(feature = "rand")]
use rand::{Rng, SeedableRng};
#[cfg(feature = "rand")]
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Seeded random displacement of generator vertices within the analytic surface.
///
/// `amplitude` is a fraction of the local vertex spacing (grid cell or edge length), in
/// `[0, 0.45]`; each parameter coordinate of a vertex moves by a uniform random amount in
/// `[−amplitude, amplitude]` cells. The same `(amplitude, seed)` always gives the same mesh.
/// A non-zero amplitude needs the `rand` feature (on by default); without it the generators
/// return [`MeshError::InvalidParameter`] for one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jitter {
    /// Displacement as a fraction of the local spacing, in `[0, 0.45]`.
    pub amplitude: f64,
    /// Seed of the random generator (ChaCha8).
    pub seed: u64,
}

impl Jitter {
    /// Jitter of `amplitude` cells with `seed`.
    pub fn new(amplitude: f64, seed: u64) -> Self {
        Self { amplitude, seed }
    }

    /// No displacement.
    pub fn none() -> Self {
        Self {
            amplitude: 0.0,
            seed: 0,
        }
    }

    pub(crate) fn checked_amplitude(&self) -> Result<f64, MeshError> {
        if self.amplitude.is_finite() && (0.0..=0.45).contains(&self.amplitude) {
            Ok(self.amplitude)
        } else {
            Err(MeshError::InvalidParameter {
                name: "jitter.amplitude",
                value: self.amplitude,
                expected: "a fraction of the spacing in [0, 0.45]",
            })
        }
    }

    /// `n` pairs of uniform samples in `[−a, a]`.
    pub(crate) fn samples(&self, n: usize) -> Result<Vec<[f64; 2]>, MeshError> {
        let a = self.checked_amplitude()?;
        if a == 0.0 {
            return Ok(vec![[0.0; 2]; n]);
        }
        self.random_samples(a, n)
    }

    #[cfg(not(feature = "rand"))]
    fn random_samples(&self, a: f64, _n: usize) -> Result<Vec<[f64; 2]>, MeshError> {
        Err(MeshError::InvalidParameter {
            name: "jitter.amplitude",
            value: a,
            expected: "0 (jitter needs the `rand` feature of dg-mesh)",
        })
    }

    #[cfg(feature = "rand")]
    fn random_samples(&self, a: f64, n: usize) -> Result<Vec<[f64; 2]>, MeshError> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        Ok((0..n)
            .map(|_| {
                let s: f64 = rng.gen_range(-1.0..=1.0);
                let t: f64 = rng.gen_range(-1.0..=1.0);
                [a * s, a * t]
            })
            .collect())
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normal(p: &[[f64; 3]], f: &[u32; 3]) -> [f64; 3] {
    let [a, b, c] = f.map(|i| p[i as usize]);
    cross(sub(b, a), sub(c, a))
}

/// Places every vertex with `place(i, s)` (`s ∈ [0, 1]` scales vertex `i`'s displacement,
/// `s = 0` is the unjittered vertex), halving `s` for the vertices of faces that would fold.
pub(crate) fn place_without_folds<F>(n: usize, faces: &[[u32; 3]], place: F) -> Vec<[f64; 3]>
where
    F: Fn(usize, f64) -> [f64; 3] + Sync,
{
    let reference: Vec<[f64; 3]> = (0..n).into_par_iter().map(|i| place(i, 0.0)).collect();
    let ref_normals: Vec<[f64; 3]> = faces.par_iter().map(|f| normal(&reference, f)).collect();
    let mut scale = vec![1.0f64; n];
    let mut points: Vec<[f64; 3]> = (0..n).into_par_iter().map(|i| place(i, 1.0)).collect();
    for round in 0..40 {
        let bad: Vec<usize> = (0..faces.len())
            .into_par_iter()
            .filter(|&f| {
                let nn = normal(&points, &faces[f]);
                let no = ref_normals[f];
                let lhs = dot(nn, no);
                lhs < 0.2 * dot(nn, nn).sqrt() * dot(no, no).sqrt()
            })
            .collect();
        if bad.is_empty() {
            break;
        }
        for f in bad {
            for &v in &faces[f] {
                scale[v as usize] = if round == 39 {
                    0.0
                } else {
                    scale[v as usize] * 0.5
                };
            }
        }
        points = (0..n).into_par_iter().map(|i| place(i, scale[i])).collect();
    }
    points
}
