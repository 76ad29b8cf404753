// snell-test: --png8
// Tests: assumed_gamma 2.2: scene values decoded with power 2.2, then sRGB-encoded on output.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0.2, 2.2, -5.8> look_at <0, 0.8, 0> }
background { rgb <0.5, 0.25, 0.75> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.2, 0.9, 0>, 0.9 pigment { rgb <0.8, 0.4, 0.1> } finish { phong 0.5 } }
sphere { < 1.2, 0.9, 0>, 0.9 pigment { rgbf <0.6, 0.9, 0.6, 0.7> } }
plane { y, 0 pigment { gradient x colour_map { [0 rgb 0.02] [1 rgb 0.98] } scale 4.1 translate <-2.05, 0, 0> } }
