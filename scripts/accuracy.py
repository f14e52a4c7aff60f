"""docs/ACCURACY.md, the peers' side and the tables.

Reads what `cargo run --release -p mesh-blend --example accuracy_report [DIR]` wrote to DIR
(default target/accuracy): our errors (ours.csv) and, per mesh, the OBJ, the random points with
the exact values there, and the exact values at the vertices. Evaluates libigl on the same
meshes and points (principal_curvature with radius 2 and 5, interpolated with the barycentric
weights at the points; the cotangent mean curvature and Laplacian; the per-face gradient of the
linear interpolant) and writes the markdown to stdout.

    /work/peers-venv/bin/python scripts/accuracy.py [DIR] > docs/ACCURACY.md
"""
import csv
import math
import sys
from collections import defaultdict

import igl
import numpy as np
import scipy.sparse.linalg  # noqa: F401  (imported for igl's sparse matrices)

DIR = sys.argv[1] if len(sys.argv) > 1 else "target/accuracy"
QUANT = ["K", "H", "gradient", "hessian", "laplacian"]


def rel(err, truth):
    err, truth = np.asarray(err), np.asarray(truth)
    return math.sqrt(np.sum(err ** 2) / max(np.sum(truth ** 2), 1e-300))


def peers(name):
    v, f = igl.read_triangle_mesh(f"{DIR}/{name}.obj")
    pts = np.loadtxt(f"{DIR}/{name}.points.csv", delimiter=",", skiprows=1)
    ver = np.loadtxt(f"{DIR}/{name}.vertices.csv", delimiter=",", skiprows=1)
    face, bary = pts[:, 0].astype(int), pts[:, 1:4]
    tri = f[face]
    out = {}
    for tag, radius in [("libigl r2", 2), ("libigl r5", 5)]:
        _, _, k1, k2 = igl.principal_curvature(v, f, radius=radius)[:4]
        k, h = k1 * k2, (k1 + k2) / 2
        out[(tag, "vertices")] = {"K": rel(k - ver[:, 0], ver[:, 0]), "H": rel(h - ver[:, 1], ver[:, 1])}
        kp = np.sum(k[tri] * bary, axis=1)
        hp = np.sum(h[tri] * bary, axis=1)
        out[(tag, "linear")] = {"K": rel(kp - pts[:, 4], pts[:, 4]), "H": rel(hp - pts[:, 5], pts[:, 5])}
    # Cotangent Laplacian (libigl): Δ ≈ M⁻¹ L, mean curvature H = −(M⁻¹ L x)·n / 2.
    lap = igl.cotmatrix(v, f)
    mass = igl.massmatrix(v, f, igl.MASSMATRIX_TYPE_VORONOI)
    minv = 1.0 / mass.diagonal()
    n = igl.per_vertex_normals(v, f)
    lx = (lap @ v) * minv[:, None]
    hc = -np.sum(lx * n, axis=1) / 2
    fv = ver[:, 6]
    lf = (lap @ fv) * minv
    row = {"H": rel(hc - ver[:, 1], ver[:, 1]), "laplacian": rel(lf - ver[:, 5], ver[:, 5])}
    out[("cotan", "vertices")] = row
    hcp = np.sum(hc[tri] * bary, axis=1)
    lfp = np.sum(lf[tri] * bary, axis=1)
    g = igl.grad(v, f) @ fv
    nf = len(f)
    gf = np.stack([g[:nf], g[nf:2 * nf], g[2 * nf:]], axis=1)[face]
    out[("cotan", "linear")] = {
        "H": rel(hcp - pts[:, 5], pts[:, 5]),
        "laplacian": rel(lfp - pts[:, 9], pts[:, 9]),
        "gradient": rel(np.linalg.norm(gf - pts[:, 6:9], axis=1), np.linalg.norm(pts[:, 6:9], axis=1)),
    }
    return len(v), out


def fmt(x):
    if x is None:
        return "—"
    return f"{100 * x:.3g}%"


def main():
    ours = list(csv.DictReader(open(f"{DIR}/ours.csv")))
    meshes = []
    for r in ours:
        if r["mesh"] not in meshes:
            meshes.append(r["mesh"])
    table = defaultdict(dict)  # (mesh) -> (estimator, place) -> {q: value}
    hs = {}
    for r in ours:
        table[r["mesh"]][(r["preset"], r["place"])] = {q: float(r[q]) for q in QUANT}
        hs[r["mesh"]] = float(r["h"])
    for m in meshes:
        _, p = peers(m)
        table[m].update(p)
        print(f"{m} done", file=sys.stderr)
    out = []
    w = out.append
    w("# Accuracy\n")
    w("Relative rms errors `sqrt(Σ|e|² / Σ|truth|²)` against closed forms, at the vertices and at "
      "4000 random points (seeded, uniform in the barycentric triangle of a uniformly random "
      "face). `smooth` is the blended patch of the preset (`docs/METHOD.md`), `linear` the "
      "barycentric interpolation of the same vertex estimates (the baseline; for libigl its vertex "
      "values). Field: `f = xy + z²/2 + x` restricted to the surface; its gradient, world-space "
      "Hessian and Laplacian. Exact values are taken at the nearest point of the smooth surface "
      "(radial projection on spheres and ellipsoids, `Torus::parameters_of` on tori). Peers: "
      "libigl `principal_curvature` (radius 2 and 5), the cotangent mean curvature "
      "`−(M⁻¹Lx)·n/2` and Laplacian `M⁻¹L` (Voronoi mass), and the per-face gradient of the "
      "linear interpolant (libigl `grad`); libigl has no Hessian.\n")
    w("Meshes: `icosphere_L3..5` (regular, 642–10,242 vertices); `ellipsoid_jit_L3..5` "
      "(semi-axes 1.2, 1, 0.8, icosphere jittered by 0.3 within the surface); "
      "`sphere_irregular_N` (the convex hull of N uniform random points: valence 3 and slivers); "
      "`torus_jit_*` (R = 1, r = 0.4, the jittered test tori of `data/`).\n")
    w("Regenerate: `cargo run --release -p mesh-blend --example accuracy_report` then "
      "`/work/peers-venv/bin/python scripts/accuracy.py > docs/ACCURACY.md` (any Python with numpy, "
      "scipy and libigl).\n")
    w("\n## Summary (finest mesh of each family)\n")
    w("| mesh | jet4 smooth K / H | jet4 linear K / H | quadric smooth K / H | libigl r2 K / H | cotan H | jet4 smooth ∇f / Δf | cotan Δf |")
    w("|---|---|---|---|---|---|---|---|")
    for _, prefix in [("", "icosphere_L"), ("", "ellipsoid_jit_L"), ("", "sphere_irregular_"), ("", "torus_jit_")]:
        m = [x for x in meshes if x.startswith(prefix)][-1]
        t = table[m]
        kh = lambda e: f"{fmt(t[e]['K'])} / {fmt(t[e]['H'])}"
        w(f"| {m} | {kh(('jet4', 'smooth'))} | {kh(('jet4', 'linear'))} | {kh(('quadric', 'smooth'))} | "
          f"{kh(('libigl r2', 'linear'))} | {fmt(t[('cotan', 'linear')]['H'])} | "
          f"{fmt(t[('jet4', 'smooth')]['gradient'])} / {fmt(t[('jet4', 'smooth')]['laplacian'])} | "
          f"{fmt(t[('cotan', 'linear')]['laplacian'])} |")
    w("")
    w("Where a preset loses, from these tables: on the regular icospheres the cotangent mean "
      "curvature is superconvergent and beats every fit (no estimator beats it on that mesh); on "
      "the coarsest torus (40×16, a 3-ring spans about a curvature radius) the quadric is the "
      "better preset for K at the vertices; `jet3` is no better than the quadric (a cubic does "
      "not remove the fourth-order bias); `paper` (1-ring, unweighted) falls apart on the "
      "irregular spheres (valence 3). The blend beats linear interpolation of the same vertex "
      "estimates once the vertex estimates are accurate (jet4): compare the `smooth` and `linear` "
      "rows.\n")
    estimators = [("jet4", "smooth"), ("jet4", "linear"), ("jet4", "vertices"),
                  ("jet3", "smooth"), ("quadric", "smooth"), ("quadric", "linear"),
                  ("quadric", "vertices"), ("paper", "smooth"), ("paper", "vertices"),
                  ("libigl r2", "linear"), ("libigl r2", "vertices"),
                  ("libigl r5", "linear"), ("libigl r5", "vertices"),
                  ("cotan", "linear"), ("cotan", "vertices")]
    families = [("Icospheres", "icosphere_L"), ("Jittered ellipsoids", "ellipsoid_jit_L"),
                ("Irregular spheres", "sphere_irregular_"), ("Jittered tori", "torus_jit_")]
    for title, prefix in families:
        ms = [m for m in meshes if m.startswith(prefix)]
        w(f"\n## {title}\n")
        for q in QUANT:
            w(f"\n**{q}** ({', '.join(ms)}; observed order on the finest pair)\n")
            w("| estimator | " + " | ".join(ms) + " | order |")
            w("|---|" + "---|" * (len(ms) + 1))
            for est in estimators:
                vals = [table[m].get(est, {}).get(q) for m in ms]
                if all(v is None for v in vals):
                    continue
                order = "—"
                if len(ms) >= 2 and vals[-1] and vals[-2]:
                    order = f"{math.log(vals[-2] / vals[-1]) / math.log(hs[ms[-2]] / hs[ms[-1]]):.1f}"
                w(f"| {est[0]} {est[1]} | " + " | ".join(fmt(v) for v in vals) + f" | {order} |")
    print("\n".join(out))


if __name__ == "__main__":
    main()
