// Tests: material_map: a palette image's indices pick textures (more indices than textures wrap modulo their number), a colour image's red times 255 does, once (texture 0 off the image), map_type 1 on a sphere, layered and patterned textures as entries, transforms of the whole map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.7, 1.15, -4.2> look_at <1.7, 1.15, 0> angle 50 }
light_source { <-3, 5, -6> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare A = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
#declare B = texture { pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> scale 0.07 } }
#declare C = texture { pigment { rgb <0.2, 0.8, 0.3> } normal { bumps 0.6 scale 0.05 } }
#declare D = texture { pigment { rgb 0.8 } } texture { pigment { gradient x color_map { [0 rgbt <1, 0, 0, 0.5>] [1 rgbt <0, 0, 1, 0.9>] } scale 0.13 } }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/palette.png" texture { A } texture { B } texture { C } texture { D } } } translate <0.03, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/rgb8.png" texture { A } texture { B } texture { C } } } translate <1.17, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/palette.png" once texture { B } texture { A } texture { C } texture { D } texture { A } texture { C } } scale 0.6 translate <0.2, 0.17, 0> } translate <2.31, 1.23, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/palette.png" interpolate 2 texture { A } texture { C } } rotate 20*z } translate <0.03, 0.07, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "tests/image-files/hf-palette.png" texture { A } texture { B } texture { C } texture { D } } } translate <1.17, 0.07, 0> }
sphere { 0, 0.5 texture { material_map { png "tests/image-files/palette.png" map_type 1 texture { A } texture { B } texture { C } } rotate <20, 30, 0> } translate <2.81, 0.57, 0> }
