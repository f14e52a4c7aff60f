"""Inputs that need repair: answers per input vertex, the report and the maps exposed."""

import numpy as np

import nearly_smooth as ns

from conftest import mesh_path


def sphere_soup():
    """The unit icosphere L3 with every face on its own three vertices (as exporters write)."""
    V, F = ns.read_mesh(mesh_path("icosphere_L3"))
    V = V / np.linalg.norm(V, axis=1)[:, None]
    return V[F.reshape(-1)], np.arange(3 * len(F)).reshape(-1, 3)


def test_a_soup_is_welded_and_answers_per_input_vertex():
    V, F = sphere_soup()
    s = ns.Surface(V, F)
    assert any("welded" in line for line in s.repair_report)
    mesh_v, mesh_f = s.mesh
    assert len(mesh_v) - int(1.5 * len(mesh_f)) + len(mesh_f) == 2  # V − E + F of a sphere
    c = s.vertex_curvature()
    assert c["K"].shape == (len(V),)
    assert np.all(np.abs(c["K"] - 1.0) < 0.02)
    maps = s.repair_maps()
    assert maps["input_to_mesh"].shape == (len(V),)
    assert np.array_equal(mesh_v[maps["input_to_mesh"]], V)  # welded exactly, same positions
    assert not maps["face_flipped"].any()
    # The one-call function answers the same rows.
    assert np.array_equal(ns.curvature(V, F)["K"], c["K"])


def test_a_flipped_face_is_reported_and_mapped():
    V, F = ns.read_mesh(mesh_path("icosphere_L3"))
    F = F.copy()
    F[5] = F[5][[0, 2, 1]]
    s = ns.Surface(V, F)
    assert any("flipped" in line for line in s.repair_report)
    maps = s.repair_maps()
    assert maps["face_flipped"].sum() == 1 and maps["face_flipped"][5]
    # A point on the input face is the same point of the surface, normals outward.
    at = s.curvature_at([5], [[0.6, 0.3, 0.1]])
    flat = 0.6 * V[F[5, 0]] + 0.3 * V[F[5, 1]] + 0.1 * V[F[5, 2]]
    assert np.linalg.norm(at["position"][0] - flat) < 0.05
    assert at["H"][0] > 0
