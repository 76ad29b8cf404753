// Tests: image_map alpha: RGBA 8/16, grey+alpha, a palette with tRNS, filter and transmit per palette index and all, transmit all on an RGB image, over a checkered wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
plane { z, 0.5 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.5, 0.9> scale 0.2371 } finish { Flat } }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgba8.png" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgba16.png" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/greya8.png" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette-alpha.png" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette.png" filter 0, 0.8 transmit 2, 0.6 transmit 5, 1 } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette-alpha.png" transmit all 0.3 } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" transmit all 0.5 filter all 0.2 } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette-alpha.png" filter all 0.4 transmit 3, 0.5 } } finish { Flat } translate <3.3, 0, 0> }
