#!/usr/bin/env bash
# Peer comparison of geodesic distances (see compare.py). From the workspace root:
#   bash crates/geodesic/benches/peers/run.sh [--meshes 1,281,305] [--sources 5] [--repeats 5]
# Creates a Python venv in target/peers-venv (numpy<2, potpourri3d, meshlib, tvb-gdist) on the
# first run, builds the Rust side in release, and runs everything pinned to one core.
set -euo pipefail
root="$(cd "$(dirname "$0")/../../../.." && pwd)"
cd "$root"
venv="$root/target/peers-venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q "numpy<2" potpourri3d meshlib tvb-gdist
fi
cargo build --release -p meshseg-geodesic --example peer_timing >&2
export RAYON_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 TBB_NUM_THREADS=1
exec taskset -c 0 "$venv/bin/python" "$root/crates/geodesic/benches/peers/compare.py" "$@"
