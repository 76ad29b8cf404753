// Tests: gradient pattern (normalised direction, wrap at 1) with a multi-entry colour_map including sharp steps and filter interpolation.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.6> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
background { rgb <0.2, 0.2, 0.3> }
sphere { <-1.2, 1, 0>, 1 pigment { gradient y colour_map { [0.0 rgb <0.9, 0.1, 0.1>] [0.3 rgb <0.9, 0.9, 0.1>] [0.6 rgb <0.1, 0.7, 0.2>] [0.6 rgb <0.1, 0.2, 0.8>] [1.0 rgb <0.9, 0.1, 0.1>] } scale 0.9 translate 0.05 } }
sphere { < 1.2, 1, 0>, 1 pigment { gradient <1, 2, 0> colour_map { [0.2 rgbf <0.9, 0.5, 0.1, 0>] [0.8 rgbf <0.2, 0.5, 0.9, 0.8>] } scale 1.3 } }
plane { y, 0 pigment { gradient x colour_map { [0 rgb 0.1] [1 rgb 0.9] } scale 1.7 translate <0.13, 0, 0> } }
