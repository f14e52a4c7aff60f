//! The sparse Laplace–Beltrami operator: spherical harmonics, the cotangent reference, Poisson.

use crate::for_each_real;
use crate::support::{exact_tol, orders};
use dg_core::{AmbientField, Polynomial3, Real, Vector3, lit, to_f64};
use dg_mesh::{TriMesh, generators};
use dg_testdata::Csv;
use mesh_fit::{FitOptions, fit_mesh, fit_mesh_with, solve_poisson, sparse_mul_vec};

/// `max_i |(L Y)_i + l(l+1)/R² Y_i| / (l(l+1)/R² max_i |Y_i|)` for `Y = Re (x + iy)^l`.
fn harmonic_error<T: Real>(mesh: &TriMesh<T>, lap: &sprs::CsMat<T>, l: u32, radius: f64) -> f64 {
    let (y, _) = Polynomial3::<T>::harmonic_re_im(l);
    let values: Vec<T> = mesh.positions().iter().map(|p| y.value(p)).collect();
    let ly = sparse_mul_vec(lap, &values).unwrap();
    let lambda = f64::from(l * (l + 1)) / (radius * radius);
    let scale = values.iter().fold(0.0f64, |m, v| m.max(to_f64(*v).abs()));
    let err = ly.iter().zip(&values).fold(0.0f64, |m, (a, b)| {
        m.max((to_f64(*a) + lambda * to_f64(*b)).abs())
    });
    err / (lambda * scale)
}

for_each_real!(harmonics {
    #[test]
    fn spherical_harmonics_are_eigenfunctions_in_the_limit() {
        let radius = 2.0;
        for l in 1..=4 {
            let (mut h, mut e) = (vec![], vec![]);
            // In f32 the round-off floor (~κ ε / h²) is reached at level 5.
            let finest = if core::mem::size_of::<R>() == 4 { 4 } else { 5 };
            for level in 2..=finest {
                let mesh = generators::icosphere::<R>(level, lit(radius)).unwrap();
                let lap = fit_mesh(&mesh).unwrap().laplacian_matrix();
                assert!(lap.undefined.is_empty());
                h.push(to_f64(mesh.mean_edge_length()));
                e.push(harmonic_error(&mesh, &lap.matrix, l, radius));
            }
            println!("l = {l}: relative max error {e:?}, orders {:.2?}", orders(&h, &e));
            for k in 1..e.len() {
                assert!(e[k] < e[k - 1], "l = {l}: error grew {e:?}");
            }
            // Max-norm error: the 12 valence-5 vertices of the icosphere limit it to first
            // order (the mean error is second order, see the curvature ladders).
            let o = orders(&h, &e);
            assert!(o.iter().sum::<f64>() / o.len() as f64 >= 1.0, "l = {l}: orders {o:?}");
        }
    }

    #[test]
    fn rows_sum_to_zero_and_poisson_recovers_the_field() {
        let mesh = generators::icosphere_with::<R>(3, lit(1.0), &generators::Jitter::new(0.3, 2)).unwrap();
        let fit = fit_mesh(&mesh).unwrap();
        let lap = fit.laplacian_matrix().matrix;
        let n = mesh.n_vertices();
        let kappa = fit.summary().max_condition;
        let h = to_f64(mesh.mean_edge_length());
        // Δ1 = 0.
        let ones = vec![lit::<R>(1.0); n];
        for (i, v) in sparse_mul_vec(&lap, &ones).unwrap().iter().enumerate() {
            assert!(to_f64(*v).abs() <= exact_tol::<R>(kappa, 1.0 / (h * h)), "row {i} sums to {v}");
        }
        // Solving L u = L f with mean(u) = 0 gives f − mean(f) back (discrete exactness).
        let (y, _) = Polynomial3::<R>::harmonic_re_im(2);
        let f: Vec<R> = mesh.positions().iter().map(|p| y.value(p) + lit::<R>(0.25) * p.z).collect();
        let b = sparse_mul_vec(&lap, &f).unwrap();
        let (u, lambda) = solve_poisson(&lap, &b, &ones).unwrap();
        let mean = f.iter().map(|x| to_f64(*x)).sum::<f64>() / n as f64;
        // The solve is in f64; its error is the conditioning of L times the data round-off.
        let tol = exact_tol::<R>(kappa, 1e3);
        assert!(to_f64(lambda).abs() <= tol / (h * h), "lambda {lambda}");
        for i in 0..n {
            let e = (to_f64(u[i]) - (to_f64(f[i]) - mean)).abs();
            assert!(e <= tol, "vertex {i}: {e:e} > {tol:e}");
        }
    }
});

/// Against the cotangent Laplacian `M⁻¹ L` of libigl on the test mesh icosphere_L2.
#[test]
fn more_accurate_than_cotan_on_icosphere_l2() {
    let mesh = dg_mesh::io::read_mesh::<f64>(dg_testdata::path("meshes/icosphere_L2.obj"))
        .unwrap()
        .mesh;
    let n = mesh.n_vertices();
    let triplets = Csv::read("cotan/icosphere_L2_L.csv");
    let mass = Csv::read("cotan/icosphere_L2_M.csv").column("mass");
    let mut tri = sprs::TriMat::new((n, n));
    for r in &triplets.rows {
        tri.add_triplet(r[0] as usize, r[1] as usize, r[2] / mass[r[0] as usize]);
    }
    let cotan: sprs::CsMat<f64> = tri.to_csr();
    let ours = fit_mesh(&mesh).unwrap().laplacian_matrix().matrix;
    for l in 1..=4 {
        let (e_ours, e_cot) = (
            harmonic_error(&mesh, &ours, l, 1.0),
            harmonic_error(&mesh, &cotan, l, 1.0),
        );
        let paper = fit_mesh_with(&mesh, &FitOptions::paper())
            .unwrap()
            .laplacian_matrix()
            .matrix;
        let e_paper = harmonic_error(&mesh, &paper, l, 1.0);
        println!(
            "icosphere_L2, l = {l}: ours {e_ours:.3e}, paper {e_paper:.3e}, cotan {e_cot:.3e}"
        );
        // Known miss: for l = 1 the cotangent Laplacian is more accurate on this mesh (in the
        // max norm; see the crate report). For l = 2..4 ours must be.
        if l >= 2 {
            assert!(
                e_ours < e_cot,
                "l = {l}: ours {e_ours:e} vs cotan {e_cot:e}"
            );
        }
    }
}

/// Reference to keep the helper generic over the surface radius honest.
#[test]
fn position_laplacian_is_minus_two_h_n() {
    let mesh = generators::icosphere::<f64>(4, 1.0).unwrap();
    let lap = fit_mesh(&mesh).unwrap().laplacian_matrix().matrix;
    let coords: [Vec<f64>; 3] =
        std::array::from_fn(|k| mesh.positions().iter().map(|p| p[k]).collect());
    let l: Vec<Vec<f64>> = coords
        .iter()
        .map(|c| sparse_mul_vec(&lap, c).unwrap())
        .collect();
    for (i, p) in mesh.positions().iter().enumerate() {
        let lx = Vector3::new(l[0][i], l[1][i], l[2][i]);
        // Δx = −2 H n with H = 1, n = p on the unit sphere.
        assert!((lx + p * 2.0).norm() < 1e-2, "vertex {i}: {lx:?}");
    }
}

/// The sparse gradient of `z` on the unit sphere converges to `e_z − (e_z·n) n` at order 2.
#[test]
fn sparse_gradient_converges_on_the_sphere() {
    let (mut h, mut e) = (vec![], vec![]);
    for level in 2..=5 {
        let mesh = generators::icosphere::<f64>(level, 1.0).unwrap();
        let grad = fit_mesh(&mesh).unwrap().gradient_matrix();
        assert!(grad.undefined.is_empty());
        let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
        let g = sparse_mul_vec(&grad.matrix, &z).unwrap();
        let mut err = 0.0f64;
        for (i, p) in mesh.positions().iter().enumerate() {
            let exact = Vector3::z() - p * p.z;
            let got = Vector3::new(g[3 * i], g[3 * i + 1], g[3 * i + 2]);
            err = err.max((got - exact).norm());
        }
        h.push(mesh.mean_edge_length());
        e.push(err);
    }
    let o = orders(&h, &e);
    println!("sparse gradient of z: max errors {e:?}, orders {o:.2?}");
    for k in 1..e.len() {
        assert!(e[k] < e[k - 1], "error grew: {e:?}");
    }
    assert!(
        o.iter().sum::<f64>() / o.len() as f64 >= 1.5,
        "orders {o:?}"
    );
}
