name: herzog_leonard2002_cat_soleus_variant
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
parameters:
  max_isometric_force:
    value: 21.0
    unit: N
    bounds:
    - 5.0
    - 60.0
    fit: true
    source: 'starting point: order of cat soleus peak tetanic force (Scott, Brown
      & Loeb 1996); fitted'
  optimal_fiber_length:
    value: 42.86
    unit: mm
    bounds:
    - 30.0
    - 60.0
    fit: false
    source: Millard et al. 2023 (VEXAT), cat soleus
  reference_length:
    value: 73.0
    unit: mm
    bounds:
    - 55.0
    - 95.0
    fit: true
    source: 'derived: optimal fibre length x cos(7 deg) + tendon slack length (0 mm
      taken near optimal length); fitted'
  activation_time_constant:
    value: 0.113
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: Millard et al. 2023 (VEXAT), cat soleus
  deactivation_time_constant:
    value: 0.142
    unit: s
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: Millard et al. 2023 (VEXAT), cat soleus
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
    value: 0.7
    unit: '1'
    bounds:
    - 0.2
    - 2.0
    fit: true
    source: OpenSim Millard2012 default; fitted
  passive_shape:
    value: 5.0
    unit: '1'
    bounds:
    - 0.5
    - 12.0
    fit: true
    source: 'starting point: Thelen 2003, k_PE; fitted'
  passive_relaxation_fraction:
    value: 0.2
    unit: '1'
    bounds:
    - 0.0
    - 0.9
    fit: true
    source: 'starting point, assumed: passive muscle loses a fraction of its force
      under a held stretch; fitted'
  passive_relaxation_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: starting point, assumed (seconds); fitted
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
    fit: true
    source: 'derived: gives the OpenSim Millard2012 isometric slope 5 = 1 + 1/curvature;
      held at 0.25 in the starting set, derived from OpenSim''s isometric slope 5,
      not measured in cat soleus; freed: the force-velocity relation is steeper near
      isometric than Hill''s hyperbola (Edman 1988''s second hyperbola above about
      0.8 of the isometric force; Alcazar et al. 2019). Bounds: curvature 0.05 (slope
      21 at isometric) to 1 (slope 2)'
  fv_eccentric_slope:
    value: 5.0
    unit: '1'
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: 'derived: equal to the isometric slope 1 + 1/curvature (C1 at zero velocity);
      fitted. Upper bound: six times the shortening slope (Katz 1939)'
  fv_eccentric_max:
    value: 1.55
    unit: '1'
    bounds:
    - 1.1
    - 2.0
    fit: true
    source: Millard et al. 2023 (VEXAT), cat soleus eccentric force-velocity maximum;
      fitted (WFM force_velocity CE)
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
    source: Millard et al. 2013, damped equilibrium model default beta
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
    value: 3.0
    unit: N/mm
    bounds:
    - 0.3
    - 100.0
    fit: true
    source: 'starting point: the series path the ramps'' onsets want at 20 N (about
      2.3 N/mm, the stiffening candidate''s fit) beside Kirsch''s line there (9.1
      N/mm), in series; fitted. Bounds: from ten times softer than the whole muscle
      at 5 N to the tendon''s own stiffness several times over'
  series_viscous_time_constant:
    value: 0.03
    unit: s
    bounds:
    - 0.002
    - 1.0
    fit: true
    source: 'starting point: between Kirsch''s 15-90 Hz band (stiff there) and the
      ramps'' onsets of about 0.1 s (compliant); fitted. Bounds: from the cross-bridges''
      quick recovery after a step (a few ms) to the slowest active time of these records
      (about 1 s)'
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
    value: 0.05
    unit: N/(mm/s)
    bounds:
    - 0.0005
    - 5.0
    fit: true
    source: 'starting point: LeMoyne 2014 C_pd scaled by peak force (cat / mouse,
      about 80x); fitted'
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
    source: LeMoyne et al. 2014 optimum, mouse; fitted
  titin_linear_stiffness:
    value: 0.206
    unit: N/mm
    bounds:
    - 0.001
    - 50.0
    fit: true
    source: Petak et al. 2013 optimum, mouse; fitted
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
    source: 'starting point: passive force enhancement lasts seconds after deactivation
      (Herzog & Leonard 2002); fitted'
  titin_slip_force:
    value: 10.0
    unit: N
    bounds:
    - 0.5
    - 60.0
    fit: true
    source: 'starting point, assumed: half the muscle''s peak isometric force; fitted
      (titin_slip)'
  titin_activation_stiffening:
    value: 1.0
    unit: '1'
    bounds:
    - 0.0
    - 10.0
    fit: true
    source: 'starting point, assumed: titin twice as stiff when fully activated; fitted
      (titin_activation)'
  ce_memory_gain:
    value: 1.0
    unit: '1'
    bounds:
    - 0.01
    - 20.0
    fit: true
    source: starting point, assumed; fitted (ce_memory)
  ce_memory_max:
    value: 0.2
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: starting point, assumed; fitted (ce_memory)
  ce_memory_time_constant:
    value: 2.0
    unit: s
    bounds:
    - 0.1
    - 30.0
    fit: true
    source: 'starting point, assumed: a few seconds, as the hold''s fall; fitted (ce_memory)'
  nonuniformity_gain:
    value: 0.5
    unit: '1'
    bounds:
    - 0.01
    - 1.0
    fit: true
    source: starting point, assumed; fitted (nonuniformity)
  nonuniformity_max:
    value: 0.1
    unit: '1'
    bounds:
    - 0.005
    - 0.5
    fit: true
    source: starting point, assumed; fitted (nonuniformity)
  nonuniformity_recovery_time_constant:
    value: 1.0
    unit: s
    bounds:
    - 0.05
    - 30.0
    fit: true
    source: starting point, assumed; fitted (nonuniformity)
  titin_slow_pool_share:
    value: 0.5
    unit: '1'
    bounds:
    - 0.0
    - 0.95
    fit: true
    source: 'starting point, assumed: half the bound titin in the slow pool; fitted
      (titin_slow_pool). Upper bound: a fast pool remains'
  titin_slow_pool_release_time_constant:
    value: 30.0
    unit: s
    bounds:
    - 1.0
    - 300.0
    fit: true
    source: 'starting point, assumed: six times titin_release_time_constant''s start;
      fitted (titin_slow_pool)'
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
    source: starting point, assumed; fitted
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
    source: starting point, assumed; fitted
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
    source: 'starting point, assumed: half the peak isometric force per optimal length
      of sliding; fitted (pevk_binding)'
  pevk_release_time_constant:
    value: 5.0
    unit: s
    bounds:
    - 0.01
    - 100.0
    fit: true
    source: 'starting point: as titin_release_time_constant (passive force enhancement
      lasts seconds); fitted (pevk_binding)'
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
