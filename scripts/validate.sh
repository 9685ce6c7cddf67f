#!/usr/bin/env bash
# The validation study (docs/validation.md), every number from the project's own code:
#  1. in-sample fits of every model on both Herzog & Leonard files -> config/parameter_sets/fitted/
#  2. leave-one-speed-out: fit on 3 mm/s, score on 27 mm/s, and the reverse, also with the
#     strength calibrated to the scored file's isometric trials; and each of those fits
#     scored on its own file (one session in-sample) -> docs/validation/loso/
#  3. scores (JSON) and measured-vs-simulated trace plots of the in-sample fits -> docs/validation/
#  4. the series-titin model fitted jointly to the ramps and Kirsch 1994 Fig. 12 (WFM_VALIDATE_JOINT=0 skips)
# Takes about 13 min on 2 cores: 8 for the twelve models below, three fits and seven
# scorings each, and 5 for the three joint fits at the end; a second run
# reproduces the committed fitted sets and scores exactly.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/env.sh
data_dir=data/herzog_leonard_2002
slow=$data_dir/dataHerzogLeonard2002Figure7A.csv   # 3 mm/s
fast=$data_dir/dataHerzogLeonard2002Figure7C.csv   # 27 mm/s
default_start=config/parameter_sets/herzog_leonard2002_cat_soleus.yaml
out=docs/validation
mkdir -p "$out/loso" "$out/traces"
# The recordings-alone ceiling of the held-out scores: each file predicted by the other
# file's traces of the same trials (`wfm baseline`).
.venv/bin/wfm baseline --data "$fast" --from "$slow" --json > "$out/loso/recordings-alone_on-27mm_s.json"
.venv/bin/wfm baseline --data "$slow" --from "$fast" --json > "$out/loso/recordings-alone_on-3mm_s.json"
# model:topology[:control]. A control or candidate is fitted from a variant of the
# starting set, kept beside the results (`wfm control-start`): `damper`, the WFM with
# the paper's CE law; `no-titin`, the WFM with titin switched off; any other, that hold
# mechanism (options.wfm_hold_mechanism, docs/models.md) with its parameters fitted;
# `pevk_binding`, the series-titin model's variant (options.series_titin_variant).
for spec in ${WFM_VALIDATE_MODELS:-wfm-exp:parallel wfm-linear:parallel wfm-exp:literal wfm-exp:parallel:damper \
    wfm-linear:parallel:no-titin series-titin: series-titin::pevk_binding hill: wfm-exp:parallel:titin_slip wfm-exp:parallel:titin_activation \
    wfm-exp:parallel:ce_memory wfm-exp:parallel:nonuniformity}; do
  IFS=: read -r model topology control <<< "$spec"
  name=$model${topology:+_$topology}${control:+_$control}
  topo_args=(); [[ -n $topology ]] && topo_args=(--topology "$topology")
  start=$default_start
  if [[ -n $control ]]; then
    start=$out/start_$control.yaml
    case $control in
      no-titin) variant=(--titin-off) ;;
      damper|force_velocity) variant=(--ce-law "$control") ;;
      pevk_binding) variant=(--series-titin-variant "$control") ;;
      *) variant=(--hold-mechanism "$control") ;;
    esac
    .venv/bin/wfm control-start "$default_start" "$start" "${variant[@]}"
  fi
  echo "[validate] $name: in-sample fit on both speeds"
  .venv/bin/wfm fit --model "$model" "${topo_args[@]}" --params "$start" --data "$slow" "$fast" \
    --out "config/parameter_sets/fitted/$name.yaml"
  .venv/bin/wfm evaluate --model "$model" --params "config/parameter_sets/fitted/$name.yaml" \
    --data "$slow" "$fast" --json --plot "$out/traces/$name" > "$out/in-sample_$name.json"
  for direction in 3:27 27:3; do
    fit_speed=${direction%%:*}; score_speed=${direction#*:}
    if [[ $fit_speed == 3 ]]; then fit_file=$slow; score_file=$fast; else fit_file=$fast; score_file=$slow; fi
    set_file=$out/loso/${name}_fit-${fit_speed}mm_s.yaml
    echo "[validate] $name: fit on $fit_speed mm/s, score on $score_speed mm/s"
    .venv/bin/wfm fit --model "$model" "${topo_args[@]}" --params "$start" --data "$fit_file" --out "$set_file"
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$score_file" --json \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${score_speed}mm_s.json"
    # The same, with the muscle's strength first refitted to the scored file's isometric
    # trials (its session); and the fitted set scored on the file it was fitted to.
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$score_file" --json --calibrate-strength \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${score_speed}mm_s_calibrated.json"
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$fit_file" --json \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${fit_speed}mm_s.json"
  done
done
# The series-titin model fitted jointly to both files and Kirsch et al. 1994 Fig. 12 (K
# and B at 1-11 N: wfm_core.fitting), variant:weight: as written and with PEVK binding
# at weight 1, and with PEVK binding at weight 4; in-sample, beside its ramp-only fits
# above. 1.5-2.5 min each.
if [[ ${WFM_VALIDATE_JOINT:-1} != 0 ]]; then
  for joint in as_written:1 pevk_binding:1 pevk_binding:4; do
    IFS=: read -r variant weight <<< "$joint"
    if [[ $variant == as_written ]]; then name=series-titin_impedance; start=$default_start
    else
      name=series-titin_${variant}_impedance; start=$out/start_$variant.yaml
      .venv/bin/wfm control-start "$default_start" "$start" --series-titin-variant "$variant"
    fi
    [[ $weight != 1 ]] && name=${name}_w$weight
    echo "[validate] $name: in-sample fit on both speeds and Kirsch 1994 Fig. 12, weight $weight"
    .venv/bin/wfm fit --model series-titin --params "$start" --data "$slow" "$fast" \
      --impedance-targets data/kirsch_1994 --impedance-weight "$weight" --out "config/parameter_sets/fitted/$name.yaml"
    .venv/bin/wfm evaluate --model series-titin --params "config/parameter_sets/fitted/$name.yaml" \
      --data "$slow" "$fast" --json > "$out/in-sample_$name.json"
  done
fi
echo "[validate] done: config/parameter_sets/fitted/, $out/"
