//! `dg render`: the PNG decodes, has the requested size and shows the field.

use std::path::Path;

use crate::common::*;

fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn lightness(p: [u8; 3]) -> f64 {
    // Rec. 709 luma of the sRGB values: enough to order dark and light colours.
    0.2126 * f64::from(p[0]) + 0.7152 * f64::from(p[1]) + 0.0722 * f64::from(p[2])
}

#[test]
fn values_file_on_a_flat_grid_seen_from_above() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(8);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let mut text = String::from("# f = x\n");
    for v in &p {
        text.push_str(&format!("{}\n\n", v[0]));
    }
    let values = write_text(dir.path(), "x.txt", &text);
    let png = dir.path().join("x.png");
    ok(&dg(&[
        "render",
        s(&mesh),
        "--values",
        s(&values),
        "--view",
        "0,90",
        "--size",
        "400x300",
        "-o",
        s(&png),
    ]));
    let (w, h, rgb) = decode(&png);
    assert_eq!((w, h), (400, 300));
    let px = |x: u32, y: u32| {
        let i = 3 * (y * w + x) as usize;
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    assert_eq!(px(0, 0), [255, 255, 255], "white background");
    // Along the middle row of the drawing area (left of the colour bar) the surface runs from
    // x = 0 (dark purple) to x = 1 (light yellow), getting lighter.
    let y = h / 2;
    let row: Vec<[u8; 3]> = (0..w * 3 / 4)
        .map(|x| px(x, y))
        .filter(|p| *p != [255, 255, 255])
        .collect();
    assert!(row.len() > 100, "the square is drawn");
    let (first, last) = (row[0], row[row.len() - 1]);
    assert!(first[2] > first[1], "left end purple: {first:?}");
    assert!(
        last[0] > last[2] && last[1] > last[2],
        "right end yellow: {last:?}"
    );
    let step = row.len() / 8;
    for k in 1..8 {
        assert!(lightness(row[k * step]) > lightness(row[(k - 1) * step]));
    }
    // The colour bar on the right: a column with both ends of the map.
    let bar: Vec<[u8; 3]> = (0..h).map(|y| px(w - 90 + 9 + 6, y)).collect();
    let c = |p: &[u8; 3]| p.map(i32::from);
    assert!(
        bar.iter().map(c).any(|p| p[2] > p[1] + 30),
        "dark end of the bar"
    );
    assert!(
        bar.iter().map(c).any(|p| p[0] > p[2] + 60),
        "light end of the bar"
    );
}

#[test]
fn geodesic_quantity_with_isolines_renders() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let mesh = write_obj(dir.path(), "octa.obj", &p, &f);
    let png = dir.path().join("g.png");
    ok(&dg(&[
        "render",
        s(&mesh),
        "--quantity",
        "geodesic:0",
        "--isolines",
        "5",
        "--size",
        "320x240",
        "-o",
        s(&png),
    ]));
    let (w, h, rgb) = decode(&png);
    assert_eq!((w, h), (320, 240));
    let non_white = rgb.chunks(3).filter(|p| *p != [255, 255, 255]).count();
    assert!(non_white > 1000);
}

#[test]
fn bad_values_files_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(2);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let png = dir.path().join("x.png");
    let short = write_text(dir.path(), "short.txt", "1\n2\n");
    bad_input(
        &dg(&["render", s(&mesh), "--values", s(&short), "-o", s(&png)]),
        &["short.txt", "2 values", "9 vertices"],
    );
    let junk = write_text(dir.path(), "junk.txt", "1\n2\nthree\n");
    bad_input(
        &dg(&["render", s(&mesh), "--values", s(&junk), "-o", s(&png)]),
        &["junk.txt", "line 3", "three"],
    );
    let missing = dir.path().join("missing.txt");
    bad_input(
        &dg(&["render", s(&mesh), "--values", s(&missing), "-o", s(&png)]),
        &["missing.txt"],
    );
    assert!(!png.exists(), "no picture is written on error");
    // A folder that does not exist for the output.
    let values = write_text(dir.path(), "v.txt", &"0.5\n".repeat(9));
    let nowhere = dir.path().join("no/such/x.png");
    bad_input(
        &dg(&[
            "render",
            s(&mesh),
            "--values",
            s(&values),
            "-o",
            s(&nowhere),
        ]),
        &["x.png"],
    );
}

#[test]
fn view_range_colour_map_and_up_options_are_honoured() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(4);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let values = write_text(
        dir.path(),
        "v.txt",
        &p.iter()
            .map(|v| format!("{}\n", v[0] - 0.5))
            .collect::<String>(),
    );
    let a = dir.path().join("a.png");
    let b = dir.path().join("b.png");
    ok(&dg(&[
        "render",
        s(&mesh),
        "--values",
        s(&values),
        "--view",
        "-30,10",
        "--up",
        "y",
        "--colormap",
        "diverging",
        "--range",
        "-1,1",
        "--size",
        "200x100",
        "-o",
        s(&a),
    ]));
    ok(&dg(&[
        "render",
        s(&mesh),
        "--values",
        s(&values),
        "--view",
        "-30,10",
        "--up",
        "y",
        "--colormap",
        "sequential",
        "--range",
        "-1,1",
        "--size",
        "200x100",
        "-o",
        s(&b),
    ]));
    let (wa, ha, pa) = decode(&a);
    let (wb, hb, pb) = decode(&b);
    assert_eq!((wa, ha, wb, hb), (200, 100, 200, 100));
    assert_ne!(pa, pb, "the colour map changes the picture");
    // Deterministic: the same command gives the same bytes.
    ok(&dg(&[
        "render",
        s(&mesh),
        "--values",
        s(&values),
        "--view",
        "-30,10",
        "--up",
        "y",
        "--colormap",
        "diverging",
        "--range",
        "-1,1",
        "--size",
        "200x100",
        "-o",
        s(&b),
    ]));
    assert_eq!(decode(&b).2, pa);
}

fn dark_pixels(rgb: &[u8]) -> usize {
    rgb.chunks(3).filter(|p| p.iter().all(|&c| c < 40)).count()
}

#[test]
fn curvature_and_field_operators_render_with_both_methods() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, _, _) = icosphere_file(dir.path(), 2, 1.0);
    for (quantity, method) in [
        ("K", "smooth"),
        ("H", "linear"),
        ("laplacian:geodesic:0", "smooth"),
        ("hess_min:geodesic:0,5", "linear"),
        ("hess_max:geodesic:3", "smooth"),
    ] {
        let png = dir.path().join("q.png");
        ok(&dg(&[
            "render",
            s(&mesh),
            "--quantity",
            quantity,
            "--method",
            method,
            "--subdivisions",
            "3",
            "--size",
            "240x180",
            "-o",
            s(&png),
        ]));
        let (w, h, rgb) = decode(&png);
        assert_eq!((w, h), (240, 180));
        assert!(rgb.chunks(3).filter(|p| *p != [255, 255, 255]).count() > 5000);
    }
    // A field from a file with --quantity laplacian.
    let p = dg_mesh::io::read_mesh::<f64>(&mesh).unwrap().mesh;
    let values: String = p.positions().iter().map(|v| format!("{}\n", v.z)).collect();
    let values = write_text(dir.path(), "z.txt", &values);
    let png = dir.path().join("lz.png");
    ok(&dg(&[
        "render",
        s(&mesh),
        "--quantity",
        "laplacian",
        "--values",
        s(&values),
        "--subdivisions",
        "2",
        "--size",
        "200x150",
        "-o",
        s(&png),
    ]));
    assert_eq!(decode(&png).0, 200);
}

#[test]
fn glyphs_add_ink_on_top_of_the_surface() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, _, _) = icosphere_file(dir.path(), 2, 1.0);
    let render = |extra: &[&str], name: &str| {
        let png = dir.path().join(name);
        let mut args = vec![
            "render",
            s(&mesh),
            "--quantity",
            "geodesic:0",
            "--subdivisions",
            "2",
            "--size",
            "320x240",
            "-o",
            s(&png),
        ];
        args.extend_from_slice(extra);
        ok(&dg(&args));
        decode(&png).2
    };
    let plain = render(&[], "plain.png");
    let metric = render(&["--glyphs", "metric", "--glyph-count", "60"], "m.png");
    let gradient = render(&["--glyphs", "gradient"], "g.png");
    let base = dark_pixels(&plain);
    assert!(dark_pixels(&metric) > base + 200, "metric crosses drawn");
    assert!(dark_pixels(&gradient) > base + 200, "gradient arrows drawn");
    assert_ne!(metric, gradient);
}

#[test]
fn linear_values_are_drawn_on_the_input_mesh_even_with_a_degenerate_face() {
    let dir = tempfile::tempdir().unwrap();
    // Face 2 has zero area: no triangle frame, so the blended tessellation is refused, but the
    // linear interpolant of the values can still be drawn.
    let p = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
    ];
    let f = vec![[0, 1, 3], [1, 2, 3], [0, 2, 1]];
    let mesh = write_obj(dir.path(), "deg.obj", &p, &f);
    let values = write_text(dir.path(), "v.txt", "0\n1\n2\n3\n");
    let png = dir.path().join("v.png");
    let args = [
        "render",
        s(&mesh),
        "--values",
        s(&values),
        "--size",
        "200x150",
        "-o",
        s(&png),
    ];
    bad_input(&dg(&args), &["deg.obj", "face 2"]);
    let mut linear = args.to_vec();
    linear.extend(["--method", "linear"]);
    ok(&dg(&linear));
    assert_eq!(decode(&png).0, 200);
}
