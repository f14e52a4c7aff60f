"""Bad input raises ValueError (OSError for an unreadable file) with a one-line message."""

import numpy as np
import pytest

import nearly_smooth as ns
from conftest import mesh_path

V0 = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
F0 = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def raises(match, fn, *args, **kwargs):
    with pytest.raises(ValueError, match=match) as info:
        fn(*args, **kwargs)
    message = str(info.value)
    assert "\n" not in message and message
    return message


@pytest.mark.parametrize("build", [ns.curvature, ns.Surface, lambda V, F: ns.geodesic(V, F, [0])])
def test_bad_meshes(build):
    raises(r"vertices must have shape \(n, 3\), got \(4, 2\)", build, V0[:, :2], F0)
    raises(r"vertices must have shape \(n, 3\), got \(12,\)", build, V0.ravel(), F0)
    raises(r"faces must have shape \(m, 3\), got \(4, 4\)", build, V0, np.hstack([F0, F0[:, :1]]))
    raises("faces must be integers", build, V0, F0.astype(float))
    raises("vertices: cannot be read as an array", build, "not a mesh", F0)
    raises("vertices: cannot be read", build, [[0, 0, 0], [1, 0]], F0)
    bad = F0.copy()
    bad[2, 1] = 9
    raises("polygon 2 refers to vertex 9, but there are only 4 vertices", build, V0, bad)
    bad[2, 1] = -1
    raises("negative", build, V0, bad)
    nan = V0.copy()
    nan[1, 2] = np.nan
    raises("non-finite", build, nan, F0)
    raises("no faces", build, V0, np.zeros((0, 3), int))
    raises(r"faces must have shape \(m, 3\), got \(0,\)", build, V0, [])
    # A face with a repeated vertex is dropped by the repair; nothing is left of this one.
    raises("no face is left", build, V0, [[0, 1, 1]])


def test_defects_are_repaired_not_refused():
    # Two faces running the same way along their shared edge: one is flipped, as dg does.
    s = ns.Surface(V0, [[0, 1, 2], [0, 1, 3]])
    assert any("flipped" in line for line in s.repair_report)
    assert np.isfinite(ns.geodesic(V0, [[0, 1, 2], [0, 1, 3]], [0])).all()


def test_bad_options():
    raises("unknown.*jet4", ns.curvature, V0, F0, fit="jet9")
    raises("unknown method", ns.Surface, V0, F0, method="cubic")


def test_bad_points_and_values():
    V, F = ns.read_mesh(mesh_path("icosphere_L2"))
    s = ns.Surface(V, F)
    raises("face 320 is out of range", s.curvature_at, [320], [[1, 0, 0]])
    raises("negative", s.curvature_at, [-1], [[1, 0, 0]])
    raises("barycentric", s.curvature_at, [0], [[0.5, 0.6, -0.1]])
    raises("barycentric", s.curvature_at, [0], [[np.nan, 0.5, 0.5]])
    raises(r"bary must have shape \(k, 3\)", s.curvature_at, [0], [1, 0, 0])
    raises("faces has 2 entries, bary has 1 rows", s.curvature_at, [0, 1], [[1, 0, 0]])
    raises("faces must be integers", s.curvature_at, [0.5], [[1, 0, 0]])
    raises(r"values must have shape \(n,\)", s.field, V)
    raises("values has 3 entries, the surface has 162 vertices", s.field, [1.0, 2.0, 3.0])
    f = s.field(V[:, 0])
    raises("face 999 is out of range", f.evaluate, [999], [[1, 0, 0]])
    raises("vertex 162 is out of range", s.geodesic, [162])
    raises("source", s.geodesic)
    raises("not a face index", s.geodesic, source_points=[(0.5, 0.1, 0.1)])
    raises("barycentric", s.geodesic, source_points=[(0, 0.9, 0.9)])


def test_files(tmp_path):
    with pytest.raises(OSError):
        ns.read_mesh(tmp_path / "missing.obj")
    raises("unsupported file extension", ns.read_mesh, tmp_path / "mesh.xyz")
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    raises("broken.off", ns.read_mesh, broken)


def test_nan_field_values_fail_rows_not_the_call():
    V, F = ns.read_mesh(mesh_path("icosphere_L2"))
    values = V[:, 2].copy()
    values[0] = np.nan
    f = ns.Surface(V, F).field(values)
    e = f.evaluate(np.arange(len(F)), np.full((len(F), 3), 1 / 3))
    bad = np.isnan(e["f"])
    assert bad.any() and not bad.all()
    touching = (F == 0).any(axis=1)
    assert bad[touching].all()
