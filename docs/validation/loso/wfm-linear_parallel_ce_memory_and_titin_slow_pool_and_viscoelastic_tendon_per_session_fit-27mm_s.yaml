name: herzog_leonard2002_cat_soleus_variant_fitted_wfm-linear
description: 'Cat soleus architecture and curves from Millard, Franklin & Herzog (VEXAT,
  2023) and the OpenSim Millard2012EquilibriumMuscle defaults, with WFM and series-titin
  constants derived from them where the literature gives none. Variant for the validation
  controls: options.wfm_series_element = viscoelastic_tendon; series_stiffness held
  at the tendon''s own; options.wfm_hold_mechanism = ce_memory+titin_slow_pool (wfm
  control-start).'
options:
  wfm_topology: parallel
  wfm_ce_law: force_velocity
  wfm_series_element: viscoelastic_tendon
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
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_viscoelastic_tendon.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv --max-evals
    500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.769388
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 29.624
    at_bounds:
      ce_damping: lower
      titin_release_time_constant: lower
      fv_eccentric_slope: upper
      ce_memory_time_constant: upper
    evaluations: 34
    jacobians: 26
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 13
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 4
    start_costs_N2:
    - 2273.12124
    - 2494.23397
    - 2494.23397
    - 2781.39205
    - 2494.23398
    - 2592.10374
    - 2494.23398
    - 2494.23398
    - 2494.23397
    - 2781.39209
    - 2592.1038
    - 2563.92023
    - 2563.92042
    - 2273.11652
    - 2273.15228
    - 2273.14028
    starts_within_1_percent_of_best: 4
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.4862
        high: 21.4869
        share_of_range: 0.0
      reference_length:
        low: 0.0799947
        high: 0.0799964
        share_of_range: 0.0
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.116242
        high: 0.116269
        share_of_range: 0.0001
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.244948
        high: 0.245038
        share_of_range: 0.0001
      passive_strain_at_one_norm_force:
        low: 0.442252
        high: 0.442327
        share_of_range: 0.0
      passive_shape:
        low: 6.8299
        high: 6.83227
        share_of_range: 0.0001
      ce_damping:
        low: 0.5
        high: 0.505102
        share_of_range: 0.0011
      titin_release_time_constant:
        low: 0.0100003
        high: 0.0100476
        share_of_range: 0.0005
      passive_relaxation_fraction:
        low: 0.174231
        high: 0.174975
        share_of_range: 0.0008
      passive_relaxation_time_constant:
        low: 12.4841
        high: 12.6418
        share_of_range: 0.002
      titin_linear_stiffness:
        low: 4510.38
        high: 4513.84
        share_of_range: 0.0001
      series_viscous_stiffness:
        low: 9704.4
        high: 9710.91
        share_of_range: 0.0001
      series_viscous_time_constant:
        low: 0.289504
        high: 0.289905
        share_of_range: 0.0002
      fv_eccentric_slope:
        low: 29.8332
        high: 29.9734
        share_of_range: 0.0008
      fv_eccentric_max:
        low: 1.39198
        high: 1.39238
        share_of_range: 0.0004
      ce_memory_gain:
        low: 1.52577
        high: 1.52865
        share_of_range: 0.0002
      ce_memory_max:
        low: 0.237271
        high: 0.238086
        share_of_range: 0.0007
      ce_memory_time_constant:
        low: 30.0
        high: 30.0
        share_of_range: 0.0
      titin_slow_pool_share:
        low: 0.18101
        high: 0.181138
        share_of_range: 0.0001
      titin_slow_pool_release_time_constant:
        low: 5.85812
        high: 5.86878
        share_of_range: 0.0003
    unidentified: []
  mean_r2:
    r2_stretch: 0.804567
    r2_hold: 0.957495
    r2_stimulated: 0.985347
    r2_hold_offset_removed: 0.971912
    hold_rmse_N: 0.221662
    fe_error_N: 0.46093
    pfe_error_N: 0.286968
    pfe_end_error_N: 0.472899
  sessions:
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.4869113605
        unit: N
      activation_time_constant:
        value: 0.116249702542
        unit: s
      deactivation_time_constant:
        value: 0.24498833411
        unit: s
parameters:
  max_isometric_force:
    value: 21.4869113605
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv; once
      per session, this value the sessions' mean (fitted.sessions)
  optimal_fiber_length:
    value: 42.86
    unit: mm
    bounds:
    - 30.0
    - 60.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  reference_length:
    value: 79.9955804052
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.116249702542
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv; once
      per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.24498833411
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv; once
      per session, this value the sessions' mean (fitted.sessions)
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
    value: 0.442252157004
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.83226844659
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.174878354198
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 12.5632215201
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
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
    value: 29.8970417197
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.39237907041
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
    value: 15.0579731968
    unit: N/mm
    bounds:
    - 0.5
    - 200.0
    fit: false
    source: 'derived: the tendon''s stiffness, max_isometric_force / (tendon_strain_at_one_norm_force
      x tendon_slack_length), from Millard et al. 2023 (VEXAT), cat soleus; the stiffening
      series element''s linear region (stiffening_tendon, viscoelastic_tendon)'
  series_slack_length:
    value: 30.45
    unit: mm
    bounds:
    - 20.0
    - 45.0
    fit: false
    source: tendon slack length, Millard et al. 2023
  series_slack_stiffness:
    value: 0.2754
    unit: N/mm
    bounds:
    - 0.01
    - 5.0
    fit: false
    source: 'Kirsch et al. 1994 Fig. 12, soleus: intercept K_0 of the least-squares
      line K = K_0 + beta F (stiffening_tendon)'
  series_stiffness_per_force:
    value: 0.4399
    unit: 1/mm
    bounds:
    - 0.05
    - 5.0
    fit: false
    source: 'Kirsch et al. 1994 Fig. 12, soleus: slope beta of the least-squares line
      K = K_0 + beta F (stiffening_tendon)'
  series_viscous_stiffness:
    value: 9.70499134669
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.289905082359
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_damping:
    value: 0.000500000000116
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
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
    value: 4.51147677673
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
    value: 0.0100077409805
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
    value: 1.52685714033
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.237271463966
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 30.0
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
    value: 0.181075502641
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 5.86442123238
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
