//! A mesh written to disk and read back gives the same operators, bit for bit.

use dg_core::Parallelism;
use dg_core::Vector3;
use dg_mesh::TriMesh;
use dg_mesh::generators::{self, Jitter};
use dg_mesh::io::{Precision, WriteOptions, read_mesh, write_mesh};
use mesh_blend::{
    FaceCorners, Method, PoissonOptions, PoissonTarget, SurfaceEvaluator, poisson_disk_samples,
};

fn curvatures(mesh: &TriMesh<f64>) -> Vec<(f64, f64, Vector3<f64>)> {
    let fit = mesh_fit::fit_mesh(mesh).expect("valid default options");
    let corners = FaceCorners::from_patches(mesh, fit.patches(), fit.polar()).unwrap();
    let eval = SurfaceEvaluator::try_new(mesh, &corners, fit.patches(), Method::Smooth).unwrap();
    let samples = poisson_disk_samples(
        mesh,
        &PoissonOptions {
            target: PoissonTarget::Count(300),
            seed: 7,
            ..PoissonOptions::default()
        },
    )
    .unwrap();
    eval.geometry_batch(&samples.points, Parallelism::Sequential)
        .into_iter()
        .map(|g| {
            let g = g.unwrap();
            (g.curvature.gaussian, g.curvature.mean, g.normal)
        })
        .collect()
}

#[test]
fn operators_survive_a_trip_through_every_writer() {
    let mesh = generators::torus_with::<f64>(1.0, 0.35, 24, 10, &Jitter::new(0.3, 5)).unwrap();
    let expected = curvatures(&mesh);
    let dir = tempfile::tempdir().unwrap();
    for name in ["m.obj", "m.ply"] {
        let path = dir.path().join(name);
        write_mesh(&path, &mesh, &WriteOptions::new().precision(Precision::F64)).unwrap();
        let loaded = read_mesh::<f64>(&path).unwrap().mesh;
        assert_eq!(loaded.faces(), mesh.faces());
        assert_eq!(curvatures(&loaded), expected, "{name}");
    }
}
