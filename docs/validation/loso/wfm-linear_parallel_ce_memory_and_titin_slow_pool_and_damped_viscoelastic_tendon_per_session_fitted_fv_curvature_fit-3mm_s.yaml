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
  - data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv
  trials:
  - 7A/43
  - 7A/44
  - 7A/45
  - 7A/47
  - 7A/49
  - 7A/50
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_fitted_fv_curvature.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv --max-evals
    500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.635038
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 12.3068
    at_bounds:
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv: lower
      titin_release_time_constant: lower
      fv_eccentric_max: upper
    evaluations: 84
    jacobians: 70
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 7
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 11
    start_costs_N2:
    - 1814.74193
    - 1814.74201
    - 1814.7415
    - 2234.2913
    - 1912.03676
    - 1814.74175
    - 1814.74089
    - 1814.73237
    - 1814.74274
    - 1911.99714
    - 2131.7972
    - 1814.74281
    - 1814.74605
    - 1814.74277
    - 1814.74812
    - 1911.9977
    starts_within_1_percent_of_best: 11
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
        low: 21.9406
        high: 21.9442
        share_of_range: 0.0001
      reference_length:
        low: 0.0801004
        high: 0.0801128
        share_of_range: 0.0003
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.005
        high: 0.00500006
        share_of_range: 0.0
      deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.169541
        high: 0.16965
        share_of_range: 0.0001
      passive_strain_at_one_norm_force:
        low: 0.433477
        high: 0.43374
        share_of_range: 0.0001
      passive_shape:
        low: 6.57505
        high: 6.58276
        share_of_range: 0.0004
      ce_damping:
        low: 0.64291
        high: 0.954444
        share_of_range: 0.0429
      titin_release_time_constant:
        low: 0.01
        high: 0.01
        share_of_range: 0.0
      passive_relaxation_fraction:
        low: 0.248726
        high: 0.249182
        share_of_range: 0.0005
      passive_relaxation_time_constant:
        low: 3.55529
        high: 3.56176
        share_of_range: 0.0003
      titin_linear_stiffness:
        low: 8568.7
        high: 8582.05
        share_of_range: 0.0001
      series_viscous_stiffness:
        low: 10873.8
        high: 10959.7
        share_of_range: 0.0014
      series_viscous_time_constant:
        low: 0.0060448
        high: 0.00675107
        share_of_range: 0.0178
      fv_curvature:
        low: 0.10538
        high: 0.105614
        share_of_range: 0.0002
      fv_eccentric_slope:
        low: 10.9705
        high: 11.0181
        share_of_range: 0.0008
      fv_eccentric_max:
        low: 2.0
        high: 2.0
        share_of_range: 0.0
      ce_memory_gain:
        low: 1.68615
        high: 1.7039
        share_of_range: 0.0014
      ce_memory_max:
        low: 0.681894
        high: 0.693334
        share_of_range: 0.0036
      ce_memory_time_constant:
        low: 10.3548
        high: 10.486
        share_of_range: 0.0022
      titin_slow_pool_share:
        low: 0.163278
        high: 0.164041
        share_of_range: 0.0008
      titin_slow_pool_release_time_constant:
        low: 4.34537
        high: 4.35409
        share_of_range: 0.0004
    unidentified: []
  mean_r2:
    r2_stretch: 0.944495
    r2_hold: 0.959286
    r2_stimulated: 0.984254
    r2_hold_offset_removed: 0.964922
    hold_rmse_N: 0.220328
    fe_error_N: 0.124887
    pfe_error_N: 0.607026
    pfe_end_error_N: 0.460111
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 21.9406127572
        unit: N
      activation_time_constant:
        value: 0.0050000580337
        unit: s
      deactivation_time_constant:
        value: 0.169650157615
        unit: s
parameters:
  max_isometric_force:
    value: 21.9406127572
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv; once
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
    value: 80.1003509923
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  activation_time_constant:
    value: 0.0050000580337
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv; once
      per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.169650157615
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv; once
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
    value: 0.433477296681
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  passive_shape:
    value: 6.57504780421
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  passive_relaxation_fraction:
    value: 0.248726318811
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  passive_relaxation_time_constant:
    value: 3.55528670728
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  max_contraction_velocity:
    value: 4.65
    unit: l_opt/s
    bounds:
    - 1.0
    - 15.0
    fit: false
    source: Scott, Brown & Loeb 1996, cat soleus
  fv_curvature:
    value: 0.105613537661
    unit: '1'
    bounds:
    - 0.05
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  fv_eccentric_slope:
    value: 10.9705016654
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
    value: 10.9597381124
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  series_viscous_time_constant:
    value: 0.00612766424422
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    value: 0.000954444134766
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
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
    value: 8.56869538069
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
    value: 0.01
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
    value: 1.70389870304
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  ce_memory_max:
    value: 0.681894014238
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  ce_memory_time_constant:
    value: 10.3548089815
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
    value: 0.164041379004
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv
  titin_slow_pool_release_time_constant:
    value: 4.34537228799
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
