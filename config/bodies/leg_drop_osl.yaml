name: leg_drop_osl
description: >
  MyoSuite's legs with the Open Source Leg prosthesis on the right (osl), let go from
  its `stand` keyframe: our muscles drive the left ankle's and knee's muscles (soleus,
  the gastrocnemii and tibialis anterior; the vasti and rectus femoris) at a constant
  co-activation, every other muscle stays MuJoCo's at zero excitation and the
  prosthesis' motors unpowered. Nothing holds the posture, so the body falls: the run
  says when (the pelvis below half its starting height), and every muscle force stays
  a pull. A test of a free-standing body's contact and of the muscles under the load of
  a fall, not a standing controller.
model: osl
driven_muscles: [soleus_l, gasmed_l, gaslat_l, tibant_l, vasmed_l, vaslat_l, vasint_l, recfem_l]
duration: {value: 2.0, unit: s}
keyframe: stand
activation:
  time: {values: [0.0], unit: s}
  muscles:
    soleus_l: [0.3]
    gasmed_l: [0.3]
    gaslat_l: [0.3]
    tibant_l: [0.3]
    vasmed_l: [0.3]
    vaslat_l: [0.3]
    vasint_l: [0.3]
    recfem_l: [0.3]
