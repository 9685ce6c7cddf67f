# Hand-written protocol. Lengths are changes from the parameter set's reference_length.
name: isometric
description: 'Isometric tetanus at the reference length: activation on from 0.2 s to 2.0 s.'
source: generic
sample_rate:
  value: 1000
  unit: Hz
rest_between_trials:
  value: 1.0
  unit: s
trials:
- id: isometric
  kind: isometric
  duration:
    value: 3.0
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.0
      unit: s
    activation: 1.0
  ramps: []
