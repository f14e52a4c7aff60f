"""The rows without a value are listed: `failed` of the curvature and field results, `undefined`
of the vertex operators, the welded vertices whose field values disagree."""

import copy
import pickle

import numpy as np
import pytest

import nearly_smooth as ns
from conftest import mesh_path

STRAY = np.array([[5.0, 5.0, 5.0]])  # a vertex that no face uses: there is no surface there


@pytest.fixture(scope="module")
def sphere():
    return ns.read_mesh(mesh_path("icosphere_L2"))


@pytest.fixture(scope="module")
def with_stray(sphere):
    V, F = sphere
    return np.vstack([V, STRAY]), F


def nan_rows(a):
    a = a.reshape(len(a), -1)
    return np.flatnonzero(np.isnan(a).any(axis=1))


def test_a_vertex_on_no_face_is_a_failed_curvature_row(sphere, with_stray):
    V, F = with_stray
    n = len(sphere[0])
    for c in (ns.curvature(V, F), ns.Surface(V, F).vertex_curvature()):
        assert isinstance(c, ns.Curvatures) and isinstance(c, dict)
        assert c.failed.dtype == np.int64
        assert c.failed.tolist() == [n]
        for key, a in c.items():
            assert np.isnan(a[n]).all(), key
            assert np.array_equal(nan_rows(a), c.failed), key
    # The other rows are those of the sphere alone: the stray vertex changes nothing else.
    plain = ns.curvature(*sphere)
    assert plain.failed.size == 0
    for key in plain:
        assert np.array_equal(c[key][:n], plain[key]), key


def test_points_that_evaluate_have_no_failed_rows(sphere):
    V, F = sphere
    faces = np.arange(len(F))
    c = ns.Surface(V, F).curvature_at(faces, np.full((len(F), 3), 1 / 3))
    assert isinstance(c, ns.Curvatures) and c.failed.size == 0
    assert not np.isnan(c["K"]).any()


def test_operators_list_their_zero_rows_as_undefined(sphere, with_stray):
    V, F = with_stray
    n = len(sphere[0])
    s, plain = ns.Surface(V, F), ns.Surface(*sphere)
    L, G = s.laplacian_matrix(), s.gradient_matrix()
    for m in (L, G):
        assert m.undefined.dtype == np.int64 and m.undefined.tolist() == [n]
    # Rows (and columns) of the stray vertex are zero, as the list says.
    assert L[n].nnz == 0 and L[:, n].nnz == 0
    assert G[3 * n : 3 * n + 3].nnz == 0 and G[:, n].nnz == 0
    # Every other row is defined (not zero: the operators reach the neighbours), and equal to
    # the operator of the sphere alone.
    assert all(L[i].nnz > 0 for i in range(n))
    L0, G0 = plain.laplacian_matrix(), plain.gradient_matrix()
    assert L0.undefined.size == 0 and G0.undefined.size == 0
    assert (L[:n, :n] != L0).nnz == 0 and (G[: 3 * n, :n] != G0).nnz == 0


def test_field_rows_that_see_nan_values_are_failed(sphere, with_stray):
    V, F = sphere
    values = V[:, 2].copy()
    values[0] = np.nan
    e = ns.Surface(V, F).field(values).evaluate(np.arange(len(F)), np.full((len(F), 3), 1 / 3))
    assert isinstance(e, ns.FieldEvaluation)
    touching = np.flatnonzero((F == 0).any(axis=1))
    assert set(touching) <= set(e.failed.tolist()) and e.failed.size < len(F)
    for key, a in e.items():
        assert np.array_equal(nan_rows(a), e.failed), key
    # At the vertices: the stray vertex has no value.
    V2, F2 = with_stray
    at = ns.Surface(V2, F2).field(V2[:, 2]).at_vertices()
    assert at.failed.tolist() == [len(V)]


def test_welded_vertices_with_different_values_are_listed():
    V, F = ns.read_mesh(mesh_path("icosphere_L2"))
    soup_v, soup_f = V[F.reshape(-1)], np.arange(3 * len(F)).reshape(-1, 3)
    s = ns.Surface(soup_v, soup_f)
    maps = s.repair_maps()["input_to_mesh"]
    values = soup_v[:, 0].copy()
    assert s.field(values).disagreeing_vertices.size == 0
    values[0] += 1.0
    listed = s.field(values).disagreeing_vertices
    # One entry for the one welded vertex whose copies disagree: a copy of input vertex 0.
    assert listed.dtype == np.int64 and len(listed) == 1
    assert maps[listed[0]] == maps[0]


def test_results_keep_failed_through_copy_and_pickle(with_stray):
    c = ns.curvature(*with_stray)
    for other in (copy.deepcopy(c), pickle.loads(pickle.dumps(c))):
        assert type(other) is ns.Curvatures
        assert np.array_equal(other.failed, c.failed)
        assert other.keys() == c.keys()
    assert "failed=" in repr(ns.Curvatures({}, [3]))
