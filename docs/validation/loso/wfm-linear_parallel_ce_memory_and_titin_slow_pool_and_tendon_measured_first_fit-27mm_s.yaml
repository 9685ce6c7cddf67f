name: herzog_leonard2002_cat_soleus_variant_fitted_wfm-linear
description: 'Cat soleus architecture and curves from Millard, Franklin & Herzog (VEXAT,
  2023) and the OpenSim Millard2012EquilibriumMuscle defaults, with WFM and series-titin
  constants derived from them where the literature gives none. Variant for the validation
  controls: options.wfm_series_element = tendon; options.wfm_hold_mechanism = ce_memory+titin_slow_pool
  (wfm control-start).'
options:
  wfm_topology: parallel
  wfm_ce_law: force_velocity
  wfm_series_element: tendon
  wfm_hold_mechanism: ce_memory+titin_slow_pool
references:
- Herzog W, Leonard TR (2002) J Exp Biol 205:1275-1283
- Millard M, Franklin DW, Herzog W (2023/2024) eLife 12:RP88344 (VEXAT model)
- Millard M, Uchida T, Seth A, Delp SL (2013) J Biomech Eng 135:021005
- Scott SH, Brown IE, Loeb GE (1996) J Muscle Res Cell Motil 17:207-219
- Thelen DG (2003) J Biomech Eng 125:70-77
- LeMoyne R, Petak J, Tester J, Nishikawa K (2014), WFM with exponential titin
- Katz B (1939) J Physiol 96:45-64 (force-velocity relation of lengthening muscle)
fitted:
  model: wfm-linear
  topology: parallel
  data:
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
  trials:
  - 7C/59
  - 7C/60
  - 7C/61
  - 7C/63
  - 7C/65
  - 7C/66
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_tendon.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv --max-evals
    500 --starts 16 --seed 0 --per-session --measured-first
  rms_residual_N: 0.761097
  convergence:
    converged: true
    status: 4
    message: Both `ftol` and `xtol` termination conditions are satisfied.
    first_order_optimality: 0.00328371
    at_bounds:
      titin_release_time_constant: lower
      fv_eccentric_max: upper
    evaluations: 25
    jacobians: 23
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 11
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 14
    start_costs_N2:
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 3216.26252
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 2224.38998
    - 3216.26258
    - 2224.38998
    - 2224.38998
    starts_within_1_percent_of_best: 14
    spread_within_1_percent_of_best:
      titin_release_time_constant:
        low: 0.01
        high: 0.01
        share_of_range: 0.0
      titin_linear_stiffness:
        low: 10651.0
        high: 10651.0
        share_of_range: 0.0
      fv_eccentric_slope:
        low: 2.80985
        high: 2.80986
        share_of_range: 0.0
      fv_eccentric_max:
        low: 2.0
        high: 2.0
        share_of_range: 0.0
      ce_memory_gain:
        low: 1.21766
        high: 1.21766
        share_of_range: 0.0
      ce_memory_max:
        low: 0.232711
        high: 0.232711
        share_of_range: 0.0
      ce_memory_time_constant:
        low: 13.2014
        high: 13.2014
        share_of_range: 0.0
      titin_slow_pool_share:
        low: 0.0741412
        high: 0.0741416
        share_of_range: 0.0
      titin_slow_pool_release_time_constant:
        low: 4.51358
        high: 4.51359
        share_of_range: 0.0
    unidentified: []
  mean_r2:
    r2_stretch: 0.174206
    r2_hold: 0.818463
    r2_stimulated: 0.978277
    r2_hold_offset_removed: 0.840121
    hold_rmse_N: 0.467968
    fe_error_N: 0.181286
    pfe_error_N: 0.539187
    pfe_end_error_N: 0.574704
  first_stage:
    parameters:
    - reference_length
    - passive_strain_at_one_norm_force
    - passive_shape
    - series_stiffness
    - ce_damping
    - passive_relaxation_fraction
    - passive_relaxation_time_constant
    per_session:
    - max_isometric_force
    - activation_time_constant
    - deactivation_time_constant
    trials:
    - 7C/59
    - 7C/60
    - 7C/66
    rms_residual_N: 0.458476
    convergence:
      converged: true
      status: 3
      message: '`xtol` termination condition is satisfied.'
      first_order_optimality: 0.370621
      at_bounds: {}
      evaluations: 33
      jacobians: 24
      starts: 16
      design: own values, then Latin hypercube
      seed: 0
      best_start: 0
      starts_converged: 16
      starts_failed: 0
      starts_at_best: 15
      start_costs_N2:
      - 403.584054
      - 403.584341
      - 403.584907
      - 403.584883
      - 403.584154
      - 403.584824
      - 403.58464
      - 437.724423
      - 403.584954
      - 403.584954
      - 403.58476
      - 403.585016
      - 403.584864
      - 403.584818
      - 403.584954
      - 403.584256
      starts_within_1_percent_of_best: 15
      spread_within_1_percent_of_best:
        max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
          low: 22.0545
          high: 22.0552
          share_of_range: 0.0
        reference_length:
          low: 0.0791539
          high: 0.0791565
          share_of_range: 0.0001
        activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
          low: 0.0353808
          high: 0.0355197
          share_of_range: 0.0009
        deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
          low: 0.14151
          high: 0.14155
          share_of_range: 0.0001
        passive_strain_at_one_norm_force:
          low: 0.420513
          high: 0.420678
          share_of_range: 0.0001
        passive_shape:
          low: 6.93514
          high: 6.94543
          share_of_range: 0.0005
        series_stiffness:
          low: 2166.69
          high: 2167.5
          share_of_range: 0.0001
        ce_damping:
          low: 72.7895
          high: 72.8422
          share_of_range: 0.0001
        passive_relaxation_fraction:
          low: 0.119747
          high: 0.119797
          share_of_range: 0.0001
        passive_relaxation_time_constant:
          low: 4.25105
          high: 4.25535
          share_of_range: 0.0002
      unidentified: []
  sessions:
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 22.0547220565
        unit: N
      activation_time_constant:
        value: 0.0353977261907
        unit: s
      deactivation_time_constant:
        value: 0.141518141003
        unit: s
parameters:
  max_isometric_force:
    value: 22.0547220565
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; once per session, this value the sessions'
      mean (fitted.sessions); held in the fit of the stretches (measured first, fitted.first_stage)
  optimal_fiber_length:
    value: 42.86
    unit: mm
    bounds:
    - 30.0
    - 60.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  reference_length:
    value: 79.1564676181
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  activation_time_constant:
    value: 0.0353977261907
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; once per session, this value the sessions'
      mean (fitted.sessions); held in the fit of the stretches (measured first, fitted.first_stage)
  deactivation_time_constant:
    value: 0.141518141003
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; once per session, this value the sessions'
      mean (fitted.sessions); held in the fit of the stretches (measured first, fitted.first_stage)
  active_fl_zero_short:
    value: 0.524
    unit: '1'
    bounds:
    - 0.3
    - 0.7
    fit: false
    source: Millard et al. 2023, active force-length corners
  active_fl_shallow_start:
    value: 0.701
    unit: '1'
    bounds:
    - 0.5
    - 0.9
    fit: false
    source: Millard et al. 2023, active force-length corners
  active_fl_plateau_start:
    value: 0.965
    unit: '1'
    bounds:
    - 0.85
    - 0.99
    fit: false
    source: Millard et al. 2023, active force-length corners
  active_fl_plateau_end:
    value: 1.035
    unit: '1'
    bounds:
    - 1.01
    - 1.15
    fit: false
    source: Millard et al. 2023, active force-length corners
  active_fl_zero_long:
    value: 1.625
    unit: '1'
    bounds:
    - 1.3
    - 2.0
    fit: false
    source: Millard et al. 2023, active force-length corners
  active_fl_shallow_slope:
    value: 0.8616
    unit: '1'
    bounds:
    - 0.0
    - 2.0
    fit: false
    source: OpenSim Millard2012 default shallow ascending slope
  passive_strain_at_one_norm_force:
    value: 0.420665581347
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_shape:
    value: 6.9381178137
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_relaxation_fraction:
    value: 0.119754188492
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_relaxation_time_constant:
    value: 4.25347142005
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  max_contraction_velocity:
    value: 4.65
    unit: l_opt/s
    bounds:
    - 1.0
    - 15.0
    fit: false
    source: Scott, Brown & Loeb 1996, cat soleus
  fv_curvature:
    value: 0.25
    unit: '1'
    bounds:
    - 0.05
    - 1.0
    fit: false
    source: 'derived: gives the OpenSim Millard2012 isometric slope 5 = 1 + 1/curvature'
  fv_eccentric_slope:
    value: 2.809855033
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 2.0
    unit: '1'
    bounds:
    - 1.1
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  tendon_slack_length:
    value: 30.45
    unit: mm
    bounds:
    - 20.0
    - 45.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  tendon_strain_at_one_norm_force:
    value: 0.0458
    unit: '1'
    bounds:
    - 0.01
    - 0.15
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  pennation_angle_at_optimal:
    value: 7.0
    unit: deg
    bounds:
    - 0.0
    - 30.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  fiber_damping:
    value: 0.1
    unit: '1'
    bounds:
    - 0.001
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  series_stiffness:
    value: 2.16668587053
    unit: N/mm
    bounds:
    - 0.5
    - 200.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  series_slack_length:
    value: 30.45
    unit: mm
    bounds:
    - 20.0
    - 45.0
    fit: false
    source: tendon slack length, Millard et al. 2023
  ce_damping:
    value: 0.0728140655543
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7C.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  titin_exp_force_scale:
    value: 1.0
    unit: N
    bounds:
    - 0.001
    - 100.0
    fit: false
    source: 'LeMoyne et al. 2014: c = 1 N'
  titin_exp_rate:
    value: 0.183
    unit: 1/mm
    bounds:
    - 0.005
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_linear_stiffness:
    value: 10.6509827176
    unit: N/mm
    bounds:
    - 0.001
    - 50.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_radius_ratio:
    value: 1.0
    unit: '1'
    bounds:
    - 0.05
    - 20.0
    fit: false
    source: 'assumed: r_ts = r_ce (LeMoyne 2014 gives no radii)'
  titin_release_time_constant:
    value: 0.01
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slip_force:
    value: 10.0
    unit: N
    bounds:
    - 0.5
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_activation_stiffening:
    value: 1.0
    unit: '1'
    bounds:
    - 0.0
    - 10.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_gain:
    value: 1.21766273434
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.23271070438
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 13.2014448067
    unit: s
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  nonuniformity_gain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  nonuniformity_max:
    value: 0.1
    unit: '1'
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  nonuniformity_recovery_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_share:
    value: 0.0741416129221
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 4.51357799975
    unit: s
    bounds:
    - 1.0
    - 300.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slack_length:
    value: 8.57
    unit: mm
    bounds:
    - 1.0
    - 40.0
    fit: false
    source: 'assumed: 0.2 x optimal fibre length (half-sarcomere share of titin''s
      free segments)'
  titin_strain_at_one_norm_force:
    value: 2.0
    unit: '1'
    bounds:
    - 0.1
    - 10.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_shape:
    value: 3.0
    unit: '1'
    bounds:
    - 0.1
    - 10.0
    fit: false
    source: assumed exponential shape
  titin_damping:
    value: 0.1
    unit: s
    bounds:
    - 0.001
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_damping_onset_strain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.0
    - 5.0
    fit: false
    source: 'assumed: f^D centre'
  titin_damping_step_width:
    value: 1.0
    unit: '1'
    bounds:
    - 0.05
    - 5.0
    fit: false
    source: 'assumed: f^D width'
  pevk_stiffness:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  pevk_release_time_constant:
    value: 5.0
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  myosin_mass:
    value: 0.0001
    unit: kg
    bounds:
    - 1.0e-07
    - 0.1
    fit: false
    source: 'assumed small mass (series-titin paper: ''small masses'')'
  titin_actin_mass:
    value: 0.0001
    unit: kg
    bounds:
    - 1.0e-07
    - 0.1
    fit: false
    source: 'assumed small mass (series-titin paper: ''small masses'')'
  zline_contact_stiffness:
    value: 1000.0
    unit: '1'
    bounds:
    - 1.0
    - 100000.0
    fit: false
    source: assumed stiff contact
