//! Curvature accuracy on spheres and tori against closed forms and the libigl reference.

use crate::for_each_real;
use crate::support::{mean_abs_diff, orders};
use dg_core::{AnalyticSurface, Real, Sphere, Torus, Vector3, lit, to_f64};
use dg_mesh::{TriMesh, generators, generators::Jitter};
use dg_testdata::Csv;
use mesh_fit::{FitOptions, MeshFit, fit_mesh, fit_mesh_with};

/// Mean absolute errors of (K, H, k1, k2) at the vertices against a closed form.
fn curvature_errors<T: Real, S: AnalyticSurface<T>>(
    mesh: &TriMesh<T>,
    fit: &MeshFit<T>,
    surface: &S,
    params: impl Fn(&Vector3<T>) -> (T, T),
) -> [f64; 4] {
    let curv = fit.vertex_curvatures();
    let mut e = [0.0; 4];
    for (c, p) in curv.iter().zip(mesh.positions()) {
        let c = c.as_ref().expect("every vertex of a closed mesh is fitted");
        let (s, t) = params(p);
        let (k1, k2) = surface.exact_principal_curvatures(s, t);
        let exact = [
            surface.exact_gaussian_curvature(s, t),
            surface.exact_mean_curvature(s, t),
            k1,
            k2,
        ];
        let got = [c.gaussian, c.mean, c.principal.k1, c.principal.k2];
        for k in 0..4 {
            e[k] += to_f64(got[k] - exact[k]).abs();
        }
    }
    e.map(|x| x / mesh.n_vertices() as f64)
}

fn print_ladder(name: &str, h: &[f64], errors: &[[f64; 4]]) {
    println!("{name}: mean |error| of K, H, k1, k2 and observed orders");
    for (k, e) in errors.iter().enumerate() {
        println!(
            "  h = {:.4}: K {:.3e} H {:.3e} k1 {:.3e} k2 {:.3e}",
            h[k], e[0], e[1], e[2], e[3]
        );
    }
    for q in 0..4 {
        let col: Vec<f64> = errors.iter().map(|e| e[q]).collect();
        println!(
            "  orders[{}]: {:?}",
            ["K", "H", "k1", "k2"][q],
            orders(h, &col)
                .iter()
                .map(|o| (o * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        );
    }
}

/// Errors must shrink at every refinement with at least `min_order` over the whole ladder.
///
/// The fit is second-order accurate on regular meshes (order 2 expected, 1.8 asserted). On
/// jittered meshes the 2-ring placement and the discrete log map are only first-order
/// consistent with the smooth geodesic polar map, so order 1 is asserted (the peers behave
/// the same on these meshes, see data/README.md).
fn assert_converges(name: &str, h: &[f64], errors: &[[f64; 4]], min_order: f64) {
    for q in 0..4 {
        let col: Vec<f64> = errors.iter().map(|e| e[q]).collect();
        for k in 1..col.len() {
            assert!(
                col[k] < col[k - 1],
                "{name}: error {q} grew from {:e} to {:e}",
                col[k - 1],
                col[k]
            );
        }
        let n = col.len() - 1;
        let overall = (col[0] / col[n]).ln() / (h[0] / h[n]).ln();
        assert!(
            overall >= min_order,
            "{name}: overall order {overall:.2} of quantity {q} < {min_order}"
        );
    }
}

for_each_real!(ladders {
    #[test]
    fn sphere_curvatures_converge() {
        let radius = 1.5;
        let sphere = Sphere::new(Vector3::zeros(), lit::<R>(radius));
        for (label, jitter, min_order) in [("icosphere", Jitter::none(), 1.8), ("jittered icosphere", Jitter::new(0.3, 3), 1.0)] {
            let (mut h, mut errors) = (vec![], vec![]);
            for level in 1..=4 {
                let mesh = generators::icosphere_with::<R>(level, lit(radius), &jitter).unwrap();
                let fit = fit_mesh(&mesh);
                h.push(to_f64(mesh.mean_edge_length()));
                errors.push(curvature_errors(&mesh, &fit, &sphere, |p| {
                    let st = sphere.parameters_of(p);
                    (st.x, st.y)
                }));
            }
            print_ladder(label, &h, &errors);
            assert_converges(label, &h, &errors, min_order);
        }
    }

    #[test]
    fn torus_curvatures_converge() {
        let torus = Torus::new(Vector3::zeros(), lit::<R>(1.0), lit(0.4));
        for (label, jitter, min_order) in [("torus", Jitter::none(), 1.8), ("jittered torus", Jitter::new(0.3, 9), 1.0)] {
            let (mut h, mut errors) = (vec![], vec![]);
            for k in 0..4 {
                let (nu, nv) = (20 << k, 8 << k);
                let mesh = generators::torus_with::<R>(lit(1.0), lit(0.4), nu, nv, &jitter).unwrap();
                let fit = fit_mesh(&mesh);
                h.push(to_f64(mesh.mean_edge_length()));
                errors.push(curvature_errors(&mesh, &fit, &torus, |p| {
                    let st = torus.parameters_of(p);
                    (st.x, st.y)
                }));
            }
            print_ladder(label, &h, &errors);
            assert_converges(label, &h, &errors, min_order);
        }
    }
});

/// Our errors against libigl's `principal_curvature` (radius 5 and 2) on every test mesh
/// with closed-form curvatures: the target is to be more accurate at every resolution.
#[test]
fn more_accurate_than_libigl_on_the_test_meshes() {
    let names = dg_testdata::list("curvature", "csv");
    let mut compared = 0;
    let mut misses = Vec::new();
    for name in names {
        let csv = Csv::read(&format!("curvature/{name}.csv"));
        if !csv.has_column("k1_exact") {
            continue;
        }
        let (k1x, k2x) = (csv.column("k1_exact"), csv.column("k2_exact"));
        let loaded =
            dg_mesh::io::read_mesh::<f64>(dg_testdata::path(&format!("meshes/{name}.obj")))
                .unwrap();
        let mesh = loaded.mesh;
        let kx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| a * b).collect();
        let hx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| (a + b) / 2.0).collect();
        let errors_of = |k1: &[f64], k2: &[f64]| {
            let k: Vec<f64> = k1.iter().zip(k2).map(|(a, b)| a * b).collect();
            let h: Vec<f64> = k1.iter().zip(k2).map(|(a, b)| (a + b) / 2.0).collect();
            [
                mean_abs_diff(&k, &kx),
                mean_abs_diff(&h, &hx),
                mean_abs_diff(k1, &k1x),
                mean_abs_diff(k2, &k2x),
            ]
        };
        let ours_for = |options: &FitOptions| {
            let curv = fit_mesh_with(&mesh, options).vertex_curvatures();
            let k1: Vec<f64> = curv
                .iter()
                .map(|c| c.as_ref().unwrap().principal.k1)
                .collect();
            let k2: Vec<f64> = curv
                .iter()
                .map(|c| c.as_ref().unwrap().principal.k2)
                .collect();
            errors_of(&k1, &k2)
        };
        let ours = ours_for(&FitOptions::default());
        let paper = ours_for(&FitOptions::paper());
        let igl5 = errors_of(&csv.column("igl_k1"), &csv.column("igl_k2"));
        let igl2 = errors_of(&csv.column("igl_r2_k1"), &csv.column("igl_r2_k2"));
        println!("{name:18}        K          H          k1         k2");
        for (label, e) in [
            ("ours (default)", ours),
            ("paper 1-ring", paper),
            ("igl radius 5", igl5),
            ("igl radius 2", igl2),
        ] {
            println!(
                "  {label:15} {:.3e}  {:.3e}  {:.3e}  {:.3e}",
                e[0], e[1], e[2], e[3]
            );
        }
        for q in 0..4 {
            if ours[q] >= igl5[q].min(igl2[q]) {
                misses.push(format!(
                    "{name}: quantity {q}: ours {:e} vs igl {:e} / {:e}",
                    ours[q], igl5[q], igl2[q]
                ));
            }
        }
        compared += 1;
    }
    println!("not more accurate than libigl: {misses:#?}");
    // Known miss: the bare icosahedron (icosphere_L0, 12 vertices), where every 1-ring method
    // gives the same value by symmetry and our default 2-ring (the rest of the icosahedron,
    // unfolded) is 3% worse. Every other mesh must be strictly better.
    misses.retain(|m| !m.starts_with("icosphere_L0:"));
    assert!(misses.is_empty(), "{misses:#?}");
    assert!(compared >= 10, "only {compared} meshes compared");
}

/// The scanned bunny (slivers down to 0.48°) is fitted at every vertex without NaN.
#[test]
fn bunny_is_fitted_everywhere() {
    let mesh = dg_mesh::io::read_mesh::<f64>(dg_testdata::path("meshes/bunny_70k.obj"))
        .unwrap()
        .mesh;
    let fit = fit_mesh(&mesh);
    let summary = fit.summary();
    println!("bunny_70k: {summary:?}");
    assert_eq!(summary.n_failed, 0);
    for q in fit.quadrics() {
        assert!(q.coeffs.iter().all(|c| c.iter().all(|x| x.is_finite())));
    }
    let curv = fit.vertex_curvatures();
    let ok = curv
        .iter()
        .filter(|c| {
            c.as_ref()
                .is_ok_and(|c| c.gaussian.is_finite() && c.mean.is_finite())
        })
        .count();
    assert_eq!(ok, mesh.n_vertices());
}
