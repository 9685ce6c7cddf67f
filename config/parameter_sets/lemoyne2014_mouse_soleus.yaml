# Mouse soleus winding filament model of LeMoyne, Petak, Tester & Nishikawa (2014) and
# its linear-titin predecessor (Petak et al. 2013). Serves wfm-exp and wfm-linear.
# Values the paper states are marked so; everything it leaves open is marked
# "assumed" with the reasoning, and is a starting point rather than a measurement.
name: lemoyne2014_mouse_soleus
description: WFM parameters of LeMoyne et al. 2014 (exponential titin) and Petak et al. 2013 (linear titin).
options:
  # The paper's mechanism drawn literally (massless pulley, torque balance).
  wfm_topology: literal
  # The paper's CE: active force and the damper C_pd, no force-velocity curve.
  wfm_ce_law: damper
references:
  - "LeMoyne R, Petak J, Tester J, Nishikawa K (2014), Simulation of a computational winding filament model with an exponential spring to represent titin"
  - "Petak J et al. (2013) Proc. 37th ASB Annual Meeting; Dynamic Walking 2013"
parameters:
  series_stiffness:
    {value: 0.13, unit: N/mm, bounds: [0.005, 50.0], fit: false, source: "LeMoyne et al. 2014, Sec. III: K_ss"}
  ce_damping:
    {value: 0.003, unit: N/(mm/s), bounds: [0.00001, 1.0], fit: false, source: "LeMoyne et al. 2014, Sec. III: C_pd"}
  titin_exp_force_scale:
    {value: 1.0, unit: N, bounds: [0.001, 100.0], fit: false, source: "LeMoyne et al. 2014, Sec. IV: c"}
  titin_exp_rate:
    {value: 0.183, unit: 1/mm, bounds: [0.005, 2.0], fit: true, source: "LeMoyne et al. 2014, Sec. IV: optimal k"}
  titin_linear_stiffness:
    {value: 0.206, unit: N/mm, bounds: [0.001, 50.0], fit: true, source: "LeMoyne et al. 2014, Sec. IV: optimal linear K_ts (Petak 2013)"}
  max_isometric_force:
    {value: 0.25, unit: N, bounds: [0.01, 2.0], fit: false,
     source: "assumed: order of adult mouse soleus tetanic force in vitro (the paper does not state it)"}
  optimal_fiber_length:
    {value: 8.0, unit: mm, bounds: [3.0, 20.0], fit: false, source: "assumed: mouse soleus fibre length (not stated)"}
  series_slack_length:
    {value: 4.0, unit: mm, bounds: [0.5, 15.0], fit: false, source: "assumed: mouse soleus tendon (not stated)"}
  reference_length:
    {value: 12.0, unit: mm, bounds: [5.0, 30.0], fit: false, source: "assumed: optimal fibre length + series slack length"}
  activation_time_constant:
    {value: 0.03, unit: s, bounds: [0.002, 0.5], fit: false, source: "assumed: slow-twitch mouse muscle (not stated)"}
  deactivation_time_constant:
    {value: 0.06, unit: s, bounds: [0.002, 0.5], fit: false, source: "assumed: slow-twitch mouse muscle (not stated)"}
  titin_radius_ratio:
    {value: 1.0, unit: "1", bounds: [0.05, 20.0], fit: false, source: "assumed: r_ts = r_ce (the paper gives no radii)"}
  titin_release_time_constant:
    {value: 1.0, unit: s, bounds: [0.01, 100.0], fit: false, source: "assumed (not stated)"}
  active_fl_zero_short:
    {value: 0.524, unit: "1", bounds: [0.3, 0.7], fit: false, source: "assumed: sarcomere corners of Millard et al. 2023 (cat)"}
  active_fl_shallow_start:
    {value: 0.701, unit: "1", bounds: [0.5, 0.9], fit: false, source: "assumed: as above"}
  active_fl_plateau_start:
    {value: 0.965, unit: "1", bounds: [0.85, 0.99], fit: false, source: "assumed: as above"}
  active_fl_plateau_end:
    {value: 1.035, unit: "1", bounds: [1.01, 1.15], fit: false, source: "assumed: as above"}
  active_fl_zero_long:
    {value: 1.625, unit: "1", bounds: [1.3, 2.0], fit: false, source: "assumed: as above"}
  active_fl_shallow_slope:
    {value: 0.8616, unit: "1", bounds: [0.0, 2.0], fit: false, source: "OpenSim Millard2012 default"}
  passive_strain_at_one_norm_force:
    {value: 0.7, unit: "1", bounds: [0.2, 2.0], fit: false, source: "OpenSim Millard2012 default"}
  passive_shape:
    {value: 5.0, unit: "1", bounds: [0.5, 12.0], fit: false, source: "Thelen 2003, k_PE"}
  passive_relaxation_fraction:
    {value: 0.0, unit: "1", bounds: [0.0, 0.9], fit: false, source: "assumed elastic: the paper has no passive element, ours (added) has no relaxation"}
  passive_relaxation_time_constant:
    {value: 1.0, unit: s, bounds: [0.05, 30.0], fit: false, source: "unused while the relaxation fraction is 0"}
