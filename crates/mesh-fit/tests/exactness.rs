//! Exactness on the model class: quadratics are fitted exactly where the data determine them.

use crate::for_each_real;
use crate::support::exact_tol;
use dg_core::{
    AnalyticSurface, HeightFunction, JetGeometry, LocalField, LocalParametrization, Matrix2,
    MongePatch, Real, Vector2, Vector3, lit, symmetric_eigen2, to_f64,
};
use dg_mesh::{TriMesh, VertexId, generators};
use mesh_fit::{FitOptions, MeshFit, StencilPolicy, fit_mesh_with, fit_vertex_quadric_with};

/// A planar Delaunay mesh with one face split at its centroid (a valence-3 vertex) and one
/// interior edge split at its midpoint (a valence-4 vertex), so both low valences occur.
pub fn planar_with_low_valence<T: Real>() -> (TriMesh<T>, VertexId, VertexId) {
    let base = generators::planar_delaunay::<T>(300, 11, lit(1.0), lit(1.0)).unwrap();
    let mut pos = base.positions().to_vec();
    let mut faces = base.faces().to_vec();
    let topo = base.topology();
    let interior_face = |faces: &[[u32; 3]], f: usize| {
        faces[f]
            .iter()
            .all(|&v| !topo.is_boundary_vertex(VertexId(v)))
    };
    // Centroid split of the first face with interior vertices only.
    let f0 = (0..faces.len())
        .find(|&f| interior_face(&faces, f))
        .unwrap();
    let [a, b, c] = faces[f0];
    let centre = (pos[a as usize] + pos[b as usize] + pos[c as usize]) / lit::<T>(3.0);
    let v3 = pos.len() as u32;
    pos.push(centre);
    faces[f0] = [a, b, v3];
    faces.push([b, c, v3]);
    faces.push([c, a, v3]);
    // Midpoint split of an interior edge of a face far from f0.
    let f1 = (faces.len() / 2..faces.len())
        .find(|&f| interior_face(&faces, f))
        .unwrap();
    let [p, q, r] = faces[f1];
    let g = (0..faces.len())
        .find(|&g| g != f1 && faces[g].contains(&p) && faces[g].contains(&q))
        .unwrap();
    let d = *faces[g].iter().find(|&&x| x != p && x != q).unwrap();
    let v4 = pos.len() as u32;
    pos.push((pos[p as usize] + pos[q as usize]) / lit::<T>(2.0));
    faces[f1] = [p, v4, r];
    faces.push([v4, q, r]);
    faces[g] = [q, v4, d];
    faces.push([v4, p, d]);
    let mesh = TriMesh::try_new(pos, faces).unwrap();
    assert_eq!(mesh.topology().vertex_fan(VertexId(v3)).len(), 3);
    assert_eq!(mesh.topology().vertex_fan(VertexId(v4)).len(), 4);
    (mesh, VertexId(v3), VertexId(v4))
}

/// `f(x, y) = c0 + c1 x + c2 y + c3 x² + c4 xy + c5 y²`.
pub fn quadratic<T: Real>(c: &[f64; 6], p: &Vector3<T>) -> T {
    let (x, y) = (to_f64(p.x), to_f64(p.y));
    lit(c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y)
}

/// Checks gradient, Hessian eigenvalues and Laplacian of the fitted field of `f` at every
/// full-rank vertex against the exact values; returns how many vertices were checked.
fn check_flat_field<T: Real>(mesh: &TriMesh<T>, fit: &MeshFit<T>, c: &[f64; 6]) -> usize {
    let values: Vec<T> = mesh.positions().iter().map(|p| quadratic(c, p)).collect();
    let ops = fit.vertex_field_operators(&values);
    let h = to_f64(mesh.mean_edge_length());
    let kappa = fit.summary().max_condition;
    let hess = Matrix2::new(2.0 * c[3], c[4], c[4], 2.0 * c[5]);
    let eig = symmetric_eigen2(&hess);
    let mut checked = 0;
    for (i, p) in mesh.positions().iter().enumerate() {
        let report = fit.reports()[i].as_ref().unwrap();
        if !report.is_full_rank() {
            continue;
        }
        checked += 1;
        let op = ops[i].as_ref().unwrap();
        let (x, y) = (to_f64(p.x), to_f64(p.y));
        let grad = [
            c[1] + 2.0 * c[3] * x + c[4] * y,
            c[2] + c[4] * x + 2.0 * c[5] * y,
            0.0,
        ];
        let tol1 = exact_tol::<T>(kappa, 1.0 / h);
        let tol2 = exact_tol::<T>(kappa, 1.0 / (h * h));
        for k in 0..3 {
            let e = (to_f64(op.gradient[k]) - grad[k]).abs();
            assert!(
                e <= tol1,
                "vertex {i}: gradient[{k}] error {e:e} > {tol1:e}"
            );
        }
        let e = (to_f64(op.laplacian) - 2.0 * (c[3] + c[5])).abs();
        assert!(e <= tol2, "vertex {i}: Laplacian error {e:e} > {tol2:e}");
        let e = (to_f64(op.hessian_eigen.min) - eig.min).abs()
            + (to_f64(op.hessian_eigen.max) - eig.max).abs();
        assert!(
            e <= 2.0 * tol2,
            "vertex {i}: Hessian eigenvalue error {e:e}"
        );
        // The geometry quadric of a planar mesh is the plane: K = H = 0, normal +z.
        let g = fit.vertex_geometry(VertexId(i as u32)).unwrap();
        let (k, hm) = (to_f64(g.gaussian_curvature()), to_f64(g.mean_curvature()));
        assert!(
            k.abs() <= tol2 && hm.abs() <= tol2,
            "vertex {i}: K {k:e}, H {hm:e}"
        );
        assert!(
            (to_f64(g.normal().z) - 1.0).abs() <= tol1,
            "vertex {i}: normal"
        );
    }
    checked
}

const FIELD: [f64; 6] = [0.3, -1.2, 0.7, 1.5, -0.8, 0.4];

for_each_real!(flat {
    #[test]
    fn every_interior_vertex_is_exact_under_auto_and_two_ring() {
        let (mesh, v3, v4) = planar_with_low_valence::<R>();
        for policy in [StencilPolicy::Auto, StencilPolicy::TwoRing] {
            let fit = fit_mesh_with(&mesh, &FitOptions::default().with_stencil(policy));
            for i in 0..mesh.n_vertices() {
                let v = VertexId(i as u32);
                if !mesh.topology().is_boundary_vertex(v) {
                    let r = fit.report(v).as_ref().unwrap();
                    assert!(r.is_full_rank(), "{policy:?}: interior {v} has rank {}", r.rank);
                }
            }
            let checked = check_flat_field(&mesh, &fit, &FIELD);
            assert!(checked >= mesh.n_vertices() - mesh.topology().n_boundary_edges());
            // The low-valence vertices went through the fallback under Auto.
            if policy == StencilPolicy::Auto {
                for v in [v3, v4] {
                    let r = fit.report(v).as_ref().unwrap();
                    assert!(r.fallback.is_some(), "{v}: {r:?}");
                    assert_eq!(r.stencil, mesh_fit::StencilKind::TwoRing);
                }
            }
        }
    }

    #[test]
    fn paper_one_ring_is_exact_at_valence_five_and_rank_deficient_below() {
        let (mesh, v3, v4) = planar_with_low_valence::<R>();
        let fit = fit_mesh_with(&mesh, &FitOptions::paper());
        check_flat_field(&mesh, &fit, &FIELD);
        for (v, rows) in [(v3, 3), (v4, 4)] {
            let r = fit.report(v).as_ref().unwrap();
            assert_eq!((r.rows, r.rank), (rows, rows));
            assert_eq!(r.method, mesh_fit::PseudoInverseMethod::Svd);
            assert!(fit.quadric(v).coeffs.iter().all(|c| c.iter().all(|x| x.is_finite())));
        }
        for i in 0..mesh.n_vertices() {
            let v = VertexId(i as u32);
            if !mesh.topology().is_boundary_vertex(v) && mesh.topology().vertex_fan(v).len() >= 5 {
                assert!(fit.report(v).as_ref().unwrap().is_full_rank(), "{v}");
            }
        }
    }

    #[test]
    fn monge_patch_over_a_planar_mesh_is_reproduced() {
        // Fit on the flat mesh (isometric domain), then fit the lifted positions
        // (x, y, h(x, y)) through the same C_i: the vector quadric is the graph patch itself.
        let (mesh, _, _) = planar_with_low_valence::<R>();
        let fit = fit_mesh_with(&mesh, &FitOptions::default());
        let h = to_f64(mesh.mean_edge_length());
        let kappa = fit.summary().max_condition;
        let heights = [
            HeightFunction::EllipticParaboloid { a: lit::<R>(0.9), b: lit(0.4) },
            HeightFunction::HyperbolicParaboloid { a: lit::<R>(0.6), b: lit(1.1) },
        ];
        for height in heights {
            let patch = MongePatch::new(Vector3::zeros(), height);
            let lifted: Vec<Vector3<R>> =
                mesh.positions().iter().map(|p| patch.point(p.x, p.y)).collect();
            let quadrics = fit.fit_vector_field(&lifted);
            let tol = exact_tol::<R>(kappa, 1.0 / (h * h));
            for (i, p) in mesh.positions().iter().enumerate() {
                if !fit.reports()[i].as_ref().unwrap().is_full_rank() {
                    continue;
                }
                let g = JetGeometry::try_new(&quadrics[i].jet(0.0, 0.0)).unwrap();
                let (k, hm) = (g.gaussian_curvature(), g.mean_curvature());
                let ek = to_f64(k - patch.exact_gaussian_curvature(p.x, p.y)).abs();
                let eh = to_f64(hm - patch.exact_mean_curvature(p.x, p.y)).abs();
                let en = to_f64((g.normal() - patch.exact_normal(p.x, p.y)).norm());
                assert!(ek <= tol && eh <= tol && en <= tol, "vertex {i}: {ek:e} {eh:e} {en:e}");
                // Points of the fitted patch lie on the surface: z = h(x, y).
                for (s, t) in [(0.01, 0.02), (-0.03, 0.01)] {
                    let q = quadrics[i].eval(lit(s), lit(t));
                    let e = to_f64(q.z - patch.point(q.x, q.y).z).abs();
                    assert!(e <= tol, "vertex {i}: off the surface by {e:e}");
                }
            }
        }
    }

    #[test]
    fn domain_quadratics_are_reproduced_on_a_curved_irregular_mesh() {
        // On any mesh the least-squares fit reproduces values that are quadratic in the
        // domain coordinates of the stencil.
        let mesh = generators::torus_with::<R>(
            lit(1.0), lit(0.4), 40, 16, &generators::Jitter::new(0.3, 5)).unwrap();
        let polar = dg_mesh::polar::PolarCoordinates::compute(&mesh);
        let q = dg_core::QuadraticField::new(
            [0.0, 0.5, -1.0, 2.0, 0.7, -1.3].map(lit::<R>));
        for options in [FitOptions::default(), FitOptions::paper(),
                        FitOptions::default().with_stencil(StencilPolicy::Auto)] {
            for i in (0..mesh.n_vertices()).step_by(37) {
                let fit = fit_vertex_quadric_with(&mesh, &polar, VertexId(i as u32), &options)
                    .unwrap();
                if !fit.report.is_full_rank() {
                    continue;
                }
                let mut values = vec![0.0 as R; mesh.n_vertices()];
                for (w, u) in fit.stencil.iter().zip(&fit.domain) {
                    values[w.index()] = q.value(u.x, u.y);
                }
                let got = fit.fit_field(&values);
                let r = fit.domain.iter().fold(0.0f64, |m, u: &Vector2<R>| m.max(to_f64(u.norm())));
                let tol = exact_tol::<R>(fit.report.condition, 1.0 / (r * r));
                for k in 0..6 {
                    let e = to_f64(got.coeffs[k] - q.coeffs[k]).abs();
                    assert!(e <= tol, "vertex {i}, coefficient {k}: {e:e} > {tol:e}");
                }
            }
        }
    }
});
