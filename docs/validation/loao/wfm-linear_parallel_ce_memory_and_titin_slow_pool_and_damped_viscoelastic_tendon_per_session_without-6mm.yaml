name: herzog_leonard2002_cat_soleus_variant_fitted_wfm-linear
description: 'Cat soleus architecture and curves from Millard, Franklin & Herzog (VEXAT,
  2023) and the OpenSim Millard2012EquilibriumMuscle defaults, with WFM and series-titin
  constants derived from them where the literature gives none. Variant for the validation
  controls: options.wfm_series_element = damped_viscoelastic_tendon; series_stiffness
  held at the tendon''s own; options.wfm_hold_mechanism = ce_memory+titin_slow_pool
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
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
  trials:
  - 7A/43
  - 7A/44
  - 7A/45
  - 7A/49
  - 7A/50
  - 7C/59
  - 7C/60
  - 7C/61
  - 7C/65
  - 7C/66
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
    --leave-out-stretch 6 --max-evals 500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.619477
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 42.2846
    at_bounds:
      ce_damping: lower
      titin_release_time_constant: lower
    evaluations: 47
    jacobians: 36
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 7
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 1
    start_costs_N2:
    - 2667.53154
    - 2806.22489
    - 2806.22489
    - 2672.00517
    - 3297.89343
    - 2806.2249
    - 2806.22489
    - 2667.07743
    - 2806.2249
    - 57178.0797
    - 3452.36296
    - 2806.2249
    - 2806.22482
    - 2806.22489
    - 2806.22408
    - 2806.2249
    starts_within_1_percent_of_best: 3
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
        low: 22.0582
        high: 22.0592
        share_of_range: 0.0
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.3325
        high: 21.3334
        share_of_range: 0.0
      reference_length:
        low: 0.079968
        high: 0.0799756
        share_of_range: 0.0002
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.104835
        high: 0.105013
        share_of_range: 0.0004
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.115296
        high: 0.115389
        share_of_range: 0.0002
      deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.180123
        high: 0.180449
        share_of_range: 0.0004
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.198184
        high: 0.198573
        share_of_range: 0.0004
      passive_strain_at_one_norm_force:
        low: 0.437233
        high: 0.437318
        share_of_range: 0.0
      passive_shape:
        low: 6.44294
        high: 6.44856
        share_of_range: 0.0003
      ce_damping:
        low: 0.500015
        high: 0.551042
        share_of_range: 0.0106
      titin_release_time_constant:
        low: 0.01
        high: 0.015622
        share_of_range: 0.0484
      passive_relaxation_fraction:
        low: 0.212828
        high: 0.214641
        share_of_range: 0.002
      passive_relaxation_time_constant:
        low: 3.48691
        high: 3.53601
        share_of_range: 0.0022
      titin_linear_stiffness:
        low: 8407.05
        high: 8581.67
        share_of_range: 0.0019
      series_viscous_stiffness:
        low: 11050.1
        high: 11083.8
        share_of_range: 0.0005
      series_viscous_time_constant:
        low: 0.447305
        high: 0.452609
        share_of_range: 0.0019
      fv_eccentric_slope:
        low: 19.6728
        high: 19.8986
        share_of_range: 0.002
      fv_eccentric_max:
        low: 1.3994
        high: 1.40091
        share_of_range: 0.0017
      ce_memory_gain:
        low: 1.64028
        high: 1.66396
        share_of_range: 0.0019
      ce_memory_max:
        low: 0.336325
        high: 0.338821
        share_of_range: 0.0016
      ce_memory_time_constant:
        low: 19.6166
        high: 21.3839
        share_of_range: 0.0151
      titin_slow_pool_share:
        low: 0.151432
        high: 0.154077
        share_of_range: 0.0028
      titin_slow_pool_release_time_constant:
        low: 4.23619
        high: 4.25724
        share_of_range: 0.0009
    unidentified: []
  mean_r2:
    r2_stretch: 0.883859
    r2_hold: 0.923206
    r2_stimulated: 0.983416
    r2_hold_offset_removed: 0.950111
    hold_rmse_N: 0.301308
    fe_error_N: 0.335719
    pfe_error_N: 0.584865
    pfe_end_error_N: 0.523059
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 22.0581724019
        unit: N
      activation_time_constant:
        value: 0.104835190299
        unit: s
      deactivation_time_constant:
        value: 0.180123017291
        unit: s
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.3333646394
        unit: N
      activation_time_constant:
        value: 0.11529579067
        unit: s
      deactivation_time_constant:
        value: 0.198183636549
        unit: s
parameters:
  max_isometric_force:
    value: 21.6957685206
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
  optimal_fiber_length:
    value: 42.86
    unit: mm
    bounds:
    - 30.0
    - 60.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  reference_length:
    value: 79.9756408344
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.110065490485
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.18915332692
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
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
    value: 0.43730923389
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.4485555854
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.214026004216
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 3.48690555758
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    value: 19.8831971117
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.40091394128
    unit: '1'
    bounds:
    - 1.1
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    value: 11.0500541039
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.448575809046
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    value: 0.000500015401277
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_linear_stiffness:
    value: 8.58166559352
    unit: N/mm
    bounds:
    - 0.001
    - 50.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_radius_ratio:
    value: 1.0
    unit: '1'
    bounds:
    - 0.05
    - 20.0
    fit: false
    source: 'assumed: r_ts = r_ce (LeMoyne 2014 gives no radii)'
  titin_release_time_constant:
    value: 0.0100000197229
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slip_force:
    value: 10.0
    unit: N
    bounds:
    - 0.5
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_activation_stiffening:
    value: 1.0
    unit: '1'
    bounds:
    - 0.0
    - 10.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_gain:
    value: 1.6402834201
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.336325391714
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 21.3839091447
    unit: s
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  nonuniformity_gain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  nonuniformity_max:
    value: 0.1
    unit: '1'
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  nonuniformity_recovery_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_share:
    value: 0.151431682107
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 4.23619146047
    unit: s
    bounds:
    - 1.0
    - 300.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  pevk_release_time_constant:
    value: 5.0
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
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
