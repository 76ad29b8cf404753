// Tests: height_field { function W, H { ... } }: a float function (sampled at <i/(W-1), j/(H-1), 0>, the image's top row at the far edge, so y = 1 is the front) and pigment functions (their grey, through POV-Ray's 16-bit colour image), with smooth.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.7, -2.6> look_at <0.3, 0.1, 0.35> angle 52 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <5, 3, -2> rgb 0.35 shadowless }
background { rgb <0.1, 0.1, 0.15> }
#declare T = texture { pigment { rgb <0.85, 0.75, 0.55> } finish { ambient 0.1 diffuse 0.8 phong 0.3 } }
height_field { function 37, 23 { 0.15 + 0.7 * x * x * (1 - 0.6 * y) + 0.1 * sin(y * 11) } texture { T } translate <-1.1, 0, 0.5> }
height_field { function 30, 30 { pigment { gradient x color_map { [0 rgb 0.1] [0.5 rgb <0.9, 0.2, 0.5>] [1 rgb 0.3] } scale 0.53 } } texture { T } scale <1, 0.6, 1> translate <0.15, 0, 0.5> }
height_field { function 48, 32 { pigment { checker rgb 1 rgb 0.25 scale 0.237 } } smooth texture { T } scale <1.3, 0.3, 0.8> translate <-0.5, 0, -0.55> }
