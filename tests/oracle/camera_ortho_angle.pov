// Tests: orthographic camera with angle: the view width follows from angle, and right/up are rescaled by the look_at distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1.9, 3.1, -5.3> right x*4/3 up y angle 50 look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.1, 0.9, 0.3>, 0.9 pigment { rgb <0.3, 0.7, 0.4> } finish { phong 0.6 } }
sphere { < 1.0, 0.5, -0.5>, 0.5 pigment { rgb <0.8, 0.3, 0.7> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
