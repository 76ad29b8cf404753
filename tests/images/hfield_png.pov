// Tests: height_field from PNG: 8-bit grey (POV-Ray's grey table rounds some values down), 16-bit grey, 8-bit colour (red high byte, green low), 16-bit colour (its grey), palette indices (index * 256); the type named and guessed from the name.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.73, 2.9, -2.35> look_at <1.73, 0.05, 0.83> angle 52 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <5, 3, -2> rgb 0.35 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare T = texture { pigment { rgb <0.85, 0.75, 0.55> } finish { ambient 0.1 diffuse 0.8 phong 0.3 } }
height_field { png "tests/image-files/hf-grey8.png" texture { T } translate <0, 0, 1.07> }
height_field { png "tests/image-files/hf-grey16.png" texture { T } translate <1.13, 0, 1.07> }
height_field { "tests/image-files/hf-rgb8.png" texture { T } translate <2.26, 0, 1.07> }
height_field { png "tests/image-files/hf-rgb16.png" texture { T } translate <0.57, 0, -0.03> }
height_field { png "tests/image-files/hf-palette.png" texture { T } scale <1, 0.7, 1> translate <1.7, 0, -0.03> }
