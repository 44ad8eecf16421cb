#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets (part of the test build, `cmake --preset ci`) and runs
# each for a bounded time on its seed corpus.
# Usage: tests/fuzz/run-fuzzers.sh [BUILD_DIR] [SECONDS_PER_TARGET]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/ci}
seconds=${2:-30}
[ -f "$build/CMakeCache.txt" ] || cmake --preset ci -B "$build" >/dev/null
cmake --build "$build" --target fuzz_design_file fuzz_frf_csv -j2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir "$work/design"
cp tests/fuzz/corpus/design/* "$work/design/"
cp resources/examples/paper_design.json "$work/design/paper_design.json"
"$build/tests/fuzz/fuzz_design_file" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
  -dict=tests/fuzz/design.dict "$work/design"
echo "fuzz_design_file: no crash in ${seconds} s"

mkdir "$work/frf"
cp tests/fuzz/corpus/frf/* "$work/frf/"
head -n 60 resources/examples/example_stage_frf.csv >"$work/frf/example_stage_frf_head.csv"
"$build/tests/fuzz/fuzz_frf_csv" -max_total_time="$seconds" -max_len=8192 -timeout=10 "$work/frf"
echo "fuzz_frf_csv: no crash in ${seconds} s"
