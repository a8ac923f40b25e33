#!/usr/bin/env bash
# Runs every fuzz target for $1 seconds (default 150), one after the other. Each corpus is
# seeded with the files of fixtures/malformed/ and fixtures/wild/ of its format and a small valid
# file. Usage: RUSTC_BOOTSTRAP=1 fuzz/run_all.sh [seconds]
set -u
cd "$(dirname "$0")"
secs=${1:-150}
fx=../fixtures
seed() { # target, extensions...
  local t=$1; shift
  mkdir -p corpus/$t
  for e in "$@"; do
    for f in $fx/malformed/*.$e $fx/wild/*.$e $fx/*.$e; do
      [ -f "$f" ] || continue
      # Small files only (the generated fixtures are larger than -max_len).
      [ "$(wc -c <"$f")" -le 8192 ] && cp "$f" corpus/$t/
    done
  done
}
# A small valid file in every format, converted from the tetrahedron (when meshseg is built).
ms=../target/release/meshseg
if [ -x $ms ]; then
  mkdir -p corpus/obj corpus/ply corpus/stl corpus/gltf
  for e in obj ply stl; do $ms convert $fx/malformed/tetra.off corpus/$e/tetra.$e >/dev/null; done
  $ms convert $fx/malformed/tetra.off corpus/gltf/tetra.glb >/dev/null
  $ms convert $fx/malformed/tetra.off corpus/gltf/tetra.gltf >/dev/null
fi
seed off off
seed obj obj
seed ply ply
seed stl stl
seed gltf gltf glb
seed seg seg
for t in off obj ply stl gltf seg; do
  echo "== $t ($secs s)"
  cargo fuzz run -O "$t" "corpus/$t" -- -max_total_time="$secs" -max_len=8192 -print_final_stats=1 2>&1 \
    | grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added|==[0-9]+==ERROR|SUMMARY|thread .* panicked|Failing input|artifact_prefix)" || true
done
