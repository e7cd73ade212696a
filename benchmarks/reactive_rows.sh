#!/usr/bin/env bash
# The remaining rows of the headline table in the reactive world (benchmarks/traffic_modes.sh makes the
# Expert, IDM, SUMO driver, GAIL, HAIL and SHAIL 2M rows under both traffic modes): BC, SHAIL (smooth),
# SHAIL (constant) and the SHAIL ablations, from the committed policies in docs/runs.
#
#   bash benchmarks/reactive_rows.sh [JOBS]        # JOBS evaluations at once (default 2)
#
# Evaluations go to runs/modes/reactive/ (kept when done); the expert episodes come from
# traffic_modes.sh's runs/modes/reactive/eval_{A,B}_expert.
set -euo pipefail
JOBS=${1:-2}
BIN=${BIN:-.venv/bin/shail-sumo}
OUT=runs/modes/reactive
jobs_file=$(mktemp)
trap 'rm -f "$jobs_file"' EXIT
for e in A B; do
  for run in bc shail_smooth; do
    for s in 1 2 3 4 5; do
      echo "$BIN evaluate --experiment $e --run docs/runs/${run}_${e}_$s --scenario out/FT --expert-from $OUT/eval_${e}_expert --out $OUT/eval_${e}_${run}_$s" >> "$jobs_file"
    done
  done
done
for run in shail_constant shail_smooth_noet shail_smooth_notail shail_smooth_reference; do
  for s in 1 2 3; do
    echo "$BIN evaluate --experiment A --run docs/runs/${run}_A_$s --scenario out/FT --expert-from $OUT/eval_A_expert --out $OUT/eval_A_${run}_$s" >> "$jobs_file"
  done
done
(grep -v -F -f <(for d in "$OUT"/*; do [ -f "$d/summary.json" ] && echo "--out $d"; done; echo "@@none@@") "$jobs_file" || true) |
  xargs -P "$JOBS" -I{} sh -c '{} > /dev/null 2>&1 && echo "done: {}" | sed "s/.*--out /done: /" || echo "FAILED: {}"'
