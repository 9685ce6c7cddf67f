name: herzog_leonard2002_cat_soleus_variant_fitted_wfm-linear
description: 'Cat soleus architecture and curves from Millard, Franklin & Herzog (VEXAT,
  2023) and the OpenSim Millard2012EquilibriumMuscle defaults, with WFM and series-titin
  constants derived from them where the literature gives none. Variant for the validation
  controls: fv_curvature fitted; options.wfm_series_element = damped_viscoelastic_tendon;
  series_stiffness held at the tendon''s own; options.wfm_hold_mechanism = ce_memory+titin_slow_pool
  (wfm control-start).'
options:
  wfm_topology: parallel
  wfm_ce_law: force_velocity
  wfm_series_element: damped_viscoelastic_tendon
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
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_fitted_fv_curvature.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv --max-evals
    500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.757112
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 37.3162
    at_bounds:
      titin_release_time_constant: lower
      fv_eccentric_slope: upper
      ce_memory_time_constant: upper
    evaluations: 40
    jacobians: 30
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 4
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 5
    start_costs_N2:
    - 2207.92484
    - 2472.69193
    - 2207.10272
    - 2586.0789
    - 2201.16059
    - 2201.30455
    - 2201.45495
    - 2201.39503
    - 2201.30043
    - 2202.05268
    - 2472.69182
    - 2201.32182
    - 2202.27197
    - 2300.87633
    - 2201.26272
    - 2426.93612
    starts_within_1_percent_of_best: 11
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.5935
        high: 21.5982
        share_of_range: 0.0001
      reference_length:
        low: 0.0795644
        high: 0.0796709
        share_of_range: 0.0027
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.00500008
        high: 0.0349412
        share_of_range: 0.4222
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.24181
        high: 0.245488
        share_of_range: 0.0033
      passive_strain_at_one_norm_force:
        low: 0.435678
        high: 0.438608
        share_of_range: 0.0016
      passive_shape:
        low: 6.42883
        high: 6.52674
        share_of_range: 0.0048
      ce_damping:
        low: 0.579811
        high: 14.2792
        share_of_range: 0.3479
      titin_release_time_constant:
        low: 0.0100004
        high: 0.0284541
        share_of_range: 0.1135
      passive_relaxation_fraction:
        low: 0.169821
        high: 0.174045
        share_of_range: 0.0047
      passive_relaxation_time_constant:
        low: 12.7367
        high: 13.2266
        share_of_range: 0.0059
      titin_linear_stiffness:
        low: 4652.52
        high: 4855.88
        share_of_range: 0.004
      series_viscous_stiffness:
        low: 11912.3
        high: 12847.1
        share_of_range: 0.013
      series_viscous_time_constant:
        low: 0.222601
        high: 0.246065
        share_of_range: 0.0161
      fv_curvature:
        low: 0.103378
        high: 0.107666
        share_of_range: 0.0045
      fv_eccentric_slope:
        low: 29.4832
        high: 30.0
        share_of_range: 0.003
      fv_eccentric_max:
        low: 1.36038
        high: 1.37835
        share_of_range: 0.02
      ce_memory_gain:
        low: 1.50278
        high: 1.53085
        share_of_range: 0.0024
      ce_memory_max:
        low: 0.246672
        high: 0.253935
        share_of_range: 0.0063
      ce_memory_time_constant:
        low: 28.6314
        high: 30.0
        share_of_range: 0.0082
      titin_slow_pool_share:
        low: 0.183344
        high: 0.189714
        share_of_range: 0.0067
      titin_slow_pool_release_time_constant:
        low: 5.76784
        high: 6.0123
        share_of_range: 0.0073
    unidentified:
    - activation_time_constant@dataHerzogLeonard2002Figure7C.csv
    - ce_damping
    - titin_release_time_constant
  mean_r2:
    r2_stretch: 0.79452
    r2_hold: 0.94749
    r2_stimulated: 0.989987
    r2_hold_offset_removed: 0.964223
    hold_rmse_N: 0.247316
    fe_error_N: 0.423094
    pfe_error_N: 0.282193
    pfe_end_error_N: 0.455014
  sessions:
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.5981642499
        unit: N
      activation_time_constant:
        value: 0.0347648282519
        unit: s
      deactivation_time_constant:
        value: 0.24469418014
        unit: s
parameters:
  max_isometric_force:
    value: 21.5981642499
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
    value: 79.6708591661
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.0347648282519
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv; once
      per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.24469418014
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
    value: 0.438551537311
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.4574961438
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.174045117741
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 12.7366748776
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
    value: 0.107665684855
    unit: '1'
    bounds:
    - 0.05
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_slope:
    value: 29.4831542869
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.37835498498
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
      series element''s linear region (stiffening_tendon, viscoelastic_tendon, damped_viscoelastic_tendon)'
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
    value: 11.9123310901
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.23683313201
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  series_damping_time_constant:
    value: 7.879
    unit: ms
    bounds:
    - 1.0
    - 50.0
    fit: false
    source: 'Kirsch et al. 1994 Fig. 12, soleus: tau_d of the least-squares B = tau_d
      (K_0 + beta F) over the digitised damping points, K_0 + beta F the stiffness
      line (damped_viscoelastic_tendon)'
  ce_damping:
    value: 0.000597173426026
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
    value: 4.72010330188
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
    value: 0.0101855296537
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
    value: 1.50329128
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.247321563539
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 29.9996522068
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
    value: 0.185571968976
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 5.84729709528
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
