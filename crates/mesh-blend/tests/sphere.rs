//! Sphere of radius R with the exact distance field from a point s: |∇d| = 1 and tangent,
//! Δd = cot(d/R)/R, Hessian eigenvalues {0, cot(d/R)/R}, K = 1/R², H = 1/R, away from s and its
//! antipode; errors fall under refinement (orders printed).

use crate::real_tests;
use crate::support::{Setup, orders, random_points, v64};
use dg_core::Parallelism;
use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use mesh_blend::Method;

/// Max errors over random points: [|∇d|−1, ∇d·n, Δd, Hessian eigenvalues, K, H].
fn sphere_errors<T: Real>(level: u32, radius: f64, jitter: f64) -> (f64, [f64; 6]) {
    let mesh =
        generators::icosphere_with::<T>(level, lit(radius), &Jitter::new(jitter, 3)).unwrap();
    let setup = Setup::new(mesh);
    let source = Vector3::new(0.3, -0.5, 0.8).normalize() * radius;
    let dist = |p: &Vector3<f64>| radius * p.cross(&source).norm().atan2(p.dot(&source));
    let field = setup.fit_values(|p| lit(dist(&v64(p))));
    let eval = setup.evaluator(Method::Smooth);
    let points = random_points(&setup.mesh, 400, 7);
    let results = eval
        .evaluate_batch(&points, &[&field], Parallelism::Rayon)
        .unwrap();
    let mut e = [0f64; 6];
    for r in results {
        let r = r.unwrap();
        let x = v64(&r.geometry.position);
        let d = dist(&x);
        let angle = d / radius;
        if !(0.35..=std::f64::consts::PI - 0.35).contains(&angle) {
            continue;
        }
        let n_exact = x.normalize();
        let f = &r.fields[0];
        let g = v64(&f.gradient);
        let lap = (angle.cos() / angle.sin()) / radius;
        e[0] = e[0].max((g.norm() - 1.0).abs());
        e[1] = e[1].max(g.dot(&n_exact).abs());
        e[2] = e[2].max((to_f64(f.laplacian) - lap).abs());
        let (lo, hi) = (lap.min(0.0), lap.max(0.0));
        e[3] = e[3]
            .max((to_f64(f.hessian_eigen.min) - lo).abs())
            .max((to_f64(f.hessian_eigen.max) - hi).abs());
        e[4] = e[4].max((to_f64(r.geometry.curvature.gaussian) - 1.0 / (radius * radius)).abs());
        e[5] = e[5].max((to_f64(r.geometry.curvature.mean) - 1.0 / radius).abs());
    }
    (setup.h(), e)
}

fn ladder<T: Real>(levels: &[u32], jitter: f64) {
    let radius = 1.7;
    let names = ["|grad d|-1", "grad.n", "lap d", "hess eig", "K", "H"];
    let runs: Vec<(f64, [f64; 6])> = levels
        .iter()
        .map(|&l| sphere_errors::<T>(l, radius, jitter))
        .collect();
    let h: Vec<f64> = runs.iter().map(|r| r.0).collect();
    for q in 0..6 {
        let e: Vec<f64> = runs.iter().map(|r| r.1[q]).collect();
        println!(
            "sphere {} jitter {jitter}: {:>10} max errors {:?} orders {:?}",
            std::any::type_name::<T>(),
            names[q],
            e.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>(),
            orders(&h, &e)
                .iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
        );
        for k in 1..e.len() {
            assert!(
                e[k] < e[k - 1],
                "{}: error did not fall from level {} to {}: {e:?}",
                names[q],
                levels[k - 1],
                levels[k]
            );
        }
    }
}

fn sphere_distance_field_converges<T: Real>() {
    ladder::<T>(&[2, 3, 4], 0.0);
}

fn sphere_jittered_converges<T: Real>() {
    ladder::<T>(&[2, 3, 4], 0.25);
}

real_tests!(sphere_distance_field_converges, sphere_jittered_converges);
