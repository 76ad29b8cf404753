// Tests: height_field as a solid: intersection and difference with spheres and boxes (its inside test: below the surface, water as the floor), inverse, and a shape clipped_by a height field.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.1, 2.4, -3.0> look_at <0.1, 0.2, 0.2> angle 50 }
light_source { <-3, 6, -4> rgb 1 }
light_source { <4, 2, -3> rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare HF = height_field { png "tests/image-files/hf-grey16.png" water_level 0.2 translate <-0.5, 0, -0.5> scale <1.4, 0.7, 1.4> }
intersection { object { HF } sphere { <0, 0.1, 0>, 0.62 } pigment { rgb <0.9, 0.6, 0.4> } translate <-0.95, 0, 0.3> }
difference { box { <-0.61, -0.2, -0.61>, <0.63, 0.5, 0.62> } object { HF } pigment { rgb <0.4, 0.8, 0.5> } translate <0.9, 0, 0.35> }
intersection { box { <-0.5, -0.3, -0.3>, <0.5, 0.9, 0.3> } object { HF inverse } pigment { rgb <0.5, 0.6, 0.9> } translate <0.05, 0, -1.05> }
sphere { <0.03, 0.2, 0.01>, 0.33 clipped_by { object { HF } } pigment { rgb <0.9, 0.9, 0.3> } translate <0, 0.15, 1.3> }
plane { y, -0.31 pigment { checker rgb 0.3 rgb 0.5 scale 0.37 } }
