#!/usr/bin/env bash
# The generalisation rows in the reactive world, from the committed policies in docs/runs (no retraining):
# experiment C (trained on FT and EP 000-003, tested on recording 004 of each scene) for the Expert, IDM,
# the SUMO driver, BC, GAIL, HAIL (smooth) and SHAIL (smooth, 2M), 5 seeds each; and the zero-shot test of
# B's BC, GAIL and HAIL runs on EP 000-004 (SHAIL 2M's is made by benchmarks/traffic_modes.sh).
#
#   bash benchmarks/reactive_generalisation.sh [JOBS]        # JOBS evaluations at once (default 2)
#
# Needs out/FT and out/EP (shail-sumo convert-scenario). Evaluations go to runs/modes/reactive/ (kept when
# done: their summary.json exists); the table to runs/modes/generalisation.md and
# docs/results_generalisation.json, its figure to docs/figures/results_generalisation.png.
set -euo pipefail
JOBS=${1:-2}
BIN=${BIN:-.venv/bin/shail-sumo}
OUT=runs/modes/reactive
experts_file=$(mktemp)
jobs_file=$(mktemp)
trap 'rm -f "$experts_file" "$jobs_file"' EXIT
for sc in FT EP; do
  echo "$BIN evaluate --experiment C --model expert --scenario out/$sc --out $OUT/C_${sc}_expert" >> "$experts_file"
done
echo "$BIN evaluate --experiment B --model expert --scenario out/EP --recordings 0-4 --out $OUT/zs_EP_expert" >> "$experts_file"
for sc in FT EP; do
  from="--expert-from $OUT/C_${sc}_expert"
  for m in idm sumo; do
    echo "$BIN evaluate --experiment C --model $m --scenario out/$sc $from --out $OUT/C_${sc}_$m" >> "$jobs_file"
  done
  for run in bc gail hail_smooth shail_smooth2M; do
    for s in 1 2 3 4 5; do
      echo "$BIN evaluate --experiment C --run docs/runs/${run}_C_$s --scenario out/$sc $from --out $OUT/C_${sc}_${run}_$s" >> "$jobs_file"
    done
  done
done
for run in bc gail hail_smooth; do  # the zero-shot tests last: the longest evaluations
  for s in 1 2 3 4 5; do
    echo "$BIN evaluate --experiment B --run docs/runs/${run}_B_$s --scenario out/EP --recordings 0-4 --expert-from $OUT/zs_EP_expert --out $OUT/zs_EP_${run}_$s" >> "$jobs_file"
  done
done
run_all() {  # every line of $1 whose --out has no summary.json yet, $JOBS at once
  (grep -v -F -f <(for d in "$OUT"/*; do [ -f "$d/summary.json" ] && echo "--out $d"; done; echo "@@none@@") "$1" || true) |
    xargs -P "$JOBS" -I{} sh -c '{} > /dev/null 2>&1 && echo "done: {}" | sed "s/.*--out /done: /" || echo "FAILED: {}"'
}
run_all "$experts_file"
run_all "$jobs_file"
$BIN table $OUT/C_* $OUT/zs_* --json docs/results_generalisation.json --figure docs/figures/results_generalisation.png \
  > runs/modes/generalisation.md
cat runs/modes/generalisation.md
