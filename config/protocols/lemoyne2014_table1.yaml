# Hand-written protocol. Lengths are changes from the parameter set's reference_length.
name: lemoyne2014_table1
description: The six isovelocity stretches of active mouse soleus of LeMoyne et al. 2014, Table I (27,
  24, 20, 14, 10, 5 mm/s). The paper gives the speeds only; the stretch amplitude (1 mm), the timing (activation
  from 0.2 s, ramp at 1.0 s, deactivation at 2.5 s) and the isometric reference at the final length are
  assumptions. No measured data exist for this protocol in data/.
source: LeMoyne R, Petak J, Tester J, Nishikawa K (2014), Table I
sample_rate:
  value: 1000
  unit: Hz
rest_between_trials:
  value: 1.0
  unit: s
trials:
- id: trial1_27mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 27.0
      unit: mm/s
    end_length_change:
      value: 1.0
      unit: mm
- id: trial2_24mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 24.0
      unit: mm/s
    end_length_change:
      value: 1.0
      unit: mm
- id: trial3_20mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 20.0
      unit: mm/s
    end_length_change:
      value: 1.0
      unit: mm
- id: trial4_14mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 14.0
      unit: mm/s
    end_length_change:
      value: 1.0
      unit: mm
- id: trial5_10mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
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
      value: 1.0
      unit: mm
- id: trial6_5mm_s
  kind: active_stretch
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 0.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps:
  - start:
      value: 1.0
      unit: s
    velocity:
      value: 5.0
      unit: mm/s
    end_length_change:
      value: 1.0
      unit: mm
- id: isometric_1mm
  kind: isometric
  duration:
    value: 3.5
    unit: s
  start_length_change:
    value: 1.0
    unit: mm
  stimulation:
    start:
      value: 0.2
      unit: s
    end:
      value: 2.5
      unit: s
    activation: 1.0
  ramps: []
