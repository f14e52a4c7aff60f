//! Generators on a rectangular parameter grid: torus, planar grid, cylinder, prism.

use super::jitter::place_without_folds;
use super::{Jitter, build, count_in, positive, total_in};
use crate::{MeshError, TriMesh};
use dg_core::Real;
use std::f64::consts::TAU;

const MAX_SIDE: usize = 1 << 15;

/// Faces of an `nu × nv` vertex grid, vertex `(i, j)` having id `i·nv + j`; each cell
/// `(i,j),(i+1,j),(i+1,j+1),(i,j+1)` is split along its `(i,j)–(i+1,j+1)` diagonal.
fn grid_faces(nu: usize, nv: usize, wrap_u: bool, wrap_v: bool) -> Vec<[u32; 3]> {
    let cu = if wrap_u { nu } else { nu - 1 };
    let cv = if wrap_v { nv } else { nv - 1 };
    let id = |i: usize, j: usize| ((i % nu) * nv + (j % nv)) as u32;
    let mut faces = Vec::with_capacity(2 * cu * cv);
    for i in 0..cu {
        for j in 0..cv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    faces
}

/// Torus `x(u,v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)` on the regular grid
/// `u_i = 2πi/nu`, `v_j = 2πj/nv`; vertex `(i, j)` has id `i·nv + j` and each cell is split
/// along the same diagonal (the layout of the `torus_reg_*` test meshes).
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `0 < r < R` (finite) and `nu, nv >= 3`.
///
/// # Example
/// ```
/// let t = dg_mesh::generators::torus::<f64>(1.0, 0.4, 20, 8)?;
/// assert_eq!(t.topology().genus(), Some(1));
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
pub fn torus<T: Real>(major: T, minor: T, nu: usize, nv: usize) -> Result<TriMesh<T>, MeshError> {
    torus_with(major, minor, nu, nv, &Jitter::none())
}

/// [`torus`] with `(u, v)` jittered by up to `amplitude` grid cells.
///
/// # Errors
/// As [`torus`], and for an amplitude outside `[0, 0.45]`.
pub fn torus_with<T: Real>(
    major: T,
    minor: T,
    nu: usize,
    nv: usize,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    let big = positive("major", major)?;
    let small = positive("minor", minor)?;
    if small >= big {
        return Err(MeshError::InvalidParameter {
            name: "minor",
            value: small,
            expected: "a minor radius below the major radius",
        });
    }
    count_in("nu", nu, 3, MAX_SIDE, "at least 3 (and at most 32768)")?;
    count_in("nv", nv, 3, MAX_SIDE, "at least 3 (and at most 32768)")?;
    total_in(nu * nv)?;
    let faces = grid_faces(nu, nv, true, true);
    let samples = jitter.samples(nu * nv)?;
    let (du, dv) = (TAU / nu as f64, TAU / nv as f64);
    let points = place_without_folds(nu * nv, &faces, |k, s| {
        let (i, j) = (k / nv, k % nv);
        let u = i as f64 * du + samples[k][0] * du * s;
        let v = j as f64 * dv + samples[k][1] * dv * s;
        let rho = big + small * v.cos();
        [rho * u.cos(), rho * u.sin(), small * v.sin()]
    });
    build(&points, faces)
}

/// Planar grid of `nx × ny` vertices over `[0, width] × [0, height]` in the plane `z = 0`,
/// normals `+z`; vertex `(i, j)` at `(i·width/(nx−1), j·height/(ny−1), 0)` has id `i·ny + j`.
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `nx, ny >= 2` and the sizes are finite and positive.
pub fn planar_grid<T: Real>(
    nx: usize,
    ny: usize,
    width: T,
    height: T,
) -> Result<TriMesh<T>, MeshError> {
    planar_grid_with(nx, ny, width, height, &Jitter::none())
}

/// [`planar_grid`] with vertices jittered by up to `amplitude` cells; boundary vertices move
/// only along their side and the four corners stay fixed, so the domain stays the rectangle.
///
/// # Errors
/// As [`planar_grid`], and for an amplitude outside `[0, 0.45]`.
pub fn planar_grid_with<T: Real>(
    nx: usize,
    ny: usize,
    width: T,
    height: T,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    let w = positive("width", width)?;
    let h = positive("height", height)?;
    count_in("nx", nx, 2, MAX_SIDE, "at least 2 (and at most 32768)")?;
    count_in("ny", ny, 2, MAX_SIDE, "at least 2 (and at most 32768)")?;
    total_in(nx * ny)?;
    let faces = grid_faces(nx, ny, false, false);
    let samples = jitter.samples(nx * ny)?;
    let (dx, dy) = (w / (nx - 1) as f64, h / (ny - 1) as f64);
    let points = place_without_folds(nx * ny, &faces, |k, s| {
        let (i, j) = (k / ny, k % ny);
        let mx = if i == 0 || i == nx - 1 { 0.0 } else { 1.0 };
        let my = if j == 0 || j == ny - 1 { 0.0 } else { 1.0 };
        let x = if i == nx - 1 {
            w
        } else {
            i as f64 * dx + mx * samples[k][0] * dx * s
        };
        let y = if j == ny - 1 {
            h
        } else {
            j as f64 * dy + my * samples[k][1] * dy * s
        };
        [x, y, 0.0]
    });
    build(&points, faces)
}

/// How the lateral-surface generators may move their vertices.
#[derive(Clone, Copy, PartialEq)]
enum Lateral {
    /// Round cylinder: angle and height may move.
    Cylinder,
    /// Polygonal prism: only the height moves (vertices stay on the vertical edges).
    Prism,
}

fn lateral<T: Real>(
    radius: T,
    height: T,
    n_around: usize,
    n_layers: usize,
    jitter: &Jitter,
    kind: Lateral,
) -> Result<TriMesh<T>, MeshError> {
    let r = positive("radius", radius)?;
    let hgt = positive("height", height)?;
    count_in(
        "n_around",
        n_around,
        3,
        MAX_SIDE,
        "at least 3 (and at most 32768)",
    )?;
    count_in(
        "n_layers",
        n_layers,
        2,
        MAX_SIDE,
        "at least 2 (and at most 32768)",
    )?;
    total_in(n_around * n_layers)?;
    let faces = grid_faces(n_around, n_layers, true, false);
    let samples = jitter.samples(n_around * n_layers)?;
    let (dp, dz) = (TAU / n_around as f64, hgt / (n_layers - 1) as f64);
    let points = place_without_folds(n_around * n_layers, &faces, |k, s| {
        let (i, j) = (k / n_layers, k % n_layers);
        let inner = j > 0 && j < n_layers - 1;
        let phi = i as f64 * dp
            + if kind == Lateral::Cylinder {
                samples[k][0] * dp * s
            } else {
                0.0
            };
        let z = if j == n_layers - 1 {
            hgt
        } else {
            j as f64 * dz + if inner { samples[k][1] * dz * s } else { 0.0 }
        };
        [r * phi.cos(), r * phi.sin(), z]
    });
    build(&points, faces)
}

/// Open cylinder (lateral surface only) of the given radius, `z ∈ [0, height]`:
/// `n_around` vertices per ring at azimuths `2πi/n_around`, `n_layers` rings at equal
/// heights; vertex `(i, j)` has id `i·n_layers + j`; normals point away from the axis.
/// Every vertex lies on the cylinder (the triangles are chords of it).
///
/// Two boundary loops, `χ = 0`.
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `n_around >= 3`, `n_layers >= 2` and the sizes are
/// finite and positive.
pub fn cylinder<T: Real>(
    radius: T,
    height: T,
    n_around: usize,
    n_layers: usize,
) -> Result<TriMesh<T>, MeshError> {
    lateral(
        radius,
        height,
        n_around,
        n_layers,
        &Jitter::none(),
        Lateral::Cylinder,
    )
}

/// [`cylinder`] with the azimuth and (for inner rings) height of every vertex jittered by up
/// to `amplitude` grid steps; the boundary rings stay at `z = 0` and `z = height`.
///
/// # Errors
/// As [`cylinder`], and for an amplitude outside `[0, 0.45]`.
pub fn cylinder_with<T: Real>(
    radius: T,
    height: T,
    n_around: usize,
    n_layers: usize,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    lateral(
        radius,
        height,
        n_around,
        n_layers,
        jitter,
        Lateral::Cylinder,
    )
}

/// Open lateral surface of a regular `n_sides`-gon prism of circumradius `radius`,
/// `z ∈ [0, height]`, with `n_layers` layers: the same connectivity as [`cylinder`], the
/// vertices lie on the prism's vertical edges, so every triangle lies in one flat side and
/// the surface is developable (geodesic distance = distance in the unrolled periodic strip of
/// width `n_sides · 2 radius sin(π/n_sides)`).
///
/// # Errors
/// As [`cylinder`].
///
/// # Example
/// ```
/// let p = dg_mesh::generators::prism::<f64>(24, 1.0, 2.0, 33)?;
/// assert_eq!(p.topology().euler_characteristic(), 0);
/// assert_eq!(p.topology().boundary_loops().len(), 2);
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
pub fn prism<T: Real>(
    n_sides: usize,
    radius: T,
    height: T,
    n_layers: usize,
) -> Result<TriMesh<T>, MeshError> {
    lateral(
        radius,
        height,
        n_sides,
        n_layers,
        &Jitter::none(),
        Lateral::Prism,
    )
}

/// [`prism`] with the height of every inner-layer vertex jittered by up to `amplitude`
/// layer steps (vertices stay on the vertical edges, so the surface stays the prism).
///
/// # Errors
/// As [`prism`], and for an amplitude outside `[0, 0.45]`.
pub fn prism_with<T: Real>(
    n_sides: usize,
    radius: T,
    height: T,
    n_layers: usize,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    lateral(radius, height, n_sides, n_layers, jitter, Lateral::Prism)
}
