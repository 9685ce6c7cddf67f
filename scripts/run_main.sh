#!/usr/bin/env bash
# Set up (if needed) and run the main job: replay the Herzog & Leonard (2002) Fig. 7
# trials through the ROS nodes (muscle_node with the product's default, the validation
# study's choice: wfm-linear, CE stretch memory, slow titin pool, a stiffening tendon
# with a damper across it in series with a Kelvin-Voigt element, fitted to the ramps
# (its two sessions as sessions) and Kirsch 1994 Fig. 12 together;
# ramp_protocol_node driving /clock, bag_recorder), record
# them to a bag in bags/, and score the bag against the measurements (wfm bag-eval).
# Then replay LeMoyne et al. (2014) Table I (six speeds; no measured data exist for
# it) and print its forces.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/env.sh
data_dir=data/herzog_leonard_2002
data=("$data_dir/dataHerzogLeonard2002Figure7A.csv" "$data_dir/dataHerzogLeonard2002Figure7C.csv")
stamp=$(date +%Y%m%d-%H%M%S)
out=runs/main/$stamp
mkdir -p "$out"

hl_bag=bags/hl2002_fig7_wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2_$stamp
echo "[main] 1/2: Herzog & Leonard 2002 Fig. 7 through ROS -> $hl_bag (about 10 s)"
wfm_isolated .venv/bin/python -m wfm_ros.replay --model wfm-linear \
  --params parameter_sets/fitted/wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2.yaml \
  --protocol protocols/herzog_leonard_2002_fig7.yaml --bag "$hl_bag" --log "$out/replay_hl.log"
.venv/bin/wfm bag-info "$hl_bag"
echo "[main] scored from the bag against the measurements:"
.venv/bin/wfm bag-eval "$hl_bag" --data "${data[@]}" --plot "$out/hl2002" | tee "$out/hl2002_scores.txt"

lm_bag=bags/lemoyne2014_table1_wfm-exp_literal_$stamp
echo "[main] 2/2: LeMoyne 2014 Table I (mouse soleus, literal WFM) through ROS -> $lm_bag"
echo "[main] no measured data exist for this protocol: simulated forces only"
wfm_isolated .venv/bin/python -m wfm_ros.replay --model wfm-exp \
  --params parameter_sets/lemoyne2014_mouse_soleus.yaml \
  --protocol protocols/lemoyne2014_table1.yaml --bag "$lm_bag" --log "$out/replay_lm.log"
.venv/bin/wfm bag-info "$lm_bag" --forces | tee "$out/lemoyne2014_forces.txt"
echo "[main] bags: $hl_bag $lm_bag; tables and plots in $out/"
