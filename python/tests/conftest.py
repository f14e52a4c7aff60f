"""Shared helpers: the repository's test data and the `dg` command built from this checkout."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data"


def mesh_path(name: str) -> Path:
    """A mesh of data/meshes (the repository's test data; a missing file is an error)."""
    path = DATA / "meshes" / f"{name}.obj"
    assert path.is_file(), f"missing test data {path}"
    return path


def read_csv(path: Path) -> dict:
    """A CSV table with a header as a dict of float64 columns."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: table[:, i] for i, name in enumerate(header)}


@pytest.fixture(scope="session")
def dg() -> Path:
    """The `dg` binary of this checkout: $DG_BIN if set, else the one `cargo test --workspace`
    builds (after the cargo tests of .ci/run this only reads cargo's list of fresh artifacts;
    on a fresh checkout it builds them)."""
    if "DG_BIN" in os.environ:
        return Path(os.environ["DG_BIN"])
    run = subprocess.run(
        ["cargo", "test", "--workspace", "--no-run", "--message-format=json"],
        cwd=ROOT,
        check=True,
        stdout=subprocess.PIPE,
        text=True,
    )
    binaries = [
        m["executable"]
        for m in map(json.loads, run.stdout.splitlines())
        if m.get("reason") == "compiler-artifact"
        and m["target"]["name"] == "dg"
        and m["target"]["kind"] == ["bin"]
        and not m["profile"]["test"]  # the binary itself, not its unit-test harness
        and m.get("executable")
    ]
    assert binaries, "cargo built no dg binary"
    return Path(binaries[-1])


def unit_sphere_points(n_faces: int, per_face: int = 3, seed: int = 7):
    """Deterministic interior points: faces (k,) and barycentric weights (k, 3)."""
    rng = np.random.default_rng(seed)
    faces = np.repeat(np.arange(n_faces), per_face)
    w = rng.uniform(0.05, 1.0, size=(faces.size, 3))
    return faces, w / w.sum(axis=1, keepdims=True)
