"""dg-geodesic side by side with pygeodesic (Kirsanov's MMP) in one run, on the same files.

For each benchmark mesh the Rust timing example (crates/dg-geodesic/examples/geodesic_timing.rs,
built in release) writes the mesh as OBJ and times one single-source propagation, on one thread
and on the rayon pool (RAYON_NUM_THREADS sets its size; the peer has one thread); then
pygeodesic times the same propagation on that OBJ in a fresh process (construction timed
apart), then the Rust binary runs again. Ours is the best of its runs, the peer's the best of
its runs; the ratio is taken within the same run, under the same machine load (printed from
/proc/loadavg before and after each mesh), so it survives a busy machine better than either
time alone.

    cargo build --release -p dg-geodesic --example geodesic_timing
    python scripts/geodesic_side_by_side.py [--peer-timeout 300] [--large]

(a Python with numpy and pygeodesic 0.1.11).

The meshes: bunny_70k (data/meshes), bunny_70k Loop-subdivided once (282,720 faces) and, with
--large, twice (1,130,880 faces), and the flat 1 x 10000 strip (20,000 faces), source vertex
4870 on the bunnies (the top of the head; Loop subdivision keeps the vertex ids) and 0 on the
strip. Prints a Markdown table for docs/PERFORMANCE.md.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "target", "release", "examples", "geodesic_timing")


def load():
    with open("/proc/loadavg") as f:
        return f.read().split()[0]


def ours(spec, source, repeats, obj=None):
    cmd = [BINARY, spec, str(source), str(repeats)] + ([obj] if obj else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return dict(kv.split("=") for kv in out.split())


def peer_main(obj, source, repeats):
    import numpy as np
    from pygeodesic import geodesic

    v, f = [], []
    with open(obj) as fh:
        for line in fh:
            if line.startswith("v "):
                v.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                f.append([int(x.split("/")[0]) - 1 for x in line.split()[1:4]])
    v, f = np.array(v, dtype=np.float64), np.array(f, dtype=np.int32)
    t = time.perf_counter()
    alg = geodesic.PyGeodesicAlgorithmExact(v, f)
    build = time.perf_counter() - t
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        alg.geodesicDistances(np.array([source], dtype=np.int32), None)
        best = min(best, time.perf_counter() - t)
    print(f"build_s={build:.4f} solve_s={best:.4f}")


def peer(obj, source, repeats, timeout):
    cmd = [sys.executable, os.path.abspath(__file__), "--peer", obj, str(source), str(repeats)]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=timeout).stdout
    except subprocess.TimeoutExpired:
        return None
    return dict(kv.split("=") for kv in out.split())


def secs(x):
    """A time for the table: four decimals below 0.1 s."""
    return f"{x:.4f} s" if x < 0.1 else f"{x:.3f} s"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--peer", nargs=3, metavar=("OBJ", "SOURCE", "REPEATS"))
    ap.add_argument("--peer-timeout", type=float, default=300.0)
    ap.add_argument("--large", action="store_true")
    a = ap.parse_args()
    if a.peer:
        peer_main(a.peer[0], int(a.peer[1]), int(a.peer[2]))
        return
    bunny = os.path.join(ROOT, "data", "meshes", "bunny_70k.obj")
    cases = [
        ("bunny_70k", bunny, 4870, 3, 3),
        ("bunny 280k (Loop 1)", bunny + "@loop1", 4870, 2, 1),
        # (Milliseconds: best of many, as a busy host's noise is of that size.)
        ("strip 1x10000", "strip:10000", 0, 20, 20),
    ]
    if a.large:
        cases.insert(2, ("bunny 1.1M (Loop 2)", bunny + "@loop2", 4870, 1, 1))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, spec, source, rep_ours, rep_peer in cases:
            obj = os.path.join(tmp, "mesh.obj")
            l0 = load()
            first = ours(spec, source, rep_ours, obj)
            p = peer(obj, source, rep_peer, a.peer_timeout)
            second = ours(spec, source, rep_ours)
            l1 = load()
            t = min(float(first["solve_s"]), float(second["solve_s"]))
            tp = min(float(first["parallel_s"]), float(second["parallel_s"]))
            best = first if float(first["solve_s"]) <= float(second["solve_s"]) else second
            if p is None:
                peer_s = f"> {a.peer_timeout:.0f} s (stopped)"
                ratio = f"> {a.peer_timeout / t:.1f}x"
                ratio_p = f"> {a.peer_timeout / tp:.1f}x"
            else:
                peer_s = secs(float(p["solve_s"]))
                ratio = f"{float(p['solve_s']) / t:.1f}x"
                ratio_p = f"{float(p['solve_s']) / tp:.1f}x"
            rows.append(
                f"| {name} | {best['faces']} | {secs(t)} | {secs(tp)} | {peer_s} | {ratio} | "
                f"{ratio_p} | {float(best['propagated_per_face']):.1f} | "
                f"{float(best['ns_per_window']):.0f} | {l0} / {l1} |"
            )
            print(rows[-1], file=sys.stderr)
    print("| mesh | faces | ours, 1 thread | ours, pool | pygeodesic (MMP) | ratio, 1 thread "
          "| ratio, pool | windows propagated / face | ns / window | load before / after |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
