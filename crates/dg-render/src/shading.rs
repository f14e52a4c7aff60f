//! Lighting: Lambert and Blinn terms under a head light, per pixel, with each triangle's own
//! normal (flat shading) or the normal interpolated from its corners (Phong shading).
//!
//! Shading is two-sided: a triangle's face normal is turned towards the eye, and each of its
//! corner normals to the same side, so open meshes look right from behind and the
//! orientation of the given normals does not matter.

use crate::Scene;
use crate::camera::Camera;
use crate::vector::{add_scaled, combine, cross, dot, neg, normalize, sub};

/// Share of the colour lit by ambient light; the rest is scaled by the Lambert term.
const AMBIENT: f64 = 0.25;
/// Weight and exponent of the Blinn highlight.
const SPECULAR: f64 = 0.08;
const SHININESS: i32 = 40;

/// Normals of one triangle, oriented towards the eye.
#[derive(Clone, Copy, Debug)]
struct TriangleNormals {
    face: [f64; 3],
    corners: Option<[[f64; 3]; 3]>,
}

/// Per-triangle normals and the light, ready to shade pixels.
#[derive(Clone, Debug)]
pub(crate) struct Shader<'a> {
    scene: &'a Scene<'a>,
    camera: &'a Camera,
    light: [f64; 3],
    normals: Vec<TriangleNormals>,
    /// Triangles whose given normals were unusable (zero or non-finite): shaded flat.
    pub flat_fallbacks: usize,
}

impl<'a> Shader<'a> {
    /// Orients the normals of every triangle of `scene` as seen by `camera`.
    pub fn new(scene: &'a Scene<'a>, camera: &'a Camera) -> Self {
        let [right, up, forward] = camera.axes();
        // From the upper left of the viewer, a little above the line of sight.
        let light = normalize(add_scaled(add_scaled(neg(forward), -0.35, right), 0.45, up))
            .unwrap_or(forward);
        let mut flat_fallbacks = 0;
        let normals = (0..scene.triangles.len())
            .map(|t| {
                let p = scene.corners(t);
                let centroid = combine([1.0 / 3.0; 3], p);
                let to_eye = camera.towards_eye(centroid);
                // A triangle without area is never rasterised; any normal will do.
                let mut face = normalize(cross(sub(p[1], p[0]), sub(p[2], p[0]))).unwrap_or(to_eye);
                if dot(face, to_eye) < 0.0 {
                    face = neg(face);
                }
                let corners = scene.corner_normals(t).and_then(|given| {
                    let unit = [
                        normalize(given[0]),
                        normalize(given[1]),
                        normalize(given[2]),
                    ];
                    let corners = match unit {
                        [Some(a), Some(b), Some(c)] => Some([a, b, c]),
                        _ => {
                            flat_fallbacks += 1;
                            None
                        }
                    }?;
                    Some(corners.map(|n| if dot(face, n) < 0.0 { neg(n) } else { n }))
                });
                TriangleNormals { face, corners }
            })
            .collect();
        Self {
            scene,
            camera,
            light,
            normals,
            flat_fallbacks,
        }
    }

    /// The factor `AMBIENT + (1 − AMBIENT)·max(0, n·l)` and the highlight added to a
    /// linear-light colour, at the point of triangle `t` with corner weights `mu`. The normal
    /// is the face normal, or the corner normals interpolated with `mu` and normalised (the
    /// face normal where they cancel).
    pub fn light(&self, t: usize, mu: [f64; 3]) -> (f64, f64) {
        let normals = self.normals[t];
        let n = normals
            .corners
            .and_then(|c| normalize(combine(mu, c)))
            .unwrap_or(normals.face);
        let point = combine(mu, self.scene.corners(t));
        let to_eye = self.camera.towards_eye(point);
        let diffuse = dot(n, self.light).max(0.0);
        let half = normalize(add_scaled(self.light, 1.0, to_eye)).unwrap_or(to_eye);
        let specular = dot(n, half).max(0.0).powi(SHININESS);
        (AMBIENT + (1.0 - AMBIENT) * diffuse, SPECULAR * specular)
    }
}
