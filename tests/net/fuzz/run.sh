#!/usr/bin/env bash
# Runs net_decoders_fuzz for a bounded time from the committed corpus.
#   run.sh FUZZER CORPUS_DIR SECONDS [SEED]
# The seed is fixed (default 1) so that a CI run is reproducible: a red run is the same
# red run on the next machine; pass another seed to explore.
# New inputs go to a scratch directory (the committed corpus is only read). Exit status is
# libFuzzer's: 0 when nothing was found. Memory is capped at 1 GiB of RSS and 64 MiB per malloc.
set -euo pipefail
fuzzer=$1 corpus=$2 seconds=$3 seed=${4:-1}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$fuzzer" "$scratch" "$corpus" -max_total_time="$seconds" -seed="$seed" -rss_limit_mb=1024 -malloc_limit_mb=64 \
  -timeout=10 -print_final_stats=1
