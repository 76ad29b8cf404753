// Tests: light colours outside [0,1]: a light brighter than white (values add unclipped) and a negative light that subtracts.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.2> look_at <0, 0.6, 0.3> }
light_source { <-3.7, 6.3, -4.9> rgb <2.2, 1.8, 1.2> }
light_source { <3.1, 2.9, -1.3> rgb <-0.4, -0.2, 0> }
sphere { <-0.8, 0.7, 0>, 0.7 pigment { rgb <0.3, 0.3, 0.4> } finish { phong 0.4 } }
sphere { < 1.1, 0.45, 0.4>, 0.45 pigment { rgb <0.5, 0.4, 0.2> } }
plane { y, 0 pigment { rgb 0.3 } }
