// pattern_objects.pov: patterned objects under a light: object and pattern transforms together.
#version 3.7;
camera { location <0, 2, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.3 scale 0.7 } }
sphere { 0, 1 pigment { marble turbulence 0.8 color_map { [0 rgb <0.9,0.9,0.8>] [0.7 rgb <0.5,0.4,0.3>] [1 rgb <0.2,0.1,0.1>] } scale 0.5 rotate z*30 } translate <-2.2, 0, 0> }
sphere { 0, 1 pigment { wood turbulence 0.05 color_map { [0 rgb <0.8,0.5,0.2>] [1 rgb <0.4,0.2,0.05>] } scale 0.15 rotate x*80 } scale <1,1.2,1> rotate y*40 }
sphere { 0, 1 pigment { granite color_map { [0 rgb 0.1] [0.4 rgb 0.6] [1 rgb 1] } } finish { phong 0.5 } scale 0.8 translate <2.2, -0.2, 0> }
box { -0.5, 0.5 pigment { agate scale 0.3 } rotate <30, 20, 0> translate <0, 2.2, 1> }
