use crate::{AnalyticSurface, LocalParametrization, Real, SurfaceJet, Vector3, lit};

/// Height functions for [`MongePatch`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum HeightFunction<T: Real> {
    /// `h = (a s² + b t²) / 2` with `a, b` of one sign.
    EllipticParaboloid {
        /// Curvature along s at the origin.
        a: T,
        /// Curvature along t at the origin.
        b: T,
    },
    /// `h = (a s² − b t²) / 2` with `a, b > 0`.
    HyperbolicParaboloid {
        /// Curvature along s at the origin.
        a: T,
        /// Minus the curvature along t at the origin.
        b: T,
    },
    /// The monkey saddle `h = a (s³ − 3 s t²)` (flat point at the origin).
    MonkeySaddle {
        /// Amplitude.
        a: T,
    },
}

impl<T: Real> HeightFunction<T> {
    /// `(h, h_s, h_t, h_ss, h_st, h_tt)` at `(s, t)`.
    pub fn jet(&self, s: T, t: T) -> [T; 6] {
        let two: T = lit(2.0);
        let three: T = lit(3.0);
        let six: T = lit(6.0);
        let z = T::zero();
        match *self {
            Self::EllipticParaboloid { a, b } => {
                [(a * s * s + b * t * t) / two, a * s, b * t, a, z, b]
            }
            Self::HyperbolicParaboloid { a, b } => {
                [(a * s * s - b * t * t) / two, a * s, -b * t, a, z, -b]
            }
            Self::MonkeySaddle { a } => [
                a * (s * s * s - three * s * t * t),
                a * three * (s * s - t * t),
                -a * six * s * t,
                a * six * s,
                -a * six * t,
                -a * six * s,
            ],
        }
    }
}

/// A graph `x = origin + (s, t, h(s, t))` with the upward normal `(−h_s, −h_t, 1) / W`,
/// `W = sqrt(1 + h_s² + h_t²)`. Closed forms of the Monge patch:
/// `K = (h_ss h_tt − h_st²) / W⁴`,
/// `H = −((1 + h_t²) h_ss − 2 h_s h_t h_st + (1 + h_s²) h_tt) / (2 W³)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MongePatch<T: Real> {
    /// Translation of the graph.
    pub origin: Vector3<T>,
    /// The height function.
    pub height: HeightFunction<T>,
}

impl<T: Real> MongePatch<T> {
    /// The graph of `height` translated by `origin`.
    pub fn new(origin: Vector3<T>, height: HeightFunction<T>) -> Self {
        Self { origin, height }
    }
}

impl<T: Real> LocalParametrization<T> for MongePatch<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let [h, hs, ht, hss, hst, htt] = self.height.jet(s, t);
        let (z, o) = (T::zero(), T::one());
        SurfaceJet {
            x: self.origin + Vector3::new(s, t, h),
            x_s: Vector3::new(o, z, hs),
            x_t: Vector3::new(z, o, ht),
            x_ss: Vector3::new(z, z, hss),
            x_st: Vector3::new(z, z, hst),
            x_tt: Vector3::new(z, z, htt),
        }
    }
}

impl<T: Real> AnalyticSurface<T> for MongePatch<T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        let [_, hs, ht, ..] = self.height.jet(s, t);
        Vector3::new(-hs, -ht, T::one()).normalize()
    }

    fn exact_principal_curvatures(&self, s: T, t: T) -> (T, T) {
        let h = self.exact_mean_curvature(s, t);
        let k = self.exact_gaussian_curvature(s, t);
        let root = (h * h - k).max(T::zero()).sqrt();
        (h + root, h - root)
    }

    fn exact_gaussian_curvature(&self, s: T, t: T) -> T {
        let [_, hs, ht, hss, hst, htt] = self.height.jet(s, t);
        let w2 = T::one() + hs * hs + ht * ht;
        (hss * htt - hst * hst) / (w2 * w2)
    }

    fn exact_mean_curvature(&self, s: T, t: T) -> T {
        let [_, hs, ht, hss, hst, htt] = self.height.jet(s, t);
        let w2 = T::one() + hs * hs + ht * ht;
        let two: T = lit(2.0);
        -((T::one() + ht * ht) * hss - two * hs * ht * hst + (T::one() + hs * hs) * htt)
            / (two * w2 * w2.sqrt())
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        ([-T::one(), -T::one()], [T::one(), T::one()])
    }
}
