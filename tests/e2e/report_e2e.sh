#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `resetlab report` with no display server at all (DISPLAY, WAYLAND_DISPLAY and
# QT_QPA_PLATFORM unset). Checks the PDF (page count from pdfinfo against the command's own
# message), the --paper reproduction (every figure of the paper by its caption), the PNG summary
# page, the folder output, and the exit codes for bad output paths and for a design that cannot
# be computed. Usage: report_e2e.sh RESETLAB_BINARY GOLDEN_DATA_DIR
set -euo pipefail

bin=$1
golden=$2
for t in pdfinfo pdftotext; do
  command -v "$t" > /dev/null || { echo "SKIP: $t (poppler-utils) is not installed"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset DISPLAY WAYLAND_DISPLAY QT_QPA_PLATFORM
export XDG_RUNTIME_DIR="$work/runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"

fail() { echo "FAIL: $*" >&2; exit 1; }
pages_of() { pdfinfo "$1" | awk '/^Pages:/ {print $2}'; }

# 1. The built-in paper design as a PDF.
"$bin" report -o "$work/plain.pdf" > "$work/plain.txt" || fail "report -o plain.pdf exited $?"
head -c 5 "$work/plain.pdf" | grep -q '%PDF-' || fail "plain.pdf is not a PDF"
plain=$(pages_of "$work/plain.pdf")
said=$(sed -n 's/.*(\([0-9][0-9]*\) pages.*/\1/p' "$work/plain.txt")
[ "$plain" = "$said" ] || fail "pdfinfo counts $plain pages, the command said '$said'"
[ "$plain" -ge 4 ] || fail "only $plain pages"
pdftotext -enc UTF-8 "$work/plain.pdf" - | tr -s ' \n' '  ' > "$work/plain.pdf.txt"
grep -q 'fitted stand-in' "$work/plain.pdf.txt" || fail "the plant is not labelled a fitted stand-in"
grep -q 'cannot certify' "$work/plain.pdf.txt" || fail "the H_β limitation is not stated"

# 2. --paper on the golden design file: every data figure of the paper, and Table 1.
start=$(date +%s.%N)
"$bin" report "$golden/paper_design.json" -o "$work/paper.pdf" --paper > "$work/paper.txt" || fail "report --paper exited $?"
end=$(date +%s.%N)
echo "report --paper wall time: $(awk "BEGIN { printf \"%.2f\", $end - $start }") s ($(cat "$work/paper.txt"))"
paper=$(pages_of "$work/paper.pdf")
[ "$paper" -ge $((plain + 9)) ] || fail "--paper has $paper pages, expected at least $((plain + 9)) (18 more figures)"
pdftotext -enc UTF-8 "$work/paper.pdf" - | tr -s ' \n' '  ' > "$work/paper.pdf.txt"
for id in 2 3 4 5a 5b 6a 6b 7a 7b 8b 9a 9b 10a 10b 12a 12b 13a 13b; do
  grep -q "Paper Fig\. $id\." "$work/paper.pdf.txt" || fail "--paper lacks Fig. $id"
done
grep -q 'Table 1 of the paper' "$work/paper.pdf.txt" || fail "--paper lacks Table 1"

# 3. The summary page as a PNG: A4 at 192 dpi.
"$bin" report -o "$work/summary.png" > /dev/null || fail "report -o summary.png exited $?"
file "$work/summary.png" | grep -q 'PNG image data, 1587 x 2245' || fail "summary.png: $(file "$work/summary.png")"

# 4. A folder: one PNG per figure and report.pdf, nothing else (no temporary files).
"$bin" report "$golden/paper_design.json" -o "$work/folder" > /dev/null || fail "report -o folder exited $?"
expected="harmonics_reset_a.png
harmonics_reset_b.png
landscape_reset_a_phase_margin.png
landscape_reset_a_tracking_rms.png
noise.png
open_loop_bode.png
report.pdf
reset_element_df.png
sensitivity.png
stage.png
structure_pid.png
structure_reset_a.png
structure_reset_b.png
tracking.png"
actual=$(ls -A "$work/folder" | sort)
[ "$actual" = "$expected" ] || fail "folder holds: $actual"
for f in "$work"/folder/*.png; do
  file "$f" | grep -q 'PNG image data' || fail "$f is not a PNG"
done

# 5. Exit codes: bad output or design file → 2, nothing written; a design that cannot be computed
#    → 3, with the report written and saying why.
set +e
"$bin" report -o "$work/no/such/dir/r.pdf" 2> "$work/err.txt"; code=$?
[ $code -eq 2 ] || fail "missing output folder: exit $code, expected 2"
[ ! -e "$work/no" ] || fail "a missing output folder was created"
grep -q 'does not exist' "$work/err.txt" || fail "unclear message: $(cat "$work/err.txt")"
"$bin" report "$work/missing.json" -o "$work/m.pdf" 2> /dev/null; code=$?
[ $code -eq 2 ] || fail "missing design file: exit $code, expected 2"
[ ! -e "$work/m.pdf" ] || fail "a report was written for a missing design"
"$bin" report "$golden/paper_design.json" "$golden/paper_design.json" -o "$work/r.pdf" 2> /dev/null; code=$?
[ $code -eq 2 ] || fail "bad usage: exit $code, expected 2"
"$bin" report 2> /dev/null; code=$?
[ $code -eq 2 ] || fail "no -o: exit $code, expected 2"
"$bin" report "$golden/unreachable_design.json" -o "$work/bad.pdf" > /dev/null 2> "$work/bad.txt"; code=$?
set -e
[ $code -eq 3 ] || fail "unreachable phase margin: exit $code, expected 3"
head -c 5 "$work/bad.pdf" | grep -q '%PDF-' || fail "no report for the design that cannot be computed"
pdftotext -enc UTF-8 "$work/bad.pdf" - | tr -s ' \n' '  ' | grep -q 'could not be computed' || fail "the report does not say what failed"

echo "report e2e: all checks passed (plain $plain pages, --paper $paper pages)"
