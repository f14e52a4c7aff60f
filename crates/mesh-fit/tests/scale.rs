//! Scale invariance: curvatures of the icosphere scaled by 1e±100 are those of the unit one
//! divided by the scale (lengths are normalised before anything is squared).

use dg_mesh::TriMesh;
use mesh_fit::fit_mesh;

#[test]
fn curvature_of_a_scaled_icosphere_scales_inversely() {
    let unit = dg_mesh::generators::icosphere::<f64>(2, 1.0).unwrap();
    let reference = fit_mesh(&unit).unwrap().vertex_curvatures();
    assert!(reference.failed.is_empty());
    for scale in [1e100, 1e-100] {
        let scaled = TriMesh::try_new(
            unit.positions().iter().map(|p| p * scale).collect(),
            unit.faces().to_vec(),
        )
        .unwrap();
        let k = fit_mesh(&scaled).unwrap().vertex_curvatures();
        assert!(k.failed.is_empty(), "scale {scale}: {:?}", k.failed);
        for v in 0..unit.n_vertices() {
            let (h, h0) = (k.mean[v] * scale, reference.mean[v]);
            let (g, g0) = (k.gaussian[v] * scale * scale, reference.gaussian[v]);
            assert!(
                (h - h0).abs() <= 1e-9 * h0.abs(),
                "scale {scale}, vertex {v}: H {h} vs {h0}"
            );
            assert!(
                (g - g0).abs() <= 1e-9 * g0.abs(),
                "scale {scale}, vertex {v}: K {g} vs {g0}"
            );
        }
    }
}
