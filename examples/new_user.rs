//! A new user's first run: their own arrays in, curvature, a field, distances and matrices out,
//! in f64 and f32, with no glue types. `cargo run --example new_user`
use nearly_smooth::core::{Real, lit};
use nearly_smooth::{FacePoint, Source, Surface, SurfaceOptions};

fn run<T: Real>() -> Result<(), Box<dyn std::error::Error>> {
    // The user's own plain arrays (here a unit icosphere).
    let sphere = nearly_smooth::mesh::generators::icosphere::<T>(3, T::one())?;
    let positions: Vec<[T; 3]> = sphere.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
    let faces: Vec<[usize; 3]> = sphere
        .faces()
        .iter()
        .map(|f| f.map(|i| i as usize))
        .collect();

    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default())?;
    let at_vertices = surface.vertex_curvature()?;
    let points = [FacePoint::new(148, [0.2, 0.3, 0.5].map(lit::<T>))];
    let at_points = surface.curvature_at(&points)?;
    let x: Vec<T> = positions.iter().map(|p| p[0]).collect();
    let dx = surface.evaluate_field(&surface.field(&x)?, &points)?;
    let distance = surface.geodesic_field(&[Source::Vertex(0)])?;
    let g = surface.evaluate_field(&distance, &points)?.gradient[0];
    let lx = surface.laplacian_matrix()?.apply(&x)?;
    println!(
        "{}: K(v0) = {:.4}, H(p) = {:.4}, Δx(p) = {:.4} vs −2x = {:.4}, |∇d(p)| = {:.4}, \
         (Lx)(v0) = {:.4} vs {:.4}, {} failed vertices",
        std::any::type_name::<T>(),
        at_vertices.gaussian[0],
        at_points.mean[0],
        dx.laplacian[0],
        -at_points.position[0][0] * lit(2.0),
        (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt(),
        lx[0],
        -x[0] * lit(2.0),
        at_vertices.failed.len(),
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    run::<f64>()?;
    run::<f32>()
}
