// Tests: #include "colors.inc" and its named colours (Red, Gold, SkyBlue, ...) used in pigments, lights and backgrounds.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0.3, 2.6, -6.6> look_at <0, 0.8, 0> }
background { SkyBlue }
light_source { <-3.7, 6.3, -4.9> White }
light_source { <4.1, 3.3, -3.2> color Gray30 }
sphere { <-2.1, 0.9, 0>, 0.9 pigment { color Red } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { Gold } }
sphere { < 2.1, 0.9, 0>, 0.9 pigment { color MediumSeaGreen } }
plane { y, 0 pigment { checker color Wheat color DarkSlateGray scale 0.83 translate <0.11, 0, 0.07> } }
