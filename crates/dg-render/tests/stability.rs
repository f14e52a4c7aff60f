//! Deterministic output, and what does not change the picture.

use dg_render::{
    Glyph, Normals, Projection, RenderOptions, Rendering, Scene, UpAxis, Values, View, render,
    side_by_side,
};

use crate::common::{octasphere, tolerance};

fn options() -> RenderOptions {
    RenderOptions::default()
        .with_size(240, 180)
        .with_view(View::new(-40.0, 25.0, UpAxis::Y))
        .with_isolines(7)
        .with_title("x y")
}

/// Largest difference of one channel between two pictures of the same size.
fn largest_difference(a: &Rendering, b: &Rendering) -> u8 {
    let (a, b) = (a.image.as_bytes(), b.image.as_bytes());
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap()
}

/// One 8-bit step: the change that rounding a shade computed in another order can make.
const ONE_STEP: u8 = (2.0 * tolerance::ROUNDING) as u8;

#[test]
fn the_same_scene_gives_the_same_bytes() {
    let (positions, triangles) = octasphere(5);
    let values: Vec<f64> = positions.iter().map(|p| p[0] * p[1]).collect();
    let glyphs: Vec<Glyph> = positions
        .iter()
        .step_by(7)
        .map(|&p| Glyph::arrow(p, [0.1 * p[1], -0.1 * p[0], 0.0]))
        .collect();
    let scene = Scene::new(&positions, &triangles)
        .with_values(Values::PerVertex(&values))
        .with_normals(Normals::PerVertex(&positions))
        .with_glyphs(&glyphs);
    for projection in [Projection::default(), Projection::Orthographic] {
        let o = options().with_projection(projection);
        let (a, b) = (render(&scene, &o).unwrap(), render(&scene, &o).unwrap());
        assert_eq!(a.image, b.image);
        assert_eq!(a.report, b.report);
        let (mut pa, mut pb) = (Vec::new(), Vec::new());
        a.image.encode_png(&mut pa).unwrap();
        b.image.encode_png(&mut pb).unwrap();
        assert_eq!(pa, pb);
        let fa = side_by_side(&[("one", a.image.clone()), ("two", b.image.clone())]).unwrap();
        let fb = side_by_side(&[("one", a.image), ("two", b.image)]).unwrap();
        assert_eq!(fa, fb);
    }
}

#[test]
fn per_corner_normals_equal_to_the_vertex_normals_give_the_same_picture() {
    let (positions, triangles) = octasphere(3);
    let corners: Vec<[[f64; 3]; 3]> = triangles
        .iter()
        .map(|t| t.map(|v| positions[v as usize]))
        .collect();
    let scene = Scene::new(&positions, &triangles);
    let per_vertex = render(
        &scene.with_normals(Normals::PerVertex(&positions)),
        &options(),
    );
    let per_corner = render(
        &scene.with_normals(Normals::PerCorner(&corners)),
        &options(),
    );
    assert_eq!(per_vertex.unwrap().image, per_corner.unwrap().image);
}

#[test]
fn length_and_orientation_of_the_normals_do_not_matter() {
    let (positions, triangles) = octasphere(3);
    // Every normal scaled by its own factor, every other one reversed.
    let odd: Vec<[f64; 3]> = positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let s = if i % 2 == 0 { 3.5 } else { -0.02 } * (1.0 + i as f64);
            p.map(|c| s * c)
        })
        .collect();
    let scene = Scene::new(&positions, &triangles);
    let unit = render(
        &scene.with_normals(Normals::PerVertex(&positions)),
        &options(),
    )
    .unwrap();
    let odd = render(&scene.with_normals(Normals::PerVertex(&odd)), &options()).unwrap();
    assert_eq!(odd.report.flat_shaded_triangles, 0);
    assert!(largest_difference(&unit, &odd) <= ONE_STEP);
}

#[test]
fn face_normals_given_per_corner_shade_like_flat_shading() {
    let (positions, triangles) = octasphere(3);
    let faces: Vec<[[f64; 3]; 3]> = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let (u, v) = (
                [0, 1, 2].map(|k| b[k] - a[k]),
                [0, 1, 2].map(|k| c[k] - a[k]),
            );
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            [n; 3]
        })
        .collect();
    let scene = Scene::new(&positions, &triangles);
    let flat = render(&scene, &options()).unwrap();
    let given = render(&scene.with_normals(Normals::PerCorner(&faces)), &options()).unwrap();
    assert!(largest_difference(&flat, &given) <= ONE_STEP);
}

#[test]
fn unusable_normals_fall_back_to_flat_shading_and_are_counted() {
    let (positions, triangles) = octasphere(3);
    let mut normals = positions.clone();
    normals[0] = [f64::NAN, 0.0, 0.0];
    normals[1] = [0.0; 3];
    let around = |v: u32| triangles.iter().filter(|t| t.contains(&v)).count();
    let shared = triangles
        .iter()
        .filter(|t| t.contains(&0) && t.contains(&1))
        .count();
    let scene = Scene::new(&positions, &triangles).with_normals(Normals::PerVertex(&normals));
    let r = render(&scene, &options()).unwrap();
    assert_eq!(
        r.report.flat_shaded_triangles,
        around(0) + around(1) - shared
    );
}
