// Tests: image_pattern in pigments (default and explicit colour_map, use_alpha on an RGBA image and on one without alpha, where the red is taken, a palette with use_index, which POV-Ray reads as the grey), in a normal (with its amount) and a texture_map, with interpolate 2 and 4, once (value 0 off the image), map_type 1 on a sphere, repeat and offset, gamma, turbulence and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.7, 0.99, -4.9> look_at <1.7, 0.99, 0> angle 50 }
light_source { <-3, 5, -6> rgb 1 }
light_source { <6, -2, -4> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare F = finish { ambient 0.2 diffuse 0.7 phong 0.4 phong_size 30 }
#declare CM = color_map { [0 rgb <0.1, 0.2, 0.8>] [0.5 rgb <0.9, 0.9, 0.2>] [1 rgb <0.9, 0.2, 0.1>] }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { png "tests/image-files/rgb8.png" } } finish { F } translate <0.03, 1.63, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { png "tests/image-files/rgba8.png" use_alpha interpolate 2 } color_map { CM } } finish { F } translate <1.17, 1.63, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { "tests/image-files/rgb16.png" use_alpha } color_map { CM } } finish { F } translate <2.31, 1.63, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { png "tests/image-files/palette.png" use_index interpolate 4 } color_map { CM } } finish { F } translate <0.03, 0.49, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { png "tests/image-files/hf-grey16.png" gamma 2.2 once } color_map { CM } scale 0.6 translate <0.17, 0.21, 0> } finish { F } translate <1.17, 0.49, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { rgb <0.9, 0.85, 0.7> } finish { F } normal { image_pattern { png "tests/image-files/hf-grey8.png" interpolate 2 } 1.5 } translate <2.31, 0.49, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { image_pattern { png "tests/image-files/greya8.png" repeat <2, 1.5> offset <0.3, 0.1> } texture_map { [0.3 pigment { rgb <0.8, 0.3, 0.2> } finish { F }] [0.7 pigment { checker rgb 1 rgb 0.3 scale 0.09 } finish { F }] } } translate <0.03, -0.65, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_pattern { png "tests/image-files/rgb8.png" interpolate 2 } color_map { CM } turbulence 0.2 rotate 15*z } finish { F } translate <1.17, -0.65, 0> }
sphere { 0, 0.5 pigment { image_pattern { png "tests/image-files/rgb8-notag.png" map_type 1 interpolate 2 } color_map { CM } rotate <20, 30, 0> } finish { F } translate <2.81, -0.15, 0> }
