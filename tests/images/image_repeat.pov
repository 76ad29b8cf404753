// Tests: repeat and offset in image_map, bump_map and material_map (the image's size times the repeat factors, shifted by the offset in image units), with once, interpolate 2 and map_type 1; bump_map and material_map take map_type and interpolate values image_map refuses (map_type 3 maps as planar).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.7, 1.15, -4.2> look_at <1.7, 1.15, 0> angle 50 }
light_source { <-3, 5, -6> rgb 1 }
light_source { <6, -2, -4> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { ambient 0.2 diffuse 0.7 phong 0.4 phong_size 30 }
#declare P = pigment { rgb <0.9, 0.85, 0.7> }
#declare A = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { F } }
#declare B = texture { pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> scale 0.07 } finish { F } }
#declare C = texture { pigment { rgb <0.2, 0.8, 0.3> } finish { F } }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" repeat <2, 3> offset <0.25, 0.1> } } finish { F } translate <0.03, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgba8.png" offset <0.3, -0.2> once interpolate 2 } } finish { F } translate <1.17, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/hf-grey16.png" repeat <1.5, 2> offset <0.1, 0.3> bump_size 2 } } translate <2.31, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { P } finish { F } normal { bump_map { png "tests/image-files/rgb16.png" map_type 3 interpolate 2 bump_size 2 } } translate <0.03, 0.07, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/palette.png" repeat <0.5, 2> offset <0.2, 0.2> texture { A } texture { B } texture { C } } } translate <1.17, 0.07, 0> }
sphere { 0, 0.5 pigment { image_map { png "tests/image-files/rgb8.png" map_type 1 repeat <2, 1> offset <0.1, 0> } rotate <20, 30, 0> } finish { F } translate <2.81, 0.57, 0> }
