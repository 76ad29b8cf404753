// Tests: image_map interpolate 2 (bilinear), 3 (normalised distance) and 4 (bicubic), repeating and once, magnified so each image pixel covers many screen pixels.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" interpolate 2 } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" interpolate 3 } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" interpolate 4 } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgba8.png" interpolate 2 } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" interpolate 2 once } scale 0.5 translate <0.25, 0.25, 0> } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" interpolate 4 once } scale 0.5 translate <0.25, 0.25, 0> } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/grey4.png" interpolate 2 } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette.png" interpolate 4 } scale 0.37 rotate 20*z } finish { Flat } translate <3.3, 0, 0> }
