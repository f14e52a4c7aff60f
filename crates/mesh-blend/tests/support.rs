//! Shared set-up, random points and the one tolerance helper.

#![allow(dead_code)]

use dg_core::{PolynomialField, Real, Vector3, epsilon, lit, to_f64};
use dg_mesh::{FaceId, SurfacePoint, TriMesh};
use mesh_blend::{FaceCorners, Method, SurfaceEvaluator};
use mesh_fit::{FitPreset, MeshFit};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Instantiates each listed generic test function `fn name<T: Real>()` for `f32` and `f64`.
#[macro_export]
macro_rules! real_tests {
    ($($name:ident),* $(,)?) => {
        mod f32_tests {
            $( #[test] fn $name() { super::$name::<f32>() } )*
        }
        mod f64_tests {
            $( #[test] fn $name() { super::$name::<f64>() } )*
        }
    };
}

/// Tolerances, all in units of the machine epsilon of `T`.
pub mod tol {
    use super::*;

    /// Round-off of a chain of well-conditioned small dense operations (fit, compose, blend,
    /// operators) on O(1) data: `c · ε` with a fixed constant for the whole test suite.
    pub fn roundoff<T: Real>() -> f64 {
        2.0e4 * to_f64(epsilon::<T>())
    }

    /// Round-off of the `k`-th derivative of O(1) data sampled at spacing `h`:
    /// `C ε / h^k` (the fit divides by `h` once per derivative).
    pub fn derivative<T: Real>(k: i32, h: f64) -> f64 {
        200.0 * to_f64(epsilon::<T>()) / h.powi(k)
    }

    /// Whether `a` and `b` agree to `tol` relative to `max(1, |a|, |b|)`.
    pub fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
    }
}

/// A mesh with the mesh-fit fit of a preset and the corner table of its domains.
pub struct Setup<T: Real> {
    pub mesh: TriMesh<T>,
    pub corners: FaceCorners<T>,
    pub fit: MeshFit<T>,
}

impl<T: Real> Setup<T> {
    /// The default preset (jet4).
    pub fn new(mesh: TriMesh<T>) -> Self {
        Self::with_preset(mesh, FitPreset::default())
    }

    pub fn with_preset(mesh: TriMesh<T>, preset: FitPreset) -> Self {
        let fit = mesh_fit::fit_mesh_with(&mesh, &preset.options()).expect("valid preset");
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())
            .expect("domains of this mesh");
        Self { mesh, corners, fit }
    }

    pub fn evaluator(&self, method: Method) -> SurfaceEvaluator<'_, T> {
        SurfaceEvaluator::try_new(&self.mesh, &self.corners, self.fit.patches(), method)
            .expect("consistent inputs")
    }

    /// Fits the vertex values of an ambient function.
    pub fn fit_values(&self, f: impl Fn(&Vector3<T>) -> T) -> Vec<PolynomialField<T>> {
        let values: Vec<T> = self.mesh.positions().iter().map(f).collect();
        self.fit.fit_field(&values).expect("one value per vertex")
    }

    /// Mean edge length (as f64).
    pub fn h(&self) -> f64 {
        to_f64(self.mesh.mean_edge_length())
    }
}

/// Uniform random barycentric weights strictly inside a triangle.
pub fn random_bary<T: Real>(rng: &mut ChaCha8Rng) -> [T; 3] {
    let (mut a, mut b): (f64, f64) = (rng.r#gen(), rng.r#gen());
    if a + b > 1.0 {
        (a, b) = (1.0 - a, 1.0 - b);
    }
    let a = 0.01 + 0.98 * a;
    let b = 0.01 + 0.98 * b;
    let (a, b) = if a + b > 0.99 {
        (a * 0.99 / (a + b), b * 0.99 / (a + b))
    } else {
        (a, b)
    };
    [lit(1.0 - a - b), lit(a), lit(b)]
}

/// `n` random points on random faces (seeded).
pub fn random_points<T: Real>(mesh: &TriMesh<T>, n: usize, seed: u64) -> Vec<SurfacePoint<T>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| SurfacePoint {
            face: FaceId(rng.gen_range(0..mesh.n_faces() as u32)),
            bary: random_bary(&mut rng),
        })
        .collect()
}

/// `k` random points in every face listed.
pub fn points_in_faces<T: Real>(faces: &[FaceId], k: usize, seed: u64) -> Vec<SurfacePoint<T>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    faces
        .iter()
        .flat_map(|&face| {
            (0..k)
                .map(|_| SurfacePoint {
                    face,
                    bary: random_bary(&mut rng),
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Observed order `log(e_coarse/e_fine)/log(h_coarse/h_fine)` of a ladder.
pub fn orders(h: &[f64], e: &[f64]) -> Vec<f64> {
    (1..h.len())
        .map(|k| (e[k - 1] / e[k]).ln() / (h[k - 1] / h[k]).ln())
        .collect()
}

pub fn v64<T: Real>(v: &Vector3<T>) -> Vector3<f64> {
    Vector3::new(to_f64(v.x), to_f64(v.y), to_f64(v.z))
}
