use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector2, Vector3};

/// The circular cylinder of radius `radius` about the z axis through `base`:
/// `x = base + (R cos s, R sin s, t)`, outward normal. `k1 = 1/R`, `k2 = 0`, `K = 0`,
/// `H = 1/(2R)`; geodesic distance is that of the unrolled strip (shortest way around).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder<T: Real> {
    /// A point on the axis.
    pub base: Vector3<T>,
    /// Radius (positive).
    pub radius: T,
}

impl<T: Real> Cylinder<T> {
    /// The cylinder about the vertical axis through `base`.
    pub fn new(base: Vector3<T>, radius: T) -> Self {
        Self { base, radius }
    }
}

impl<T: Real> LocalParametrization<T> for Cylinder<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let r = self.radius;
        let (ss, cs) = s.sin_cos();
        let z = T::zero();
        SurfaceJet {
            x: self.base + Vector3::new(r * cs, r * ss, t),
            x_s: Vector3::new(-r * ss, r * cs, z),
            x_t: Vector3::new(z, z, T::one()),
            x_ss: Vector3::new(-r * cs, -r * ss, z),
            x_st: Vector3::zeros(),
            x_tt: Vector3::zeros(),
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Cylinder<T> {
    fn exact_normal(&self, s: T, _t: T) -> Vector3<T> {
        let (ss, cs) = s.sin_cos();
        Vector3::new(cs, ss, T::zero())
    }

    fn exact_principal_curvatures(&self, _s: T, _t: T) -> (T, T) {
        (T::one() / self.radius, T::zero())
    }

    fn exact_geodesic_distance(&self, a: Vector2<T>, b: Vector2<T>) -> Option<T> {
        let two_pi = T::two_pi();
        let mut dphi = (b.x - a.x) % two_pi;
        if dphi < T::zero() {
            dphi += two_pi;
        }
        let dphi = dphi.min(two_pi - dphi);
        Some((self.radius * dphi).hypot(b.y - a.y))
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([-T::pi(), -T::one()], [T::pi(), T::one()])
    }
}
