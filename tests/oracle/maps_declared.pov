// Tests: declared texture_map, normal_map and slope_map identifiers, used by name inside the map blocks (and a colour_map beside them).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.9, -4.6> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare TM = texture_map { [0.3 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 }] [0.7 pigment { rgb <0.2, 0.5, 0.9> } normal { bumps 0.5 scale 0.1 }] }
#declare NM = normal_map { [0.2 bumps 0.6 scale 0.1] [0.8 dents 0.9 scale 0.2] }
#declare SM = slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] }
plane { y, -1.01 pigment { checker rgb <0.8, 0.7, 0.6> rgb <0.5, 0.45, 0.4> scale 0.5 translate 0.013 } }
sphere { <-1.2, 0.02, 0.2>, 0.9 texture { gradient x texture_map { TM } scale 0.7 translate 0.013 } }
sphere { <0.9, 0.02, 0.4>, 0.85 pigment { rgb <0.8, 0.75, 0.6> } normal { gradient y normal_map { NM } scale 0.6 } }
sphere { <0.1, -0.55, -1.5>, 0.45 pigment { rgb <0.3, 0.8, 0.3> } normal { gradient x 1 slope_map { SM } scale 0.2 } }
