use crate::{
    AffineMap2, AnalyticSurface, LocalParametrization, Matrix3, Real, SurfaceJet, Vector2, Vector3,
};

/// A surface moved by a similarity `x ↦ scale · rotation · x + translation`.
///
/// Vectors rotate, curvatures scale by `1/scale`, distances by `scale` (`scale > 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transformed<P, T: Real> {
    /// The surface being moved.
    pub inner: P,
    /// A rotation matrix (orthogonal, determinant +1).
    pub rotation: Matrix3<T>,
    /// Translation applied after rotation and scaling.
    pub translation: Vector3<T>,
    /// Uniform scale factor (positive).
    pub scale: T,
}

impl<P, T: Real> Transformed<P, T> {
    /// `inner` moved by the given similarity.
    pub fn new(inner: P, rotation: Matrix3<T>, translation: Vector3<T>, scale: T) -> Self {
        Self {
            inner,
            rotation,
            translation,
            scale,
        }
    }

    /// Applies the similarity to a point.
    pub fn transform_point(&self, p: &Vector3<T>) -> Vector3<T> {
        self.rotation * p * self.scale + self.translation
    }

    /// Applies the linear part (without scale) to a direction.
    pub fn rotate(&self, v: &Vector3<T>) -> Vector3<T> {
        self.rotation * v
    }
}

impl<P: LocalParametrization<T>, T: Real> LocalParametrization<T> for Transformed<P, T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let j = self.inner.jet(s, t);
        let m = self.rotation * self.scale;
        SurfaceJet {
            x: m * j.x + self.translation,
            x_s: m * j.x_s,
            x_t: m * j.x_t,
            x_ss: m * j.x_ss,
            x_st: m * j.x_st,
            x_tt: m * j.x_tt,
        }
    }
}

impl<P: AnalyticSurface<T>, T: Real> AnalyticSurface<T> for Transformed<P, T> {
    fn exact_normal(&self, s: T, t: T) -> Vector3<T> {
        self.rotation * self.inner.exact_normal(s, t)
    }

    fn exact_principal_curvatures(&self, s: T, t: T) -> (T, T) {
        let (k1, k2) = self.inner.exact_principal_curvatures(s, t);
        (k1 / self.scale, k2 / self.scale)
    }

    fn exact_geodesic_distance(&self, a: Vector2<T>, b: Vector2<T>) -> Option<T> {
        self.inner
            .exact_geodesic_distance(a, b)
            .map(|d| d * self.scale)
    }

    fn sampling_domain(&self) -> ([T; 2], [T; 2]) {
        self.inner.sampling_domain()
    }
}

/// A surface with its parameters changed by an affine map: `y(u, v) = x(map(u, v))`.
///
/// A map with negative determinant reverses the orientation (normal and `H` change sign).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reparametrized<P, T: Real> {
    /// The original patch.
    pub inner: P,
    /// `(s, t) = map(u, v)`.
    pub map: AffineMap2<T>,
}

impl<P, T: Real> Reparametrized<P, T> {
    /// `inner ∘ map`.
    pub fn new(inner: P, map: AffineMap2<T>) -> Self {
        Self { inner, map }
    }
}

impl<P: LocalParametrization<T>, T: Real> LocalParametrization<T> for Reparametrized<P, T> {
    fn jet(&self, u: T, v: T) -> SurfaceJet<T> {
        let st = self.map.apply(Vector2::new(u, v));
        self.inner.jet(st.x, st.y).reparametrize(&self.map.linear)
    }
}
