// Tests: normal { facets }: normals snapped to random cell points (size), and coords (the point's cells).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
plane { y, -1.01 pigment { rgb <0.8, 0.7, 0.6> } normal { facets 0.6 size 0.13 } }
sphere { <-0.9, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } normal { facets size 0.05 } }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.8 } normal { facets coords 0.6 scale 0.29 } }
