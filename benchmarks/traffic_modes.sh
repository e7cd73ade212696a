#!/usr/bin/env bash
# The results table under both traffic modes (pure replay / the reactive world), from the committed
# policies in docs/runs (no retraining): Expert, IDM, SUMO driver, GAIL, HAIL (smooth), SHAIL (smooth, 2M),
# experiments A (FT 000) and B (FT 004), 5 seeds each; and SHAIL 2M B's zero-shot test on EP 000-004.
#
#   bash benchmarks/traffic_modes.sh [JOBS]        # JOBS evaluations at once (default 2)
#
# Needs the converted scenes out/FT and out/EP (shail-sumo convert-scenario). Evaluations go to
# runs/modes/{replay,reactive}/, the table (Markdown, both modes side by side) to runs/modes/table.md, its
# JSON to docs/results_traffic_modes.json and its figure to docs/figures/traffic_modes.png. Evaluations
# already done (their summary.json exists) are kept.
set -euo pipefail
JOBS=${1:-2}
BIN=${BIN:-.venv/bin/shail-sumo}
OUT=runs/modes
jobs_file=$(mktemp)
experts_file=$(mktemp)
trap 'rm -f "$jobs_file" "$experts_file"' EXIT
for mode in replay reactive; do
  for e in A B; do
    echo "$BIN evaluate --experiment $e --model expert --scenario out/FT --traffic $mode --out $OUT/$mode/eval_${e}_expert" >> "$experts_file"
  done
  echo "$BIN evaluate --experiment B --model expert --scenario out/EP --recordings 0-4 --traffic $mode --out $OUT/$mode/zs_EP_expert" >> "$experts_file"
done
. "$(dirname "$0")/model_evals.sh"
for mode in replay reactive; do
  for e in A B; do
    model_evals $e $OUT/$mode "--traffic $mode" gail hail_smooth shail_smooth2M >> "$jobs_file"
  done
done
for mode in replay reactive; do  # the zero-shot test last: the longest evaluations
  for s in 1 2 3 4 5; do
    echo "$BIN evaluate --experiment B --run docs/runs/shail_smooth2M_B_$s --scenario out/EP --recordings 0-4 --traffic $mode --expert-from $OUT/$mode/zs_EP_expert --out $OUT/$mode/zs_EP_shail_smooth2M_$s" >> "$jobs_file"
  done
done
run_all() {  # every line of $1 whose --out has no summary.json yet, $JOBS at once
  (grep -v -F -f <(for d in "$OUT"/*/*; do [ -f "$d/summary.json" ] && echo "--out $d"; done; echo "@@none@@") "$1" || true) |
    xargs -P "$JOBS" -I{} sh -c '{} > /dev/null 2>&1 && echo "done: {}" | sed "s/.*--out /done: /" || echo "FAILED: {}"'
}
run_all "$experts_file"
run_all "$jobs_file"
$BIN table $OUT/*/eval_* $OUT/*/zs_* --json docs/results_traffic_modes.json --figure docs/figures/traffic_modes.png \
  > $OUT/table.md
cat $OUT/table.md
