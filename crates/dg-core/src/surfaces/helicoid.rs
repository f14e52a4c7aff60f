use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector3, lit};

/// The helicoid `x = (s cos t, s sin t, pitch · t)`, a minimal surface:
/// `H = 0`, `K = −c² / (c² + s²)²`, `k1,2 = ±c / (c² + s²)` with `c = pitch`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helicoid<T: Real> {
    /// Rise per radian, `c ≠ 0`.
    pub pitch: T,
}

impl<T: Real> Helicoid<T> {
    /// The helicoid with the given pitch.
    pub fn new(pitch: T) -> Self {
        Self { pitch }
    }
}

impl<T: Real> LocalParametrization<T> for Helicoid<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let (st, ct) = t.sin_cos();
        let z = T::zero();
        SurfaceJet {
            x: Vector3::new(s * ct, s * st, self.pitch * t),
            x_s: Vector3::new(ct, st, z),
            x_t: Vector3::new(-s * st, s * ct, self.pitch),
            x_ss: Vector3::zeros(),
            x_st: Vector3::new(-st, ct, z),
            x_tt: Vector3::new(-s * ct, -s * st, z),
        }
    }
}

impl<T: Real> AnalyticSurface<T> for Helicoid<T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        let (st, ct) = t.sin_cos();
        let c = self.pitch;
        Vector3::new(c * st, -c * ct, s) / (c * c + s * s).sqrt()
    }

    fn exact_principal_curvatures(&self, s: T, _t: T) -> (T, T) {
        let c = self.pitch;
        let k = c.abs() / (c * c + s * s);
        (k, -k)
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([-lit::<T>(2.0), -T::pi()], [lit(2.0), T::pi()])
    }
}
