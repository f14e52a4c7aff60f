use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector2, Vector3};

/// The torus about the z axis through `center` with major radius `major` (R) and minor radius
/// `minor` (r < R): `x = c + ((R + r cos t) cos s, (R + r cos t) sin s, r sin t)`, outward normal.
/// `k1 = 1/r`, `k2 = cos t / (R + r cos t)`, `K = cos t / (r (R + r cos t))`,
/// `H = (R + 2 r cos t) / (2 r (R + r cos t))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus<T: Real> {
    /// Centre.
    pub center: Vector3<T>,
    /// Major radius R.
    pub major: T,
    /// Minor radius r.
    pub minor: T,
}

impl<T: Real> Torus<T> {
    /// The torus with the given centre and radii (`0 < minor < major`).
    pub fn new(center: Vector3<T>, major: T, minor: T) -> Self {
        Self {
            center,
            major,
            minor,
        }
    }

    /// The parameters `(s, t) = (u, v)` of the nearest point of the torus to `p` (exact: the
    /// nearest point lies on the meridian circle through `p`).
    pub fn parameters_of(&self, p: &Vector3<T>) -> Vector2<T> {
        let d = p - self.center;
        let rho = d.xy().norm();
        Vector2::new(d.y.atan2(d.x), d.z.atan2(rho - self.major))
    }
}

impl<T: Real> LocalParametrization<T> for Torus<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let (big, r) = (self.major, self.minor);
        let (su, cu) = s.sin_cos();
        let (sv, cv) = t.sin_cos();
        let w = big + r * cv;
        let z = T::zero();
        SurfaceJet {
            x: self.center + Vector3::new(w * cu, w * su, r * sv),
            x_s: Vector3::new(-w * su, w * cu, z),
            x_t: Vector3::new(-r * sv * cu, -r * sv * su, r * cv),
            x_ss: Vector3::new(-w * cu, -w * su, z),
            x_st: Vector3::new(r * sv * su, -r * sv * cu, z),
            x_tt: Vector3::new(-r * cv * cu, -r * cv * su, -r * sv),
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Torus<T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        let (su, cu) = s.sin_cos();
        let (sv, cv) = t.sin_cos();
        Vector3::new(cv * cu, cv * su, sv)
    }

    fn exact_principal_curvatures(&self, _s: T, t: T) -> (T, T) {
        let cv = t.cos();
        let a = T::one() / self.minor;
        let b = cv / (self.major + self.minor * cv);
        (a.max(b), a.min(b))
    }

    fn exact_gaussian_curvature(&self, _s: T, t: T) -> T {
        let cv = t.cos();
        cv / (self.minor * (self.major + self.minor * cv))
    }

    fn exact_mean_curvature(&self, _s: T, t: T) -> T {
        let cv = t.cos();
        let two = T::one() + T::one();
        (self.major + two * self.minor * cv) / (two * self.minor * (self.major + self.minor * cv))
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([-T::pi(), -T::pi()], [T::pi(), T::pi()])
    }
}
