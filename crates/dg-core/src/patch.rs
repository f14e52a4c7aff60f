//! One vertex patch type for every kind of fit: a log-map quadric or a tangent-plane height jet.

use crate::{HeightPatch, LocalParametrization, MonomialBasis, Quadric, Real, SurfaceJet, Vector3};

/// A surface patch of either kind a vertex fit produces, chosen at run time (a fit preset is a
/// run-time choice).
///
/// - [`Patch::Quadric`]: the paper's quadric in the vertex's polar (log-map) coordinates; its
///   fields use the unscaled quadratic basis `(s, t, s², st, t²)`.
/// - [`Patch::Height`]: a polynomial height patch over the tangent plane; its fields use the
///   patch's own basis (same degree and scale).
///
/// [`field_basis`](Self::field_basis) is the monomial basis of the scalar fields fitted in the
/// same domain, which the blending step needs to turn field fits into sparse operators.
///
/// ```
/// use dg_core::{LocalParametrization, Patch, Quadric, Vector3};
/// let p = Patch::from(Quadric::new([Vector3::zeros(), Vector3::x(), Vector3::y(),
///                                   Vector3::zeros(), Vector3::zeros(), Vector3::zeros()]));
/// assert_eq!(p.point(1.0, 2.0), Vector3::new(1.0, 2.0, 0.0));
/// assert_eq!(p.field_basis().len(), 5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Patch<T: Real> {
    /// A quadric in polar coordinates.
    Quadric(Quadric<T>),
    /// A height patch over a tangent plane.
    Height(HeightPatch<T>),
}

impl<T: Real> Patch<T> {
    /// The monomial basis of scalar fields fitted in the same domain.
    pub fn field_basis(&self) -> MonomialBasis<T> {
        match self {
            Self::Quadric(_) => MonomialBasis::quadratic(),
            Self::Height(h) => h.basis,
        }
    }

    /// The point `x(0, 0)` (the vertex the patch was fitted at).
    pub fn origin(&self) -> Vector3<T> {
        match self {
            Self::Quadric(q) => q.coeffs[0],
            Self::Height(h) => h.origin,
        }
    }

    /// The constant patch `x(s, t) = p` (degenerate: every operator on it returns an error),
    /// given to vertices that could not be fitted.
    pub fn constant(p: Vector3<T>) -> Self {
        let mut c = [Vector3::zeros(); 6];
        c[0] = p;
        Self::Quadric(Quadric::new(c))
    }
}

impl<T: Real> From<Quadric<T>> for Patch<T> {
    fn from(q: Quadric<T>) -> Self {
        Self::Quadric(q)
    }
}

impl<T: Real> From<HeightPatch<T>> for Patch<T> {
    fn from(h: HeightPatch<T>) -> Self {
        Self::Height(h)
    }
}

impl<T: Real> LocalParametrization<T> for Patch<T> {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        match self {
            Self::Quadric(q) => q.jet(s, t),
            Self::Height(h) => h.jet(s, t),
        }
    }

    fn point(&self, s: T, t: T) -> Vector3<T> {
        match self {
            Self::Quadric(q) => q.eval(s, t),
            Self::Height(h) => h.jet(s, t).x,
        }
    }
}
