//! Compares the stencil policies and row weightings on the shared test meshes against the
//! closed-form curvatures and the libigl reference (`/work/shared/data/curvature`).
//!
//! Run: `cargo run --release -p mesh-fit --example curvature_study [DATA_DIR]`.

use std::path::{Path, PathBuf};

use mesh_fit::{FitOptions, RowWeighting, StencilPolicy, fit_mesh_with};

fn read_csv(path: &Path) -> Option<(Vec<String>, Vec<Vec<f64>>)> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut lines = text.lines();
    let header: Vec<String> = lines.next()?.split(',').map(str::to_owned).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    Some((header, rows))
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let c = header.iter().position(|h| h == name).expect("column");
    rows.iter().map(|r| r[c]).collect()
}

fn mean_abs(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64
}

fn main() {
    let data = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data"))
        });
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
        let mesh_path = data.join("meshes").join(format!("{name}.obj"));
        let Ok(loaded) = dg_mesh::io::read_mesh::<f64>(&mesh_path) else {
            println!("{name}: missing, skipped");
            continue;
        };
        let mesh = loaded.mesh;
        let Some((h, rows)) = read_csv(&data.join("curvature").join(format!("{name}.csv"))) else {
            continue;
        };
        let (k1x, k2x) = (column(&h, &rows, "k1_exact"), column(&h, &rows, "k2_exact"));
        let kx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| a * b).collect();
        let hx: Vec<f64> = k1x.iter().zip(&k2x).map(|(a, b)| (a + b) / 2.0).collect();
        let mut line = format!("{name:18}");
        for (tag, r) in [("igl_k", ""), ("igl_r2_k", "r2")] {
            let k1 = column(&h, &rows, &format!("{tag}1"));
            let k2 = column(&h, &rows, &format!("{tag}2"));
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
