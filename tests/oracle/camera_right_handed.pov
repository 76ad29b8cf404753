// Tests: camera with right -x (right-handed view) and look_at: the image is mirrored left to right, sign of right kept through look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.7, 2.4, -5.6> up y right -x*4/3 look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.3, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.3, 0.1> } }
sphere { < 1.2, 0.5, -0.4>, 0.5 pigment { rgb <0.1, 0.5, 0.9> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
