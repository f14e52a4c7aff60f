//! Scenes, geometry helpers and the tolerances of the tests.

use std::collections::HashMap;

use dg_render::{Rendering, Rgb, UpAxis, View};

/// Tolerances, in steps of the 8-bit sRGB channels that the pictures are made of.
pub mod tolerance {
    /// The colour maps are cubic B-splines evaluated in `f32` and truncated to 8 bits: a
    /// published table colour comes back within one step.
    pub const SPLINE: u8 = 1;
    /// Rounding of one channel to 8 bits moves it by at most half a step.
    pub const ROUNDING: f64 = 0.5;
    /// The smallest difference of OKLab lightness `L` that a viewer notices (`ΔE ≈ 0.02` in
    /// OKLab, whose unit is scaled so that white has `L = 1`).
    pub const JUST_NOTICEABLE_LIGHTNESS: f64 = 0.02;
}

/// An `n × n` grid of the unit square in the plane `z = height(x, y)`, CCW from +z.
pub fn grid(n: usize, height: impl Fn(f64, f64) -> f64) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut positions = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            positions.push([x, y, height(x, y)]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut triangles = Vec::new();
    for j in 0..n {
        for i in 0..n {
            triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (positions, triangles)
}

/// A unit sphere of `8 n²` triangles: the lattice points of the octahedron `|x|+|y|+|z| = n`
/// projected onto the sphere, oriented outwards. Every position is its own unit normal.
pub fn octasphere(n: usize) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let n = n as i64;
    let mut index: HashMap<[i64; 3], u32> = HashMap::new();
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for signs in [-1i64, 1].iter().flat_map(|&a| {
        [-1i64, 1]
            .iter()
            .flat_map(move |&b| [-1i64, 1].map(move |c| [a, b, c]))
    }) {
        let mut id = |i: i64, j: i64| {
            let key = [signs[0] * i, signs[1] * j, signs[2] * (n - i - j)];
            *index.entry(key).or_insert_with(|| {
                let p = key.map(|c| c as f64);
                let r = dot(p, p).sqrt();
                positions.push(p.map(|c| c / r));
                (positions.len() - 1) as u32
            })
        };
        let mirrored = signs.iter().product::<i64>() < 0;
        let mut push = |t: [u32; 3]| triangles.push(if mirrored { [t[0], t[2], t[1]] } else { t });
        for i in 0..n {
            for j in 0..n - i {
                push([id(i, j), id(i + 1, j), id(i, j + 1)]);
                if i + j + 2 <= n {
                    push([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
                }
            }
        }
    }
    (positions, triangles)
}

pub fn top_view() -> View {
    View::new(0.0, 90.0, UpAxis::Z)
}

/// The pixel that world point `p` projects into.
pub fn pixel_of(r: &Rendering, p: [f64; 3]) -> (u32, u32) {
    let [x, y, _] = r.camera.project(p).unwrap();
    (x.floor() as u32, y.floor() as u32)
}

/// Whether every channel of `a` and `b` differs by at most `tol` steps.
pub fn close(a: Rgb, b: Rgb, tol: u8) -> bool {
    (0..3).all(|c| a[c].abs_diff(b[c]) <= tol)
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn add_scaled(a: [f64; 3], s: f64, b: [f64; 3]) -> [f64; 3] {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// Perceived lightness: `L` of OKLab (B. Ottosson, "A perceptual color space for image
/// processing", 2020), 0 for black and 1 for white.
pub fn lightness(c: Rgb) -> f64 {
    let [r, g, b] = c.map(dg_render::colormap::decode_srgb);
    let l = 0.412_221_470_8 * r + 0.536_332_536_3 * g + 0.051_445_992_9 * b;
    let m = 0.211_903_498_2 * r + 0.680_699_545_1 * g + 0.107_396_956_6 * b;
    let s = 0.088_302_461_9 * r + 0.281_718_837_6 * g + 0.629_978_700_5 * b;
    0.210_454_255_3 * l.cbrt() + 0.793_617_785_0 * m.cbrt() - 0.004_072_046_8 * s.cbrt()
}
