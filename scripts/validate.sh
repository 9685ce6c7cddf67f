#!/usr/bin/env bash
# The validation study (docs/validation.md), every number from the project's own code:
#  1. in-sample fits of every model and candidate on both Herzog & Leonard files
#     -> config/parameter_sets/fitted/
#  2. leave-one-speed-out (extrapolation, 9x in speed): fit on 3 mm/s, score on 27 mm/s,
#     and the reverse, also with the strength calibrated to the scored file's isometric
#     trials, and on the fit's own session -> docs/validation/loso/
#  3. leave-one-amplitude-out (interpolation): fit on every trial but the 6 mm stretches
#     of both sessions, score those, as fitted and strength calibrated -> docs/validation/loao/
#  4. the recordings-alone ceilings beside them: the other session's traces (across
#     speeds, as they are and strength calibrated) and the same session's 3 and 9 mm
#     stretches interpolated to 6 mm (`wfm baseline`)
#  5. scores (JSON) and measured-vs-simulated trace plots of the in-sample fits -> docs/validation/,
#     and every table from them -> docs/validation/tables.md
#  6. the series-titin model fitted jointly to the ramps and Kirsch 1994 Fig. 12 (WFM_VALIDATE_JOINT=0 skips);
#     the WFM's joint fits are candidates of step 1 (a spec's sixth field)
#  7. studies of the fitted sets (WFM_VALIDATE_STUDIES=0 skips): the 30 s hold prediction,
#     the sensitivity sweeps, impedance against amplitude, and the bootstrap of the chosen
#     set's form (the product's default, docs/validation.md "The choice of model")
# WFM_VALIDATE_MODELS="spec ..." fits only those (an empty value: none);
# WFM_VALIDATE_REFIT=0 WFM_VALIDATE_STUDIES=0 scores the committed fits again.
# Every fit is `wfm fit`'s default: 16 starts (the set's own values, then a Latin
# hypercube over the bounds) each run to scipy's stopping rule, on a LocalCluster of
# WFM_VALIDATE_WORKERS (default 2) workers; each fitted set records how it converged.
# Takes about 6 h on 2 cores (docs/validation.md: the parts' times). One-thread
# BLAS everywhere, so a second run on the same machine reproduces every committed file.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/env.sh
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
began=$(date +%s)
workers=${WFM_VALIDATE_WORKERS:-2}
data_dir=data/herzog_leonard_2002
slow=$data_dir/dataHerzogLeonard2002Figure7A.csv   # 3 mm/s
fast=$data_dir/dataHerzogLeonard2002Figure7C.csv   # 27 mm/s
default_start=config/parameter_sets/herzog_leonard2002_cat_soleus.yaml
out=docs/validation
left_out=6   # mm: the stretch amplitude the interpolation check leaves out (3 -> 9 mm)
mkdir -p "$out/loso" "$out/loao" "$out/traces"
# WFM_VALIDATE_REFIT=0 keeps the committed fitted sets and scores them again, for a
# change to the scores alone (about 6 min here): `fit` then only checks its --out exists.
fit() {
  if [[ ${WFM_VALIDATE_REFIT:-1} != 0 ]]; then .venv/bin/wfm fit --workers "$workers" "$@"; return; fi
  local args=("$@") i
  for ((i = 0; i < ${#args[@]}; i++)); do
    if [[ ${args[i]} == --out ]]; then
      [[ -f ${args[i + 1]} ]] || { echo "[validate] WFM_VALIDATE_REFIT=0: no ${args[i + 1]} to score" >&2; exit 1; }
    fi
  done
}
plots=1; [[ ${WFM_VALIDATE_REFIT:-1} == 0 ]] && plots=0  # the traces of unchanged fits are unchanged

# The recordings-alone ceilings (`wfm baseline`): each file predicted by the other
# file's traces of the same trials (a speed nine times different: extrapolation, so
# --across-speeds), as they are and with the two sessions' strength ratio applied; and
# each file's 6 mm stretches from its own 3 and 9 mm stretches.
for direction in 27:3 3:27; do
  scored_speed=${direction%%:*}
  if [[ $scored_speed == 27 ]]; then scored=$fast; other=$slow; else scored=$slow; other=$fast; fi
  .venv/bin/wfm baseline --data "$scored" --from "$other" --across-speeds --json \
    > "$out/loso/recordings-alone_on-${scored_speed}mm_s.json"
  .venv/bin/wfm baseline --data "$scored" --from "$other" --across-speeds --calibrate-strength --json \
    > "$out/loso/recordings-alone_on-${scored_speed}mm_s_calibrated.json"
done
.venv/bin/wfm baseline --data "$slow" "$fast" --interpolate-stretch "$left_out" --json \
  > "$out/loao/recordings-alone_on-${left_out}mm.json"

# The starting set of a fit of the loop below (in-sample, a speed in mm/s, or loao): the
# candidate's start, or for a joint fit its ramp-only fit of the same data.
start_of() {
  if [[ -z $ramps_only ]]; then echo "$start"; return; fi
  case $1 in
    in-sample) echo "config/parameter_sets/fitted/$ramps_only.yaml" ;;
    loao) echo "$out/loao/${ramps_only}_without-${left_out}mm.yaml" ;;
    *) echo "$out/loso/${ramps_only}_fit-${1}mm_s.yaml" ;;
  esac
}

# model:topology[:control]. A control or candidate is fitted from a variant of the
# starting set, kept beside the results (`wfm control-start`): `damper`, the WFM with
# the paper's CE law; `no-titin`, the WFM with titin switched off; `pevk_binding`, the
# series-titin model's variant (options.series_titin_variant); any other, that hold
# mechanism, or several joined by '+' (options.wfm_hold_mechanism, docs/models.md),
# with its parameters fitted; a last '+tendon' makes the series element a tendon, a
# last '+stiffening_tendon' one that stiffens with its force, '+viscoelastic_tendon' that
# one in series with a Kelvin-Voigt element, '+damped_viscoelastic_tendon' the same with
# a damper across the stiffening tendon (options.wfm_series_element).
# A '+' is spelt '_and_' in file names.
for spec in ${WFM_VALIDATE_MODELS-wfm-exp:parallel wfm-linear:parallel wfm-exp:literal wfm-exp:parallel:damper \
    wfm-linear:parallel:no-titin series-titin: series-titin::pevk_binding hill: \
    wfm-exp:parallel:titin_slip wfm-exp:parallel:titin_activation wfm-exp:parallel:ce_memory \
    wfm-exp:parallel:nonuniformity wfm-linear:parallel:ce_memory wfm-linear:parallel:nonuniformity \
    wfm-exp:parallel:ce_memory+nonuniformity wfm-linear:parallel:ce_memory+nonuniformity \
    wfm-exp:parallel:ce_memory+titin_slip wfm-linear:parallel:titin_slow_pool \
    wfm-linear:parallel:ce_memory+titin_slow_pool wfm-linear:parallel:ce_memory+titin_slow_pool+tendon \
    wfm-linear:parallel:ce_memory+shared_capacity+tendon wfm-linear:parallel:ce_memory+titin_slow_pool+titin_winding+tendon \
    wfm-linear:parallel:ce_memory+titin_slow_pool+shared_capacity+titin_winding+tendon \
    wfm-linear:parallel:ce_memory+titin_slow_pool+tendon:per_session \
    wfm-linear:parallel:ce_memory+titin_slow_pool+tendon:measured_first series-titin::pevk_binding:measured_first \
    wfm-linear:parallel:ce_memory+titin_slow_pool+stiffening_tendon:per_session \
    wfm-linear:parallel:ce_memory+titin_slow_pool+viscoelastic_tendon:per_session \
    wfm-linear:parallel:ce_memory+titin_slow_pool+damped_viscoelastic_tendon:per_session \
    wfm-linear:parallel:ce_memory+titin_slow_pool+damped_viscoelastic_tendon:per_session:fv_curvature \
    wfm-linear:parallel:ce_memory+titin_slow_pool+damped_viscoelastic_tendon:per_session:fv_curvature:2}; do
  # A fourth field `per_session`: the sessions fitted as sessions (`fit --per-session`:
  # strength and activation dynamics once per file, the mechanism shared), and a scored
  # session calibrated on all three (`evaluate --calibrate-session`). `measured_first`:
  # the same, with what the isometric and passive trials decide fitted to them alone
  # first and held while the stretches decide the rest (`fit --measured-first`). A fifth
  # field: parameters the starting set holds, fitted too, joined by ','
  # (`control-start --free`, wfm_core.validation.FREEABLE). A sixth: a weight, the
  # same candidate fitted jointly to the ramps and Kirsch 1994 Fig. 12 (`fit
  # --impedance-targets`, K and B at 1-11 N), each of its four fits from the ramp-only
  # fit of the same data (fitted before it: its first start) and 15 Latin-hypercube starts.
  IFS=: read -r model topology control pipeline free weight <<< "$spec"
  label=${control//+/_and_}${free:+_fitted_${free//,/_and_}}
  name=$model${topology:+_$topology}${control:+_${control//+/_and_}}${pipeline:+_$pipeline}${free:+_fitted_${free//,/_and_}}
  ramps_only=""; joint=()
  if [[ -n $weight ]]; then
    ramps_only=$name; name=${name}_impedance; [[ $weight != 1 ]] && name=${name}_w$weight
    joint=(--impedance-targets data/kirsch_1994 --impedance-weight "$weight")
  fi
  sessions=(); calibrate=--calibrate-strength
  if [[ $pipeline == per_session ]]; then sessions=(--per-session); calibrate=--calibrate-session
  elif [[ $pipeline == measured_first ]]; then sessions=(--per-session --measured-first); calibrate=--calibrate-session
  elif [[ -n $pipeline ]]; then echo "[validate] $spec: unknown pipeline $pipeline" >&2; exit 1; fi
  topo_args=(); [[ -n $topology ]] && topo_args=(--topology "$topology")
  start=$default_start
  if [[ -n $control ]]; then
    start=$out/start_$label.yaml
    mechanisms=$control; variant=()
    if [[ $control == *+damped_viscoelastic_tendon ]]; then  # and a damper across the tendon (Kirsch's B / K)
      mechanisms=${control%+damped_viscoelastic_tendon}; variant=(--series-element damped_viscoelastic_tendon)
    elif [[ $control == *+viscoelastic_tendon ]]; then  # that tendon in series with a Kelvin-Voigt element
      mechanisms=${control%+viscoelastic_tendon}; variant=(--series-element viscoelastic_tendon)
    elif [[ $control == *+stiffening_tendon ]]; then  # a tendon that stiffens with its force (Kirsch's K)
      mechanisms=${control%+stiffening_tendon}; variant=(--series-element stiffening_tendon)
    elif [[ $control == *+tendon ]]; then  # the WFM's series element as a tendon, slack in compression
      mechanisms=${control%+tendon}; variant=(--series-element tendon)
    fi
    case $mechanisms in
      no-titin) variant+=(--titin-off) ;;
      damper|force_velocity) variant+=(--ce-law "$mechanisms") ;;
      pevk_binding) variant+=(--series-titin-variant "$mechanisms") ;;
      *) variant+=(--hold-mechanism "$mechanisms") ;;
    esac
    [[ -n $free ]] && variant+=(--free ${free//,/ })
    .venv/bin/wfm control-start "$default_start" "$start" "${variant[@]}"
  fi
  echo "[validate] $name: in-sample fit on both speeds"
  fit --model "$model" "${topo_args[@]}" --params "$(start_of in-sample)" --data "$slow" "$fast" "${sessions[@]}" \
    "${joint[@]}" --out "config/parameter_sets/fitted/$name.yaml"
  plot_args=(); [[ $plots == 1 ]] && plot_args=(--plot "$out/traces/$name")
  .venv/bin/wfm evaluate --model "$model" --params "config/parameter_sets/fitted/$name.yaml" \
    --data "$slow" "$fast" --json "${plot_args[@]}" > "$out/in-sample_$name.json"
  for direction in 3:27 27:3; do
    fit_speed=${direction%%:*}; score_speed=${direction#*:}
    if [[ $fit_speed == 3 ]]; then fit_file=$slow; score_file=$fast; else fit_file=$fast; score_file=$slow; fi
    set_file=$out/loso/${name}_fit-${fit_speed}mm_s.yaml
    echo "[validate] $name: fit on $fit_speed mm/s, score on $score_speed mm/s"
    fit --model "$model" "${topo_args[@]}" --params "$(start_of "$fit_speed")" --data "$fit_file" "${sessions[@]}" \
      "${joint[@]}" --out "$set_file"
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$score_file" --json \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${score_speed}mm_s.json"
    # The same, with the muscle's strength (and with per_session its activation dynamics)
    # first refitted to the scored file's isometric trials (its session); and the fitted
    # set scored on the file it was fitted to.
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$score_file" --json "$calibrate" \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${score_speed}mm_s_calibrated.json"
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$fit_file" --json \
      > "$out/loso/${name}_fit-${fit_speed}mm_s_on-${fit_speed}mm_s.json"
  done
  echo "[validate] $name: fit without the $left_out mm stretches, score them"
  set_file=$out/loao/${name}_without-${left_out}mm.yaml
  fit --model "$model" "${topo_args[@]}" --params "$(start_of loao)" --data "$slow" "$fast" --leave-out-stretch "$left_out" \
    "${sessions[@]}" "${joint[@]}" --out "$set_file"
  for calibration in "" "$calibrate"; do
    .venv/bin/wfm evaluate --model "$model" --params "$set_file" --data "$slow" "$fast" --score-stretch "$left_out" \
      --json $calibration > "$out/loao/${name}_without-${left_out}mm_on-${left_out}mm${calibration:+_calibrated}.json"
  done
done
# The series-titin model fitted jointly to both files and Kirsch et al. 1994 Fig. 12 (K
# and B at 1-11 N: wfm_core.fitting), variant:weight: as written at weight 1, and with
# PEVK binding at weight 4; in-sample, beside its ramp-only fits above. About 40 min
# each here: every residual of the joint objective simulates the perturbation at five
# forces for each parameter vector.
if [[ ${WFM_VALIDATE_JOINT:-1} != 0 ]]; then
  for joint in as_written:1 pevk_binding:4; do
    IFS=: read -r variant weight <<< "$joint"
    if [[ $variant == as_written ]]; then name=series-titin_impedance; start=$default_start
    else
      name=series-titin_${variant}_impedance; start=$out/start_$variant.yaml
      .venv/bin/wfm control-start "$default_start" "$start" --series-titin-variant "$variant"
    fi
    [[ $weight != 1 ]] && name=${name}_w$weight
    echo "[validate] $name: in-sample fit on both speeds and Kirsch 1994 Fig. 12, weight $weight"
    fit --model series-titin --params "$start" --data "$slow" "$fast" \
      --impedance-targets data/kirsch_1994 --impedance-weight "$weight" --out "config/parameter_sets/fitted/$name.yaml"
    .venv/bin/wfm evaluate --model series-titin --params "config/parameter_sets/fitted/$name.yaml" \
      --data "$slow" "$fast" --json > "$out/in-sample_$name.json"
  done
fi
if [[ ${WFM_VALIDATE_STUDIES:-1} != 0 ]]; then
  chosen=wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2   # rank 1 of the choice table (tests/ros/test_defaults.py)
  # The bootstrap refits every free parameter shared by the sessions: it is run on a form
  # fitted so (one set without per_session), the one before the viscoelastic tendon
  # (that form without per_session is not fitted).
  bootstrapped=wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon
  fitted=config/parameter_sets/fitted
  echo "[validate] studies: 30 s holds, sweeps, impedance, the bootstrap of $bootstrapped"
  .venv/bin/wfm hold-prediction --params "$fitted"/*.yaml > "$out/hold_prediction.md"
  .venv/bin/wfm sweep --model wfm-exp --params "$fitted/wfm-exp_parallel.yaml" \
    --param titin_exp_rate --from 0.01 --to 2.0 --n 50 --json "$out/sweep_wfm-exp_titin_exp_rate.json"
  .venv/bin/wfm sweep --model wfm-linear --params "$fitted/wfm-linear_parallel.yaml" \
    --param titin_linear_stiffness --from 0.01 --to 5.0 --n 50 --json "$out/sweep_wfm-linear_titin_linear_stiffness.json"
  .venv/bin/wfm anova "$out"/sweep_*.json --plot "$out/sweep_fig3.png" > "$out/sweep_anova.txt"
  .venv/bin/wfm impedance-table --model "${chosen%%_*}" --params "$fitted/$chosen.yaml" > "$out/impedance_$chosen.txt"
  for name in "$chosen" series-titin_pevk_binding_impedance_w4; do
    model=${name%%_*}  # the file names begin with the model
    .venv/bin/wfm impedance-amplitude --model "$model" --params "$fitted/$name.yaml" > "$out/impedance_amplitude_$name.txt"
  done
  for name in "$chosen" series-titin series-titin_pevk_binding series-titin_impedance series-titin_pevk_binding_impedance_w4; do
    .venv/bin/wfm frequency-response --model "${name%%_*}" --params "$fitted/$name.yaml" \
      > "$out/frequency_response_$name.txt"
  done
  mkdir -p "$out/impedance"  # every fitted set against Kirsch: the table "Impedance of every fitted set"
  .venv/bin/wfm impedance-summary --params "$fitted"/*.yaml --out "$out/impedance" > /dev/null
  mkdir -p "$out/uncertainty"
  .venv/bin/wfm uncertainty --model "${bootstrapped%%_*}" --params "$fitted/$bootstrapped.yaml" \
    --n "${WFM_VALIDATE_BOOTSTRAP:-100}" --workers "$workers" --out "$out/uncertainty/bootstrap_$bootstrapped.json" \
    > "$out/uncertainty/bootstrap_$bootstrapped.md"
fi
# Every table from what was written (docs/validation.md reads from it).
.venv/bin/wfm validation-tables --out "$out/tables.md"
echo "[validate] done in $(( ($(date +%s) - began) / 60 )) min: config/parameter_sets/fitted/, $out/"
