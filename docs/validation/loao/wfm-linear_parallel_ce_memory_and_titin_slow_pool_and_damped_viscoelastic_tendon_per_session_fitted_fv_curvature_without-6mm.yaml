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
  - 7A/49
  - 7A/50
  - 7C/59
  - 7C/60
  - 7C/61
  - 7C/65
  - 7C/66
  command: wfm fit --model wfm-linear --topology parallel --params docs/validation/start_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_fitted_fv_curvature.yaml
    --data data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv data/herzog_leonard_2002/dataHerzogLeonard2002Figure7C.csv
    --leave-out-stretch 6 --max-evals 500 --starts 16 --seed 0 --per-session
  rms_residual_N: 0.596964
  convergence:
    converged: true
    status: 3
    message: '`xtol` termination condition is satisfied.'
    first_order_optimality: 46.4836
    at_bounds:
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv: lower
      titin_release_time_constant: lower
    evaluations: 29
    jacobians: 21
    starts: 16
    design: own values, then Latin hypercube
    seed: 0
    best_start: 6
    starts_converged: 16
    starts_failed: 0
    starts_at_best: 11
    start_costs_N2:
    - 2476.77549
    - 2476.76202
    - 2629.50337
    - 2476.83799
    - 3256.21577
    - 3094.65656
    - 2476.74772
    - 2476.84834
    - 2476.75779
    - 2476.78076
    - 2629.50412
    - 2476.86721
    - 2476.77207
    - 2476.75708
    - 2476.76896
    - 2629.52749
    starts_within_1_percent_of_best: 11
    spread_within_1_percent_of_best:
      max_isometric_force@dataHerzogLeonard2002Figure7A.csv:
        low: 22.1697
        high: 22.1717
        share_of_range: 0.0
      max_isometric_force@dataHerzogLeonard2002Figure7C.csv:
        low: 21.437
        high: 21.4407
        share_of_range: 0.0001
      reference_length:
        low: 0.0796469
        high: 0.0796489
        share_of_range: 0.0001
      activation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.005
        high: 0.00503701
        share_of_range: 0.0016
      activation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.0249529
        high: 0.025769
        share_of_range: 0.007
      deactivation_time_constant@dataHerzogLeonard2002Figure7A.csv:
        low: 0.175265
        high: 0.17536
        share_of_range: 0.0001
      deactivation_time_constant@dataHerzogLeonard2002Figure7C.csv:
        low: 0.197995
        high: 0.198157
        share_of_range: 0.0002
      passive_strain_at_one_norm_force:
        low: 0.431345
        high: 0.431428
        share_of_range: 0.0
      passive_shape:
        low: 6.22597
        high: 6.23033
        share_of_range: 0.0002
      ce_damping:
        low: 13.9349
        high: 14.3818
        share_of_range: 0.0034
      titin_release_time_constant:
        low: 0.0100001
        high: 0.0101549
        share_of_range: 0.0017
      passive_relaxation_fraction:
        low: 0.214616
        high: 0.215507
        share_of_range: 0.001
      passive_relaxation_time_constant:
        low: 3.42295
        high: 3.44494
        share_of_range: 0.001
      titin_linear_stiffness:
        low: 8731.55
        high: 8764.75
        share_of_range: 0.0004
      series_viscous_stiffness:
        low: 13676.7
        high: 13710.7
        share_of_range: 0.0004
      series_viscous_time_constant:
        low: 0.438557
        high: 0.443975
        share_of_range: 0.002
      fv_curvature:
        low: 0.109437
        high: 0.109885
        share_of_range: 0.0005
      fv_eccentric_slope:
        low: 18.4848
        high: 18.5901
        share_of_range: 0.001
      fv_eccentric_max:
        low: 1.36965
        high: 1.37034
        share_of_range: 0.0008
      ce_memory_gain:
        low: 1.66932
        high: 1.67811
        share_of_range: 0.0007
      ce_memory_max:
        low: 0.363807
        high: 0.365347
        share_of_range: 0.0009
      ce_memory_time_constant:
        low: 14.6995
        high: 15.0916
        share_of_range: 0.0046
      titin_slow_pool_share:
        low: 0.156834
        high: 0.157309
        share_of_range: 0.0005
      titin_slow_pool_release_time_constant:
        low: 4.267
        high: 4.2754
        share_of_range: 0.0003
    unidentified: []
  mean_r2:
    r2_stretch: 0.897657
    r2_hold: 0.917872
    r2_stimulated: 0.987829
    r2_hold_offset_removed: 0.940415
    hold_rmse_N: 0.315916
    fe_error_N: 0.164743
    pfe_error_N: 0.570173
    pfe_end_error_N: 0.483487
  sessions:
    dataHerzogLeonard2002Figure7A.csv:
      max_isometric_force:
        value: 22.171491324
        unit: N
      activation_time_constant:
        value: 0.00500000022972
        unit: s
      deactivation_time_constant:
        value: 0.175359721425
        unit: s
    dataHerzogLeonard2002Figure7C.csv:
      max_isometric_force:
        value: 21.4405172174
        unit: N
      activation_time_constant:
        value: 0.0253468039619
        unit: s
      deactivation_time_constant:
        value: 0.198123042586
        unit: s
parameters:
  max_isometric_force:
    value: 21.8060042707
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
    value: 79.6471968219
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  activation_time_constant:
    value: 0.0151734020958
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv;
      once per session, this value the sessions' mean (fitted.sessions)
  deactivation_time_constant:
    value: 0.186741382006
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
    value: 0.431395509488
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_shape:
    value: 6.22736600684
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_fraction:
    value: 0.214954965977
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  passive_relaxation_time_constant:
    value: 3.44215212003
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
    value: 0.109514105197
    unit: '1'
    bounds:
    - 0.05
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_slope:
    value: 18.5443141984
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  fv_eccentric_max:
    value: 1.36970776492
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
    value: 13.6915946239
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  series_viscous_time_constant:
    value: 0.443259620929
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
    value: 0.0140207065248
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
    value: 8.75004330987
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
    value: 0.0100028319622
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
    value: 1.67416531998
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_max:
    value: 0.36504326947
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  ce_memory_time_constant:
    value: 14.8159296254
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
    value: 0.15704365947
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: fitted by wfm fit (wfm-linear) to dataHerzogLeonard2002Figure7A.csv, dataHerzogLeonard2002Figure7C.csv
  titin_slow_pool_release_time_constant:
    value: 4.26881767007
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
