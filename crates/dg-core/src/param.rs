//! The traits every patch and local field implements.

use crate::{FieldJet, Real, SurfaceJet, Vector3};

/// A local parametrization `x: R² → R³` of a surface patch, oriented like the mesh
/// (`x_s × x_t` points along the outward normal).
///
/// Everything downstream — the operators, the mesh fitting, the blending — is written against this
/// trait, so analytic surfaces, fitted quadrics and blended patches are interchangeable.
pub trait LocalParametrization<T: Real> {
    /// The 2-jet of the patch at the parameter point `(s, t)`.
    fn jet(&self, s: T, t: T) -> SurfaceJet<T>;

    /// The point `x(s, t)`.
    fn point(&self, s: T, t: T) -> Vector3<T> {
        self.jet(s, t).x
    }
}

/// A scalar field `f(s, t)` given on the parameter domain of a local parametrization.
pub trait LocalField<T: Real> {
    /// The 2-jet of the field at `(s, t)`.
    fn field_jet(&self, s: T, t: T) -> FieldJet<T>;

    /// The value `f(s, t)`.
    fn value(&self, s: T, t: T) -> T {
        self.field_jet(s, t).f
    }
}

impl<T: Real, P: LocalParametrization<T> + ?Sized> LocalParametrization<T> for &P {
    fn jet(&self, s: T, t: T) -> SurfaceJet<T> {
        (**self).jet(s, t)
    }
}

impl<T: Real, F: LocalField<T> + ?Sized> LocalField<T> for &F {
    fn field_jet(&self, s: T, t: T) -> FieldJet<T> {
        (**self).field_jet(s, t)
    }
}
