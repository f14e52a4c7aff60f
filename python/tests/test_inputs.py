"""Results do not depend on the input's dtype or memory layout (bitwise equal)."""

import numpy as np
import pytest

import nearly_smooth as ns
from conftest import mesh_path, unit_sphere_points


@pytest.fixture(scope="module")
def mesh():
    return ns.read_mesh(mesh_path("torus_jit_20x8"))


def variants(V, F):
    yield "lists", V.tolist(), F.tolist()
    yield "fortran", np.asfortranarray(V), np.asfortranarray(F)
    yield "byteswapped", V.astype(">f8"), F.astype(">i4")
    yield "strided", np.repeat(V, 2, axis=0)[::2], np.repeat(F, 2, axis=1)[:, ::2]
    for dtype in [np.int32, np.uint32, np.int64, np.uint64, np.int16, np.uint16, np.intc]:
        yield dtype.__name__, V, F.astype(dtype)
    yield "tuples", tuple(map(tuple, V)), tuple(map(tuple, F))


def same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        assert a[k].dtype == np.float64
        assert np.array_equal(a[k], b[k], equal_nan=True), k


def test_curvature_does_not_depend_on_dtype_or_layout(mesh):
    V, F = mesh
    reference = ns.curvature(V, F)
    for _name, v, f in variants(V, F):
        same(ns.curvature(v, f), reference)


def test_surface_and_points_do_not_depend_on_layout(mesh):
    V, F = mesh
    faces, bary = unit_sphere_points(len(F))
    s = ns.Surface(V, F)
    ref = s.curvature_at(faces, bary)
    field = s.field(V[:, 0] ** 2)
    ref_f = field.evaluate(faces, bary)
    for fv, bv in [
        (faces.astype(np.int32), np.asfortranarray(bary)),
        (faces.astype(np.uint16), bary.astype(">f8")),
        (faces.tolist(), bary.tolist()),
        (np.repeat(faces, 2)[::2], np.repeat(bary, 2, axis=0)[::2]),
    ]:
        same(s.curvature_at(fv, bv), ref)
        same(field.evaluate(fv, bv), ref_f)
    for _name, v, f in variants(V, F):
        s2 = ns.Surface(v, f)
        same(s2.curvature_at(faces, bary), ref)
        same(s2.field((V[:, 0] ** 2).astype(">f8")).evaluate(faces, bary), ref_f)
        assert (s2.laplacian_matrix() != s.laplacian_matrix()).nnz == 0
    d = ns.geodesic(V, F, sources=[3])
    assert np.array_equal(ns.geodesic(V.astype(">f8"), F.astype(np.uint32), sources=np.array([3], np.uint8)), d)


def test_outputs_are_fresh_numpy_arrays(mesh):
    V, F = mesh
    c = ns.curvature(V, F)
    assert set(c) == {"K", "H", "k1", "k2", "normal", "d1", "d2"}
    for k in ["K", "H", "k1", "k2"]:
        assert c[k].shape == (len(V),)
    for k in ["normal", "d1", "d2"]:
        assert c[k].shape == (len(V), 3) and c[k].flags.c_contiguous
    s = ns.Surface(V, F)
    at = s.curvature_at([0, 1], [[1, 0, 0], [0.2, 0.3, 0.5]])
    assert set(at) == set(c) | {"position"}
    e = s.field(V[:, 1]).evaluate([0], [[0.2, 0.3, 0.5]])
    assert set(e) == {"f", "gradient", "hessian", "hess_min", "hess_max", "laplacian"}
    assert e["hessian"].shape == (1, 3, 3)
    assert isinstance(ns.__version__, str) and ns.__version__
    # The inputs are not modified and the outputs do not alias them.
    V2 = V.copy()
    ns.curvature(V2, F)
    assert np.array_equal(V2, V)


def test_calls_from_threads_agree(mesh):
    from concurrent.futures import ThreadPoolExecutor

    V, F = mesh
    ref = ns.curvature(V, F)
    with ThreadPoolExecutor(4) as pool:
        for c in pool.map(lambda _: ns.curvature(V, F), range(8)):
            same(c, ref)


def test_the_gil_is_released_while_fitting():
    # While another thread builds and fits a surface, this thread keeps running: the largest
    # pause between its loop iterations is far shorter than the work (it would be the whole
    # work if the extension held the GIL). The fit is computed on first use: the curvature.
    import threading
    import time

    V, F = ns.read_mesh(mesh_path("bunny_70k"))
    start = time.perf_counter()
    ns.Surface(V, F).vertex_curvature()
    alone = time.perf_counter() - start
    worker = threading.Thread(target=lambda: ns.Surface(V, F).vertex_curvature())
    stamps = []
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    gap = max(b - a for a, b in zip(stamps, stamps[1:]))
    assert gap < alone / 4, f"longest pause {gap:.3f} s, the build alone {alone:.3f} s"
