"""Closed forms on spheres and tori: curvature at vertices and points, fields and Δz = −2z."""

import numpy as np
import pytest

import nearly_smooth as ns
from conftest import mesh_path, unit_sphere_points

R_TORUS, r_TORUS = 1.0, 0.4  # data/meshes/torus_*: R = 1, r = 0.4 (data/meshes/meshes.csv)


def sphere(level: int, radius: float = 1.0):
    V, F = ns.read_mesh(mesh_path(f"icosphere_L{level}"))
    return V * radius, F


def sphere_errors(level: int, radius: float):
    V, F = sphere(level, radius)
    s = ns.Surface(V, F)
    faces, bary = unit_sphere_points(len(F))
    out = []
    for c in (s.vertex_curvature(), s.curvature_at(faces, bary)):
        assert not np.isnan(c["K"]).any()
        out.append(max(np.abs(c["K"] * radius**2 - 1).max(), np.abs(c["H"] * radius - 1).max()))
    return out


@pytest.mark.parametrize("radius", [1.0, 2.5])
def test_sphere_curvature_converges_to_one_over_r(radius):
    coarse = sphere_errors(3, radius)
    fine = sphere_errors(4, radius)
    for c, f in zip(coarse, fine):
        assert f < 1e-2, f"K r² and H r are 1 on a sphere: error {f}"
        # Halving the edges reduces the error by well over 2 (a high-order fit).
        assert f < c / 2, f"no convergence: {c} -> {f}"


def test_sphere_normals_and_directions_are_an_orthonormal_frame():
    V, F = sphere(4)
    s = ns.Surface(V, F)
    faces, bary = unit_sphere_points(len(F))
    c = s.curvature_at(faces, bary)
    p, n, d1, d2 = c["position"], c["normal"], c["d1"], c["d2"]
    # On the unit sphere the normal is the position, and the point lies on the sphere.
    assert np.abs(np.linalg.norm(p, axis=1) - 1).max() < 1e-3
    assert np.abs(n - p / np.linalg.norm(p, axis=1, keepdims=True)).max() < 1e-2
    for a, b in [(n, d1), (n, d2), (d1, d2)]:
        assert np.abs(np.einsum("ij,ij->i", a, b)).max() < 1e-9
    assert np.abs(np.cross(n, d1) - d2).max() < 1e-9
    assert (c["k1"] >= c["k2"]).all()


@pytest.mark.parametrize("mesh", ["torus_reg_80x32", "torus_jit_80x32"])
def test_torus_curvature(mesh):
    V, F = ns.read_mesh(mesh_path(mesh))
    s = ns.Surface(V, F)
    faces, bary = unit_sphere_points(len(F), per_face=1)
    for c, p in [(s.vertex_curvature(), V), (s.curvature_at(faces, bary), None)]:
        p = c["position"] if p is None else p
        rho = np.hypot(p[:, 0], p[:, 1])
        # cos v = (ρ − R)/r: K = cos v / (r (R + r cos v)), k1 = 1/r, k2 = cos v / (R + r cos v).
        k1 = np.full_like(rho, 1 / r_TORUS)
        k2 = (rho - R_TORUS) / (r_TORUS * rho)
        scale = 1 / r_TORUS
        assert np.abs(c["k1"] - k1).max() < 0.02 * scale
        assert np.abs(c["k2"] - k2).max() < 0.02 * scale
        assert np.abs(c["K"] - k1 * k2).max() < 0.02 * scale**2
        assert np.abs(c["H"] - (k1 + k2) / 2).max() < 0.02 * scale


def test_laplacian_of_z_on_the_unit_sphere():
    # z is an eigenfunction: Δz = −2z, grad z = e_z − (e_z·n) n, Hessian eigenvalues −z, −z.
    V, F = sphere(4)
    s = ns.Surface(V, F)
    field = s.field(V[:, 2])
    faces, bary = unit_sphere_points(len(F))
    e = field.evaluate(faces, bary)
    p = s.curvature_at(faces, bary)["position"]
    z = p[:, 2]
    assert np.abs(e["f"] - z).max() < 1e-4
    assert np.abs(e["laplacian"] + 2 * z).max() < 1e-2
    n = p / np.linalg.norm(p, axis=1, keepdims=True)
    grad = np.array([0.0, 0.0, 1.0]) - n[:, 2:3] * n
    assert np.abs(e["gradient"] - grad).max() < 1e-2
    assert np.abs(e["hess_min"] + z).max() < 1e-2
    assert np.abs(e["hess_max"] + z).max() < 1e-2
    h = e["hessian"]
    assert h.shape == (len(faces), 3, 3)
    assert np.abs(h - h.transpose(0, 2, 1)).max() < 1e-12
    # The trace of the tangent Hessian is the Laplacian.
    assert np.abs(np.trace(h, axis1=1, axis2=2) - e["laplacian"]).max() < 1e-9


def test_vertex_matrices_on_the_unit_sphere():
    V, F = sphere(4)
    s = ns.Surface(V, F)
    L, G, M = s.laplacian_matrix(), s.gradient_matrix(), s.fitting_matrix()
    n = len(V)
    assert L.shape == (n, n) and G.shape == (3 * n, n)
    assert M.shape[1] == n and M.shape[0] % n == 0
    z = V[:, 2]
    assert np.abs(L @ z + 2 * z).max() < 1e-2
    grad = (G @ z).reshape(n, 3)
    normal = V / np.linalg.norm(V, axis=1, keepdims=True)
    assert np.abs(grad - (np.array([0, 0, 1.0]) - normal[:, 2:3] * normal)).max() < 1e-2
    # The matrices are those of the fitted field at the vertices.
    at = s.field(z).at_vertices()
    assert np.allclose(L @ z, at["laplacian"], rtol=0, atol=1e-10)
    assert np.allclose(grad, at["gradient"], rtol=0, atol=1e-10)
    # Constants are fitted exactly: the operators annihilate them.
    assert np.abs(L @ np.ones(n)).max() < 1e-9
    assert np.abs(G @ np.ones(n)).max() < 1e-9


@pytest.mark.parametrize("fit", ns.FIT_PRESETS)
def test_every_preset_fits_the_sphere(fit):
    V, F = sphere(4)
    c = ns.curvature(V, F, fit=fit)
    assert np.abs(c["K"] - 1).max() < 0.05
    assert ns.Surface(V, F, fit=fit).fit == fit


def test_default_fit_is_jet4_as_dg():
    assert ns.DEFAULT_FIT == "jet4"
    V, F = sphere(2)
    a, b = ns.curvature(V, F), ns.curvature(V, F, fit="jet4")
    for k in a:
        assert np.array_equal(a[k], b[k])
