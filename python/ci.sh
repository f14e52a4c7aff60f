#!/usr/bin/env bash
# CI of the Python package: builds it from source in a fresh virtual environment
# (pip install ./python, as a user would) and runs its tests. Called by .ci/run after the
# cargo tests (whose build of the `dg` command the tests compare against).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# The Python crate is its own cargo workspace, so the root's fmt and clippy steps do not see
# it: formatting and lints of python/src here (checked before the slow build; clippy's
# metadata build shares target/python with the extension's build).
cargo fmt --manifest-path python/Cargo.toml --check
CARGO_TARGET_DIR="$PWD/target/python" CARGO_INCREMENTAL=0 \
    cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings

python="${PYTHON:-python3}"
venv="$PWD/target/ci-venv"
rm -rf "$venv"
"$python" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
# The extension's Rust build goes to target/python (kept out of the source tree).
export CARGO_TARGET_DIR="$PWD/target/python"
export CARGO_INCREMENTAL=0
start=$SECONDS
# mypy (its stubtest) and scipy's stubs check the type stubs below; pinned, so that a new mypy
# release cannot fail or pass CI by itself.
"$venv/bin/python" -m pip install --verbose ./python pytest scipy numpy \
    mypy==2.5.0 scipy-stubs==1.17.1.5 > target/ci-pip.log 2>&1 \
    || { tail -50 target/ci-pip.log; exit 1; }
echo "python/ci.sh: package built and installed in $((SECONDS - start)) s"
unset CARGO_TARGET_DIR
# From the repository root: python/nearly_smooth (without the compiled part) is not on the path,
# so the tests import the installed package.
"$venv/bin/python" -c "import nearly_smooth, sys; print('nearly_smooth', nearly_smooth.__version__, 'from', nearly_smooth.__file__)"
# The stubs (nearly_smooth/__init__.pyi) match the installed module: every name, signature and
# class (stubtest imports the package and compares), and they declare what the results carry
# (`failed` of the result dicts, `undefined` of the operator matrices): a file that uses them,
# checked with mypy --strict against the installed package.
# (From target/: stubtest leaves a .mypy_cache in the directory it runs in.)
(cd target && "$venv/bin/python" -m mypy.stubtest nearly_smooth)
"$venv/bin/python" -m mypy --strict --cache-dir target/mypy-cache python/tests/typecheck_results.py
"$venv/bin/python" -m pytest -p no:cacheprovider -q python/tests
