// Tests: bump_map from PNG: an 8-bit grey (through POV-Ray's grey table) and a 16-bit colour (their greys) with bump_size, interpolate 2 and 4, a palette with use_index and use_color, once, map_type 1 on a sphere, the amount after the block, under scale and rotate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.7, 1.15, -4.2> look_at <1.7, 1.15, 0> angle 50 }
light_source { <-3, 5, -6> rgb 1 }
light_source { <6, -2, -4> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { ambient 0.05 diffuse 0.7 phong 0.6 phong_size 30 }
#declare P = pigment { rgb <0.9, 0.85, 0.7> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/hf-grey8.png" bump_size 3 } } translate <0.03, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/rgb16.png" interpolate 2 bump_size 2 } } translate <1.17, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/palette.png" use_index bump_size 0.3 } } translate <2.31, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/palette.png" use_color interpolate 4 } 1.5 } translate <0.03, 0.07, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/hf-grey16.png" once bump_size 2 } scale 0.6 translate <0.17, 0.21, 0> } translate <1.17, 0.07, 0> }
sphere { 0, 0.5 pigment { P } finish { F } normal { bump_map { png "tests/image-files/hf-rgb8.png" map_type 1 interpolate 2 bump_size 4 } rotate <20, 30, 0> } translate <2.81, 0.57, 0> }
