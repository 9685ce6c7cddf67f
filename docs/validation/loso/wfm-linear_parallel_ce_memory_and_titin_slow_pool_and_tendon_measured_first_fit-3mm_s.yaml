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
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv
  trials:
  - 7A/43
  - 7A/44
  - 7A/45
  - 7A/47
  - 7A/49
  - 7A/50
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_tendon.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv --max-evals
    500 --starts 16 --seed 0 --per-session --measured-first
  rms_residual_N: 0.663633
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 2.50626
    at_bounds:
      fv_eccentric_max: upper
    evaluations: 17
    jacobians: 11
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 11
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 14
    start_costs_N2:
    - 1981.83749
    - 1981.83719
    - 1981.83749
    - 1981.83749
    - 1981.83749
    - 1981.83749
    - 2412.60973
    - 1981.83709
    - 1981.83749
    - 1981.83749
    - 1981.83701
    - 1981.83695
    - 1981.83749
    - 2412.60973
    - 1981.83749
    - 1981.83702
    starts_within_1_percent_of_best: 14
    spread_within_1_percent_of_best:
      titin_release_time_constant:
        low: 0.230637
        high: 0.231009
        share_of_range: 0.0002
      titin_linear_stiffness:
        low: 3562.66
        high: 3564.64
        share_of_range: 0.0001
      fv_eccentric_slope:
        low: 8.00339
        high: 8.00424
        share_of_range: 0.0
      fv_eccentric_max:
        low: 2.0
        high: 2.0
        share_of_range: 0.0
      ce_memory_gain:
        low: 2.11313
        high: 2.11495
        share_of_range: 0.0001
      ce_memory_max:
        low: 0.195073
        high: 0.195263
        share_of_range: 0.0002
      ce_memory_time_constant:
        low: 5.59748
        high: 5.59944
        share_of_range: 0.0001
      titin_slow_pool_share:
        low: 0.178069
        high: 0.17818
        share_of_range: 0.0001
      titin_slow_pool_release_time_constant:
        low: 8.24785
        high: 8.26959
        share_of_range: 0.0005
    unidentified: []
  mean_r2:
    r2_stretch: 0.929982
    r2_hold: 0.699361
    r2_stimulated: 0.971044
    r2_hold_offset_removed: 0.885119
    hold_rmse_N: 0.620003
    fe_error_N: 0.733633
    pfe_error_N: 0.574376
    pfe_end_error_N: 0.491758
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
    - 7A/43
    - 7A/44
    - 7A/49
    rms_residual_N: 0.300682
    convergence:
      converged: true
      status: 3
      message: '`xtol` termination condition is satisfied.'
      first_order_optimality: 2.73593
      at_bounds: {}
      evaluations: 28
      jacobians: 21
      starts: 16
      design: own values, then Latin hypercube
      seed: 0
      best_start: 2
      starts_converged: 16
      starts_failed: 0
      starts_at_best: 14
      start_costs_N2:
      - 203.424129
      - 4756.16839
      - 203.422074
      - 203.424078
      - 203.42389
      - 4757.26917
      - 203.424102
      - 203.42383
      - 203.423859
      - 203.424302
      - 203.424172
      - 203.424315
      - 203.424216
      - 203.424323
      - 203.423884
      - 203.423742
      starts_within_1_percent_of_best: 14
      spread_within_1_percent_of_best:
        max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
          low: 22.1922
          high: 22.1927
          share_of_range: 0.0
        reference_length:
          low: 0.0777438
          high: 0.0777531
          share_of_range: 0.0002
        activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
          low: 0.0232405
          high: 0.0235305
          share_of_range: 0.0027
        deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
          low: 0.0972776
          high: 0.097491
          share_of_range: 0.0005
        passive_strain_at_one_norm_force:
          low: 0.396799
          high: 0.397023
          share_of_range: 0.0001
        passive_shape:
          low: 5.21425
          high: 5.21614
          share_of_range: 0.0001
        series_stiffness:
          low: 2631.38
          high: 2634.95
          share_of_range: 0.0002
        ce_damping:
          low: 149.351
          high: 150.208
          share_of_range: 0.0006
        passive_relaxation_fraction:
          low: 0.136743
          high: 0.137253
          share_of_range: 0.0006
        passive_relaxation_time_constant:
          low: 3.59042
          high: 3.62512
          share_of_range: 0.0015
      unidentified: []
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 22.1926939102
        unit: N
      activation_time_constant:
        value: 0.0234445348554
        unit: s
      deactivation_time_constant:
        value: 0.0974508271106
        unit: s
parameters:
  max_isometric_force:
    value: 22.1926939102
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; once per session, this value the sessions'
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
    value: 77.7530515683
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  activation_time_constant:
    value: 0.0234445348554
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; once per session, this value the sessions'
      mean (fitted.sessions); held in the fit of the stretches (measured first, fitted.first_stage)
  deactivation_time_constant:
    value: 0.0974508271106
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; once per session, this value the sessions'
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
    value: 0.397023315633
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_shape:
    value: 5.21613730461
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_relaxation_fraction:
    value: 0.137058474789
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
      first, fitted.first_stage)
  passive_relaxation_time_constant:
    value: 3.61205577699
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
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
    value: 8.0041616813
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  fv_eccentric_max:
    value: 2.0
    unit: '1'
    bounds:
    - 1.1
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  series_stiffness:
    value: 2.63138440711
    unit: N/mm
    bounds:
    - 0.5
    - 200.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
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
    value: 0.149408943643
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv; held in the fit of the stretches (measured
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_linear_stiffness:
    value: 3.56395369921
    unit: N/mm
    bounds:
    - 0.001
    - 50.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_radius_ratio:
    value: 1.0
    unit: '1'
    bounds:
    - 0.05
    - 20.0
    fit: false
    source: 'assumed: r_ts = r_ce (LeMoyne 2014 gives no radii)'
  titin_release_time_constant:
    value: 0.23068941674
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_slip_force:
    value: 10.0
    unit: N
    bounds:
    - 0.5
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_activation_stiffening:
    value: 1.0
    unit: '1'
    bounds:
    - 0.0
    - 10.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  ce_memory_gain:
    value: 2.11312629072
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  ce_memory_max:
    value: 0.195263254099
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  ce_memory_time_constant:
    value: 5.5992150788
    unit: s
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  nonuniformity_gain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  nonuniformity_max:
    value: 0.1
    unit: '1'
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  nonuniformity_recovery_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_slow_pool_share:
    value: 0.17815128803
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_slow_pool_release_time_constant:
    value: 8.25167728347
    unit: s
    bounds:
    - 1.0
    - 300.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  pevk_release_time_constant:
    value: 5.0
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
