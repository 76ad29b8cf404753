// snell-test: --png8
// Tests: [inc] [png8] a scene that includes colors.inc (whose #version directives count as seen) and then says #version 3.6 late: the last #version in force decides, so the scene is legacy (no gamma, linear values written as they are).
#include "colors.inc"
#version 3.6;
camera { location <0.2, 2.2, -5.8> look_at <0, 0.8, 0> }
background { rgb <0.5, 0.25, 0.75> }
light_source { <-3.7, 6.3, -4.9> White }
sphere { <-1.2, 0.9, 0>, 0.9 pigment { rgb <0.8, 0.4, 0.1> } finish { phong 0.5 } }
sphere { < 1.2, 0.9, 0>, 0.9 pigment { rgbf <0.6, 0.9, 0.6, 0.7> } }
plane { y, 0 pigment { gradient x colour_map { [0 rgb 0.02] [1 Gray90] } scale 4.1 translate <-2.05, 0, 0> } }
