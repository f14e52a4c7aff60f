//! Against the exact MMP reference distances of the test data (and the analytic columns
//! for the plane and the prism).

use crate::common::*;
use dg_geodesic::{GeodesicSolver, GeodesicSource};
use dg_mesh::VertexId;

fn check(mesh_name: &str) {
    let (p, f) = read_test_mesh(mesh_name);
    let mesh = mesh_as::<f64>(&p, &f);
    let diag = diagonal(&mesh);
    let reference = dg_testdata::Csv::read(&format!("geodesic/{mesh_name}.csv"));
    let (header, rows) = (reference.header, reference.rows);
    let solver = GeodesicSolver::new(&mesh);
    for (col, set) in [(1usize, "single"), (2, "multi")] {
        let src: Vec<GeodesicSource<f64>> = dg_testdata::geodesic_sources(mesh_name, set)
            .into_iter()
            .map(|v| GeodesicSource::Vertex(VertexId(v)))
            .collect();
        let d = solver.distances(&src).expect("solve");
        let mut ours = vec![0.0; rows.len()];
        let mut reference = vec![0.0; rows.len()];
        for (k, r) in rows.iter().enumerate() {
            ours[k] = d[r[0] as usize];
            reference[k] = r[col];
        }
        let err = max_abs_diff(&ours, &reference);
        println!("{mesh_name} {set}: max abs error {err:.3e} (diag {diag:.3})");
        assert!(
            err <= tol::reference(diag),
            "{mesh_name} {set}: max abs error {err:e} > {:e}",
            tol::reference(diag)
        );
        // Analytic columns: exact for the plane and the prism.
        let analytic = format!("{set}_analytic");
        if let Some(a) = header.iter().position(|h| *h == analytic)
            && (mesh_name.starts_with("plane") || mesh_name.starts_with("prism"))
        {
            let exact: Vec<f64> = rows.iter().map(|r| r[a]).collect();
            let err = max_abs_diff(&ours, &exact);
            println!("{mesh_name} {set}: max abs error vs analytic {err:.3e}");
            assert!(err <= 1e-12 * diag, "{mesh_name} {set} analytic: {err:e}");
        }
    }
}

macro_rules! reference_tests {
    ($($name:ident => $mesh:literal $(, $ignore:meta)?;)*) => {
        $(
            #[test]
            $(#[$ignore])?
            fn $name() {
                check($mesh);
            }
        )*
    };
}

// Every reference mesh runs by default: the largest (bunny_70k, 70k faces) takes about
// a second in the opt-level-1 test build.
reference_tests! {
    plane_jit_17 => "plane_jit_17";
    plane_jit_65 => "plane_jit_65";
    prism_24x33 => "prism_24x33";
    bunny_500 => "bunny_500";
    icosphere_l0 => "icosphere_L0";
    icosphere_l1 => "icosphere_L1";
    icosphere_l2 => "icosphere_L2";
    icosphere_l3 => "icosphere_L3";
    icosphere_l4 => "icosphere_L4";
    torus_reg_20x8 => "torus_reg_20x8";
    torus_reg_40x16 => "torus_reg_40x16";
    torus_reg_80x32 => "torus_reg_80x32";
    torus_jit_20x8 => "torus_jit_20x8";
    torus_jit_40x16 => "torus_jit_40x16";
    torus_jit_80x32 => "torus_jit_80x32";
    icosphere_l5 => "icosphere_L5";
    torus_reg_160x64 => "torus_reg_160x64";
    torus_jit_160x64 => "torus_jit_160x64";
    bunny_70k => "bunny_70k";
}
