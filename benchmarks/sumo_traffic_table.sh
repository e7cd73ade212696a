#!/usr/bin/env bash
# The results table in SUMO-driven traffic (--traffic sumo), from the committed policies in docs/runs (no
# retraining): Expert, IDM, SUMO driver, GAIL, HAIL (smooth), SHAIL (smooth, 2M), experiments A (FT 000) and
# B (FT 004), 5 seeds each, beside the same rows in pure replay and the reactive world
# (benchmarks/traffic_modes.sh); and SHAIL 2M (with the Expert) at 1.5 and 2 times the recorded demand
# (--traffic-scale, runs/modes/sumo_x1.5/, runs/modes/sumo_x2/).
#
#   bash benchmarks/sumo_traffic_table.sh [JOBS]        # JOBS evaluations at once (default 2)
#
# Needs the converted scene out/FT (shail-sumo convert-scenario). Evaluations go to runs/modes/sumo/; the
# table of all three modes (Markdown; the replay and reactive rows from docs/results_traffic_modes.json) to
# runs/modes/table_sumo.md and its JSON to docs/results_sumo_traffic.json. Evaluations already done (their
# summary.json exists) are kept.
set -euo pipefail
JOBS=${1:-2}
BIN=${BIN:-.venv/bin/shail-sumo}
OUT=runs/modes
jobs_file=$(mktemp)
trap 'rm -f "$jobs_file"' EXIT
. "$(dirname "$0")/model_evals.sh"
for e in A B; do
  [ -f $OUT/sumo/eval_${e}_expert/summary.json ] || \
    $BIN evaluate --experiment $e --model expert --scenario out/FT --traffic sumo --out $OUT/sumo/eval_${e}_expert > /dev/null
  model_evals $e $OUT/sumo "--traffic sumo" shail_smooth2M gail hail_smooth >> "$jobs_file"
done
for f in 1.5 2; do  # SHAIL 2M in denser traffic than recorded
  for e in A B; do
    [ -f $OUT/sumo_x$f/eval_${e}_expert/summary.json ] || $BIN evaluate --experiment $e --model expert --scenario out/FT \
      --traffic sumo --traffic-scale $f --out $OUT/sumo_x$f/eval_${e}_expert > /dev/null
    for s in 1 2 3 4 5; do
      echo "$BIN evaluate --experiment $e --run docs/runs/shail_smooth2M_${e}_$s --scenario out/FT --traffic sumo --traffic-scale $f --expert-from $OUT/sumo_x$f/eval_${e}_expert --out $OUT/sumo_x$f/eval_${e}_shail_smooth2M_$s" >> "$jobs_file"
    done
  done
done
(grep -v -F -f <(for d in "$OUT"/sumo*/*; do [ -f "$d/summary.json" ] && echo "--out $d"; done; echo "@@none@@") "$jobs_file" || true) |
  xargs -P "$JOBS" -I{} sh -c '{} > /dev/null 2>&1 && echo "done: {}" | sed "s/.*--out /done: /" || echo "FAILED: {}"'
$BIN table $OUT/sumo/eval_* $OUT/sumo_x*/eval_* --merge docs/results_traffic_modes.json --json docs/results_sumo_traffic.json > $OUT/table_sumo.md
cat $OUT/table_sumo.md
