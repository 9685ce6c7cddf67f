# Hand-written protocol. Lengths are changes from the parameter set's reference_length.
name: ramp_stretch
description: Isovelocity ramp stretch of an active muscle, 0 -> 2 mm at 10 mm/s, with its isometric reference
  at 2 mm.
source: generic
sample_rate:
  value: 1000
  unit: Hz
rest_between_trials:
  value: 1.0
  unit: s
trials:
- id: stretch
  kind: active_stretch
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
      value: 2.2
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 10.0
      unit: mm/s
    end_length_change:
      value: 2.0
      unit: mm
- id: isometric_2mm
  kind: isometric
  duration:
    value: 3.0
    unit: s
  start_length_change:
    value: 2.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.2
      unit: s
    activation: 1.0
  ramps: []
