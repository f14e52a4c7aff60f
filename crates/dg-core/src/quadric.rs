//! Quadratic polynomial patches and fields, and their affine reparametrization.
//!
//! Both use the monomial basis `(1, s, t, s², st, t²)`:
//! `q(s, t) = c0 + c1 s + c2 t + c3 s² + c4 st + c5 t²`. A quadratic composed with an affine map
//! of the parameter plane is again quadratic; [`Quadric::compose_affine`] expands the new
//! coefficients in closed form, which is what the blending step of the paper (§4.2) needs.

use core::ops::{Add, Mul};

use crate::{
    FieldJet, LocalField, LocalParametrization, Matrix2, Real, SurfaceJet, Vector2, Vector3,
};

/// An affine map of the parameter plane, `(s, t) = origin + linear · (u, v)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineMap2<T: Real> {
    /// Image of `(u, v) = (0, 0)`.
    pub origin: Vector2<T>,
    /// The linear part.
    pub linear: Matrix2<T>,
}

impl<T: Real> AffineMap2<T> {
    /// The map `(u, v) ↦ origin + linear · (u, v)`.
    pub fn new(origin: Vector2<T>, linear: Matrix2<T>) -> Self {
        Self { origin, linear }
    }

    /// The identity map.
    pub fn identity() -> Self {
        Self {
            origin: Vector2::zeros(),
            linear: Matrix2::identity(),
        }
    }

    /// Applies the map to a parameter point.
    pub fn apply(&self, uv: Vector2<T>) -> Vector2<T> {
        self.origin + self.linear * uv
    }
}

/// The coefficients of `q ∘ map`, for coefficients in any vector space `V` over `T`.
fn compose_coefficients<T, V>(c: &[V; 6], map: &AffineMap2<T>) -> [V; 6]
where
    T: Real,
    V: Copy + Add<Output = V> + Mul<T, Output = V>,
{
    let two = T::one() + T::one();
    let (o0, o1) = (map.origin.x, map.origin.y);
    let a = &map.linear;
    let (a00, a01, a10, a11) = (a[(0, 0)], a[(0, 1)], a[(1, 0)], a[(1, 1)]);
    // Value and gradient at the new origin.
    let value =
        c[0] + c[1] * o0 + c[2] * o1 + c[3] * (o0 * o0) + c[4] * (o0 * o1) + c[5] * (o1 * o1);
    let q_s = c[1] + c[3] * (two * o0) + c[4] * o1;
    let q_t = c[2] + c[4] * o0 + c[5] * (two * o1);
    // The quadratic form is unchanged by the translation; the linear part acts on it.
    [
        value,
        q_s * a00 + q_t * a10,
        q_s * a01 + q_t * a11,
        c[3] * (a00 * a00) + c[4] * (a00 * a10) + c[5] * (a10 * a10),
        c[3] * (two * a00 * a01) + c[4] * (a00 * a11 + a01 * a10) + c[5] * (two * a10 * a11),
        c[3] * (a01 * a01) + c[4] * (a01 * a11) + c[5] * (a11 * a11),
    ]
}

fn evaluate<T: Real, V>(c: &[V; 6], s: T, t: T) -> V
where
    V: Copy + Add<Output = V> + Mul<T, Output = V>,
{
    c[0] + c[1] * s + c[2] * t + c[3] * (s * s) + c[4] * (s * t) + c[5] * (t * t)
}

/// `(value, d/ds, d/dt, d²/ds², d²/dsdt, d²/dt²)` of a quadratic at `(s, t)`.
fn jet_components<T: Real, V>(c: &[V; 6], s: T, t: T) -> [V; 6]
where
    V: Copy + Add<Output = V> + Mul<T, Output = V>,
{
    let two = T::one() + T::one();
    [
        evaluate(c, s, t),
        c[1] + c[3] * (two * s) + c[4] * t,
        c[2] + c[4] * s + c[5] * (two * t),
        c[3] * two,
        c[4],
        c[5] * two,
    ]
}

fn combine<T: Real, V>(terms: &[(T, &[V; 6])], zero: V) -> [V; 6]
where
    V: Copy + Add<Output = V> + Mul<T, Output = V>,
{
    let mut out = [zero; 6];
    for (w, c) in terms {
        for k in 0..6 {
            out[k] = out[k] + c[k] * *w;
        }
    }
    out
}

/// A vector-valued quadratic patch `x(s, t) = c0 + c1 s + c2 t + c3 s² + c4 st + c5 t²` in R³.
///
/// ```
/// use dg_core::{AffineMap2, LocalParametrization, Matrix2, Quadric, Vector2, Vector3};
/// // The paraboloid z = (s² + t²) / 2.
/// let q = Quadric::new([
///     Vector3::zeros(), Vector3::x(), Vector3::y(),
///     Vector3::new(0.0, 0.0, 0.5), Vector3::zeros(), Vector3::new(0.0, 0.0, 0.5),
/// ]);
/// let map = AffineMap2::new(Vector2::new(0.5, -1.0), Matrix2::new(0.0, -1.0, 2.0, 0.5));
/// let composed = q.compose_affine(&map);
/// let uv = Vector2::new(0.3, 0.7);
/// let st = map.apply(uv);
/// assert!((composed.point(uv.x, uv.y) - q.point(st.x, st.y)).norm() < 1e-14);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadric<T: Real> {
    /// Coefficients of `1, s, t, s², st, t²`.
    pub coeffs: [Vector3<T>; 6],
}

impl<T: Real> Quadric<T> {
    /// A quadric from its six coefficients.
    pub fn new(coeffs: [Vector3<T>; 6]) -> Self {
        Self { coeffs }
    }

    /// The zero patch (useful as the start of a blend).
    pub fn zero() -> Self {
        Self {
            coeffs: [Vector3::zeros(); 6],
        }
    }

    /// The point `x(s, t)`.
    pub fn eval(&self, s: T, t: T) -> Vector3<T> {
        evaluate(&self.coeffs, s, t)
    }

    /// `x ∘ map`: the quadric in the parameters `(u, v)` of the affine map, in closed form.
    pub fn compose_affine(&self, map: &AffineMap2<T>) -> Self {
        Self {
            coeffs: compose_coefficients(&self.coeffs, map),
        }
    }

    /// `Σ w_k q_k`, coefficient-wise (the blend of §4.2 with barycentric weights).
    pub fn linear_combination(terms: &[(T, &Self)]) -> Self {
        let refs: Vec<(T, &[Vector3<T>; 6])> = terms.iter().map(|(w, q)| (*w, &q.coeffs)).collect();
        Self {
            coeffs: combine(&refs, Vector3::zeros()),
        }
    }

    /// `w0 q0 + w1 q1 + w2 q2` without allocating (the blending hot path).
    pub fn blend3(weights: [T; 3], quadrics: [&Self; 3]) -> Self {
        let mut coeffs = [Vector3::zeros(); 6];
        for k in 0..6 {
            coeffs[k] = quadrics[0].coeffs[k] * weights[0]
                + quadrics[1].coeffs[k] * weights[1]
                + quadrics[2].coeffs[k] * weights[2];
        }
        Self { coeffs }
    }
}

impl<T: Real> LocalParametrization<T> for Quadric<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let [x, x_s, x_t, x_ss, x_st, x_tt] = jet_components(&self.coeffs, s, t);
        SurfaceJet {
            x,
            x_s,
            x_t,
            x_ss,
            x_st,
            x_tt,
        }
    }

    fn point(&self, s: T, t: T) -> Vector3<T> {
        self.eval(s, t)
    }
}

/// A scalar quadratic field `f(s, t) = d0 + d1 s + d2 t + d3 s² + d4 st + d5 t²`.
///
/// ```
/// use dg_core::{LocalField, QuadraticField};
/// let f = QuadraticField::new([1.0, 2.0, 0.0, 0.0, 3.0, 0.0]); // 1 + 2s + 3st
/// let j = f.field_jet(1.0, 2.0);
/// assert_eq!((j.f, j.f_s, j.f_t, j.f_st), (9.0, 8.0, 3.0, 3.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadraticField<T: Real> {
    /// Coefficients of `1, s, t, s², st, t²`.
    pub coeffs: [T; 6],
}

impl<T: Real> QuadraticField<T> {
    /// A field from its six coefficients.
    pub fn new(coeffs: [T; 6]) -> Self {
        Self { coeffs }
    }

    /// The zero field.
    pub fn zero() -> Self {
        Self {
            coeffs: [T::zero(); 6],
        }
    }

    /// The value `f(s, t)`.
    pub fn eval(&self, s: T, t: T) -> T {
        evaluate(&self.coeffs, s, t)
    }

    /// `f ∘ map` in closed form.
    pub fn compose_affine(&self, map: &AffineMap2<T>) -> Self {
        Self {
            coeffs: compose_coefficients(&self.coeffs, map),
        }
    }

    /// `Σ w_k f_k`, coefficient-wise.
    pub fn linear_combination(terms: &[(T, &Self)]) -> Self {
        let refs: Vec<(T, &[T; 6])> = terms.iter().map(|(w, q)| (*w, &q.coeffs)).collect();
        Self {
            coeffs: combine(&refs, T::zero()),
        }
    }

    /// `w0 f0 + w1 f1 + w2 f2` without allocating.
    pub fn blend3(weights: [T; 3], fields: [&Self; 3]) -> Self {
        let mut coeffs = [T::zero(); 6];
        for k in 0..6 {
            coeffs[k] = fields[0].coeffs[k] * weights[0]
                + fields[1].coeffs[k] * weights[1]
                + fields[2].coeffs[k] * weights[2];
        }
        Self { coeffs }
    }
}

impl<T: Real> LocalField<T> for QuadraticField<T> {
    fn field_jet(&self, s: T, t: T) -> FieldJet<T> {
        FieldJet::from_components(jet_components(&self.coeffs, s, t))
    }

    fn value(&self, s: T, t: T) -> T {
        self.eval(s, t)
    }
}
