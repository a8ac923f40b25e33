#!/usr/bin/env bash
# Runs every fuzz target for $1 seconds (default 150), one after the other. Each corpus is
# seeded with the files of fixtures/malformed/ and fixtures/wild/ of its format and a small valid
# file; the whole-pipeline target `segment` with those of OFF, OBJ, PLY and STL, each behind
# the byte that picks its reader. Usage: RUSTC_BOOTSTRAP=1 fuzz/run_all.sh [seconds] [targets]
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
# segment: byte 0 picks the reader (0 OFF, 1 OBJ, 2 PLY, 3 STL), the rest is the file.
mkdir -p corpus/segment
i=0
for e in off obj ply stl; do
  for f in corpus/$e/*; do
    [ -f "$f" ] || continue
    { printf "\\$(printf %03o $i)"; cat "$f"; } >"corpus/segment/$e-$(basename "$f")"
  done
  i=$((i + 1))
done
targets=${2:-off obj ply stl gltf seg segment}
for t in $targets; do
  echo "== $t ($secs s)"
  # segment: larger inputs (a few hundred faces), and a run over 10 s is reported as a hang.
  len=8192; extra=""
  [ "$t" = segment ] && len=16384 && extra="-timeout=10"
  cargo fuzz run -O "$t" "corpus/$t" -- -max_total_time="$secs" -max_len=$len $extra -print_final_stats=1 2>&1 \
    | grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added|==[0-9]+==ERROR|SUMMARY|thread .* panicked|Failing input|artifact_prefix)" || true
done
