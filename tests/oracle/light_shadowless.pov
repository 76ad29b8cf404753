// Tests: shadowless light: no shadow ray and no phong/specular highlight from it (only diffuse); a normal light beside it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.3, -5.1> look_at <0, 0.7, 0> }
light_source { <-4.1, 5.2, -3.3> rgb <0.9, 0.8, 0.6> shadowless }
light_source { < 3.7, 4.9, -1.9> rgb <0.3, 0.3, 0.5> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.8 specular 0.4 } }
sphere { <-1.9, 0.5, 1.3>, 0.5 pigment { rgb <0.2, 0.6, 0.8> } finish { phong 0.8 } }
plane { y, 0 pigment { rgb 0.8 } }
