// Tests: camera angle (horizontal field of view) with right x*4/3 and look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 1.6, -6.2> right x*4/3 up y angle 38 look_at <0, 0.9, 0> }
light_source { <5, 8, -4> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.3, 0.4, 0.9> } }
sphere { <-2.1, 0.7, 1.3>, 0.7 pigment { rgb <0.9, 0.9, 0.2> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
