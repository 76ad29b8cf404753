// Tests: image files in a 3.6 scene with assumed_gamma 2.2: PNG chunks (sRGB, gAMA 1.0 and 1.8) are decoded and re-encoded to the working gamma, files without one pass unchanged.
#version 3.6;
global_settings { assumed_gamma 2.2 }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb16.png" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8-notag.png" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8-linear.png" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8-gamma18.png" } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/grey8.png" } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/grey16.png" } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/grey4.png" } } finish { Flat } translate <3.3, 0, 0> }
