# ramp_protocol_node parameters (real time, to the muscle of config/nodes/muscle_node.yaml):
#   .venv/bin/ramp_protocol_node --ros-args --params-file config/nodes/ramp_protocol_node.yaml
# For a deterministic replay faster than real time, use wfm_ros.replay (drive_clock: true).
ramp_protocol_node:
  ros__parameters:
    protocol: protocols/herzog_leonard_2002_fig7.yaml   # relative to config/, or a path
    parameter_set: parameter_sets/fitted/wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2.yaml   # the muscle node's set: its reference_length anchors the lengths
    muscles: [soleus]
    aggregate_inputs: false
    drive_clock: false
    reset_between_trials: true
    reset_service: /muscle_node/reset
    expected_subscribers: 1
    start_timeout_s: 30.0                            # s
    response_timeout_s: 5.0                          # s (lockstep only)
