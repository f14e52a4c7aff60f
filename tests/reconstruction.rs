//! The reconstructed fine mesh (paper Fig. 2) of a coarse sphere lies on the sphere far better
//! than the coarse mesh does, and is a valid closed mesh of the same topology.

use dg_mesh::generators;
use mesh_blend::{FaceCorners, Method, SurfaceEvaluator, reconstruct_mesh};
use mesh_fit::FitPreset;

fn max_radial_error(positions: &[dg_core::Vector3<f64>]) -> f64 {
    positions
        .iter()
        .map(|p| (p.norm() - 1.0).abs())
        .fold(0.0, f64::max)
}

/// The default jet4 from level 2 (on the 42-vertex level 1 a 3-ring spans most of the sphere,
/// where the quadric is the better preset: see docs/ACCURACY.md), the quadric from level 1.
#[test]
fn reconstruction_of_a_coarse_sphere() {
    for (preset, levels) in [
        (FitPreset::Jet4, [2u32, 3, 4]),
        (FitPreset::Quadric, [1, 2, 3]),
    ] {
        reconstruction_ladder(preset, levels);
    }
}

fn reconstruction_ladder(preset: FitPreset, levels: [u32; 3]) {
    let mut previous = f64::INFINITY;
    for level in levels {
        let mesh = generators::icosphere::<f64>(level, 1.0).unwrap();
        let fit = mesh_fit::fit_mesh_with(&mesh, &preset.options()).expect("valid preset");
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar()).unwrap();
        let eval =
            SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Smooth).unwrap();
        let k = 6;
        let fine = reconstruct_mesh(&eval, k).unwrap().mesh;
        assert_eq!(fine.n_faces(), mesh.n_faces() * k * k);
        assert_eq!(fine.topology().euler_characteristic(), 2);
        // Linear subdivision of the coarse mesh (the same samples on the flat faces).
        let flat = reconstruct_mesh(
            &SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Linear).unwrap(),
            k,
        )
        .unwrap()
        .mesh;
        let (ours, linear) = (
            max_radial_error(fine.positions()),
            max_radial_error(flat.positions()),
        );
        println!(
            "{preset}, icosphere L{level}: max radial error blended {ours:.3e}, flat {linear:.3e}"
        );
        assert!(ours < linear / 4.0, "{preset} L{level}: {ours} vs {linear}");
        assert!(
            ours < previous / 4.0,
            "no O(h²) convergence: {previous} → {ours}"
        );
        previous = ours;
    }
}
