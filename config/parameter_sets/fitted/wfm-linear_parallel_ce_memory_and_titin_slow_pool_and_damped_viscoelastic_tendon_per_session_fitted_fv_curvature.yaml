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
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_fitted_fv_curvature.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
    --max-evals 500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.730453
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 5.13508
    at_bounds:
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv: lower
      titin_release_time_constant: lower
    evaluations: 66
    jacobians: 55
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 11
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 11
    start_costs_N2:
    - 4450.29944
    - 4514.95495
    - 4449.94051
    - 4449.90256
    - 5243.76046
    - 4449.90269
    - 4449.90551
    - 4449.90884
    - 4449.90756
    - 4449.94706
    - 4480.98875
    - 4449.90255
    - 4449.90502
    - 4449.91343
    - 4452.96511
    - 4673.70891
    starts_within_1_percent_of_best: 13
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
        low: 22.0613
        high: 22.0636
        share_of_range: 0.0
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.2926
        high: 21.2978
        share_of_range: 0.0001
      reference_length:
        low: 0.0797238
        high: 0.0797392
        share_of_range: 0.0004
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.005
        high: 0.00766178
        share_of_range: 0.0927
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.0225775
        high: 0.0274642
        share_of_range: 0.0425
      deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.206159
        high: 0.206926
        share_of_range: 0.0008
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.231242
        high: 0.231752
        share_of_range: 0.0005
      passive_strain_at_one_norm_force:
        low: 0.429511
        high: 0.43
        share_of_range: 0.0003
      passive_shape:
        low: 6.6613
        high: 6.66588
        share_of_range: 0.0002
      ce_damping:
        low: 5.97635
        high: 7.89541
        share_of_range: 0.0302
      titin_release_time_constant:
        low: 0.01
        high: 0.0570269
        share_of_range: 0.189
      passive_relaxation_fraction:
        low: 0.203383
        high: 0.20583
        share_of_range: 0.0027
      passive_relaxation_time_constant:
        low: 5.90663
        high: 6.02923
        share_of_range: 0.0032
      titin_linear_stiffness:
        low: 5208.32
        high: 5732.65
        share_of_range: 0.0089
      series_viscous_stiffness:
        low: 12642.0
        high: 12696.0
        share_of_range: 0.0007
      series_viscous_time_constant:
        low: 0.142238
        high: 0.147893
        share_of_range: 0.0063
      fv_curvature:
        low: 0.11397
        high: 0.114604
        share_of_range: 0.0007
      fv_eccentric_slope:
        low: 17.4485
        high: 17.9089
        share_of_range: 0.0046
      fv_eccentric_max:
        low: 1.40357
        high: 1.40713
        share_of_range: 0.0039
      ce_memory_gain:
        low: 1.59174
        high: 1.66525
        share_of_range: 0.0059
      ce_memory_max:
        low: 0.373678
        high: 0.385411
        share_of_range: 0.0067
      ce_memory_time_constant:
        low: 16.33
        high: 18.5458
        share_of_range: 0.0223
      titin_slow_pool_share:
        low: 0.194273
        high: 0.202767
        share_of_range: 0.0089
      titin_slow_pool_release_time_constant:
        low: 5.31744
        high: 5.89924
        share_of_range: 0.0182
    unidentified:
    - titin_release_time_constant
  mean_r2:
    r2_stretch: 0.902559
    r2_hold: 0.912642
    r2_stimulated: 0.985308
    r2_hold_offset_removed: 0.933983
    hold_rmse_N: 0.328539
    fe_error_N: 0.334749
    pfe_error_N: 0.373907
    pfe_end_error_N: 0.427555
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 22.0613996464
        unit: N
      activation_time_constant:
        value: 0.00500000000144
        unit: s
      deactivation_time_constant:
        value: 0.206161105926
        unit: s
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.2927410926
        unit: N
      activation_time_constant:
        value: 0.0227592657191
        unit: s
      deactivation_time_constant:
        value: 0.231242505574
        unit: s
parameters:
  max_isometric_force:
    value: 21.6770703695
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
    value: 79.7356652796
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.0138796328603
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.21870180575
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
    value: 0.429825906319
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.66512844698
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.204598211344
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 5.90775979827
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
    value: 0.114587909518
    unit: '1'
    bounds:
    - 0.05
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_slope:
    value: 17.5958729741
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.40366151325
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
    value: 12.6735601276
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.143100631019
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
    value: 0.0078899733825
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
    value: 5.73164873017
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
    value: 0.0100000000034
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
    value: 1.64813062828
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.374298706295
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 17.2081797398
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
    value: 0.19429527733
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 5.31763947302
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
