#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets with clang and runs each for a bounded time on its seed corpus.
# Usage: tests/fuzz/run-fuzzers.sh [BUILD_DIR] [SECONDS_PER_TARGET]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/fuzz}
seconds=${2:-30}
cmake --preset fuzz -B "$build" >/dev/null
cmake --build "$build" --target fuzz_design_file -j2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp tests/fuzz/corpus/design/* "$work/"
cp resources/paper_design.json "$work/paper_design.json"
"$build/tests/fuzz/fuzz_design_file" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
  -dict=tests/fuzz/design.dict "$work"
echo "fuzz_design_file: no crash in ${seconds} s"
