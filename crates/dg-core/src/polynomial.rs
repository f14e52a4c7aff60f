//! Polynomial height patches and scalar fields of degree 2, 3 and 4 over a tangent frame.
//!
//! Both are written in the scaled monomials of a [`MonomialBasis`]: with scale `h > 0` and
//! degree `D ∈ {1, 2, 3, 4}`, `m_ab(s, t) = (s/h)^a (t/h)^b` for `1 ≤ a + b ≤ D`, ordered by
//! total degree and, within one degree, by decreasing power of `s`:
//!
//! ```text
//! s, t | s², st, t² | s³, s²t, st², t³ | s⁴, s³t, s²t², st³, t⁴
//! ```
//!
//! (`D(D+3)/2` monomials: 5, 9 and 14 for degrees 2, 3 and 4; no constant term.) The scale
//! keeps the coefficients of one size whatever the size of the mesh, so a least-squares fit
//! on them is conditioned by the shape of its stencil only, and nothing overflows at `1e±100`.
//!
//! - [`HeightPatch`]: `x(s, t) = v + s e1 + t e2 + z(s, t) n`, `z = Σ c_ab m_ab(s, t)`: a graph
//!   over the tangent plane `(e1, e2)` of a point `v` with unit normal `n` (METHOD-JETS
//!   step 7 of `docs/METHOD.md`).
//! - [`PolynomialField`]: `f(s, t) = f_0 + Σ c_ab m_ab(s, t)`.
//!
//! Their 2-jets at any `(s, t)` are closed-form ([`LocalParametrization`], [`LocalField`]).
//! The scale `h = 1` and degree 2 give the unscaled quadratic `(s, t, s², st, t²)` of
//! [`Quadric`](crate::Quadric) and [`QuadraticField`](crate::QuadraticField).

use crate::{FieldJet, LocalField, LocalParametrization, Real, SurfaceJet, Vector3, from_usize};

/// The largest supported degree.
pub const MAX_DEGREE: usize = 4;

/// The number of monomials of the largest degree (`4·7/2 = 14`).
pub const MAX_MONOMIALS: usize = 14;

/// The exponents `(a, b)` of the monomials, in basis order.
pub const EXPONENTS: [(u8, u8); MAX_MONOMIALS] = [
    (1, 0),
    (0, 1),
    (2, 0),
    (1, 1),
    (0, 2),
    (3, 0),
    (2, 1),
    (1, 2),
    (0, 3),
    (4, 0),
    (3, 1),
    (2, 2),
    (1, 3),
    (0, 4),
];

/// The scaled monomials `(s/h)^a (t/h)^b`, `1 ≤ a + b ≤ degree`, of a polynomial patch or field
/// (order in the [module docs](self)).
///
/// ```
/// use dg_core::MonomialBasis;
/// let basis = MonomialBasis::<f64>::new(4, 2.0);
/// assert_eq!(basis.len(), 14);
/// let mut m = [0.0; 14];
/// basis.values(1.0, 2.0, &mut m); // at the scaled point (s/h, t/h) = (1, 2)
/// assert_eq!(&m[..5], &[1.0, 2.0, 1.0, 2.0, 4.0]);
/// assert_eq!(m[13], 16.0); // (t/h)⁴
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonomialBasis<T: Real> {
    degree: u8,
    scale: T,
}

impl<T: Real> MonomialBasis<T> {
    /// The basis of `degree` (clamped to `1..=4`) with length scale `scale`.
    ///
    /// A scale that is not positive and finite is replaced by 1, so that evaluation never
    /// divides by zero (a fit chooses the scale; see mesh-fit).
    pub fn new(degree: usize, scale: T) -> Self {
        let scale = if scale > T::zero() && scale.is_finite() {
            scale
        } else {
            T::one()
        };
        Self {
            degree: degree.clamp(1, MAX_DEGREE) as u8,
            scale,
        }
    }

    /// The unscaled quadratic basis `(s, t, s², st, t²)` of the quadrics.
    pub fn quadratic() -> Self {
        Self::new(2, T::one())
    }

    /// The degree `D`.
    pub fn degree(&self) -> usize {
        usize::from(self.degree)
    }

    /// The length scale `h`.
    pub fn scale(&self) -> T {
        self.scale
    }

    /// The number of monomials, `D(D+3)/2`.
    pub fn len(&self) -> usize {
        n_monomials(self.degree())
    }

    /// Always `false`: a basis has at least the two linear monomials.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The values of the monomials at the *scaled* point `(u, v) = (s/h, t/h)`, written to
    /// `out[..len()]` (the rest of `out` is left alone).
    ///
    /// # Panics
    /// If `out` is shorter than [`len`](Self::len).
    #[inline]
    pub fn values(&self, u: T, v: T, out: &mut [T]) {
        let (u2, uv, v2) = (u * u, u * v, v * v);
        out[0] = u;
        out[1] = v;
        out[2] = u2;
        out[3] = uv;
        out[4] = v2;
        if self.degree >= 3 {
            out[5] = u2 * u;
            out[6] = u2 * v;
            out[7] = u * v2;
            out[8] = v2 * v;
        }
        if self.degree >= 4 {
            out[9] = u2 * u2;
            out[10] = u2 * uv;
            out[11] = u2 * v2;
            out[12] = uv * v2;
            out[13] = v2 * v2;
        }
    }

    /// The 2-jets of the monomials at the parameter point `(s, t)` (unscaled parameters):
    /// `jets[k] = (m_k, ∂_s m_k, ∂_t m_k, ∂_ss m_k, ∂_st m_k, ∂_tt m_k)`; entries beyond
    /// [`len`](Self::len) are zero.
    pub fn jets(&self, s: T, t: T) -> [[T; 6]; MAX_MONOMIALS] {
        let inv = T::one() / self.scale;
        let (u, v) = (s * inv, t * inv);
        // Powers u^0..u^4, v^0..v^4.
        let mut pu = [T::one(); MAX_DEGREE + 1];
        let mut pv = [T::one(); MAX_DEGREE + 1];
        for k in 1..=MAX_DEGREE {
            pu[k] = pu[k - 1] * u;
            pv[k] = pv[k - 1] * v;
        }
        let pow = |p: &[T; MAX_DEGREE + 1], e: i32| {
            if e < 0 { T::zero() } else { p[e as usize] }
        };
        let inv2 = inv * inv;
        let mut out = [[T::zero(); 6]; MAX_MONOMIALS];
        for (k, &(a, b)) in EXPONENTS.iter().enumerate().take(self.len()) {
            let (a, b) = (i32::from(a), i32::from(b));
            let (fa, fb) = (from_usize::<T>(a as usize), from_usize::<T>(b as usize));
            out[k] = [
                pow(&pu, a) * pow(&pv, b),
                fa * pow(&pu, a - 1) * pow(&pv, b) * inv,
                fb * pow(&pu, a) * pow(&pv, b - 1) * inv,
                fa * (fa - T::one()) * pow(&pu, a - 2) * pow(&pv, b) * inv2,
                fa * fb * pow(&pu, a - 1) * pow(&pv, b - 1) * inv2,
                fb * (fb - T::one()) * pow(&pu, a) * pow(&pv, b - 2) * inv2,
            ];
        }
        out
    }

    /// `(p, p_s, p_t, p_ss, p_st, p_tt)` of `p = Σ_k coeffs[k] m_k` at `(s, t)`.
    pub fn combine_jets(&self, coeffs: &[T; MAX_MONOMIALS], s: T, t: T) -> [T; 6] {
        let jets = self.jets(s, t);
        let mut out = [T::zero(); 6];
        for (c, j) in coeffs.iter().zip(&jets).take(self.len()) {
            for d in 0..6 {
                out[d] += *c * j[d];
            }
        }
        out
    }
}

/// The number of monomials `1 ≤ a + b ≤ degree`: `degree (degree + 3) / 2`.
pub const fn n_monomials(degree: usize) -> usize {
    degree * (degree + 3) / 2
}

/// A height patch `x(s, t) = v + s e1 + t e2 + z(s, t) n` over the tangent frame of a point
/// (module docs), `z = Σ_k coeffs[k] m_k(s, t)` in the scaled monomials of `basis`.
///
/// `(e1, e2, n)` should be orthonormal and right-handed (`e1 × e2 = n`), so that the patch is
/// oriented like `n`; coefficients beyond `basis.len()` are ignored (kept zero by the
/// constructors).
///
/// ```
/// use dg_core::{HeightPatch, JetGeometry, LocalParametrization, MonomialBasis, Vector3};
/// // z = (s² + t²) / 2 over the xy-plane: the osculating paraboloid of the unit sphere.
/// let mut c = [0.0f64; 14];
/// c[2] = 0.5;
/// c[4] = 0.5;
/// let patch = HeightPatch::new(Vector3::zeros(), [Vector3::x(), Vector3::y(), Vector3::z()],
///                              MonomialBasis::new(2, 1.0), c);
/// let g = JetGeometry::try_new(&patch.jet(0.0, 0.0))?;
/// // Upward normal, the surface bends towards it: H = −1 in the workspace convention.
/// assert!((g.mean_curvature() + 1.0).abs() < 1e-15);
/// assert!((g.gaussian_curvature() - 1.0).abs() < 1e-15);
/// # Ok::<(), dg_core::OperatorError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeightPatch<T: Real> {
    /// The point `v = x(0, 0)`.
    pub origin: Vector3<T>,
    /// The frame `[e1, e2, n]`.
    pub frame: [Vector3<T>; 3],
    /// The monomials of `z`.
    pub basis: MonomialBasis<T>,
    /// Coefficients of `z` in basis order.
    pub coeffs: [T; MAX_MONOMIALS],
}

impl<T: Real> HeightPatch<T> {
    /// The patch with the given origin, frame `[e1, e2, n]`, basis and coefficients (those
    /// beyond `basis.len()` are set to zero).
    pub fn new(
        origin: Vector3<T>,
        frame: [Vector3<T>; 3],
        basis: MonomialBasis<T>,
        mut coeffs: [T; MAX_MONOMIALS],
    ) -> Self {
        for c in coeffs.iter_mut().skip(basis.len()) {
            *c = T::zero();
        }
        Self {
            origin,
            frame,
            basis,
            coeffs,
        }
    }

    /// The height `z(s, t)` and its derivatives `(z, z_s, z_t, z_ss, z_st, z_tt)`.
    pub fn height_jet(&self, s: T, t: T) -> [T; 6] {
        self.basis.combine_jets(&self.coeffs, s, t)
    }
}

impl<T: Real> LocalParametrization<T> for HeightPatch<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        let [z, zs, zt, zss, zst, ztt] = self.height_jet(s, t);
        let [e1, e2, n] = self.frame;
        SurfaceJet {
            x: self.origin + e1 * s + e2 * t + n * z,
            x_s: e1 + n * zs,
            x_t: e2 + n * zt,
            x_ss: n * zss,
            x_st: n * zst,
            x_tt: n * ztt,
        }
    }
}

/// A polynomial scalar field `f(s, t) = f_0 + Σ_k coeffs[k] m_k(s, t)` in the scaled monomials
/// of `basis` (module docs).
///
/// ```
/// use dg_core::{LocalField, MonomialBasis, PolynomialField};
/// // f = 1 + (s/2)⁴.
/// let mut c = [0.0; 14];
/// c[9] = 1.0;
/// let f = PolynomialField::new(1.0, MonomialBasis::new(4, 2.0), c);
/// let j = f.field_jet(2.0, 0.0);
/// assert_eq!((j.f, j.f_s, j.f_ss), (2.0, 2.0, 3.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolynomialField<T: Real> {
    /// The value `f_0 = f(0, 0)`.
    pub value: T,
    /// The monomials.
    pub basis: MonomialBasis<T>,
    /// Coefficients in basis order.
    pub coeffs: [T; MAX_MONOMIALS],
}

impl<T: Real> PolynomialField<T> {
    /// The field with the given value at the origin, basis and coefficients (those beyond
    /// `basis.len()` are set to zero).
    pub fn new(value: T, basis: MonomialBasis<T>, mut coeffs: [T; MAX_MONOMIALS]) -> Self {
        for c in coeffs.iter_mut().skip(basis.len()) {
            *c = T::zero();
        }
        Self {
            value,
            basis,
            coeffs,
        }
    }

    /// The constant field `value`.
    pub fn constant(value: T, basis: MonomialBasis<T>) -> Self {
        Self::new(value, basis, [T::zero(); MAX_MONOMIALS])
    }
}

impl<T: Real> LocalField<T> for PolynomialField<T> {
    fn field_jet(&self, s: T, t: T) -> FieldJet<T> {
        let mut j = self.basis.combine_jets(&self.coeffs, s, t);
        j[0] += self.value;
        FieldJet::from_components(j)
    }
}
