//! Analytic surfaces with closed-form truth, for verifying code against known answers.
//!
//! Every surface implements [`LocalParametrization`] (oriented with outward normals where the
//! surface bounds a solid, upward for graphs) and [`AnalyticSurface`], whose closed forms are
//! written independently of the operators in [`crate::operators`], so comparing the two is a
//! real test.

mod cylinder;
mod ellipsoid;
mod helicoid;
mod monge;
mod plane;
mod sphere;
mod torus;
mod transform;

pub use cylinder::Cylinder;
pub use ellipsoid::Ellipsoid;
pub use helicoid::Helicoid;
pub use monge::{HeightFunction, MongePatch};
pub use plane::Plane;
pub use sphere::Sphere;
pub use torus::Torus;
pub use transform::{Reparametrized, Transformed};

use crate::{LocalParametrization, Real, Vector2, Vector3};

/// A parametrized surface whose normal, curvatures and (where known) geodesic distances are
/// known in closed form.
pub trait AnalyticSurface<T: Real>: LocalParametrization<T> {
    /// Exact unit normal at `(s, t)`, oriented like `x_s × x_t`.
    fn exact_normal(&self, s: T, t: T) -> Vector3<T>;

    /// Exact principal curvatures `(k1, k2)` with `k1 ≥ k2`, signed like the crate convention.
    fn exact_principal_curvatures(&self, s: T, t: T) -> (T, T);

    /// Exact Gaussian curvature.
    fn exact_gaussian_curvature(&self, s: T, t: T) -> T {
        let (k1, k2) = self.exact_principal_curvatures(s, t);
        k1 * k2
    }

    /// Exact mean curvature.
    fn exact_mean_curvature(&self, s: T, t: T) -> T {
        let (k1, k2) = self.exact_principal_curvatures(s, t);
        (k1 + k2) / (T::one() + T::one())
    }

    /// Exact geodesic distance between two parameter points, where known in closed form.
    fn exact_geodesic_distance(&self, _a: Vector2<T>, _b: Vector2<T>) -> Option<T> {
        None
    }

    /// A parameter box `([s_min, t_min], [s_max, t_max])` away from singularities of the
    /// parametrization, for random sampling in tests.
    fn sampling_domain(&self) -> ([T; 2], [T; 2]);
}
