//! Scalar fields given by vertex values, fitted once and evaluated anywhere.

use dg_core::{FieldOperators, PolynomialField, Real, lit};

use crate::error::SurfaceError;
use crate::points::FacePoint;
use crate::surface::{Surface, array3};

/// A scalar field fitted on a [`Surface`]: at every vertex the polynomial of the surface's fit
/// through the vertex values. Evaluate it with [`Surface::evaluate_field`].
#[derive(Debug, Clone)]
pub struct Field<T: Real> {
    surface: u64,
    values: Vec<T>,
    disagreeing: Vec<usize>,
    patches: Vec<PolynomialField<T>>,
}

impl<T: Real> Field<T> {
    /// The values the field was fitted to, one per input vertex.
    pub fn values(&self) -> &[T] {
        &self.values
    }

    /// Input vertices welded to others whose values differ (the field takes their mean
    /// there), increasing by mesh vertex.
    pub fn disagreeing_vertices(&self) -> &[usize] {
        &self.disagreeing
    }

    /// The fitted polynomial at every mesh vertex (for the crates underneath, e.g.
    /// [`mesh_blend::SurfaceEvaluator`]).
    pub fn patches(&self) -> &[PolynomialField<T>] {
        &self.patches
    }
}

/// A field's value and operators at a list of points, one row per point; the rows in
/// `failed` are NaN (degenerate blended patch, or a non-finite value in the stencil).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct FieldEvaluation<T> {
    /// The value `f`.
    pub value: Vec<T>,
    /// Riemannian gradient, a tangent vector (world coordinates).
    pub gradient: Vec<[T; 3]>,
    /// Covariant Hessian as a world-space tangent tensor (symmetric 3×3, zero on the normal).
    pub hessian: Vec<[[T; 3]; 3]>,
    /// Smaller eigenvalue of the Hessian relative to the metric.
    pub hess_min: Vec<T>,
    /// Larger eigenvalue of the Hessian relative to the metric.
    pub hess_max: Vec<T>,
    /// Laplace–Beltrami `Δf` (negative at a maximum).
    pub laplacian: Vec<T>,
    /// Rows without a value, increasing.
    pub failed: Vec<usize>,
}

impl<T: Real> FieldEvaluation<T> {
    fn from_rows(rows: impl ExactSizeIterator<Item = Option<FieldOperators<T>>>) -> Self {
        let n = rows.len();
        let nan = lit::<T>(f64::NAN);
        let mut out = Self {
            value: Vec::with_capacity(n),
            gradient: Vec::with_capacity(n),
            hessian: Vec::with_capacity(n),
            hess_min: Vec::with_capacity(n),
            hess_max: Vec::with_capacity(n),
            laplacian: Vec::with_capacity(n),
            failed: Vec::new(),
        };
        for (i, row) in rows.enumerate() {
            match row.filter(|op| op.value.is_finite() && op.laplacian.is_finite()) {
                Some(op) => {
                    let h = &op.tangent_hessian;
                    out.value.push(op.value);
                    out.gradient.push(array3(&op.gradient));
                    out.hessian
                        .push(std::array::from_fn(|r| std::array::from_fn(|c| h[(r, c)])));
                    out.hess_min.push(op.hessian_eigen.min);
                    out.hess_max.push(op.hessian_eigen.max);
                    out.laplacian.push(op.laplacian);
                }
                None => {
                    out.failed.push(i);
                    out.value.push(nan);
                    out.gradient.push([nan; 3]);
                    out.hessian.push([[nan; 3]; 3]);
                    out.hess_min.push(nan);
                    out.hess_max.push(nan);
                    out.laplacian.push(nan);
                }
            }
        }
        out
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.value.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.value.is_empty()
    }
}

impl<T: Real> Surface<T> {
    /// Fits the field with these values at the input vertices (non-finite values are allowed:
    /// they make the points whose stencils see them fail, nothing else).
    ///
    /// # Errors
    /// [`SurfaceError::LengthMismatch`] unless there is one value per input vertex; as
    /// [`Surface::fit`] (the fit is computed on first use).
    pub fn field(&self, values: &[T]) -> Result<Field<T>, SurfaceError> {
        let (on_mesh, disagreeing) = self.input().values_to_mesh(values, "field values")?;
        Ok(Field {
            surface: self.id(),
            values: values.to_vec(),
            disagreeing,
            patches: self.fit()?.fit_field(&on_mesh)?,
        })
    }

    /// The field's value, gradient, Hessian and Laplacian at each point, on the blended
    /// surface (or by the linear baseline, as the options say).
    ///
    /// # Errors
    /// [`SurfaceError::ForeignField`] for a field of another surface; as
    /// [`Surface::curvature_at`] for the points.
    pub fn evaluate_field(
        &self,
        field: &Field<T>,
        points: &[FacePoint<T>],
    ) -> Result<FieldEvaluation<T>, SurfaceError> {
        if field.surface != self.id() {
            return Err(SurfaceError::ForeignField);
        }
        let points = self.mesh_points(points)?;
        let results = self.evaluator()?.evaluate_batch(
            &points,
            &[field.patches.as_slice()],
            self.options().parallelism,
        )?;
        Ok(FieldEvaluation::from_rows(
            results
                .into_iter()
                .map(|r| r.ok().and_then(|mut e| e.fields.pop())),
        ))
    }

    /// The field's operators at every input vertex, from its fitted polynomials.
    ///
    /// # Errors
    /// [`SurfaceError::ForeignField`] for a field of another surface; as [`Surface::fit`].
    pub fn field_at_vertices(&self, field: &Field<T>) -> Result<FieldEvaluation<T>, SurfaceError> {
        if field.surface != self.id() {
            return Err(SurfaceError::ForeignField);
        }
        let (on_mesh, _) = self.input().values_to_mesh(&field.values, "field values")?;
        let rows: Vec<Option<FieldOperators<T>>> = self
            .fit()?
            .vertex_field_operators(&on_mesh)?
            .into_iter()
            .map(Result::ok)
            .collect();
        Ok(FieldEvaluation::from_rows(
            self.input().rows_to_input(rows, None).into_iter(),
        ))
    }
}
