# Sourced by benchmarks/traffic_modes.sh and benchmarks/sumo_traffic_table.sh: the evaluate command lines
# of the IDM, the SUMO driver and the committed runs (5 seeds each) of one experiment on FT.
#
#   model_evals EXPERIMENT DIR "TRAFFIC OPTIONS" RUN...   # one line per evaluation, into DIR/eval_*
model_evals() {
  local e=$1 dir=$2 traffic=$3
  shift 3
  local from="--expert-from $dir/eval_${e}_expert"
  for m in idm sumo; do
    echo "$BIN evaluate --experiment $e --model $m --scenario out/FT $traffic $from --out $dir/eval_${e}_$m"
  done
  for run in "$@"; do
    for s in 1 2 3 4 5; do
      echo "$BIN evaluate --experiment $e --run docs/runs/${run}_${e}_$s --scenario out/FT $traffic $from --out $dir/eval_${e}_${run}_$s"
    done
  done
}
