// Tests: the image gamma keyword (1.0, 2.2, srgb, 1.8) and premultiplied in a 3.7 scene whose working space is sRGB (assumed_gamma srgb).
#version 3.7;
global_settings { assumed_gamma srgb }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" gamma 1.0 } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" gamma 2.2 } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8-linear.png" gamma srgb } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "tests/image-files/rgb8.ppm" gamma srgb } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "tests/image-files/rgb16.ppm" gamma 1.8 } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgba8.png" premultiplied on } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/rgb8.tga" gamma 1.0 } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { exr "tests/image-files/rgb.exr" gamma 2.2 } } finish { Flat } translate <3.3, 0, 0> }
