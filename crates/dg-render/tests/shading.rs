//! Smooth (Phong) shading with given normals is continuous across triangle edges; flat
//! shading is not.

use dg_render::{Normals, Projection, RenderOptions, Rendering, Scene, UpAxis, View, render};

use crate::common::{octasphere, tolerance};

/// Shades of a grey sphere: steps across edges and inside faces.
#[derive(Debug)]
struct Steps {
    /// `|D|` of windows whose four pixels lie in one triangle.
    interior: Vec<f64>,
    /// `|D|` of windows with two pixels in one triangle and two in its neighbour.
    edge: Vec<f64>,
}

/// Scans the rows of the sphere's picture (inside 80% of its radius, away from the silhouette)
/// with four-pixel windows `I(x−1), I(x), I(x+1), I(x+2)` and measures the step between the
/// middle pixels beyond the local slope,
/// `D = (I(x+1) − I(x)) − ½((I(x) − I(x−1)) + (I(x+2) − I(x+1)))`.
/// On a continuous shading `D` is rounding plus a term of the order of the change of slope
/// over a pixel; where the shading jumps it is the jump.
fn steps(r: &Rendering) -> Steps {
    let [cx, cy, _] = r.camera.project([0.0; 3]).unwrap();
    let [right, _, _] = r.camera.axes();
    let edge = r.camera.project(right).unwrap();
    let radius = ((edge[0] - cx).powi(2) + (edge[1] - cy).powi(2)).sqrt();
    let (w, h) = (r.image.width(), r.image.height());
    let mut out = Steps {
        interior: Vec::new(),
        edge: Vec::new(),
    };
    for y in 0..h {
        for x in 1..w - 2 {
            let inside = |x: u32| {
                let (dx, dy) = (f64::from(x) + 0.5 - cx, f64::from(y) + 0.5 - cy);
                (dx * dx + dy * dy).sqrt() < 0.8 * radius
            };
            if !(inside(x - 1) && inside(x + 2)) {
                continue;
            }
            let face: Vec<Option<usize>> = (x - 1..=x + 2).map(|x| r.triangle_at(x, y)).collect();
            let i: Vec<f64> = (x - 1..=x + 2)
                .map(|x| f64::from(r.image.pixel(x, y)[1]))
                .collect();
            let d = ((i[2] - i[1]) - 0.5 * ((i[1] - i[0]) + (i[3] - i[2]))).abs();
            if face.iter().all(|f| *f == face[0]) {
                out.interior.push(d);
            } else if face[0] == face[1] && face[2] == face[3] {
                out.edge.push(d);
            }
        }
    }
    assert!(
        out.interior.len() > 1000 && out.edge.len() > 100,
        "{} {}",
        out.interior.len(),
        out.edge.len()
    );
    out
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

fn sphere_options(projection: Projection) -> RenderOptions {
    RenderOptions::default()
        .with_size(360, 360)
        .with_view(View::new(30.0, 20.0, UpAxis::Z))
        .with_projection(projection)
}

/// The rounding of the four pixels of a window, weighted by `1.5, 1.5, 0.5, 0.5`.
const WINDOW_ROUNDING: f64 = 4.0 * tolerance::ROUNDING;

#[test]
fn smooth_normals_leave_no_step_across_triangle_edges() {
    let (positions, triangles) = octasphere(4);
    for projection in [Projection::Orthographic, Projection::default()] {
        let scene = Scene::new(&positions, &triangles).with_normals(Normals::PerVertex(&positions));
        let r = render(&scene, &sphere_options(projection)).unwrap();
        assert_eq!(r.report.flat_shaded_triangles, 0);
        let s = steps(&r);
        // An edge looks like the inside of a face.
        assert!(
            max(&s.edge) <= max(&s.interior) + WINDOW_ROUNDING,
            "{projection:?}: edge {} vs interior {}",
            max(&s.edge),
            max(&s.interior)
        );
    }
}

#[test]
fn flat_shading_shows_the_edges() {
    let (positions, triangles) = octasphere(4);
    let scene = Scene::new(&positions, &triangles);
    let r = render(&scene, &sphere_options(Projection::Orthographic)).unwrap();
    let s = steps(&r);
    // Orthographic: one normal and one view direction per face, so one colour.
    assert_eq!(max(&s.interior), 0.0);
    // Most edges show a step well beyond what rounding can make.
    let mut edge = s.edge.clone();
    edge.sort_by(f64::total_cmp);
    let median = edge[edge.len() / 2];
    assert!(median > 2.0 * WINDOW_ROUNDING, "median edge step {median}");
    // The criterion that smooth normals pass fails here.
    assert!(max(&s.edge) > max(&s.interior) + WINDOW_ROUNDING);
}
