// Tests: image files of every raw type (PPM, PGM, TGA, TIFF) in a 3.7 scene with assumed_gamma 2.2: PPM, PGM and TIFF as stored, TGA decoded as sRGB then encoded to gamma 2.2.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "tests/image-files/rgb8.ppm" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/rgb16.ppm" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "tests/image-files/plain.ppm" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { pgm "tests/image-files/grey8.pgm" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/grey16.pgm" } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/rgb8.tga" } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tiff "tests/image-files/rgb8.tif" } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/rgb8.tif" interpolate 2 } } finish { Flat } translate <3.3, 0, 0> }
