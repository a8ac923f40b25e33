#!/usr/bin/env bash
# Runs every fuzz target for $1 seconds (default 150), one after the other, seeding each corpus
# from fixtures/malformed. Usage: RUSTC_BOOTSTRAP=1 fuzz/run_all.sh [seconds]
set -u
cd "$(dirname "$0")"
secs=${1:-150}
for t in off obj ply stl gltf seg; do
  mkdir -p corpus/$t
  echo "== $t ($secs s)"
  cargo fuzz run -O "$t" "corpus/$t" -- -max_total_time="$secs" -max_len=8192 -print_final_stats=1 2>&1 \
    | grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added|==[0-9]+==ERROR|SUMMARY|thread .* panicked|Failing input|artifact_prefix)" || true
done
