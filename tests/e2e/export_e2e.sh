#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `resetlab export` as a rig engineer uses it. Exports every controller of the paper
# design as C (double and float32) and JSON, compiles the C with the system C compiler as strict
# C99, runs it on the errors of `resetlab simulate` (a design without feedforward, so u_k is the
# controller's alone) and compares its u_k with the simulated ones; then the bad inputs: an unknown
# controller, a missing or unwritable folder and a name that is not a C identifier exit 2, name
# what is wrong and leave nothing behind. Usage: export_e2e.sh RESETLAB_BINARY C_COMPILER
set -euo pipefail

bin=$1
cc=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The paper's three controllers without feedforward.
printf '{"schema": "resetlab.design/1", "scenario": {"feedforward": {"kind": "none"}}}\n' > "$work/design.json"

cat > "$work/run.c" <<'C'
#include <stdio.h>
#include CONTROLLER_HEADER
#define JOIN(a, b, c) a##b##c
#define NAMED(a, b, c) JOIN(a, b, c)
int main(void)
{
    NAMED(resetlab_, CONTROLLER, _state) s;
    double e;
    NAMED(resetlab_, CONTROLLER, _init)(&s);
    while (scanf("%lf", &e) == 1) printf("%.17g\n", (double)NAMED(resetlab_, CONTROLLER, _step)(&s, e));
    return 0;
}
C

strict="-std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wmissing-prototypes -O2"
for name in pid reset_a reset_b; do
  for precision in double float32; do
    out="$work/$name-$precision"
    mkdir "$out"
    flag=""; [ "$precision" = float32 ] && flag="--float32"
    "$bin" export "$work/design.json" --controller "$name" --format c $flag -o "$out" > "$out/said.txt" \
      || fail "export --controller $name $flag exited $?"
    grep -q "wrote $out/resetlab_$name.h" "$out/said.txt" || fail "export did not say it wrote the header"
    [ "$(ls "$out" | sort | tr '\n' ' ')" = "resetlab_$name.c resetlab_$name.h said.txt " ] || fail "unexpected files: $(ls -a "$out")"
    grep -q "_DESIGN_SHA256 \"$(sha256sum "$work/design.json" | cut -d' ' -f1)\"" "$out/resetlab_$name.h" \
      || fail "the header does not carry the design file's SHA-256"
    $cc $strict -c "$out/resetlab_$name.c" -o "$out/controller.o" || fail "resetlab_$name.c is not clean C99"
    $cc -std=c99 -O2 -I"$out" -DCONTROLLER="$name" "-DCONTROLLER_HEADER=\"resetlab_$name.h\"" "$work/run.c" \
      "$out/controller.o" -o "$out/run" || fail "cannot link resetlab_$name"
    # simulate prints 10 significant digits, so the errors fed in and the outputs compared carry
    # that rounding: 1e-7 of the peak for double, 1e-5 for float.
    "$bin" simulate "$work/design.json" --controller "$name" --case tracking > "$out/sim.csv"
    tail -n +2 "$out/sim.csv" | cut -d, -f4 | "$out/run" > "$out/u.txt"
    tolerance=1e-7; [ "$precision" = float32 ] && tolerance=1e-5
    tail -n +2 "$out/sim.csv" | cut -d, -f5 | paste -d' ' - "$out/u.txt" | awk -v tol="$tolerance" -v what="$name $precision" '
      { d = $1 - $2; if (d < 0) d = -d; if (d > worst) worst = d; p = $1 < 0 ? -$1 : $1; if (p > peak) peak = p; n++ }
      END { if (n < 1000) { print "FAIL: only " n " samples for " what > "/dev/stderr"; exit 1 }
            printf "%s: %d samples, max |u_C - u_sim| / max |u_sim| = %.3g\n", what, n, worst / peak
            if (worst > tol * peak) { print "FAIL: " what " differs from the simulation" > "/dev/stderr"; exit 1 } }'
  done
  "$bin" export "$work/design.json" --controller "$name" --format json -o "$work" > /dev/null || fail "json export of $name"
  grep -q '"schema": "resetlab.controller/1"' "$work/resetlab_$name.json" || fail "resetlab_$name.json has no schema"
done

# Bad input: exit 2, a message that names the problem, nothing written.
expect_bad() {
  local want=$1; shift
  local dir=$1; shift
  # Only files of the export count: /proc gains and loses entries as processes come and go.
  local before; before=$(ls -a "$dir" 2> /dev/null | grep -c resetlab || true)
  set +e
  "$bin" export "$@" > /dev/null 2> "$work/err.txt"
  local code=$?
  set -e
  [ "$code" = 2 ] || fail "export $* exited $code, expected 2: $(cat "$work/err.txt")"
  grep -qF -- "$want" "$work/err.txt" || fail "export $*: message '$(cat "$work/err.txt")' does not say '$want'"
  [ "$(ls -a "$dir" 2> /dev/null | grep -c resetlab || true)" = "$before" ] || fail "export $* left files in $dir: $(ls -a "$dir")"
}
mkdir "$work/empty"
expect_bad "no controller named 'reset_c'" "$work/empty" --controller reset_c -o "$work/empty"
expect_bad "$work/missing/folder: no such folder" "$work/empty" --controller reset_a -o "$work/missing/folder"
[ ! -e "$work/missing" ] || fail "export into a folder with no parent created $work/missing"
expect_bad "/proc/resetlab_rig: cannot create the folder" /proc --controller reset_a -o /proc/resetlab_rig
# A new folder inside an existing one is made for the files.
"$bin" export --controller reset_a -o "$work/new_rig/" > /dev/null || fail "export into a new folder exited $?"
[ -f "$work/new_rig/resetlab_reset_a.h" ] && [ -f "$work/new_rig/resetlab_reset_a.c" ] \
  || fail "export into a new folder did not write resetlab_reset_a.h and .c"
expect_bad "cannot create a file in /proc" /proc --controller reset_a -o /proc
sed 's/"name": "reset_a"/"name": "reset-a"/' "$(dirname "$0")/../../resources/examples/paper_design.json" > "$work/dashed.json"
expect_bad "'reset-a' is not a C identifier" "$work/empty" "$work/dashed.json" --controller reset-a -o "$work/empty"
expect_bad "--c-name reset_a" "$work/empty" "$work/dashed.json" --controller reset-a -o "$work/empty"
expect_bad "--format" "$work/empty" --controller reset_a --format cpp -o "$work/empty"
"$bin" export "$work/dashed.json" --controller reset-a --c-name reset_a -o "$work/empty" > /dev/null \
  || fail "--c-name reset_a did not export"
[ -f "$work/empty/resetlab_reset_a.h" ] || fail "--c-name reset_a wrote no resetlab_reset_a.h"
echo "export e2e: all checks passed"
