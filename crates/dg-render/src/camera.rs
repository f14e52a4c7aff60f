//! The camera: viewing direction from azimuth and elevation, perspective or orthographic
//! projection, and framing of the scene in a viewport.
//!
//! With the world "up" axis `u` and two horizontal axes `a`, `b` (right-handed, `a × b = u`),
//! the direction from the scene towards the eye is
//! `d = sin(az)·cos(el)·a − cos(az)·cos(el)·b + sin(el)·u`,
//! the screen's right vector is `r = cos(az)·a + sin(az)·b` and its up vector is `d × r`.
//! So azimuth 0, elevation 0 looks at the scene from the `−b` side with `a` to the right, and
//! elevation 90° looks straight down along `−u` with `a` to the right and `b` up.
//!
//! | up axis | a | b | front view (az = 0, el = 0) |
//! |---|---|---|---|
//! | `z` | x | y | from −y, x right, z up |
//! | `y` | x | −z | from +z, x right, y up |
//! | `x` | y | z | from −z, y right, x up |

use crate::RenderError;
use crate::vector::{add_scaled, cross, dot, neg, normalize, sub};

/// The world axis that points up on the screen (at elevation < 90°).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UpAxis {
    /// `+x` is up.
    X,
    /// `+y` is up (the usual convention of scanned models such as the Stanford bunny).
    Y,
    /// `+z` is up.
    #[default]
    Z,
}

impl UpAxis {
    /// The right-handed frame `(a, b, u)` of the table in the module docs.
    fn frame(self) -> [[f64; 3]; 3] {
        match self {
            UpAxis::Z => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            UpAxis::Y => [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
            UpAxis::X => [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
        }
    }
}

/// Viewing direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Azimuth in degrees (rotation about the up axis).
    pub azimuth_deg: f64,
    /// Elevation in degrees above the horizontal plane (90 looks straight down).
    pub elevation_deg: f64,
    /// The world axis that is up.
    pub up: UpAxis,
}

impl View {
    /// The view from `azimuth_deg` and `elevation_deg` (degrees) with `up` the world axis that
    /// points up on the screen.
    pub fn new(azimuth_deg: f64, elevation_deg: f64, up: UpAxis) -> Self {
        Self {
            azimuth_deg,
            elevation_deg,
            up,
        }
    }
}

impl Default for View {
    /// Azimuth 30°, elevation 20°, `z` up.
    fn default() -> Self {
        Self {
            azimuth_deg: 30.0,
            elevation_deg: 20.0,
            up: UpAxis::Z,
        }
    }
}

/// Kind of projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Pinhole camera with the given field of view in degrees, in `(0, 120]` (angles below 1°
    /// are drawn as 1°).
    Perspective {
        /// Field of view in degrees; the eye is placed at `R / sin(fov/2)` from the centre of the
        /// bounding box, `R` its half-diagonal, so the box fits the view in every direction.
        fov_deg: f64,
    },
    /// Parallel projection.
    Orthographic,
}

impl Default for Projection {
    /// Perspective with a 30° field of view.
    fn default() -> Self {
        Projection::Perspective { fov_deg: 30.0 }
    }
}

/// A rectangle of the image, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
}

/// A placed camera that maps world points to pixel coordinates and depths.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    eye: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    forward: [f64; 3],
    perspective: bool,
    scale: f64,
    offset: [f64; 2],
    scene_radius: f64,
}

impl Camera {
    /// Places a camera looking at the axis-aligned bounding box of `points` from `view`, and
    /// scales and centres the projected points to fill `viewport` less a relative `margin` on
    /// each side (e.g. 0.05).
    ///
    /// # Errors
    /// [`RenderError::BadView`] if an angle is not finite; [`RenderError::BadFieldOfView`] if
    /// a perspective field of view is not in `(0, 120]`; [`RenderError::BadViewport`] unless the
    /// viewport is finite with a positive size and `0 ≤ margin < ½`;
    /// [`RenderError::EmptyMesh`] if `points` is empty; [`RenderError::NonFinitePosition`] if
    /// a point has a NaN or infinite coordinate.
    pub fn frame(
        points: &[[f64; 3]],
        view: View,
        projection: Projection,
        viewport: Viewport,
        margin: f64,
    ) -> Result<Self, RenderError> {
        if !view.azimuth_deg.is_finite() || !view.elevation_deg.is_finite() {
            return Err(RenderError::BadView {
                azimuth: view.azimuth_deg,
                elevation: view.elevation_deg,
            });
        }
        if let Projection::Perspective { fov_deg } = projection
            && !(fov_deg > 0.0 && fov_deg <= 120.0)
        {
            return Err(RenderError::BadFieldOfView { fov_deg });
        }
        let [x0, y0, w, h] = [viewport.x0, viewport.y0, viewport.width, viewport.height];
        let finite = [x0, y0, w, h].iter().all(|v| v.is_finite());
        if !(finite && w > 0.0 && h > 0.0 && (0.0..0.5).contains(&margin)) {
            return Err(RenderError::BadViewport);
        }
        if let Some(vertex) = points.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
            return Err(RenderError::NonFinitePosition { vertex });
        }
        let first = *points.first().ok_or(RenderError::EmptyMesh)?;
        let (mut lo, mut hi) = (first, first);
        for p in points {
            for c in 0..3 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        let centre = [
            0.5 * (lo[0] + hi[0]),
            0.5 * (lo[1] + hi[1]),
            0.5 * (lo[2] + hi[2]),
        ];
        let mut radius = 0.5 * dot(sub(hi, lo), sub(hi, lo)).sqrt();
        if radius <= 0.0 || !radius.is_finite() {
            radius = 1.0;
        }
        let [a, b, u] = view.up.frame();
        let (sa, ca) = view.azimuth_deg.to_radians().sin_cos();
        let el = view.elevation_deg.clamp(-90.0, 90.0).to_radians();
        let (se, ce) = el.sin_cos();
        let mut to_eye = [0.0; 3];
        let mut right = [0.0; 3];
        for c in 0..3 {
            to_eye[c] = sa * ce * a[c] - ca * ce * b[c] + se * u[c];
            right[c] = ca * a[c] + sa * b[c];
        }
        let up = cross(to_eye, right);
        let forward = neg(to_eye);
        let (perspective, distance) = match projection {
            Projection::Perspective { fov_deg } => {
                let half = (fov_deg.clamp(1.0, 120.0) * 0.5).to_radians();
                (true, radius / half.sin())
            }
            Projection::Orthographic => (false, 3.0 * radius),
        };
        let eye = add_scaled(centre, distance, to_eye);
        let mut cam = Camera {
            eye,
            right,
            up,
            forward,
            perspective,
            scale: 1.0,
            offset: [0.0, 0.0],
            scene_radius: radius,
        };
        // Frame: extents of the projected points at unit scale.
        let (mut umin, mut umax, mut vmin, mut vmax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for p in points {
            let [u, v] = cam.unit_plane(*p);
            umin = umin.min(u);
            umax = umax.max(u);
            vmin = vmin.min(v);
            vmax = vmax.max(v);
        }
        let avail_w = viewport.width * (1.0 - 2.0 * margin);
        let avail_h = viewport.height * (1.0 - 2.0 * margin);
        let (du, dv) = (umax - umin, vmax - vmin);
        let scale = match (du > 0.0, dv > 0.0) {
            (true, true) => (avail_w / du).min(avail_h / dv),
            (true, false) => avail_w / du,
            (false, true) => avail_h / dv,
            (false, false) => 1.0,
        };
        cam.scale = scale;
        let (uc, vc) = (0.5 * (umin + umax), 0.5 * (vmin + vmax));
        cam.offset = [
            viewport.x0 + 0.5 * viewport.width - scale * uc,
            viewport.y0 + 0.5 * viewport.height + scale * vc,
        ];
        Ok(cam)
    }

    /// Camera-space coordinates `(x, y, depth)`: along the screen's right and up vectors and
    /// along the viewing direction, measured from the eye.
    pub fn to_camera(&self, p: [f64; 3]) -> [f64; 3] {
        let q = sub(p, self.eye);
        [dot(q, self.right), dot(q, self.up), dot(q, self.forward)]
    }

    fn unit_plane(&self, p: [f64; 3]) -> [f64; 2] {
        let [x, y, z] = self.to_camera(p);
        if self.perspective {
            let z = z.max(1e-12 * self.scene_radius);
            [x / z, y / z]
        } else {
            [x, y]
        }
    }

    /// Pixel coordinates `(px, py)` (x right, y down; pixel `(i, j)` covers
    /// `[i, i+1) × [j, j+1)`) and depth of a world point; `None` if the point is behind the eye.
    pub fn project(&self, p: [f64; 3]) -> Option<[f64; 3]> {
        let depth = self.to_camera(p)[2];
        if self.perspective && depth <= 1e-9 * self.scene_radius {
            return None;
        }
        let [u, v] = self.unit_plane(p);
        Some([
            self.offset[0] + self.scale * u,
            self.offset[1] - self.scale * v,
            depth,
        ])
    }

    /// The ray through pixel coordinates `(px, py)`: origin and unit direction (world).
    /// Every world point `p` with `project(p) = (px, py, _)` lies on it.
    pub fn ray(&self, px: f64, py: f64) -> ([f64; 3], [f64; 3]) {
        let u = (px - self.offset[0]) / self.scale;
        let v = (self.offset[1] - py) / self.scale;
        if self.perspective {
            let d = add_scaled(add_scaled(self.forward, u, self.right), v, self.up);
            (self.eye, normalize(d).unwrap_or(self.forward))
        } else {
            let o = add_scaled(add_scaled(self.eye, u, self.right), v, self.up);
            (o, self.forward)
        }
    }

    /// Whether depth interpolates as `1/depth` across the screen (perspective) or linearly.
    pub fn is_perspective(&self) -> bool {
        self.perspective
    }

    /// Unit vector from the scene towards the eye (for orthographic projection the same for
    /// every point).
    pub fn towards_eye(&self, p: [f64; 3]) -> [f64; 3] {
        if self.perspective {
            normalize(sub(self.eye, p)).unwrap_or(neg(self.forward))
        } else {
            neg(self.forward)
        }
    }

    /// The screen's right, up and forward (viewing) unit vectors in world coordinates.
    pub fn axes(&self) -> [[f64; 3]; 3] {
        [self.right, self.up, self.forward]
    }

    /// Half-diagonal of the framed bounding box.
    pub fn scene_radius(&self) -> f64 {
        self.scene_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    const VP: Viewport = Viewport {
        x0: 0.0,
        y0: 0.0,
        width: 200.0,
        height: 100.0,
    };

    fn top(up: UpAxis) -> View {
        View {
            azimuth_deg: 0.0,
            elevation_deg: 90.0,
            up,
        }
    }

    #[test]
    fn top_view_has_x_right_and_y_up() {
        for proj in [Projection::Orthographic, Projection::default()] {
            let cam = Camera::frame(&SQUARE, top(UpAxis::Z), proj, VP, 0.1).unwrap();
            let p0 = cam.project(SQUARE[0]).unwrap();
            let p1 = cam.project(SQUARE[1]).unwrap();
            let p3 = cam.project(SQUARE[3]).unwrap();
            assert!(
                p1[0] > p0[0] && (p1[1] - p0[1]).abs() < 1e-9,
                "x should go right"
            );
            assert!(
                p3[1] < p0[1] && (p3[0] - p0[0]).abs() < 1e-9,
                "y should go up"
            );
            // Framed: the square fills the height less the margin, centred.
            assert!((p0[1] - p3[1] - 80.0).abs() < 1e-9);
            let centre = cam.project([0.5, 0.5, 0.0]).unwrap();
            assert!((centre[0] - 100.0).abs() < 1e-9 && (centre[1] - 50.0).abs() < 1e-9);
        }
    }

    #[test]
    fn axes_are_orthonormal_and_right_handed_for_every_view() {
        for up in [UpAxis::X, UpAxis::Y, UpAxis::Z] {
            for (az, el) in [
                (0.0, 0.0),
                (30.0, 20.0),
                (-120.0, 75.0),
                (200.0, -40.0),
                (10.0, 90.0),
            ] {
                let view = View {
                    azimuth_deg: az,
                    elevation_deg: el,
                    up,
                };
                let cam = Camera::frame(&SQUARE, view, Projection::Orthographic, VP, 0.0).unwrap();
                let [r, u, f] = cam.axes();
                for (x, y) in [(r, u), (u, f), (f, r)] {
                    assert!(dot(x, y).abs() < 1e-12);
                }
                for x in [r, u, f] {
                    assert!((dot(x, x) - 1.0).abs() < 1e-12);
                }
                // right × up = towards the eye = −forward.
                let c = cross(r, u);
                for k in 0..3 {
                    assert!((c[k] + f[k]).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn y_up_front_view_looks_from_plus_z() {
        let view = View {
            azimuth_deg: 0.0,
            elevation_deg: 0.0,
            up: UpAxis::Y,
        };
        let cam = Camera::frame(&SQUARE, view, Projection::Orthographic, VP, 0.0).unwrap();
        let [r, u, f] = cam.axes();
        assert_eq!(r.map(f64::round), [1.0, 0.0, 0.0]);
        assert_eq!(u.map(f64::round), [0.0, 1.0, 0.0]);
        assert_eq!(f.map(f64::round), [0.0, 0.0, -1.0]);
    }

    #[test]
    fn perspective_keeps_the_scene_in_front_of_the_eye() {
        let cam = Camera::frame(&SQUARE, View::default(), Projection::default(), VP, 0.05).unwrap();
        for p in SQUARE {
            let q = cam.project(p).unwrap();
            assert!(q[2] > 0.0);
            assert!((0.0..=200.0).contains(&q[0]) && (0.0..=100.0).contains(&q[1]));
        }
    }

    #[test]
    fn rays_pass_through_the_points_that_project_to_their_pixel() {
        for proj in [Projection::Orthographic, Projection::default()] {
            let cam = Camera::frame(&SQUARE, View::default(), proj, VP, 0.05).unwrap();
            for p in [[0.3, 0.7, 0.1], [1.0, 0.0, -0.4], [0.5, 0.5, 0.5]] {
                let [px, py, _] = cam.project(p).unwrap();
                let (o, d) = cam.ray(px, py);
                // Distance from p to the ray.
                let q = sub(p, o);
                let along = dot(q, d);
                let off = add_scaled(q, -along, d);
                assert!(dot(off, off).sqrt() < 1e-12, "{p:?}");
                assert!(along > 0.0);
            }
        }
    }

    #[test]
    fn bad_angles_and_empty_scenes_are_errors() {
        let view = View {
            azimuth_deg: f64::NAN,
            ..View::default()
        };
        assert!(matches!(
            Camera::frame(&SQUARE, view, Projection::Orthographic, VP, 0.0),
            Err(RenderError::BadView { .. })
        ));
        assert!(matches!(
            Camera::frame(&[], View::default(), Projection::Orthographic, VP, 0.0),
            Err(RenderError::EmptyMesh)
        ));
        let flat = Viewport { height: 0.0, ..VP };
        let nan = Viewport { x0: f64::NAN, ..VP };
        for (viewport, margin) in [
            (flat, 0.0),
            (nan, 0.0),
            (VP, 0.5),
            (VP, -0.1),
            (VP, f64::NAN),
        ] {
            assert!(matches!(
                Camera::frame(
                    &SQUARE,
                    View::default(),
                    Projection::Orthographic,
                    viewport,
                    margin
                ),
                Err(RenderError::BadViewport)
            ));
        }
        let holed = [SQUARE[0], [f64::NAN, 0.0, 0.0]];
        assert!(matches!(
            Camera::frame(&holed, View::default(), Projection::Orthographic, VP, 0.0),
            Err(RenderError::NonFinitePosition { vertex: 1 })
        ));
        for fov_deg in [0.0, -10.0, 121.0, f64::NAN, f64::INFINITY] {
            let projection = Projection::Perspective { fov_deg };
            assert!(matches!(
                Camera::frame(&SQUARE, View::default(), projection, VP, 0.0),
                Err(RenderError::BadFieldOfView { .. })
            ));
        }
    }
}
