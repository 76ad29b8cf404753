// Tests: orthographic camera with explicit right/up (parallel rays, sizes independent of distance).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <3.1, 4.2, -5.3> right x*6.4 up y*4.8 look_at <0, 0.7, 0> }
light_source { <-4, 9, -3> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.7, 0.1> } }
sphere { <-1.7, 0.6, 2.4>, 0.6 pigment { rgb <0.1, 0.6, 0.8> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.25 } }
