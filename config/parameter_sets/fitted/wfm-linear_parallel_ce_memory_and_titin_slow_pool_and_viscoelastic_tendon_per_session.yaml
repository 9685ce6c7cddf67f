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
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_viscoelastic_tendon.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
    --max-evals 500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.743729
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 27.4327
    at_bounds:
      ce_damping: lower
      titin_release_time_constant: lower
    evaluations: 63
    jacobians: 50
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 12
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 3
    start_costs_N2:
    - 4967.56791
    - 4967.56774
    - 4967.56778
    - 4616.0934
    - 4613.39558
    - 4967.568
    - 4967.56787
    - 4967.56795
    - 4967.56796
    - 4613.28295
    - 5535.29578
    - 4967.56798
    - 4613.12775
    - 4967.56796
    - 5535.29589
    - 4967.56792
    starts_within_1_percent_of_best: 4
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
        low: 21.9906
        high: 21.9915
        share_of_range: 0.0
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.2522
        high: 21.2539
        share_of_range: 0.0
      reference_length:
        low: 0.0801401
        high: 0.0801514
        share_of_range: 0.0003
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.101497
        high: 0.101869
        share_of_range: 0.0008
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.109332
        high: 0.109616
        share_of_range: 0.0006
      deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.210857
        high: 0.211535
        share_of_range: 0.0007
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.229201
        high: 0.229964
        share_of_range: 0.0007
      passive_strain_at_one_norm_force:
        low: 0.438422
        high: 0.438758
        share_of_range: 0.0002
      passive_shape:
        low: 6.90578
        high: 6.91236
        share_of_range: 0.0003
      ce_damping:
        low: 0.500006
        high: 0.507315
        share_of_range: 0.0016
      titin_release_time_constant:
        low: 0.01
        high: 0.0138572
        share_of_range: 0.0354
      passive_relaxation_fraction:
        low: 0.202639
        high: 0.203651
        share_of_range: 0.0011
      passive_relaxation_time_constant:
        low: 6.27061
        high: 6.30887
        share_of_range: 0.001
      titin_linear_stiffness:
        low: 5363.0
        high: 5485.62
        share_of_range: 0.0021
      series_viscous_stiffness:
        low: 9745.93
        high: 9776.83
        share_of_range: 0.0005
      series_viscous_time_constant:
        low: 0.222406
        high: 0.225445
        share_of_range: 0.0022
      fv_eccentric_slope:
        low: 19.0546
        high: 19.2013
        share_of_range: 0.0013
      fv_eccentric_max:
        low: 1.42315
        high: 1.42538
        share_of_range: 0.0025
      ce_memory_gain:
        low: 1.5413
        high: 1.55507
        share_of_range: 0.0012
      ce_memory_max:
        low: 0.348065
        high: 0.34908
        share_of_range: 0.0006
      ce_memory_time_constant:
        low: 21.3207
        high: 22.1566
        share_of_range: 0.0067
      titin_slow_pool_share:
        low: 0.18573
        high: 0.18947
        share_of_range: 0.0039
      titin_slow_pool_release_time_constant:
        low: 5.29
        high: 5.33647
        share_of_range: 0.0015
    unidentified: []
  mean_r2:
    r2_stretch: 0.891798
    r2_hold: 0.928257
    r2_stimulated: 0.982726
    r2_hold_offset_removed: 0.952009
    hold_rmse_N: 0.294835
    fe_error_N: 0.386252
    pfe_error_N: 0.406713
    pfe_end_error_N: 0.461556
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 21.9915430022
        unit: N
      activation_time_constant:
        value: 0.101619417411
        unit: s
      deactivation_time_constant:
        value: 0.210857040176
        unit: s
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.252207118
        unit: N
      activation_time_constant:
        value: 0.109367636729
        unit: s
      deactivation_time_constant:
        value: 0.229201293513
        unit: s
parameters:
  max_isometric_force:
    value: 21.6218750601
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
    value: 80.1514351284
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.10549352707
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.220029166845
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
    value: 0.438757531439
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.91130980317
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.20263876229
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 6.30887485687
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
    value: 19.0545919746
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.42537517114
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
    value: 9.74619285877
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.222406424043
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_damping:
    value: 0.000503897422737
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
    value: 5.48562332215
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
    value: 0.0100000185996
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
    value: 1.55235397679
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.348767736022
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 21.531530299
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
    value: 0.185730308459
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 5.29000113602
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
