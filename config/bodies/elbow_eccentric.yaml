name: elbow_eccentric
description: >
  A loaded elbow lowered against activated flexors, then held. MyoSuite's one-dof elbow
  (myoelbow) starts flexed at 110 deg with its flexors (biceps long and short heads,
  brachialis) at activation 0.5 and an external extending torque of 12 N*m at the
  elbow (a weight in the hand); at 0.5 s the torque doubles within 0.1 s, and the
  flexors are stretched while active as the elbow extends, until their force, enhanced
  or not, holds the load. The triceps stay MuJoCo's own muscles, at zero excitation
  (their passive force only). docs/bodies.md shows the run with titin and without.
model: myoelbow
driven_muscles: [BIClong, BICshort, BRA]
duration: {value: 8.0, unit: s}
initial_positions:
  r_elbow_flex: {value: 110, unit: deg}
activation:
  time: {values: [0.0], unit: s}
  muscles:
    BIClong: [0.5]
    BICshort: [0.5]
    BRA: [0.5]
joint_loads:
  time: {values: [0.0, 0.5, 0.6], unit: s}
  unit: N*m
  joints:
    r_elbow_flex: [-12.0, -12.0, -24.0]
