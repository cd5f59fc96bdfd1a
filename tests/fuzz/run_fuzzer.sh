#!/bin/sh
# One deterministic libFuzzer run (ctest fuzz.*): a fixed seed, a fixed time, a fresh corpus from the seed
# directories (each run starts from the same seeds), crash inputs kept in WORK/artifacts, the final
# statistics printed. Exit non-zero when the target crashed, leaked, hung or raised a sanitizer report.
#   run_fuzzer.sh FUZZER WORK SECONDS DICTIONARY SEED_DIR...
set -eu
fuzzer=$1 work=$2 seconds=$3 dict=$4
shift 4
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
# Seeds from the given directories, XML files only (flattened, so that the corpus directory is the one
# libFuzzer writes new inputs to).
for dir in "$@"; do
  for seed in "$dir"/*.xml; do
    [ -f "$seed" ] && cp "$seed" "$work/corpus/$(basename "$dir")-$(basename "$seed")"
  done
done
echo "run_fuzzer: $(basename "$fuzzer"): $(ls "$work/corpus" | wc -l) seeds, ${seconds} s, seed 1"
exec "$fuzzer" -seed=1 -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2560 -max_len=65536 \
  -print_final_stats=1 -dict="$dict" -artifact_prefix="$work/artifacts/" "$work/corpus"
