use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector3, lit};

/// The axis-aligned ellipsoid `x²/a² + y²/b² + z²/c² = 1` about `center`, parametrized like the
/// sphere: `x = c + (a sin s cos t, b sin s sin t, c cos s)`, outward normal.
///
/// With `q = x²/a⁴ + y²/b⁴ + z²/c⁴` (relative to the centre): `K = 1 / (a²b²c² q²)` and
/// `H = (a² + b² + c² − |x|²) / (2 a²b²c² q^{3/2})`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid<T: Real> {
    /// Centre.
    pub center: Vector3<T>,
    /// Semi-axes `(a, b, c)` along x, y, z (positive).
    pub axes: Vector3<T>,
}

impl<T: Real> Ellipsoid<T> {
    /// The ellipsoid with the given centre and semi-axes.
    pub fn new(center: Vector3<T>, axes: Vector3<T>) -> Self {
        Self { center, axes }
    }

    fn gradient_of_implicit(&self, s: T, t: T) -> Vector3<T> {
        let p = self.point(s, t) - self.center;
        let a = &self.axes;
        Vector3::new(p.x / (a.x * a.x), p.y / (a.y * a.y), p.z / (a.z * a.z))
    }
}

impl<T: Real> LocalParametrization<T> for Ellipsoid<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let a = &self.axes;
        let (ss, cs) = s.sin_cos();
        let (st, ct) = t.sin_cos();
        let z = T::zero();
        let scale = |v: Vector3<T>| Vector3::new(v.x * a.x, v.y * a.y, v.z * a.z);
        SurfaceJet {
            x: self.center + scale(Vector3::new(ss * ct, ss * st, cs)),
            x_s: scale(Vector3::new(cs * ct, cs * st, -ss)),
            x_t: scale(Vector3::new(-ss * st, ss * ct, z)),
            x_ss: scale(Vector3::new(-ss * ct, -ss * st, -cs)),
            x_st: scale(Vector3::new(-cs * st, cs * ct, z)),
            x_tt: scale(Vector3::new(-ss * ct, -ss * st, z)),
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Ellipsoid<T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        self.gradient_of_implicit(s, t).normalize()
    }

    fn exact_principal_curvatures(&self, s: T, t: T) -> (T, T) {
        let h = self.exact_mean_curvature(s, t);
        let k = self.exact_gaussian_curvature(s, t);
        let root = (h * h - k).max(T::zero()).sqrt();
        (h + root, h - root)
    }

    fn exact_gaussian_curvature(&self, s: T, t: T) -> T {
        let q = self.gradient_of_implicit(s, t).norm_squared();
        let a = &self.axes;
        let abc2 = (a.x * a.y * a.z).powi(2);
        T::one() / (abc2 * q * q)
    }

    fn exact_mean_curvature(&self, s: T, t: T) -> T {
        let p = self.point(s, t) - self.center;
        let q = self.gradient_of_implicit(s, t).norm_squared();
        let a = &self.axes;
        let abc2 = (a.x * a.y * a.z).powi(2);
        (a.norm_squared() - p.norm_squared()) / ((T::one() + T::one()) * abc2 * q * q.sqrt())
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([lit(0.2), -T::pi()], [T::pi() - lit(0.2), T::pi()])
    }
}
