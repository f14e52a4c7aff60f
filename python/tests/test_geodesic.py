"""Geodesic distances against the stored exact (MMP) references of data/geodesic."""

import csv

import numpy as np
import pytest

import nearly_smooth as ns
from conftest import DATA, mesh_path, read_csv

MESHES = [
    "icosphere_L2",
    "icosphere_L3",
    "torus_reg_40x16",
    "torus_jit_40x16",
    "plane_jit_17",
    "prism_24x33",
    "bunny_500",
]


def sources(mesh: str, which: str):
    with open(DATA / "geodesic" / "sources.csv") as f:
        for row in csv.DictReader(f):
            if row["mesh"] == mesh and row["set"] == which:
                return [int(v) for v in row["vertex_ids"].split()]
    raise AssertionError(f"no {which} sources for {mesh} in sources.csv")


@pytest.mark.parametrize("mesh", MESHES)
@pytest.mark.parametrize("which", ["single", "multi"])
def test_distances_equal_the_stored_mmp_references(mesh, which):
    V, F = ns.read_mesh(mesh_path(mesh))
    expected = read_csv(DATA / "geodesic" / f"{mesh}.csv")[which]
    d = ns.geodesic(V, F, sources=sources(mesh, which))
    assert d.shape == (len(V),) and d.dtype == np.float64
    diagonal = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    assert np.abs(d - expected).max() < 1e-12 * diagonal


def test_distances_on_a_plane_are_euclidean_also_from_points():
    V, F = ns.read_mesh(mesh_path("plane_jit_17"))
    s = ns.Surface(V, F)
    face, a, b = 100, 0.2, 0.3
    point = (1 - a - b) * V[F[face, 0]] + a * V[F[face, 1]] + b * V[F[face, 2]]
    d = s.geodesic(source_points=[(face, a, b)])
    assert np.abs(d - np.linalg.norm(V - point, axis=1)).max() < 1e-12
    both = ns.geodesic(V, F, sources=[0], source_points=[(face, a, b)])
    assert np.abs(both - np.minimum(d, np.linalg.norm(V - V[0], axis=1))).max() < 1e-12


def test_distances_do_not_fit_the_surface():
    # The fit is computed by the first call that needs it; distances never need it.
    V, F = ns.read_mesh(mesh_path("icosphere_L3"))
    s = ns.Surface(V, F)
    d = s.geodesic(sources=[0])
    assert not s.is_fitted
    assert np.array_equal(d, ns.geodesic(V, F, sources=[0]))
    s.vertex_curvature()
    assert s.is_fitted
    assert np.array_equal(s.geodesic(sources=[0]), d)


def test_unreachable_vertices_are_infinite():
    # Two separate tetrahedra: distances from the first never reach the second.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    V2, F2 = np.vstack([V, V + 5]), np.vstack([F, F + 4])
    d = ns.geodesic(V2, F2, sources=[0])
    assert np.isfinite(d[:4]).all() and np.isinf(d[4:]).all()
    assert d[0] == 0 and abs(d[1] - 1) < 1e-15


def test_geodesic_field_has_unit_gradient_away_from_the_source():
    V, F = ns.read_mesh(mesh_path("plane_jit_65"))
    s = ns.Surface(V, F)
    src = int(np.argmin(np.linalg.norm(V - [0.5, 0.5, 0], axis=1)))
    f = s.geodesic_field(sources=[src])
    assert np.array_equal(f.values, s.geodesic(sources=[src]))
    faces = np.arange(0, len(F), 7)
    bary = np.full((len(faces), 3), 1 / 3)
    centroid = V[F[faces]].mean(axis=1)
    far = np.linalg.norm(centroid - V[src], axis=1) > 0.15
    g = np.linalg.norm(f.evaluate(faces[far], bary[far])["gradient"], axis=1)
    assert np.abs(g - 1).max() < 2e-2
