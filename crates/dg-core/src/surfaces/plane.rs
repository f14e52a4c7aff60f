use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector2, Vector3};

/// The plane `x(s, t) = origin + s·u + t·v` for independent (not necessarily orthonormal)
/// vectors `u`, `v`. Flat: `K = H = 0`; geodesic distance is the Euclidean distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane<T: Real> {
    /// The point at `(0, 0)`.
    pub origin: Vector3<T>,
    /// `x_s`.
    pub u: Vector3<T>,
    /// `x_t`.
    pub v: Vector3<T>,
}

impl<T: Real> Plane<T> {
    /// The plane through `origin` spanned by `u` and `v`.
    pub fn new(origin: Vector3<T>, u: Vector3<T>, v: Vector3<T>) -> Self {
        Self { origin, u, v }
    }

    /// The plane `z = 0` with the identity parametrization.
    pub fn xy() -> Self {
        Self::new(Vector3::zeros(), Vector3::x(), Vector3::y())
    }
}

impl<T: Real> LocalParametrization<T> for Plane<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let z = Vector3::zeros();
        SurfaceJet {
            x: self.origin + self.u * s + self.v * t,
            x_s: self.u,
            x_t: self.v,
            x_ss: z,
            x_st: z,
            x_tt: z,
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Plane<T> {
    fn exact_normal(&self, _s: T, _t: T) -> Vector3<T> {
        self.u.cross(&self.v).normalize()
    }

    fn exact_principal_curvatures(&self, _s: T, _t: T) -> (T, T) {
        (T::zero(), T::zero())
    }

    fn exact_geodesic_distance(&self, a: Vector2<T>, b: Vector2<T>) -> Option<T> {
        let d = b - a;
        Some((self.u * d.x + self.v * d.y).norm())
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([-T::one(), -T::one()], [T::one(), T::one()])
    }
}
