// Tests: pavement as a normal (its slope sampled like any pattern's, with the bump amount after it, bump_size and a slope_map), and as a patterned texture with a texture_map, each number_of_sides once.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.2, -5.1> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
plane { y, -1.01 pigment { rgb <0.8, 0.7, 0.6> } finish { specular 0.4 }
  normal { pavement 0.7 number_of_sides 4 number_of_tiles 5 pattern 7 form 2 interior 2 scale 0.31 translate <0.11, 0, 0.13> } }
sphere { <-1.2, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 }
  normal { pavement number_of_tiles 6 pattern 3 exterior 2 bump_size 1.2 scale 0.23 rotate <10, 20, 0> } }
sphere { <1.15, 0.02, 0.3>, 0.9 pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.8 }
  normal { pavement number_of_sides 6 number_of_tiles 4 pattern 2 form 1 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] }
    scale 0.17 rotate <-20, 10, 0> } }
box { <-0.5, -1, -2.2>, <0.6, -0.4, -1.1>
  texture { pavement number_of_sides 3 number_of_tiles 5 pattern 2 interior 1
    texture_map { [0.3 pigment { rgb <0.9, 0.9, 0.6> } finish { phong 0.5 }] [0.4 pigment { rgb <0.2, 0.3, 0.1> } normal { bumps 0.4 scale 0.05 }] }
    scale 0.2 rotate y*25 translate <0.01, 0, 0.03> } }
