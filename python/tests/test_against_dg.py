"""The same numbers as the `dg` command on the same file (same code path, CSV round trip exact)."""

import subprocess

import numpy as np

import nearly_smooth as ns
from conftest import mesh_path, read_csv

CURVATURE = {"K": "K", "H": "H", "k1": "k1", "k2": "k2"}
VECTORS = {"normal": ("nx", "ny", "nz"), "d1": ("d1x", "d1y", "d1z"), "d2": ("d2x", "d2y", "d2z")}


def assert_same_as_dg(c, table, with_position):
    for key, column in CURVATURE.items():
        np.testing.assert_array_equal(c[key], table[column])
    for key, columns in VECTORS.items():
        np.testing.assert_array_equal(c[key], np.column_stack([table[x] for x in columns]))
    if with_position:
        np.testing.assert_array_equal(c["position"], np.column_stack([table[x] for x in "xyz"]))


def test_vertex_curvature_equals_dg(dg, tmp_path):
    for mesh in ["bunny_500", "torus_jit_40x16"]:
        path = mesh_path(mesh)
        out = tmp_path / f"{mesh}.csv"
        subprocess.run([str(dg), "--quiet", "curvature", str(path), "-o", str(out)], check=True)
        table = read_csv(out)
        c = ns.curvature(*ns.read_mesh(path))
        assert len(c["K"]) == len(table["K"])
        assert_same_as_dg(c, table, with_position=False)


def test_point_curvature_equals_dg(dg, tmp_path):
    path = mesh_path("bunny_500")
    V, F = ns.read_mesh(path)
    rng = np.random.default_rng(3)
    faces = rng.integers(0, len(F), 200)
    a = rng.uniform(0, 0.5, 200)
    b = rng.uniform(0, 0.5, 200)
    samples = tmp_path / "samples.csv"
    with open(samples, "w") as f:
        f.write("face,alpha,beta\n")
        for row in zip(faces, a, b):
            f.write("%d,%r,%r\n" % tuple(float(x) if i else int(x) for i, x in enumerate(row)))
    out = tmp_path / "at.csv"
    subprocess.run(
        [str(dg), "--quiet", "curvature", str(path), "--at", str(samples), "-o", str(out)],
        check=True,
    )
    bary = np.column_stack([1.0 - a - b, a, b])
    c = ns.Surface(V, F).curvature_at(faces, bary)
    assert_same_as_dg(c, read_csv(out), with_position=True)


def test_geodesic_equals_dg(dg, tmp_path):
    path = mesh_path("torus_jit_40x16")
    out = tmp_path / "d.csv"
    subprocess.run(
        [str(dg), "--quiet", "geodesic", str(path), "--source", "0,17",
         "--source-point", "5:0.25:0.5", "-o", str(out)],
        check=True,
    )
    d = ns.geodesic(*ns.read_mesh(path), sources=[0, 17], source_points=[(5, 0.25, 0.5)])
    np.testing.assert_array_equal(d, read_csv(out)["distance"])
