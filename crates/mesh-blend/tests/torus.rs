//! Torus: K and H at random points against the closed form at the nearest point of the torus,
//! falling under refinement, regular and jittered.

use crate::real_tests;
use crate::support::{Setup, orders, random_points};
use dg_core::Parallelism;
use dg_core::{AnalyticSurface, Real, Torus, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use mesh_blend::Method;

fn torus_errors<T: Real>(nu: usize, nv: usize, jitter: f64) -> (f64, [f64; 2]) {
    let (big, small) = (1.0, 0.4);
    let mesh =
        generators::torus_with::<T>(lit(big), lit(small), nu, nv, &Jitter::new(jitter, 5)).unwrap();
    let setup = Setup::new(mesh);
    let torus = Torus::new(Vector3::zeros(), big, small);
    let eval = setup.evaluator(Method::Smooth);
    let points = random_points(&setup.mesh, 400, 9);
    let mut e = [0f64; 2];
    for g in eval.geometry_batch(&points, Parallelism::Rayon) {
        let g = g.unwrap();
        let x = crate::support::v64(&g.position);
        let uv = torus.parameters_of(&x);
        e[0] = e[0]
            .max((to_f64(g.curvature.gaussian) - torus.exact_gaussian_curvature(uv.x, uv.y)).abs());
        e[1] = e[1].max((to_f64(g.curvature.mean) - torus.exact_mean_curvature(uv.x, uv.y)).abs());
    }
    (setup.h(), e)
}

fn ladder<T: Real>(jitter: f64) {
    let sizes = [(20, 8), (40, 16), (80, 32)];
    let runs: Vec<(f64, [f64; 2])> = sizes
        .iter()
        .map(|&(u, v)| torus_errors::<T>(u, v, jitter))
        .collect();
    let h: Vec<f64> = runs.iter().map(|r| r.0).collect();
    for (q, name) in ["K", "H"].iter().enumerate() {
        let e: Vec<f64> = runs.iter().map(|r| r.1[q]).collect();
        println!(
            "torus {} jitter {jitter}: {name} max errors {:?} orders {:?}",
            std::any::type_name::<T>(),
            e.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>(),
            orders(&h, &e)
                .iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
        );
        for k in 1..e.len() {
            assert!(e[k] < e[k - 1], "torus {name}: error did not fall: {e:?}");
        }
    }
}

fn torus_regular_converges<T: Real>() {
    ladder::<T>(0.0);
}

fn torus_jittered_converges<T: Real>() {
    ladder::<T>(0.3);
}

real_tests!(torus_regular_converges, torus_jittered_converges);
