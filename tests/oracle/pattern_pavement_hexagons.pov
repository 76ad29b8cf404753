// Tests: the pavement pattern with number_of_sides 6 (polyhexes): 1 to 5 tiles, patterns from the first to the last of their size (22 pentahexes), form 0 to 2 (4 is 1), interior 0 to 2; exterior, which hexagons do not use; through a colour map with sharp steps and with a wave type and frequency.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7.4, -2.3> look_at <0, 0, 0.15> right x*4/3 angle 82 }
light_source { <3, 30, -20> color rgb 1 }
#declare M = color_map { [0 rgb <0.9,0.2,0.1>] [0.3 rgb <1,0.9,0.2>] [0.3 rgb <0.2,0.6,0.3>] [0.62 rgb <0.1,0.3,0.8>]
  [0.62 rgb <0.95,0.95,0.9>] [0.85 rgb <0.6,0.3,0.7>] [1 rgb 0.1] }
box { <-5.95, -1, 1.4>, <-3.05, 0, 3.8>
  pigment { pavement number_of_sides 6 number_of_tiles 1 color_map { M } scale 0.33 rotate y*-23.7 translate <-4.487, 0, 2.621> } }
box { <-2.95, -1, 1.4>, <-0.05, 0, 3.8>
  pigment { pavement number_of_sides 6 number_of_tiles 2 interior 1 color_map { M } scale 0.33 rotate y*-2.7 translate <-1.487, 0, 2.621> } }
box { <0.05, -1, 1.4>, <2.95, 0, 3.8>
  pigment { pavement number_of_sides 6 number_of_tiles 3 pattern 2 form 1 interior 2 color_map { M } scale 0.33 rotate y*18.3 translate <1.513, 0, 2.621> } }
box { <3.05, -1, 1.4>, <5.95, 0, 3.8>
  pigment { pavement number_of_sides 6 number_of_tiles 3 pattern 3 form 2 exterior 2 color_map { M } scale 0.33 rotate y*39.3 translate <4.513, 0, 2.621> } }
box { <-5.95, -1, -1.2>, <-3.05, 0, 1.2>
  pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 1 form 4 color_map { M } scale 0.33 rotate y*-31.5 translate <-4.487, 0, 0.021> } }
box { <-2.95, -1, -1.2>, <-0.05, 0, 1.2>
  pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 4 form 2 interior 1 color_map { M } scale 0.33 rotate y*-10.5 translate <-1.487, 0, 0.021> } }
box { <0.05, -1, -1.2>, <2.95, 0, 1.2>
  pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 7 interior 2 exterior 1 color_map { M } scale 0.33 rotate y*10.5 translate <1.513, 0, 0.021> } }
box { <3.05, -1, -1.2>, <5.95, 0, 1.2>
  pigment { pavement number_of_sides 6 number_of_tiles 5 pattern 1 form 1 interior 1 color_map { M } scale 0.33 rotate y*31.5 translate <4.513, 0, 0.021> } }
box { <-5.95, -1, -3.8>, <-3.05, 0, -1.4>
  pigment { pavement number_of_sides 6 number_of_tiles 5 pattern 8 form 2 interior 2 color_map { M } scale 0.33 rotate y*-39.3 translate <-4.487, 0, -2.579> } }
box { <-2.95, -1, -3.8>, <-0.05, 0, -1.4>
  pigment { pavement number_of_sides 6 number_of_tiles 5 pattern 12 form 1 color_map { M } scale 0.33 rotate y*-18.3 translate <-1.487, 0, -2.579> } }
box { <0.05, -1, -3.8>, <2.95, 0, -1.4>
  pigment { pavement number_of_sides 6 number_of_tiles 5 pattern 17 form 2 interior 1 triangle_wave frequency 2 color_map { M } scale 0.33 rotate y*2.7 translate <1.513, 0, -2.579> } }
box { <3.05, -1, -3.8>, <5.95, 0, -1.4>
  pigment { pavement number_of_sides 6 number_of_tiles 5 pattern 22 interior 2 color_map { M } scale 0.33 rotate y*23.7 translate <4.513, 0, -2.579> } }
