# muscle_node parameters: .venv/bin/muscle_node --ros-args --params-file config/nodes/muscle_node.yaml
# (in a Jazzy workspace: ros2 run wfm_ros muscle_node --ros-args --params-file
#  $(ros2 pkg prefix wfm_ros)/share/wfm_ros/config/nodes/muscle_node.yaml)
# Physical parameters may be overridden here too, in SI units (e.g. max_isometric_force: 25.0).
muscle_node:
  ros__parameters:
    model: wfm-linear                                            # wfm-exp, wfm-linear, series-titin, hill
    parameter_set: parameter_sets/fitted/wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2.yaml   # relative to config/, or a path
    topology: ""                                                 # "" = the set's options.wfm_topology
    muscles: [soleus]                                            # topics under each name: soleus/activation ...
    rate_hz: 1000.0                                              # Hz
    step_on: timer                                               # timer, or input (one step per inputs message)
    per_muscle_topics: true
    aggregate_topics: true                                       # inputs / inputs_stamped in, states out
    joint_state_topics: true                                     # muscle_states, muscle_forces, muscle_activation
    tick_priority: 0                                             # 1-99: SCHED_FIFO tick thread (root or rtprio)
    input_timeout_s: 0.5                                         # s
    diagnostics_period_s: 1.0                                    # s
