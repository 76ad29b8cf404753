// Tests: slope_map: Hermite curves through point/slope pairs reshape gradient, bozo and onion slopes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
plane { y, -1.01 pigment { rgb <0.8, 0.7, 0.6> } normal { gradient x 1 slope_map { [0 <0,1>] [0.5 <1,0>] [1 <0,-1>] } scale 0.31 } }
sphere { <-0.9, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } normal { bozo 1.2 slope_map { [0 <0.2,0>] [0.4 <0.5,2>] [0.7 <0.8,-1>] [1 <0.1, 0>] } scale 0.25 } }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.8 } normal { onion 0.8 slope_map { [0 <0,0>] [1 <1,0>] } scale 0.37 translate <0.1,0.2,0.05> } }
