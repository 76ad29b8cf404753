// Tests: height_field from PGM (8 and 16 bits, taken as stored), PPM, TGA and a grey JPEG, and with a `gamma` that decodes the file first.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.73, 2.9, -2.35> look_at <1.73, 0.05, 0.83> angle 52 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <5, 3, -2> rgb 0.35 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare T = texture { pigment { rgb <0.6, 0.8, 0.55> } finish { ambient 0.1 diffuse 0.8 phong 0.3 } }
height_field { pgm "tests/image-files/hf-grey8.pgm" texture { T } translate <0, 0, 1.07> }
height_field { pgm "tests/image-files/hf-grey16.pgm" texture { T } translate <1.13, 0, 1.07> }
height_field { ppm "tests/image-files/hf-rgb8.ppm" texture { T } translate <2.26, 0, 1.07> }
height_field { tga "tests/image-files/hf-rgb8.tga" texture { T } translate <0, 0, -0.03> }
height_field { jpeg "tests/image-files/hf-grey8.jpg" texture { T } translate <1.13, 0, -0.03> }
height_field { png "tests/image-files/hf-grey16.png" gamma 2.2 texture { T } translate <2.26, 0, -0.03> }
