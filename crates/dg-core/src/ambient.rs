//! Scalar functions on R³ and their restriction to a patch, for fields with known answers.
//!
//! The restriction of `F: R³ → R` to a patch `x(s, t)` has the jet
//! `f_a = ∇F · x_a` and `f_ab = x_aᵀ (∇²F) x_b + ∇F · x_ab` (chain rule), so exact fields on any
//! analytic surface come for free.

use crate::{FieldJet, Matrix3, Real, SurfaceJet, Vector3};

/// A smooth function on R³ with its gradient and Hessian.
pub trait AmbientField<T: Real> {
    /// `F(p)`.
    fn value(&self, p: &Vector3<T>) -> T;
    /// `∇F(p)`.
    fn gradient(&self, p: &Vector3<T>) -> Vector3<T>;
    /// `∇²F(p)` (symmetric).
    fn hessian(&self, p: &Vector3<T>) -> Matrix3<T>;

    /// The 2-jet of `F ∘ x` at the point of `jet`.
    fn restrict(&self, jet: &SurfaceJet<T>) -> FieldJet<T> {
        let g = self.gradient(&jet.x);
        let h = self.hessian(&jet.x);
        let form = |a: &Vector3<T>, b: &Vector3<T>| a.dot(&(h * b));
        FieldJet {
            f: self.value(&jet.x),
            f_s: g.dot(&jet.x_s),
            f_t: g.dot(&jet.x_t),
            f_ss: form(&jet.x_s, &jet.x_s) + g.dot(&jet.x_ss),
            f_st: form(&jet.x_s, &jet.x_t) + g.dot(&jet.x_st),
            f_tt: form(&jet.x_t, &jet.x_t) + g.dot(&jet.x_tt),
        }
    }
}

/// A polynomial in `(x, y, z)`: a sum of monomials `coef · xⁱ yʲ zᵏ`.
#[derive(Debug, Clone, PartialEq)]
pub struct Polynomial3<T: Real> {
    /// Monomials `(coef, [i, j, k])`.
    pub terms: Vec<(T, [u32; 3])>,
}

fn power<T: Real>(x: T, n: u32) -> T {
    (0..n).fold(T::one(), |acc, _| acc * x)
}

/// `d^order/dx^order xⁿ` as `(coefficient factor, new exponent)`.
fn derive(n: u32, order: u32) -> (f64, u32) {
    if order > n {
        return (0.0, 0);
    }
    ((0..order).map(|k| f64::from(n - k)).product(), n - order)
}

fn binomial(n: u32, k: u32) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * f64::from(n - i) / f64::from(i + 1))
}

impl<T: Real> Polynomial3<T> {
    /// The polynomial with the given monomials.
    pub fn new(terms: Vec<(T, [u32; 3])>) -> Self {
        Self { terms }
    }

    /// `∂^(di+dj+dk) / ∂x^di ∂y^dj ∂z^dk` at `p`.
    pub fn derivative(&self, p: &Vector3<T>, d: [u32; 3]) -> T {
        let mut sum = T::zero();
        for (c, e) in &self.terms {
            let mut term = *c;
            for axis in 0..3 {
                let (factor, exponent) = derive(e[axis], d[axis]);
                term *= crate::lit::<T>(factor) * power(p[axis], exponent);
            }
            sum += term;
        }
        sum
    }

    /// The degree-`l` harmonic polynomials `Re (x + i y)^l` and `Im (x + i y)^l`
    /// (restricted to a sphere about the origin they are spherical harmonics of degree `l`).
    pub fn harmonic_re_im(l: u32) -> (Self, Self) {
        let mut re = Vec::new();
        let mut im = Vec::new();
        for k in 0..=l {
            let c = binomial(l, k);
            // i^k: 1, i, −1, −i.
            let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
            let term = (crate::lit::<T>(c * sign), [l - k, k, 0]);
            if k % 2 == 0 {
                re.push(term)
            } else {
                im.push(term)
            }
        }
        (Self::new(re), Self::new(im))
    }

    /// A harmonic polynomial of degree `l ≥ 1` that involves `z`: `z · Re (x + i y)^(l−1)`.
    pub fn harmonic_with_z(l: u32) -> Self {
        let (re, _) = Self::harmonic_re_im(l.saturating_sub(1));
        Self::new(
            re.terms
                .into_iter()
                .map(|(c, [i, j, k])| (c, [i, j, k + 1]))
                .collect(),
        )
    }
}

impl<T: Real> AmbientField<T> for Polynomial3<T> {
    fn value(&self, p: &Vector3<T>) -> T {
        self.derivative(p, [0, 0, 0])
    }

    fn gradient(&self, p: &Vector3<T>) -> Vector3<T> {
        Vector3::new(
            self.derivative(p, [1, 0, 0]),
            self.derivative(p, [0, 1, 0]),
            self.derivative(p, [0, 0, 1]),
        )
    }

    fn hessian(&self, p: &Vector3<T>) -> Matrix3<T> {
        let mut h = Matrix3::zeros();
        for a in 0..3 {
            for b in 0..3 {
                let mut d = [0u32; 3];
                d[a] += 1;
                d[b] += 1;
                h[(a, b)] = self.derivative(p, d);
            }
        }
        h
    }
}

/// The distance `|p − source|` in R³ (smooth away from the source).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EuclideanDistance<T: Real> {
    /// The point distances are measured from.
    pub source: Vector3<T>,
}

impl<T: Real> AmbientField<T> for EuclideanDistance<T> {
    fn value(&self, p: &Vector3<T>) -> T {
        (p - self.source).norm()
    }

    fn gradient(&self, p: &Vector3<T>) -> Vector3<T> {
        (p - self.source).normalize()
    }

    fn hessian(&self, p: &Vector3<T>) -> Matrix3<T> {
        let d = p - self.source;
        let r = d.norm();
        let u = d / r;
        (Matrix3::identity() - u * u.transpose()) / r
    }
}
