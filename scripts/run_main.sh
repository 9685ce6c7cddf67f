#!/usr/bin/env bash
# Set up (if needed) and run the main job: replay the Herzog & Leonard (2002) Fig. 7
# trials through every fitted model (offline, through the wfm_core driver, for now) and
# score each against the measurements: R^2 per window and force enhancement, with plots.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/env.sh
data_dir=${WFM_SHARED_DATA:-../shared/data}/herzog_leonard_2002
data=("$data_dir/dataHerzogLeonard2002Figure7A.csv" "$data_dir/dataHerzogLeonard2002Figure7C.csv")
out=runs/main
mkdir -p "$out"
for fitted in config/parameter_sets/fitted/*.yaml; do
  name=$(basename "$fitted" .yaml)
  model=${name%%_*}
  echo "[main] $name: replay of the Herzog & Leonard trials, scored against the measurements"
  .venv/bin/wfm evaluate --model "$model" --params "$fitted" --data "${data[@]}" --plot "$out/$name" \
    | tee "$out/$name.txt"
done
echo "[main] tables and plots in $out/"
