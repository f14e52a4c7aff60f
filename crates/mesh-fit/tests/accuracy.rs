//! Convergence ladders of the vertex curvatures on the test tori and icospheres (closed-form
//! truth in `data/curvature`), with the observed orders asserted on the finest pair.

use crate::support::{mean_abs_diff, orders};
use dg_mesh::TriMesh;
use dg_testdata::Csv;
use mesh_fit::{FitPreset, fit_mesh_with};

fn load(name: &str) -> TriMesh<f64> {
    let (p, f) = dg_testdata::read_obj(&format!("meshes/{name}.obj"));
    TriMesh::try_new(p.into_iter().map(dg_core::Vector3::from).collect(), f).unwrap()
}

/// Mean |K − K_exact| and |H − H_exact| of a preset, the fallback count, and libigl r2's.
fn errors(name: &str, preset: FitPreset) -> (f64, f64, usize, f64, f64, f64) {
    let mesh = load(name);
    let csv = Csv::read(&format!("curvature/{name}.csv"));
    let (k1, k2) = (csv.column("k1_exact"), csv.column("k2_exact"));
    let k: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| a * b).collect();
    let h: Vec<f64> = k1.iter().zip(&k2).map(|(a, b)| (a + b) / 2.0).collect();
    let (i1, i2) = (csv.column("igl_r2_k1"), csv.column("igl_r2_k2"));
    let ik: Vec<f64> = i1.iter().zip(&i2).map(|(a, b)| a * b).collect();
    let ih: Vec<f64> = i1.iter().zip(&i2).map(|(a, b)| (a + b) / 2.0).collect();
    let fit = fit_mesh_with(&mesh, &preset.options()).unwrap();
    let c = fit.vertex_curvatures();
    assert!(c.failed.is_empty());
    (
        mean_abs_diff(&c.gaussian, &k),
        mean_abs_diff(&c.mean, &h),
        fit.summary().n_fallback,
        mean_abs_diff(&ik, &k),
        mean_abs_diff(&ih, &h),
        mesh.mean_edge_length(),
    )
}

/// The observed order of `preset` on a pair of meshes (no vertex may fall back on either),
/// and that it beats libigl r2 on the finer one.
fn ladder(coarse: &str, fine: &str, preset: FitPreset, min_order: f64) {
    let a = errors(coarse, preset);
    let b = errors(fine, preset);
    assert_eq!((a.2, b.2), (0, 0), "{preset}: fallbacks on the ladder");
    let h = [a.5, b.5];
    for (what, e) in [("K", [a.0, b.0]), ("H", [a.1, b.1])] {
        let o = orders(&h, &e)[0];
        println!("{preset} {coarse} → {fine}: {what} errors {e:?}, order {o:.2}");
        assert!(
            o >= min_order,
            "{preset} {what}: order {o:.2} < {min_order}"
        );
    }
    assert!(
        b.0 < b.3 && b.1 < b.4,
        "{preset} on {fine}: K {} / H {} vs libigl r2 {} / {}",
        b.0,
        b.1,
        b.3,
        b.4
    );
}

#[test]
fn jet4_converges_at_order_three_on_the_jittered_tori() {
    ladder("torus_jit_80x32", "torus_jit_160x64", FitPreset::Jet4, 3.0);
}

#[test]
fn quadric_converges_at_order_two_on_the_regular_tori() {
    ladder(
        "torus_reg_80x32",
        "torus_reg_160x64",
        FitPreset::Quadric,
        1.8,
    );
}

#[test]
fn jet4_converges_on_the_icospheres() {
    ladder("icosphere_L4", "icosphere_L5", FitPreset::Jet4, 3.0);
}

/// On the jittered tori jet4 is more accurate than every other preset at the finest level.
#[test]
fn jet4_is_the_most_accurate_preset_on_fine_irregular_meshes() {
    let jet4 = errors("torus_jit_160x64", FitPreset::Jet4);
    for other in [FitPreset::Jet3, FitPreset::Quadric, FitPreset::Paper] {
        let e = errors("torus_jit_160x64", other);
        assert!(
            jet4.0 < e.0 && jet4.1 < e.1,
            "{other}: {e:?} vs jet4 {jet4:?}"
        );
    }
}
