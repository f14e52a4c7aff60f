"""Side by side: nearly_smooth.curvature against libigl's principal_curvature.

Accuracy against the closed forms (unit sphere: k1 = k2 = 1; torus R = 1, r = 0.4:
k1 = 1/r, k2 = (ρ − R)/(r ρ)) and wall time (best of `REPEAT`), on the meshes of data/meshes.
Run with a Python that has both packages: `python python/bench/vs_libigl.py`.
"""

import sys
import time
from pathlib import Path

import numpy as np

import igl
import nearly_smooth as ns

ROOT = Path(__file__).resolve().parents[2]
REPEAT = 5


def exact(name, V):
    if name.startswith("icosphere"):
        one = np.ones(len(V))
        return one, one
    rho = np.hypot(V[:, 0], V[:, 1])
    return np.full(len(V), 1 / 0.4), (rho - 1.0) / (0.4 * rho)


def best(fn):
    times = []
    for _ in range(REPEAT):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def main(names):
    print("| mesh | vertices | method | max abs err k1 | max abs err k2 | RMS err H | time (ms) |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        V, F = ns.read_mesh(ROOT / "data" / "meshes" / f"{name}.obj")
        k1, k2 = exact(name, V)
        t_ns, c = best(lambda: ns.curvature(V, F))
        rows = [("nearly_smooth (jet4)", t_ns, c["k1"], c["k2"])]
        for radius in (5, 2):  # libigl's default, and a smaller neighbourhood
            t, (_, _, pv1, pv2, _) = best(lambda: igl.principal_curvature(V, F, radius))
            rows.append((f"igl.principal_curvature radius={radius}", t, pv1, pv2))
        for label, t, a, b in rows:
            # libigl's sign follows its own normal orientation: bring it to outward normals
            # (positive mean curvature on these meshes), keeping k1 >= k2.
            if np.mean(a + b) < 0:
                a, b = -b, -a
            h_err = np.sqrt(np.mean(((a + b) / 2 - (k1 + k2) / 2) ** 2))
            print(
                f"| {name} | {len(V)} | {label} | {np.abs(a - k1).max():.2e} | "
                f"{np.abs(b - k2).max():.2e} | {h_err:.2e} | {t * 1e3:.1f} |"
            )


if __name__ == "__main__":
    main(sys.argv[1:] or ["icosphere_L4", "torus_reg_80x32", "torus_jit_80x32"])
