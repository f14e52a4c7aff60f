//! [proptest] strategies for property tests of code built on dg-core (feature `proptest`):
//! random vectors, rigid motions, points of a parameter box, polynomial coefficients and
//! analytic surfaces with closed-form truth. dg-core's own property tests use these.
//!
//! A user's property test: the mean curvature of any sphere is the inverse radius at any of
//! its parameter points, whatever the rigid motion.
//!
//! ```
//! use dg_core::strategies::{point_in, rigid_motion, sphere};
//! use dg_core::{AnalyticSurface, JetGeometry, LocalParametrization, Transformed};
//! use proptest::prelude::*;
//!
//! proptest!(|(s in sphere::<f64>(), motion in rigid_motion::<f64>(5.0), ab in (0.0..1.0, 0.0..1.0))| {
//!     let r = s.radius;
//!     let (st_lo, st_hi) = s.sampling_domain();
//!     let (u, v) = point_in((st_lo, st_hi), ab);
//!     let moved = Transformed::new(s, motion.0, motion.1, 1.0);
//!     let h = JetGeometry::try_new(&moved.jet(u, v)).unwrap().mean_curvature();
//!     prop_assert!((h * r - 1.0).abs() < 1e-10);
//! });
//! ```

use proptest::prelude::*;

use crate::{Ellipsoid, Matrix3, Real, Sphere, Torus, Vector3, lit};

/// A vector with components in `[-range, range)`.
pub fn vector(range: f64) -> impl Strategy<Value = [f64; 3]> {
    [-range..range, -range..range, -range..range]
}

/// A rotation (from three Euler angles) and a translation with components in
/// `[-range, range)`.
pub fn rigid_motion<T: Real>(range: f64) -> impl Strategy<Value = (Matrix3<T>, Vector3<T>)> {
    let angle = -std::f64::consts::PI..std::f64::consts::PI;
    ((angle.clone(), angle.clone(), angle), vector(range)).prop_map(|((a, b, c), t)| {
        (
            nalgebra::Rotation3::from_euler_angles(a, b, c)
                .matrix()
                .map(lit),
            Vector3::new(lit(t[0]), lit(t[1]), lit(t[2])),
        )
    })
}

/// Maps `(a, b) ∈ [0, 1]²` into the parameter box `(lo, hi)` (e.g.
/// [`AnalyticSurface::sampling_domain`](crate::AnalyticSurface::sampling_domain)).
pub fn point_in<T: Real>(domain: ([T; 2], [T; 2]), ab: (f64, f64)) -> (T, T) {
    let (lo, hi) = domain;
    (
        lo[0] + (hi[0] - lo[0]) * lit(ab.0),
        lo[1] + (hi[1] - lo[1]) * lit(ab.1),
    )
}

/// `n` coefficients in `[-range, range)` (e.g. `n_monomials(degree)` of a height patch).
pub fn coefficients(n: usize, range: f64) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-range..range, n)
}

/// The six vector coefficients of a [`Quadric`](crate::Quadric) (origin, then the
/// coefficients of `s, t, s², st, t²`), components in `[-range, range)`.
pub fn quadric_coefficients(range: f64) -> impl Strategy<Value = [[f64; 3]; 6]> {
    [
        vector(range),
        vector(range),
        vector(range),
        vector(range),
        vector(range),
        vector(range),
    ]
}

/// A sphere with its center in `[-1, 1)³` and a radius in `[0.1, 10)`.
pub fn sphere<T: Real>() -> impl Strategy<Value = Sphere<T>> {
    (vector(1.0), 0.1..10.0f64).prop_map(|(c, r)| Sphere::new(v3(c), lit(r)))
}

/// A ring torus: major radius in `[1, 5)`, minor radius between 10% and 90% of it.
pub fn torus<T: Real>() -> impl Strategy<Value = Torus<T>> {
    (vector(1.0), 1.0..5.0f64, 0.1..0.9f64)
        .prop_map(|(c, big, ratio)| Torus::new(v3(c), lit(big), lit(big * ratio)))
}

/// An ellipsoid with semi-axes in `[0.5, 3)`.
pub fn ellipsoid<T: Real>() -> impl Strategy<Value = Ellipsoid<T>> {
    (vector(1.0), [0.5..3.0f64, 0.5..3.0, 0.5..3.0])
        .prop_map(|(c, axes)| Ellipsoid::new(v3(c), v3(axes)))
}

fn v3<T: Real>(a: [f64; 3]) -> Vector3<T> {
    Vector3::new(lit(a[0]), lit(a[1]), lit(a[2]))
}
