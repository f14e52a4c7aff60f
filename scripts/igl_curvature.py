"""The libigl side of the curvature speed comparison (docs/PERFORMANCE.md): read an OBJ,
principal_curvature with radius 2, write K, H, k1, k2 to a .npy. Run from a fresh process:

    /work/peers-venv/bin/python scripts/igl_curvature.py IN.obj OUT.npy
"""
import sys
import time

import igl
import numpy as np


def main():
    src, dst = sys.argv[1], sys.argv[2]
    t0 = time.perf_counter()
    v, f = igl.read_triangle_mesh(src)
    t1 = time.perf_counter()
    _, _, k1, k2 = igl.principal_curvature(v, f, radius=2)[:4]
    t2 = time.perf_counter()
    np.save(dst, np.stack([k1 * k2, (k1 + k2) / 2, k1, k2], axis=1))
    t3 = time.perf_counter()
    print(f"libigl r2: {len(v)} vertices, read {1e3*(t1-t0):.0f} ms, "
          f"curvature {1e3*(t2-t1):.0f} ms, write {1e3*(t3-t2):.0f} ms", file=sys.stderr)


if __name__ == "__main__":
    main()
