//! Second-order jets of surface patches and scalar fields.

use crate::{Matrix2, Real, Vector3};

/// The 2-jet of a surface patch `x(s, t)` at a parameter point: the position and its first and
/// second partial derivatives, all in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceJet<T: Real> {
    /// Position `x`.
    pub x: Vector3<T>,
    /// `∂x/∂s`.
    pub x_s: Vector3<T>,
    /// `∂x/∂t`.
    pub x_t: Vector3<T>,
    /// `∂²x/∂s²`.
    pub x_ss: Vector3<T>,
    /// `∂²x/∂s∂t`.
    pub x_st: Vector3<T>,
    /// `∂²x/∂t²`.
    pub x_tt: Vector3<T>,
}

/// The 2-jet of a scalar field `f(s, t)` on a patch: value and first and second partials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldJet<T: Real> {
    /// Value `f`.
    pub f: T,
    /// `∂f/∂s`.
    pub f_s: T,
    /// `∂f/∂t`.
    pub f_t: T,
    /// `∂²f/∂s²`.
    pub f_ss: T,
    /// `∂²f/∂s∂t`.
    pub f_st: T,
    /// `∂²f/∂t²`.
    pub f_tt: T,
}

impl<T: Real> SurfaceJet<T> {
    /// The jet of `x ∘ A` at the point corresponding to this one, for the linear change of
    /// parameters `(s, t) = A (u, v)` (a translation of parameters does not change derivatives).
    pub fn reparametrize(&self, a: &Matrix2<T>) -> Self {
        let (a00, a01, a10, a11) = (a[(0, 0)], a[(0, 1)], a[(1, 0)], a[(1, 1)]);
        let two = T::one() + T::one();
        Self {
            x: self.x,
            x_s: self.x_s * a00 + self.x_t * a10,
            x_t: self.x_s * a01 + self.x_t * a11,
            x_ss: self.x_ss * (a00 * a00) + self.x_st * (two * a00 * a10) + self.x_tt * (a10 * a10),
            x_st: self.x_ss * (a00 * a01)
                + self.x_st * (a00 * a11 + a01 * a10)
                + self.x_tt * (a10 * a11),
            x_tt: self.x_ss * (a01 * a01) + self.x_st * (two * a01 * a11) + self.x_tt * (a11 * a11),
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        [self.x, self.x_s, self.x_t, self.x_ss, self.x_st, self.x_tt]
            .iter()
            .all(|v| v.iter().all(|c| c.is_finite()))
    }
}

impl<T: Real> FieldJet<T> {
    /// The jet `(f, f_s, f_t, f_ss, f_st, f_tt)` from its components in that order.
    pub fn from_components([f, f_s, f_t, f_ss, f_st, f_tt]: [T; 6]) -> Self {
        Self {
            f,
            f_s,
            f_t,
            f_ss,
            f_st,
            f_tt,
        }
    }

    /// The jet of a constant field.
    pub fn constant(value: T) -> Self {
        let z = T::zero();
        Self {
            f: value,
            f_s: z,
            f_t: z,
            f_ss: z,
            f_st: z,
            f_tt: z,
        }
    }

    /// The jet of `f ∘ A` for the linear change of parameters `(s, t) = A (u, v)`.
    pub fn reparametrize(&self, a: &Matrix2<T>) -> Self {
        let (a00, a01, a10, a11) = (a[(0, 0)], a[(0, 1)], a[(1, 0)], a[(1, 1)]);
        let two = T::one() + T::one();
        Self {
            f: self.f,
            f_s: self.f_s * a00 + self.f_t * a10,
            f_t: self.f_s * a01 + self.f_t * a11,
            f_ss: self.f_ss * a00 * a00 + self.f_st * two * a00 * a10 + self.f_tt * a10 * a10,
            f_st: self.f_ss * a00 * a01
                + self.f_st * (a00 * a11 + a01 * a10)
                + self.f_tt * a10 * a11,
            f_tt: self.f_ss * a01 * a01 + self.f_st * two * a01 * a11 + self.f_tt * a11 * a11,
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        [self.f, self.f_s, self.f_t, self.f_ss, self.f_st, self.f_tt]
            .iter()
            .all(|c| c.is_finite())
    }
}
