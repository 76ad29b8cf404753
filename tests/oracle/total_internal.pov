// Tests: total internal reflection inside a dense sphere (ior 2.0) seen against a striped backdrop; TIR light is not filtered again.
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 12 }
camera { location <0, 1.2, -4.3> look_at <0, 1.1, 0> }
background { rgb <0.1, 0.1, 0.1> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <0, 1.1, 0>, 1.1 pigment { rgbf <1, 0.9, 0.7, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 2.0 } }
plane { z, 2.2 pigment { gradient x colour_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <0.9, 0.2, 0.1>] [0.5 rgb <0.1, 0.8, 0.3>] [1 rgb <0.1, 0.8, 0.3>] } scale 0.83 translate <0.11, 0, 0> } }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.3> } }
