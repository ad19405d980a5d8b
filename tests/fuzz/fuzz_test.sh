#!/usr/bin/env bash
# Builds the scenario-loader fuzzer with clang (libFuzzer + AddressSanitizer + UBSan) against
# common/input/scenario_loader.cpp and what it calls (common/model/scenario.cpp, the camera's
# footprint, the input file checks), then fuzzes for a bounded time from the
# seeds in corpus/ (kept in the repo). Fails on any crash, leak, timeout or foreign exception.
#   fuzz_test.sh PROJECT_SOURCE_DIR SECONDS [CLANGXX]
set -euo pipefail
src=$(readlink -f "$1"); seconds=$2; cxx=${3:-clang++}
work=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
"$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$src/common/model" -I"$src/common/world" -I"$src/common/input" \
  $(pkg-config --cflags eigen3 yaml-cpp) \
  "$src/tests/fuzz/scenario_loader_fuzzer.cpp" "$src/common/input/scenario_loader.cpp" \
  "$src/common/input/input_file.cpp" "$src/common/model/scenario.cpp" "$src/common/world/camera.cpp" \
  "$src/common/world/grid_terrain.cpp" \
  $(pkg-config --libs yaml-cpp) -o "$work/fuzzer"
# New inputs go to a scratch corpus; the seeds in the repo stay as they are.
mkdir "$work/corpus"
"$work/fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$src/tests/fuzz/corpus" 2>"$work/log" || {
  tail -n 60 "$work/log" >&2
  for a in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*; do
    [[ -f $a ]] && { echo "---- $a (base64)" >&2; base64 "$a" >&2; }
  done
  exit 1
}
runs=$(awk '/stat::number_of_executed_units/ { print $2 }' "$work/log")
echo "RESULT case=fuzz seconds=$seconds executions=$runs crashes=0"
