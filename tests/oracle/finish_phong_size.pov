// Tests: finish phong_size (5, 40 default, 200; 200 uses the small-value cut-off) with phong 0.8.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.1, -6.3> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.8 phong_size 5 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.8 phong_size 40 } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.8 phong_size 200 } }
plane { y, 0 pigment { rgb 0.7 } }
