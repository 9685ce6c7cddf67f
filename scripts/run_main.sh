#!/usr/bin/env bash
# Set up (if needed) and run the main job: the Herzog & Leonard (2002) Fig. 7 trials on
# every model (offline replay through the wfm_core driver for now), with CSVs and plots.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/env.sh
out=runs/main
mkdir -p "$out"
params=config/parameter_sets/herzog_leonard2002_cat_soleus.yaml
protocol=config/protocols/herzog_leonard_2002_fig7.yaml
for model in wfm-exp wfm-linear series-titin hill; do
  echo "[main] $model on $(basename "$protocol")"
  .venv/bin/wfm simulate --model "$model" --params "$params" --protocol "$protocol" \
    --out "$out/$model.csv" --plot "$out/$model.png"
done
echo "[main] results in $out/"
