// snell-test: +A0.3 +AM2 +R1 -J
// Tests: antialiasing method 2 at depth 1: every pixel is the mean of its 4 corners, never subdivided.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.4, -5.9> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.1> } finish { phong 0.7 } }
sphere { < 1.1, 0.6, -0.5>, 0.6 pigment { rgb <0.2, 0.5, 1> } finish { reflection 0.4 } }
plane { y, 0 pigment { checker rgb 0.95 rgb 0.05 scale 0.71 translate <0.13, 0, 0.29> } }
