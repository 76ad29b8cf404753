// Tests: the oracle harness itself: a lit sphere on a plane compared as linear 16-bit images.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.1, 1.7, -4.6> look_at <0, 0.9, 0> }
light_source { <-3.3, 5.7, -4.1> rgb 1 }
sphere { <0.05, 1, 0.1>, 1 pigment { rgb <0.3, 0.7, 0.4> } }
plane { y, 0 pigment { rgb <0.8, 0.75, 0.6> } }
