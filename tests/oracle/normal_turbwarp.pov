// Tests: turbulence and warps on normals move the point (never the normal): warp turbulence, classic turbulence, repeat flip.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
plane { y, -1.01 pigment { rgb <0.8, 0.7, 0.6> } normal { bumps 0.6 scale 0.37 warp { turbulence 0.5 } } }
sphere { <-0.9, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } normal { ripples 0.8 turbulence 0.4 scale 0.5 } }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.8 } normal { gradient x 0.8 warp { repeat x*0.3 flip x } scale 0.4 turbulence 0.2 } }
