"""Muscles in a body: our models driving a MuJoCo (MyoSuite) musculoskeletal model.

`architecture`: each muscle's peak force, optimal fibre length, tendon slack length and
pennation, read from MuJoCo muscle actuators or OpenSim .osim muscles. `scaling`: a
parameter set scaled to one such muscle. `mujoco_body`: the coupling, our force applied
as the actuator's force at every MuJoCo step. `protocol`: what a run of a body does
(activations, loads, starting posture), as data. `run`: a body run, recorded.
Importing this package needs MuJoCo only when a body is built.
"""
