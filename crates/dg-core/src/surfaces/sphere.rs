use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector2, Vector3, lit};

/// The sphere of radius `radius` about `center`, parametrized by polar angle `s = θ ∈ (0, π)`
/// and azimuth `t = φ`: `x = c + R (sin θ cos φ, sin θ sin φ, cos θ)`, outward normal.
/// `k1 = k2 = H = 1/R`, `K = 1/R²`; geodesic distance is the great-circle distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere<T: Real> {
    /// Centre.
    pub center: Vector3<T>,
    /// Radius (positive).
    pub radius: T,
}

impl<T: Real> Sphere<T> {
    /// The sphere about `center` with `radius`.
    pub fn new(center: Vector3<T>, radius: T) -> Self {
        Self { center, radius }
    }

    /// The parameters `(θ, φ)` of the radial projection of `p` onto the sphere.
    pub fn parameters_of(&self, p: &Vector3<T>) -> Vector2<T> {
        let d = p - self.center;
        Vector2::new(d.xy().norm().atan2(d.z), d.y.atan2(d.x))
    }

    /// Great-circle distance between the radial projections of two points.
    pub fn great_circle_distance(&self, p: &Vector3<T>, q: &Vector3<T>) -> T {
        let (a, b) = (p - self.center, q - self.center);
        self.radius * a.cross(&b).norm().atan2(a.dot(&b))
    }
}

impl<T: Real> LocalParametrization<T> for Sphere<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let r = self.radius;
        let (st, ct) = s.sin_cos();
        let (sp, cp) = t.sin_cos();
        let radial = Vector3::new(st * cp, st * sp, ct);
        SurfaceJet {
            x: self.center + radial * r,
            x_s: Vector3::new(ct * cp, ct * sp, -st) * r,
            x_t: Vector3::new(-st * sp, st * cp, T::zero()) * r,
            x_ss: -radial * r,
            x_st: Vector3::new(-ct * sp, ct * cp, T::zero()) * r,
            x_tt: Vector3::new(-st * cp, -st * sp, T::zero()) * r,
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Sphere<T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        let (st, ct) = s.sin_cos();
        let (sp, cp) = t.sin_cos();
        Vector3::new(st * cp, st * sp, ct)
    }

    fn exact_principal_curvatures(&self, _s: T, _t: T) -> (T, T) {
        (T::one() / self.radius, T::one() / self.radius)
    }

    fn exact_geodesic_distance(&self, a: Vector2<T>, b: Vector2<T>) -> Option<T> {
        Some(self.great_circle_distance(&self.point(a.x, a.y), &self.point(b.x, b.y)))
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([lit(0.2), -T::pi()], [T::pi() - lit(0.2), T::pi()])
    }
}
