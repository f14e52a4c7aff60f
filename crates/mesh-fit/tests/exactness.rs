//! Exactness on the model class: on irregular flat meshes in a plane of any orientation, every
//! preset reproduces the plane, `jet4` every quartic field, `jet3` every cubic, the quadrics
//! every quadratic, wherever the data determine the fit.

use crate::for_each_real;
use crate::support::exact_tol;
use dg_core::{Matrix3, Real, Vector3, lit, to_f64};
use dg_mesh::{TriMesh, VertexId, generators};
use mesh_fit::{FitOptions, FitPreset, MeshFit, PatchKind, fit_mesh_with};

/// A polynomial `g(x, y) = Σ c x^a y^b` in plane coordinates.
type Poly = Vec<(f64, i32, i32)>;

fn poly_of_degree(degree: i32) -> Poly {
    // Every monomial up to `degree`, with fixed irrational-looking coefficients.
    let mut p = vec![(0.3, 0, 0)];
    let mut c = 0.7;
    for d in 1..=degree {
        for b in 0..=d {
            c = (c * 1.618 + 0.37) % 2.0 - 1.0;
            p.push((c, d - b, b));
        }
    }
    p
}

/// `(g, g_x, g_y, g_xx, g_xy, g_yy)` at `(x, y)`.
fn eval(p: &Poly, x: f64, y: f64) -> [f64; 6] {
    let pw = |v: f64, e: i32| if e < 0 { 0.0 } else { v.powi(e) };
    let mut out = [0.0; 6];
    for &(c, a, b) in p {
        let (fa, fb) = (f64::from(a), f64::from(b));
        out[0] += c * pw(x, a) * pw(y, b);
        out[1] += c * fa * pw(x, a - 1) * pw(y, b);
        out[2] += c * fb * pw(x, a) * pw(y, b - 1);
        out[3] += c * fa * (fa - 1.0) * pw(x, a - 2) * pw(y, b);
        out[4] += c * fa * fb * pw(x, a - 1) * pw(y, b - 1);
        out[5] += c * fb * (fb - 1.0) * pw(x, a) * pw(y, b - 2);
    }
    out
}

/// An irregular planar Delaunay mesh of the unit square, moved by a rotation `r` and a
/// translation (so the plane has a generic orientation); returns the mesh and `r`.
fn tilted_plane<T: Real>(n: usize, seed: u64) -> (TriMesh<T>, Matrix3<f64>) {
    let flat = generators::planar_delaunay::<f64>(n, seed, 1.0, 1.0).unwrap();
    let r = *nalgebra::Rotation3::from_euler_angles(0.7, -0.4, 1.9).matrix();
    let o = Vector3::new(0.3, -2.0, 1.1);
    let positions = flat
        .positions()
        .iter()
        .map(|p| (r * p + o).map(lit::<T>))
        .collect();
    (
        TriMesh::try_new(positions, flat.faces().to_vec()).unwrap(),
        r,
    )
}

/// Checks the plane's geometry and the field operators of `g` at every vertex whose fit is of
/// the preset's own degree with full rank; returns how many vertices were checked.
fn check<T: Real>(
    mesh: &TriMesh<T>,
    fit: &MeshFit<T>,
    r: &Matrix3<f64>,
    g: &Poly,
    degree: usize,
) -> usize {
    let o = Vector3::new(0.3, -2.0, 1.1);
    let plane = |p: &Vector3<T>| r.transpose() * (p.map(to_f64) - o);
    let values: Vec<T> = mesh
        .positions()
        .iter()
        .map(|p| {
            let q = plane(p);
            lit(eval(g, q.x, q.y)[0])
        })
        .collect();
    let ops = fit.vertex_field_operators(&values).unwrap();
    let h = to_f64(mesh.mean_edge_length());
    let normal = r * Vector3::z();
    let mut checked = 0;
    for i in 0..mesh.n_vertices() {
        let v = VertexId(i as u32);
        let report = fit.report(v).as_ref().unwrap();
        let own_degree = match report.patch {
            PatchKind::LogMapQuadric => 2,
            PatchKind::TangentJet { degree } => degree,
            _ => unreachable!(),
        };
        if !report.is_full_rank() {
            continue;
        }
        let kappa = report.condition;
        let (tol1, tol2) = (
            exact_tol::<T>(kappa, 1.0 / h),
            exact_tol::<T>(kappa, 1.0 / (h * h)),
        );
        // The plane: K = H = 0, normal ± the plane's (oriented like the mesh).
        let geo = fit.vertex_geometry(v).unwrap();
        assert!(to_f64(geo.gaussian_curvature()).abs() <= tol2, "{v}: K");
        assert!(to_f64(geo.mean_curvature()).abs() <= tol2, "{v}: H");
        assert!(
            (geo.normal().map(to_f64) - normal).norm() <= tol1,
            "{v}: normal"
        );
        if own_degree < degree {
            continue; // a fallback (small stencil near the boundary): lower model class
        }
        checked += 1;
        let q = plane(&mesh.position(v));
        let [_, gx, gy, gxx, gxy, gyy] = eval(g, q.x, q.y);
        let op = ops[i].as_ref().unwrap();
        let grad = r * Vector3::new(gx, gy, 0.0);
        let hess = r * Matrix3::new(gxx, gxy, 0.0, gxy, gyy, 0.0, 0.0, 0.0, 0.0) * r.transpose();
        let scale = g.iter().map(|t| t.0.abs()).sum::<f64>();
        assert!(
            (op.gradient.map(to_f64) - grad).norm() <= tol1 * scale,
            "{v}: gradient {:?} vs {grad:?}",
            op.gradient
        );
        assert!(
            (op.tangent_hessian.map(to_f64) - hess).norm() <= tol2 * scale,
            "{v}: Hessian"
        );
        assert!(
            (to_f64(op.laplacian) - (gxx + gyy)).abs() <= tol2 * scale,
            "{v}: Laplacian {} vs {}",
            op.laplacian,
            gxx + gyy
        );
    }
    checked
}

for_each_real!(flat {
    #[test]
    fn jet4_reproduces_quartics_and_jet3_cubics() {
        let (mesh, r) = tilted_plane::<R>(400, 5);
        for (preset, degree) in [(FitPreset::Jet4, 4), (FitPreset::Jet3, 3)] {
            let fit = fit_mesh_with(&mesh, &preset.options()).unwrap();
            assert_eq!(fit.summary().n_fallback_curved, 0, "a plane has κ = 0");
            let checked = check(&mesh, &fit, &r, &poly_of_degree(degree as i32), degree);
            // Every interior vertex away from the boundary has a full stencil.
            assert!(checked >= mesh.n_vertices() / 2, "{preset}: {checked} checked");
        }
    }

    #[test]
    fn quadrics_reproduce_quadratics() {
        let (mesh, r) = tilted_plane::<R>(300, 11);
        for preset in [FitPreset::Quadric, FitPreset::Paper] {
            let fit = fit_mesh_with(&mesh, &preset.options()).unwrap();
            let checked = check(&mesh, &fit, &r, &poly_of_degree(2), 2);
            assert!(checked >= mesh.n_vertices() / 2, "{preset}: {checked} checked");
            // The paper's 1-ring is full rank at every interior vertex of valence ≥ 5.
            for i in 0..mesh.n_vertices() {
                let v = VertexId(i as u32);
                let topo = mesh.topology();
                if !topo.is_boundary_vertex(v) && topo.vertex_fan(v).len() >= 5 {
                    assert!(fit.report(v).as_ref().unwrap().is_full_rank(), "{preset}: {v}");
                }
            }
        }
    }
});

/// The test above can fail: a cubic fit of a quartic field has a visible error (f64, where
/// the tolerance is tight enough to see it).
#[test]
fn a_jet_of_lower_degree_is_not_exact_on_a_quartic() {
    // The test above can fail: a cubic fit of a quartic field has a visible error.
    let (mesh, r) = tilted_plane::<f64>(400, 5);
    let fit = fit_mesh_with(&mesh, &FitOptions::jet3()).unwrap();
    let result = std::panic::catch_unwind(|| check(&mesh, &fit, &r, &poly_of_degree(4), 3));
    assert!(result.is_err());
}
