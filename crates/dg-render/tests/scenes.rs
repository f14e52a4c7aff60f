//! The whole renderer on scenes with known pictures.

use dg_render::colorbar::{ColourBarLayout, panel_width};
use dg_render::*;

use crate::common::{add_scaled, close, dot, grid, pixel_of, top_view};

fn flat_options() -> RenderOptions {
    RenderOptions::default()
        .with_size(320, 240)
        .with_view(top_view())
        .with_shading(false)
}

/// Intersection of the ray through the centre of pixel `(x, y)` with the plane `n·p = c`.
fn hit(r: &Rendering, x: u32, y: u32, n: [f64; 3], c: f64) -> [f64; 3] {
    let (o, d) = r.camera.ray(f64::from(x) + 0.5, f64::from(y) + 0.5);
    let s = (c - dot(n, o)) / dot(n, d);
    add_scaled(o, s, d)
}

#[test]
fn flat_square_seen_from_above_shows_the_colour_of_f_equals_x() {
    let (pos, tri) = grid(4, |_, _| 0.0);
    let values: Vec<f64> = pos.iter().map(|p| p[0]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let r = render(&scene, &flat_options()).unwrap();
    assert_eq!(r.report.colour_map, Some(ColourMap::Sequential));
    assert_eq!(r.report.value_range, Some((0.0, 1.0)));
    for (x, y) in [
        (0.05, 0.1),
        (0.3, 0.5),
        (0.5, 0.9),
        (0.77, 0.3),
        (0.95, 0.95),
    ] {
        let (px, py) = pixel_of(&r, [x, y, 0.0]);
        let world = hit(&r, px, py, [0.0, 0.0, 1.0], 0.0);
        let expected = ColourMap::Sequential.colour(world[0]);
        let got = r.image.pixel(px, py);
        assert!(
            close(got, expected, 1),
            "at ({x}, {y}): {got:?} vs {expected:?}"
        );
    }
    // Left is dark purple, right light yellow.
    let (lx, ly) = pixel_of(&r, [0.02, 0.5, 0.0]);
    let (rx, ry) = pixel_of(&r, [0.98, 0.5, 0.0]);
    let (l, rr) = (r.image.pixel(lx, ly), r.image.pixel(rx, ry));
    assert!(
        l[2] > l[1] && rr[0] > rr[2] && rr[1] > rr[2],
        "{l:?} {rr:?}"
    );
}

#[test]
fn background_is_white_outside_the_mesh() {
    let (pos, tri) = grid(2, |_, _| 0.0);
    let values: Vec<f64> = pos.iter().map(|p| p[0]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let r = render(&scene, &flat_options()).unwrap();
    let (w, h) = (r.image.width(), r.image.height());
    for (x, y) in [(0, 0), (0, h - 1), (w - 1, 0), (w - 1, h - 1)] {
        assert_eq!(r.image.pixel(x, y), WHITE);
    }
    // Left of the square (the square is centred and fills the height less the margin).
    let (px, py) = pixel_of(&r, [-0.05, 0.5, 0.0]);
    assert_eq!(r.image.pixel(px, py), WHITE);
    assert_eq!(r.triangle_at(px, py), None);
    let (px, py) = pixel_of(&r, [0.5, 0.5, 0.0]);
    assert_ne!(r.image.pixel(px, py), WHITE);
    assert!(r.triangle_at(px, py).is_some_and(|t| t < tri.len()));
    assert_eq!(r.triangle_at(w, 0), None);
    assert_eq!(r.triangle_at(0, h), None);
}

#[test]
fn perspective_interpolation_is_correct_on_a_tilted_plane() {
    // Two large triangles on the plane z = 0.9 x, seen obliquely with a wide lens: affine
    // screen-space interpolation would be off by several percent of the range here.
    let pos = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.9],
        [1.0, 1.0, 0.9],
        [0.0, 1.0, 0.0],
    ];
    let tri = vec![[0, 1, 2], [0, 2, 3]];
    let values: Vec<f64> = pos.iter().map(|p| p[0]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let options = flat_options()
        .with_view(View::new(70.0, 35.0, UpAxis::Z))
        .with_projection(Projection::Perspective { fov_deg: 80.0 });
    let r = render(&scene, &options).unwrap();
    let normal = [-0.9, 0.0, 1.0];
    let mut checked = 0;
    for &(x, y) in &[(0.2, 0.3), (0.5, 0.5), (0.7, 0.2), (0.35, 0.8), (0.85, 0.6)] {
        let (px, py) = pixel_of(&r, [x, y, 0.9 * x]);
        let world = hit(&r, px, py, normal, 0.0);
        let expected = ColourMap::Sequential.colour(world[0]);
        let got = r.image.pixel(px, py);
        assert!(
            close(got, expected, 1),
            "at ({x}, {y}): {got:?} vs {expected:?}"
        );
        checked += 1;
    }
    assert_eq!(checked, 5);
}

#[test]
fn nearer_surface_hides_farther_one_whatever_the_order() {
    let (mut pos, mut tri) = grid(1, |_, _| 0.0);
    let (upper, upper_tri) = grid(1, |_, _| 1.0);
    let offset = pos.len() as u32;
    pos.extend(upper);
    tri.extend(upper_tri.iter().map(|t| t.map(|v| v + offset)));
    let values: Vec<f64> = pos.iter().map(|p| p[2]).collect();
    for reversed in [false, true] {
        let mut tris = tri.clone();
        if reversed {
            tris.reverse();
        }
        let scene = Scene::new(&pos, &tris).with_values(Values::PerVertex(&values));
        let r = render(&scene, &flat_options()).unwrap();
        let (px, py) = pixel_of(&r, [0.5, 0.4, 1.0]);
        assert!(close(
            r.image.pixel(px, py),
            ColourMap::Sequential.colour(1.0),
            1
        ));
    }
}

#[test]
fn shading_brightens_the_slope_facing_the_light() {
    // A roof along y: the left slope faces −x, the right slope +x. The head light comes from
    // the upper left of the screen, so the left slope is brighter.
    let pos = vec![
        [0.0, 0.0, 0.0],
        [0.5, 0.0, 0.4],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.5, 1.0, 0.4],
        [1.0, 1.0, 0.0],
    ];
    let tri = vec![[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]];
    let scene = Scene::new(&pos, &tri);
    let options = flat_options().with_shading(true);
    let r = render(&scene, &options).unwrap();
    let (lx, ly) = pixel_of(&r, [0.25, 0.5, 0.2]);
    let (rx, ry) = pixel_of(&r, [0.75, 0.5, 0.2]);
    let (l, rr) = (r.image.pixel(lx, ly), r.image.pixel(rx, ry));
    assert!(
        l[0] > rr[0] + 10,
        "left {l:?} should be brighter than right {rr:?}"
    );
    // Unshaded, both slopes have the same neutral grey.
    let flat = render(&scene, &flat_options()).unwrap();
    assert_eq!(flat.image.pixel(lx, ly), flat.image.pixel(rx, ry));
}

#[test]
fn colour_bar_shows_the_map_from_bottom_to_top_with_labels() {
    let (pos, tri) = grid(2, |_, _| 0.0);
    let values: Vec<f64> = pos.iter().map(|p| 3.0 * p[0] - 1.0).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let options = flat_options().with_size(1024, 768).with_title("f");
    let r = render(&scene, &options).unwrap();
    assert_eq!(r.report.colour_map, Some(ColourMap::Diverging));
    assert_eq!(r.report.value_range, Some((-2.0, 2.0)));
    let panel = panel_width(1024);
    let l = ColourBarLayout::for_image(1024, 768, panel);
    let x = (l.x0 + l.width / 2) as u32;
    let top = r.image.pixel(x, l.y0 as u32);
    let bottom = r.image.pixel(x, (l.y0 + l.height - 1) as u32);
    let middle = r.image.pixel(x, l.row_of(0.0, -2.0, 2.0).round() as u32);
    assert!(close(top, ColourMap::Diverging.colour(1.0), 2), "{top:?}");
    assert!(
        close(bottom, ColourMap::Diverging.colour(-1.0), 2),
        "{bottom:?}"
    );
    assert!(middle.iter().all(|&c| c > 235), "{middle:?}");
    // Dark label ink right of the strip, and a title above it.
    let is_ink = |p: Rgb| p.iter().all(|&c| c < 60);
    let mut label_ink = 0;
    for y in l.y0..l.y0 + l.height {
        for x in (l.x0 + l.width + 2)..1024 {
            label_ink += usize::from(is_ink(r.image.pixel(x as u32, y as u32)));
        }
    }
    assert!(label_ink > 100, "only {label_ink} label pixels");
    let mut title_ink = 0;
    for y in 0..l.y0 - 2 {
        for x in l.x0 - 20..l.x0 + l.width + 20 {
            title_ink += usize::from(is_ink(r.image.pixel(x as u32, y as u32)));
        }
    }
    assert!(title_ink > 5);
    // Without values there is no bar: the panel stays white.
    let bare = scene.with_values(Values::None);
    let r = render(&bare, &options).unwrap();
    assert_eq!(r.image.pixel(x, l.y0 as u32 + 10), WHITE);
}

#[test]
fn isolines_lie_on_the_level_sets() {
    let (pos, tri) = grid(5, |_, _| 0.0);
    let values: Vec<f64> = pos.iter().map(|p| p[0]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let options = flat_options().with_isolines(3);
    let r = render(&scene, &options).unwrap();
    assert_eq!(r.report.isoline_levels, vec![0.25, 0.5, 0.75]);
    let dark = |p: Rgb| p.iter().all(|&c| c < 80);
    for level in [0.25, 0.5, 0.75] {
        for y in [0.2, 0.5, 0.7] {
            let (px, py) = pixel_of(&r, [level, y, 0.0]);
            assert!(
                dark(r.image.pixel(px, py)),
                "no isoline at x = {level}, y = {y}"
            );
            let (qx, qy) = pixel_of(&r, [level + 0.125, y, 0.0]);
            assert!(
                !dark(r.image.pixel(qx, qy)),
                "isoline between levels at x = {level}+"
            );
        }
    }
}

#[test]
fn isolines_through_vertices_have_no_gaps() {
    // Grid 4: the levels 0.25, 0.5, 0.75 of f = x run exactly along grid lines.
    let (pos, tri) = grid(4, |_, _| 0.0);
    let values: Vec<f64> = pos.iter().map(|p| p[0]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let options = flat_options().with_isolines(3);
    let r = render(&scene, &options).unwrap();
    let dark = |p: Rgb| p.iter().all(|&c| c < 80);
    for level in [0.25, 0.5, 0.75] {
        for k in 1..20 {
            let y = k as f64 / 20.0;
            let (px, py) = pixel_of(&r, [level, y, 0.0]);
            let hit = (-1..=1).any(|dx: i64| dark(r.image.pixel((px as i64 + dx) as u32, py)));
            assert!(hit, "gap in the isoline x = {level} at y = {y}");
        }
    }
}

#[test]
fn arrows_and_crosses_are_drawn_where_they_are() {
    let (pos, tri) = grid(2, |_, _| 0.0);
    let glyphs = [
        Glyph {
            anchor: [0.2, 0.25, 0.0],
            shape: GlyphShape::Arrow([0.6, 0.0, 0.0]),
        },
        Glyph {
            anchor: [0.5, 0.75, 0.0],
            shape: GlyphShape::Cross([[0.1, 0.0, 0.0], [0.0, 0.0, 0.0]]),
        },
    ];
    let scene = Scene::new(&pos, &tri).with_glyphs(&glyphs);
    let r = render(&scene, &flat_options()).unwrap();
    let black = |p: Rgb| p.iter().all(|&c| c < 40);
    for p in [
        [0.5, 0.25, 0.0],
        [0.75, 0.25, 0.0],
        [0.45, 0.75, 0.0],
        [0.58, 0.75, 0.0],
    ] {
        let (x, y) = pixel_of(&r, p);
        assert!(black(r.image.pixel(x, y)), "no ink at {p:?}");
    }
    // The cross's zero axis draws nothing: above the anchor is plain surface.
    let (x, y) = pixel_of(&r, [0.5, 0.85, 0.0]);
    assert_eq!(r.image.pixel(x, y), SURFACE_GREY);
    // The arrow has a head: ink beside the shaft just behind the tip, none near the tail.
    let (hx, hy) = pixel_of(&r, [0.8 - 0.02, 0.25 + 0.01, 0.0]);
    assert!(black(r.image.pixel(hx, hy)) || black(r.image.pixel(hx, hy + 1)));
    let (tx, ty) = pixel_of(&r, [0.22, 0.25 + 0.03, 0.0]);
    assert_eq!(r.image.pixel(tx, ty), SURFACE_GREY);
}

#[test]
fn per_corner_values_colour_each_triangle_on_its_own() {
    let (pos, tri) = grid(1, |_, _| 0.0);
    // Triangle 0 (lower right) constant 0, triangle 1 (upper left) constant 1.
    let corners = [[0.0; 3], [1.0; 3]];
    let scene = Scene::new(&pos, &tri).with_values(Values::PerCorner(&corners));
    let r = render(&scene, &flat_options()).unwrap();
    let (ax, ay) = pixel_of(&r, [0.8, 0.2, 0.0]);
    let (bx, by) = pixel_of(&r, [0.2, 0.8, 0.0]);
    assert!(close(
        r.image.pixel(ax, ay),
        ColourMap::Sequential.colour(0.0),
        1
    ));
    assert!(close(
        r.image.pixel(bx, by),
        ColourMap::Sequential.colour(1.0),
        1
    ));
}

#[test]
fn non_finite_values_are_grey_and_counted() {
    let (pos, tri) = grid(1, |_, _| 0.0);
    let values = [0.0, 1.0, f64::NAN, 0.5];
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let r = render(&scene, &flat_options()).unwrap();
    assert_eq!(r.report.non_finite_values, 1);
    // Vertex 2 = (0, 1) belongs to triangle 1 (upper left) only.
    let (x, y) = pixel_of(&r, [0.2, 0.8, 0.0]);
    assert_eq!(r.image.pixel(x, y), MISSING_GREY);
    let (x, y) = pixel_of(&r, [0.8, 0.2, 0.0]);
    assert_ne!(r.image.pixel(x, y), MISSING_GREY);
}

#[test]
fn the_png_file_decodes_to_the_rendered_pixels() {
    let (pos, tri) = grid(3, |x, y| 0.2 * x * y);
    let values: Vec<f64> = pos.iter().map(|p| p[0] * p[1]).collect();
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    let options = RenderOptions::default()
        .with_size(200, 150)
        .with_isolines(4);
    let r = render(&scene, &options).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.png");
    r.image.write_png(&path).unwrap();
    let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (200, 150));
    assert_eq!(&buf[..info.buffer_size()], r.image.as_bytes());
    // Writing into a missing folder is an error, not a panic.
    let bad = dir.path().join("no/such/dir/out.png");
    assert!(matches!(
        r.image.write_png(&bad),
        Err(RenderError::Io { .. })
    ));
}

#[test]
fn invalid_scenes_are_reported() {
    let (pos, tri) = grid(1, |_, _| 0.0);
    let base = Scene::new(&pos, &tri);
    let o = flat_options();
    let bad_tri = [[0, 1, 9]];
    assert!(matches!(
        render(&base.with_triangles(&bad_tri), &o),
        Err(RenderError::VertexOutOfRange {
            triangle: 0,
            vertex: 9,
            ..
        })
    ));
    assert!(matches!(
        render(&base.with_triangles(&[]), &o),
        Err(RenderError::EmptyMesh)
    ));
    let short = [1.0, 2.0];
    assert!(matches!(
        render(&base.with_values(Values::PerVertex(&short)), &o),
        Err(RenderError::LengthMismatch {
            what: "per-vertex values",
            expected: 4,
            found: 2,
        })
    ));
    let corners = [[0.0; 3]];
    assert!(matches!(
        render(&base.with_values(Values::PerCorner(&corners)), &o),
        Err(RenderError::LengthMismatch {
            what: "per-corner values",
            expected: 2,
            found: 1,
        })
    ));
    let normals = [[0.0, 0.0, 1.0]; 3];
    assert!(matches!(
        render(&base.with_normals(Normals::PerVertex(&normals)), &o),
        Err(RenderError::LengthMismatch {
            what: "per-vertex normals",
            expected: 4,
            found: 3,
        })
    ));
    let corner_normals = [[[0.0, 0.0, 1.0]; 3]; 3];
    assert!(matches!(
        render(&base.with_normals(Normals::PerCorner(&corner_normals)), &o),
        Err(RenderError::LengthMismatch {
            what: "per-corner normals",
            expected: 2,
            found: 3,
        })
    ));
    let mut nan_pos = pos.clone();
    nan_pos[2][1] = f64::INFINITY;
    assert!(matches!(
        render(&base.with_positions(&nan_pos), &o),
        Err(RenderError::NonFinitePosition { vertex: 2 })
    ));
    let glyphs = [
        Glyph::arrow([0.0; 3], [1.0, 0.0, 0.0]),
        Glyph::cross([0.0; 3], [[1.0, 0.0, 0.0], [0.0, f64::NAN, 0.0]]),
    ];
    assert!(matches!(
        render(&base.with_glyphs(&glyphs), &o),
        Err(RenderError::NonFiniteGlyph { glyph: 1 })
    ));
    for (w, h) in [(0, 10), (10, 0), (MAX_IMAGE_SIDE + 1, 10), (8000, 8000)] {
        assert!(matches!(
            render(&base, &o.clone().with_size(w, h)),
            Err(RenderError::BadImageSize { .. })
        ));
    }
    assert!(matches!(
        render(&base, &o.clone().with_isolines(MAX_ISOLINES + 1)),
        Err(RenderError::TooManyIsolines { .. })
    ));
    let values = [0.0; 4];
    for range in [
        (1.0, 1.0),
        (2.0, 1.0),
        (f64::NAN, 1.0),
        (0.0, f64::INFINITY),
    ] {
        assert!(matches!(
            render(
                &base.with_values(Values::PerVertex(&values)),
                &o.clone().with_range(Some(range))
            ),
            Err(RenderError::BadRange { .. })
        ));
    }
    let view = View::new(f64::NAN, 0.0, UpAxis::Z);
    assert!(matches!(
        render(&base, &o.clone().with_view(view)),
        Err(RenderError::BadView { .. })
    ));
    let projection = Projection::Perspective { fov_deg: f64::NAN };
    assert!(matches!(
        render(&base, &o.clone().with_projection(projection)),
        Err(RenderError::BadFieldOfView { .. })
    ));
}

#[test]
fn constant_fields_and_tiny_images_still_render() {
    let (pos, tri) = grid(1, |_, _| 0.0);
    let values = [2.0; 4];
    let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(&values));
    for (w, h) in [(1, 1), (3, 2), (50, 400)] {
        let o = flat_options().with_size(w, h).with_isolines(5);
        let r = render(&scene, &o).unwrap();
        assert_eq!(r.report.value_range, Some((1.0, 3.0)));
        assert_eq!((r.image.width(), r.image.height()), (w, h));
    }
}

#[test]
fn automatic_colour_map_ignores_round_off_of_the_other_sign() {
    let (pos, tri) = grid(1, |_, _| 0.0);
    let pick = |values: &[f64]| {
        let scene = Scene::new(&pos, &tri).with_values(Values::PerVertex(values));
        render(&scene, &flat_options()).unwrap().report.colour_map
    };
    let tiny = -f64::EPSILON * 1e-3;
    assert_eq!(pick(&[tiny, 0.5, 1.0, 0.2]), Some(ColourMap::Sequential));
    assert_eq!(
        pick(&[-SIGN_NOISE * 10.0, 0.5, 1.0, 0.2]),
        Some(ColourMap::Diverging)
    );
    assert_eq!(
        pick(&[-1.0, -0.5, -SIGN_NOISE * 1e-3, -0.2]),
        Some(ColourMap::Sequential)
    );
}
