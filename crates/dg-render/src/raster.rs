//! z-buffered triangle rasterisation with perspective-correct interpolation.

/// Per-pixel buffers of a rasterised scene.
#[derive(Clone, Debug)]
pub struct Frame {
    width: usize,
    height: usize,
    /// Camera-space depth of the nearest surface, `+∞` where there is none.
    pub depth: Vec<f64>,
    /// Index of the nearest triangle, `u32::MAX` where there is none.
    pub face: Vec<u32>,
    /// Interpolated scalar at the pixel centre, NaN where there is none or it is not finite.
    pub value: Vec<f64>,
    /// Weights `(μ1, μ2)` of the nearest triangle's corners 1 and 2 at the surface point seen
    /// through the pixel centre (`μ0 = 1 − μ1 − μ2`); single precision is ample for shading.
    pub bary: Vec<[f32; 2]>,
}

/// No triangle covers the pixel.
pub const NO_FACE: u32 = u32::MAX;

/// A projected vertex: pixel coordinates and camera depth.
pub type ScreenPoint = [f64; 3];

impl Frame {
    /// Empty buffers for a `width × height` image.
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Self {
            width: width as usize,
            height: height as usize,
            depth: vec![f64::INFINITY; n],
            face: vec![NO_FACE; n],
            value: vec![f64::NAN; n],
            bary: vec![[0.0; 2]; n],
        }
    }

    /// Buffer index of pixel `(x, y)`, if inside.
    #[cfg(test)]
    pub fn index(&self, x: i64, y: i64) -> Option<usize> {
        (x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height)
            .then(|| y as usize * self.width + x as usize)
    }

    /// Rasterises triangle `face` with projected corners `s` and corner values `values`
    /// (`None`: no scalar). Pixel centres `(x + ½, y + ½)` inside the triangle (edges included)
    /// are written where the triangle is nearer than what is stored.
    ///
    /// Screen-space barycentrics `λ` are corrected for perspective: with corner depths `z_i`,
    /// `1/z = Σ λ_i / z_i` and the weights of the surface point are `μ_i = (λ_i / z_i)·z`;
    /// for orthographic projection `z = Σ λ_i z_i` and `μ = λ`.
    ///
    /// Returns `false` (and draws nothing) if the projected triangle has no area. The weights
    /// `μ` of the stored pixels go to [`Frame::bary`].
    pub fn rasterise_triangle(
        &mut self,
        face: u32,
        s: [ScreenPoint; 3],
        values: Option<[f64; 3]>,
        perspective: bool,
    ) -> bool {
        let edge = |a: ScreenPoint, b: ScreenPoint, px: f64, py: f64| {
            (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])
        };
        let area = edge(s[0], s[1], s[2][0], s[2][1]);
        if !area.is_finite() || area.abs() < 1e-12 {
            return false;
        }
        let inv_area = 1.0 / area;
        let xmin = s
            .iter()
            .map(|p| p[0])
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0);
        let xmax = s
            .iter()
            .map(|p| p[0])
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil();
        let ymin = s
            .iter()
            .map(|p| p[1])
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0);
        let ymax = s
            .iter()
            .map(|p| p[1])
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil();
        let xmax = xmax.min(self.width as f64 - 1.0);
        let ymax = ymax.min(self.height as f64 - 1.0);
        if xmin > xmax || ymin > ymax {
            return true;
        }
        let finite_values = values.filter(|v| v.iter().all(|x| x.is_finite()));
        let tol = -1e-9;
        for y in ymin as usize..=ymax as usize {
            let py = y as f64 + 0.5;
            for x in xmin as usize..=xmax as usize {
                let px = x as f64 + 0.5;
                let l0 = edge(s[1], s[2], px, py) * inv_area;
                let l1 = edge(s[2], s[0], px, py) * inv_area;
                let l2 = 1.0 - l0 - l1;
                if l0 < tol || l1 < tol || l2 < tol {
                    continue;
                }
                let (depth, mu) = if perspective {
                    let w = [l0 / s[0][2], l1 / s[1][2], l2 / s[2][2]];
                    let iz = w[0] + w[1] + w[2];
                    (1.0 / iz, [w[0] / iz, w[1] / iz, w[2] / iz])
                } else {
                    (l0 * s[0][2] + l1 * s[1][2] + l2 * s[2][2], [l0, l1, l2])
                };
                let i = y * self.width + x;
                if depth < self.depth[i] {
                    self.depth[i] = depth;
                    self.face[i] = face;
                    self.bary[i] = [mu[1] as f32, mu[2] as f32];
                    self.value[i] = match finite_values {
                        Some(v) => mu[0] * v[0] + mu[1] * v[1] + mu[2] * v[2],
                        None => f64::NAN,
                    };
                }
            }
        }
        true
    }
}

/// A layer of anti-aliased lines: coverage per pixel, composited once so that joints of a
/// polyline are not darkened twice.
#[derive(Clone, Debug)]
pub struct LineLayer {
    width: usize,
    height: usize,
    /// Coverage in `[0, 1]` per pixel.
    pub coverage: Vec<f32>,
}

/// How a line is tested against the depth buffer.
#[derive(Clone, Copy, Debug)]
pub struct DepthTest {
    /// A line sample is visible if its depth is at most the surface depth plus this.
    pub tolerance: f64,
    /// Whether lines may be drawn over the background (pixels without surface).
    pub over_background: bool,
    /// Whether depth interpolates as `1/z` in screen space.
    pub perspective: bool,
}

impl LineLayer {
    /// An empty layer.
    pub fn new(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            coverage: vec![0.0; width * height],
        }
    }

    /// Adds the segment `a → b` (pixel coordinates and depth) of half-width `radius` pixels.
    /// Coverage of a pixel is `clamp(radius + ½ − distance, 0, 1)`, distance from the pixel
    /// centre to the segment; depth at the closest point is interpolated (as `1/z` for
    /// perspective) and tested against `frame` with `test`.
    pub fn draw_segment(
        &mut self,
        frame: &Frame,
        a: ScreenPoint,
        b: ScreenPoint,
        radius: f64,
        test: DepthTest,
    ) {
        if !(a.iter().chain(b.iter()).all(|x| x.is_finite())) {
            return;
        }
        let reach = radius + 1.0;
        let xmin = (a[0].min(b[0]) - reach).floor().max(0.0);
        let ymin = (a[1].min(b[1]) - reach).floor().max(0.0);
        let xmax = (a[0].max(b[0]) + reach).ceil().min(self.width as f64 - 1.0);
        let ymax = (a[1].max(b[1]) + reach)
            .ceil()
            .min(self.height as f64 - 1.0);
        if xmin > xmax || ymin > ymax {
            return;
        }
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        for y in ymin as usize..=ymax as usize {
            let py = y as f64 + 0.5;
            for x in xmin as usize..=xmax as usize {
                let px = x as f64 + 0.5;
                let t = if len2 > 0.0 {
                    (((px - a[0]) * dx + (py - a[1]) * dy) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (cx, cy) = (a[0] + t * dx, a[1] + t * dy);
                let dist = ((px - cx).powi(2) + (py - cy).powi(2)).sqrt();
                let cov = (radius + 0.5 - dist).clamp(0.0, 1.0);
                if cov <= 0.0 {
                    continue;
                }
                let depth = if test.perspective {
                    1.0 / ((1.0 - t) / a[2] + t / b[2])
                } else {
                    (1.0 - t) * a[2] + t * b[2]
                };
                let i = y * self.width + x;
                let surface = frame.depth[i];
                let visible = if surface.is_finite() {
                    depth <= surface + test.tolerance
                } else {
                    test.over_background
                };
                if visible {
                    self.coverage[i] = self.coverage[i].max(cov as f32);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearer_triangle_wins_whatever_the_order() {
        let near = [[0.0, 0.0, 1.0], [10.0, 0.0, 1.0], [0.0, 10.0, 1.0]];
        let far = [[0.0, 0.0, 2.0], [10.0, 0.0, 2.0], [0.0, 10.0, 2.0]];
        for order in [[0u32, 1], [1, 0]] {
            let mut f = Frame::new(10, 10);
            for k in order {
                let s = if k == 0 { near } else { far };
                assert!(f.rasterise_triangle(k, s, Some([k as f64; 3]), true));
            }
            let i = f.index(2, 2).unwrap();
            assert_eq!(f.face[i], 0);
            assert_eq!(f.value[i], 0.0);
            assert!((f.depth[i] - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn shared_edges_leave_no_gaps() {
        // Two triangles forming a square: every pixel centre of the square is covered once.
        let mut f = Frame::new(8, 8);
        let a = [0.0, 0.0, 1.0];
        let b = [8.0, 0.0, 1.0];
        let c = [8.0, 8.0, 1.0];
        let d = [0.0, 8.0, 1.0];
        f.rasterise_triangle(0, [a, b, c], None, false);
        f.rasterise_triangle(1, [a, c, d], None, false);
        assert!(f.face.iter().all(|&x| x != NO_FACE));
    }

    #[test]
    fn perspective_interpolation_is_exact_for_affine_functions_in_space() {
        // A triangle receding in depth; the value is the world x coordinate, an affine function
        // of the surface point. With a pinhole at the origin and unit focal length, the pixel
        // (px, py) sees the ray (px, py, 1)·z; check the interpolated value against the ray hit.
        let world = [[-1.0, -1.0, 2.0], [3.0, -1.0, 8.0], [-1.0, 3.0, 2.0]];
        let scale = 10.0;
        let proj = |p: [f64; 3]| [scale * p[0] / p[2] + 20.0, scale * p[1] / p[2] + 20.0, p[2]];
        let s = [proj(world[0]), proj(world[1]), proj(world[2])];
        let mut f = Frame::new(40, 40);
        f.rasterise_triangle(0, s, Some([world[0][0], world[1][0], world[2][0]]), true);
        let mut checked = 0;
        for y in 0..40 {
            for x in 0..40 {
                let i = f.index(x, y).unwrap();
                if f.face[i] == NO_FACE {
                    continue;
                }
                let z = f.depth[i];
                let wx = ((x as f64 + 0.5) - 20.0) / scale * z;
                assert!((f.value[i] - wx).abs() < 1e-9, "pixel {x},{y}");
                // The stored weights locate the same point, to single precision.
                let [m1, m2] = f.bary[i].map(f64::from);
                let bx = (1.0 - m1 - m2) * world[0][0] + m1 * world[1][0] + m2 * world[2][0];
                assert!((bx - wx).abs() < 16.0 * f64::from(f32::EPSILON) * 3.0);
                // The plane of the triangle is z = 2 + 1.5 (x + 1).
                assert!((z - (2.0 + 1.5 * (wx + 1.0))).abs() < 1e-9);
                checked += 1;
            }
        }
        assert!(checked > 50);
    }

    #[test]
    fn degenerate_triangles_are_skipped() {
        let mut f = Frame::new(4, 4);
        let p = [1.0, 1.0, 1.0];
        assert!(!f.rasterise_triangle(0, [p, p, [3.0, 3.0, 1.0]], None, false));
        assert!(f.face.iter().all(|&x| x == NO_FACE));
    }

    #[test]
    fn lines_are_hidden_behind_surfaces() {
        let mut f = Frame::new(20, 20);
        f.rasterise_triangle(
            0,
            [[0.0, 0.0, 1.0], [20.0, 0.0, 1.0], [0.0, 20.0, 1.0]],
            None,
            false,
        );
        let test = DepthTest {
            tolerance: 1e-3,
            over_background: true,
            perspective: false,
        };
        let mut layer = LineLayer::new(20, 20);
        // Behind the triangle: visible only where there is no surface (lower right).
        layer.draw_segment(&f, [2.0, 10.5, 5.0], [19.0, 10.5, 5.0], 1.0, test);
        let i_hidden = f.index(3, 10).unwrap();
        let i_shown = f.index(17, 10).unwrap();
        assert_eq!(layer.coverage[i_hidden], 0.0);
        assert_eq!(layer.coverage[i_shown], 1.0);
        // In front: visible everywhere along it.
        layer.draw_segment(&f, [2.0, 4.5, 0.5], [12.0, 4.5, 0.5], 1.0, test);
        assert_eq!(layer.coverage[f.index(3, 4).unwrap()], 1.0);
        // Away from the segment: no coverage.
        assert_eq!(layer.coverage[f.index(3, 7).unwrap()], 0.0);
    }
}
