//! Compares the stencil policies and row weightings on the repository's test meshes against
//! the closed-form curvatures and the libigl reference values (`data/curvature`).
//!
//! Run: `cargo run --release -p mesh-fit --example curvature_study`.

use dg_testdata::Csv;
use mesh_fit::{FitOptions, RowWeighting, StencilPolicy, fit_mesh_with};

fn mean_abs(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64
}

fn main() {
    let meshes = [
        "icosphere_L2",
        "icosphere_L3",
        "icosphere_L4",
        "icosphere_L5",
        "torus_reg_20x8",
        "torus_reg_40x16",
        "torus_reg_80x32",
        "torus_reg_160x64",
        "torus_jit_20x8",
        "torus_jit_40x16",
        "torus_jit_80x32",
        "torus_jit_160x64",
    ];
    let variants: [(&str, FitOptions); 6] = [
        ("1ring/unif", FitOptions::paper()),
        (
            "auto/unif",
            FitOptions::paper().with_stencil(StencilPolicy::Auto),
        ),
        (
            "auto/gauss",
            FitOptions::default().with_stencil(StencilPolicy::Auto),
        ),
        (
            "2ring/unif",
            FitOptions::default().with_weighting(RowWeighting::Uniform),
        ),
        ("2ring/gauss", FitOptions::default()),
        (
            "1ring/gauss",
            FitOptions::paper().with_weighting(RowWeighting::Gaussian),
        ),
    ];
    println!(
        "mean |error| of K and H (k1, k2 in the second table line); igl r5 / r2 are the peers"
    );
    for name in meshes {
        let mesh = dg_mesh::io::read_mesh::<f64>(dg_testdata::path(&format!("meshes/{name}.obj")))
            .expect("test mesh reads")
            .mesh;
        let csv = Csv::read(&format!("curvature/{name}.csv"));
        let (k1x, k2x) = (csv.column("k1_exact"), csv.column("k2_exact"));
        let kx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| a * b).collect();
        let hx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| (a + b) / 2.0).collect();
        let mut line = format!("{name:18}");
        for (tag, r) in [("igl_k", ""), ("igl_r2_k", "r2")] {
            let k1 = csv.column(&format!("{tag}1"));
            let k2 = csv.column(&format!("{tag}2"));
            let k: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| a * b).collect();
            let hh: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| (a + b) / 2.0).collect();
            line += &format!(
                " igl{r:2} K {:.2e} H {:.2e} |",
                mean_abs(&k, &kx),
                mean_abs(&hh, &hx)
            );
        }
        println!("{line}");
        for (label, options) in &variants {
            let fit = fit_mesh_with(&mesh, options);
            let curv = fit.vertex_curvatures();
            let (mut k, mut hh, mut k1, mut k2) = (vec![], vec![], vec![], vec![]);
            for c in &curv {
                let c = c
                    .as_ref()
                    .map(|c| *c)
                    .unwrap_or_else(|_| panic!("failed vertex"));
                k.push(c.gaussian);
                hh.push(c.mean);
                k1.push(c.principal.k1);
                k2.push(c.principal.k2);
            }
            let s = fit.summary();
            println!(
                "   {label:12} K {:.2e} H {:.2e} k1 {:.2e} k2 {:.2e}  (2ring {} svd {} rows {:.1})",
                mean_abs(&k, &kx),
                mean_abs(&hh, &hx),
                mean_abs(&k1, &k1x),
                mean_abs(&k2, &k2x),
                s.n_two_ring,
                s.n_svd,
                s.mean_rows
            );
        }
    }
}
