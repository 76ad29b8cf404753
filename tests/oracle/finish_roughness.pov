// Tests: finish roughness (0.3, 0.05 default, 0.002) with specular 0.8.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.1, -6.3> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { specular 0.8 roughness 0.3 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.8, 0.3> } finish { specular 0.8 roughness 0.05 } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.8 roughness 0.002 } }
plane { y, 0 pigment { rgb 0.7 } }
