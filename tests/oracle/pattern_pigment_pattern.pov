// Tests: pigment_pattern: the grey of a pigment (checker, a colour-mapped bozo, a nested pigment_pattern) as a pattern value for a colour_map, in a normal (with bump size and a slope), in a patterned texture's texture_map, transformed inside and outside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.6, -4.6> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare Grid = pigment { checker rgb 0.1 rgb <0.9, 0.6, 0.3> scale 0.5 }
plane { y, -1.01
  pigment { pigment_pattern { Grid translate 0.013 } color_map { [0 rgb <0.2, 0.2, 0.4>] [0.5 rgb <0.9, 0.8, 0.5>] [1 rgb 1] } scale 1.3 } }
sphere { <-1.25, 0.02, 0.1>, 0.9
  pigment { pigment_pattern { bozo color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale 0.3 }
            turbulence 0.3 color_map { [0.1 rgb <0.9, 0.2, 0.1>] [0.3 rgb <0.2, 0.7, 0.3>] [0.7 rgb <0.1, 0.2, 0.9>] } }
  finish { phong 0.5 } }
sphere { <0.75, 0.02, 0.2>, 0.85
  pigment { rgb <0.8, 0.75, 0.6> }
  normal { pigment_pattern { gradient y color_map { [0 rgb 0] [0.5 rgb 1] [1 rgb 0] } scale 0.37 } 0.7 } }
sphere { <0.2, -0.55, -1.5>, 0.45
  texture { pigment_pattern { pigment_pattern { radial frequency 7 color_map { [0 rgb 0] [1 rgb 1] } } sine_wave }
    texture_map { [0.3 pigment { rgb <0.9, 0.9, 0.2> } finish { phong 0.7 }] [0.6 pigment { rgb <0.2, 0.4, 0.9> }] }
    rotate <-60, 20, 0> } }
