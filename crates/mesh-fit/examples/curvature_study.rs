//! Vertex curvature of every preset on the repository's test meshes against the closed forms
//! and the libigl reference values (`data/curvature`), with the fallback counts.
//!
//! Run: `cargo run --release -p mesh-fit --example curvature_study [MESH…]` (the environment
//! variable `MAX_KAPPA_RHO` overrides the fallback threshold, for tuning it).

use dg_testdata::Csv;
use mesh_fit::{FitPreset, fit_mesh_with};

fn mean_abs(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let default = [
        "icosphere_L3",
        "icosphere_L4",
        "icosphere_L5",
        "torus_reg_40x16",
        "torus_reg_80x32",
        "torus_reg_160x64",
        "torus_jit_20x8",
        "torus_jit_40x16",
        "torus_jit_80x32",
        "torus_jit_160x64",
    ];
    let meshes: Vec<&str> = if args.is_empty() {
        default.to_vec()
    } else {
        args.iter().map(String::as_str).collect()
    };
    println!("mean |error| of K and H at the vertices; libigl r5 (igl) / r2 are the peers");
    for name in meshes {
        let mesh =
            dg_mesh::io::read_mesh::<f64>(dg_testdata::path(&format!("meshes/{name}.obj")))?.mesh;
        let csv = Csv::read(&format!("curvature/{name}.csv"));
        let (k1x, k2x) = (csv.column("k1_exact"), csv.column("k2_exact"));
        let kx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| a * b).collect();
        let hx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| (a + b) / 2.0).collect();
        let mut line = format!("{name:18}");
        for (tag, r) in [("igl_k", "r5"), ("igl_r2_k", "r2")] {
            let k1 = csv.column(&format!("{tag}1"));
            let k2 = csv.column(&format!("{tag}2"));
            let k: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| a * b).collect();
            let hh: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| (a + b) / 2.0).collect();
            line += &format!(
                " igl {r} K {:.2e} H {:.2e} |",
                mean_abs(&k, &kx),
                mean_abs(&hh, &hx)
            );
        }
        println!("{line}");
        for preset in FitPreset::ALL {
            let mut options = preset.options();
            if let Some(t) = std::env::var("MAX_KAPPA_RHO")
                .ok()
                .and_then(|s| s.parse().ok())
            {
                options = options.with_max_kappa_rho(t);
            }
            let fit = fit_mesh_with(&mesh, &options)?;
            let c = fit.vertex_curvatures();
            let s = fit.summary();
            println!(
                "   {:8} K {:.2e} H {:.2e} k1 {:.2e} k2 {:.2e}  (failed {} fallbacks small {} curved {} svd {} rows {:.1})",
                preset.name(),
                mean_abs(&c.gaussian, &kx),
                mean_abs(&c.mean, &hx),
                mean_abs(&c.k1, &k1x),
                mean_abs(&c.k2, &k2x),
                s.n_failed,
                s.n_fallback_small_stencil,
                s.n_fallback_curved,
                s.n_svd,
                s.mean_rows
            );
        }
    }
    Ok(())
}
