name: herzog_leonard2002_cat_soleus_variant_fitted_series-titin
description: 'Cat soleus architecture and curves from Millard, Franklin & Herzog (VEXAT,
  2023) and the OpenSim Millard2012EquilibriumMuscle defaults, with WFM and series-titin
  constants derived from them where the literature gives none. Variant for the validation
  controls: options.series_titin_variant = pevk_binding (wfm control-start).'
options:
  wfm_topology: parallel
  wfm_ce_law: force_velocity
  series_titin_variant: pevk_binding
references:
- Herzog W, Leonard TR (2002) J Exp Biol 205:1275-1283
- Millard M, Franklin DW, Herzog W (2023/2024) eLife 12:RP88344 (VEXAT model)
- Millard M, Uchida T, Seth A, Delp SL (2013) J Biomech Eng 135:021005
- Scott SH, Brown IE, Loeb GE (1996) J Muscle Res Cell Motil 17:207-219
- Thelen DG (2003) J Biomech Eng 125:70-77
- LeMoyne R, Petak J, Tester J, Nishikawa K (2014), WFM with exponential titin
- Katz B (1939) J Physiol 96:45-64 (force-velocity relation of lengthening muscle)
fitted:
  model: series-titin
  topology: null
  data:
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
  trials:
  - 7A/43
  - 7A/44
  - 7A/45
  - 7A/47
  - 7A/49
  - 7A/50
  - 7C/59
  - 7C/60
  - 7C/61
  - 7C/63
  - 7C/65
  - 7C/66
  command: wfm fit --model series-titin --params docs/validation/start_pevk_binding.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
    --max-evals 500 --starts 16 --seed 0 --per-session --measured-first
  rms_residual_N: 1.367954
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 124.931
    at_bounds:
      titin_damping: lower
    evaluations: 17
    jacobians: 10
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 4
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 16
    start_costs_N2:
    - 15606.6694
    - 15606.6698
    - 15606.6689
    - 15606.6611
    - 15606.6168
    - 15606.6674
    - 15606.6732
    - 15606.6597
    - 15606.6679
    - 15606.6689
    - 15606.6695
    - 15606.6687
    - 15606.6732
    - 15606.6732
    - 15606.6687
    - 15606.6685
    starts_within_1_percent_of_best: 16
    spread_within_1_percent_of_best:
      fv_eccentric_slope:
        low: 7.77854
        high: 7.79981
        share_of_range: 0.0005
      titin_strain_at_one_norm_force:
        low: 1.96186
        high: 1.9624
        share_of_range: 0.0001
      titin_damping:
        low: 0.001
        high: 0.00100039
        share_of_range: 0.0
      pevk_stiffness:
        low: 1.03228
        high: 1.03489
        share_of_range: 0.0003
      pevk_release_time_constant:
        low: 1.56002
        high: 1.56854
        share_of_range: 0.0006
    unidentified: []
  mean_r2:
    r2_stretch: 0.317397
    r2_hold: 0.168452
    r2_stimulated: 0.935053
    r2_hold_offset_removed: 0.335294
    hold_rmse_N: 1.01796
    fe_error_N: 0.731968
    pfe_error_N: 1.019892
    pfe_end_error_N: 1.49719
  first_stage:
    parameters:
    - reference_length
    - passive_strain_at_one_norm_force
    - passive_shape
    per_session:
    - max_isometric_force
    - activation_time_constant
    - deactivation_time_constant
    trials:
    - 7A/43
    - 7A/44
    - 7A/49
    - 7C/59
    - 7C/60
    - 7C/66
    rms_residual_N: 1.214672
    convergence:
      converged: true
      status: 3
      message: '`xtol` termination condition is satisfied.'
      first_order_optimality: 1.12964
      at_bounds:
        activation_time_constant@dataHerzogLeonard2002Figure7A.csv: lower
        activation_time_constant@dataHerzogLeonard2002Figure7C.csv: lower
        passive_shape: upper
      evaluations: 36
      jacobians: 32
      starts: 16
      design: own values, then Latin hypercube
      seed: 0
      best_start: 12
      starts_converged: 16
      starts_failed: 0
      starts_at_best: 16
      start_costs_N2:
      - 6152.54016
      - 6152.54015
      - 6152.54016
      - 6152.54008
      - 6152.54017
      - 6152.54014
      - 6152.54015
      - 6152.54015
      - 6152.54015
      - 6152.54015
      - 6152.54015
      - 6152.54016
      - 6152.54006
      - 6152.54015
      - 6152.54014
      - 6152.54015
      starts_within_1_percent_of_best: 16
      spread_within_1_percent_of_best:
        max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
          low: 22.9512
          high: 22.9512
          share_of_range: 0.0
        max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
          low: 22.2411
          high: 22.2412
          share_of_range: 0.0
        reference_length:
          low: 0.0864083
          high: 0.0864083
          share_of_range: 0.0
        activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
          low: 0.005
          high: 0.005
          share_of_range: 0.0
        activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
          low: 0.005
          high: 0.005
          share_of_range: 0.0
        deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
          low: 0.11555
          high: 0.115552
          share_of_range: 0.0
        deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
          low: 0.132718
          high: 0.132727
          share_of_range: 0.0
        passive_strain_at_one_norm_force:
          low: 0.571057
          high: 0.571057
          share_of_range: 0.0
        passive_shape:
          low: 12.0
          high: 12.0
          share_of_range: 0.0
      unidentified: []
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 22.9511793059
        unit: N
      activation_time_constant:
        value: 0.005
        unit: s
      deactivation_time_constant:
        value: 0.115551693437
        unit: s
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 22.2411555174
        unit: N
      activation_time_constant:
        value: 0.00500000000117
        unit: s
      deactivation_time_constant:
        value: 0.132722854003
        unit: s
parameters:
  max_isometric_force:
    value: 22.5961674117
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; once per
      session, this value the sessions' mean (fitted.sessions); held in the fit of
      the stretches (measured first, fitted.first_stage)
  optimal_fiber_length:
    value: 42.86
    unit: mm
    bounds:
    - 30.0
    - 60.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  reference_length:
    value: 86.4083226976
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; held in
      the fit of the stretches (measured first, fitted.first_stage)
  activation_time_constant:
    value: 0.00500000000058
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; once per
      session, this value the sessions' mean (fitted.sessions); held in the fit of
      the stretches (measured first, fitted.first_stage)
  deactivation_time_constant:
    value: 0.12413727372
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; once per
      session, this value the sessions' mean (fitted.sessions); held in the fit of
      the stretches (measured first, fitted.first_stage)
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
    value: 0.571056712535
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; held in
      the fit of the stretches (measured first, fitted.first_stage)
  passive_shape:
    value: 11.9999999828
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (series-titin) to the isometric and passive trials of
      dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv; held in
      the fit of the stretches (measured first, fitted.first_stage)
  passive_relaxation_fraction:
    value: 0.2
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
    value: 7.77854260596
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.55
    unit: '1'
    bounds:
    - 1.1
    - 2.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  series_stiffness:
    value: 15.0
    unit: N/mm
    bounds:
    - 0.5
    - 200.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  series_slack_length:
    value: 30.45
    unit: mm
    bounds:
    - 20.0
    - 45.0
    fit: false
    source: tendon slack length, Millard et al. 2023
  ce_damping:
    value: 0.05
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_linear_stiffness:
    value: 0.206
    unit: N/mm
    bounds:
    - 0.001
    - 50.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_radius_ratio:
    value: 1.0
    unit: '1'
    bounds:
    - 0.05
    - 20.0
    fit: false
    source: 'assumed: r_ts = r_ce (LeMoyne 2014 gives no radii)'
  titin_release_time_constant:
    value: 5.0
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_slip_force:
    value: 10.0
    unit: N
    bounds:
    - 0.5
    - 60.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_activation_stiffening:
    value: 1.0
    unit: '1'
    bounds:
    - 0.0
    - 10.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  ce_memory_gain:
    value: 1.0
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.2
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 2.0
    unit: s
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  nonuniformity_gain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  nonuniformity_max:
    value: 0.1
    unit: '1'
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  nonuniformity_recovery_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_share:
    value: 0.5
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 30.0
    unit: s
    bounds:
    - 1.0
    - 300.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
    value: 1.96185593334
    unit: '1'
    bounds:
    - 0.1
    - 10.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  titin_shape:
    value: 3.0
    unit: '1'
    bounds:
    - 0.1
    - 10.0
    fit: false
    source: assumed exponential shape
  titin_damping:
    value: 0.00100005261656
    unit: s
    bounds:
    - 0.001
    - 5.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
    value: 1.03488759156
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
  pevk_release_time_constant:
    value: 1.56002187739
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (series-titin) to dataHerzogLeonard2002Figure7A.csv,
      dataHerzogLeonard2002Figure7C.csv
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
