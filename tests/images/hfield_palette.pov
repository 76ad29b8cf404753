// Tests: height_field from palette files, whose heights are the indices times 256: a GIF, a colour-mapped Targa, POV-Ray's pot file (a GIF whose right half holds each height's low byte), and an 8-bit grey Targa, which POV-Ray holds as colour (red the high byte, green the low); smooth and water_level on two of them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.73, 2.9, -2.35> look_at <1.73, 0.05, 0.83> angle 52 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <5, 3, -2> rgb 0.35 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare T = texture { pigment { rgb <0.6, 0.8, 0.55> } finish { ambient 0.1 diffuse 0.8 phong 0.3 } }
height_field { gif "tests/image-files/hf.gif" texture { T } translate <0, 0, 1.07> }
height_field { tga "tests/image-files/hf-palette.tga" texture { T } translate <1.13, 0, 1.07> }
height_field { pot "tests/image-files/hf.pot" texture { T } translate <2.26, 0, 1.07> }
height_field { tga "tests/image-files/hf-grey8.tga" texture { T } scale <1, 0.01, 1> translate <0, 0, -0.03> }
height_field { pot "tests/image-files/hf.pot" smooth water_level 0.3 texture { T } translate <1.13, 0, -0.03> }
height_field { "tests/image-files/hf.gif" smooth texture { T } translate <2.26, 0, -0.03> }
