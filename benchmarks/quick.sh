#!/usr/bin/env bash
# The quick benchmarks (make bench): each on the embedded synthetic scene (sumo_nets/SYN_Roundabout), no
# dataset needed, a few minutes in all on two cores. Their JSON goes to OUT (default bench_out/), never over
# the committed results in benchmarks/results/, which are measured on the shared scenes (benchmarks/README.md
# gives each one's command).
#
#   bash benchmarks/quick.sh [OUT]
set -euo pipefail
OUT=${1:-bench_out}
PY=${PY:-.venv/bin/python}
SCN=sumo_nets/SYN_Roundabout
mkdir -p "$OUT"
step() { printf '\n== %s\n' "$1"; }

step "speed: bare replay vs the env, replay and reactive traffic (benchmarks/speed.py)"
"$PY" benchmarks/speed.py --scenario "$SCN" --steps 4000 --warmup 500 --repeat 1 --soak 0 --json "$OUT/speed.json"
step "placement cost of moveToXY (benchmarks/placement_cost.py)"
"$PY" benchmarks/placement_cost.py --scenario "$SCN" --steps 4000 --repeat 1 --json "$OUT/placement_cost.json"
step "render: milliseconds per rgb_array frame (benchmarks/render_speed.py)"
"$PY" benchmarks/render_speed.py --scenario "$SCN" --steps 300 --json "$OUT/render_speed.json"
step "SHAIL's safety layer: cost per decision and the oracle selector (benchmarks/safety_layer.py)"
"$PY" benchmarks/safety_layer.py --scenario "$SCN" --recordings 0 --max-egos 10 --json "$OUT/safety_layer.json"
step "lane lengths against lane shapes (benchmarks/lane_lengths.py)"
"$PY" benchmarks/lane_lengths.py "$SCN"/*.net.xml
step "fidelity of the hand-made defect maps (benchmarks/defect_maps.py)"
"$PY" benchmarks/defect_maps.py --work "$OUT/defect_maps" --json "$OUT/defect_maps.json"
printf '\nresults in %s/\n' "$OUT"
